//! What to draw in one frame, and nothing else: a plain description (glam f32) built from the
//! attitude (and flight) state and the view settings. It is the only thing the renderer reads.
//!
//! World coordinates are Earth NED with the origin at the centre of S (the c.g.), lengths in
//! diameters of S; cameras use −z (up) as their up vector, so Z is at the top of the picture.

use std::sync::OnceLock;

use glam::{Mat3, Mat4, Vec2, Vec3};
use nalgebra::{Matrix3, Vector2, Vector3};

use crate::attitude::Chart;
use crate::sphere::{self, Plane, Symbol};

/// RGBA, linear 0–1 components with straight alpha.
pub type Color = [f32; 4];

/// The palette: one hue for everything nadir, another for everything zenith.
pub mod palette {
    use super::Color;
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
}

fn with_alpha(c: Color, a: f32) -> Color {
    [c[0], c[1], c[2], c[3] * a]
}

/// How the camera maps the world to the picture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Projection {
    /// Vertical field of view, radians.
    Perspective { fov_y: f32 },
    /// Half the visible height, world units.
    Orthographic { half_height: f32 },
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub eye: Vec3,
    pub target: Vec3,
    pub up: Vec3,
    pub projection: Projection,
    pub near: f32,
    pub far: f32,
}

impl Camera {
    /// clip_from_world for a picture of `aspect` = width / height (wgpu depth 0…1).
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        let view = Mat4::look_at_rh(self.eye, self.target, self.up);
        let projection = match self.projection {
            Projection::Perspective { fov_y } => {
                Mat4::perspective_rh(fov_y, aspect, self.near, self.far)
            }
            Projection::Orthographic { half_height } => {
                let half_width = half_height * aspect;
                Mat4::orthographic_rh(
                    -half_width,
                    half_width,
                    -half_height,
                    half_height,
                    self.near,
                    self.far,
                )
            }
        };
        projection * view
    }

    /// Where a world point lands in a `width` × `height` picture, in pixels from the top left;
    /// `None` behind the camera.
    pub fn to_pixels(&self, world: Vec3, width: u32, height: u32) -> Option<Vec2> {
        let clip = self.clip_from_world(width as f32 / height as f32) * world.extend(1.0);
        (clip.w > 0.0).then(|| {
            let ndc = clip.truncate() / clip.w;
            Vec2::new(
                (ndc.x + 1.0) * 0.5 * width as f32,
                (1.0 - ndc.y) * 0.5 * height as f32,
            )
        })
    }
}

/// A straight line with round caps; a zero-length one is a dot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub a: Vec3,
    pub b: Vec3,
    pub color: Color,
    /// Width in pixels of a 720-pixel-high picture (scaled with the picture).
    pub width: f32,
}

/// The meshes the renderer knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MeshKind {
    /// The unit sphere (scale it to S).
    Sphere,
    /// The square [−1, 1]² in the x–y plane at z = 0.
    Square,
    /// The aerobatic monoplane, body axes FRD, metres.
    Aircraft,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshDraw {
    pub kind: MeshKind,
    pub world_from_model: Mat4,
    pub color: Color,
}

/// Text the user interface may draw at a projected anchor.
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    pub anchor: Vec3,
    pub text: String,
    pub color: Color,
}

/// One frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub camera: Camera,
    pub clear: Color,
    /// Lit, opaque meshes.
    pub opaque: Vec<MeshDraw>,
    /// Depth-tested lines and dots.
    pub lines: Vec<Segment>,
    /// Lit, translucent meshes drawn over the lines (they dim what lies behind them).
    pub translucent: Vec<MeshDraw>,
    /// Lines and dots drawn last, on top of everything.
    pub overlay: Vec<Segment>,
    pub labels: Vec<Label>,
    /// Whether the renderer draws the labels itself (offscreen pictures); a user interface that
    /// draws text turns this off and places `labels` at their projected anchors.
    pub draw_labels: bool,
}

/// The segments joining `points` in turn.
fn polyline_segments(
    points: &[Vec3],
    color: Color,
    width: f32,
) -> impl Iterator<Item = Segment> + '_ {
    points.windows(2).map(move |w| Segment {
        a: w[0],
        b: w[1],
        color,
        width,
    })
}

impl Scene {
    fn new(camera: Camera) -> Self {
        Self {
            camera,
            draw_labels: true,
            clear: palette::BACKGROUND,
            opaque: Vec::new(),
            lines: Vec::new(),
            translucent: Vec::new(),
            overlay: Vec::new(),
            labels: Vec::new(),
        }
    }

    fn polyline(&mut self, points: &[Vec3], color: Color, width: f32) {
        self.lines.extend(polyline_segments(points, color, width));
    }

    fn dashed(&mut self, points: &[Vec3], color: Color, width: f32) {
        for w in points.windows(2).step_by(2) {
            self.lines.push(Segment {
                a: w[0],
                b: w[1],
                color,
                width,
            });
        }
    }

    fn dot(&mut self, at: Vec3, color: Color, width: f32, on_top: bool) {
        let dot = Segment {
            a: at,
            b: at,
            color,
            width,
        };
        if on_top {
            self.overlay.push(dot);
        } else {
            self.lines.push(dot);
        }
    }

    fn label(&mut self, anchor: Vec3, text: &str, color: Color) {
        self.labels.push(Label {
            anchor,
            text: text.to_string(),
            color,
        });
    }
}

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
}

impl View {
    pub const ALL: [View; 6] = [
        View::Sphere,
        View::Nadir,
        View::Zenith,
        View::Aircraft,
        View::Overview,
        View::Flight,
    ];

    pub const fn name(self) -> &'static str {
        match self {
            View::Sphere => "sphere",
            View::Nadir => "nadir",
            View::Zenith => "zenith",
            View::Aircraft => "aircraft",
            View::Overview => "overview",
            View::Flight => "flight",
        }
    }
}

impl std::str::FromStr for View {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        View::ALL
            .into_iter()
            .find(|v| v.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown view '{s}' (valid: {})",
                    View::ALL.map(View::name).join(", ")
                )
            })
    }
}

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

/// Where the camera looks from: an orbit about the view's centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orbit {
    /// Bearing of the eye from the centre, radians from north toward east.
    pub azimuth: f32,
    /// Elevation of the eye above the horizontal, radians.
    pub elevation: f32,
    /// Multiplies the view's default distance (or visible size for the planes).
    pub zoom: f32,
    /// The plane views only: the point of the plane at the picture's centre, (north, east) in
    /// plane units, so a student can look at A where it has run far from the origin.
    pub pan: Vec2,
}

impl Orbit {
    /// How far a plane view may be panned: as far as A is drawn on the plane (`PLANE_EXTENT`);
    /// farther out there is only the grid.
    pub const PAN_LIMIT: f32 = PLANE_EXTENT as f32;

    /// Half the height of a plane view's picture, in plane units.
    pub fn plane_half_height(self) -> f32 {
        1.9 * self.zoom
    }

    /// Moves a plane view's centre by `by` (north, east), kept within `PAN_LIMIT`.
    pub fn panned(self, by: Vec2) -> Self {
        Self {
            pan: (self.pan + by).clamp(Vec2::splat(-Self::PAN_LIMIT), Vec2::splat(Self::PAN_LIMIT)),
            ..self
        }
    }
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
            View::Nadir | View::Zenith => Orbit {
                azimuth: 0.0,
                elevation: 90f32.to_radians(),
                zoom: 1.0,
                pan: Vec2::ZERO,
            },
        }
    }
}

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

fn v3(p: &Vector3<f64>) -> Vec3 {
    Vec3::new(p.x as f32, p.y as f32, p.z as f32)
}

const UP: Vec3 = Vec3::new(0.0, 0.0, -1.0);
/// How far the planes are drawn in their own views, in plane units (the horizon is the unit
/// circle).
pub const PLANE_EXTENT: f64 = 2.5;
/// How far the grid of a plane view runs: past the picture's edges at 16:9 and the default zoom
/// however far the view is panned (`Orbit::PAN_LIMIT` + 1.9 × 16/9 < 6).
pub const PLANE_EXTENT_VIEW: f64 = 6.0;
/// How far the planes are drawn in the 3-D views.
pub const PLANE_EXTENT_3D: f64 = 1.5;

fn orbit_camera(centre: Vec3, distance: f32, orbit: Orbit) -> Camera {
    let (sa, ca) = orbit.azimuth.sin_cos();
    let (se, ce) = orbit.elevation.sin_cos();
    let eye = centre + Vec3::new(ca * ce, sa * ce, -se) * distance * orbit.zoom;
    Camera {
        eye,
        target: centre,
        up: UP,
        projection: Projection::Perspective {
            fov_y: 32f32.to_radians(),
        },
        near: 0.05,
        far: 200.0,
    }
}

fn plane_camera(plane: Plane, orbit: Orbit) -> Camera {
    let height = plane.height() as f32;
    let (north, east) = (orbit.pan.x, orbit.pan.y);
    Camera {
        eye: Vec3::new(north, east, height - 10.0),
        target: Vec3::new(north, east, height),
        // North is up in the picture, east to the right: a map.
        up: Vec3::new(1.0, 0.0, 0.0),
        projection: Projection::Orthographic {
            half_height: orbit.plane_half_height(),
        },
        near: 0.1,
        far: 50.0,
    }
}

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

fn plane_hue(plane: Plane) -> Color {
    match plane {
        Plane::Nadir => palette::NADIR,
        Plane::Zenith => palette::ZENITH,
    }
}

/// S: its translucent surface, the latitude/longitude grid, the horizon and ±Θ circles, the
/// poles, and the symbol (A, u) with the projection rays.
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

fn add_sphere(scene: &mut Scene, symbol: &Symbol, input: &SceneInput, parts: Parts) {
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
fn add_plane_in_space(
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

/// The lines of a plane: grid, horizon (unit circle), ±Θ circles and the trail.
fn add_plane_lines(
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
fn add_glyph(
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

fn plane_view(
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

/// Sky and ground colours of the flight view.
const SKY: Color = [0.36, 0.55, 0.78, 1.0];
const GROUND: Color = [0.22, 0.30, 0.20, 1.0];
const GROUND_GRID: Color = [0.55, 0.62, 0.50, 0.45];

/// The flight view. World coordinates are NED metres relative to the aircraft (so f32 keeps
/// centimetres wherever it flies); the ground is z = 0 in NED.
fn flight_view(input: &SceneInput, parts: Parts, orbit: Orbit) -> Scene {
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
fn add_aircraft(scene: &mut Scene, earth_from_body: &Matrix3<f64>, scale: f32, axes: bool) {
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

/// The colour of a chart, as the views use it.
pub fn chart_color(chart: Chart) -> Color {
    match chart {
        Chart::Nadir => palette::NADIR,
        Chart::Zenith => palette::ZENITH,
        Chart::Euler | Chart::Quaternion => palette::EULER,
    }
}
