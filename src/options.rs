//! The options a page gives the app: the keys of the URL query (`index.html?maneuver=…`), of the
//! embed element's attributes and of the JS API's option object (docs/spec/interfaces.md).
//!
//! Parsing never fails: a bad value becomes a [`Notice`] that names it and the valid values, and
//! the option keeps its default, so the app always starts.

use crate::aircraft::builtin_names;
use crate::attitude::{Euler, Scheme, SwitchingConfig};
use crate::autopilot::Figure;
use crate::named_enum::{UnknownName, named_enum};
use crate::notice::Notice;
use crate::sim::FigureEntry;

/// The configurations a page can open (docs/spec/teaching.md: one per idea worth embedding).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AppView {
    /// The whole app: flight view, sphere, planes and panels.
    Full,
    Sphere,
    Nadir,
    Zenith,
    Overview,
    Flight,
    /// Plain Euler angles and the extended Euler angles side by side.
    Compare,
    /// The error against Θ.
    Threshold,
    /// The attitude indicator that stays right through the vertical.
    Adi,
}

named_enum!(AppView, "view", {
    Full => "full",
    Sphere => "sphere",
    Nadir => "nadir",
    Zenith => "zenith",
    Overview => "overview",
    Flight => "flight",
    Compare => "compare",
    Threshold => "threshold",
    Adi => "adi",
});

/// How much user interface surrounds the view.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UiMode {
    Full,
    Minimal,
    None,
}

named_enum!(UiMode, "ui mode", {
    Full => "full",
    Minimal => "minimal",
    None => "none",
});

/// Everything a page may set.
#[derive(Debug, Clone, PartialEq)]
pub struct AppOptions {
    pub maneuver: Option<Figure>,
    pub view: AppView,
    /// Θ, degrees.
    pub threshold_deg: f64,
    /// A starting attitude (ψ, θ, φ in degrees), instead of trimmed level flight.
    pub attitude: Option<Euler>,
    pub ui: UiMode,
    pub autoplay: bool,
    /// Simulated seconds per second of wall time, ×0.1–×4 (`speed=0.25`: the vertical in
    /// slow motion).
    pub speed: f64,
    pub aircraft: String,
    /// A flight log to replay at the start: a path natively, a URL in the browser (which the
    /// page's script fetches; the log never leaves the user's machine otherwise).
    pub log: Option<String>,
    /// How the attitude is integrated (three-regime unless set).
    pub scheme: Option<Scheme>,
    /// The switching hysteresis, degrees.
    pub hysteresis_deg: f64,
    /// Seconds into the figure (`maneuver`) to fly before showing it, paused there when
    /// `autoplay=0`: a shared link's moment.
    pub figure_time: Option<f64>,
    /// Where and when the figure was entered (heading, altitude, north, east, clock), instead of
    /// from the start of the flight.
    pub entry: Option<FigureEntry>,
    /// Exercises, as the goals' JSON (`goals='[…]'`): read where the lessons are made
    /// (`AppModel::new`).
    pub goals: Option<String>,
    /// One of the app's own lessons to follow from the start, by its id
    /// (`lesson=vertical-breaks-euler`), checked where the lessons are made (`AppModel::new`).
    pub lesson: Option<String>,
    /// A live vehicle to follow from the start (`live=udpin:0.0.0.0:14550`; in the browser a
    /// WebSocket, `live=ws://127.0.0.1:8765/mavlink`).
    pub live: Option<crate::live::LiveAddress>,
    /// The body frame a live vehicle is shown in (`frame=tailsitter`); chosen by its type
    /// unless set.
    pub frame: Option<crate::log::body_frame::BodyFrame>,
    /// The MAVLink system to follow on the live link (`system=2`); the first flight
    /// controller heard unless set.
    pub system: Option<u32>,
}

/// The speeds a page may ask for, times real time (the time panel's slider's range).
pub const SPEEDS: std::ops::RangeInclusive<f64> = 0.1..=4.0;

/// The longest `t` a link may ask the app to fly before it shows: 5 minutes of steps.
pub const MAX_FIGURE_TIME_S: f64 = 300.0;

impl Default for AppOptions {
    fn default() -> Self {
        Self {
            maneuver: None,
            view: AppView::Full,
            threshold_deg: SwitchingConfig::THRESHOLD_DEFAULT_DEG,
            attitude: None,
            ui: UiMode::Full,
            autoplay: true,
            speed: 1.0,
            aircraft: "extra300".into(),
            log: None,
            scheme: None,
            hysteresis_deg: 0.0,
            figure_time: None,
            entry: None,
            goals: None,
            lesson: None,
            live: None,
            frame: None,
            system: None,
        }
    }
}

/// The page's own sizes: taken (an embed's `width` and `height`) and left to the page.
pub const SIZE_KEYS: [&str; 2] = ["width", "height"];

/// The keys, in the order the documentation lists them.
pub const KEYS: [&str; 18] = [
    "maneuver",
    "view",
    "threshold",
    "attitude",
    "ui",
    "autoplay",
    "speed",
    "aircraft",
    "log",
    "scheme",
    "hysteresis",
    "t",
    "entry",
    "goals",
    "lesson",
    "live",
    "frame",
    "system",
];

/// The most notices one set of options gives; more are folded into the last.
const MAX_NOTICES: usize = 12;

pub use crate::quoted::quoted;

/// `value` as one of a named choice (a view, a scheme, a figure), or the notice that names it
/// and the valid ones.
fn one_of<T: std::str::FromStr<Err = UnknownName>>(key: &str, value: &str) -> Result<T, Notice> {
    value
        .parse()
        .map_err(|e: UnknownName| Notice::new(key, format!("{e}; using the default")))
}

impl AppOptions {
    /// From `key=value` pairs (already percent-decoded), later keys winning; returns the options
    /// and a notice per value that could not be used. Unknown keys make one notice together, and
    /// beyond 12 (`MAX_NOTICES`) the rest are counted in the last (5 000 unknown keys as 5 000
    /// notices make a frame 3.5× slower).
    pub fn from_pairs<'a>(
        pairs: impl IntoIterator<Item = (&'a str, &'a str)>,
    ) -> (Self, Vec<Notice>) {
        let mut options = Self::default();
        let mut notices = Vec::new();
        let mut unknown = Vec::new();
        for (key, value) in pairs {
            let value = value.trim();
            if !KEYS.contains(&key) && !SIZE_KEYS.contains(&key) {
                unknown.push(key);
            } else if let Err(notice) = options.set(key, value) {
                notices.push(notice);
            }
        }
        if !unknown.is_empty() {
            const LISTED: usize = 5;
            let mut names: Vec<String> = unknown
                .iter()
                .take(LISTED)
                .map(|k| format!("'{}'", quoted(k)))
                .collect();
            if unknown.len() > LISTED {
                names.push(format!("… ({} in all)", unknown.len()));
            }
            notices.push(Notice {
                key: if unknown.len() == 1 {
                    quoted(unknown[0])
                } else {
                    "options".into()
                },
                message: format!(
                    "unknown option{} {} (valid: {}); ignored",
                    if unknown.len() == 1 { "" } else { "s" },
                    names.join(", "),
                    KEYS.join(", ")
                ),
            });
        }
        if notices.len() > MAX_NOTICES {
            let more = notices.len() - (MAX_NOTICES - 1);
            notices.truncate(MAX_NOTICES - 1);
            notices.push(Notice {
                key: "options".into(),
                message: format!("and {more} more values that could not be used"),
            });
        }
        (options, notices)
    }

    /// From a URL query string (`?a=1&b=2` or `a=1&b=2`), with `%XX` and `+` decoded.
    pub fn from_query(query: &str) -> (Self, Vec<Notice>) {
        let query = query.strip_prefix('?').unwrap_or(query);
        let pairs: Vec<(String, String)> = query
            .split('&')
            .filter(|p| !p.is_empty())
            .map(|p| {
                let (k, v) = p.split_once('=').unwrap_or((p, ""));
                (percent_decode(k), percent_decode(v))
            })
            .collect();
        Self::from_pairs(pairs.iter().map(|(k, v)| (k.as_str(), v.as_str())))
    }

    /// Sets one option; a bad key or value leaves the options as they were.
    pub fn set(&mut self, key: &str, value: &str) -> Result<(), Notice> {
        let notice = |message: String| Notice {
            key: quoted(key),
            message,
        };
        match key {
            "maneuver" => {
                self.maneuver = if value.is_empty() || value == "none" {
                    None
                } else {
                    Some(one_of(key, value)?)
                };
            }
            "view" => self.view = one_of(key, value)?,
            "ui" => self.ui = one_of(key, value)?,
            "threshold" => {
                let deg: f64 = value.parse().map_err(|_| {
                    notice(format!(
                        "'{}' is not a number (valid: 30 to 75 degrees); using the default",
                        quoted(value)
                    ))
                })?;
                SwitchingConfig::from_degrees(deg, 0.0)
                    .map_err(|e| notice(format!("{e}; using the default")))?;
                self.threshold_deg = deg;
            }
            "attitude" => {
                let numbers: Vec<f64> = value
                    .split(',')
                    .map(|v| v.trim().parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| notice(format!("'{}' is not ψ,θ,φ in degrees (e.g. 15,0,35); using trimmed level flight", quoted(value))))?;
                if numbers.len() != 3 || numbers.iter().any(|v| !v.is_finite()) {
                    return Err(notice(format!(
                        "'{}' must be three finite numbers ψ,θ,φ in degrees (e.g. 15,0,35); using trimmed level flight",
                        quoted(value)
                    )));
                }
                self.attitude = Some(Euler::from_degrees(numbers[0], numbers[1], numbers[2]));
            }
            "autoplay" => {
                self.autoplay = match value {
                    "1" | "true" | "yes" | "" => true,
                    "0" | "false" | "no" => false,
                    _ => {
                        let valid = ["1", "0", "true", "false"];
                        return Err(notice(format!(
                            "{}; using the default",
                            UnknownName::new("autoplay value", value, valid)
                        )));
                    }
                }
            }
            "speed" => {
                let speed: f64 = value
                    .parse()
                    .ok()
                    .filter(|s| SPEEDS.contains(s))
                    .ok_or_else(|| {
                        notice(format!(
                            "'{}' is not a speed (valid: {} to {} times real time); using 1",
                            quoted(value),
                            SPEEDS.start(),
                            SPEEDS.end()
                        ))
                    })?;
                self.speed = speed;
            }
            "aircraft" => {
                let names = builtin_names();
                if !names.contains(&value) {
                    return Err(notice(format!(
                        "{}; using the default",
                        UnknownName::new("aircraft", value, names)
                    )));
                }
                self.aircraft = value.into();
            }
            "scheme" => self.scheme = Some(one_of(key, value)?),
            "hysteresis" => {
                let deg: f64 = value.parse().map_err(|_| {
                    notice(format!(
                        "'{}' is not a number (valid: 0 to 10 degrees); using 0",
                        quoted(value)
                    ))
                })?;
                SwitchingConfig::from_degrees(SwitchingConfig::THRESHOLD_DEFAULT_DEG, deg)
                    .map_err(|e| notice(format!("{e}; using 0")))?;
                self.hysteresis_deg = deg;
            }
            "t" => {
                let t: f64 = value.parse().map_err(|_| {
                    notice(format!(
                        "'{}' is not a time in seconds (valid: 0 to {MAX_FIGURE_TIME_S}); the figure starts at its beginning",
                        quoted(value)
                    ))
                })?;
                if !(0.0..=MAX_FIGURE_TIME_S).contains(&t) {
                    return Err(notice(format!(
                        "{} s is out of range (valid: 0 to {MAX_FIGURE_TIME_S} s into the figure); the figure starts at its beginning",
                        quoted(value)
                    )));
                }
                self.figure_time = Some(t);
            }
            "entry" => {
                let bad = || {
                    notice(format!(
                        "'{}' is not heading°,altitude m,north m,east m,clock s (e.g. 90,1500,0,0,0; altitude {}–{} m); the figure starts where the flight is",
                        quoted(value),
                        FigureEntry::ALTITUDES.start(),
                        FigureEntry::ALTITUDES.end()
                    ))
                };
                let n: Vec<f64> = value
                    .split(',')
                    .map(|v| v.trim().parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| bad())?;
                let [heading_deg, altitude, north, east, clock] = n[..] else {
                    return Err(bad());
                };
                let entry = FigureEntry {
                    heading: heading_deg.to_radians(),
                    altitude,
                    north,
                    east,
                    clock,
                };
                if !entry.is_valid() {
                    return Err(bad());
                }
                self.entry = Some(entry);
            }
            // Read (and its problems said) where the lesson is made.
            "goals" => self.goals = Some(value.to_string()),
            // Checked where the lessons are made (`AppModel::new`), as `aircraft` is.
            "lesson" => self.lesson = Some(value.to_string()),
            "log" => {
                if value.trim().is_empty() {
                    return Err(notice(
                        "needs a file: a path, or a URL in the browser (log=flight.ulg); none opened"
                            .to_string(),
                    ));
                }
                self.log = Some(value.to_string());
            }
            "live" => {
                let address: crate::live::LiveAddress =
                    value.parse().map_err(|e: crate::live::AddressError| {
                        notice(format!("{e}; not connected"))
                    })?;
                if cfg!(target_arch = "wasm32")
                    && !matches!(address, crate::live::LiveAddress::WebSocket(_))
                {
                    return Err(notice(format!(
                        "'{}': a page reads a live vehicle through a WebSocket (ws://HOST:PORT/PATH); `stereoflight bridge {}` offers one; not connected",
                        quoted(value),
                        quoted(value)
                    )));
                }
                self.live = Some(address);
            }
            "frame" => {
                self.frame = Some(value.parse().map_err(
                    |e: crate::log::body_frame::FrameError| {
                        notice(format!("{e}; chosen by the vehicle's type"))
                    },
                )?);
            }
            "system" => {
                self.system = Some(
                    value
                        .parse::<u32>()
                        .ok()
                        .filter(|&s| (1..=255).contains(&s))
                        .ok_or_else(|| {
                            notice(format!(
                                "'{}' is not a MAVLink system id (1 to 255); following the first flight controller heard",
                                quoted(value)
                            ))
                        })?,
                );
            }
            // Sizes belong to the page, not to the app.
            "width" | "height" => {}
            _ => {
                return Err(notice(format!(
                    "unknown option (valid: {}); ignored",
                    KEYS.join(", ")
                )));
            }
        }
        Ok(())
    }
}

/// `%XX` escapes and `+` (space) of a URL query component; invalid escapes are kept as typed.
fn percent_decode(s: &str) -> String {
    fn hex(b: u8) -> Option<u8> {
        (b as char).to_digit(16).map(|d| d as u8)
    }
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let escape = (bytes[i] == b'%')
            .then(|| Some((hex(*bytes.get(i + 1)?)?, hex(*bytes.get(i + 2)?)?)))
            .flatten();
        match (bytes[i], escape) {
            (b'%', Some((high, low))) => {
                out.push(high * 16 + low);
                i += 3;
                continue;
            }
            (b'+', _) => out.push(b' '),
            (b, _) => out.push(b),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn good_queries_set_every_option() {
        let (o, notices) = AppOptions::from_query(
            "?maneuver=hammerhead&view=sphere&threshold=45&attitude=15%2C0%2C35&ui=minimal&autoplay=0&aircraft=aerosonde",
        );
        assert!(notices.is_empty(), "{notices:?}");
        assert_eq!(o.maneuver, Some(Figure::Hammerhead));
        assert_eq!(o.view, AppView::Sphere);
        assert_eq!(o.threshold_deg, 45.0);
        assert_eq!(o.attitude, Some(Euler::from_degrees(15.0, 0.0, 35.0)));
        assert_eq!(o.ui, UiMode::Minimal);
        assert!(!o.autoplay);
        assert_eq!(o.aircraft, "aerosonde");
        let (o, notices) = AppOptions::from_query("");
        assert!(notices.is_empty());
        assert_eq!(o, AppOptions::default());
    }

    #[test]
    fn speed_is_a_factor_of_real_time_within_the_sliders_range() {
        let (o, notices) = AppOptions::from_query("speed=0.25");
        assert!(notices.is_empty(), "{notices:?}");
        assert_eq!(o.speed, 0.25);
        for bad in ["0", "5", "fast", "NaN", "inf", "-1"] {
            let (o, notices) = AppOptions::from_query(&format!("speed={bad}"));
            assert_eq!(o.speed, 1.0, "{bad}");
            assert_eq!(notices.len(), 1, "{bad}");
            let text = notices[0].to_string();
            assert!(
                text.contains(bad) && text.contains("0.1 to 4"),
                "{bad}: {text}"
            );
        }
    }

    #[test]
    fn bad_values_give_notices_naming_the_valid_ones_and_keep_defaults() {
        let (o, notices) = AppOptions::from_query(
            "maneuver=barrel&view=side&threshold=85&attitude=1,2&ui=huge&autoplay=maybe&aircraft=cessna&colour=red&threshold=abc",
        );
        assert_eq!(o, AppOptions::default());
        let text: Vec<String> = notices.iter().map(Notice::to_string).collect();
        assert_eq!(text.len(), 9, "{text:#?}");
        assert!(
            text[0].contains("barrel")
                && text[0].contains("hammerhead")
                && text[0].contains("cuban-eight")
        );
        assert!(
            text[1].contains("side")
                && text[1].contains("compare")
                && text[1].contains("threshold")
        );
        assert!(text[2].contains("85") && text[2].contains("30°–75°"));
        assert!(text[3].contains("1,2") && text[3].contains("ψ,θ,φ"));
        assert!(text[4].contains("huge") && text[4].contains("minimal"));
        assert!(text[5].contains("maybe"));
        assert!(text[6].contains("cessna") && text[6].contains("extra300"));
        assert!(text[7].contains("abc"));
        assert!(text[8].starts_with("colour:") && text[8].contains("maneuver"));
        let (_, notices) = AppOptions::from_query("attitude=1,NaN,3");
        assert_eq!(notices.len(), 1);
    }

    #[test]
    fn notices_quote_short_and_fold_many() {
        let long = "x".repeat(100_000);
        let (_, notices) = AppOptions::from_query(&format!("view={long}&{long}=1"));
        assert_eq!(notices.len(), 2);
        for n in &notices {
            let text = n.to_string();
            assert!(text.chars().count() < 300, "{}", text.len());
        }
        assert!(notices[0].message.contains("(100000 characters)"));
        let many: Vec<String> = (0..5000).map(|i| format!("k{i}=1")).collect();
        let (o, notices) = AppOptions::from_query(&format!("{}&view=sphere", many.join("&")));
        assert_eq!(o.view, AppView::Sphere);
        assert_eq!(notices.len(), 1, "{notices:?}");
        assert!(notices[0].message.contains("'k0'") && notices[0].message.contains("5000 in all"));
        let repeated: Vec<&str> = (0..50).map(|_| "threshold=abc").collect();
        let (_, notices) = AppOptions::from_query(&repeated.join("&"));
        assert_eq!(notices.len(), MAX_NOTICES);
        assert!(notices.last().unwrap().message.contains("39 more"));
    }

    #[test]
    fn a_huge_attitude_angle_is_reduced_exactly() {
        let (o, notices) = AppOptions::from_query("attitude=0,1e20,-1e20");
        assert!(notices.is_empty());
        let e = o.attitude.expect("an attitude").canonical();
        assert_eq!(e.to_degrees()[1], -80.0);
        assert_eq!(e, Euler::from_degrees(0.0, -80.0, 80.0).canonical());
    }

    #[test]
    fn percent_decoding_is_forgiving() {
        assert_eq!(percent_decode("15%2C0%2C35"), "15,0,35");
        assert_eq!(percent_decode("a+b"), "a b");
        assert_eq!(percent_decode("100%"), "100%");
        assert_eq!(percent_decode("%zz"), "%zz");
    }

    #[test]
    fn a_links_moment_options_are_read_and_bad_ones_named() {
        let (o, notices) = AppOptions::from_query(
            "maneuver=loop&t=6.5&entry=90,1500,10,-20,3.25&scheme=quaternion&hysteresis=2",
        );
        assert!(notices.is_empty(), "{notices:?}");
        assert_eq!(o.figure_time, Some(6.5));
        let e = o.entry.unwrap();
        assert_eq!(
            (e.heading, e.altitude, e.north, e.east, e.clock),
            (90f64.to_radians(), 1500.0, 10.0, -20.0, 3.25)
        );
        assert_eq!(
            (o.scheme, o.hysteresis_deg),
            (Some(Scheme::Quaternion), 2.0)
        );
        let (o, notices) =
            AppOptions::from_query("t=-1&entry=90,50,0,0,0&scheme=rk4&hysteresis=45");
        let text: Vec<String> = notices.iter().map(ToString::to_string).collect();
        assert_eq!(text.len(), 4, "{text:?}");
        assert!(
            text[0].starts_with("t: -1 s is out of range (valid: 0 to 300 s"),
            "{}",
            text[0]
        );
        assert!(
            text[1].starts_with("entry: '90,50,0,0,0' is not heading°,altitude m"),
            "{}",
            text[1]
        );
        assert!(
            text[2].starts_with(
                "scheme: unknown scheme 'rk4' (valid: three-regime, two-regime, euler, quaternion); using the default"
            ),
            "{}",
            text[2]
        );
        assert!(
            text[3].starts_with("hysteresis: hysteresis 45° is out of range"),
            "{}",
            text[3]
        );
        assert_eq!(
            o,
            AppOptions::default(),
            "every bad value keeps its default"
        );
    }
}
