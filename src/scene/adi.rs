//! The attitude indicator that is right at the vertical (`view=adi`): a primary flight
//! display's attitude ball drawn from the rotation itself, never from ψ θ φ.
//!
//! The ball is the sphere of directions around the aircraft seen from the cockpit: each
//! world-fixed line (the horizon, the circles of elevation every 10°, the meridians every 30°,
//! the zenith Z and the nadir N, the headings 0°, 90°, 180°, 270° on the horizon) is turned into
//! body axes, `b = Rᵀ d`, and drawn by the azimuthal equidistant projection about the nose:
//! a direction at angle α from the nose lies α / [`VISIBLE`] of the ball's radius from the centre,
//! toward `(b_y, −b_z)` (right wing to the right, the canopy up). Every drawn point is a
//! continuous function of R, so the picture moves smoothly through θ = ±90°, where a classic
//! indicator's pitch ladder and heading tape flip: nose-up, the circles of elevation become rings
//! around Z at the centre, and the headings stand on the horizon around them.
//!
//! The pitch ladder's bars sit where each circle of elevation crosses the aircraft's plane of
//! symmetry (body x–z), both crossings where seen, so neither jumps as the nose passes over the
//! top. The roll pointer on the arc shows the held chart's roll angle: φ in the Euler chart, and
//! near the vertical the roll about the vertical, δ in the zenith chart or σ in the nadir chart,
//! which stay continuous through ±90° where φ is undefined; the chart is named beneath, and near
//! the vertical an inset shows the nose on the chart's plane (A_z or A_n with its wing ray u).

use glam::Vec3;
use nalgebra::{Matrix3, Vector2, Vector3};

use crate::attitude::{Attitude, Chart, Quaternion};
use crate::sphere::{Plane, Symbol};

use super::SceneInput;
use super::camera::{Orbit, plane_camera};
use super::model::{Scene, Segment};
use super::palette::{self, Color, chart_color, plane_hue, with_alpha};
use super::plane_view::add_glyph;
use super::view::Parts;

/// The angle from the nose at the ball's edge: 50°.
pub const VISIBLE: f64 = 50.0 * std::f64::consts::PI / 180.0;

/// The ball's circles of elevation, degrees (the horizon is 0).
pub const LADDER_DEG: [i32; 17] = [
    -80, -70, -60, -50, -40, -30, -20, -10, 0, 10, 20, 30, 40, 50, 60, 70, 80,
];

/// Azimuths sampled along a circle of elevation, degrees apart.
const RING_STEP_DEG: usize = 2;

/// Half a ladder bar's length along its circle, as an angle seen from the centre of S.
const BAR_HALF: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// One point of the picture: its place on the ball (radius 1 at the edge), x right, y up.
pub type Point = Vector2<f64>;

/// A bar of the pitch ladder.
#[derive(Debug, Clone, PartialEq)]
pub struct Bar {
    /// Its circle of elevation, degrees.
    pub elevation_deg: i32,
    /// Which of the two crossings with the plane of symmetry: +1 or −1.
    pub side: i8,
    /// Where it crosses, and its two ends (each `None` where off the ball).
    pub centre: Point,
    pub ends: [Option<Point>; 2],
}

/// A named point on the ball: "Z", "N", and the headings "0°", "90°", "180°", "270°".
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    pub name: &'static str,
    pub at: Point,
}

/// The roll angle on the arc: the held chart's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Roll {
    /// The chart whose angle it is.
    pub chart: Chart,
    /// "φ", "δ" or "σ".
    pub symbol: &'static str,
    /// Radians, wrapped to (−π, π].
    pub angle: f64,
}

/// The nose on the held chart's plane, near the vertical.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inset {
    pub plane: Plane,
    /// A_n or A_z on the plane (the horizon is the unit circle).
    pub at: Vector2<f64>,
    /// The wing ray u there.
    pub wing: Vector2<f64>,
    /// The radius of ±Θ on this plane.
    pub threshold_radius: f64,
}

/// The whole picture, as data: what the view draws and what the tests hold to continuity.
#[derive(Debug, Clone, PartialEq)]
pub struct AdiPicture {
    /// Each circle of elevation (degrees) as its sampled points, `None` off the ball; sample k
    /// is at azimuth k · 2°.
    pub rings: Vec<(i32, Vec<Option<Point>>)>,
    /// The meridians every 30° of azimuth, sampled every 5° of elevation from −85° to 85°.
    pub meridians: Vec<(i32, Vec<Option<Point>>)>,
    pub bars: Vec<Bar>,
    pub marks: Vec<Mark>,
    pub roll: Roll,
    pub inset: Option<Inset>,
}

/// A world direction at `elevation` and `azimuth` (radians), NED.
fn direction(elevation: f64, azimuth: f64) -> Vector3<f64> {
    Vector3::new(
        elevation.cos() * azimuth.cos(),
        elevation.cos() * azimuth.sin(),
        -elevation.sin(),
    )
}

/// Where world direction `d` lands on the ball, or `None` beyond [`VISIBLE`] from the nose.
pub fn project(body_from_earth: &Matrix3<f64>, d: &Vector3<f64>) -> Option<Point> {
    let b = body_from_earth * d;
    let across = (b.y * b.y + b.z * b.z).sqrt();
    let alpha = across.atan2(b.x);
    if alpha > VISIBLE {
        return None;
    }
    if across == 0.0 {
        return Some(Point::zeros());
    }
    let r = alpha / VISIBLE;
    Some(Point::new(b.y / across * r, -b.z / across * r))
}

/// The picture of attitude `earth_from_body` held in `chart`, with threshold Θ (radians).
pub fn picture(earth_from_body: &Matrix3<f64>, chart: Chart, threshold: f64) -> AdiPicture {
    let body_from_earth = earth_from_body.transpose();
    let on_ball = |d: Vector3<f64>| project(&body_from_earth, &d);
    let rings = LADDER_DEG
        .iter()
        .map(|&deg| {
            let el = f64::from(deg).to_radians();
            let points = (0..360 / RING_STEP_DEG)
                .map(|k| on_ball(direction(el, ((k * RING_STEP_DEG) as f64).to_radians())))
                .collect();
            (deg, points)
        })
        .collect();
    let meridians = (0..12)
        .map(|m| {
            let az = f64::from(m * 30).to_radians();
            let points = (-17..=17)
                .map(|k| on_ball(direction(f64::from(k * 5).to_radians(), az)))
                .collect();
            (m * 30, points)
        })
        .collect();
    // The plane of symmetry's normal, the right wing, in world axes.
    let wing = earth_from_body.column(1).into_owned();
    let mut bars = Vec::new();
    for &deg in LADDER_DEG.iter().filter(|&&d| d != 0) {
        let el = f64::from(deg).to_radians();
        // d(az) · wing = 0: A cos az + B sin az = C.
        let (a, b, c) = (el.cos() * wing.x, el.cos() * wing.y, el.sin() * wing.z);
        let rho = a.hypot(b);
        if rho <= c.abs() || rho == 0.0 {
            continue;
        }
        let base = b.atan2(a);
        let spread = (c / rho).acos();
        for side in [1i8, -1] {
            let az = base + f64::from(side) * spread;
            let Some(centre) = on_ball(direction(el, az)) else {
                continue;
            };
            let half = BAR_HALF / el.cos();
            bars.push(Bar {
                elevation_deg: deg,
                side,
                centre,
                ends: [
                    on_ball(direction(el, az - half)),
                    on_ball(direction(el, az + half)),
                ],
            });
        }
    }
    let mut marks = Vec::new();
    for (name, d) in [
        ("Z", Vector3::new(0.0, 0.0, -1.0)),
        ("N", Vector3::new(0.0, 0.0, 1.0)),
        ("0°", direction(0.0, 0.0)),
        ("90°", direction(0.0, std::f64::consts::FRAC_PI_2)),
        ("180°", direction(0.0, std::f64::consts::PI)),
        ("270°", direction(0.0, -std::f64::consts::FRAC_PI_2)),
    ] {
        if let Some(at) = on_ball(d) {
            marks.push(Mark { name, at });
        }
    }
    let q = Quaternion::from_matrix(earth_from_body);
    let r = Attitude::Quaternion(q).representations();
    let roll = match (chart, r.zenith, r.nadir) {
        (Chart::Zenith, Some(z), _) => Roll {
            chart,
            symbol: "δ",
            angle: z.delta,
        },
        (Chart::Nadir, _, Some(n)) => Roll {
            chart,
            symbol: "σ",
            angle: n.sigma,
        },
        _ => Roll {
            chart: Chart::Euler,
            symbol: "φ",
            angle: r.euler.phi,
        },
    };
    let roll = Roll {
        angle: crate::attitude::angle::wrap_pi(roll.angle),
        ..roll
    };
    let inset = match chart {
        Chart::Zenith | Chart::Nadir => {
            let plane = if chart == Chart::Zenith {
                Plane::Zenith
            } else {
                Plane::Nadir
            };
            let theta = if chart == Chart::Zenith {
                threshold
            } else {
                -threshold
            };
            plane
                .symbol(&Symbol::from_matrix(earth_from_body))
                .map(|(at, wing)| Inset {
                    plane,
                    at,
                    wing,
                    threshold_radius: plane.latitude_radius(theta),
                })
        }
        _ => None,
    };
    AdiPicture {
        rings,
        meridians,
        bars,
        marks,
        roll,
        inset,
    }
}

/// The sky's circles and the ground's.
const SKY: Color = [0.35, 0.62, 0.95, 0.75];
const GROUND: Color = [0.72, 0.50, 0.28, 0.75];
/// The fixed aircraft symbol.
const SYMBOL: Color = [1.0, 0.86, 0.20, 1.0];

/// Where the inset's centre is, and its radius for the plane's horizon.
const INSET_CENTRE: [f64; 2] = [1.55, -0.78];
const INSET_RADIUS: f64 = 0.22;

/// The attitude indicator's frame.
pub(super) fn adi_view(input: &SceneInput, parts: Parts) -> Scene {
    let picture = picture(&input.earth_from_body, input.chart, input.threshold);
    let orbit = Orbit {
        azimuth: 0.0,
        elevation: 90f32.to_radians(),
        zoom: 1.0,
        pan: glam::Vec2::ZERO,
    };
    let mut camera = plane_camera(Plane::Zenith, orbit);
    camera.projection = super::camera::Projection::Orthographic { half_height: 1.3 };
    let mut scene = Scene::new(camera);
    let z = Plane::Zenith.height() as f32;
    // The picture's x (right) is east and its y (up) north on the camera's map.
    let to_world = |p: Point| Vec3::new(p.y as f32, p.x as f32, z);
    let polyline =
        |scene: &mut Scene, points: &[Option<Point>], color: Color, width: f32, closed: bool| {
            let n = points.len();
            let pairs = if closed { n } else { n.saturating_sub(1) };
            for k in 0..pairs {
                if let (Some(a), Some(b)) = (points[k], points[(k + 1) % n]) {
                    scene.lines.push(Segment {
                        a: to_world(a),
                        b: to_world(b),
                        color,
                        width,
                    });
                }
            }
        };
    // The ball's rim.
    let rim: Vec<Option<Point>> = (0..=120)
        .map(|k| {
            let a = f64::from(k) * std::f64::consts::TAU / 120.0;
            Some(Point::new(a.cos(), a.sin()))
        })
        .collect();
    // The parts a user can switch off: the grid is the ball (its rim, meridians and circles of
    // elevation with the ladder), the poles its marks, the aircraft the fixed symbol, the axes
    // the roll arc, the planes the chart's name and its inset.
    if parts.grid {
        polyline(&mut scene, &rim, with_alpha(palette::GRID, 1.4), 1.5, false);
        for (_, points) in &picture.meridians {
            polyline(&mut scene, points, palette::GRID, 1.0, false);
        }
        add_ball(&mut scene, &picture, &to_world, &polyline);
    }
    if parts.poles {
        for mark in &picture.marks {
            let color = match mark.name {
                "Z" => palette::ZENITH,
                "N" => palette::NADIR,
                _ => palette::HORIZON,
            };
            scene.dot(to_world(mark.at), color, 7.0, true);
            scene.label(to_world(mark.at), mark.name, color);
        }
    }
    if parts.aircraft {
        add_symbol(&mut scene, &to_world);
    }
    if parts.axes {
        add_roll_arc(&mut scene, &picture.roll, &to_world);
    }
    if parts.planes {
        scene.label(
            to_world(Point::new(0.0, -1.2)),
            &picture.roll.chart.name().to_uppercase(),
            chart_color(picture.roll.chart),
        );
        if let Some(inset) = picture.inset {
            add_inset(&mut scene, &inset, &to_world);
        }
    }
    scene
}

/// A polyline of the ball's points, drawn where both ends of a piece are on the ball.
type BallLine<'a> = dyn Fn(&mut Scene, &[Option<Point>], Color, f32, bool) + 'a;

/// The circles of elevation, the horizon and the ladder's bars and numbers.
fn add_ball(
    scene: &mut Scene,
    picture: &AdiPicture,
    to_world: &dyn Fn(Point) -> Vec3,
    polyline: &BallLine<'_>,
) {
    for (deg, points) in &picture.rings {
        let (color, width) = match deg.signum() {
            0 => (palette::HORIZON, 3.5),
            1 => (SKY, 1.2),
            _ => (GROUND, 1.2),
        };
        polyline(scene, points, color, width, true);
    }
    for bar in &picture.bars {
        let color = if bar.elevation_deg > 0 {
            palette::HORIZON
        } else {
            GROUND
        };
        if let [Some(a), Some(b)] = bar.ends {
            scene.lines.push(Segment {
                a: to_world(a),
                b: to_world(b),
                color,
                width: 2.5,
            });
            let end = if a.x > b.x { a } else { b };
            let text = format!("{}", bar.elevation_deg).replace('-', "−");
            scene.label(
                to_world(end + (end - bar.centre).normalize() * 0.04),
                &text,
                color,
            );
        }
    }
}

/// The fixed aircraft: wings either side of the centre, a dot at the nose.
fn add_symbol(scene: &mut Scene, to_world: &dyn Fn(Point) -> Vec3) {
    for (a, b) in [
        ((-0.42, 0.0), (-0.14, 0.0)),
        ((-0.14, 0.0), (-0.07, -0.07)),
        ((0.14, 0.0), (0.42, 0.0)),
        ((0.14, 0.0), (0.07, -0.07)),
    ] {
        scene.overlay.push(Segment {
            a: to_world(Point::new(a.0, a.1)),
            b: to_world(Point::new(b.0, b.1)),
            color: SYMBOL,
            width: 4.0,
        });
    }
    scene.dot(to_world(Point::zeros()), SYMBOL, 8.0, true);
}

/// The arc above the ball, ticks every 10° to ±30° and at ±45°, ±60°, and the pointer at the
/// held chart's roll angle, named.
fn add_roll_arc(scene: &mut Scene, roll: &Roll, to_world: &dyn Fn(Point) -> Vec3) {
    let at = |angle: f64, r: f64| Point::new(r * angle.sin(), r * angle.cos());
    let arc: Vec<Vec3> = (-60..=60)
        .map(|d| to_world(at(f64::from(d).to_radians(), 1.08)))
        .collect();
    scene.polyline(&arc, palette::HORIZON, 1.5);
    for d in [-60, -45, -30, -20, -10, 0, 10, 20, 30, 45, 60] {
        let a = f64::from(d).to_radians();
        let long = if d % 30 == 0 { 0.07 } else { 0.04 };
        scene.lines.push(Segment {
            a: to_world(at(a, 1.08)),
            b: to_world(at(a, 1.08 + long)),
            color: palette::HORIZON,
            width: 1.5,
        });
    }
    let color = chart_color(roll.chart);
    // The pointer turns with the sky, the other way from the roll: a triangle under the arc,
    // clamped to its ends.
    let a = (-roll.angle).clamp(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
    let tip = at(a, 1.07);
    let left = at(a - 0.05, 1.0);
    let right = at(a + 0.05, 1.0);
    for (p, q) in [(tip, left), (left, right), (right, tip)] {
        scene.overlay.push(Segment {
            a: to_world(p),
            b: to_world(q),
            color,
            width: 3.0,
        });
    }
    scene.label(
        to_world(Point::new(-1.75, 1.1)),
        &format!("{} {:+.1}°", roll.symbol, roll.angle.to_degrees()),
        color,
    );
}

/// The held chart's plane beside the ball: its horizon, the circle of ±Θ, and the nose there
/// with its wing ray.
fn add_inset(scene: &mut Scene, inset: &Inset, to_world: &dyn Fn(Point) -> Vec3) {
    let centre = Point::new(INSET_CENTRE[0], INSET_CENTRE[1]);
    let hue = plane_hue(inset.plane);
    let place = |p: Vector2<f64>| {
        // The plane as a map, north up and east right.
        centre + Point::new(p.y, p.x) * INSET_RADIUS
    };
    for (r, color, width) in [
        (1.0, palette::HORIZON, 1.5),
        (inset.threshold_radius, hue, 1.5),
    ] {
        let circle: Vec<Vec3> = (0..=64)
            .map(|k| {
                let a = f64::from(k) * std::f64::consts::TAU / 64.0;
                to_world(place(Vector2::new(r * a.cos(), r * a.sin())))
            })
            .collect();
        scene.polyline(&circle, color, width);
    }
    let inside = inset.at.norm() <= 1.5;
    if inside {
        let world = |p: Vector2<f64>| to_world(place(p));
        add_glyph(scene, &inset.at, &inset.wing, hue, &world, 0.35, true);
        scene.dot(world(inset.at), palette::NOSE, 7.0, true);
    }
    scene.label(
        to_world(centre + Point::new(0.0, -INSET_RADIUS * 1.35)),
        if inset.plane == Plane::Zenith {
            "A_z on p_z"
        } else {
            "A_n on p_n"
        },
        hue,
    );
}
