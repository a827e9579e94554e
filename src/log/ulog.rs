//! PX4 ULog files, through the PX4 organisation's `px4-ulog` streaming parser: the file is fed
//! to it in 64 KiB chunks and only the topics we use are decoded, as they pass.
//!
//! - `vehicle_attitude`, instance 0: the samples (`timestamp`, µs since boot, and `q[0..4]`,
//!   the rotation from the FRD body frame to the NED earth frame, Hamilton, scalar first:
//!   exactly our earth_from_body quaternion);
//! - `vehicle_angular_velocity`, instance 0 (`xyz[0..3]`, FRD body rates, rad/s), or the
//!   `rollspeed`/`pitchspeed`/`yawspeed` of an older `vehicle_attitude`: the body rates;
//! - `vehicle_local_position`, instance 0 (`x y z`, NED from the local origin, m; altitude
//!   `ref_alt − z`);
//! - `airspeed_validated` (`true_airspeed_m_s`), else `airspeed`: the airspeed.
//!
//! The other channels are resampled to the attitude's times by linear interpolation. Dropouts
//! (the logger's own record of lost data), other instances and a truncated or corrupt tail are
//! reported in the source's notes; what was read before a corrupt record is kept.

use std::collections::{BTreeSet, HashMap};
use std::io::Read;

use px4_ulog::stream_parser::{DataMessage, FieldParser, LogParser};

use super::series::{AttitudeSeries, Track, vectors};
use super::{FlightLog, LogError, LogFormat, LogSource, SideChannels};

/// What one subscription (a topic and instance, one `msg_id`) is decoded into.
enum Decoder {
    Attitude {
        t: FieldParser<u64>,
        q: [FieldParser<f32>; 4],
        rates: Option<[FieldParser<f32>; 3]>,
        resets: Option<FieldParser<u8>>,
    },
    Rates {
        t: FieldParser<u64>,
        xyz: [FieldParser<f32>; 3],
    },
    Position {
        t: FieldParser<u64>,
        xyz: [FieldParser<f32>; 3],
        ref_alt: Option<FieldParser<f32>>,
    },
    Airspeed {
        validated: bool,
        t: FieldParser<u64>,
        speed: FieldParser<f32>,
    },
    /// Another topic, another instance, or one whose fields are not what we expect.
    Ignored,
}

/// What the data callback collects.
#[derive(Default)]
struct Collected {
    attitude: AttitudeSeries,
    attitude_rates: Track<3>,
    rates: Track<3>,
    position: Track<3>,
    altitude: Track<1>,
    airspeed_validated: Track<1>,
    airspeed: Track<1>,
    topics: BTreeSet<String>,
    attitude_instances: BTreeSet<u8>,
    unexpected_fields: BTreeSet<String>,
    /// The estimator's attitude reset counter, and how often it changed.
    reset_counter: Option<u8>,
    resets: usize,
    error: Option<LogError>,
}

fn parsers<const N: usize>(
    message: &DataMessage,
    names: [&str; N],
) -> Option<[FieldParser<f32>; N]> {
    let mut out = Vec::with_capacity(N);
    for name in names {
        out.push(
            message
                .flattened_format
                .get_field_parser::<f32>(name)
                .ok()?,
        );
    }
    out.try_into().ok()
}

impl Collected {
    fn decoder_for(&mut self, m: &DataMessage) -> Decoder {
        let format = m.flattened_format;
        let topic = format.message_name();
        let instance = m.multi_id.value();
        // Once a subscription, not once a message: the topics a log has, for its messages.
        self.topics.insert(topic.to_string());
        let t = format.get_field_parser::<u64>("timestamp").ok();
        if topic == "vehicle_attitude" {
            self.attitude_instances.insert(instance);
        }
        if instance != 0 {
            return Decoder::Ignored;
        }
        let wanted = matches!(
            topic,
            "vehicle_attitude"
                | "vehicle_angular_velocity"
                | "vehicle_local_position"
                | "airspeed_validated"
                | "airspeed"
        );
        let decoder = t.and_then(|t| match topic {
            "vehicle_attitude" => Some(Decoder::Attitude {
                t,
                q: parsers(m, ["q[0]", "q[1]", "q[2]", "q[3]"])?,
                rates: parsers(m, ["rollspeed", "pitchspeed", "yawspeed"]),
                resets: format.get_field_parser::<u8>("quat_reset_counter").ok(),
            }),
            "vehicle_angular_velocity" => Some(Decoder::Rates {
                t,
                xyz: parsers(m, ["xyz[0]", "xyz[1]", "xyz[2]"])?,
            }),
            "vehicle_local_position" => Some(Decoder::Position {
                t,
                xyz: parsers(m, ["x", "y", "z"])?,
                ref_alt: format.get_field_parser::<f32>("ref_alt").ok(),
            }),
            "airspeed_validated" | "airspeed" => Some(Decoder::Airspeed {
                validated: topic == "airspeed_validated",
                t,
                speed: format.get_field_parser::<f32>("true_airspeed_m_s").ok()?,
            }),
            _ => None,
        });
        match decoder {
            Some(d) => d,
            None => {
                if wanted {
                    self.unexpected_fields.insert(topic.to_string());
                }
                Decoder::Ignored
            }
        }
    }

    fn take(&mut self, name: &str, decoder: &Decoder, data: &[u8]) {
        // Microseconds, exact in an f64 for 285 years of uptime.
        let micros = |t: &FieldParser<u64>| t.parse(data) as f64;
        let f = |p: &FieldParser<f32>| f64::from(p.parse(data));
        match decoder {
            Decoder::Attitude {
                t,
                q,
                rates,
                resets,
            } => {
                if let Some(counter) = resets {
                    let counter = counter.parse(data);
                    if self.reset_counter.is_some_and(|last| last != counter) {
                        self.resets += 1;
                    }
                    self.reset_counter = Some(counter);
                }
                let time = micros(t);
                let count = self.attitude.len() + self.attitude.skipped.total() + 1;
                match self.attitude.push(name, time, q.each_ref().map(f), || {
                    format!("vehicle_attitude message {count} (t = {} s)", time * 1e-6)
                }) {
                    Ok(true) => {
                        if let Some(r) = rates {
                            self.attitude_rates.push(time, r.each_ref().map(f));
                        }
                    }
                    Ok(false) => {}
                    Err(e) => self.error = Some(e),
                }
            }
            Decoder::Rates { t, xyz } => self.rates.push(micros(t), xyz.each_ref().map(f)),
            Decoder::Position { t, xyz, ref_alt } => {
                let time = micros(t);
                let p = xyz.each_ref().map(f);
                self.position.push(time, p);
                let reference = ref_alt.as_ref().map(f).filter(|a| a.is_finite());
                self.altitude.push(time, [reference.unwrap_or(0.0) - p[2]]);
            }
            Decoder::Airspeed {
                validated,
                t,
                speed,
            } => {
                let track = if *validated {
                    &mut self.airspeed_validated
                } else {
                    &mut self.airspeed
                };
                track.push(micros(t), [f(speed)]);
            }
            Decoder::Ignored => {}
        }
    }
}

/// Reads a ULog from a byte stream (which starts with its "ULog" magic).
pub fn read(name: &str, mut reader: impl Read) -> Result<FlightLog, LogError> {
    let mut collected = Collected::default();
    let mut decoders: HashMap<u16, Decoder> = HashMap::new();
    let mut dropouts = (0usize, 0u64);
    let mut on_data = |m: &DataMessage| {
        if collected.error.is_some() {
            return;
        }
        let decoder = decoders
            .entry(m.msg_id)
            .or_insert_with(|| collected.decoder_for(m));
        collected.take(name, decoder, m.data);
    };
    let mut on_dropout = |d: &px4_ulog::stream_parser::model::DropoutMessage| {
        dropouts.0 += 1;
        dropouts.1 += u64::from(d.duration_ms);
    };
    let mut parser = LogParser::default();
    parser.set_data_message_callback(&mut on_data);
    parser.set_dropout_message_callback(&mut on_dropout);
    let mut ending = None;
    let mut position = 0u64;
    let mut buffer = vec![0u8; 1 << 16];
    loop {
        // Appended data sections (crash recovery) start at offsets the header gives; the
        // parser must start afresh at each, as PX4's own readers do.
        let next_section = parser
            .appended_offsets()
            .iter()
            .copied()
            .filter(|&o| o > position)
            .min();
        // Until the header's flags are parsed the offsets are unknown: feed it in small steps.
        let limit = if !parser.header_complete() {
            64
        } else {
            next_section.map_or(buffer.len() as u64, |o| {
                (o - position).min(buffer.len() as u64)
            })
        };
        let n = match reader.read(&mut buffer[..limit as usize]) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => {
                return Err(LogError::Io {
                    name: name.to_string(),
                    message: e.to_string(),
                });
            }
        };
        if let Err(e) = parser.consume_bytes(&buffer[..n]) {
            // The parser counts whole records: its offset is where the bad one starts.
            let at = parser.offset();
            if parser.in_data() {
                ending = Some(format!(
                    "a corrupt record at byte {at} ends the readable part: {}",
                    short(&e.description)
                ));
                break;
            }
            return Err(LogError::Ulog {
                name: name.to_string(),
                message: format!("at byte {at}: {}", short(&e.description)),
            });
        }
        position += n as u64;
        if parser.appended_offsets().contains(&position) {
            parser.clear_leftover();
        }
    }
    if ending.is_none() && parser.has_leftover() {
        ending = Some("the file ends in the middle of a record (truncated)".to_string());
    }
    drop(parser);
    if let Some(e) = collected.error.take() {
        return Err(e);
    }
    if collected.attitude.is_empty() && collected.attitude.skipped.total() == 0 {
        let topics: Vec<_> = collected.topics.iter().map(String::as_str).collect();
        return Err(LogError::NoAttitudeTopic {
            name: name.to_string(),
            topics: if topics.is_empty() {
                "none".to_string()
            } else {
                topics.join(", ")
            },
            ending: ending.map(|e| format!("; {e}")).unwrap_or_default(),
        });
    }
    finish(name, collected, dropouts, ending)
}

fn finish(
    name: &str,
    c: Collected,
    dropouts: (usize, u64),
    ending: Option<String>,
) -> Result<FlightLog, LogError> {
    let file_times = c.attitude.file_times().to_vec();
    let (t, t0, attitude, skipped) = c.attitude.finish(name, 1e6)?;
    let mut notes = Vec::new();
    if c.attitude_instances.len() > 1 {
        let list: Vec<_> = c.attitude_instances.iter().map(u8::to_string).collect();
        notes.push(format!(
            "vehicle_attitude has instances {}; instance 0 is used",
            list.join(", ")
        ));
    }
    if dropouts.0 > 0 {
        notes.push(format!(
            "the logger recorded {} dropout{} ({} ms of data lost)",
            dropouts.0,
            if dropouts.0 == 1 { "" } else { "s" },
            dropouts.1
        ));
    }
    if c.resets > 0 {
        notes.push(format!(
            "the estimator reset its attitude {} time{} (vehicle_attitude quat_reset_counter): each reset is a jump the logged rates do not explain, and it shows in the drift",
            c.resets,
            if c.resets == 1 { "" } else { "s" }
        ));
    }
    for topic in &c.unexpected_fields {
        notes.push(format!(
            "{topic} lacks the fields read from it and is not used"
        ));
    }
    notes.extend(ending);
    let (rates, rates_from) = if !c.rates.is_empty() {
        (
            c.rates.resample(&file_times),
            Some("vehicle_angular_velocity xyz (instance 0)"),
        )
    } else if !c.attitude_rates.is_empty() {
        (
            c.attitude_rates.resample(&file_times),
            Some("vehicle_attitude rollspeed, pitchspeed, yawspeed"),
        )
    } else {
        (None, None)
    };
    let scalar = |v: Option<Vec<[f64; 1]>>| v.map(|v| v.into_iter().map(|[x]| x).collect());
    let airspeed = if c.airspeed_validated.is_empty() {
        c.airspeed.resample(&file_times)
    } else {
        c.airspeed_validated.resample(&file_times)
    };
    let side = SideChannels {
        rates: rates.map(vectors),
        position: c.position.resample(&file_times).map(vectors),
        altitude: scalar(c.altitude.resample(&file_times)),
        airspeed: scalar(airspeed),
        channels: Vec::new(),
    };
    let source = LogSource {
        name: name.to_string(),
        format: LogFormat::Ulog,
        attitude_from: "vehicle_attitude q (instance 0): FRD body to NED".to_string(),
        rates_from: rates_from.map(str::to_string),
        start_time_s: t0,
        skipped: skipped.into_vec(),
        notes,
    };
    Ok(FlightLog::new(source, t, attitude, side))
}

/// The parser's message, cut before the format dump some of its errors carry, escaped and cut
/// to one short line (some of its messages quote the file's bytes).
fn short(description: &str) -> String {
    let cut = description.find(", format:").unwrap_or(description.len());
    crate::quoted::cut(&description[..cut], 160)
}
