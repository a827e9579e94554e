//! MAVLink bytes to the messages a live view uses, with a count of everything else.
//!
//! Framing and checksums are the MAVLink project's own crate (`mavlink`, rust-mavlink): its
//! `MavlinkReader` finds each frame (MAVLink 1 or 2), checks its CRC with the message's
//! CRC_EXTRA byte from the common dialect, and retries from the next byte on a bad one. The
//! bytes come pushed (a UDP datagram, a TCP read, a WebSocket frame in the browser) rather
//! than pulled, so the reader reads from an inbox that [`MavlinkDecoder::feed`] fills; a frame
//! split between two pushes waits in the reader for its end.
//!
//! Only the messages the views use are decoded (`TelemetryDialect::decode`), so the browser's
//! module carries seven message decoders, not the dialect's three hundred. Nothing here can
//! encode: the dialect refuses to, so a live source never writes to a vehicle.

use std::collections::{HashMap, VecDeque};
use std::io::Read;

use mavlink::dialects::common::{
    ATTITUDE_DATA, ATTITUDE_QUATERNION_DATA, GLOBAL_POSITION_INT_DATA, HEARTBEAT_DATA,
    LOCAL_POSITION_NED_DATA, MavMessage, VFR_HUD_DATA,
};
use mavlink::error::{EncoderError, ParserError};
use mavlink::{Dialect, MAVLinkMessageRaw, MavlinkReader, MavlinkVersion, Message, MessageData};
use serde::Serialize;

/// The most bytes pushed into the reader at once: a larger push is fed in pieces, so the inbox
/// never holds more than this.
const FEED_CHUNK: usize = 64 << 10;

/// The most senders (system and component) whose message sequence is followed for lost
/// frames; a stream claiming more is counted, not remembered.
const MAX_SENDERS: usize = 256;

/// One message the live views use, as the vehicle sent it (MAVLink's units: radians, rad/s,
/// metres, m/s, milliseconds since the sender's boot).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Telemetry {
    /// `HEARTBEAT` (0): what the sender is.
    Heartbeat {
        /// `MAV_TYPE`: 1 fixed wing, 2 quadrotor, 19/20/23 tailsitters, 6 a ground station, ….
        vehicle_type: u32,
        /// `MAV_AUTOPILOT`: 8 (`INVALID`) for a sender that is not a flight controller.
        autopilot: u32,
    },
    /// `ATTITUDE_QUATERNION` (31).
    AttitudeQuaternion {
        /// `time_boot_ms`.
        time_boot_ms: u32,
        /// `q1…q4`: w, x, y, z of earth (NED) from body (FRD).
        q: [f32; 4],
        /// `rollspeed`, `pitchspeed`, `yawspeed`: p, q, r.
        rates: [f32; 3],
        /// `repr_offset_q`, the rotation the sender asks displays to apply (all zero when the
        /// sender does not fill it).
        repr_offset_q: [f32; 4],
    },
    /// `ATTITUDE` (30): itself Euler angles, singular at θ = ±90°.
    Attitude {
        /// `time_boot_ms`.
        time_boot_ms: u32,
        /// `roll`, `pitch`, `yaw`: φ, θ, ψ.
        roll_pitch_yaw: [f32; 3],
        /// p, q, r.
        rates: [f32; 3],
    },
    /// `LOCAL_POSITION_NED` (32).
    LocalPosition {
        /// `time_boot_ms`.
        time_boot_ms: u32,
        /// x, y, z: north, east, down from the local origin.
        ned: [f32; 3],
    },
    /// `GLOBAL_POSITION_INT` (33).
    GlobalPosition {
        /// `time_boot_ms`.
        time_boot_ms: u32,
        /// `alt`: altitude above mean sea level, millimetres.
        altitude_mm: i32,
    },
    /// `VFR_HUD` (74).
    VfrHud {
        /// `airspeed`.
        airspeed: f32,
        /// `alt`: altitude, m.
        altitude: f32,
    },
    /// A valid frame of a message the views do not use.
    Other {
        /// Its message id.
        id: u32,
    },
}

/// A message and who sent it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Received {
    /// The sender's system id.
    pub system: u32,
    /// The sender's component id.
    pub component: u8,
    /// MAVLink 1 or 2.
    pub version: u8,
    /// The message.
    pub telemetry: Telemetry,
}

/// What a link has carried, counted as it arrives.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct LinkCounts {
    /// Bytes received.
    pub bytes: u64,
    /// Frames with a valid checksum.
    pub frames: u64,
    /// Bytes in no valid frame: garbage between frames, frames with a bad checksum, truncated
    /// frames and frames of messages the common dialect does not define (a frame's checksum
    /// includes a byte only the message's definition gives, so such a frame cannot be told
    /// from noise). A frame still arriving counts here until it is whole.
    pub bytes_outside_frames: u64,
    /// Valid frames whose payload the message's definition refuses (an enum value it does not
    /// have).
    pub undecodable: u64,
    /// Frames missing from the senders' sequence numbers: lost on the way, or refused above.
    pub lost_frames: u64,
}

/// Decodes a byte stream of MAVLink 1 and 2 frames into [`Received`] messages.
///
/// A level flight's `ATTITUDE_QUATERNION`, written by the `mavlink` crate, fed in two pieces:
///
/// ```
/// use mavlink::dialects::common::{ATTITUDE_QUATERNION_DATA, MavMessage};
/// use stereoflight::live::{MavlinkDecoder, Telemetry};
///
/// let message = MavMessage::ATTITUDE_QUATERNION(ATTITUDE_QUATERNION_DATA {
///     time_boot_ms: 1500,
///     q1: 1.0,
///     ..Default::default()
/// });
/// let mut bytes = Vec::new();
/// mavlink::write_v2_msg(&mut bytes, mavlink::MavHeader::default(), &message).unwrap();
/// let mut decoder = MavlinkDecoder::new();
/// let mut received = Vec::new();
/// decoder.feed(&bytes[..10], &mut received);
/// assert!(received.is_empty()); // the frame is not whole yet
/// decoder.feed(&bytes[10..], &mut received);
/// assert!(matches!(
///     received[0].telemetry,
///     Telemetry::AttitudeQuaternion { time_boot_ms: 1500, q: [1.0, 0.0, 0.0, 0.0], .. }
/// ));
/// assert_eq!(decoder.counts().frames, 1);
/// ```
pub struct MavlinkDecoder {
    reader: MavlinkReader<Inbox>,
    counts: LinkCounts,
    accepted_bytes: u64,
    sequences: HashMap<(u32, u8), u8>,
}

impl Default for MavlinkDecoder {
    fn default() -> Self {
        Self::new()
    }
}

impl MavlinkDecoder {
    /// A decoder that has seen nothing.
    pub fn new() -> Self {
        Self {
            reader: MavlinkReader::with_capacity(
                mavlink::consts::MAX_FRAME_SIZE * 4,
                Inbox::default(),
            ),
            counts: LinkCounts::default(),
            accepted_bytes: 0,
            sequences: HashMap::new(),
        }
    }

    /// Decodes every whole frame in `bytes` (with what earlier pushes left unfinished) into
    /// `out`; a frame cut at the end waits for the next push.
    pub fn feed(&mut self, bytes: &[u8], out: &mut Vec<Received>) {
        for chunk in bytes.chunks(FEED_CHUNK) {
            self.counts.bytes += chunk.len() as u64;
            self.reader.get_mut().bytes.extend(chunk);
            self.drain(out);
        }
        self.counts.bytes_outside_frames = self.counts.bytes - self.accepted_bytes;
    }

    fn drain(&mut self, out: &mut Vec<Received>) {
        loop {
            let raw = match self
                .reader
                .read_any_raw_message_with_dialect(&TelemetryDialect)
            {
                Ok(raw) => raw,
                // The inbox is empty: the rest of a frame comes with the next push.
                Err(_) => return,
            };
            self.counts.frames += 1;
            let frame_len = match &raw {
                MAVLinkMessageRaw::V1(m) => m.raw_bytes().len(),
                MAVLinkMessageRaw::V2(m) => m.raw_bytes().len(),
            };
            self.accepted_bytes += frame_len as u64;
            self.follow_sequence(raw.system_id(), raw.component_id(), raw.sequence());
            let version = raw.version();
            match TelemetryDialect.decode(version, raw.message_id(), raw.payload()) {
                Ok(telemetry) => out.push(Received {
                    system: raw.system_id(),
                    component: raw.component_id(),
                    version: match version {
                        MavlinkVersion::V1 => 1,
                        MavlinkVersion::V2 => 2,
                    },
                    telemetry,
                }),
                Err(_) => self.counts.undecodable += 1,
            }
        }
    }

    /// Counts the frames a sender's sequence number skipped.
    fn follow_sequence(&mut self, system: u32, component: u8, sequence: u8) {
        let key = (system, component);
        let known = self.sequences.len();
        match self.sequences.get_mut(&key) {
            Some(last) => {
                let skipped = sequence.wrapping_sub(*last).wrapping_sub(1);
                // A repeat (skipped 255) is a duplicate, not 255 lost frames.
                if skipped != u8::MAX {
                    self.counts.lost_frames += u64::from(skipped);
                }
                *last = sequence;
            }
            None if known < MAX_SENDERS => {
                self.sequences.insert(key, sequence);
            }
            None => {}
        }
    }

    /// What the stream has carried so far.
    pub fn counts(&self) -> LinkCounts {
        self.counts
    }
}

/// The bytes pushed and not yet read by the reader.
#[derive(Default)]
struct Inbox {
    bytes: VecDeque<u8>,
}

impl Read for Inbox {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        self.bytes.read(buf)
    }
}

/// The common dialect's checksums for every message, and decoders for the seven the views use.
struct TelemetryDialect;

impl Dialect for TelemetryDialect {
    type Message = Telemetry;
    type EncodeError = EncoderError;

    fn message_id(&self, message: &Telemetry) -> u32 {
        match message {
            Telemetry::Heartbeat { .. } => HEARTBEAT_DATA::ID,
            Telemetry::AttitudeQuaternion { .. } => ATTITUDE_QUATERNION_DATA::ID,
            Telemetry::Attitude { .. } => ATTITUDE_DATA::ID,
            Telemetry::LocalPosition { .. } => LOCAL_POSITION_NED_DATA::ID,
            Telemetry::GlobalPosition { .. } => GLOBAL_POSITION_INT_DATA::ID,
            Telemetry::VfrHud { .. } => VFR_HUD_DATA::ID,
            Telemetry::Other { id } => *id,
        }
    }

    fn extra_crc(&self, message_id: u32) -> Option<u8> {
        // The generated table answers 0 for an id it does not have, and 0 is also a real
        // message's byte (id 395): every id is tried, and a frame of an unknown id is let
        // through only when its checksum happens to match 0 (one in 65 536), as `Other`.
        Some(MavMessage::extra_crc(message_id))
    }

    fn decode(
        &self,
        version: MavlinkVersion,
        message_id: u32,
        payload: &[u8],
    ) -> Result<Telemetry, ParserError> {
        Ok(match message_id {
            HEARTBEAT_DATA::ID => {
                let m = HEARTBEAT_DATA::deser(version, payload)?;
                Telemetry::Heartbeat {
                    vehicle_type: m.mavtype as u32,
                    autopilot: m.autopilot as u32,
                }
            }
            ATTITUDE_QUATERNION_DATA::ID => {
                let m = ATTITUDE_QUATERNION_DATA::deser(version, payload)?;
                Telemetry::AttitudeQuaternion {
                    time_boot_ms: m.time_boot_ms,
                    q: [m.q1, m.q2, m.q3, m.q4],
                    rates: [m.rollspeed, m.pitchspeed, m.yawspeed],
                    repr_offset_q: m.repr_offset_q,
                }
            }
            ATTITUDE_DATA::ID => {
                let m = ATTITUDE_DATA::deser(version, payload)?;
                Telemetry::Attitude {
                    time_boot_ms: m.time_boot_ms,
                    roll_pitch_yaw: [m.roll, m.pitch, m.yaw],
                    rates: [m.rollspeed, m.pitchspeed, m.yawspeed],
                }
            }
            LOCAL_POSITION_NED_DATA::ID => {
                let m = LOCAL_POSITION_NED_DATA::deser(version, payload)?;
                Telemetry::LocalPosition {
                    time_boot_ms: m.time_boot_ms,
                    ned: [m.x, m.y, m.z],
                }
            }
            GLOBAL_POSITION_INT_DATA::ID => {
                let m = GLOBAL_POSITION_INT_DATA::deser(version, payload)?;
                Telemetry::GlobalPosition {
                    time_boot_ms: m.time_boot_ms,
                    altitude_mm: m.alt,
                }
            }
            VFR_HUD_DATA::ID => {
                let m = VFR_HUD_DATA::deser(version, payload)?;
                Telemetry::VfrHud {
                    airspeed: m.airspeed,
                    altitude: m.alt,
                }
            }
            id => Telemetry::Other { id },
        })
    }

    fn encode(
        &self,
        _version: MavlinkVersion,
        message: &Telemetry,
        _payload: &mut [u8],
    ) -> Result<usize, EncoderError> {
        Err(EncoderError::UnknownMessage {
            id: self.message_id(message),
        })
    }
}
