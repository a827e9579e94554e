//! The Lessons panel: the app's own lessons and a page's exercises (`goals=`), each a chain of
//! goals checked against the live state ([`crate::app_model::lessons`]); the goal at hand with its hint,
//! and a check mark on every goal done.

use eframe::egui::{self, Color32, RichText};

use super::Workbench;
use crate::app_model::{AppModel, Command};

pub fn lessons_panel(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    let lessons = model.lessons();
    let chosen = lessons.followed();
    let mut choice = chosen;
    egui::ComboBox::from_id_salt("lesson")
        .selected_text(chosen.map_or("none", |i| lessons.list()[i].title.as_str()))
        .show_ui(ui, |ui| {
            ui.selectable_value(&mut choice, None, "none");
            for (i, lesson) in lessons.list().iter().enumerate() {
                ui.selectable_value(&mut choice, Some(i), &lesson.title);
            }
        });
    if choice != chosen {
        bench.send(Command::FollowLesson(choice));
    }
    let Some(lesson) = lessons.followed_lesson() else {
        ui.label(RichText::new("Exercises that check themselves: choose one.").small());
        return;
    };
    let current = lesson.current();
    for (i, goal) in lesson.goals.iter().enumerate() {
        let (mark, colour) = if lesson.is_done(i) {
            ("✔", Color32::from_rgb(120, 220, 140))
        } else if Some(i) == current {
            ("▶", Color32::from_rgb(255, 210, 120))
        } else if lesson.is_open(i) {
            ("○", Color32::from_gray(200))
        } else {
            ("·", Color32::from_gray(120))
        };
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(mark).color(colour));
            let text = RichText::new(&goal.prompt).color(if lesson.is_open(i) {
                Color32::from_gray(230)
            } else {
                Color32::from_gray(130)
            });
            let label = ui.label(text);
            if let Some(hint) = goal.hint.as_ref().filter(|_| Some(i) == current) {
                label.on_hover_text(hint);
            }
        });
        if Some(i) == current
            && let Some(hint) = &goal.hint
        {
            ui.label(RichText::new(format!("hint: {hint}")).small().italics());
        }
    }
    ui.horizontal(|ui| {
        ui.label(format!(
            "{} of {} done",
            lesson.done_count(),
            lesson.goals.len()
        ));
        if ui.button("Start again").clicked() {
            bench.send(Command::RestartLesson);
        }
    });
}
