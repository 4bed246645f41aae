// The cosine-weighted direction of uniform (u1, u2) in [0, 1)^2 in the frame whose z is the
// normal (Malley's method), as stbn-scenes maps a pixel's two values to an AO ray.
fn cosine_hemisphere(u: vec2<f32>) -> vec3<f32> {
    let r = sqrt(u.x);
    let phi = 6.28318530717958647692 * u.y;
    return vec3<f32>(r * cos(phi), r * sin(phi), sqrt(max(1.0 - u.x, 0.0)));
}
