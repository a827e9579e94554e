//! Cameras: how a view maps the world to its picture, the orbit a user drags, pans and zooms,
//! and the rays back from the picture into the world (for dragging A on S). Pure functions of
//! their inputs, so the widget that feeds them pointer and key events holds no geometry.

use glam::{Mat4, Vec2, Vec3};

use crate::sphere::{self, Plane};

use super::PLANE_EXTENT;

/// The world's up, −z in NED: Z is at the top of the picture.
pub(super) const UP: Vec3 = Vec3::new(0.0, 0.0, -1.0);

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

    /// The ray through a point of a `width` × `height` picture (pixels from the top left):
    /// its origin and unit direction, world frame. The inverse of [`Camera::to_pixels`].
    pub fn ray(&self, pixel: Vec2, width: f32, height: f32) -> (Vec3, Vec3) {
        let world_from_clip = self.clip_from_world(width / height).inverse();
        let ndc = Vec2::new(pixel.x / width * 2.0 - 1.0, 1.0 - pixel.y / height * 2.0);
        let near = world_from_clip.project_point3(ndc.extend(0.0));
        let far = world_from_clip.project_point3(ndc.extend(1.0));
        (near, (far - near).normalize())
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

    /// The zoom's range: from close up to six times the default distance or size.
    pub const ZOOM_LIMITS: (f32, f32) = (0.15, 6.0);
    /// How far the eye may rise above or sink below the view's centre, radians (short of the
    /// poles, where the camera's up vector would be undefined).
    pub const ELEVATION_LIMIT: f32 = 1.5;

    /// Turned by `azimuth` and raised by `elevation`, radians, within the elevation limit.
    pub fn turned(self, azimuth: f32, elevation: f32) -> Self {
        Self {
            azimuth: self.azimuth + azimuth,
            elevation: (self.elevation + elevation)
                .clamp(-Self::ELEVATION_LIMIT, Self::ELEVATION_LIMIT),
            ..self
        }
    }

    /// The zoom multiplied by `factor`, within its limits.
    pub fn zoomed(self, factor: f32) -> Self {
        let (near, far) = Self::ZOOM_LIMITS;
        Self {
            zoom: (self.zoom * factor).clamp(near, far),
            ..self
        }
    }

    /// After a pointer drag of `delta` points over a picture `height` points high. A plane view
    /// is a map (north up, east right) and slides under the pointer; any other view turns
    /// about its centre, 0.008 rad a point.
    pub fn dragged(self, on_plane: bool, delta: Vec2, height: f32) -> Self {
        if on_plane {
            let plane_units_per_point = 2.0 * self.plane_half_height() / height;
            self.panned(Vec2::new(delta.y, -delta.x) * plane_units_per_point)
        } else {
            self.turned(-delta.x * 0.008, delta.y * 0.008)
        }
    }

    /// After a wheel turn of `scroll` points and a pinch of ratio `pinch`.
    pub fn scrolled(self, scroll: f32, pinch: f32) -> Self {
        self.zoomed((-scroll * 0.002).exp() / pinch)
    }

    /// After keys held for `dt` seconds: `arrows` is (left − right, up − down) and `zoom` is
    /// (PgDn − PgUp), each −1, 0 or 1. A plane view's centre moves a third of its height a
    /// second; other views turn 1.5 rad a second; the zoom changes by e^1.5 a second.
    pub fn keyed(self, on_plane: bool, arrows: (i32, i32), zoom: i32, dt: f32) -> Self {
        let (across, up) = (arrows.0 as f32, arrows.1 as f32);
        let moved = if on_plane {
            let step = dt * self.plane_half_height() * 0.67;
            self.panned(Vec2::new(up, -across) * step)
        } else {
            self.turned(across * 1.5 * dt, up * 1.5 * dt)
        };
        moved.zoomed((zoom as f32 * 1.5 * dt).exp())
    }

    /// Moves a plane view's centre by `by` (north, east), kept within `PAN_LIMIT`.
    pub fn panned(self, by: Vec2) -> Self {
        Self {
            pan: (self.pan + by).clamp(Vec2::splat(-Self::PAN_LIMIT), Vec2::splat(Self::PAN_LIMIT)),
            ..self
        }
    }
}

/// A perspective camera on a sphere of `distance` (times the zoom) about `centre`.
pub(super) fn orbit_camera(centre: Vec3, distance: f32, orbit: Orbit) -> Camera {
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

/// A plane seen from above, as a map: north up, east right.
pub(super) fn plane_camera(plane: Plane, orbit: Orbit) -> Camera {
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

/// Where a ray first meets the sphere S (centre at the origin, radius ½), if it does.
pub fn hit_sphere(origin: Vec3, direction: Vec3) -> Option<Vec3> {
    let r = sphere::RADIUS as f32;
    let b = origin.dot(direction);
    let c = origin.length_squared() - r * r;
    let disc = b * b - c;
    (disc >= 0.0).then(|| origin + direction * (-b - disc.sqrt()))
}
