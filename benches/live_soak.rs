//! A long live session of hostile MAVLink: what the app holds of a followed vehicle (the
//! `AppModel`: the stream, the views' replay with its analysis and drift integrations) and what
//! `stereoflight live` holds (a `LiveStream`), fed a stream that is damaged in every way the live
//! source must survive, on a simulated clock as fast as the machine goes, with every heap byte
//! counted by the allocator. Once the windows are full the heap must stop growing.
//!
//! cargo bench --profile release --bench live_soak    (20 minutes of stream, the app's windows)
//!
//! The stream: a vehicle looping and rolling at 250 Hz (`ATTITUDE_QUATERNION` with rates, a
//! heartbeat a second, `VFR_HUD` and `LOCAL_POSITION_NED` at 25 Hz), its ten-second stretches
//! taking turns at: clean; garbage between frames; bad checksums; cut frames; unknown message
//! ids; zero quaternions; NaN quaternions; times going back; a flood (every frame ten times);
//! new systems on the link (hundreds of ids); and the vehicle rebooting every two and a half
//! minutes. As a test (`cargo test --benches`) it runs 4 minutes of stream into a one-minute
//! window.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use mavlink::MavHeader;
use mavlink::dialects::common::{
    ATTITUDE_QUATERNION_DATA, HEARTBEAT_DATA, LOCAL_POSITION_NED_DATA, MavAutopilot, MavMessage,
    MavType, VFR_HUD_DATA,
};
use stereoflight::app_model::AppModel;
use stereoflight::live::stream::MAX_SYSTEMS;
use stereoflight::live::{LinkState, LiveConfig, LiveStream};
use stereoflight::options::AppOptions;

/// The allocator, counting the bytes held.
struct Counting;

static HELD: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call goes to the system allocator with the caller's own arguments; the counts
// are only added to and taken from.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            HELD.fetch_add(layout.size(), Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        HELD.fetch_sub(layout.size(), Ordering::Relaxed);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            HELD.fetch_sub(layout.size(), Ordering::Relaxed);
            HELD.fetch_add(new_size, Ordering::Relaxed);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

const RATE_HZ: u32 = 250;
/// The app's frame: the bytes of a sixtieth of a second are fed at once.
const FRAME_S: f64 = 1.0 / 60.0;
/// Each kind of damage lasts this long, in turn.
const STRETCH_S: u32 = 10;
/// The vehicle reboots (its clock back to 0) this often.
const REBOOT_S: u32 = 150;

/// The ways a stretch of the stream is damaged.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Damage {
    Clean,
    Garbage,
    BadChecksum,
    Cut,
    UnknownIds,
    ZeroQuaternions,
    NanQuaternions,
    TimeBack,
    Flood,
    NewSystems,
}

const DAMAGES: [Damage; 10] = [
    Damage::Clean,
    Damage::Garbage,
    Damage::BadChecksum,
    Damage::Cut,
    Damage::UnknownIds,
    Damage::ZeroQuaternions,
    Damage::NanQuaternions,
    Damage::TimeBack,
    Damage::Flood,
    Damage::NewSystems,
];

/// The vehicle and what it has sent.
struct Vehicle {
    sequence: u8,
    /// A small deterministic generator for garbage bytes.
    seed: u64,
    strangers: u32,
}

impl Vehicle {
    fn frame(&mut self, system: u8, message: &MavMessage) -> Vec<u8> {
        let header = MavHeader {
            system_id: u32::from(system),
            component_id: 1,
            sequence: self.sequence,
        };
        self.sequence = self.sequence.wrapping_add(1);
        let mut bytes = Vec::new();
        mavlink::write_v2_msg(&mut bytes, header, message).expect("a frame");
        bytes
    }

    fn noise(&mut self, n: usize) -> Vec<u8> {
        (0..n)
            .map(|_| {
                self.seed ^= self.seed << 13;
                self.seed ^= self.seed >> 7;
                self.seed ^= self.seed << 17;
                self.seed as u8
            })
            .collect()
    }

    /// Sample `k` of the flight (k / 250 s from the start), damaged as its stretch says.
    fn sample(&mut self, k: u32, out: &mut Vec<u8>) {
        let t = f64::from(k) / f64::from(RATE_HZ);
        let second = k / RATE_HZ;
        let damage = DAMAGES[(second / STRETCH_S) as usize % DAMAGES.len()];
        let boot_ms = (k % (REBOOT_S * RATE_HZ)) * 1000 / RATE_HZ;
        if k.is_multiple_of(RATE_HZ) {
            let heartbeat = MavMessage::HEARTBEAT(HEARTBEAT_DATA {
                mavtype: MavType::MAV_TYPE_FIXED_WING,
                autopilot: MavAutopilot::MAV_AUTOPILOT_PX4,
                mavlink_version: 3,
                ..Default::default()
            });
            out.extend(self.frame(1, &heartbeat));
        }
        // Loops (pitch at 0.5 rad/s) with a slow roll: the attitude goes through both poles.
        let (pitch, roll) = (0.5 * t, 0.3 * (0.2 * t).sin());
        let (cp, sp, cr, sr) = (
            (pitch / 2.0).cos(),
            (pitch / 2.0).sin(),
            (roll / 2.0).cos(),
            (roll / 2.0).sin(),
        );
        let mut q = [
            (cp * cr) as f32,
            (cp * sr) as f32,
            (sp * cr) as f32,
            (-sp * sr) as f32,
        ];
        let mut ms = boot_ms;
        match damage {
            Damage::ZeroQuaternions if k.is_multiple_of(5) => q = [0.0; 4],
            Damage::NanQuaternions if k.is_multiple_of(5) => q[0] = f32::NAN,
            Damage::TimeBack if k.is_multiple_of(50) => ms = ms.saturating_sub(100),
            _ => {}
        }
        let attitude = MavMessage::ATTITUDE_QUATERNION(ATTITUDE_QUATERNION_DATA {
            time_boot_ms: ms,
            q1: q[0],
            q2: q[1],
            q3: q[2],
            q4: q[3],
            rollspeed: (0.06 * (0.2 * t).cos()) as f32,
            pitchspeed: 0.5,
            yawspeed: 0.0,
            repr_offset_q: [0.0; 4],
        });
        let mut frame = self.frame(1, &attitude);
        match damage {
            Damage::Garbage => {
                let n = 17 + (k % 40) as usize;
                out.extend(self.noise(n));
            }
            Damage::BadChecksum if k.is_multiple_of(5) => {
                let last = frame.len() - 1;
                frame[last] ^= 0x5a;
            }
            Damage::Cut if k.is_multiple_of(5) => frame.truncate(frame.len() / 2),
            Damage::UnknownIds => {
                // A MAVLink 2 frame of message id 0xABCDEF, which no dialect defines.
                let mut unknown = vec![0xfd, 8, 0, 0, self.sequence, 1, 1, 0xef, 0xcd, 0xab];
                unknown.extend(self.noise(10));
                self.sequence = self.sequence.wrapping_add(1);
                out.extend(unknown);
            }
            Damage::NewSystems => {
                self.strangers += 1;
                let stranger = 2 + (self.strangers % 250) as u8;
                out.extend(self.frame(stranger, &attitude));
            }
            _ => {}
        }
        let copies = if damage == Damage::Flood { 10 } else { 1 };
        for _ in 0..copies {
            out.extend_from_slice(&frame);
        }
        if k.is_multiple_of(10) {
            let hud = MavMessage::VFR_HUD(VFR_HUD_DATA {
                airspeed: 60.0,
                alt: 500.0 + (10.0 * t.sin()) as f32,
                ..Default::default()
            });
            out.extend(self.frame(1, &hud));
            let position = MavMessage::LOCAL_POSITION_NED(LOCAL_POSITION_NED_DATA {
                time_boot_ms: boot_ms,
                x: (60.0 * t) as f32,
                z: -500.0,
                ..Default::default()
            });
            out.extend(self.frame(1, &position));
        }
    }
}

fn mib(bytes: usize) -> f64 {
    bytes as f64 / (1024.0 * 1024.0)
}

fn main() {
    let full = std::env::args().any(|a| a == "--bench");
    // The app's own windows in full; as a test, a one-minute stream window (the views keep
    // two minutes whatever the stream keeps).
    let (minutes, window_s) = if full {
        (20u32, LiveConfig::WINDOW_DEFAULT_S)
    } else {
        (4, 60.0)
    };
    let config = LiveConfig {
        window_s,
        ..LiveConfig::default()
    };
    let (mut model, _) = AppModel::new(&AppOptions::default());
    model.connect_live("udpin:0.0.0.0:14550", config);
    model.live_link_state(LinkState::Open, 0.0);
    let mut cli = LiveStream::new(config);
    let mut vehicle = Vehicle {
        sequence: 0,
        seed: 0x9e37_79b9_7f4a_7c15,
        strangers: 0,
    };
    let frames = (f64::from(minutes * 60) / FRAME_S).round() as u32;
    let per_frame = f64::from(RATE_HZ) * FRAME_S;
    let mut k = 0u32;
    let mut bytes = Vec::new();
    let mut switches = 0usize;
    // The heap at the end of each minute.
    let mut heap = Vec::new();
    let start = Instant::now();
    println!("minute  heap MiB  stream samples  view samples  systems  switches");
    for frame in 1..=frames {
        let now = f64::from(frame) * FRAME_S;
        bytes.clear();
        while f64::from(k) < f64::from(frame) * per_frame {
            vehicle.sample(k, &mut bytes);
            k += 1;
        }
        model.feed_live(&bytes, now);
        model.advance(FRAME_S);
        std::hint::black_box(model.readout());
        cli.feed(&bytes);
        switches += cli.take_switches().len();
        if frame.is_multiple_of(3600) {
            let minute = frame / 3600;
            let live = model.live().expect("still live");
            let view = model.replay().map_or(0, |r| r.log().len());
            heap.push(HELD.load(Ordering::Relaxed));
            println!(
                "{minute:>6}  {:>8.1}  {:>14}  {:>12}  {:>7}  {:>8}",
                mib(*heap.last().unwrap()),
                live.stream().len(),
                view,
                live.stream().vehicles().len(),
                switches
            );
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    let live = model.live().expect("still live");
    let counts = live.stream().counts();
    println!(
        "{minutes} minutes of stream in {elapsed:.1} s ({:.0}× real time): {} frames, {} bytes in no frame, {} samples, {} skipped, {} let go, {} notes",
        f64::from(minutes * 60) / elapsed,
        counts.link.frames,
        counts.link.bytes_outside_frames,
        counts.samples,
        counts.skipped,
        counts.let_go,
        live.stream().notes().len()
    );

    // The damage was seen, counted and passed over, and the vehicle followed to the end.
    assert!(counts.link.bytes_outside_frames > 0 && counts.skipped > 0);
    assert!(counts.let_go > 0, "the window let samples go");
    assert_eq!(
        cli.counts().samples,
        counts.samples,
        "both followed the same samples"
    );
    assert!(live.stream().vehicles().len() <= MAX_SYSTEMS);
    let kept = live.stream().len() as f64;
    assert!(
        kept <= window_s * f64::from(RATE_HZ) + 2.0,
        "{kept} samples kept"
    );
    assert!(
        live.stream()
            .notes()
            .iter()
            .any(|n| n.contains("clock went back")),
        "{:?}",
        live.stream().notes()
    );
    // Once both windows are full (the stream's, and the views' two minutes), the heap stays
    // within a tenth (the views let samples go a tenth of their window at a time) and 1 MiB
    // (the allocator's and the queues' slack) of what it held then.
    let full_at = (window_s.max(120.0) / 60.0).ceil() as usize + 1;
    let settled = heap[full_at - 1];
    let most = heap[full_at - 1..].iter().copied().max().unwrap();
    println!(
        "heap once the windows were full (minute {full_at}): {:.1} MiB; the most after: {:.1} MiB",
        mib(settled),
        mib(most)
    );
    assert!(
        most as f64 <= 1.1 * settled as f64 + 1024.0 * 1024.0,
        "the heap grew from {settled} to {most} bytes after the windows were full"
    );
}
