//! The views' colours: one hue for everything nadir, another for everything zenith, and the
//! neutral ones around them. Every two colours that mean different things stay apart for the
//! common colour-vision deficiencies (protanopia, deuteranopia, tritanopia, simulated as
//! Machado, Oliveira and Fernandes 2009 do at full severity), as the test at the end checks.

use crate::attitude::Chart;
use crate::sphere::Plane;

/// RGBA, linear 0–1 components with straight alpha.
pub type Color = [f32; 4];

pub const BACKGROUND: Color = [0.043, 0.063, 0.094, 1.0];
pub const NADIR: Color = [0.20, 0.58, 1.00, 1.0];
pub const ZENITH: Color = [1.00, 0.62, 0.16, 1.0];
pub const EULER: Color = [0.80, 0.84, 0.90, 1.0];
/// A: a red toward magenta, apart from u's green for the red-green colour blind too (the test
/// below; [1, 0.25, 0.45] was 18 CIELAB units from u under deuteranopia).
pub const NOSE: Color = [1.00, 0.00, 0.40, 1.0];
/// u: a yellow-green, apart from the nadir blue for tritanopes too ([0.3, 0.95, 0.55] was 16
/// units from it).
pub const WING: Color = [0.40, 1.00, 0.00, 1.0];
pub const GRID: Color = [0.45, 0.52, 0.62, 0.55];
pub const HORIZON: Color = [0.92, 0.95, 1.00, 0.95];
pub const SPHERE: Color = [0.55, 0.70, 0.90, 0.13];
pub const AIRCRAFT: Color = [0.93, 0.93, 0.96, 1.0];
/// A pure red: [1, 0.3, 0.3] was 14 units from the y axis's green under deuteranopia.
pub const AXIS_X: Color = [1.00, 0.05, 0.00, 1.0];
/// A green with no yellow in it, apart from the z axis's blue for tritanopes ([0.35, 0.95,
/// 0.45] was 19 units from it) and from the x axis's red for the red-green colour blind.
pub const AXIS_Y: Color = [0.00, 1.00, 0.25, 1.0];
pub const AXIS_Z: Color = [0.35, 0.55, 1.00, 1.0];

/// `c` with its opacity multiplied by `a`.
pub(crate) fn with_alpha(c: Color, a: f32) -> Color {
    [c[0], c[1], c[2], c[3] * a]
}

/// The colour of a chart, as the views use it.
pub fn chart_color(chart: Chart) -> Color {
    match chart {
        Chart::Nadir => NADIR,
        Chart::Zenith => ZENITH,
        Chart::Euler | Chart::Quaternion => EULER,
    }
}

/// The hue of a plane and of everything projected on it.
pub(crate) fn plane_hue(plane: Plane) -> Color {
    match plane {
        Plane::Nadir => NADIR,
        Plane::Zenith => ZENITH,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Machado et al. (2009), severity 1, on linear RGB.
    const DEFICIENCIES: [(&str, [[f64; 3]; 3]); 4] = [
        (
            "normal vision",
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        ),
        (
            "protanopia",
            [
                [0.152286, 1.052583, -0.204868],
                [0.114503, 0.786281, 0.099216],
                [-0.003882, -0.048116, 1.051998],
            ],
        ),
        (
            "deuteranopia",
            [
                [0.367322, 0.860646, -0.227968],
                [0.280085, 0.672501, 0.047413],
                [-0.011820, 0.042940, 0.968881],
            ],
        ),
        (
            "tritanopia",
            [
                [1.255528, -0.076749, -0.178779],
                [-0.078411, 0.930809, 0.147602],
                [0.004733, 0.691367, 0.303900],
            ],
        ),
    ];

    /// CIELAB (D65) of a linear RGB colour.
    fn lab(c: [f64; 3]) -> [f64; 3] {
        let [r, g, b] = c;
        let x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
        let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
        let z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
        let f = |t: f64| {
            if t > 0.008856 {
                t.cbrt()
            } else {
                7.787 * t + 16.0 / 116.0
            }
        };
        [
            116.0 * f(y) - 16.0,
            500.0 * (f(x) - f(y)),
            200.0 * (f(y) - f(z)),
        ]
    }

    /// The smallest CIELAB distance of two colours over normal vision and the deficiencies,
    /// and the one where it is.
    fn closest(a: Color, b: Color) -> (f64, &'static str) {
        let seen = |c: Color, m: &[[f64; 3]; 3]| {
            let v = [f64::from(c[0]), f64::from(c[1]), f64::from(c[2])];
            lab(std::array::from_fn(|i| {
                (m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2]).clamp(0.0, 1.0)
            }))
        };
        DEFICIENCIES
            .iter()
            .map(|(name, m)| {
                let (p, q) = (seen(a, m), seen(b, m));
                (
                    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt(),
                    *name,
                )
            })
            .fold(
                (f64::INFINITY, ""),
                |best, x| if x.0 < best.0 { x } else { best },
            )
    }

    #[test]
    fn two_meanings_never_share_a_colour_for_the_colour_blind() {
        // Drawn together, meaning different things: the charts; A and u with the charts'
        // hues; the body axes with each other and the aircraft; everything against the ground.
        let pairs = [
            ("nadir", NADIR, "zenith", ZENITH),
            ("nadir", NADIR, "euler", EULER),
            ("zenith", ZENITH, "euler", EULER),
            ("A", NOSE, "u", WING),
            ("A", NOSE, "zenith", ZENITH),
            ("A", NOSE, "nadir", NADIR),
            ("u", WING, "zenith", ZENITH),
            ("u", WING, "nadir", NADIR),
            ("x axis", AXIS_X, "y axis", AXIS_Y),
            ("y axis", AXIS_Y, "z axis", AXIS_Z),
            ("x axis", AXIS_X, "z axis", AXIS_Z),
            ("x axis", AXIS_X, "aircraft", AIRCRAFT),
            ("A", NOSE, "background", BACKGROUND),
            ("nadir", NADIR, "background", BACKGROUND),
            ("z axis", AXIS_Z, "background", BACKGROUND),
        ];
        // 24 CIELAB units: well apart at a glance (2.3 is the just noticeable difference); the
        // old palette had pairs at 14, 16 and 18.
        const APART: f64 = 24.0;
        let close: Vec<String> = pairs
            .iter()
            .filter_map(|(a, ca, b, cb)| {
                let (d, vision) = closest(*ca, *cb);
                (d < APART).then(|| format!("{a} and {b}: {d:.1} under {vision}"))
            })
            .collect();
        assert!(close.is_empty(), "too close: {close:?}");
    }
}
