//! The baseline of `cargo xtask bench-web`: the smallest eframe app on wgpu, one window
//! drawing one triangle and repainting every frame, built with the app's profile and
//! `wasm-opt`. The web benchmark loads and runs it beside stereoflight in the same browser and
//! reports stereoflight's load, first frame and steady frame as ratios to it: on a software
//! GPU an absolute time says more about the machine than about the program.

#[cfg(target_arch = "wasm32")]
mod web {
    use std::cell::RefCell;
    use std::rc::Rc;

    use eframe::egui;
    use wasm_bindgen::prelude::*;

    /// eframe's CPU time of each frame so far, seconds, and the backend it draws with.
    #[derive(Default)]
    struct Stats {
        cpu_s: Vec<f32>,
        frames: u64,
        backend: String,
    }

    struct Triangle {
        stats: Rc<RefCell<Stats>>,
    }

    impl eframe::App for Triangle {
        fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
            let rect = ui.max_rect();
            let (w, h) = (rect.width(), rect.height());
            let at = |x: f32, y: f32| rect.min + egui::vec2(x * w, y * h);
            ui.painter().add(egui::Shape::convex_polygon(
                vec![at(0.5, 0.2), at(0.8, 0.8), at(0.2, 0.8)],
                egui::Color32::from_rgb(255, 158, 41),
                egui::Stroke::NONE,
            ));
            let mut stats = self.stats.borrow_mut();
            stats.frames += 1;
            if let Some(s) = frame.info().cpu_usage {
                stats.cpu_s.push(s);
            }
            ui.ctx().request_repaint();
        }
    }

    /// The page's handle: `new Baseline()`, `await start(canvas)`, `frameStats()`.
    #[wasm_bindgen]
    pub struct Baseline {
        runner: eframe::WebRunner,
        stats: Rc<RefCell<Stats>>,
    }

    #[wasm_bindgen]
    impl Baseline {
        #[wasm_bindgen(constructor)]
        pub fn new() -> Self {
            Self {
                runner: eframe::WebRunner::new(),
                stats: Rc::default(),
            }
        }

        /// Starts drawing on `canvas` (WebGPU where the browser has an adapter, else WebGL2).
        pub async fn start(&self, canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
            let stats = self.stats.clone();
            self.runner
                .start(
                    canvas,
                    eframe::WebOptions::default(),
                    Box::new(move |cc| {
                        if let Some(state) = &cc.wgpu_render_state {
                            stats.borrow_mut().backend = match state.adapter.get_info().backend {
                                wgpu::Backend::BrowserWebGpu => "WebGPU".into(),
                                wgpu::Backend::Gl => "WebGL2".into(),
                                other => format!("{other:?}"),
                            };
                        }
                        Ok(Box::new(Triangle { stats }))
                    }),
                )
                .await
        }

        /// `{"mean_ms", "frames"}`: eframe's mean CPU time per frame since the last reset, and
        /// the frames drawn since the start (the app's `frameStats` has the same keys).
        #[wasm_bindgen(js_name = frameStats)]
        pub fn frame_stats(&self) -> String {
            let stats = self.stats.borrow();
            let n = stats.cpu_s.len().max(1) as f64;
            let mean_ms = stats.cpu_s.iter().map(|&s| s as f64).sum::<f64>() * 1000.0 / n;
            serde_json::json!({ "mean_ms": mean_ms, "frames": stats.frames }).to_string()
        }

        #[wasm_bindgen(js_name = resetFrameStats)]
        pub fn reset_frame_stats(&self) {
            self.stats.borrow_mut().cpu_s.clear();
        }

        /// The backend eframe chose: "WebGPU" or "WebGL2" (empty before the start).
        pub fn backend(&self) -> String {
            self.stats.borrow().backend.clone()
        }
    }

    impl Default for Baseline {
        fn default() -> Self {
            Self::new()
        }
    }
}
