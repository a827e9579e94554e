//! A shared moment: the page options (docs/spec/interfaces.md, "Page options") that show this
//! moment of the live flight again in another page — the figure, where it was entered and how
//! far into it (flown again step for step, so the state is the same to the last bit), or
//! outside a figure the attitude; with the view, Θ, the hysteresis, the scheme, the aircraft and
//! the UI mode, paused there.

use super::{AppModel, Moment};
use crate::options::{AppView, UiMode};

/// The degrees that convert back to exactly `radians` (`Euler::from_degrees` and the entry's
/// heading convert with `to_radians`): `to_degrees` itself where that is exact, else the
/// nearest of its neighbours a few units in the last place away that is.
pub fn exact_degrees(radians: f64) -> f64 {
    let d = radians.to_degrees();
    let (mut up, mut down) = (d, d);
    for _ in 0..8 {
        if up.to_radians() == radians {
            return up;
        }
        if down.to_radians() == radians {
            return down;
        }
        up = up.next_up();
        down = down.next_down();
    }
    d
}

/// A number as a link shows it: the shortest text that reads back to the same f64.
fn exact(x: f64) -> String {
    // `{:?}` is that, with "-0.0" and "1e-7" kept as they are.
    let text = format!("{x:?}");
    text.strip_suffix(".0").map_or(text.clone(), str::to_string)
}

impl AppModel {
    /// The query (without `?`) of a link to this moment, for a page showing `view` with `ui`.
    pub fn moment_query(&self, view: AppView, ui: UiMode) -> String {
        let mut pairs: Vec<(&str, String)> = Vec::new();
        match self.moment() {
            Moment::Figure {
                figure,
                entry,
                steps,
                dt,
            } => {
                pairs.push(("maneuver", figure.name().to_string()));
                // Steps of dt: the page flies round(t / dt) of them, so four decimals are enough.
                let t = format!("{:.4}", steps as f64 * dt);
                let t = t.trim_end_matches('0').trim_end_matches('.').to_string();
                pairs.push(("t", if t.is_empty() { "0".into() } else { t }));
                pairs.push((
                    "entry",
                    [
                        exact_degrees(entry.heading),
                        entry.altitude,
                        entry.north,
                        entry.east,
                        entry.clock,
                    ]
                    .map(exact)
                    .join(","),
                ));
            }
            Moment::Attitude(euler) => {
                pairs.push((
                    "attitude",
                    [euler.psi, euler.theta, euler.phi]
                        .map(|a| exact(exact_degrees(a)))
                        .join(","),
                ));
            }
        }
        let s = self.settings();
        pairs.push(("view", view.name().to_string()));
        let speed = self.sim().time_scale();
        if speed != 1.0 {
            pairs.push(("speed", exact(speed)));
        }
        pairs.push(("threshold", exact(s.threshold_deg)));
        if s.hysteresis_deg != 0.0 {
            pairs.push(("hysteresis", exact(s.hysteresis_deg)));
        }
        pairs.push(("scheme", s.scheme.name().to_string()));
        pairs.push(("aircraft", s.aircraft.clone()));
        if ui != UiMode::Full {
            pairs.push(("ui", ui.name().to_string()));
        }
        pairs.push(("autoplay", "0".to_string()));
        pairs
            .iter()
            .map(|(k, v)| format!("{k}={}", v.replace(',', "%2C")))
            .collect::<Vec<_>>()
            .join("&")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app_model::Command;
    use crate::autopilot::Figure;
    use crate::options::AppOptions;

    fn open(query: &str) -> AppModel {
        let (options, notices) = AppOptions::from_query(query);
        assert!(notices.is_empty(), "{notices:?}");
        let (model, notices) = AppModel::new(&options);
        assert!(notices.is_empty(), "{notices:?}");
        model
    }

    #[test]
    fn degrees_that_convert_back_exactly() {
        for r in [0.1, 1.0, -2.5, std::f64::consts::PI, 1e-300, 0.3] {
            assert_eq!(exact_degrees(r).to_radians(), r);
        }
    }

    /// A hammerhead flown a while after some manual flying (so its entry is not the start's),
    /// then a link to the moment, opened: the same state to the last bit, the same clock.
    #[test]
    fn a_link_to_a_figure_flies_the_same_state_again() {
        let mut model = open("scheme=two-regime&threshold=50&hysteresis=2");
        for _ in 0..90 {
            model.advance(1.0 / 60.0);
        }
        model.fly_manual(
            crate::aircraft::ControlInputs {
                pitch: 0.0,
                roll: 0.3,
                yaw: 0.0,
                throttle: 0.0,
            },
            0.0,
        );
        for _ in 0..60 {
            model.advance(1.0 / 60.0);
        }
        model
            .execute(Command::StartFigure(Figure::Hammerhead))
            .unwrap();
        for _ in 0..400 {
            model.advance(1.0 / 60.0);
        }
        let query = model.moment_query(AppView::Overview, UiMode::Minimal);
        assert!(query.starts_with("maneuver=hammerhead&t="), "{query}");
        assert!(query.contains("&view=overview&threshold=50&hysteresis=2&scheme=two-regime"));
        let again = open(&query);
        assert!(again.paused());
        assert_eq!(again.sim().t(), model.sim().t());
        assert_eq!(again.sim().state(), model.sim().state());
        assert_eq!(again.readout().euler_deg, model.readout().euler_deg);
        assert_eq!(
            again.moment_query(AppView::Overview, UiMode::Minimal),
            query
        );
    }

    #[test]
    fn a_link_outside_a_figure_gives_the_attitude() {
        let model = open("attitude=15,89.9,35&view=zenith");
        let query = model.moment_query(AppView::Zenith, UiMode::Full);
        assert!(query.starts_with("attitude="), "{query}");
        assert!(!query.contains("maneuver"), "{query}");
        let again = open(&query);
        let (a, b) = (
            again.sim().state().attitude.to_euler(),
            model.sim().state().attitude.to_euler(),
        );
        for (x, y) in [(a.psi, b.psi), (a.theta, b.theta), (a.phi, b.phi)] {
            assert!((x - y).abs() < 1e-12, "{a:?} {b:?}");
        }
        assert_eq!(again.readout().chart, model.readout().chart);
    }
}
