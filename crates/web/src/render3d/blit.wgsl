// Kick Studio 3D renderer: the blit of the offscreen image into the UI's render pass.

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let lo = c / 12.92;
    let hi = pow((c + 0.055) / 1.055, vec3<f32>(2.4));
    return select(hi, lo, c <= vec3<f32>(0.04045));
}

@group(0) @binding(0) var image: texture_2d<f32>;
@group(0) @binding(1) var image_sampler: sampler;

struct BlitOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_blit(@builtin(vertex_index) i: u32) -> BlitOut {
    // One triangle covering the viewport.
    let x = f32((i << 1u) & 2u);
    let y = f32(i & 2u);
    var out: BlitOut;
    out.clip = vec4<f32>(x * 2.0 - 1.0, 1.0 - y * 2.0, 0.0, 1.0);
    out.uv = vec2<f32>(x, y);
    return out;
}

// The UI target stores gamma-encoded values (egui's preference): copy as is.
@fragment
fn fs_blit_gamma(f: BlitOut) -> @location(0) vec4<f32> {
    return textureSample(image, image_sampler, f.uv);
}

// The UI target is an sRGB format that encodes on write: decode first.
@fragment
fn fs_blit_linear(f: BlitOut) -> @location(0) vec4<f32> {
    let c = textureSample(image, image_sampler, f.uv);
    return vec4<f32>(srgb_to_linear(c.rgb), c.a);
}
