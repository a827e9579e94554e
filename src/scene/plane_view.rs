//! A plane seen from above, as a map (the nadir and zenith views): its grid, the horizon (the
//! unit circle), the ±Θ circles, the trail of A_n or A_z, and the attitude symbol.

use glam::Vec3;
use nalgebra::Vector2;

use crate::attitude::Chart;
use crate::sphere::{self, Plane, Symbol};

use super::camera::{Orbit, plane_camera};
use super::model::{Scene, Segment};
use super::palette::{self, Color, plane_hue, with_alpha};
use super::view::Parts;
use super::{PLANE_EXTENT, PLANE_EXTENT_VIEW, SceneInput};

/// The lines of a plane: grid, horizon (unit circle), ±Θ circles and the trail.
pub(super) fn add_plane_lines(
    scene: &mut Scene,
    plane: Plane,
    input: &SceneInput,
    parts: Parts,
    to_world: &dyn Fn(Vector2<f64>) -> Vec3,
    scale: f32,
    extent: f64,
) {
    let hue = plane_hue(plane);
    if parts.grid {
        let mut k = -extent;
        while k <= extent + 1e-9 {
            let color = if k.abs() < 1e-9 {
                with_alpha(palette::GRID, 1.6)
            } else {
                palette::GRID
            };
            scene.lines.push(Segment {
                a: to_world(Vector2::new(k, -extent)),
                b: to_world(Vector2::new(k, extent)),
                color,
                width: scale,
            });
            scene.lines.push(Segment {
                a: to_world(Vector2::new(-extent, k)),
                b: to_world(Vector2::new(extent, k)),
                color,
                width: scale,
            });
            k += 0.5;
        }
        let horizon: Vec<Vec3> = sphere::plane_circle(1.0, 128)
            .into_iter()
            .map(to_world)
            .collect();
        scene.polyline(&horizon, palette::HORIZON, 2.0 * scale);
    }
    if parts.switch_circles {
        for theta in [input.threshold, -input.threshold] {
            let r = plane.latitude_radius(theta);
            if r <= extent {
                let circle: Vec<Vec3> = sphere::plane_circle(r, 120)
                    .into_iter()
                    .map(to_world)
                    .collect();
                // The circle bounding this plane's own regime in its hue, the other dashed.
                let own = (plane == Plane::Nadir) == (theta < 0.0);
                if own {
                    scene.polyline(&circle, hue, 2.0 * scale);
                } else {
                    scene.dashed(&circle, with_alpha(palette::EULER, 0.7), 1.5 * scale);
                }
            }
        }
    }
    if parts.poles {
        let origin = to_world(Vector2::zeros());
        scene.dot(origin, hue, 8.0 * scale, false);
        scene.label(origin, if plane == Plane::Nadir { "N" } else { "Z" }, hue);
    }
    if parts.trails {
        let trail = match plane {
            Plane::Nadir => input.trail_nadir,
            Plane::Zenith => input.trail_zenith,
        };
        // A segment between each two neighbours that are both near enough to draw; older
        // segments fainter.
        let n = trail.len().max(1) as f32;
        let mut previous = None;
        for (i, p) in trail.iter().enumerate() {
            let here = (p.norm() <= extent * 1.2).then(|| to_world(*p));
            if let (Some(a), Some(b)) = (previous, here) {
                let age = 0.15 + 0.85 * (i as f32 / n);
                scene.lines.push(Segment {
                    a,
                    b,
                    color: with_alpha(hue, age),
                    width: 2.5 * scale,
                });
            }
            previous = here;
        }
    }
}

/// The attitude symbol on a plane: a small aircraft seen from above, its wing along the
/// projected wing vector and its fuselage a quarter turn back from it (so it heads at σ on p_n
/// and at δ on p_z).
pub(super) fn add_glyph(
    scene: &mut Scene,
    at: &Vector2<f64>,
    wing: &Vector2<f64>,
    hue: Color,
    to_world: &dyn Fn(Vector2<f64>) -> Vec3,
    size: f64,
    overlay: bool,
) {
    let nose = Vector2::new(wing.y, -wing.x);
    let p = |along_nose: f64, along_wing: f64| {
        to_world(at + nose * (along_nose * size) + wing * (along_wing * size))
    };
    let strokes = [
        (p(0.0, -1.0), p(0.0, 1.0), 5.0),   // wing, tip to tip
        (p(0.7, 0.0), p(-1.0, 0.0), 4.0),   // fuselage
        (p(-0.9, -0.4), p(-0.9, 0.4), 4.0), // tailplane
    ];
    for (a, b, width) in strokes {
        let segment = Segment {
            a,
            b,
            color: hue,
            width,
        };
        if overlay {
            scene.overlay.push(segment);
        } else {
            scene.lines.push(segment);
        }
    }
    // The starboard tip marked in the wing colour: u_n itself.
    let tip = Segment {
        a: p(0.0, 1.0),
        b: p(0.0, 1.0),
        color: palette::WING,
        width: 8.0,
    };
    if overlay {
        scene.overlay.push(tip);
    } else {
        scene.lines.push(tip);
    }
}

/// The nadir or zenith view.
pub(super) fn plane_view(
    plane: Plane,
    symbol: &Symbol,
    input: &SceneInput,
    parts: Parts,
    orbit: Orbit,
) -> Scene {
    let mut scene = Scene::new(plane_camera(plane, orbit));
    let z = plane.height() as f32;
    let to_world = |p: Vector2<f64>| Vec3::new(p.x as f32, p.y as f32, z);
    if parts.planes {
        let active = matches!(
            (plane, input.chart),
            (Plane::Nadir, Chart::Nadir) | (Plane::Zenith, Chart::Zenith)
        );
        scene.clear = if active {
            [0.055, 0.085, 0.13, 1.0]
        } else {
            palette::BACKGROUND
        };
    }
    add_plane_lines(
        &mut scene,
        plane,
        input,
        parts,
        &to_world,
        1.3,
        PLANE_EXTENT_VIEW,
    );
    if parts.symbol {
        match plane.symbol(symbol) {
            Some((at, wing)) if at.norm() <= PLANE_EXTENT * 0.95 => {
                add_glyph(
                    &mut scene,
                    &at,
                    &wing,
                    plane_hue(plane),
                    &to_world,
                    0.2,
                    true,
                );
                scene.dot(to_world(at), palette::NOSE, 9.0, true);
                scene.label(
                    to_world(at),
                    if plane == Plane::Nadir { "A_n" } else { "A_z" },
                    plane_hue(plane),
                );
            }
            // Off the drawn plane (or at infinity): an arrow at the edge points toward it.
            Some((at, _)) => {
                let dir = at.normalize();
                let tip = dir * (PLANE_EXTENT * 0.9);
                let side = Vector2::new(-dir.y, dir.x) * 0.08;
                let back = tip - dir * 0.16;
                for (a, b) in [(tip, back + side), (tip, back - side)] {
                    scene.overlay.push(Segment {
                        a: to_world(a),
                        b: to_world(b),
                        color: plane_hue(plane),
                        width: 4.0,
                    });
                }
            }
            None => {}
        }
    }
    scene
}
