//! Offscreen frame time at 1280×720 on whatever adapter exists (lavapipe without a GPU): scene
//! building alone, and build + render + wait for the GPU, for the sphere, overview and nadir
//! views, multisampled (as on a GPU) and with one sample a pixel (as the app draws on a software
//! adapter).
//!
//! cargo bench --bench render        (or: cargo xtask bench)

use std::hint::black_box;

use criterion::Criterion;
use stereoflight::attitude::{Chart, Euler, SwitchingConfig};
use stereoflight::render::{Renderer, offscreen};
use stereoflight::scene::{self, SceneInput, View, ViewSettings};

fn main() {
    let mut criterion = Criterion::default().configure_from_args().sample_size(20);
    let gpu = match offscreen::Gpu::headless() {
        Ok(gpu) => gpu,
        Err(e) => {
            eprintln!("render benchmark skipped: {e}");
            return;
        }
    };
    println!("adapter: {} ({:?})", gpu.adapter.name, gpu.adapter.backend);
    let mut renderer = Renderer::new(&gpu.device, &gpu.queue, offscreen::FORMAT);
    let mut single = Renderer::with_samples(&gpu.device, &gpu.queue, offscreen::FORMAT, 1);
    let (width, height) = (1280, 720);
    let target = offscreen::target_texture(&gpu, offscreen::FORMAT, width, height);
    let view = target.create_view(&Default::default());
    let trail: Vec<_> = (0..600)
        .map(|k| nalgebra::Vector2::new((k as f64 * 0.01).cos(), (k as f64 * 0.013).sin()) * 1.2)
        .collect();
    let scene_for = |m: nalgebra::Matrix3<f64>, v: View| {
        let scene_input =
            SceneInput::still(m, Chart::Euler, SwitchingConfig::default().threshold())
                .with_trails(&trail, &trail);
        scene::build(&scene_input, &ViewSettings::new(v))
    };
    let mut group = criterion.benchmark_group("frame_1280x720");
    for v in [View::Sphere, View::Overview, View::Nadir] {
        let mut k = 0.0_f64;
        let mut input = move || {
            k += 0.01;
            Euler::new(k, 0.6 * k.sin(), 0.3).earth_from_body()
        };
        group.bench_function(format!("{}_build_scene", v.name()), |b| {
            b.iter(|| {
                let m = input();
                black_box(scene_for(m, v))
            })
        });
        for (name, renderer) in [
            ("build_render_wait", &mut renderer),
            ("build_render_wait_1_sample", &mut single),
        ] {
            group.bench_function(format!("{}_{name}", v.name()), |b| {
                b.iter(|| {
                    let m = input();
                    let s = scene_for(m, v);
                    renderer.render(&s, &view, width, height);
                    gpu.device
                        .poll(wgpu::PollType::wait_indefinitely())
                        .expect("the GPU finishes the frame");
                })
            });
        }
    }
    group.finish();
    criterion.final_summary();
}
