//! One WebGPU device for every instance on the page.
//!
//! Why: a page with many instances parks and wakes them as they scroll past (the page keeps at
//! most eight live, `web/stereoflight.js`). When each wake asked for an adapter and a device of
//! its own, every parked instance left its device to the garbage collector, and in Chromium 156
//! on SwiftShader collecting those devices while new ones were made deadlocked the page: its
//! main thread waited for ever on a lock that no other thread held, in 6 of 9 runs of the
//! 20-instance browser test. With every device kept reachable (a probe script), 0 of 20 runs
//! hung. Sharing one device means no device is collected while the page runs, and a wake no
//! longer waits for an adapter and a device.
//!
//! WebGL2 has nothing to share this way (a GL context belongs to its canvas); when the browser
//! has no WebGPU adapter, every instance gets eframe's own setup, told to use WebGL2 only.

use std::cell::RefCell;

use eframe::egui_wgpu::{WgpuSetup, WgpuSetupCreateNew, WgpuSetupExisting};
use wasm_bindgen::JsValue;
use wasm_bindgen_futures::{JsFuture, future_to_promise, js_sys};

#[derive(Clone)]
enum State {
    /// Not asked for yet, or the last device was lost.
    None,
    /// An adapter and a device are being requested: wait for this, then look again. Wakes
    /// overlap (one starts two frames after the last), so the second must not request a
    /// second device.
    Creating(js_sys::Promise),
    Ready {
        setup: WgpuSetupExisting,
        generation: u64,
    },
    /// No WebGPU here (not a secure context, no `navigator.gpu`, or no adapter): WebGL2.
    Unavailable,
}

thread_local! {
    static STATE: RefCell<State> = const { RefCell::new(State::None) };
    static GENERATION: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// The wgpu setup for the next instance to start: the page's shared WebGPU device, or eframe's
/// own WebGL2 setup where there is no WebGPU.
pub async fn wgpu_setup() -> WgpuSetup {
    loop {
        let state = STATE.with_borrow(State::clone);
        match state {
            State::Ready { setup, .. } => return setup.into(),
            State::Unavailable => return webgl2_only(),
            State::Creating(promise) => {
                // The creating future never rejects; it leaves its result in STATE.
                let _ = JsFuture::from(promise).await;
            }
            State::None => {
                let promise = future_to_promise(async {
                    let next = match request().await {
                        Ok(setup) => {
                            let generation = GENERATION.get() + 1;
                            GENERATION.set(generation);
                            // A lost device is dropped here, so the next wake requests a new
                            // one; the instances that drew on it see the loss themselves.
                            setup.device.set_device_lost_callback(move |_, _| {
                                STATE.with_borrow_mut(|state| {
                                    if matches!(state, State::Ready { generation: g, .. } if *g == generation) {
                                        *state = State::None;
                                    }
                                });
                            });
                            State::Ready { setup, generation }
                        }
                        Err(why) => {
                            log::info!("no WebGPU device ({why}); drawing with WebGL2");
                            State::Unavailable
                        }
                    };
                    STATE.set(next);
                    Ok(JsValue::UNDEFINED)
                });
                STATE.set(State::Creating(promise));
            }
        }
    }
}

/// Why the page has no WebGPU device to share (it draws with WebGL2 then).
#[derive(Debug, thiserror::Error)]
enum NoWebGpu {
    #[error("WebGPU needs a secure context")]
    InsecureContext,
    #[error("no WebGPU adapter: {0}")]
    Adapter(#[from] wgpu::RequestAdapterError),
    #[error("the adapter is {0:?}, not the browser's WebGPU")]
    NotWebGpu(wgpu::Backend),
    #[error("no WebGPU device: {0}")]
    Device(#[from] wgpu::RequestDeviceError),
}

/// An adapter and a device as eframe would request them (its power preference and device
/// descriptor), on WebGPU only.
async fn request() -> Result<WgpuSetupExisting, NoWebGpu> {
    let secure = web_sys::window().is_some_and(|w| w.is_secure_context());
    if !secure {
        return Err(NoWebGpu::InsecureContext);
    }
    let defaults = WgpuSetupCreateNew::without_display_handle();
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::BROWSER_WEBGPU,
        ..defaults.instance_descriptor
    });
    let adapter = instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: defaults.power_preference,
            ..Default::default()
        })
        .await?;
    if adapter.get_info().backend != wgpu::Backend::BrowserWebGpu {
        return Err(NoWebGpu::NotWebGpu(adapter.get_info().backend));
    }
    let (device, queue) = adapter
        .request_device(&(defaults.device_descriptor)(&adapter))
        .await?;
    Ok(WgpuSetupExisting {
        instance,
        adapter,
        device,
        queue,
    })
}

/// eframe's setup on WebGL2 alone, with GL fences left out. wgpu puts a fence after every
/// submission (`fenceSync`) and polls and deletes it later, only to learn when the GPU is done
/// with the submission's buffers; but WebGL copies what `bufferSubData` is given before the call
/// returns and runs its commands in order, and the app never reads the GPU's results back. So
/// wgpu may count a submission done as soon as it is made (`AutoFinish`): in the page's WebGL2
/// profile the fence calls took about 0.1 ms of the frame.
fn webgl2_only() -> WgpuSetup {
    let mut setup = WgpuSetupCreateNew::without_display_handle();
    setup.instance_descriptor.backends = wgpu::Backends::GL;
    setup.instance_descriptor.backend_options.gl.fence_behavior = wgpu::GlFenceBehavior::AutoFinish;
    setup.into()
}
