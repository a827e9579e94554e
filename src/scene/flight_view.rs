//! The flight view (a chase camera over the ground, with the horizon, the sky and the path
//! flown) and the aircraft with its body axes, which the overview and aircraft views also draw.

use glam::{Mat3, Mat4, Vec3};
use nalgebra::{Matrix3, Vector3};

use crate::sphere;

use super::camera::{Orbit, UP, orbit_camera};
use super::model::{MeshDraw, MeshKind, Scene, Segment};
use super::palette::{self, Color, chart_color, with_alpha};
use super::view::Parts;
use super::{SceneInput, v3};

/// Sky and ground colours of the flight view.
const SKY: Color = [0.36, 0.55, 0.78, 1.0];
const GROUND: Color = [0.22, 0.30, 0.20, 1.0];
const GROUND_GRID: Color = [0.55, 0.62, 0.50, 0.45];

/// The flight view. World coordinates are NED metres relative to the aircraft (so f32 keeps
/// centimetres wherever it flies); the ground is z = 0 in NED.
pub(super) fn flight_view(input: &SceneInput, parts: Parts, orbit: Orbit) -> Scene {
    let position = input.position_ned;
    let relative = |p: &Vector3<f64>| v3(&(p - position));
    let altitude = -position.z;
    // A chase camera 22 m out (times the zoom), looking at the aircraft, world-up where it can.
    let mut camera = orbit_camera(Vec3::ZERO, 22.0, orbit);
    let view = (camera.target - camera.eye).normalize();
    if view.dot(UP).abs() > 0.97 {
        let m = input.earth_from_body.column(2);
        camera.up = -Vec3::new(m.x as f32, m.y as f32, m.z as f32);
    }
    camera.far = 90_000.0;
    camera.near = 0.5;
    let mut scene = Scene::new(camera);
    scene.clear = SKY;
    if parts.grid {
        let ground = altitude as f32;
        // The ground: a square 60 km across under the aircraft (its far edge near eye level),
        // and a 100 m grid 4 km across snapped to the world so it stays put as the aircraft
        // flies.
        scene.opaque.push(MeshDraw {
            kind: MeshKind::Square,
            world_from_model: Mat4::from_translation(Vec3::new(0.0, 0.0, ground))
                * Mat4::from_scale(Vec3::new(30_000.0, 30_000.0, 1.0)),
            color: GROUND,
        });
        let step = 100.0;
        let half = 2000.0;
        let (north0, east0) = (
            (position.x / step).round() * step,
            (position.y / step).round() * step,
        );
        let mut k = -half;
        while k <= half {
            for (a, b) in [
                (
                    Vector3::new(north0 + k, east0 - half, 0.0),
                    Vector3::new(north0 + k, east0 + half, 0.0),
                ),
                (
                    Vector3::new(north0 - half, east0 + k, 0.0),
                    Vector3::new(north0 + half, east0 + k, 0.0),
                ),
            ] {
                scene.lines.push(Segment {
                    a: relative(&a),
                    b: relative(&b),
                    color: GROUND_GRID,
                    width: 1.0,
                });
            }
            k += step;
        }
        // The horizon: a circle far out on the ground, where ground and sky meet.
        let horizon: Vec<Vec3> = sphere::plane_circle(29_000.0, 360)
            .iter()
            .map(|p| Vec3::new(p.x as f32, p.y as f32, ground - 1.0))
            .collect();
        scene.polyline(&horizon, with_alpha(palette::HORIZON, 0.6), 1.5);
    }
    if parts.trails && input.flight_path.len() > 1 {
        let n = input.flight_path.len() as f32;
        for (k, w) in input.flight_path.windows(2).enumerate() {
            let age = 0.2 + 0.8 * (k as f32 / n);
            scene.lines.push(Segment {
                a: relative(&w[0]),
                b: relative(&w[1]),
                color: with_alpha(chart_color(input.chart), age),
                width: 3.0,
            });
        }
    }
    if parts.aircraft {
        add_aircraft(&mut scene, &input.earth_from_body, 1.0, parts.axes);
    }
    scene
}

/// The aircraft at the origin, turned by `earth_from_body`, `scale` world units per metre, with
/// its body axes.
pub(super) fn add_aircraft(
    scene: &mut Scene,
    earth_from_body: &Matrix3<f64>,
    scale: f32,
    axes: bool,
) {
    let m = earth_from_body.cast::<f32>();
    let rotation = Mat3::from_cols(
        Vec3::new(m[(0, 0)], m[(1, 0)], m[(2, 0)]),
        Vec3::new(m[(0, 1)], m[(1, 1)], m[(2, 1)]),
        Vec3::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]),
    );
    scene.opaque.push(MeshDraw {
        kind: MeshKind::Aircraft,
        world_from_model: Mat4::from_mat3(rotation) * Mat4::from_scale(Vec3::splat(scale)),
        color: palette::AIRCRAFT,
    });
    if axes {
        for (column, color, length, name) in [
            (0, palette::AXIS_X, 4.6, "x"),
            (1, palette::AXIS_Y, 5.2, "y"),
            (2, palette::AXIS_Z, 3.2, "z"),
        ] {
            let tip = rotation.col(column) * length * scale;
            scene.lines.push(Segment {
                a: Vec3::ZERO,
                b: tip,
                color,
                width: 2.5,
            });
            scene.label(tip, name, color);
        }
    }
}
