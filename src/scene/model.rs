//! The data model of one frame: what the renderer draws, and nothing about how.

use glam::{Mat4, Vec3};

use super::camera::Camera;
use super::palette::{self, Color};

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
pub(super) fn polyline_segments(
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
    pub(super) fn new(camera: Camera) -> Self {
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

    pub(super) fn polyline(&mut self, points: &[Vec3], color: Color, width: f32) {
        self.lines.extend(polyline_segments(points, color, width));
    }

    pub(super) fn dashed(&mut self, points: &[Vec3], color: Color, width: f32) {
        for w in points.windows(2).step_by(2) {
            self.lines.push(Segment {
                a: w[0],
                b: w[1],
                color,
                width,
            });
        }
    }

    pub(super) fn dot(&mut self, at: Vec3, color: Color, width: f32, on_top: bool) {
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

    pub(super) fn label(&mut self, anchor: Vec3, text: &str, color: Color) {
        self.labels.push(Label {
            anchor,
            text: text.to_string(),
            color,
        });
    }
}
