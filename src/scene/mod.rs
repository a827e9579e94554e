//! What to draw in one frame, and nothing else: a plain description (glam f32) built from the
//! attitude (and flight) state and the view settings. It is the only thing the renderer reads.
//!
//! World coordinates are Earth NED with the origin at the centre of S (the c.g.), lengths in
//! diameters of S; cameras use −z (up) as their up vector, so Z is at the top of the picture.
//!
//! The frame's data model is [`model`]; [`palette`] its colours; [`camera`] the cameras and the
//! orbit a user moves; [`view`] the views and their settings. [`build`] makes one frame of a
//! view from a [`SceneInput`], with the sphere and planes in space (`space.rs`), the plane views
//! (`plane_view.rs`) and the flight view (`flight_view.rs`).

pub mod adi;
pub mod camera;
mod flight_view;
pub mod model;
pub mod palette;
mod plane_view;
mod space;
pub mod view;

use glam::Vec3;
use nalgebra::{Matrix3, Vector2, Vector3};

use crate::attitude::Chart;
use crate::sim::START_ALTITUDE;
use crate::sphere::{self, Plane, Symbol};

pub use camera::{Camera, Orbit, Projection};
pub use model::{Label, MeshDraw, MeshKind, Scene, Segment};
pub use palette::{Color, chart_color};
pub use view::{Parts, View, ViewSettings};

use camera::orbit_camera;
use flight_view::{add_aircraft, flight_view};
use plane_view::plane_view;
use space::{add_plane_in_space, add_sphere};

/// The state a frame shows.
#[derive(Debug, Clone, Copy)]
pub struct SceneInput<'a> {
    pub earth_from_body: Matrix3<f64>,
    /// The chart the state is held in (lights up its plane).
    pub chart: Chart,
    /// Switching threshold Θ, radians.
    pub threshold: f64,
    /// Past positions of A_n on p_n, oldest first.
    pub trail_nadir: &'a [Vector2<f64>],
    /// Past positions of A_z on p_z.
    pub trail_zenith: &'a [Vector2<f64>],
    /// The aircraft's position (NED, m) and the path it has flown, oldest first: the flight view.
    pub position_ned: Vector3<f64>,
    pub flight_path: &'a [Vector3<f64>],
}

impl<'a> SceneInput<'a> {
    /// A still attitude held in `chart`, with switching threshold `threshold` (radians): no
    /// trails and no path flown, the aircraft at the simulation's start altitude.
    pub fn still(earth_from_body: Matrix3<f64>, chart: Chart, threshold: f64) -> Self {
        Self {
            earth_from_body,
            chart,
            threshold,
            trail_nadir: &[],
            trail_zenith: &[],
            position_ned: Vector3::new(0.0, 0.0, -START_ALTITUDE),
            flight_path: &[],
        }
    }

    /// With the past positions of A_n on p_n and of A_z on p_z, oldest first.
    pub fn with_trails(self, nadir: &'a [Vector2<f64>], zenith: &'a [Vector2<f64>]) -> Self {
        Self {
            trail_nadir: nadir,
            trail_zenith: zenith,
            ..self
        }
    }

    /// With the aircraft at `position_ned` (m) and the path it has flown, oldest first.
    pub fn with_flight(self, position_ned: Vector3<f64>, path: &'a [Vector3<f64>]) -> Self {
        Self {
            position_ned,
            flight_path: path,
            ..self
        }
    }
}

fn v3(p: &Vector3<f64>) -> Vec3 {
    Vec3::new(p.x as f32, p.y as f32, p.z as f32)
}

/// How far the planes are drawn in their own views, in plane units (the horizon is the unit
/// circle).
pub const PLANE_EXTENT: f64 = 2.5;
/// How far the grid of a plane view runs: past the picture's edges at 16:9 and the default zoom
/// however far the view is panned (`Orbit::PAN_LIMIT` + 1.9 × 16/9 < 6).
pub const PLANE_EXTENT_VIEW: f64 = 6.0;
/// How far the planes are drawn in the 3-D views.
pub const PLANE_EXTENT_3D: f64 = 1.5;

/// Builds one frame.
pub fn build(input: &SceneInput, settings: &ViewSettings) -> Scene {
    let orbit = settings.orbit.unwrap_or_else(|| {
        let mut orbit = ViewSettings::default_orbit(settings.view);
        if matches!(settings.view, View::Aircraft | View::Flight) {
            // From ahead and to the right of the aircraft's heading, a little above.
            let nose = input.earth_from_body.column(0);
            orbit.azimuth += nose.y.atan2(nose.x) as f32;
        }
        orbit
    });
    let parts = settings.parts;
    let symbol = Symbol::from_matrix(&input.earth_from_body);
    match settings.view {
        View::Sphere => {
            let mut scene = Scene::new(orbit_camera(Vec3::new(0.0, 0.0, 0.18), 3.7, orbit));
            add_sphere(&mut scene, &symbol, input, parts);
            add_plane_in_space(&mut scene, Plane::Nadir, &symbol, input, parts);
            scene
        }
        View::Overview => {
            let mut scene = Scene::new(orbit_camera(Vec3::ZERO, 5.9, orbit));
            add_sphere(&mut scene, &symbol, input, parts);
            add_plane_in_space(&mut scene, Plane::Nadir, &symbol, input, parts);
            add_plane_in_space(&mut scene, Plane::Zenith, &symbol, input, parts);
            if parts.aircraft {
                add_aircraft(&mut scene, &input.earth_from_body, 0.75 / 8.0, parts.axes);
            }
            scene
        }
        View::Flight => flight_view(input, parts, orbit),
        View::Adi => adi::adi_view(input, parts),
        View::Nadir => plane_view(Plane::Nadir, &symbol, input, parts, orbit),
        View::Zenith => plane_view(Plane::Zenith, &symbol, input, parts, orbit),
        View::Aircraft => {
            let mut scene = Scene::new(orbit_camera(Vec3::ZERO, 17.0, orbit));
            if parts.aircraft {
                add_aircraft(&mut scene, &input.earth_from_body, 1.0, parts.axes);
            }
            if parts.grid {
                // The local horizontal for reference: a ring with its north point.
                let ring: Vec<Vec3> = sphere::plane_circle(6.0, 96)
                    .iter()
                    .map(|p| Vec3::new(p.x as f32, p.y as f32, 0.0))
                    .collect();
                scene.polyline(&ring, palette::GRID, 1.0);
                scene.lines.push(Segment {
                    a: Vec3::new(5.5, 0.0, 0.0),
                    b: Vec3::new(6.5, 0.0, 0.0),
                    color: palette::HORIZON,
                    width: 2.0,
                });
                scene.label(Vec3::new(6.5, 0.0, 0.0), "N", palette::HORIZON);
            }
            scene
        }
    }
}
