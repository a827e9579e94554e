//! The live source without a network: MAVLink streams written by the `mavlink` crate's encoder
//! (and damaged on purpose) fed to `LiveStream` as a link would, in pieces. The tests against
//! a real peer, pymavlink over UDP and TCP, are in tests/live_peer.rs.

mod support;

use mavlink::dialects::common::{MavAutopilot, MavMessage, MavType};
use stereoflight::attitude::{Attitude, Chart};
use stereoflight::live::{LiveConfig, LiveStream, MavlinkDecoder};
use stereoflight::log::body_frame::BodyFrame;
use stereoflight::log::{AnalysisConfig, LogAnalysis, SkipReason};
use support::mavlink_stream::{Sender, pull_over};

fn fed_in_pieces(bytes: &[u8], piece: usize, config: LiveConfig) -> LiveStream {
    let mut stream = LiveStream::new(config);
    for chunk in bytes.chunks(piece) {
        stream.feed(chunk);
    }
    stream
}

#[test]
fn a_pull_over_the_top_switches_into_the_zenith_chart_and_out_as_a_log_would() {
    let bytes = pull_over(1, MavType::MAV_TYPE_FIXED_WING);
    for piece in [1, 7, 280, 1 << 20] {
        let mut stream = fed_in_pieces(&bytes, piece, LiveConfig::default());
        assert_eq!(stream.len(), 400, "piece {piece}");
        let switches = stream.take_switches();
        let charts: Vec<_> = switches.iter().map(|s| (s.from, s.to)).collect();
        assert_eq!(
            charts,
            [(Chart::Euler, Chart::Zenith), (Chart::Zenith, Chart::Euler)],
            "piece {piece}"
        );
        // The analysis of the same samples as a log says the same.
        let log = stream.to_log("pull-over").unwrap();
        let analysis = LogAnalysis::of(&log, AnalysisConfig::default());
        assert_eq!(analysis.switch_log().kept(), stream.switch_log().kept());
        assert_eq!(stream.counts().link.bytes_outside_frames, 0);
        assert_eq!(stream.counts().link.lost_frames, 0);
        assert_eq!(log.airspeeds().unwrap()[399], 40.0);
        assert_eq!(log.times()[399], 3.99);
    }
}

#[test]
fn every_message_of_the_common_dialect_is_framed_even_those_whose_checksum_byte_is_zero() {
    let mut s = Sender::new(1);
    let mut ids = Vec::new();
    for id in 0..=u32::from(u16::MAX) {
        if let Some(m) = <MavMessage as mavlink::Message>::default_message_from_id(id) {
            s.send(&m);
            ids.push(id);
        }
    }
    assert!(ids.contains(&395), "the one whose CRC_EXTRA is 0");
    let mut decoder = MavlinkDecoder::new();
    let mut out = Vec::new();
    decoder.feed(&s.bytes, &mut out);
    let counts = decoder.counts();
    assert_eq!(counts.frames as usize, ids.len(), "{counts:?}");
    assert_eq!(counts.bytes_outside_frames, 0);
    assert_eq!(counts.undecodable, 0);
    assert_eq!(out.len(), ids.len());
}

#[test]
fn garbage_bad_checksums_truncated_frames_and_unknown_ids_are_counted_and_passed_over() {
    let mut s = Sender::new(1);
    s.heartbeat(
        MavType::MAV_TYPE_FIXED_WING,
        MavAutopilot::MAV_AUTOPILOT_ARDUPILOTMEGA,
    );
    let mut garbage = 0u64;
    for i in 0..200u32 {
        s.pitch(4 * i, 10.0);
        match i % 4 {
            0 => {
                // Noise with no frame marker in it.
                let noise: Vec<u8> = (0..37u8)
                    .map(|k| k.wrapping_mul(29) | 1)
                    .filter(|&b| b != 0xfd && b != 0xfe)
                    .collect();
                garbage += noise.len() as u64;
                s.bytes.extend(noise);
            }
            1 => {
                // A whole frame with its checksum broken.
                let start = s.bytes.len();
                s.pitch(4 * i + 1, 50.0);
                let end = s.bytes.len();
                s.bytes[end - 1] ^= 0xff;
                garbage += (end - start) as u64;
            }
            2 => {
                // A frame cut in half, then the next one.
                let start = s.bytes.len();
                s.pitch(4 * i + 2, 50.0);
                let half = (s.bytes.len() - start) / 2;
                s.bytes.truncate(start + half);
                garbage += half as u64;
            }
            _ => {
                // A well-formed MAVLink 2 frame of an id no dialect defines (0xABCDE).
                let frame = [
                    0xfd, 4, 0, 0, 0, 1, 1, 0xde, 0xbc, 0x0a, 1, 2, 3, 4, 0x12, 0x34,
                ];
                garbage += frame.len() as u64;
                s.bytes.extend(frame);
            }
        }
    }
    let stream = fed_in_pieces(&s.bytes, 33, LiveConfig::default());
    let counts = stream.counts();
    assert_eq!(stream.len(), 200, "every good sample and none of the bad");
    assert!(
        counts.link.bytes_outside_frames >= garbage,
        "{counts:?} < {garbage}"
    );
    // A cut frame's second half is passed over with what follows it; the senders' sequence
    // shows the frames that did not arrive (the broken and the cut ones).
    assert_eq!(counts.link.lost_frames, 100, "{counts:?}");
    assert_eq!(counts.link.frames, 201);
    let log = stream.to_log("damaged").unwrap();
    assert!(
        log.attitudes()
            .iter()
            .all(|q| (q.norm() - 1.0).abs() < 1e-12)
    );
}

#[test]
fn a_zero_quaternion_and_time_going_back_are_skipped_and_a_reboot_is_followed() {
    let mut s = Sender::new(1);
    s.heartbeat(
        MavType::MAV_TYPE_FIXED_WING,
        MavAutopilot::MAV_AUTOPILOT_PX4,
    );
    for i in 0..100u32 {
        if i == 50 {
            s.quaternion(4 * i, [0.0; 4], [0.0; 4]);
            s.quaternion(4 * i, [f32::NAN, 0.0, 0.0, 0.0], [0.0; 4]);
            // A sample from the past, then one repeated.
            s.pitch(4, 0.0);
            s.pitch(4 * (i - 1), 0.0);
        }
        s.pitch(4 * i, 5.0);
    }
    // The vehicle reboots: its clock starts again from 0 and stays there.
    for i in 0..60u32 {
        s.pitch(10 * i, 5.0);
    }
    let stream = fed_in_pieces(&s.bytes, 64, LiveConfig::default());
    let log = stream.to_log("reboot").unwrap();
    let reasons: Vec<_> = log
        .source
        .skipped
        .iter()
        .map(|k| (k.reason, k.count))
        .collect();
    assert_eq!(
        reasons,
        [
            (SkipReason::ZeroQuaternion, 1),
            (SkipReason::NotFinite, 1),
            (
                SkipReason::TimeBackwards,
                1 + stereoflight::live::stream::REBOOT_SAMPLES as usize - 1
            ),
            (SkipReason::RepeatedTime, 1),
        ],
        "{:?}",
        log.source.skipped
    );
    assert!(
        log.source
            .notes
            .iter()
            .any(|n| n.contains("clock went back")),
        "{:?}",
        log.source.notes
    );
    let t = log.times();
    assert!(t.windows(2).all(|w| w[1] > w[0]), "times go on increasing");
    assert_eq!(
        log.len(),
        100 + 60 - (stereoflight::live::stream::REBOOT_SAMPLES as usize - 1)
    );
}

#[test]
fn attitude_euler_angles_are_used_until_the_first_quaternion_and_said_to_be_singular() {
    let mut s = Sender::new(1);
    s.heartbeat(
        MavType::MAV_TYPE_FIXED_WING,
        MavAutopilot::MAV_AUTOPILOT_PX4,
    );
    for i in 0..10u32 {
        s.euler(10 * i, 0.0, 0.2, 0.0);
    }
    let mut stream = fed_in_pieces(&s.bytes, 100, LiveConfig::default());
    assert_eq!(stream.len(), 10);
    assert!(!stream.has_quaternion());
    assert!(
        stream.notes()[0].contains("singular at θ = ±90°"),
        "{:?}",
        stream.notes()
    );
    let mut s = Sender::new(1);
    for i in 10..20u32 {
        // Both, for the same instants: the quaternion wins.
        s.euler(10 * i, 0.0, 0.2, 0.0);
        s.pitch(10 * i, 30.0);
    }
    stream.feed(&s.bytes);
    assert!(stream.has_quaternion());
    assert_eq!(stream.len(), 20, "{:?}", stream.counts());
    let (_, q) = stream.latest().unwrap();
    let theta = Attitude::Quaternion(q).to_euler().theta.to_degrees();
    assert!((theta - 30.0).abs() < 1e-5, "{theta}");
    assert!(stream.notes()[1].contains("ATTITUDE_QUATERNION arrived"));
}

#[test]
fn the_first_flight_controller_is_followed_and_the_others_listed_until_one_is_picked() {
    let mut gcs = Sender::new(255);
    gcs.heartbeat(MavType::MAV_TYPE_GCS, MavAutopilot::MAV_AUTOPILOT_INVALID);
    let mut a = Sender::new(3);
    let mut b = Sender::new(7);
    b.heartbeat(MavType::MAV_TYPE_QUADROTOR, MavAutopilot::MAV_AUTOPILOT_PX4);
    a.heartbeat(
        MavType::MAV_TYPE_FIXED_WING,
        MavAutopilot::MAV_AUTOPILOT_PX4,
    );
    let mut bytes = gcs.bytes.clone();
    bytes.extend(&b.bytes);
    bytes.extend(&a.bytes);
    let mut a = Sender::new(3);
    let mut b = Sender::new(7);
    for i in 0..50u32 {
        a.pitch(10 * i, 20.0);
        b.pitch(10 * i, -20.0);
    }
    bytes.extend(&a.bytes);
    bytes.extend(&b.bytes);
    let mut stream = fed_in_pieces(&bytes, 50, LiveConfig::default());
    assert_eq!(
        stream.followed(),
        Some(7),
        "the first flight controller heard"
    );
    let systems: Vec<_> = stream.vehicles().iter().map(|v| v.system).collect();
    assert_eq!(systems, [255, 7, 3]);
    assert_eq!(stream.len(), 50);
    assert_eq!(stream.counts().other_systems, 1 + 1 + 50);
    stream.follow_system(3);
    assert_eq!(stream.len(), 0, "the samples of system 7 are let go");
    stream.feed(&{
        let mut a = Sender::new(3);
        a.sequence = 51;
        a.pitch(600, 20.0);
        a.bytes
    });
    assert_eq!(stream.len(), 1);
    assert_eq!(stream.vehicle().unwrap().vehicle_type, Some(1));
    // Picked from the start.
    let stream = fed_in_pieces(
        &bytes,
        50,
        LiveConfig {
            system: Some(3),
            ..LiveConfig::default()
        },
    );
    assert_eq!((stream.followed(), stream.len()), (Some(3), 50));
}

#[test]
fn a_tailsitter_hovering_is_shown_in_its_fixed_wing_frame_at_ninety_degrees_with_no_digit_lost() {
    // PX4 reports a tailsitter in its multicopter frame: a level hover, heading 30°.
    let mut s = Sender::new(1);
    let yaw = 30f64.to_radians() / 2.0;
    let hover = [yaw.cos() as f32, 0.0, 0.0, yaw.sin() as f32];
    for i in 0..500u32 {
        if i == 3 {
            // The heartbeat comes after the first samples: they are turned too.
            s.heartbeat(
                MavType::MAV_TYPE_VTOL_TAILSITTER_QUADROTOR,
                MavAutopilot::MAV_AUTOPILOT_PX4,
            );
        }
        s.quaternion(4 * i, hover, [0.0; 4]);
    }
    let mut stream = fed_in_pieces(&s.bytes, 512, LiveConfig::default());
    assert_eq!(stream.frame(), BodyFrame::Tailsitter);
    let log = stream.to_log("hover").unwrap();
    for q in log.attitudes() {
        let r = Attitude::Quaternion(*q).representations();
        assert!(
            (r.euler.theta.to_degrees() - 90.0).abs() < 1e-5,
            "{:?}",
            r.euler
        );
    }
    // Held in the zenith chart all along, which loses nothing there.
    let switches = stream.take_switches();
    assert!(switches.is_empty(), "{switches:?}");
    assert_eq!(stream.chart(), Some(Chart::Zenith));
    let analysis = LogAnalysis::of(&log, AnalysisConfig::default());
    assert!(analysis.charts().iter().all(|&c| c == Chart::Zenith));
    let sample = analysis.sample(&log, 250);
    assert!(
        sample.digits_lost.zenith.unwrap() < 0.5,
        "{:?}",
        sample.digits_lost
    );
    assert!(sample.digits_lost.euler > 5.0, "{:?}", sample.digits_lost);
    assert!(stream.notes().iter().any(|n| n.contains("tailsitter")));
    // As logged, the same stream is a level hover; the vehicle's offset, as sent, is applied.
    let stream = fed_in_pieces(
        &s.bytes,
        512,
        LiveConfig {
            frame: Some(BodyFrame::AsLogged),
            ..LiveConfig::default()
        },
    );
    let (_, q) = stream.latest().unwrap();
    assert!(Attitude::Quaternion(q).to_euler().theta.abs() < 1e-6);
    let mut with_offset = Sender::new(1);
    let half = std::f32::consts::FRAC_1_SQRT_2;
    with_offset.quaternion(0, hover, [half, 0.0, half, 0.0]);
    let stream = fed_in_pieces(
        &with_offset.bytes,
        512,
        LiveConfig {
            frame: Some(BodyFrame::AsLogged),
            ..LiveConfig::default()
        },
    );
    let (_, q) = stream.latest().unwrap();
    let theta = Attitude::Quaternion(q).to_euler().theta.to_degrees();
    assert!(
        (theta - 90.0).abs() < 1e-4,
        "repr_offset_q applied: {theta}"
    );
}

#[test]
fn a_change_of_frame_turns_every_kept_sample_as_if_shown_so_from_the_start() {
    // A tailsitter that sets a display offset and pulls from a hover through its fixed-wing
    // frame's vertical, its heartbeat heard only after some samples.
    let mut s = Sender::new(1);
    let half = std::f32::consts::FRAC_1_SQRT_2;
    for i in 0..600u32 {
        if i == 40 {
            s.heartbeat(
                MavType::MAV_TYPE_VTOL_TAILSITTER_QUADROTOR,
                MavAutopilot::MAV_AUTOPILOT_PX4,
            );
        }
        let a = (f64::from(i) * 0.3).to_radians() / 2.0;
        let q = [a.cos() as f32, 0.0, a.sin() as f32, 0.0];
        s.quaternion(4 * i, q, [half, 0.0, half, 0.0]);
    }
    let (before, after) = s.bytes.split_at(s.bytes.len() / 2);
    let fed = |config: LiveConfig, turn: Option<Option<BodyFrame>>| {
        let mut stream = LiveStream::new(config);
        stream.feed(before);
        if let Some(frame) = turn {
            stream.set_frame(frame);
        }
        stream.feed(after);
        stream
    };
    let pinned = |frame| LiveConfig {
        frame: Some(frame),
        ..LiveConfig::default()
    };
    for (from, to) in [
        (LiveConfig::default(), Some(BodyFrame::AsLogged)),
        (pinned(BodyFrame::AsLogged), Some(BodyFrame::Tailsitter)),
        (pinned(BodyFrame::AsLogged), None),
        (pinned(BodyFrame::Tailsitter), Some(BodyFrame::AsLogged)),
    ] {
        let turned = fed(from, Some(to));
        let straight = fed(
            LiveConfig {
                frame: to,
                ..LiveConfig::default()
            },
            None,
        );
        assert_eq!(turned.frame(), straight.frame(), "{from:?} → {to:?}");
        let (a, b) = (turned.to_log("a").unwrap(), straight.to_log("b").unwrap());
        assert_eq!(a.times(), b.times());
        // The same numbers to the bit: both are made from the reports the same way.
        assert_eq!(a.attitudes(), b.attitudes(), "{from:?} → {to:?}");
        assert_eq!(a.rates(), b.rates());
        assert_eq!(
            turned.switch_log().kept(),
            straight.switch_log().kept(),
            "{from:?} → {to:?}"
        );
        assert_eq!(turned.chart(), straight.chart());
    }
    // This vehicle's display offset is the tailsitter turn itself: as logged (the offset
    // applied) and in the tailsitter frame (the turn applied to the estimate) agree, and the
    // pull goes through that frame's vertical, so the charts switch.
    let tailsitter = fed(
        pinned(BodyFrame::AsLogged),
        Some(Some(BodyFrame::Tailsitter)),
    );
    let as_logged = fed(
        pinned(BodyFrame::Tailsitter),
        Some(Some(BodyFrame::AsLogged)),
    );
    let (a, b) = (
        tailsitter.to_log("t").unwrap(),
        as_logged.to_log("a").unwrap(),
    );
    for (p, q) in a.attitudes().iter().zip(b.attitudes()) {
        assert!(
            (p.w - q.w).abs() + (p.x - q.x).abs() + (p.y - q.y).abs() + (p.z - q.z).abs() < 1e-12,
            "{p:?} {q:?}"
        );
    }
    assert!(tailsitter.switch_log().total() > 0);
    let when = |s: &LiveStream| -> Vec<_> {
        s.switch_log()
            .kept()
            .iter()
            .map(|c| (c.t, c.from, c.to))
            .collect()
    };
    assert_eq!(when(&tailsitter), when(&as_logged));
}

#[test]
fn the_window_keeps_the_last_minutes_and_memory_stays_bounded() {
    let mut stream = LiveStream::new(LiveConfig {
        window_s: 10.0,
        ..LiveConfig::default()
    });
    // 100 s at 250 Hz, fed a second at a time.
    let mut s = Sender::new(1);
    for second in 0..100u32 {
        s.bytes.clear();
        for k in 0..250u32 {
            s.pitch(
                second * 1000 + 4 * k,
                80.0 * (f64::from(second * 250 + k) / 300.0).sin(),
            );
        }
        stream.feed(&s.bytes);
        assert!(stream.len() <= 2501, "{}", stream.len());
    }
    let log = stream.to_log("window").unwrap();
    assert!((log.duration() - 10.0).abs() < 0.01, "{}", log.duration());
    assert_eq!(stream.counts().let_go, 25_000 - stream.len() as u64);
    assert!(stream.switch_log().total() > 10);
}

#[test]
fn mavlink_one_and_two_are_both_read() {
    let mut s = Sender::new(1);
    s.send_v1(&MavMessage::HEARTBEAT(Default::default()));
    s.pitch(0, 10.0);
    let mut decoder = MavlinkDecoder::new();
    let mut out = Vec::new();
    decoder.feed(&s.bytes, &mut out);
    let versions: Vec<_> = out.iter().map(|r| r.version).collect();
    assert_eq!(versions, [1, 2]);
}

#[test]
fn the_app_model_follows_a_live_stream_in_place_of_the_simulation_and_goes_back_to_it() {
    use stereoflight::app_model::AppModel;
    use stereoflight::options::AppOptions;
    let (mut model, _) = AppModel::new(&AppOptions::default());
    let before = model.readout();
    model.connect_live("udpin:0.0.0.0:14550", LiveConfig::default());
    model.live_link_state(stereoflight::live::LinkState::Open, 0.0);
    assert_eq!(
        model.live_status(0.5).unwrap().to_string(),
        "open, waiting for data"
    );
    let bytes = pull_over(1, MavType::MAV_TYPE_FIXED_WING);
    // Fed as it would arrive: a frame's worth of bytes at a time, the views read after each.
    let pieces: Vec<&[u8]> = bytes.chunks(bytes.len() / 60 + 1).collect();
    let mut charts = Vec::new();
    for (k, piece) in pieces.iter().enumerate() {
        let now = 1.0 + k as f64 / 60.0;
        model.feed_live(piece, now);
        model.advance(1.0 / 60.0);
        let r = model.readout();
        assert_eq!(r.phase, "log");
        if charts.last() != Some(&r.chart) {
            charts.push(r.chart);
        }
        // The readout is the latest sample received.
        let live = model.live().unwrap();
        let (t, _) = live.stream().latest().unwrap();
        assert_eq!(r.t, t);
    }
    assert_eq!(charts, [Chart::Euler, Chart::Zenith, Chart::Euler]);
    assert_eq!(model.switches().count(), 2);
    assert!(matches!(
        model.live_status(2.0).unwrap(),
        stereoflight::live::LiveStatus::Live { .. }
    ));
    let recording = model.live_recording().unwrap();
    let log = stereoflight::log::FlightLog::read_bytes(
        "rec.csv",
        recording.as_bytes(),
        &Default::default(),
    )
    .unwrap();
    assert_eq!(log.len(), 400);
    // The received rates integrated as they came: each scheme's drift now and at its largest
    // is what the log reader finds on the recording of the same samples.
    let offline = LogAnalysis::of(&log, AnalysisConfig::default());
    let live = model.replay().unwrap().live_drift();
    assert_eq!(live.len(), 5);
    for (d, o) in live.iter().zip(&offline.summary.drift) {
        assert_eq!(d.scheme, o.scheme);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1e-9);
        match o.final_rad {
            Some(end) => {
                assert!(close(d.latest, end), "{d:?} {o:?}");
                assert!(
                    d.latest > 1e-3,
                    "the constant rates are not the pull's: {d:?}"
                );
            }
            None => assert!(d.latest.is_nan(), "{d:?} {o:?}"),
        }
        assert!(close(d.largest, o.max_rad), "{d:?} {o:?}");
    }
    assert!(model.replay().unwrap().drift_progress().is_none());
    // Pausing holds the view while the stream goes on; playing goes to the latest.
    model.pause();
    let held = model.readout().t;
    let mut more = Sender::new(1);
    more.sequence = 205;
    for i in 400..450u32 {
        more.pitch(10 * i, 10.0);
    }
    model.feed_live(&more.bytes, 3.0);
    model.advance(1.0 / 60.0);
    assert_eq!(model.readout().t, held);
    model.play();
    model.advance(1.0 / 60.0);
    assert_eq!(model.readout().t, 4.49);
    // Another frame: the samples so far are turned into it and the session goes on, its link
    // and counts kept (the pull-over's vertical is now the tailsitter frame's level flight).
    let frames = model.live().unwrap().stream().counts().link.frames;
    model
        .execute(stereoflight::app_model::Command::SetLiveFrame(Some(
            BodyFrame::Tailsitter,
        )))
        .unwrap();
    let live = model.live().unwrap();
    assert_eq!(live.stream().frame(), BodyFrame::Tailsitter);
    assert_eq!(live.stream().counts().link.frames, frames);
    assert_eq!(live.stream().len(), 450);
    model.advance(1.0 / 60.0);
    assert_eq!(model.readout().t, 4.49);
    assert_eq!(model.replay().unwrap().log().len(), 450);
    model.disconnect_live();
    assert!(model.live().is_none() && model.replay().is_none());
    assert_eq!(model.readout().t, before.t, "the simulation waited");
}

#[test]
fn page_options_pick_the_system_and_the_frame_and_bad_ones_are_named() {
    use stereoflight::app_model::AppModel;
    use stereoflight::options::AppOptions;
    let (options, notices) =
        AppOptions::from_query("live=udpin:127.0.0.1:1&system=7&frame=tailsitter");
    assert!(notices.is_empty(), "{notices:?}");
    let (mut model, _) = AppModel::new(&options);
    let mut a = Sender::new(3);
    let mut b = Sender::new(7);
    a.heartbeat(
        MavType::MAV_TYPE_FIXED_WING,
        MavAutopilot::MAV_AUTOPILOT_PX4,
    );
    b.heartbeat(MavType::MAV_TYPE_QUADROTOR, MavAutopilot::MAV_AUTOPILOT_PX4);
    for i in 0..10u32 {
        a.pitch(10 * i, 20.0);
        b.pitch(10 * i, 0.0);
    }
    model.feed_live(&a.bytes, 0.0);
    model.feed_live(&b.bytes, 0.0);
    let live = model.live().unwrap();
    assert_eq!(live.stream().followed(), Some(7));
    assert_eq!(live.stream().frame(), BodyFrame::Tailsitter);
    // Level in the multicopter frame: 90° nose-up in the fixed-wing one.
    assert!((model.readout().euler_deg[1] - 90.0).abs() < 1e-4);
    for (query, key, says) in [
        ("live=udpin:127.0.0.1:1&system=0", "system", "1 to 255"),
        ("live=udpin:127.0.0.1:1&system=two", "system", "'two'"),
        (
            "live=udpin:127.0.0.1:1&frame=upside",
            "frame",
            "unknown frame 'upside'",
        ),
        ("live=14550", "live", "no scheme"),
    ] {
        let (_, notices) = AppOptions::from_query(query);
        assert!(
            notices
                .iter()
                .any(|n| n.key == key && n.message.contains(says)),
            "{query}: {notices:?}"
        );
    }
    let (options, _) = AppOptions::from_query("system=3");
    let (model, notices) = AppModel::new(&options);
    assert!(model.live().is_none());
    assert!(
        notices
            .iter()
            .any(|n| n.key == "system" && n.message.contains("no live source")),
        "{notices:?}"
    );
}
