// Shows a w × h image of linear gray values (the EMA of the frames: TAA) on the window,
// encoded as sRGB unless the surface encodes it.

struct Blit {
    width: u32,
    height: u32,
    // 1 when the surface format is sRGB (it encodes), 0 to encode here.
    srgb: u32,
    pad: u32,
}

@group(0) @binding(0) var<storage, read> image: array<f32>;
@group(0) @binding(1) var<uniform> blit: Blit;

@vertex
fn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let p = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(p * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let x = min(u32(pos.x), blit.width - 1u);
    let y = min(u32(pos.y), blit.height - 1u);
    let v = clamp(image[y * blit.width + x], 0.0, 1.0);
    var c = v;
    if (blit.srgb == 0u) {
        c = select(1.055 * pow(v, 1.0 / 2.4) - 0.055, 12.92 * v, v <= 0.0031308);
    }
    return vec4<f32>(c, c, c, 1.0);
}
