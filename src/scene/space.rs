//! The sphere S and the planes p_n and p_z in space, as the sphere and overview views show them
//! (the paper's Fig. 1): S with its grid, poles, ±Θ circles and the symbol (A, u), and each
//! plane with the ray from its centre of projection through A to the projected symbol.

use std::sync::OnceLock;

use glam::{Mat4, Vec3};
use nalgebra::{Vector2, Vector3};

use crate::attitude::Chart;
use crate::sphere::{self, Plane, Symbol};

use super::model::{MeshDraw, MeshKind, Scene, Segment, polyline_segments};
use super::palette::{self, Color, plane_hue, with_alpha};
use super::plane_view::{add_glyph, add_plane_lines};
use super::view::Parts;
use super::{PLANE_EXTENT_3D, SceneInput, v3};

/// The grid on S: parallels and meridians every 30°, the horizon, and the meridian of ψ = 0
/// (north) a little bolder. It never moves, so it is built once (about 1100 segments, each
/// from a sine and a cosine: a measurable part of a frame in the browser).
fn sphere_grid() -> &'static [Segment] {
    static GRID: OnceLock<Vec<Segment>> = OnceLock::new();
    GRID.get_or_init(|| {
        let mut lines = Vec::new();
        let mut add = |points: Vec<Vector3<f64>>, color: Color, width: f32| {
            let points: Vec<Vec3> = points.iter().map(v3).collect();
            lines.extend(polyline_segments(&points, color, width));
        };
        for k in [1, 2, 4, 5] {
            let theta = (-90.0 + 30.0 * k as f64).to_radians();
            add(sphere::latitude_circle(theta, 96), palette::GRID, 1.0);
        }
        for k in 0..12 {
            add(
                sphere::meridian((30.0 * k as f64).to_radians(), 48),
                palette::GRID,
                1.0,
            );
        }
        add(sphere::latitude_circle(0.0, 128), palette::HORIZON, 2.0);
        add(
            sphere::meridian(0.0, 48),
            with_alpha(palette::HORIZON, 0.5),
            1.5,
        );
        lines
    })
}

/// S: its translucent surface, the latitude/longitude grid, the horizon and ±Θ circles, the
/// poles, and the symbol (A, u) with the projection rays.
pub(super) fn add_sphere(scene: &mut Scene, symbol: &Symbol, input: &SceneInput, parts: Parts) {
    if parts.sphere {
        scene.translucent.push(MeshDraw {
            kind: MeshKind::Sphere,
            // Slightly inside S, so lines drawn on S are never behind its surface.
            world_from_model: Mat4::from_scale(Vec3::splat(sphere::RADIUS as f32 * 0.995)),
            color: palette::SPHERE,
        });
    }
    if parts.grid {
        scene.lines.extend_from_slice(sphere_grid());
        scene.label(
            v3(&sphere::point_on_sphere(0.0, 40f64.to_radians())),
            "north",
            with_alpha(palette::HORIZON, 0.8),
        );
    }
    if parts.switch_circles {
        for (sign, hue) in [(1.0, palette::ZENITH), (-1.0, palette::NADIR)] {
            let circle: Vec<Vec3> = sphere::latitude_circle(sign * input.threshold, 120)
                .iter()
                .map(v3)
                .collect();
            scene.dashed(&circle, hue, 2.0);
        }
    }
    if parts.poles {
        scene.dot(v3(&sphere::nadir()), palette::NADIR, 9.0, false);
        scene.dot(v3(&sphere::zenith()), palette::ZENITH, 9.0, false);
        scene.label(v3(&sphere::nadir()), "N", palette::NADIR);
        scene.label(v3(&sphere::zenith()), "Z", palette::ZENITH);
    }
    if parts.symbol {
        let a = v3(&symbol.a);
        let wing: Vec<Vec3> = sphere::great_circle_arc(&symbol.a, &symbol.u, 0.45, 24)
            .iter()
            .map(v3)
            .collect();
        scene.polyline(&wing, palette::WING, 4.0);
        scene.dot(a, palette::NOSE, 13.0, false);
        scene.label(a, "A", palette::NOSE);
        if let Some(end) = wing.last() {
            scene.label(*end, "u", palette::WING);
        }
        // The nose direction from the c.g. to A, faint: A is where the roll axis meets S.
        scene.lines.push(Segment {
            a: Vec3::ZERO,
            b: a,
            color: with_alpha(palette::NOSE, 0.5),
            width: 1.5,
        });
    }
}

/// A plane in the 3-D views: its translucent patch, grid, horizon and ±Θ circles, the ray from
/// its centre of projection through A, and the projected symbol.
pub(super) fn add_plane_in_space(
    scene: &mut Scene,
    plane: Plane,
    symbol: &Symbol,
    input: &SceneInput,
    parts: Parts,
) {
    let hue = plane_hue(plane);
    let z = plane.height() as f32;
    let active = matches!(
        (plane, input.chart),
        (Plane::Nadir, Chart::Nadir) | (Plane::Zenith, Chart::Zenith)
    );
    if parts.planes {
        // Just beyond the plane (away from S), so its own lines are never behind the patch.
        let offset = if plane == Plane::Nadir { 0.002 } else { -0.002 };
        scene.translucent.push(MeshDraw {
            kind: MeshKind::Square,
            world_from_model: Mat4::from_translation(Vec3::new(0.0, 0.0, z + offset))
                * Mat4::from_scale(Vec3::new(
                    PLANE_EXTENT_3D as f32,
                    PLANE_EXTENT_3D as f32,
                    1.0,
                )),
            color: with_alpha(hue, if active { 0.22 } else { 0.10 }),
        });
        add_plane_lines(
            scene,
            plane,
            input,
            parts,
            &|p: Vector2<f64>| Vec3::new(p.x as f32, p.y as f32, z),
            1.0,
            PLANE_EXTENT_3D,
        );
    }
    let Some((at, wing)) = plane.symbol(symbol) else {
        return;
    };
    let on_plane = |p: Vector2<f64>| Vec3::new(p.x as f32, p.y as f32, z);
    let visible = at.norm() <= PLANE_EXTENT_3D;
    if parts.rays {
        let from = v3(&plane.centre_of_projection());
        let a = v3(&symbol.a);
        scene.lines.push(Segment {
            a: from,
            b: a,
            color: with_alpha(hue, 0.6),
            width: 1.5,
        });
        // Beyond A the ray runs on to A_n (or to the edge of the drawn plane).
        let end = if visible {
            on_plane(at)
        } else {
            let t = ((PLANE_EXTENT_3D * 1.6) / at.norm()).min(1.0) as f32;
            a + (on_plane(at) - a) * t
        };
        scene.lines.push(Segment {
            a,
            b: end,
            color: hue,
            width: 2.0,
        });
    }
    if parts.symbol && visible {
        add_glyph(scene, &at, &wing, hue, &on_plane, 0.16, false);
        scene.label(
            on_plane(at),
            if plane == Plane::Nadir { "A_n" } else { "A_z" },
            hue,
        );
        let tip = on_plane(at + wing * 0.16);
        scene.label(
            tip,
            if plane == Plane::Nadir { "u_n" } else { "u_z" },
            palette::WING,
        );
    }
}
