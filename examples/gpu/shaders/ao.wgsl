// Ambient occlusion (supplement §3.4), as stbn-scenes renders it: its world of a ground
// plane, spheres and boxes, its camera, and per pixel per frame one cosine-weighted
// direction from the mask's two values; 0 where that ray hits within the AO radius.
const EPS: f32 = 1e-4;
const AO_RADIUS: f32 = 0.8;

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
    let w = params.width;
    let h = params.height;
    if (id.x >= w || id.y >= h) { return; }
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
    let i = id.y * w + id.x;
    if (!first.hit) { accumulate(i, 1.0); return; }
    // One cosine-weighted direction from the pixel's two values (u1, u2).
    var l = cosine_hemisphere(mask_values(id.xy));
    if (params.directions == 1u) {
        l = mask_direction(id.xy);
    }
    let n = first.n;
    let p = eye + d * first.t + n * 1e-3;
    let s = select(-1.0, 1.0, n.z >= 0.0);
    let a = -1.0 / (s + n.z);
    let b = n.x * n.y * a;
    let tx = vec3<f32>(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
    let ty = vec3<f32>(b, s + n.y * n.y * a, -n.y);
    let dir = tx * l.x + ty * l.y + n * l.z;
    accumulate(i, select(1.0, 0.0, occluded(p, dir, AO_RADIUS)));
}
