// Stochastic transparency (supplement §3.1), as stbn-scenes renders it: a surface of gray
// 0.9 kept where the mask's value is below its opacity, else the procedural background.

fn smooth_step(e0: f32, e1: f32, x: f32) -> f32 {
    let t = clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// A soft checkerboard with a diagonal ramp, gray in [0.05, 0.6].
fn background(x: u32, y: u32) -> f32 {
    let u = f32(x) / f32(params.width);
    let v = f32(y) / f32(params.height);
    let cell = 8.0;
    let cx = sin(u * cell * 3.14159265358979);
    let cy = sin(v * cell * 3.14159265358979);
    let check = smooth_step(-0.2, 0.2, cx * cy);
    return 0.05 + 0.35 * check + 0.2 * (u + v) * 0.5;
}

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= params.width || id.y >= params.height) { return; }
    let v = mask_values(id.xy).x;
    var alpha = params.opacity;
    if (params.gradient == 1u) {
        alpha = (f32(id.x) + 0.5) / f32(params.width);
    }
    accumulate(id.y * params.width + id.x, select(background(id.x, id.y), 0.9, v < alpha));
}
