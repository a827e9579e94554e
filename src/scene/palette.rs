//! The views' colours: one hue for everything nadir, another for everything zenith, and the
//! neutral ones around them.

use crate::attitude::Chart;
use crate::sphere::Plane;

/// RGBA, linear 0–1 components with straight alpha.
pub type Color = [f32; 4];

pub const BACKGROUND: Color = [0.043, 0.063, 0.094, 1.0];
pub const NADIR: Color = [0.20, 0.58, 1.00, 1.0];
pub const ZENITH: Color = [1.00, 0.62, 0.16, 1.0];
pub const EULER: Color = [0.80, 0.84, 0.90, 1.0];
pub const NOSE: Color = [1.00, 0.25, 0.45, 1.0];
pub const WING: Color = [0.30, 0.95, 0.55, 1.0];
pub const GRID: Color = [0.45, 0.52, 0.62, 0.55];
pub const HORIZON: Color = [0.92, 0.95, 1.00, 0.95];
pub const SPHERE: Color = [0.55, 0.70, 0.90, 0.13];
pub const AIRCRAFT: Color = [0.93, 0.93, 0.96, 1.0];
pub const AXIS_X: Color = [1.00, 0.30, 0.30, 1.0];
pub const AXIS_Y: Color = [0.35, 0.95, 0.45, 1.0];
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
