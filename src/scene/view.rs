//! The views a user can open and what each may show: the configurations of
//! docs/spec/teaching.md, the parts that can be switched off, and each view's default camera.

use glam::Vec2;

use crate::named_enum::named_enum;

use super::camera::Orbit;

/// The configurations of the renderer's views (docs/spec/teaching.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum View {
    /// S with A and u, the ray from Z through A to A_n, and the plane p_n below (the paper's
    /// Fig. 1).
    Sphere,
    /// The plane p_n seen from above: the symbol (A_n, u_n), its trail, the horizon and ±Θ.
    Nadir,
    /// The plane p_z seen from above.
    Zenith,
    /// The aircraft with its body axes.
    Aircraft,
    /// S, both planes, both rays and the aircraft at the centre.
    Overview,
    /// The aircraft in the world: a chase camera, the ground grid, the horizon, the sky and
    /// the flight path.
    Flight,
    /// The attitude indicator drawn from the rotation itself, right through the vertical.
    Adi,
}

named_enum!(View, "view", {
    Sphere => "sphere",
    Nadir => "nadir",
    Zenith => "zenith",
    Aircraft => "aircraft",
    Overview => "overview",
    Flight => "flight",
    Adi => "adi",
});

/// What may be switched on and off.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Parts {
    pub sphere: bool,
    pub grid: bool,
    pub poles: bool,
    pub symbol: bool,
    pub rays: bool,
    pub planes: bool,
    pub switch_circles: bool,
    pub trails: bool,
    pub aircraft: bool,
    pub axes: bool,
}

impl Parts {
    pub const ALL: Parts = Parts {
        sphere: true,
        grid: true,
        poles: true,
        symbol: true,
        rays: true,
        planes: true,
        switch_circles: true,
        trails: true,
        aircraft: true,
        axes: true,
    };
    pub const NONE: Parts = Parts {
        sphere: false,
        grid: false,
        poles: false,
        symbol: false,
        rays: false,
        planes: false,
        switch_circles: false,
        trails: false,
        aircraft: false,
        axes: false,
    };
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewSettings {
    pub view: View,
    pub parts: Parts,
    /// `None`: the view's default camera.
    pub orbit: Option<Orbit>,
}

impl ViewSettings {
    pub fn new(view: View) -> Self {
        Self {
            view,
            parts: Parts::ALL,
            orbit: None,
        }
    }

    /// The default orbit of each view (the sphere's is the one of the paper's Fig. 1: from the
    /// south-west, a little above the horizon).
    pub fn default_orbit(view: View) -> Orbit {
        match view {
            View::Sphere => Orbit {
                azimuth: (-115f32).to_radians(),
                elevation: 16f32.to_radians(),
                zoom: 1.0,
                pan: Vec2::ZERO,
            },
            View::Overview => Orbit {
                azimuth: (-120f32).to_radians(),
                elevation: 12f32.to_radians(),
                zoom: 1.0,
                pan: Vec2::ZERO,
            },
            // Behind the aircraft and a little above (relative to its heading, added in `build`).
            View::Flight => Orbit {
                azimuth: 180f32.to_radians(),
                elevation: 12f32.to_radians(),
                zoom: 1.0,
                pan: Vec2::ZERO,
            },
            // Relative to the aircraft's heading (added in `build`).
            View::Aircraft => Orbit {
                azimuth: 140f32.to_radians(),
                elevation: 25f32.to_radians(),
                zoom: 1.0,
                pan: Vec2::ZERO,
            },
            View::Nadir | View::Zenith | View::Adi => Orbit {
                azimuth: 0.0,
                elevation: 90f32.to_radians(),
                zoom: 1.0,
                pan: Vec2::ZERO,
            },
        }
    }
}
