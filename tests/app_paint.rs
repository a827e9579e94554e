//! The app's frame painted as eframe paints it, on whatever adapter exists (lavapipe in CI): the
//! views are drawn into their shared texture at the end of egui's pass and handed to egui as a
//! paint callback, whose commands egui submits before its own pass draws the views' images from
//! that texture. Each view on the painted screen shows its picture.
#![cfg(feature = "app")]

use eframe::{egui, egui_wgpu};
use stereoflight::autopilot::Figure;
use stereoflight::render::offscreen;
use stereoflight::ui::atlas::GpuViews;
use stereoflight::ui::headless::{self, HeadlessApp, ViewWork};
use stereoflight::ui::log_panel::LogRequest;

const SIZE: [u32; 2] = [1280, 720];
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The screen after three frames of the app mid-hammerhead, painted as eframe paints them, and
/// where the views were laid out. With `hand` the views' commands go to egui as the app hands
/// them; without, they are made and dropped (what the screen shows if they never reach the GPU).
fn paint(hand: bool) -> (image::RgbaImage, Vec<(String, egui::Rect)>) {
    paint_after(hand, |app| {
        app.model.start_figure(Figure::Hammerhead);
        for _ in 0..(6 * 60) {
            app.model.advance(1.0 / 60.0);
        }
    })
}

/// [`paint`] of the app as `setup` leaves it.
fn paint_after(
    hand: bool,
    setup: impl Fn(&mut HeadlessApp),
) -> (image::RgbaImage, Vec<(String, egui::Rect)>) {
    let state = headless::render_state(FORMAT)
        .expect("no GPU adapter (install mesa-vulkan-drivers for lavapipe)");
    let (mut app, _) = HeadlessApp::new("", egui::vec2(SIZE[0] as f32, SIZE[1] as f32));
    setup(&mut app);
    let mut views = GpuViews::new(&state);
    let gpu = offscreen::Gpu {
        device: state.device.clone(),
        queue: state.queue.clone(),
        adapter: state.adapter.get_info(),
    };
    let texture = offscreen::target_texture(&gpu, FORMAT, SIZE[0], SIZE[1]);
    let target = texture.create_view(&Default::default());
    let screen = egui_wgpu::ScreenDescriptor {
        size_in_pixels: SIZE,
        pixels_per_point: 1.0,
    };
    // The layout settles over the first frames.
    for _ in 1..=3 {
        let work = if hand {
            ViewWork::HandToEgui
        } else {
            ViewWork::Return
        };
        // Without `hand`, the views' commands are dropped here.
        let (out, _dropped) = app.frame_with(vec![], Some(&mut views), work);
        headless::update_textures(&state, &out.textures_delta);
        let primitives = app.ctx.tessellate(out.shapes, out.pixels_per_point);
        headless::paint_egui(&state, &target, &screen, &primitives, None);
    }
    let picture = offscreen::read_texture(&gpu, &texture, SIZE[0], SIZE[1]).unwrap();
    let views = app
        .rects()
        .into_iter()
        .filter(|(name, _)| name.starts_with("view:"))
        .collect();
    (picture, views)
}

#[test]
fn every_view_of_a_painted_frame_shows_its_picture() {
    let (painted, views) = paint(true);
    // To look at it: STEREOFLIGHT_PAINT_PNG=/tmp/frame.png cargo test --test app_paint
    if let Ok(path) = std::env::var("STEREOFLIGHT_PAINT_PNG") {
        painted.save(&path).expect("the PNG is written");
    }
    let (undrawn, undrawn_views) = paint(false);
    every_view_shows_a_picture(&painted, &undrawn, &views, &undrawn_views);
}

/// JSBSim's F-16 over the top, replayed: every view draws the log.
#[test]
fn a_replayed_log_paints_every_view() {
    let open = |app: &mut HeadlessApp| {
        let path =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/logs/jsbsim/f16-loop.csv");
        let log = LogRequest::Path(path).read().expect("the JSBSim log reads");
        app.model.open_log(log);
        app.model.seek_log(10.4);
    };
    let (painted, views) = paint_after(true, open);
    // STEREOFLIGHT_PAINT_LOG_PNG=/tmp/log.png cargo test --test app_paint
    if let Ok(path) = std::env::var("STEREOFLIGHT_PAINT_LOG_PNG") {
        painted.save(&path).expect("the PNG is written");
    }
    let (undrawn, undrawn_views) = paint_after(false, open);
    every_view_shows_a_picture(&painted, &undrawn, &views, &undrawn_views);
}

fn every_view_shows_a_picture(
    painted: &image::RgbaImage,
    undrawn: &image::RgbaImage,
    views: &[(String, egui::Rect)],
    undrawn_views: &[(String, egui::Rect)],
) {
    assert_eq!(views, undrawn_views, "the two runs laid out the same views");
    assert!(views.len() >= 4, "views laid out: {views:?}");
    for (name, rect) in views {
        let (x0, y0) = (rect.min.x.max(0.0) as u32, rect.min.y.max(0.0) as u32);
        let (x1, y1) = (
            (rect.max.x as u32).min(SIZE[0]),
            (rect.max.y as u32).min(SIZE[1]),
        );
        let (mut colours, mut changed, mut all) = (std::collections::HashSet::new(), 0, 0);
        for y in y0..y1 {
            for x in x0..x1 {
                let p = painted.get_pixel(x, y).0;
                colours.insert([p[0] >> 3, p[1] >> 3, p[2] >> 3]);
                changed += usize::from(p != undrawn.get_pixel(x, y).0);
                all += 1;
            }
        }
        // The labels and captions egui writes over a view are there either way.
        assert!(
            changed * 10 >= all * 9,
            "{name} at {rect:?}: only {changed} of {all} pixels differ from the undrawn view"
        );
        assert!(
            colours.len() >= 12,
            "{name} at {rect:?} shows {} colours: not a picture",
            colours.len()
        );
    }
}
