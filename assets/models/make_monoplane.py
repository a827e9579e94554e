#!/usr/bin/env python3
"""Writes monoplane.obj: a low-poly aerobatic monoplane of Extra 300L proportions.

Authored for stereoflight (no third-party model). Dimensions from docs/spec/aircraft.md §2a:
span 8.00 m, length 6.95 m, tailplane span 3.20 m; the rest (fuselage sections, chords, fin,
canopy, gear, propeller) is drawn by eye from three-view photographs of the type.
Axes: body FRD (x forward, y starboard, z down), metres, origin at the centre of gravity.
Run: python3 assets/models/make_monoplane.py  (rewrites assets/models/monoplane.obj)
"""
import math, os

verts, faces, groups = [], [], []

def v(x, y, z):
    verts.append((x, y, z))
    return len(verts)  # OBJ indices are 1-based

def quad(a, b, c, d):
    faces.append((a, b, c, d))

def tri(a, b, c):
    faces.append((a, b, c))

def group(name):
    groups.append((len(faces), name))

def loft(sections, closed_ends=True):
    """sections: list of rings (lists of vertex indices, same length)."""
    n = len(sections[0])
    for s0, s1 in zip(sections, sections[1:]):
        for i in range(n):
            quad(s0[i], s0[(i + 1) % n], s1[(i + 1) % n], s1[i])
    if closed_ends:
        for ring, flip in ((sections[0], True), (sections[-1], False)):
            for i in range(1, n - 1):
                a, b, c = ring[0], ring[i], ring[i + 1]
                tri(*((a, c, b) if flip else (a, b, c)))

def ring(x, half_width, half_height, z_centre, sides=8):
    pts = []
    for k in range(sides):
        a = 2 * math.pi * (k + 0.5) / sides
        pts.append(v(x, half_width * math.cos(a), z_centre + half_height * math.sin(a)))
    return pts

# Fuselage: octagonal sections from the spinner to the tail (x, half-width, half-height, z).
group("fuselage")
stations = [
    (2.30, 0.04, 0.04, 0.00),
    (2.15, 0.22, 0.22, 0.00),
    (1.95, 0.40, 0.42, 0.02),
    (1.40, 0.46, 0.50, 0.04),
    (0.40, 0.45, 0.50, 0.04),
    (-0.80, 0.40, 0.45, 0.00),
    (-2.00, 0.30, 0.36, -0.06),
    (-3.40, 0.18, 0.25, -0.12),
    (-4.55, 0.06, 0.14, -0.18),
]
loft([ring(*s) for s in stations])

def surface(root, tip, sign_span=1.0, vertical=False):
    """A tapered lifting surface from (x_le, x_te, span_pos, thickness, offset) root and tip
    sections, with a lozenge (4-point) symmetric section."""
    rings = []
    for (x_le, x_te, s, t, off) in (root, tip):
        chord = x_le - x_te
        x_max = x_le - 0.3 * chord
        pts = []
        for (x, d) in ((x_le, 0.0), (x_max, -t / 2), (x_te, 0.0), (x_max, t / 2)):
            if vertical:
                pts.append(v(x, d, off - s))  # fin grows upward (−z)
            else:
                pts.append(v(x, sign_span * s, off + d))
        rings.append(pts)
    loft(rings)

group("wing")
# Low wing: root chord 1.85 m at the centreline, tip chord 0.95 m at 4.00 m, thickness 15%.
for side in (1.0, -1.0):
    surface((0.75, -1.10, 0.0, 0.26, 0.30), (0.50, -0.45, 4.00, 0.10, 0.26), side)

group("tailplane")
for side in (1.0, -1.0):
    surface((-3.70, -4.55, 0.0, 0.10, -0.14), (-4.05, -4.55, 1.60, 0.05, -0.14), side)

group("fin")
surface((-3.35, -4.60, 0.20, 0.10, 0.0), (-4.15, -4.65, 1.25, 0.05, 0.0), vertical=True)

group("canopy")
canopy = []
for (x, hw, hh) in ((0.55, 0.05, 0.02), (0.20, 0.30, 0.30), (-0.70, 0.32, 0.34), (-1.60, 0.20, 0.18), (-2.10, 0.04, 0.03)):
    pts = []
    for k in range(5):
        a = math.pi * k / 4
        pts.append(v(x, hw * math.cos(a), -0.42 - hh * math.sin(a)))
    canopy.append(pts)
loft(canopy)

group("gear")
for side in (1.0, -1.0):
    # Leg: from the wing root to the wheel spat, raked forward.
    top = [v(0.95, side * 0.45, 0.40), v(0.80, side * 0.45, 0.40), v(0.80, side * 0.55, 0.40), v(0.95, side * 0.55, 0.40)]
    bottom = [v(1.25, side * 1.05, 1.05), v(1.10, side * 1.05, 1.05), v(1.10, side * 1.15, 1.05), v(1.25, side * 1.15, 1.05)]
    loft([top, bottom])
    spat = [ring(x, hw, hh, 1.10, sides=6) for (x, hw, hh) in ((1.60, 0.02, 0.02), (1.40, 0.11, 0.20), (0.90, 0.10, 0.18), (0.60, 0.02, 0.03))]
    for r in spat:
        for i in r:
            x, y, z = verts[i - 1]
            verts[i - 1] = (x, y + side * 1.10, z)
    loft(spat)
# Tail wheel.
loft([ring(-4.30, 0.03, 0.03, 0.35, sides=6), ring(-4.45, 0.03, 0.03, 0.35, sides=6)])

group("propeller")
for k in range(3):
    a = 2 * math.pi * k / 3 + 0.3
    ca, sa = math.cos(a), math.sin(a)
    def at(r, w):
        return (r * ca - w * sa, r * sa + w * ca)
    blade = []
    for (r, w) in ((0.12, 0.09), (0.60, 0.11), (0.99, 0.05)):
        y0, z0 = at(r, -w)
        y1, z1 = at(r, w)
        blade.append([v(2.20, y0, z0), v(2.16, y1, z1), v(2.12, y0, z0)])
    loft(blade)

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "monoplane.obj"), "w") as out:
    out.write("# Low-poly aerobatic monoplane, Extra 300L proportions (span 8.00 m, length 6.95 m).\n")
    out.write("# Authored for stereoflight by assets/models/make_monoplane.py; no third-party model.\n")
    out.write("# Body axes FRD (x forward, y starboard, z down), metres, origin at the c.g.\n")
    out.write(f"# {len(verts)} vertices, {len(faces)} faces.\n")
    for (x, y, z) in verts:
        out.write(f"v {x:.4f} {y:.4f} {z:.4f}\n")
    gi = 0
    for i, f in enumerate(faces):
        while gi < len(groups) and groups[gi][0] == i:
            out.write(f"g {groups[gi][1]}\n")
            gi += 1
        out.write("f " + " ".join(str(k) for k in f) + "\n")
print(len(verts), "vertices,", len(faces), "faces")
