// Lit meshes: the aircraft (opaque), and the translucent sphere S and planes, whose edges are
// made a little more opaque than their faces (a glassy rim that shows the silhouette).

struct Frame {
    clip_from_world: mat4x4<f32>,
    eye: vec4<f32>,
    viewport: vec4<f32>,
    origin: vec4<f32>,
};

struct Draw {
    world_from_model: mat4x4<f32>,
    color: vec4<f32>,
};

@group(0) @binding(0) var<uniform> frame: Frame;
@group(1) @binding(0) var<uniform> draw: Draw;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
};

struct VertexOut {
    @builtin(position) position: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
};

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    var out: VertexOut;
    let world = draw.world_from_model * vec4<f32>(in.position, 1.0);
    out.position = frame.clip_from_world * world;
    out.world = world.xyz;
    out.normal = (draw.world_from_model * vec4<f32>(in.normal, 0.0)).xyz;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let to_eye = normalize(frame.eye.xyz - in.world);
    var n = normalize(in.normal);
    // Two-sided: light the face the camera sees.
    if (dot(n, to_eye) < 0.0) {
        n = -n;
    }
    // A key light from above and behind the camera's left, in NED (z down): up is −z.
    let key = normalize(vec3<f32>(-0.4, -0.5, -1.0));
    let diffuse = max(dot(n, key), 0.0);
    let facing = abs(dot(n, to_eye));
    let base = pow(draw.color.rgb, vec3<f32>(2.2));
    let lit = base * (0.22 + 0.78 * diffuse) + vec3<f32>(0.08) * pow(1.0 - facing, 3.0);
    let rim = 0.55 + 1.6 * pow(1.0 - facing, 2.0);
    let alpha = select(clamp(draw.color.a * rim, 0.0, 1.0), 1.0, draw.color.a >= 1.0);
    // A plain (non-sRGB) target gets gamma-encoded values (see lines.wgsl).
    let out_rgb = select(lit, pow(lit, vec3<f32>(1.0 / 2.2)), frame.viewport.w > 0.5);
    return vec4<f32>(out_rgb, alpha);
}

// The background of one picture of a tiled batch (the app's views share one texture and one
// pass, and a pass clears its whole target with one colour): a triangle over the viewport, in
// the draw's colour, as the pass's clear would have written it.
@vertex
fn vs_backdrop(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let corner = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(corner * 2.0 - 1.0, 1.0, 1.0);
}

@fragment
fn fs_backdrop() -> @location(0) vec4<f32> {
    // A clear of an sRGB target is given linear colour; a plain target holds gamma-encoded.
    let rgb = select(pow(draw.color.rgb, vec3<f32>(2.2)), draw.color.rgb, frame.viewport.w > 0.5);
    return vec4<f32>(rgb, draw.color.a);
}
