//! The clock: pause, single step, time scale, and the scrubber back through the history.

use eframe::egui;

use super::Workbench;
use crate::app_model::{AppModel, Command};

/// Play / Pause (Space).
pub fn play_pause(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    let paused = model.paused();
    let r = ui
        .button(if paused { "Play" } else { "Pause" })
        .on_hover_text("Space");
    bench.record_rect("play", r.rect);
    if r.clicked() {
        bench.send(if paused {
            Command::Play
        } else {
            Command::Pause
        });
    }
}

/// Starts a new row of a wrapping bar when less than `width` points are left on this one: a
/// slider with its label is laid out as one group, which the bar cannot wrap by itself.
fn room_for(ui: &mut egui::Ui, width: f32) {
    if ui.available_size_before_wrap().x < width {
        ui.end_row();
    }
}

pub fn time_bar(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    if model.replay().is_some() {
        return replay_bar(ui, model, bench);
    }
    play_pause(ui, model, bench);
    let paused = model.paused();
    if ui
        .add_enabled(paused, egui::Button::new("Step"))
        .on_hover_text("One step of 1/240 s (N)")
        .clicked()
    {
        bench.send(Command::SingleStep);
    }
    let mut scale = model.sim().time_scale();
    room_for(ui, 200.0);
    // Short sliders: the top bar keeps to one row at 1280 points with a pad's name in it.
    ui.spacing_mut().slider_width = 64.0;
    if ui
        .add(
            egui::Slider::new(&mut scale, 0.1..=4.0)
                .logarithmic(true)
                .suffix("×")
                .fixed_decimals(1),
        )
        .on_hover_text("Time scale: simulated seconds per second")
        .changed()
    {
        bench.send(Command::SetTimeScale(scale));
    }
    let len = model.sim().history().len();
    if len > 1 {
        let mut index = model.scrub().unwrap_or(len - 1);
        let first = model.sim().history().front().map_or(0.0, |s| s.t);
        room_for(ui, 200.0);
        ui.spacing_mut().slider_width = 60.0;
        let r = ui
            .add(
                egui::Slider::new(&mut index, 0..=len - 1)
                    .show_value(false)
                    .text(format!("t = {:.2} s", model.readout().t)),
            )
            .on_hover_text(format!(
                "Scrub back through the last {:.0} s; Play flies on from the moment shown",
                model.readout().t - first
            ));
        bench.record_rect("scrub", r.rect);
        if r.changed() {
            bench.send(Command::ScrubTo((index < len - 1).then_some(index)));
        }
        if model.scrub().is_some() && ui.button("Now").clicked() {
            bench.send(Command::ScrubTo(None));
        }
    }
}

/// The clock of a replayed log: play/pause, one sample on, the replay speed (up to ×64: an hour
/// in a minute), and the scrubber over the whole log.
fn replay_bar(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    use crate::app_model::replay::{MAX_REPLAY_SCALE, MIN_REPLAY_SCALE};
    let Some(replay) = model.replay() else {
        return;
    };
    play_pause(ui, model, bench);
    if ui
        .add_enabled(model.paused(), egui::Button::new("Step"))
        .on_hover_text("One logged sample on (N)")
        .clicked()
    {
        bench.send(Command::SingleStep);
    }
    let mut scale = replay.time_scale();
    room_for(ui, 200.0);
    ui.spacing_mut().slider_width = 64.0;
    if ui
        .add(
            egui::Slider::new(&mut scale, MIN_REPLAY_SCALE..=MAX_REPLAY_SCALE)
                .logarithmic(true)
                .suffix("×")
                .fixed_decimals(1),
        )
        .on_hover_text("Time scale: simulated seconds per second")
        .changed()
    {
        bench.send(Command::SetTimeScale(scale));
    }
    let duration = replay.log().duration();
    let mut t = replay.t();
    // A short one: the Log panel has the scrubber as wide as the panel.
    room_for(ui, 200.0);
    ui.spacing_mut().slider_width = 60.0;
    let r = ui
        .add(
            egui::Slider::new(&mut t, 0.0..=duration)
                .show_value(false)
                .text(format!("t = {:.2} s of {:.1} s", replay.t(), duration)),
        )
        .on_hover_text("Scrub through the whole log");
    bench.record_rect("scrub", r.rect);
    if r.changed() {
        bench.send(Command::SeekLog(t));
    }
}
