#!/usr/bin/env python3
"""Makes the three fonts the app draws its text with, as subsets of published fonts.

Why: the browser build carries its fonts inside the wasm, and egui's own (Ubuntu Light and Hack,
whole and with their TrueType hinting programs) were 320 kB of its gzipped size. egui hints
outlines itself when a font has no hinting program (skrifa's autohinter), so the programs are
dropped, and each font keeps the scripts and symbols the app can show:

- Ubuntu-Light-stereoflight.ttf, the text: Latin (Latin-1, Extended-A, Romanian's ș ț),
  Greek, Cyrillic (Russian, Ukrainian, Belarusian, Bulgarian, Serbian, Macedonian), combining
  marks, punctuation, super- and subscripts, currency, letterlike symbols, mathematical
  operators. From egui's Ubuntu-Light.ttf (the Ubuntu Font Family, Dalton Maag,
  Ubuntu Font Licence 1.0: UFL.txt).
- Hack-stereoflight.ttf, the numbers of the readouts (monospace): ASCII, Latin-1, Greek,
  punctuation, super- and subscripts, the simple arrows, the common mathematical operators
  (− √ ∞ ≈ ≠ ≤ ≥ ∂ ∆ ∑), and the geometric shapes a gamepad's buttons are named by
  (▶ ○ □ △ ■ ● ◆). From egui's Hack-Regular.ttf (Hack 3.003, Source Foundry, MIT licence with the
  Bitstream Vera licence of its DejaVu origin: Hack-LICENSE.txt).
- DejaVuSans-symbols-stereoflight.ttf, the last fallback for both: the check and cross marks
  (U+2713-U+2717), combining marks (the dot of ψ̇) and the modifier and subscript letters
  (ᵀ, ₙ) that neither font above has. From DejaVu Sans 2.37 (Debian's
  fonts-dejavu-core; Bitstream Vera licence and public domain: DejaVu-LICENSE.txt).

As each licence asks of a modified font, every subset is renamed "<name> derivative
stereoflight". src/ui/fonts.rs loads them; a headless test fails on any character of the UI
that none of them has (egui's MissingGlyphPolicy::Panic).

Run from the repository root, with fontTools (pip install fonttools):
    python3 assets/fonts/make_fonts.py [EGUI_FONTS_DIR] [DEJAVU_SANS_TTF]
EGUI_FONTS_DIR defaults to the epaint_default_fonts 0.37.0 crate in Cargo's registry, and
DEJAVU_SANS_TTF to /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf.
"""

import glob
import os
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

HERE = os.path.dirname(os.path.abspath(__file__))

TEXT = (
    "U+0020-007E,U+00A0-017F,U+0218-021B,U+0300-036F,U+0370-03FF,U+0400-045F,U+0490-0491,"
    "U+2000-206F,U+2070-209F,U+20A0-20CF,U+2100-214F,U+2200-22FF,U+FB01-FB02"
)
# The layout features egui's shaping (harfrust) applies by default that the fonts have; the
# others (small figures, fractions, stylistic sets) are never asked for.
FEATURES = ["kern", "liga", "ccmp", "locl", "mark", "mkmk"]
MONOSPACE = (
    "U+0020-007E,U+00A0-00FF,U+0391-03C9,U+2010-2027,U+2030-203A,U+2070-209F,U+2190-2199,"
    "U+21BA-21BB,U+2202,U+2206,U+2211-2212,U+221A,U+221E,U+2248,U+2260,U+2264-2265,"
    "U+25A0-25A1,U+25B2-25BD,U+25B6,U+25C0,U+25C6,U+25CB,U+25CF"
)
SYMBOLS = "U+0300-036F,U+1D40,U+2090-209C,U+2713-2717"


def make(source, unicodes, output):
    options = subset.Options()
    options.hinting = False
    options.layout_features = FEATURES
    options.name_IDs = ["*"]
    options.name_languages = ["*"]
    options.notdef_outline = True
    options.desubroutinize = True
    font = TTFont(source)
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=subset.parse_unicodes(unicodes))
    subsetter.subset(font)
    for record in font["name"].names:
        if record.nameID in (1, 3, 4, 6, 16):
            text = record.toUnicode()
            suffix = "-derivative-stereoflight" if record.nameID == 6 else " derivative stereoflight"
            record.string = (text + suffix) if record.nameID != 6 else text.replace(" ", "") + suffix
    font.save(os.path.join(HERE, output))
    print(output, os.path.getsize(os.path.join(HERE, output)), "bytes")


def main():
    egui_fonts = sys.argv[1] if len(sys.argv) > 1 else None
    if egui_fonts is None:
        found = glob.glob(
            os.path.expanduser(
                "~/.cargo/registry/src/*/epaint_default_fonts-0.37.0/fonts"
            )
        )
        if not found:
            sys.exit("epaint_default_fonts 0.37.0 is not in Cargo's registry: give its fonts folder")
        egui_fonts = found[0]
    dejavu = (
        sys.argv[2] if len(sys.argv) > 2 else "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
    )
    make(os.path.join(egui_fonts, "Ubuntu-Light.ttf"), TEXT, "Ubuntu-Light-stereoflight.ttf")
    make(os.path.join(egui_fonts, "Hack-Regular.ttf"), MONOSPACE, "Hack-stereoflight.ttf")
    make(dejavu, SYMBOLS, "DejaVuSans-symbols-stereoflight.ttf")


if __name__ == "__main__":
    main()
