//! One 3-D view in the UI: it takes its rectangle, turns the pointer and keys into camera moves
//! (a drag orbits, or slides a plane view like a map; the wheel or a pinch zooms; Shift+arrows
//! and PgUp/PgDn do the same from the keyboard; a double click resets the camera; in teach mode
//! a drag on the sphere moves the nose point A instead), queues its scene on the GPU atlas
//! ([`super::atlas`]) and draws the scene's labels with egui on top, so text is crisp at any
//! pixel ratio. The camera's geometry lives in [`crate::scene::camera`].

use eframe::egui;
use glam::Vec2;

use super::atlas::GpuViews;
use crate::scene::{Scene, View, ViewSettings, camera};

/// What the user did in a view this frame.
#[derive(Debug, Clone, Copy)]
pub struct ViewResponse {
    /// Teach mode: the nose point was dragged to (ψ, θ), radians.
    pub nose_to: Option<(f64, f64)>,
    /// Teach mode: turn the wing vector u (the bank φ) by this much, radians.
    pub turn_u: Option<f64>,
    pub hovered: bool,
    /// Where the view was drawn.
    pub rect: egui::Rect,
}

/// One view: allocates `size` points, orbits/zooms from the pointer, draws the scene and its
/// labels. `teach` lets a drag on S move the nose point.
#[allow(clippy::too_many_arguments)]
pub fn show(
    ui: &mut egui::Ui,
    gpu: Option<&mut GpuViews>,
    settings: &mut ViewSettings,
    build: impl Fn(&ViewSettings) -> Scene,
    size: egui::Vec2,
    teach: bool,
    caption: &str,
) -> ViewResponse {
    let (rect, response) = ui.allocate_exact_size(
        size.max(egui::vec2(16.0, 16.0)),
        egui::Sense::click_and_drag(),
    );
    let mut out = ViewResponse {
        nose_to: None,
        turn_u: None,
        hovered: response.hovered(),
        rect,
    };
    let ppp = ui.ctx().pixels_per_point();
    let px = (
        ((rect.width() * ppp).round() as u32).clamp(16, 4096),
        ((rect.height() * ppp).round() as u32).clamp(16, 4096),
    );
    let on_sphere = matches!(settings.view, View::Sphere | View::Overview);
    let mut orbit = settings
        .orbit
        .unwrap_or_else(|| ViewSettings::default_orbit(settings.view));

    let mut dragged_on_sphere = false;
    // Shift-drag or a right-button drag on S turns u about A; a plain drag moves A.
    let turning = response.dragged_by(egui::PointerButton::Secondary)
        || (response.dragged() && ui.input(|i| i.modifiers.shift));
    if teach && on_sphere && turning {
        out.turn_u = Some(response.drag_delta().x as f64 * 0.01);
        dragged_on_sphere = true;
    } else if teach
        && on_sphere
        && response.dragged()
        && let Some(pointer) = response.interact_pointer_pos()
    {
        // The camera before this frame's changes, to find where the pointer is on S.
        let scene = build(settings);
        let local = (pointer - rect.min) * ppp;
        let (origin, direction) =
            scene
                .camera
                .ray(Vec2::new(local.x, local.y), px.0 as f32, px.1 as f32);
        if let Some(hit) = camera::hit_sphere(origin, direction) {
            let a = hit.normalize();
            out.nose_to = Some((
                (a.y as f64).atan2(a.x as f64),
                (-a.z as f64).clamp(-1.0, 1.0).asin(),
            ));
            dragged_on_sphere = true;
        }
    }
    let on_plane = matches!(settings.view, View::Nadir | View::Zenith);
    if response.dragged() && !dragged_on_sphere {
        let d = response.drag_delta();
        orbit = orbit.dragged(on_plane, Vec2::new(d.x, d.y), rect.height());
        settings.orbit = Some(orbit);
    }
    if response.hovered() {
        // A finger on a touch control and one here are no pinch.
        let pinch_free = !super::touch_controls::holds_a_finger(ui.ctx());
        let (scroll, pinch) = ui.input(|i| {
            (
                i.smooth_scroll_delta.y,
                if pinch_free { i.zoom_delta() } else { 1.0 },
            )
        });
        if scroll != 0.0 || pinch != 1.0 {
            orbit = orbit.scrolled(scroll, pinch);
            settings.orbit = Some(orbit);
        }
        let (arrows, zoom, dt) = ui.input(|i| {
            let shift = i.modifiers.shift;
            let k = |key| shift && i.key_down(key);
            (
                (
                    k(egui::Key::ArrowLeft) as i32 - k(egui::Key::ArrowRight) as i32,
                    k(egui::Key::ArrowUp) as i32 - k(egui::Key::ArrowDown) as i32,
                ),
                i.key_down(egui::Key::PageDown) as i32 - i.key_down(egui::Key::PageUp) as i32,
                i.stable_dt.min(0.1),
            )
        });
        if arrows != (0, 0) || zoom != 0 {
            orbit = orbit.keyed(on_plane, arrows, zoom, dt);
            settings.orbit = Some(orbit);
        }
    }
    if response.double_clicked() {
        settings.orbit = None;
    }
    let mut scene = build(settings);
    // egui draws the labels; the scene goes to the GPU queue.
    let labels = std::mem::take(&mut scene.labels);
    let camera = scene.camera;

    let painter = ui.painter_at(rect);
    match gpu {
        Some(gpu) => gpu.draw(scene, px, &painter, rect),
        None => {
            painter.rect_filled(rect, 4.0, egui::Color32::from_rgb(20, 24, 32));
            painter.text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "no GPU renderer",
                egui::FontId::proportional(14.0),
                egui::Color32::LIGHT_GRAY,
            );
        }
    }
    for label in &labels {
        if let Some(p) = camera.to_pixels(label.anchor, px.0, px.1) {
            let pos = rect.min + egui::vec2(p.x, p.y) / ppp + egui::vec2(7.0, -7.0);
            let c = label.color;
            let color = egui::Color32::from_rgba_unmultiplied(
                (c[0] * 255.0) as u8,
                (c[1] * 255.0) as u8,
                (c[2] * 255.0) as u8,
                (c[3] * 255.0) as u8,
            );
            let font = egui::FontId::proportional(13.0);
            painter.text(
                pos + egui::vec2(1.0, 1.0),
                egui::Align2::LEFT_BOTTOM,
                &label.text,
                font.clone(),
                egui::Color32::from_black_alpha(200),
            );
            painter.text(pos, egui::Align2::LEFT_BOTTOM, &label.text, font, color);
        }
    }
    if !caption.is_empty() {
        // Bottom left: the top left is where the minimal UI's overlay sits.
        let galley_pos = rect.left_bottom() + egui::vec2(8.0, -6.0);
        painter.text(
            galley_pos + egui::vec2(1.0, 1.0),
            egui::Align2::LEFT_BOTTOM,
            caption,
            egui::FontId::proportional(13.0),
            egui::Color32::from_black_alpha(220),
        );
        painter.text(
            galley_pos,
            egui::Align2::LEFT_BOTTOM,
            caption,
            egui::FontId::proportional(13.0),
            egui::Color32::from_rgb(220, 226, 235),
        );
    }
    out
}
