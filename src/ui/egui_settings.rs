//! How the app sets egui up, the same in the window, the page and the headless harness that
//! tests them.

use eframe::egui;

/// The longest a press may be held and still click (seconds). egui times a click by its
/// frames, 0.8 s by default: a tap whose press and release fall in frames drawn slowly (a
/// phone drawing four views at its device scale, a software renderer, a loaded machine) came
/// out longer than that however quick the finger was, and did nothing. A browser's own click
/// has no limit; a press held still this long is still meant as one.
pub const MAX_CLICK_DURATION_S: f64 = 5.0;

/// Applies the app's settings to `ctx`.
pub fn apply(ctx: &egui::Context) {
    // Dark whatever the system's theme: the views are dark, and the chart colours are chosen
    // against a dark ground.
    ctx.set_theme(egui::Theme::Dark);
    ctx.set_fonts(super::fonts::definitions());
    // Text selection in labels is checked for every label every frame (a measurable part of
    // the page's frame), and the readouts change too fast to be selected anyway. Glyphs are
    // drawn without TrueType hinting and at whole-pixel offsets only, as egui drew them before
    // 0.33: the first frame rasterises every glyph it shows, and with hinting (a bytecode
    // interpreter per glyph and size) and four sub-pixel copies of each glyph that work was
    // two thirds of the first frame natively (11.7 → 4.3 ms), and in the page it made V8
    // optimise the rasteriser's large functions while the page loaded. Measured in headless
    // Chromium, the cold load's median went 1099 → 882 ms (WebGPU) and 2056 → 1938 ms
    // (WebGL2). At the sizes the panels use the text looks the same.
    ctx.all_styles_mut(|style| {
        style.interaction.selectable_labels = false;
        style.visuals.text_options.font_hinting = false;
        style.visuals.text_options.subpixel_binning = false;
    });
    ctx.options_mut(|options| options.input_options.max_click_duration = MAX_CLICK_DURATION_S);
}
