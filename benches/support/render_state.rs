//! eframe's wgpu state made by hand, on the first adapter the environment allows (lavapipe
//! here, or SwiftShader with `VK_ICD_FILENAMES`), with WebGL2's limits: what the app's frame is
//! painted with in the paint benchmark and the paint test.

use std::sync::Arc;

use eframe::{egui, egui_wgpu};

/// The state, with egui's renderer for targets of `format`; none without an adapter.
pub fn render_state(format: wgpu::TextureFormat) -> Option<egui_wgpu::RenderState> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY),
        ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
    });
    let adapter = pollster::block_on(instance.request_adapter(&Default::default())).ok()?;
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        required_limits:
            wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
        ..Default::default()
    }))
    .ok()?;
    println!(
        "adapter: {} ({:?})",
        adapter.get_info().name,
        adapter.get_info().backend
    );
    let renderer = egui_wgpu::Renderer::new(&device, format, Default::default());
    Some(egui_wgpu::RenderState {
        adapter,
        available_adapters: vec![],
        instance,
        device,
        queue,
        target_format: format,
        renderer: Arc::new(egui::mutex::RwLock::new(renderer)),
    })
}

/// Paints egui's `primitives` into `target` as eframe does: buffers and paint callbacks first
/// (the callbacks' commands, and `views`, go before egui's in the one submission), then egui's
/// pass over a black clear.
pub fn paint_egui(
    state: &egui_wgpu::RenderState,
    target: &wgpu::TextureView,
    screen: &egui_wgpu::ScreenDescriptor,
    primitives: &[egui::ClippedPrimitive],
    views: Option<wgpu::CommandBuffer>,
) {
    let mut encoder = state.device.create_command_encoder(&Default::default());
    let mut renderer = state.renderer.write();
    let extra = renderer.update_buffers(
        &state.device,
        &state.queue,
        &mut encoder,
        primitives,
        screen,
    );
    {
        let mut pass = encoder
            .begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("egui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            })
            .forget_lifetime();
        renderer.render(&mut pass, primitives, screen);
    }
    state
        .queue
        .submit(views.into_iter().chain(extra).chain([encoder.finish()]));
}
