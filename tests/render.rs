//! Offscreen rendering on whatever adapter exists (Mesa's lavapipe in CI): golden pictures made on
//! that same software path, and geometric checks that need no golden.
//!
//! STEREOFLIGHT_UPDATE_GOLDEN=1 cargo test --release --test render   rewrites tests/golden/*.png
#![cfg(feature = "app")]

use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

use stereoflight::attitude::{Attitude, Chart, ChartSwitching, Euler, Scheme, SwitchingConfig};
use stereoflight::render::{Job, Renderer, Tile, offscreen};
use stereoflight::scene::{self, Parts, SceneInput, View, ViewSettings, palette};
use stereoflight::sphere::{Plane, Symbol};

const WIDTH: u32 = 640;
const HEIGHT: u32 = 360;

/// One device for the whole test binary (lavapipe is slow to start).
fn gpu() -> &'static Mutex<(offscreen::Gpu, Renderer)> {
    static GPU: OnceLock<Mutex<(offscreen::Gpu, Renderer)>> = OnceLock::new();
    GPU.get_or_init(|| {
        let gpu = offscreen::Gpu::headless().unwrap_or_else(|e| panic!("{e}"));
        let renderer = Renderer::new(&gpu.device, &gpu.queue, offscreen::FORMAT);
        Mutex::new((gpu, renderer))
    })
}

fn regime(euler: Euler) -> Chart {
    ChartSwitching::new(Scheme::ThreeRegime, SwitchingConfig::default())
        .regime_chart(Attitude::Euler(euler).theta())
}

/// The scene of `view` at a still attitude, 1500 m up, with no trails.
fn scene_at(view: View, euler: Euler, parts: Parts) -> scene::Scene {
    let input = SceneInput::still(
        euler.earth_from_body(),
        regime(euler),
        SwitchingConfig::default().threshold(),
    );
    let mut settings = ViewSettings::new(view);
    settings.parts = parts;
    scene::build(&input, &settings)
}

fn picture(view: View, euler: Euler, parts: Parts) -> (image::RgbaImage, scene::Scene) {
    let scene = scene_at(view, euler, parts);
    let mut guard = gpu().lock().unwrap();
    let (gpu, renderer) = &mut *guard;
    let picture = offscreen::render_picture(gpu, renderer, &scene, WIDTH, HEIGHT).unwrap();
    (picture, scene)
}

/// The pixels of two same-sized pictures where some channel differs by more than 40 of 255.
fn differing_pixels(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| p.0.iter().zip(q.0.iter()).any(|(x, y)| x.abs_diff(*y) > 40))
        .count()
}

/// Compares with `tests/golden/NAME.png`. The tolerance (a pixel differs when a channel moves
/// by more than 40 of 255; at most 0.05% of the pixels may differ) absorbs rounding between
/// builds of the same lavapipe; a line moved by one pixel changes ~0.3% and fails.
fn assert_matches_golden(name: &str, actual: &image::RgbaImage) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(format!("{name}.png"));
    if std::env::var_os("STEREOFLIGHT_UPDATE_GOLDEN").is_some()
        || !path.exists() && std::env::var_os("CI").is_none()
    {
        actual.save(&path).unwrap();
        eprintln!("wrote {}", path.display());
        return;
    }
    let golden = image::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8();
    assert_eq!(golden.dimensions(), actual.dimensions(), "{name}");
    let differing = differing_pixels(&golden, actual);
    let allowed = (WIDTH * HEIGHT) as usize / 2000;
    if differing > allowed {
        let failed = std::env::temp_dir().join(format!("{name}-actual.png"));
        actual.save(&failed).ok();
        panic!(
            "{name}: {differing} pixels differ from the golden (allowed {allowed}); this render is at {}",
            failed.display()
        );
    }
}

#[test]
fn golden_fig1_sphere() {
    let (p, _) = picture(
        View::Sphere,
        Euler::from_degrees(15.0, 0.0, 35.0),
        Parts::ALL,
    );
    assert_matches_golden("fig1-sphere", &p);
}

#[test]
fn golden_nose_up_80() {
    let (p, _) = picture(
        View::Sphere,
        Euler::from_degrees(30.0, 80.0, 20.0),
        Parts::ALL,
    );
    assert_matches_golden("nose-up-80-sphere", &p);
    let (p, _) = picture(
        View::Zenith,
        Euler::from_degrees(30.0, 80.0, 20.0),
        Parts::ALL,
    );
    assert_matches_golden("nose-up-80-zenith", &p);
}

#[test]
fn golden_exact_nose_down() {
    let (p, _) = picture(
        View::Sphere,
        Euler::from_degrees(0.0, -90.0, 40.0),
        Parts::ALL,
    );
    assert_matches_golden("nose-down-sphere", &p);
    let (p, _) = picture(
        View::Nadir,
        Euler::from_degrees(0.0, -90.0, 40.0),
        Parts::ALL,
    );
    assert_matches_golden("nose-down-nadir", &p);
}

#[test]
fn golden_overview_mid_hammerhead() {
    // The Extra in the pivot of its hammerhead, flown by the autopilot, with the trails so far.
    use stereoflight::scenario::FlightScenario;
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/hammerhead.toml"
    ))
    .unwrap();
    let mut scenario = FlightScenario::parse(&text, false).unwrap();
    scenario.duration = Some(10.8);
    let run = scenario.run().unwrap();
    let last = run.rows.last().unwrap();
    assert_eq!(last.phase, "pivot");
    let matrix = |r: &stereoflight::scenario::TrajectoryRow| {
        stereoflight::attitude::Quaternion::new(r.qw, r.qx, r.qy, r.qz).earth_from_body()
    };
    let trail = |plane: Plane| {
        run.rows
            .iter()
            .filter_map(|r| plane.project(&Symbol::from_matrix(&matrix(r)).a))
            .collect::<Vec<_>>()
    };
    let (tn, tz) = (trail(Plane::Nadir), trail(Plane::Zenith));
    let input = SceneInput::still(
        matrix(last),
        Chart::Euler,
        SwitchingConfig::default().threshold(),
    )
    .with_trails(&tn, &tz);
    let scene = scene::build(&input, &ViewSettings::new(View::Overview));
    let mut guard = gpu().lock().unwrap();
    let (gpu, renderer) = &mut *guard;
    let p = offscreen::render_picture(gpu, renderer, &scene, WIDTH, HEIGHT).unwrap();
    assert_matches_golden("overview-mid-hammerhead", &p);
}

fn srgb(c: [f32; 4]) -> [u8; 3] {
    [c[0], c[1], c[2]].map(|v| (v * 255.0).round() as u8)
}

fn close(pixel: &image::Rgba<u8>, want: [u8; 3], tolerance: u8) -> bool {
    pixel
        .0
        .iter()
        .zip(want)
        .all(|(a, b)| a.abs_diff(b) <= tolerance)
}

#[test]
fn the_symbol_is_where_the_projection_puts_a_n() {
    // On the nadir plane, the dot of the symbol is drawn at (λ_n, μ_n): project that 3-D point
    // through the scene's own camera and find the dot's colour there.
    for (psi, theta, phi) in [
        (15.0, 0.0, 35.0),
        (-120.0, -40.0, 10.0),
        (200.0, 25.0, -60.0),
    ] {
        let e = Euler::from_degrees(psi, theta, phi);
        let n = e.to_nadir().unwrap();
        let (p, scene) = picture(View::Nadir, e, Parts::ALL);
        let at = scene
            .camera
            .to_pixels(
                glam::Vec3::new(n.lambda as f32, n.mu as f32, 0.5),
                WIDTH,
                HEIGHT,
            )
            .unwrap();
        let pixel = p.get_pixel(at.x as u32, at.y as u32);
        assert!(
            close(pixel, srgb(palette::NOSE), 40),
            "({psi}, {theta}, {phi}): pixel {pixel:?} at {at:?}"
        );
        // And nothing of that colour a symbol's width away from it.
        let off = p.get_pixel((at.x + 30.0) as u32, at.y as u32);
        assert!(!close(off, srgb(palette::NOSE), 40), "{off:?}");
    }
    // Same on the zenith plane, at (λ_z, μ_z).
    let e = Euler::from_degrees(30.0, 70.0, 20.0);
    let z = e.to_zenith().unwrap();
    let (p, scene) = picture(View::Zenith, e, Parts::ALL);
    let at = scene
        .camera
        .to_pixels(
            glam::Vec3::new(z.lambda as f32, z.mu as f32, -0.5),
            WIDTH,
            HEIGHT,
        )
        .unwrap();
    assert!(close(
        p.get_pixel(at.x as u32, at.y as u32),
        srgb(palette::NOSE),
        40
    ));
}

#[test]
fn the_sphere_has_the_silhouette_the_camera_predicts() {
    // The overview looks at S's centre from a known distance: S's outline is a circle of radius
    // (H/2)·tan(asin(r/d))/tan(fov/2) pixels.
    let only_sphere = Parts {
        sphere: true,
        ..Parts::NONE
    };
    let (p, scene) = picture(View::Overview, Euler::new(0.0, 0.0, 0.0), only_sphere);
    let d = scene.camera.eye.length();
    let scene::Projection::Perspective { fov_y } = scene.camera.projection else {
        panic!()
    };
    let expected = (HEIGHT as f32 / 2.0) * (0.5 / d).asin().tan() / (fov_y / 2.0).tan();
    let background = *p.get_pixel(2, 2);
    let (cx, cy) = (WIDTH / 2, HEIGHT / 2);
    for direction in [(1i32, 0i32), (-1, 0), (0, 1), (0, -1)] {
        let mut edge = 0;
        for k in 0..(HEIGHT / 2) as i32 {
            let (x, y) = (cx as i32 + direction.0 * k, cy as i32 + direction.1 * k);
            if p.get_pixel(x as u32, y as u32)
                .0
                .iter()
                .zip(background.0.iter())
                .any(|(a, b)| a.abs_diff(*b) > 3)
            {
                edge = k;
            }
        }
        assert!(
            (edge as f32 - expected).abs() <= 2.0,
            "silhouette radius {edge} px toward {direction:?}, expected {expected:.1}"
        );
    }
}

#[test]
fn nothing_is_drawn_when_every_part_is_off() {
    for view in View::ALL {
        let (p, scene) = picture(view, Euler::from_degrees(15.0, 0.0, 35.0), Parts::NONE);
        assert!(
            scene.lines.is_empty() && scene.overlay.is_empty() && scene.labels.is_empty(),
            "{view:?}"
        );
        let first = *p.get_pixel(0, 0);
        assert!(
            p.pixels().all(|q| *q == first),
            "{view:?}: something was drawn"
        );
        // ...and with every part on, plenty is.
        let (full, _) = picture(view, Euler::from_degrees(15.0, 0.0, 35.0), Parts::ALL);
        let changed = full.pixels().filter(|q| **q != first).count();
        assert!(
            changed > (WIDTH * HEIGHT / 50) as usize,
            "{view:?}: only {changed} pixels drawn"
        );
    }
}

/// The app draws all its views of a frame in one batch (one upload per buffer, one submission):
/// each picture of a batch is the picture drawn alone, also at sizes that differ.
#[test]
fn a_batch_draws_each_picture_as_alone() {
    let euler = Euler {
        psi: 0.4,
        theta: 1.2,
        phi: -0.3,
    };
    let scenes = batch_scenes(euler);
    let mut guard = gpu().lock().unwrap();
    let (gpu, renderer) = &mut *guard;
    let alone = draw_alone(gpu, renderer, &scenes);
    let batched = draw_batch(gpu, renderer, &scenes);
    for (k, ((view, ..), (batched, alone))) in
        BATCH.iter().zip(batched.iter().zip(&alone)).enumerate()
    {
        assert!(
            batched.pixels().any(|p| p.0 != alone.get_pixel(0, 0).0),
            "{view:?}: the picture is one colour"
        );
        assert!(
            batched == alone,
            "picture {k} ({view:?}) of the batch differs from the picture drawn alone"
        );
    }
}

/// Where [`BATCH`]'s pictures lie in one texture of [`ATLAS`] when drawn as tiles: at odd
/// offsets, a few pixels apart.
const TILE_ORIGINS: [(u32, u32); 4] = [(3, 2), (650, 5), (1, 370), (645, 373)];
const ATLAS: (u32, u32) = (980, 740);

/// The app draws its views as tiles of one texture in one pass: each tile is the picture drawn
/// alone at the tile's size, with its own background, and the texture around the tiles keeps
/// the background that covers most of them (here the sphere's and the nadir plane's).
#[test]
fn tiles_of_one_texture_draw_each_picture_as_alone() {
    let euler = Euler {
        psi: 0.4,
        theta: 1.2,
        phi: -0.3,
    };
    let mut scenes = batch_scenes(euler);
    // A background of its own, so a tile that drew none would show.
    scenes[3].clear = [0.5, 0.1, 0.2, 1.0];
    let mut guard = gpu().lock().unwrap();
    let (gpu, renderer) = &mut *guard;
    let alone = draw_alone(gpu, renderer, &scenes);
    let texture = offscreen::target_texture(gpu, renderer.format(), ATLAS.0, ATLAS.1);
    let target = texture.create_view(&Default::default());
    let tiles: Vec<_> = scenes
        .iter()
        .zip(BATCH.iter().zip(TILE_ORIGINS))
        .map(|(scene, ((_, width, height), (x, y)))| Tile {
            scene,
            x,
            y,
            width: *width,
            height: *height,
            margin: 1,
        })
        .collect();
    let commands = renderer.encode_tiles(&target, ATLAS, &tiles);
    gpu.queue.submit([commands]);
    let atlas = offscreen::read_texture(gpu, &texture, ATLAS.0, ATLAS.1).unwrap();
    for (k, (((view, w, h), (x, y)), alone)) in
        BATCH.iter().zip(TILE_ORIGINS).zip(&alone).enumerate()
    {
        let tile = image::imageops::crop_imm(&atlas, x, y, *w, *h).to_image();
        assert!(
            tile.pixels().any(|p| p.0 != alone.get_pixel(0, 0).0),
            "{view:?}: the tile is one colour"
        );
        // A line that lies on a surface (the horizon on the ground's far edge) wins or loses
        // the depth test by rounding, which the tile's place in the target may change; a
        // background drawn rather than cleared may round a level differently.
        let changed = tile
            .pixels()
            .zip(alone.pixels())
            .filter(|(a, b)| !close(a, [b[0], b[1], b[2]], 2))
            .count();
        let far = differing_pixels(&tile, alone);
        assert!(
            far == 0 && changed * 200 <= (w * h) as usize,
            "tile {k} ({view:?}) differs from the picture drawn alone: {changed} pixels by over 2 \
             levels, {far} by over 40"
        );
    }
    // The tile of a background of its own has it in its margin too: cleared as a pass clears
    // an sRGB target to the colour given, its gamma (2.2) undone.
    let encoded = |c: f32| {
        let linear = c.powf(2.2);
        let s = if linear <= 0.003_130_8 {
            12.92 * linear
        } else {
            1.055 * linear.powf(1.0 / 2.4) - 0.055
        };
        (s * 255.0).round() as u8
    };
    let own = [0, 1, 2].map(|i| encoded(scenes[3].clear[i]));
    let (x, y) = TILE_ORIGINS[3];
    for (px, py) in [(x - 1, y - 1), (x + 320, y + 240), (x + 100, y - 1)] {
        let p = atlas.get_pixel(px, py);
        assert!(
            close(p, own, 2),
            "({px}, {py}) in tile 3's margin is {p:?}, not {own:?}"
        );
    }
    let sky = [0, 1, 2].map(|i| encoded(scenes[0].clear[i]));
    let p = atlas.get_pixel(2, 100);
    assert!(
        close(p, sky, 2),
        "(2, 100) in tile 0's margin is {p:?}, not {sky:?}"
    );
    assert_eq!(
        scenes[1].clear, scenes[2].clear,
        "the sphere and p_n share a background"
    );
    let commonest = [0, 1, 2].map(|i| encoded(scenes[1].clear[i]));
    for (x, y) in [
        (0, 0),
        (979, 0),
        (0, 739),
        (979, 739),
        (1, 100),
        (970, 300),
        (643, 372),
    ] {
        let p = atlas.get_pixel(x, y);
        assert!(
            close(p, commonest, 2),
            "({x}, {y}) outside every tile is {p:?}, not the commonest background {commonest:?}"
        );
    }
}

/// The renderer writes only the segments that changed since its last batch: a batch drawn after
/// another, whose pictures have other lines, and other numbers of them, writes part of its
/// segments and draws what a fresh renderer draws; the same batch again writes none.
#[test]
fn a_batch_after_another_draws_what_a_fresh_renderer_draws() {
    let before = Euler {
        psi: -1.0,
        theta: 0.3,
        phi: 0.8,
    };
    let after = Euler {
        psi: 0.4,
        theta: 1.2,
        phi: -0.3,
    };
    let mut first = batch_scenes(before);
    // Fewer segments in the first picture than the second batch has there.
    let half = first[0].lines.len() / 2;
    first[0].lines.truncate(half);
    let second = batch_scenes(after);
    let mut guard = gpu().lock().unwrap();
    let (gpu, renderer) = &mut *guard;
    draw_batch(gpu, renderer, &first);
    let drawn = draw_batch(gpu, renderer, &second);
    let (written, drawn_from) = renderer.segment_bytes();
    assert!(
        written > 0 && written < drawn_from,
        "{written} of {drawn_from} bytes written"
    );
    draw_batch(gpu, renderer, &second);
    assert_eq!(
        renderer.segment_bytes(),
        (0, drawn_from),
        "the same batch again"
    );
    let mut fresh = Renderer::new(&gpu.device, &gpu.queue, offscreen::FORMAT);
    let want = draw_batch(gpu, &mut fresh, &second);
    for (k, ((view, ..), (drawn, want))) in BATCH.iter().zip(drawn.iter().zip(&want)).enumerate() {
        assert!(
            drawn == want,
            "picture {k} ({view:?}) differs from a fresh renderer's in {} pixels",
            differing_pixels(drawn, want)
        );
    }
}

/// The app's four views, at two sizes.
const BATCH: [(View, u32, u32); 4] = [
    (View::Flight, WIDTH, HEIGHT),
    (View::Sphere, 320, 240),
    (View::Nadir, WIDTH, HEIGHT),
    (View::Zenith, 320, 240),
];

fn batch_scenes(euler: Euler) -> Vec<scene::Scene> {
    BATCH
        .iter()
        .map(|(view, ..)| scene_at(*view, euler, ViewSettings::new(*view).parts))
        .collect()
}

/// Draws each of `scenes` (of [`BATCH`]'s views and sizes) alone and reads it back.
fn draw_alone(
    gpu: &offscreen::Gpu,
    renderer: &mut Renderer,
    scenes: &[scene::Scene],
) -> Vec<image::RgbaImage> {
    scenes
        .iter()
        .zip(&BATCH)
        .map(|(s, (_, w, h))| offscreen::render_picture(gpu, renderer, s, *w, *h).unwrap())
        .collect()
}

/// Draws `scenes` (of [`BATCH`]'s views and sizes) in one batch and reads the pictures back.
fn draw_batch(
    gpu: &offscreen::Gpu,
    renderer: &mut Renderer,
    scenes: &[scene::Scene],
) -> Vec<image::RgbaImage> {
    let textures: Vec<_> = BATCH
        .iter()
        .map(|(_, w, h)| offscreen::target_texture(gpu, renderer.format(), *w, *h))
        .collect();
    let targets: Vec<_> = textures
        .iter()
        .map(|t| t.create_view(&Default::default()))
        .collect();
    let jobs: Vec<_> = scenes
        .iter()
        .zip(&targets)
        .zip(&BATCH)
        .map(|((scene, target), (_, width, height))| Job {
            scene,
            target,
            width: *width,
            height: *height,
        })
        .collect();
    renderer.render_all(&jobs);
    textures
        .iter()
        .zip(&BATCH)
        .map(|(texture, (_, w, h))| offscreen::read_texture(gpu, texture, *w, *h).unwrap())
        .collect()
}

/// Without multisampling (how the app draws on a software adapter) a picture is the
/// multisampled one but for the smoothing of edges: the pass draws straight into the target,
/// with nothing to resolve, and keeps what it drew.
#[test]
fn one_sample_a_pixel_draws_the_same_picture_with_harder_edges() {
    let scene = scene_at(
        View::Sphere,
        Euler::from_degrees(15.0, 0.0, 35.0),
        Parts::ALL,
    );
    let mut guard = gpu().lock().unwrap();
    let (gpu, renderer) = &mut *guard;
    let multisampled = offscreen::render_picture(gpu, renderer, &scene, WIDTH, HEIGHT).unwrap();
    let mut single = Renderer::with_samples(&gpu.device, &gpu.queue, offscreen::FORMAT, 1);
    assert_eq!((renderer.samples(), single.samples()), (4, 1));
    let picture = offscreen::render_picture(gpu, &mut single, &scene, WIDTH, HEIGHT).unwrap();
    let clear = srgb(scene.clear);
    let drawn = picture.pixels().filter(|p| !close(p, clear, 8)).count();
    assert!(
        drawn > (WIDTH * HEIGHT) as usize / 20,
        "only {drawn} pixels drawn over the background"
    );
    // Edges differ by at most a pixel's coverage; anywhere else the two agree.
    let differing = differing_pixels(&multisampled, &picture);
    assert!(
        differing < (WIDTH * HEIGHT) as usize / 50,
        "{differing} pixels differ between 4 samples and 1"
    );
}

/// The attitude indicator level, at 60°, just short of the vertical, at it, and nose-down at
/// it: ψ = 30°, φ = 20° (at an exact vertical only ψ ∓ φ is defined: δ = 10°, σ = 50°).
#[test]
fn golden_attitude_indicator_through_the_vertical() {
    for (theta, name) in [
        (0.0, "adi-level"),
        (60.0, "adi-60"),
        (89.9, "adi-89.9"),
        (90.0, "adi-90"),
        (-90.0, "adi-minus-90"),
    ] {
        let (p, scene) = picture(
            View::Adi,
            Euler::from_degrees(30.0, theta, 20.0),
            Parts::ALL,
        );
        assert!(!scene.lines.is_empty());
        assert_matches_golden(name, &p);
    }
}
