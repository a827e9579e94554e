//! Shared by the app's benchmarks (frame, paint): what egui is given for one frame of the app.

use eframe::egui;

/// The input of frame number `frame` of a `width` × `height` point screen, on a 60 Hz clock.
pub fn frame_input(frame: u64, width: f32, height: f32) -> egui::RawInput {
    egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(width, height),
        )),
        time: Some(frame as f64 / 60.0),
        ..Default::default()
    }
}
