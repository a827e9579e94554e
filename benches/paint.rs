//! The GPU's part of one app frame: the full layout at 1280×720 mid-hammerhead, painted as the
//! app paints it (the views' render passes, then egui's pass over them) into a texture, waiting
//! until the GPU has finished. On a machine without a GPU this is the software rasteriser's
//! time: lavapipe by default, or the SwiftShader that the browser tests draw with, from
//! Chromium's copy of it:
//!
//! VK_ICD_FILENAMES=/usr/lib/chromium/vk_swiftshader_icd.json cargo bench --bench paint
//!
//! Three cases: the views (with the frame's layout on the CPU, which queues them: about 1 ms
//! natively, `cargo bench --bench frame`), egui's pass alone (over the views as they were last
//! drawn), and both, as one frame.

use std::hint::black_box;

use criterion::Criterion;
use eframe::{egui, egui_wgpu};
use stereoflight::autopilot::Figure;
use stereoflight::ui::atlas::GpuViews;
use stereoflight::ui::headless::{self, HeadlessApp, ViewWork};

const SIZE: [u32; 2] = [1280, 720];
/// What egui draws into in the browser: a plain RGBA8 canvas.
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

fn main() {
    let Some(state) = headless::render_state(FORMAT) else {
        println!("no GPU adapter: nothing to measure (install mesa-vulkan-drivers)");
        return;
    };
    println!(
        "adapter: {} ({:?})",
        state.adapter.get_info().name,
        state.adapter.get_info().backend
    );
    let mut criterion = Criterion::default().configure_from_args().sample_size(20);
    let (mut app, _) = HeadlessApp::new("", egui::vec2(SIZE[0] as f32, SIZE[1] as f32));
    app.model.start_figure(Figure::Hammerhead);
    for _ in 0..(6 * 60) {
        app.model.advance(1.0 / 60.0);
    }
    app.model.play();
    let mut views = GpuViews::new(&state);
    let target = state.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("canvas"),
        size: wgpu::Extent3d {
            width: SIZE[0],
            height: SIZE[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    let target = target.create_view(&Default::default());
    let screen = egui_wgpu::ScreenDescriptor {
        size_in_pixels: SIZE,
        pixels_per_point: 1.0,
    };
    // One frame of layout, as the app runs it: the views are drawn into their atlas at the end
    // of the pass; egui's output is returned tessellated, with the views' commands.
    let mut layout = |views: &mut GpuViews| {
        let (out, commands) = app.frame_with(vec![], Some(views), ViewWork::Return);
        headless::update_textures(&state, &out.textures_delta);
        (
            app.ctx.tessellate(out.shapes, out.pixels_per_point),
            commands,
        )
    };
    let submit = |commands: Option<wgpu::CommandBuffer>| {
        state.queue.submit(commands);
    };
    let paint_egui = |primitives: &[egui::ClippedPrimitive], views: Option<wgpu::CommandBuffer>| {
        headless::paint_egui(&state, &target, &screen, primitives, views);
    };
    let wait = || {
        state
            .device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("the GPU finishes");
    };
    // A few frames first: fonts, textures and pipelines are made on the first.
    for _ in 0..3 {
        let (primitives, commands) = layout(&mut views);
        paint_egui(&primitives, commands);
        wait();
    }
    let (primitives, commands) = layout(&mut views);
    submit(commands);
    wait();
    submit(layout(&mut views).1);
    wait();
    let (written, drawn_from) = views.renderer().segment_bytes();
    println!(
        "one frame writes {:.0} kB of line segments, of the {:.0} kB it draws from",
        written as f64 / 1e3,
        drawn_from as f64 / 1e3
    );
    let mut group = criterion.benchmark_group("paint_1280x720");
    group.bench_function("views", |b| {
        b.iter(|| {
            submit(layout(&mut views).1);
            wait();
        })
    });
    group.bench_function("egui_pass", |b| {
        b.iter(|| {
            paint_egui(black_box(&primitives), None);
            wait();
        })
    });
    group.bench_function("frame", |b| {
        b.iter(|| {
            let (primitives, commands) = layout(&mut views);
            paint_egui(&primitives, commands);
            wait();
        })
    });
    group.finish();
    criterion.final_summary();
}
