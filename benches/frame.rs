//! The CPU work of one app frame: what the views and plots read off the model (trails on both
//! planes, the flight path, the plot series), the scenes of the four views of the full layout,
//! and the whole frame without the GPU (the model's step, egui's layout of every panel and view,
//! and its tessellation), mid-hammerhead with two minutes of history, at 1280×720.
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
    group.finish();
    criterion.final_summary();
}
