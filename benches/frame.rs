//! The CPU work of one app frame: what the views and plots read off the model (trails on both
//! planes, the flight path, the plot series), the scenes of the four views of the full layout,
//! and the whole frame without the GPU (the model's step, egui's layout of every panel and view,
//! and its tessellation), mid-hammerhead with two minutes of history, at 1280×720; and the
//! same frame following a live MAVLink vehicle with two minutes of it in view, without new
//! messages and with 17 new ones a frame (1 000 a second at 60 frames a second: the attitude
//! quaternion and Euler angles, position and HUD at 250 Hz, and a heartbeat), decoded and
//! analysed in the frame.
//!
//! cargo bench --bench frame

use std::hint::black_box;

use criterion::Criterion;
use eframe::egui;
use stereoflight::app_model::AppModel;
use stereoflight::autopilot::Figure;
use stereoflight::options::AppOptions;
use stereoflight::scene::{self, SceneInput, View, ViewSettings};
use stereoflight::ui::headless::HeadlessApp;

fn main() {
    let mut criterion = Criterion::default().configure_from_args().sample_size(30);
    let (mut model, _) = AppModel::new(&AppOptions::default());
    // Two minutes of figures, then into a hammerhead's up line: a full history ring.
    for figure in [
        Figure::Loop,
        Figure::CubanEight,
        Figure::Immelmann,
        Figure::SplitS,
    ] {
        model.start_figure(figure);
        for _ in 0..(25 * 60) {
            model.advance(1.0 / 60.0);
        }
    }
    model.start_figure(Figure::Hammerhead);
    for _ in 0..(6 * 60) {
        model.advance(1.0 / 60.0);
    }
    let mut group = criterion.benchmark_group("app_frame");
    group.bench_function("trails_both_planes", |b| {
        b.iter(|| black_box(model.trails()))
    });
    group.bench_function("flight_path", |b| b.iter(|| black_box(model.flight_path())));
    group.bench_function("plot_points", |b| b.iter(|| black_box(model.plot_points())));
    group.bench_function("readout", |b| b.iter(|| black_box(model.readout())));
    let (trail_n, trail_z) = model.trails();
    let path = model.flight_path();
    let shown = model.shown();
    let input = SceneInput::still(
        shown.state.attitude.earth_from_body(),
        shown.chart,
        model.sim().config().switching.threshold(),
    )
    .with_trails(&trail_n, &trail_z)
    .with_flight(shown.state.position_ned, &path);
    let segments: usize = [View::Flight, View::Sphere, View::Nadir, View::Zenith]
        .iter()
        .map(|&v| {
            let s = scene::build(&input, &ViewSettings::new(v));
            s.lines.len() + s.overlay.len()
        })
        .sum();
    println!("the four views: {segments} line segments");
    group.bench_function("four_scenes", |b| {
        b.iter(|| {
            for v in [View::Flight, View::Sphere, View::Nadir, View::Zenith] {
                black_box(scene::build(&input, &ViewSettings::new(v)));
            }
        })
    });
    model.play();
    let (mut app, _) = HeadlessApp::new("", egui::vec2(1280.0, 720.0));
    app.model = model;
    let mut run = || {
        let out = app.run(vec![]);
        app.ctx.tessellate(out.shapes, out.pixels_per_point)
    };
    // What one frame hands the GPU: each mesh is a draw call, and its vertices and indices are
    // uploaded every frame (in the browser, copied through a call into the page).
    for _ in 0..3 {
        run();
    }
    let primitives = run();
    let (mut meshes, mut vertices, mut indices) = (0, 0, 0);
    for p in &primitives {
        if let egui::epaint::Primitive::Mesh(m) = &p.primitive {
            meshes += 1;
            vertices += m.vertices.len();
            indices += m.indices.len();
        }
    }
    println!(
        "one frame: {meshes} meshes, {vertices} vertices, {indices} indices ({:.0} kB to upload)",
        (vertices * std::mem::size_of::<egui::epaint::Vertex>() + indices * 4) as f64 / 1e3
    );
    group.bench_function("full_layout_ui_and_tessellation", |b| {
        b.iter(|| black_box(run()))
    });
    live_frames(&mut group);
    group.finish();
    criterion.final_summary();
}

/// MAVLink of a vehicle pulling through the vertical over and over at 250 Hz, as one chunk of
/// 17 messages a frame at 60 frames a second, from frame `from` for `count` frames.
fn live_chunks(from: u32, count: u32) -> Vec<Vec<u8>> {
    use mavlink::dialects::common::{
        ATTITUDE_DATA, ATTITUDE_QUATERNION_DATA, HEARTBEAT_DATA, LOCAL_POSITION_NED_DATA,
        MavAutopilot, MavMessage, MavType, VFR_HUD_DATA,
    };
    let mut sequence = 0u8;
    let mut send = |bytes: &mut Vec<u8>, m: &MavMessage| {
        let header = mavlink::MavHeader {
            system_id: 1,
            component_id: 1,
            sequence,
        };
        sequence = sequence.wrapping_add(1);
        mavlink::write_v2_msg(bytes, header, m).expect("a message");
    };
    (from..from + count)
        .map(|frame| {
            let mut bytes = Vec::new();
            send(
                &mut bytes,
                &MavMessage::HEARTBEAT(HEARTBEAT_DATA {
                    mavtype: MavType::MAV_TYPE_FIXED_WING,
                    autopilot: MavAutopilot::MAV_AUTOPILOT_PX4,
                    ..Default::default()
                }),
            );
            for k in 0..4 {
                // 250 Hz: four samples a frame, 4 ms apart, a frame every 16 ms.
                let ms = frame * 16 + k * 4;
                let pitch = (ms as f32 / 1000.0 * 0.6).sin() * 1.7;
                let (s, c) = (pitch / 2.0).sin_cos();
                send(
                    &mut bytes,
                    &MavMessage::ATTITUDE_QUATERNION(ATTITUDE_QUATERNION_DATA {
                        time_boot_ms: ms,
                        q1: c,
                        q3: s,
                        pitchspeed: 0.6,
                        ..Default::default()
                    }),
                );
                send(
                    &mut bytes,
                    &MavMessage::ATTITUDE(ATTITUDE_DATA {
                        time_boot_ms: ms,
                        pitch,
                        ..Default::default()
                    }),
                );
                send(
                    &mut bytes,
                    &MavMessage::LOCAL_POSITION_NED(LOCAL_POSITION_NED_DATA {
                        time_boot_ms: ms,
                        z: -300.0,
                        ..Default::default()
                    }),
                );
                send(
                    &mut bytes,
                    &MavMessage::VFR_HUD(VFR_HUD_DATA {
                        airspeed: 40.0,
                        alt: 300.0,
                        ..Default::default()
                    }),
                );
            }
            bytes
        })
        .collect()
}

fn live_frames(group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>) {
    let (mut app, _) = HeadlessApp::new("live=udpin:127.0.0.1:9", egui::vec2(1280.0, 720.0));
    app.model
        .live_link_state(stereoflight::live::LinkState::Open, 0.0);
    // Two minutes of the vehicle in view first.
    let warm = 120 * 60;
    for chunk in live_chunks(0, warm) {
        app.model.feed_live(&chunk, 0.0);
    }
    for _ in 0..3 {
        app.run(vec![]);
    }
    group.bench_function("live_frame_no_new_messages", |b| {
        b.iter(|| {
            let out = app.run(vec![]);
            black_box(app.ctx.tessellate(out.shapes, out.pixels_per_point))
        })
    });
    let chunks = live_chunks(warm, 40_000);
    let mut next = chunks.iter().cycle();
    group.bench_function("live_frame_17_new_messages", |b| {
        b.iter(|| {
            app.model.feed_live(next.next().expect("a chunk"), 0.0);
            let out = app.run(vec![]);
            black_box(app.ctx.tessellate(out.shapes, out.pixels_per_point))
        })
    });
    let samples = app.model.replay().map_or(0, |r| r.log().len());
    println!("the live view holds {samples} samples");
    link_latency();
}

/// From a datagram sent on this machine to its bytes in the app's hands: the link's reader
/// thread and its queue (the app takes them at the start of its next frame).
fn link_latency() {
    use std::time::{Duration, Instant};
    use stereoflight::live::link::{LinkEvent, LinkReader};
    let port = std::net::UdpSocket::bind("127.0.0.1:0")
        .and_then(|s| s.local_addr())
        .map(|a| a.port())
        .expect("a free port");
    let reader = LinkReader::spawn(
        format!("udpin:127.0.0.1:{port}")
            .parse()
            .expect("an address"),
    );
    let sender = std::net::UdpSocket::bind("127.0.0.1:0").expect("a socket");
    let chunk = &live_chunks(0, 1)[0];
    // Until the link is open.
    while !matches!(
        reader.next(Duration::from_secs(2)),
        Some(LinkEvent::State(stereoflight::live::LinkState::Open)) | None
    ) {}
    let mut waits = Vec::new();
    for _ in 0..500 {
        let sent = Instant::now();
        sender.send_to(chunk, ("127.0.0.1", port)).expect("sent");
        if let Some(LinkEvent::Bytes(_)) = reader.next(Duration::from_secs(1)) {
            waits.push(sent.elapsed().as_secs_f64() * 1e6);
        }
    }
    waits.sort_by(f64::total_cmp);
    if let (Some(median), Some(worst)) = (waits.get(waits.len() / 2), waits.last()) {
        println!(
            "a datagram to the app's queue: median {median:.0} µs, worst {worst:.0} µs of {} sent",
            waits.len()
        );
    }
}
