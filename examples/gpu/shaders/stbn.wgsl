// Reading stbn masks in WGSL. The textures are UNORM (R8Unorm, R16Unorm, RG8Unorm; never
// SNORM, never sRGB): a load gives floor(rank * 256 / N) / 255 for 8 bits. The depth (or
// layer count) is every slice: a frame index wraps over all of it.

// The published (v + 0.5) / 256 convention from an 8-bit UNORM read `t`.
fn stbn_unorm8(t: f32) -> f32 {
    return (t * 255.0 + 0.5) / 256.0;
}

// The same for a 16-bit UNORM read: (v + 0.5) / 65536.
fn stbn_unorm16(t: f32) -> f32 {
    return (t * 65535.0 + 0.5) / 65536.0;
}

// The mask's value at `pixel` on `frame` from an R8Unorm 3D texture (2Dx1D: depth z):
// x and y tile the screen, the frame index wraps over the depth.
fn stbn_value(mask: texture_3d<f32>, pixel: vec2<u32>, frame: u32) -> f32 {
    let size = textureDimensions(mask, 0);
    let t = textureLoad(mask, vec3<u32>(pixel % size.xy, frame % size.z), 0).r;
    return stbn_unorm8(t);
}

// The same from an R8Unorm 2D texture array (one layer per slice).
fn stbn_value_array(mask: texture_2d_array<f32>, pixel: vec2<u32>, frame: u32) -> f32 {
    let size = textureDimensions(mask, 0);
    let layers = textureNumLayers(mask);
    let t = textureLoad(mask, pixel % size, frame % layers, 0).r;
    return stbn_unorm8(t);
}

// The layer of slice (z, w) of a 4-D mask of `depth_z` slices along z: layers are w-major,
// so z runs fastest.
fn stbn_layer(z: u32, w: u32, depth_z: u32) -> u32 {
    return w * depth_z + z;
}

// A 2-D vector from an RG8Unorm read `t`: the centre of its stored bin in [-1, 1].
fn stbn_vec2(t: vec2<f32>) -> vec2<f32> {
    return t * (255.0 / 256.0) * 2.0 - 1.0 + 1.0 / 256.0;
}
