// Reading an stbn mask in GLSL: a sampler3D of R8 (GL_R8, not GL_R8_SNORM, not sRGB).
uniform sampler3D stbn;

// The mask's value at `pixel` on `frame` in the published (v + 0.5) / 256 convention:
// x and y tile, the frame index wraps over the depth.
float stbnValue(ivec2 pixel, int frame) {
    ivec3 size = textureSize(stbn, 0);
    float t = texelFetch(stbn, ivec3(pixel % size.xy, frame % size.z), 0).r;
    return (t * 255.0 + 0.5) / 256.0;
}
