//! Rendering without a window: a device on whatever adapter exists (Mesa's lavapipe on a machine
//! without a GPU), a texture to draw into, and its pixels read back as an image.

use super::Renderer;
use crate::scene::Scene;

/// The format of offscreen pictures (sRGB, so blending happens in linear light).
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// Why no picture could be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    #[error(
        "no GPU adapter found ({0}). On a machine without a GPU install Mesa's software Vulkan driver, lavapipe: sudo apt-get install mesa-vulkan-drivers"
    )]
    NoAdapter(String),
    #[error(
        "WGPU_BACKEND = '{0}' names no backend (valid: vulkan, metal, dx12, gl, or a comma-separated list of them); unset it to let the program choose"
    )]
    BadBackend(String),
    #[error("the GPU device could not be created: {0}")]
    Device(String),
    #[error("reading the picture back failed: {0}")]
    Readback(String),
    #[error("picture size {0}×{1} is out of range (1–8192 pixels a side)")]
    Size(u32, u32),
}

/// A device and queue for offscreen work.
pub struct Gpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub adapter: wgpu::AdapterInfo,
}

impl Gpu {
    /// The first adapter a native backend offers: Vulkan, Metal or DX12 first (lavapipe counts;
    /// it is how CI renders), OpenGL only if none of those has one. `WGPU_BACKEND` overrides.
    pub fn headless() -> Result<Self, RenderError> {
        let request = |backends: wgpu::Backends| {
            let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
                backends,
                ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
            });
            pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: false,
                compatible_surface: None,
                ..Default::default()
            }))
        };
        let adapter = match backends_from_env()? {
            Some(backends) => request(backends),
            None => request(wgpu::Backends::PRIMARY).or_else(|_| request(wgpu::Backends::GL)),
        }
        .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("stereoflight offscreen"),
            required_limits:
                wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        Ok(Self {
            device,
            queue,
            adapter: adapter.get_info(),
        })
    }
}

/// `WGPU_BACKEND`, checked: wgpu itself skips a name it does not know, so a typo gave "no
/// adapter" and the advice to install lavapipe. Every name must be one wgpu knows.
fn backends_from_env() -> Result<Option<wgpu::Backends>, RenderError> {
    let Ok(text) = std::env::var("WGPU_BACKEND") else {
        return Ok(None);
    };
    const KNOWN: [&str; 9] = [
        "vulkan", "vk", "dx12", "d3d12", "metal", "mtl", "opengl", "gles", "gl",
    ];
    let all_known = text
        .to_lowercase()
        .split(',')
        .all(|name| KNOWN.contains(&name.trim()));
    if !all_known {
        return Err(RenderError::BadBackend(crate::options::quoted(&text)));
    }
    Ok(Some(wgpu::Backends::from_comma_list(&text)))
}

/// An RGBA8 picture, rows top to bottom.
pub type Picture = image::RgbaImage;

/// Renders a scene to a `width` × `height` picture.
pub fn render_picture(
    gpu: &Gpu,
    renderer: &mut Renderer,
    scene: &Scene,
    width: u32,
    height: u32,
) -> Result<Picture, RenderError> {
    if !(1..=8192).contains(&width) || !(1..=8192).contains(&height) {
        return Err(RenderError::Size(width, height));
    }
    let texture = target_texture(gpu, renderer.format(), width, height);
    renderer.render(
        scene,
        &texture.create_view(&Default::default()),
        width,
        height,
    );
    read_texture(gpu, &texture, width, height)
}

/// A texture to render a `width` × `height` picture into and read it back from.
pub fn target_texture(
    gpu: &Gpu,
    format: wgpu::TextureFormat,
    width: u32,
    height: u32,
) -> wgpu::Texture {
    gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("offscreen"),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    })
}

/// Copies a texture's pixels into a picture (rows padded to 256 bytes on the GPU side).
pub fn read_texture(
    gpu: &Gpu,
    texture: &wgpu::Texture,
    width: u32,
    height: u32,
) -> Result<Picture, RenderError> {
    let row = width * 4;
    let padded =
        row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: (padded * height) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
    gpu.queue.submit([encoder.finish()]);
    let slice = buffer.slice(..);
    let (sender, receiver) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |result| {
        let _ = sender.send(result);
    });
    gpu.device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    receiver
        .recv()
        .map_err(|e| RenderError::Readback(e.to_string()))?
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    let data = slice
        .get_mapped_range()
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    let mut pixels = Vec::with_capacity((row * height) as usize);
    for y in 0..height as usize {
        let start = y * padded as usize;
        pixels.extend_from_slice(&data[start..start + row as usize]);
    }
    drop(data);
    buffer.unmap();
    Picture::from_raw(width, height, pixels)
        .ok_or_else(|| RenderError::Readback("picture size mismatch".into()))
}
