//! The fonts the UI draws its text with: subsets of egui's own, with no hinting programs, made
//! by `assets/fonts/make_fonts.py` (which says what each keeps, where each comes from and under
//! which licence), and a small symbol font for the marks neither has (✔, ✕, the dot of ψ̇,
//! ᵀ, ₙ). egui draws glyphs unhinted here (`egui_settings`), so the programs were dead weight:
//! the three subsets are 80 kB gzipped in the browser's download where egui's two whole fonts
//! were 320 kB.

use std::sync::Arc;

use eframe::egui::{FontData, FontDefinitions, FontFamily};

/// The text (Latin, Greek, Cyrillic, punctuation, mathematical operators).
const TEXT: &[u8] = include_bytes!("../../assets/fonts/Ubuntu-Light-stereoflight.ttf");
/// The readouts' figures, and arrows and geometric shapes for both families.
const MONOSPACE: &[u8] = include_bytes!("../../assets/fonts/Hack-stereoflight.ttf");
/// The last fallback of both families.
const SYMBOLS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans-symbols-stereoflight.ttf");

/// The app's fonts: proportional text in Ubuntu Light, monospace in Hack, each falling back to
/// the other and then to the symbols.
pub fn definitions() -> FontDefinitions {
    let mut fonts = FontDefinitions::empty();
    for (name, data) in [
        ("text", TEXT),
        ("monospace", MONOSPACE),
        ("symbols", SYMBOLS),
    ] {
        fonts
            .font_data
            .insert(name.to_owned(), Arc::new(FontData::from_static(data)));
    }
    let chain = |names: [&str; 3]| names.iter().map(|n| (*n).to_owned()).collect();
    fonts.families.insert(
        FontFamily::Proportional,
        chain(["text", "monospace", "symbols"]),
    );
    fonts.families.insert(
        FontFamily::Monospace,
        chain(["monospace", "text", "symbols"]),
    );
    fonts
}
