//! What DDS and KTX2 share: a whole mask as one 3D texture W×H×D or one 2D texture array of
//! D layers, R, RG or RGBA of 8 / 16-bit UNORM (never SNORM) or 32-bit float, slices in z
//! order, rows top to bottom, x fastest — the bytes of our x-fastest buffers as they are.
//! Three components are padded to RGBA (docs/formats.md).

use std::path::Path;

use ddsfile::DxgiFormat as D;
use ktx2::Format as K;

use crate::{IoError, LoadedMask, SampleType, Samples};

/// Every texel format stbn reads and writes: sample type, texture channels (R, RG, RGBA), and
/// its DXGI (DDS) and Vulkan (KTX2) names. UNORM for integers, never SNORM.
pub(crate) const TEXEL_FORMATS: [(SampleType, usize, D, K); 9] = [
    (SampleType::U8, 1, D::R8_UNorm, K::R8_UNORM),
    (SampleType::U8, 2, D::R8G8_UNorm, K::R8G8_UNORM),
    (SampleType::U8, 4, D::R8G8B8A8_UNorm, K::R8G8B8A8_UNORM),
    (SampleType::U16, 1, D::R16_UNorm, K::R16_UNORM),
    (SampleType::U16, 2, D::R16G16_UNorm, K::R16G16_UNORM),
    (
        SampleType::U16,
        4,
        D::R16G16B16A16_UNorm,
        K::R16G16B16A16_UNORM,
    ),
    (SampleType::F32, 1, D::R32_Float, K::R32_SFLOAT),
    (SampleType::F32, 2, D::R32G32_Float, K::R32G32_SFLOAT),
    (
        SampleType::F32,
        4,
        D::R32G32B32A32_Float,
        K::R32G32B32A32_SFLOAT,
    ),
];

/// The texel format `mask` is written in (three components as RGBA).
pub(crate) fn texel_format(
    path: &Path,
    mask: &LoadedMask,
) -> Result<&'static (SampleType, usize, D, K), IoError> {
    let (sample, tc) = (mask.samples.sample_type(), texture_channels(mask.channels));
    TEXEL_FORMATS
        .iter()
        .find(|t| t.0 == sample && t.1 == tc)
        .ok_or_else(|| {
            unsupported(
                path,
                format!("{} channel(s) of {}", mask.channels, sample.name()),
            )
        })
}

/// Most texels (× channels) a texture may declare before it is read: 2^30 samples.
pub const MAX_TEXTURE_SAMPLES: usize = 1 << 30;

/// A 3D texture or a 2D texture array.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// Depth slices of one 3D texture.
    Volume,
    /// Layers of a 2D texture array.
    Array,
}

/// Width, height and depth (or layers) of the texture of a mask of `dims`.
pub(crate) fn extent(path: &Path, dims: &[usize]) -> Result<(u32, u32, u32), IoError> {
    let w = dims[0];
    let h = dims.get(1).copied().unwrap_or(1);
    let d: usize = dims.iter().skip(2).product();
    let fit = |v: usize| {
        u32::try_from(v).map_err(|_| {
            IoError::format(
                path,
                format!("axis of {v} cells is too large for a texture"),
            )
        })
    };
    Ok((fit(w)?, fit(h)?, fit(d)?))
}

/// Texture channels for `channels` components: 3 is stored as RGBA.
pub(crate) fn texture_channels(channels: usize) -> usize {
    if channels == 3 { 4 } else { channels }
}

/// The texels of `mask`'s texture as DDS and KTX2 hold them (and a graphics API takes them):
/// little-endian samples, three components padded to four.
pub fn texel_bytes(mask: &LoadedMask) -> Vec<u8> {
    padded(&mask.samples, mask.channels).to_le_bytes()
}

/// The samples padded from 3 to 4 channels (the pad is the largest value, or 1.0).
fn padded(samples: &Samples, channels: usize) -> Samples {
    if channels != 3 {
        return samples.clone();
    }
    fn pad<T: Copy>(v: &[T], one: T) -> Vec<T> {
        v.chunks_exact(3)
            .flat_map(|c| [c[0], c[1], c[2], one])
            .collect()
    }
    match samples {
        Samples::U8(v) => Samples::U8(pad(v, u8::MAX)),
        Samples::U16(v) => Samples::U16(pad(v, u16::MAX)),
        Samples::U32(v) => Samples::U32(pad(v, u32::MAX)),
        Samples::F32(v) => Samples::F32(pad(v, 1.0)),
    }
}

pub(crate) fn unsupported(path: &Path, what: String) -> IoError {
    IoError::format(
        path,
        format!("{what} has no texture format; expected 1, 2, 3 or 4 channels of u8, u16 or f32"),
    )
}

/// The mask of a `w`×`h`×`d` texture from the first texels of `data`.
pub(crate) fn texture(
    path: &Path,
    [w, h, d]: [usize; 3],
    sample: SampleType,
    channels: usize,
    data: &[u8],
) -> Result<LoadedMask, IoError> {
    let dims = if d > 1 { vec![w, h, d] } else { vec![w, h] };
    stbn_core::Shape::new(&dims)
        .map_err(|e| IoError::format(path, format!("declares {w}x{h}x{d} texels: {e}")))?;
    let samples_n = w
        .checked_mul(h)
        .and_then(|v| v.checked_mul(d))
        .and_then(|v| v.checked_mul(channels))
        .filter(|&n| n <= MAX_TEXTURE_SAMPLES)
        .ok_or_else(|| {
            IoError::format(
                path,
                format!(
                    "declares {w}x{h}x{d} texels of {channels} channel(s); at most {MAX_TEXTURE_SAMPLES} samples are read"
                ),
            )
        })?;
    let need = samples_n * sample.size();
    let bytes = data.get(..need).ok_or_else(|| {
        IoError::format(
            path,
            format!(
                "holds {} bytes of texels; {w}x{h}x{d} of {channels} {} channel(s) needs {need}",
                data.len(),
                sample.name()
            ),
        )
    })?;
    let samples = Samples::from_le_bytes(sample, bytes);
    samples.check_finite(path)?;
    Ok(LoadedMask {
        dims,
        channels,
        samples,
    })
}
