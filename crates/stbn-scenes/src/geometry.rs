//! A small analytic world for the ambient-occlusion scene: a ground plane with spheres and
//! boxes, rays against them, a pinhole camera, and the cosine-weighted hemisphere map from
//! two uniform values (and back, for vector masks of directions).

use std::f32::consts::TAU;

/// A 3-vector.
pub(crate) type V3 = [f32; 3];

pub(crate) fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(crate) fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn scale(a: V3, s: f32) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

pub(crate) fn dot(a: V3, b: V3) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn normalize(a: V3) -> V3 {
    scale(a, 1.0 / dot(a, a).sqrt())
}

/// The cosine-weighted direction of uniform (u1, u2) ∈ [0, 1)² in the frame whose z is the
/// normal (Malley's method: a uniform disk point lifted to the hemisphere), pdf cos θ / π.
pub fn cosine_hemisphere(u1: f32, u2: f32) -> V3 {
    let r = u1.sqrt();
    let phi = TAU * u2;
    [r * phi.cos(), r * phi.sin(), (1.0 - u1).max(0.0).sqrt()]
}

/// The (u1, u2) that [`cosine_hemisphere`] maps to the unit direction `d` (z ≥ 0).
pub fn cosine_hemisphere_inverse(d: V3) -> (f32, f32) {
    let u1 = (d[0] * d[0] + d[1] * d[1]).clamp(0.0, 1.0 - f32::EPSILON);
    let u2 = (d[1].atan2(d[0]) / TAU).rem_euclid(1.0);
    (u1, if u2 >= 1.0 { 0.0 } else { u2 })
}

/// Two unit vectors completing `n` to an orthonormal frame (Duff et al. 2017).
pub(crate) fn tangent_frame(n: V3) -> (V3, V3) {
    let s = if n[2] >= 0.0 { 1.0 } else { -1.0 };
    let a = -1.0 / (s + n[2]);
    let b = n[0] * n[1] * a;
    (
        [1.0 + s * n[0] * n[0] * a, s * b, -s * n[0]],
        [b, s + n[1] * n[1] * a, -n[1]],
    )
}

/// A solid of the world.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Solid {
    /// Centre and radius.
    Sphere(V3, f32),
    /// Axis-aligned box, min and max corners.
    Box(V3, V3),
    /// The plane z = 0, seen from above.
    Ground,
}

impl Solid {
    /// Distance along `d` (unit) from `o` to the first hit in (0, `t_max`), and the normal.
    pub(crate) fn hit(&self, o: V3, d: V3, t_max: f32) -> Option<(f32, V3)> {
        const EPS: f32 = 1e-4;
        match *self {
            Solid::Sphere(c, r) => {
                let oc = sub(o, c);
                let b = dot(oc, d);
                let disc = b * b - (dot(oc, oc) - r * r);
                if disc < 0.0 {
                    return None;
                }
                let q = disc.sqrt();
                let t = [-b - q, -b + q].into_iter().find(|&t| t > EPS)?;
                (t < t_max).then(|| (t, scale(sub(add(o, scale(d, t)), c), 1.0 / r)))
            }
            Solid::Box(lo, hi) => {
                let (mut t0, mut t1) = (EPS, t_max);
                let mut axis = 0;
                for k in 0..3 {
                    let inv = 1.0 / d[k];
                    let (mut a, mut b) = ((lo[k] - o[k]) * inv, (hi[k] - o[k]) * inv);
                    if a > b {
                        std::mem::swap(&mut a, &mut b);
                    }
                    if a > t0 {
                        t0 = a;
                        axis = k;
                    }
                    t1 = t1.min(b);
                    if t0 > t1 {
                        return None;
                    }
                }
                let mut n = [0.0; 3];
                n[axis] = if d[axis] > 0.0 { -1.0 } else { 1.0 };
                (t0 > EPS).then_some((t0, n))
            }
            Solid::Ground => {
                let t = -o[2] / d[2];
                (d[2] < 0.0 && t > EPS && t < t_max).then_some((t, [0.0, 0.0, 1.0]))
            }
        }
    }
}

/// Spheres and boxes standing on the ground: creases, contact shadows and open ground, the
/// features ambient occlusion is about.
pub(crate) fn world() -> Vec<Solid> {
    vec![
        Solid::Ground,
        Solid::Sphere([-0.85, 0.35, 0.5], 0.5),
        Solid::Sphere([0.75, -0.55, 0.3], 0.3),
        Solid::Sphere([0.1, 1.25, 0.22], 0.22),
        Solid::Box([-0.25, -0.45, 0.0], [0.35, 0.15, 0.6]),
        Solid::Box([0.45, 0.55, 0.0], [1.55, 0.95, 0.9]),
        Solid::Box([-1.7, -1.0, 0.0], [-1.2, 1.6, 0.25]),
    ]
}

/// The nearest hit of the ray among `solids` before `t_max`: (distance, normal).
pub(crate) fn trace(solids: &[Solid], o: V3, d: V3, t_max: f32) -> Option<(f32, V3)> {
    let mut best: Option<(f32, V3)> = None;
    for s in solids {
        if let Some((t, n)) = s.hit(o, d, best.map_or(t_max, |b| b.0)) {
            best = Some((t, n));
        }
    }
    best
}

/// Whether anything is hit before `t_max`.
pub(crate) fn occluded(solids: &[Solid], o: V3, d: V3, t_max: f32) -> bool {
    solids.iter().any(|s| s.hit(o, d, t_max).is_some())
}

/// The primary ray through pixel (x, y) of a `w`×`h` image from a pinhole camera looking
/// down at the world from the front.
pub(crate) fn camera_ray(x: usize, y: usize, w: usize, h: usize) -> (V3, V3) {
    let eye = [0.0, -4.2, 2.6];
    let forward = normalize(sub([0.0, 0.2, 0.35], eye));
    let right = normalize(cross(forward, [0.0, 0.0, 1.0]));
    let up = cross(right, forward);
    let half = (35f32.to_radians() / 2.0).tan();
    let aspect = w as f32 / h as f32;
    let sx = ((x as f32 + 0.5) / w as f32 * 2.0 - 1.0) * half * aspect;
    let sy = (1.0 - (y as f32 + 0.5) / h as f32 * 2.0) * half;
    let d = normalize(add(forward, add(scale(right, sx), scale(up, sy))));
    (eye, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cosine_map_inverts_and_frames_are_orthonormal() {
        for (u1, u2) in [(0.0, 0.0), (0.3, 0.7), (0.999, 0.25), (0.5, 0.999)] {
            let d = cosine_hemisphere(u1, u2);
            assert!((dot(d, d) - 1.0).abs() < 1e-5);
            let (a, b) = cosine_hemisphere_inverse(d);
            assert!((a - u1).abs() < 1e-5, "{u1} {a}");
            if u1 > 0.0 {
                let du = (b - u2).abs();
                assert!(du.min(1.0 - du) < 1e-5, "{u2} {b}");
            }
        }
        for n in [
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
            normalize([0.3, -0.8, 0.2]),
        ] {
            let (t, b) = tangent_frame(n);
            for (p, q) in [(t, b), (t, n), (b, n)] {
                assert!(dot(p, q).abs() < 1e-5);
            }
            assert!((dot(t, t) - 1.0).abs() < 1e-5 && (dot(b, b) - 1.0).abs() < 1e-5);
        }
    }

    #[test]
    fn rays_hit_what_is_there() {
        let s = Solid::Sphere([0.0, 0.0, 0.0], 1.0);
        let (t, n) = s.hit([0.0, 0.0, -3.0], [0.0, 0.0, 1.0], 10.0).unwrap();
        assert!((t - 2.0).abs() < 1e-5 && (n[2] + 1.0).abs() < 1e-5);
        let b = Solid::Box([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]);
        let (t, n) = b.hit([3.0, 0.2, 0.1], [-1.0, 0.0, 0.0], 10.0).unwrap();
        assert!((t - 2.0).abs() < 1e-5 && n == [1.0, 0.0, 0.0]);
        assert!(b.hit([3.0, 3.0, 0.0], [-1.0, 0.0, 0.0], 10.0).is_none());
        assert!(b.hit([3.0, 0.0, 0.0], [-1.0, 0.0, 0.0], 1.5).is_none());
        let g = Solid::Ground;
        assert!(g.hit([0.0, 0.0, 1.0], [0.0, 0.0, -1.0], 2.0).is_some());
        assert!(g.hit([0.0, 0.0, 1.0], [0.0, 0.0, 1.0], 2.0).is_none());
        // The camera sees the world: the centre pixel hits something.
        let (o, d) = camera_ray(32, 32, 64, 64);
        assert!(trace(&world(), o, d, 100.0).is_some());
    }
}
