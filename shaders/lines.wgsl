// Thick anti-aliased lines with round caps, expanded in screen space.
//
// Each segment (a, b), with a width in pixels of a 720-pixel-high picture, is an indexed quad of
// four vertices that all carry the segment and their corner. The vertex shader places its corner
// of a quad around the segment, one pixel wider than the line on every side;
// the fragment shader measures the pixel's distance to the segment and turns it into coverage, so
// the edges are smooth and the ends (and zero-length segments: dots) are round.

struct Frame {
    clip_from_world: mat4x4<f32>,
    eye: vec4<f32>,
    // viewport width, height (pixels), line scale (pixels per 720-line pixel), and 1 where the
    // target is not an sRGB texture (the UI's images), so the shader must encode gamma itself
    viewport: vec4<f32>,
    // where the picture's top left lies in its target, pixels (xy): fragment positions count
    // from the target's corner
    origin: vec4<f32>,
};

@group(0) @binding(0) var<uniform> frame: Frame;

// Lines are drawn twice: as instance 0 where they are in front of what has been drawn (in full),
// and as instance 1, dimmed to this, where a surface of S or of a plane hides them. The two
// pipelines differ in their depth test only, so they share one shader program: in the browser's
// WebGL2 each program is compiled and linked while the page loads.
override hidden_visibility: f32 = 0.3;

struct Segment {
    @location(0) a: vec3<f32>,
    @location(1) b: vec3<f32>,
    @location(2) color: vec4<f32>,        // sRGB colour, straight alpha
    @location(3) width_corner: vec2<u32>, // width in 1/256 pixel; corner (0, 1 at a; 2, 3 at b)
};

struct VertexOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) @interpolate(flat) a_px: vec2<f32>,
    @location(2) @interpolate(flat) b_px: vec2<f32>,
    @location(3) @interpolate(flat) half_width: f32,
    @location(4) @interpolate(flat) visibility: f32,
};

fn to_pixels(clip: vec4<f32>) -> vec2<f32> {
    let ndc = clip.xy / clip.w;
    return vec2<f32>((ndc.x + 1.0) * 0.5 * frame.viewport.x, (1.0 - ndc.y) * 0.5 * frame.viewport.y);
}

@vertex
fn vs_main(segment: Segment, @builtin(instance_index) instance: u32) -> VertexOut {
    var out: VertexOut;
    let clip_a = frame.clip_from_world * vec4<f32>(segment.a, 1.0);
    let clip_b = frame.clip_from_world * vec4<f32>(segment.b, 1.0);
    if (clip_a.w <= 0.0 || clip_b.w <= 0.0) {
        // Behind the camera: nothing to draw (outside the clip volume).
        out.position = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        return out;
    }
    let a = to_pixels(clip_a);
    let b = to_pixels(clip_b);
    let half_width = 0.5 * f32(segment.width_corner.x) / 256.0 * frame.viewport.z;
    let reach = half_width + 1.0;
    // Butt ends (plus the anti-aliasing pixel) so that the segments of a polyline do not
    // overlap and double their alpha at the joints; a dot (a zero-length segment) is round.
    var along = b - a;
    let length_px = length(along);
    if (length_px > 1e-4) {
        along = along / length_px;
    } else {
        along = vec2<f32>(1.0, 0.0);
    }
    let across = vec2<f32>(-along.y, along.x);
    let corner = segment.width_corner.y;
    let at_b = corner >= 2u;
    let side = select(-1.0, 1.0, (corner % 2u) == 1u);
    let extend = select(1.0, reach, length_px < 1e-4);
    let base = select(a - along * extend, b + along * extend, at_b);
    let pixel = base + across * side * reach;
    let clip = select(clip_a, clip_b, at_b);
    let ndc = vec2<f32>(pixel.x / frame.viewport.x * 2.0 - 1.0, 1.0 - pixel.y / frame.viewport.y * 2.0);
    out.position = vec4<f32>(ndc * clip.w, clip.z, clip.w);
    out.color = segment.color;
    out.a_px = a + frame.origin.xy;
    out.b_px = b + frame.origin.xy;
    out.half_width = half_width;
    out.visibility = select(1.0, hidden_visibility, instance == 1u);
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let p = in.position.xy;
    let ab = in.b_px - in.a_px;
    let t = clamp(dot(p - in.a_px, ab) / max(dot(ab, ab), 1e-6), 0.0, 1.0);
    let distance = length(p - (in.a_px + ab * t));
    let coverage = clamp(in.half_width + 0.5 - distance, 0.0, 1.0);
    if (coverage <= 0.0) {
        discard;
    }
    // Colours are given in sRGB. On an sRGB target, blend in linear light; on a plain one
    // (shown by the UI as an image of gamma-encoded values) write the sRGB values as given.
    let rgb = select(pow(in.color.rgb, vec3<f32>(2.2)), in.color.rgb, frame.viewport.w > 0.5);
    return vec4<f32>(rgb, in.color.a * coverage * in.visibility);
}
