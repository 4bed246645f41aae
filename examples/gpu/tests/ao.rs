//! Ambient occlusion (supplement §3.4) with a cosine-hemisphere vector mask, rendered on the
//! GPU, against stbn-scenes' CPU frames: the same hemisphere directions to 1e-5, the same
//! hit or miss except for a bounded few grazing rays, and the MC and EMA error curves within
//! 1e-4.

use ndarray::Array3;
use stbn_gpu::{Gpu, MaskTexture};
use stbn_scenes::{Noise, NoiseCache, NoiseKind, SceneConfig, cosine_hemisphere, find_scene};

const SIZE: usize = 64;
const FRAMES: usize = 24;

/// stbn-scenes' world, camera and occlusion test in WGSL: per pixel and frame, the AO (0 or
/// 1) and the local cosine direction, four floats.
const SHADER: &str = "
@group(0) @binding(0) var stbn_mask: texture_3d<f32>;
@group(0) @binding(1) var<storage, read_write> out: array<f32>;

const EPS: f32 = 1e-4;
const AO_RADIUS: f32 = 0.8;
const TAU: f32 = 6.28318530717958647692;

struct Hit { t: f32, n: vec3<f32>, hit: bool }

fn sphere(c: vec3<f32>, r: f32, o: vec3<f32>, d: vec3<f32>, t_max: f32) -> Hit {
    let oc = o - c;
    let b = dot(oc, d);
    let disc = b * b - (dot(oc, oc) - r * r);
    var none = Hit(0.0, vec3<f32>(0.0), false);
    if (disc < 0.0) { return none; }
    let q = sqrt(disc);
    var t = -b - q;
    if (!(t > EPS)) { t = -b + q; }
    if (!(t > EPS) || !(t < t_max)) { return none; }
    return Hit(t, (o + d * t - c) * (1.0 / r), true);
}

fn box(lo: vec3<f32>, hi: vec3<f32>, o: vec3<f32>, d: vec3<f32>, t_max: f32) -> Hit {
    var t0 = EPS;
    var t1 = t_max;
    var axis = 0u;
    var none = Hit(0.0, vec3<f32>(0.0), false);
    for (var k = 0u; k < 3u; k++) {
        let inv = 1.0 / d[k];
        var a = (lo[k] - o[k]) * inv;
        var b = (hi[k] - o[k]) * inv;
        if (a > b) { let s = a; a = b; b = s; }
        if (a > t0) { t0 = a; axis = k; }
        t1 = min(t1, b);
        if (t0 > t1) { return none; }
    }
    var n = vec3<f32>(0.0);
    n[axis] = select(1.0, -1.0, d[axis] > 0.0);
    if (!(t0 > EPS)) { return none; }
    return Hit(t0, n, true);
}

fn ground(o: vec3<f32>, d: vec3<f32>, t_max: f32) -> Hit {
    let t = -o.z / d.z;
    if (d.z < 0.0 && t > EPS && t < t_max) { return Hit(t, vec3<f32>(0.0, 0.0, 1.0), true); }
    return Hit(0.0, vec3<f32>(0.0), false);
}

// The solids in stbn-scenes' order, each tested against the nearest hit so far.
fn solid(i: u32, o: vec3<f32>, d: vec3<f32>, t_max: f32) -> Hit {
    switch i {
        case 0u: { return ground(o, d, t_max); }
        case 1u: { return sphere(vec3<f32>(-0.85, 0.35, 0.5), 0.5, o, d, t_max); }
        case 2u: { return sphere(vec3<f32>(0.75, -0.55, 0.3), 0.3, o, d, t_max); }
        case 3u: { return sphere(vec3<f32>(0.1, 1.25, 0.22), 0.22, o, d, t_max); }
        case 4u: { return box(vec3<f32>(-0.25, -0.45, 0.0), vec3<f32>(0.35, 0.15, 0.6), o, d, t_max); }
        case 5u: { return box(vec3<f32>(0.45, 0.55, 0.0), vec3<f32>(1.55, 0.95, 0.9), o, d, t_max); }
        default: { return box(vec3<f32>(-1.7, -1.0, 0.0), vec3<f32>(-1.2, 1.6, 0.25), o, d, t_max); }
    }
}

fn trace(o: vec3<f32>, d: vec3<f32>, t_max: f32) -> Hit {
    var best = Hit(t_max, vec3<f32>(0.0), false);
    for (var i = 0u; i < 7u; i++) {
        let h = solid(i, o, d, best.t);
        if (h.hit) { best = h; }
    }
    return best;
}

fn occluded(o: vec3<f32>, d: vec3<f32>, t_max: f32) -> bool {
    for (var i = 0u; i < 7u; i++) {
        if (solid(i, o, d, t_max).hit) { return true; }
    }
    return false;
}

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let w = 64u;
    let h = 64u;
    if (id.x >= w || id.y >= h) { return; }
    let at = ((id.z * h + id.y) * w + id.x) * 4u;
    // The camera ray.
    let eye = vec3<f32>(0.0, -4.2, 2.6);
    let forward = normalize(vec3<f32>(0.0, 0.2, 0.35) - eye);
    let right = normalize(cross(forward, vec3<f32>(0.0, 0.0, 1.0)));
    let up = cross(right, forward);
    let half = tan(radians(35.0) / 2.0);
    let aspect = f32(w) / f32(h);
    let sx = ((f32(id.x) + 0.5) / f32(w) * 2.0 - 1.0) * half * aspect;
    let sy = (1.0 - (f32(id.y) + 0.5) / f32(h) * 2.0) * half;
    let d = normalize(forward + (right * sx + up * sy));
    let first = trace(eye, d, 100.0);
    // The pixel's two values: the vector mask's (u1, u2), tiled and looped.
    let size = textureDimensions(stbn_mask, 0);
    let u = textureLoad(stbn_mask, vec3<u32>(id.xy % size.xy, id.z % size.z), 0).rg;
    let r = sqrt(u.x);
    let phi = TAU * u.y;
    let l = vec3<f32>(r * cos(phi), r * sin(phi), sqrt(max(1.0 - u.x, 0.0)));
    out[at + 1u] = l.x;
    out[at + 2u] = l.y;
    out[at + 3u] = l.z;
    if (!first.hit) { out[at] = 1.0; return; }
    let n = first.n;
    let p = eye + d * first.t + n * 1e-3;
    let s = select(-1.0, 1.0, n.z >= 0.0);
    let a = -1.0 / (s + n.z);
    let b = n.x * n.y * a;
    let tx = vec3<f32>(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
    let ty = vec3<f32>(b, s + n.y * n.y * a, -n.y);
    let dir = tx * l.x + ty * l.y + n * l.z;
    out[at] = select(1.0, 0.0, occluded(p, dir, AO_RADIUS));
}
";

/// RMSE of the running mean (Monte Carlo) and of the EMA after each frame, against `truth`.
fn curves(frames: &[Vec<f32>], truth: &[f32], ema_alpha: f32) -> (Vec<f64>, Vec<f64>) {
    let rmse = |img: &[f32]| {
        (img.iter()
            .zip(truth)
            .map(|(&a, &b)| ((a - b) as f64).powi(2))
            .sum::<f64>()
            / img.len() as f64)
            .sqrt()
    };
    let mut sum = vec![0f32; truth.len()];
    let mut ema = frames[0].clone();
    let (mut mc, mut em) = (Vec::new(), Vec::new());
    for (k, f) in frames.iter().enumerate() {
        sum.iter_mut().zip(f).for_each(|(s, &v)| *s += v);
        mc.push(rmse(
            &sum.iter().map(|s| s / (k + 1) as f32).collect::<Vec<_>>(),
        ));
        if k > 0 {
            ema.iter_mut()
                .zip(f)
                .for_each(|(e, &v)| *e = *e * (1.0 - ema_alpha) + v * ema_alpha);
        }
        em.push(rmse(&ema));
    }
    (mc, em)
}

#[test]
fn gpu_ao_with_a_hemisphere_mask_agrees_with_the_cpu() {
    let gpu = match Gpu::new() {
        Ok(g) => g,
        Err(e) if std::env::var("CI").is_ok_and(|v| v == "true") => panic!("{e}"),
        Err(e) => return eprintln!("skipped: {e}"),
    };
    let config = SceneConfig::builder(SIZE, SIZE)
        .depth(16)
        .frames(FRAMES)
        .vector_tile(32)
        .vector_swaps(20_000)
        .build()
        .unwrap();
    let rendering = find_scene("ao").unwrap().rendering(&config);
    let source = NoiseCache::default()
        .source(&Noise::Kind(NoiseKind::Hemisphere(None)), &config)
        .unwrap();
    let (tw, th) = source.tile();
    let slices = source.restart_period().expect("a looped vector mask") as usize;
    // The CPU: stbn-scenes' renderer on the pairs its source gives each frame, tiled.
    let cpu: Vec<Vec<f32>> = (0..FRAMES as u64)
        .map(|k| {
            let pairs = source.pairs(k).unwrap();
            let values = Array3::from_shape_fn((2, SIZE, SIZE), |(i, y, x)| {
                pairs[((y % th) * tw + x % tw) * 2 + i]
            });
            let mut out = Array3::<f32>::zeros(rendering.truth.dim());
            rendering.renderer.render(values.view(), out.view_mut());
            out.into_raw_vec_and_offset().0
        })
        .collect();
    // The GPU: the mask's slices as an RG32Float 3D texture, tiled and looped on the GPU.
    let bytes: Vec<u8> = (0..slices as u64)
        .flat_map(|z| source.pairs(z).unwrap().to_vec())
        .flat_map(|v| v.to_le_bytes())
        .collect();
    let texture = MaskTexture {
        size: [tw as u32, th as u32, slices as u32],
        array: false,
        format: wgpu::TextureFormat::Rg32Float,
        bytes,
    };
    let pixels = SIZE * SIZE;
    let got = gpu.run(
        &texture,
        SHADER,
        [SIZE as u32, SIZE as u32, FRAMES as u32],
        4 * pixels * FRAMES,
    );
    let mut gpu_frames = Vec::new();
    let (mut flips, mut direction_error) = (0usize, 0f32);
    for (k, frame) in got.chunks_exact(4 * pixels).enumerate() {
        let pairs = source.pairs(k as u64).unwrap();
        let mut ao = Vec::with_capacity(pixels);
        for (i, px) in frame.chunks_exact(4).enumerate() {
            let (x, y) = (i % SIZE, i / SIZE);
            let j = ((y % th) * tw + x % tw) * 2;
            let l = cosine_hemisphere(pairs[j], pairs[j + 1]);
            for c in 0..3 {
                direction_error = direction_error.max((l[c] - px[1 + c]).abs());
            }
            flips += usize::from(px[0] != cpu[k][i]);
            ao.push(px[0]);
        }
        gpu_frames.push(ao);
    }
    let all = pixels * FRAMES;
    eprintln!("{flips} of {all} hit/miss decisions differ; directions within {direction_error:e}");
    assert!(
        direction_error <= 1e-5,
        "directions differ by {direction_error}"
    );
    // Grazing rays may fall either way in another float pipeline: a few in 10 000.
    assert!(flips * 2000 <= all, "{flips} of {all} decisions differ");
    let truth = rendering.truth.as_slice().unwrap();
    let alpha = config.ema_alpha as f32;
    let (mc_cpu, ema_cpu) = curves(&cpu, truth, alpha);
    let (mc_gpu, ema_gpu) = curves(&gpu_frames, truth, alpha);
    for k in 0..FRAMES {
        assert!(
            (mc_cpu[k] - mc_gpu[k]).abs() <= 1e-4,
            "MC after {} frames",
            k + 1
        );
        assert!(
            (ema_cpu[k] - ema_gpu[k]).abs() <= 1e-4,
            "EMA after {} frames",
            k + 1
        );
    }
    assert!(mc_cpu[FRAMES - 1] < 0.6 * mc_cpu[0], "{mc_cpu:?}");
}
