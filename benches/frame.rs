//! The CPU work of one app frame: what the views and plots read off the lab (trails on both
//! planes, the flight path, the plot series), the scenes of the four views of the full layout,
//! and the whole frame without the GPU (the lab's step, egui's layout of every panel and view,
//! and its tessellation), mid-hammerhead with two minutes of history, at 1280×720.
//!
//! cargo bench --bench frame

#[path = "support/app_input.rs"]
mod app_input;

use std::hint::black_box;

use criterion::Criterion;
use eframe::egui;
use stereoflight::autopilot::Figure;
use stereoflight::lab::Lab;
use stereoflight::options::AppOptions;
use stereoflight::scene::{self, SceneInput, View, ViewSettings};
use stereoflight::ui::Workbench;

fn main() {
    let mut criterion = Criterion::default().configure_from_args().sample_size(30);
    let (mut lab, _) = Lab::new(&AppOptions::default());
    // Two minutes of figures, then into a hammerhead's up line: a full history ring.
    for figure in [
        Figure::Loop,
        Figure::CubanEight,
        Figure::Immelmann,
        Figure::SplitS,
    ] {
        lab.start_figure(figure);
        for _ in 0..(25 * 60) {
            lab.advance(1.0 / 60.0);
        }
    }
    lab.start_figure(Figure::Hammerhead);
    for _ in 0..(6 * 60) {
        lab.advance(1.0 / 60.0);
    }
    let mut group = criterion.benchmark_group("app_frame");
    group.bench_function("trails_both_planes", |b| b.iter(|| black_box(lab.trails())));
    group.bench_function("flight_path", |b| b.iter(|| black_box(lab.flight_path())));
    group.bench_function("plot_points", |b| b.iter(|| black_box(lab.plot_points())));
    group.bench_function("readout", |b| b.iter(|| black_box(lab.readout())));
    let (trail_n, trail_z) = lab.trails();
    let path = lab.flight_path();
    let shown = lab.shown();
    let input = SceneInput::still(
        shown.state.attitude.earth_from_body(),
        shown.chart,
        lab.sim().config().switching.threshold(),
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
    let options = AppOptions::default();
    let mut bench = Workbench::new(&options, vec![]);
    lab.play();
    let ctx = egui::Context::default();
    let mut frame = 0u64;
    let mut run = |frame: u64, lab: &mut Lab| {
        let input = app_input::frame_input(frame, 1280.0, 720.0);
        let out = ctx.run_ui(input, |ui| bench.ui(ui, lab, None, 1.0 / 60.0));
        ctx.tessellate(out.shapes, out.pixels_per_point)
    };
    // What one frame hands the GPU: each mesh is a draw call, and its vertices and indices are
    // uploaded every frame (in the browser, copied through a call into the page).
    for _ in 0..3 {
        frame += 1;
        run(frame, &mut lab);
    }
    let primitives = run(frame + 1, &mut lab);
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
        b.iter(|| {
            frame += 1;
            black_box(run(frame, &mut lab))
        })
    });
    group.finish();
    criterion.final_summary();
}
