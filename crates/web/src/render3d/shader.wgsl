// Kick Studio 3D renderer: lit meshes (instanced), unlit lines and translucent triangles.
//
// Colours arrive in sRGB (like egui's Color32); lighting is done in linear space and the result is
// written sRGB-encoded into the Rgba8Unorm offscreen target.

struct Globals {
    view_proj: mat4x4<f32>,
    // xyz: unit direction towards the key light (world), w: unused.
    light_dir: vec4<f32>,
    // xyz: camera position (world), w: unused.
    eye: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let lo = c / 12.92;
    let hi = pow((c + 0.055) / 1.055, vec3<f32>(2.4));
    return select(hi, lo, c <= vec3<f32>(0.04045));
}

fn linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

struct MeshIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) m0: vec4<f32>,
    @location(3) m1: vec4<f32>,
    @location(4) m2: vec4<f32>,
    @location(5) m3: vec4<f32>,
    @location(6) colour: vec4<f32>,
};

struct MeshOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) colour: vec4<f32>,
};

@vertex
fn vs_mesh(v: MeshIn) -> MeshOut {
    let model = mat4x4<f32>(v.m0, v.m1, v.m2, v.m3);
    let world = model * vec4<f32>(v.position, 1.0);
    var out: MeshOut;
    out.clip = globals.view_proj * world;
    out.world = world.xyz;
    // Rigid transforms with uniform scale: the model matrix also transforms normals.
    out.normal = (model * vec4<f32>(v.normal, 0.0)).xyz;
    out.colour = v.colour;
    return out;
}

@fragment
fn fs_mesh(f: MeshOut) -> @location(0) vec4<f32> {
    let n = normalize(f.normal);
    let l = globals.light_dir.xyz;
    let view = normalize(globals.eye.xyz - f.world);
    let base = srgb_to_linear(f.colour.rgb);
    // Hemisphere ambient (sky above, ground bounce below), a key light and a little specular.
    let sky = mix(vec3<f32>(0.20, 0.19, 0.18), vec3<f32>(0.42, 0.45, 0.50), 0.5 + 0.5 * n.z);
    let diffuse = max(dot(n, l), 0.0);
    let h = normalize(l + view);
    let specular = pow(max(dot(n, h), 0.0), 48.0) * 0.25;
    let lit = base * (sky + vec3<f32>(0.85) * diffuse) + vec3<f32>(specular);
    return vec4<f32>(linear_to_srgb(clamp(lit, vec3<f32>(0.0), vec3<f32>(1.0))), f.colour.a);
}

struct FlatIn {
    @location(0) position: vec3<f32>,
    @location(1) colour: vec4<f32>,
};

struct FlatOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) colour: vec4<f32>,
};

@vertex
fn vs_flat(v: FlatIn) -> FlatOut {
    var out: FlatOut;
    out.clip = globals.view_proj * vec4<f32>(v.position, 1.0);
    out.colour = v.colour;
    return out;
}

@fragment
fn fs_flat(f: FlatOut) -> @location(0) vec4<f32> {
    return f.colour;
}
