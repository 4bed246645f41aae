// What every scene shader shares: the mask, the frame's output, the running mean and EMA
// (accumulated on the GPU), and the frame's parameters.

struct Params {
    width: u32,
    height: u32,
    frame: u32,
    // 8 or 16 when the mask is an 8- or 16-bit UNORM file (read in the published
    // convention), 0 for values as they are (float textures).
    unorm_bits: u32,
    ema_alpha: f32,
    opacity: f32,
    // 1 for an opacity rising over x, (x + 0.5) / width.
    gradient: u32,
    // 1 when the mask holds directions (x, y, z) rather than two values per pixel.
    directions: u32,
}

@group(0) @binding(0) var stbn_mask: texture_3d<f32>;
@group(0) @binding(1) var<storage, read_write> frame_out: array<f32>;
@group(0) @binding(2) var<storage, read_write> mean: array<f32>;
@group(0) @binding(3) var<storage, read_write> ema: array<f32>;
@group(0) @binding(4) var<uniform> params: Params;

// The mask's one or two values at `pixel` on the current frame: tiled, the frame wrapped
// over the depth.
fn mask_values(pixel: vec2<u32>) -> vec2<f32> {
    let size = textureDimensions(stbn_mask, 0);
    let t = textureLoad(stbn_mask, vec3<u32>(pixel % size.xy, params.frame % size.z), 0);
    if (params.unorm_bits == 8u) {
        return vec2<f32>(stbn_unorm8(t.r), stbn_unorm8(t.g));
    }
    if (params.unorm_bits == 16u) {
        return vec2<f32>(stbn_unorm16(t.r), stbn_unorm16(t.g));
    }
    return t.rg;
}

// The mask's direction at `pixel` on the current frame (a hemisphere vector mask: 8-bit
// components decoded to the centre of their bin), normalized.
fn mask_direction(pixel: vec2<u32>) -> vec3<f32> {
    let size = textureDimensions(stbn_mask, 0);
    let t = textureLoad(stbn_mask, vec3<u32>(pixel % size.xy, params.frame % size.z), 0).rgb;
    if (params.unorm_bits == 8u) {
        return normalize(t * (255.0 / 256.0) * 2.0 - 1.0 + 1.0 / 256.0);
    }
    return normalize(t);
}

// Stores the frame's value of pixel `i` and folds it into the mean and the EMA.
fn accumulate(i: u32, v: f32) {
    frame_out[i] = v;
    if (params.frame == 0u) {
        mean[i] = v;
        ema[i] = v;
        return;
    }
    mean[i] = mean[i] + (v - mean[i]) / f32(params.frame + 1u);
    ema[i] = ema[i] * (1.0 - params.ema_alpha) + v * params.ema_alpha;
}
