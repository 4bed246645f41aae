//! Packed engine textures: DDS (DX10 header, through `ddsfile`) and KTX2 (uncompressed, with a
//! basic data format descriptor built by the `ktx2` crate) holding a whole mask as one 3D
//! texture W×H×D or one 2D texture array of D layers: R, RG or RGBA of 8 / 16-bit UNORM
//! (never SNORM) or 32-bit float, slices in z order, rows top to bottom, x fastest — the bytes
//! of our x-fastest buffers as they are. Three components are padded to RGBA (docs/formats.md).

use std::io::Write;
use std::path::Path;

use ddsfile::{AlphaMode, Caps2, D3D10ResourceDimension, Dds, DxgiFormat, NewDxgiParams};

use crate::atomic::write_atomic;
use crate::{IoError, LoadedMask, SampleType, Samples};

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
fn extent(path: &Path, dims: &[usize]) -> Result<(u32, u32, u32), IoError> {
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
fn texture_channels(channels: usize) -> usize {
    if channels == 3 { 4 } else { channels }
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

fn unsupported(path: &Path, what: String) -> IoError {
    IoError::format(
        path,
        format!("{what} has no texture format; expected 1, 2, 3 or 4 channels of u8, u16 or f32"),
    )
}

fn dxgi_format(sample: SampleType, channels: usize) -> Option<DxgiFormat> {
    use DxgiFormat as D;
    Some(match (sample, channels) {
        (SampleType::U8, 1) => D::R8_UNorm,
        (SampleType::U8, 2) => D::R8G8_UNorm,
        (SampleType::U8, 4) => D::R8G8B8A8_UNorm,
        (SampleType::U16, 1) => D::R16_UNorm,
        (SampleType::U16, 2) => D::R16G16_UNorm,
        (SampleType::U16, 4) => D::R16G16B16A16_UNorm,
        (SampleType::F32, 1) => D::R32_Float,
        (SampleType::F32, 2) => D::R32G32_Float,
        (SampleType::F32, 4) => D::R32G32B32A32_Float,
        _ => return None,
    })
}

fn ktx2_format(sample: SampleType, channels: usize) -> Option<ktx2::Format> {
    use ktx2::Format as K;
    Some(match (sample, channels) {
        (SampleType::U8, 1) => K::R8_UNORM,
        (SampleType::U8, 2) => K::R8G8_UNORM,
        (SampleType::U8, 4) => K::R8G8B8A8_UNORM,
        (SampleType::U16, 1) => K::R16_UNORM,
        (SampleType::U16, 2) => K::R16G16_UNORM,
        (SampleType::U16, 4) => K::R16G16B16A16_UNORM,
        (SampleType::F32, 1) => K::R32_SFLOAT,
        (SampleType::F32, 2) => K::R32G32_SFLOAT,
        (SampleType::F32, 4) => K::R32G32B32A32_SFLOAT,
        _ => return None,
    })
}

/// Writes a mask's samples (`channels` per cell) as a DDS 3D texture or 2D texture array.
pub fn write_dds(path: &Path, mask: &LoadedMask, layout: Layout) -> Result<(), IoError> {
    let (width, height, depth) = extent(path, &mask.dims)?;
    let tc = texture_channels(mask.channels);
    let format = dxgi_format(mask.samples.sample_type(), tc).ok_or_else(|| {
        unsupported(
            path,
            format!(
                "{} channel(s) of {}",
                mask.channels,
                mask.samples.type_name()
            ),
        )
    })?;
    let (depth, layers, caps2, dimension) = match layout {
        Layout::Volume => (
            Some(depth),
            None,
            Some(Caps2::VOLUME),
            D3D10ResourceDimension::Texture3D,
        ),
        Layout::Array => (None, Some(depth), None, D3D10ResourceDimension::Texture2D),
    };
    let mut dds = Dds::new_dxgi(NewDxgiParams {
        height,
        width,
        depth,
        format,
        mipmap_levels: Some(1),
        array_layers: layers,
        caps2,
        is_cubemap: false,
        resource_dimension: dimension,
        alpha_mode: AlphaMode::Unknown,
    })
    .map_err(|e| IoError::format(path, format!("cannot build a DDS header: {e}")))?;
    dds.data = padded(&mask.samples, mask.channels).to_le_bytes();
    write_atomic(path, |w| {
        dds.write(w)
            .map_err(|e| IoError::format(path, format!("cannot write DDS: {e}")))
    })
}

/// The sample type and channel count of a DXGI format we read.
fn dxgi_texel(format: Option<DxgiFormat>) -> Option<(SampleType, usize)> {
    (1..=4)
        .flat_map(|c| {
            [
                (SampleType::U8, c),
                (SampleType::U16, c),
                (SampleType::F32, c),
            ]
        })
        .find(|&(s, c)| format.is_some() && dxgi_format(s, c) == format)
}

/// Reads a DDS 3D texture, 2D texture or 2D texture array (R, RG or RGBA of 8 / 16-bit
/// UNORM or 32-bit float; depth or layers become the third axis).
pub fn read_dds(path: &Path) -> Result<LoadedMask, IoError> {
    let file = std::fs::File::open(path).map_err(|e| IoError::io(path, e))?;
    let bad = |msg: String| IoError::format(path, msg);
    let dds = Dds::read(std::io::BufReader::new(file))
        .map_err(|e| bad(format!("not a readable DDS file: {e}")))?;
    let (w, h, d) = (
        dds.get_width() as usize,
        dds.get_height() as usize,
        dds.get_depth().max(1) as usize,
    );
    let layers = dds.get_num_array_layers().max(1) as usize;
    let format = dds.get_dxgi_format();
    let (sample, channels) = dxgi_texel(format).ok_or_else(|| {
        bad(format!(
            "DXGI format {format:?} is not supported; expected R8/R8G8/R8G8B8A8 or R16/R16G16/R16G16B16A16 UNORM, or R32/R32G32/R32G32B32A32 FLOAT"
        ))
    })?;
    texture(path, [w, h, d * layers], sample, channels, &dds.data)
}

/// The mask of a `w`×`h`×`d` texture from the first texels of `data`.
fn texture(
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

/// Writes a mask's samples as an uncompressed KTX2 3D texture or 2D array, one level.
pub fn write_ktx2(path: &Path, mask: &LoadedMask, layout: Layout) -> Result<(), IoError> {
    let (width, height, depth) = extent(path, &mask.dims)?;
    let tc = texture_channels(mask.channels);
    let format = ktx2_format(mask.samples.sample_type(), tc).ok_or_else(|| {
        unsupported(
            path,
            format!(
                "{} channel(s) of {}",
                mask.channels,
                mask.samples.type_name()
            ),
        )
    })?;
    let (basic, type_size) = ktx2::dfd::Basic::from_format(format).map_err(|e| {
        IoError::format(
            path,
            format!("no data format descriptor for {format:?}: {e:?}"),
        )
    })?;
    let dfd_block = ktx2::dfd::Block::Basic(basic).to_vec();
    // The DFD is its total size (u32) then its blocks; the level data follows, aligned to
    // the texel size (and 4 bytes, since the DFD ends on a multiple of 4).
    let dfd_offset = ktx2::Header::LENGTH + ktx2::LevelIndex::LENGTH;
    let dfd_length = 4 + dfd_block.len();
    let data = padded(&mask.samples, mask.channels).to_le_bytes();
    let data_offset = (dfd_offset + dfd_length).next_multiple_of(16);
    let (pixel_depth, layer_count) = match layout {
        Layout::Volume => (if depth > 1 { depth } else { 0 }, 0),
        Layout::Array => (0, if depth > 1 { depth } else { 0 }),
    };
    let header = ktx2::Header {
        format: Some(format),
        type_size,
        pixel_width: width,
        pixel_height: height,
        pixel_depth,
        layer_count,
        face_count: 1,
        level_count: 1,
        supercompression_scheme: None,
        index: ktx2::Index {
            dfd_byte_offset: dfd_offset as u32,
            dfd_byte_length: dfd_length as u32,
            kvd_byte_offset: 0,
            kvd_byte_length: 0,
            sgd_byte_offset: 0,
            sgd_byte_length: 0,
        },
    };
    let level = ktx2::LevelIndex {
        byte_offset: data_offset as u64,
        byte_length: data.len() as u64,
        uncompressed_byte_length: data.len() as u64,
    };
    write_atomic(path, |w| {
        let io = |e| IoError::io(path, e);
        w.write_all(&header.as_bytes()).map_err(io)?;
        w.write_all(&level.as_bytes()).map_err(io)?;
        w.write_all(&(dfd_length as u32).to_le_bytes())
            .map_err(io)?;
        w.write_all(&dfd_block).map_err(io)?;
        w.write_all(&vec![0u8; data_offset - dfd_offset - dfd_length])
            .map_err(io)?;
        w.write_all(&data).map_err(io)
    })
}

/// Reads an uncompressed KTX2 2D or 3D texture or 2D array (R, RG or RGBA of 8 / 16-bit
/// UNORM or 32-bit float).
pub fn read_ktx2(path: &Path) -> Result<LoadedMask, IoError> {
    let bytes = std::fs::read(path).map_err(|e| IoError::io(path, e))?;
    let bad = |msg: String| IoError::format(path, msg);
    let r = ktx2::Reader::new(&bytes[..])
        .map_err(|e| bad(format!("not a readable KTX2 file: {e:?}")))?;
    let h = r.header();
    if h.supercompression_scheme.is_some() {
        return Err(bad(
            "supercompressed KTX2 is not supported; expected uncompressed texels".into(),
        ));
    }
    let (sample, channels) = (1..=4)
        .flat_map(|c| [(SampleType::U8, c), (SampleType::U16, c), (SampleType::F32, c)])
        .find(|&(s, c)| h.format.is_some() && ktx2_format(s, c) == h.format)
        .ok_or_else(|| {
            bad(format!(
                "format {:?} is not supported; expected R8/R8G8/R8G8B8A8 or R16/R16G16/R16G16B16A16 UNORM, or R32/R32G32/R32G32B32A32 SFLOAT",
                h.format
            ))
        })?;
    let (w, hh) = (h.pixel_width as usize, h.pixel_height.max(1) as usize);
    let d = h.pixel_depth.max(1) as usize * h.layer_count.max(1) as usize;
    let level = r
        .levels()
        .next()
        .ok_or_else(|| bad("has no mip level".into()))?;
    texture(path, [w, hh, d], sample, channels, level.data)
}
