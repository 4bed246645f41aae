// Reading an stbn mask in HLSL: a Texture3D<float> of R8_UNORM (not SNORM, not SRGB).
Texture3D<float> Stbn : register(t0);

// The mask's value at `pixel` on `frame` in the published (v + 0.5) / 256 convention:
// x and y tile, the frame index wraps over the depth.
float StbnValue(uint2 pixel, uint frame) {
    uint3 size;
    Stbn.GetDimensions(size.x, size.y, size.z);
    float t = Stbn.Load(int4(pixel % size.xy, frame % size.z, 0));
    return (t * 255.0 + 0.5) / 256.0;
}
