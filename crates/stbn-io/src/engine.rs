//! Packed engine textures: DDS (DX10 header, through `ddsfile`) and KTX2 (uncompressed, with a
//! basic data format descriptor built by the `ktx2` crate) holding a whole scalar mask as one
//! 3D texture W×H×D: R8 / R16 UNORM (never SNORM) or R32 float, slices in z order, rows top
//! to bottom, x fastest — the bytes of our x-fastest buffers as they are (docs/formats.md).

use std::io::Write;
use std::path::Path;

use ddsfile::{AlphaMode, Caps2, D3D10ResourceDimension, Dds, DxgiFormat, NewDxgiParams};

use crate::atomic::write_atomic;
use crate::{IoError, LoadedMask, Samples};

/// Width, height and depth of the 3D texture of a mask of `dims` (axes after y stacked in z).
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

/// The little-endian texel bytes of `samples`.
fn texel_bytes(samples: &Samples) -> Vec<u8> {
    match samples {
        Samples::U8(v) => v.clone(),
        Samples::U16(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
        Samples::U32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
        Samples::F32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
    }
}

fn unsupported(path: &Path) -> IoError {
    IoError::format(
        path,
        "u32 ranks have no texture format; write 8-bit, 16-bit or float values",
    )
}

/// Writes `samples` (u8, u16 or f32) as a DDS 3D texture.
pub fn write_dds(path: &Path, dims: &[usize], samples: &Samples) -> Result<(), IoError> {
    let (width, height, depth) = extent(path, dims)?;
    let format = match samples {
        Samples::U8(_) => DxgiFormat::R8_UNorm,
        Samples::U16(_) => DxgiFormat::R16_UNorm,
        Samples::F32(_) => DxgiFormat::R32_Float,
        Samples::U32(_) => return Err(unsupported(path)),
    };
    let mut dds = Dds::new_dxgi(NewDxgiParams {
        height,
        width,
        depth: Some(depth),
        format,
        mipmap_levels: Some(1),
        array_layers: None,
        caps2: Some(Caps2::VOLUME),
        is_cubemap: false,
        resource_dimension: D3D10ResourceDimension::Texture3D,
        alpha_mode: AlphaMode::Unknown,
    })
    .map_err(|e| IoError::format(path, format!("cannot build a DDS header: {e}")))?;
    dds.data = texel_bytes(samples);
    write_atomic(path, |w| {
        dds.write(w)
            .map_err(|e| IoError::format(path, format!("cannot write DDS: {e}")))
    })
}

/// Reads a DDS 3D texture (or 2D texture) of R8/R16 UNORM or R32 float.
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
    let dims = if d * layers > 1 {
        vec![w, h, d * layers]
    } else {
        vec![w, h]
    };
    stbn_core::Shape::new(&dims)?;
    let cells = w * h * d * layers;
    let format = dds.get_dxgi_format();
    let size = match format {
        Some(DxgiFormat::R8_UNorm) => 1,
        Some(DxgiFormat::R16_UNorm) => 2,
        Some(DxgiFormat::R32_Float) => 4,
        other => {
            return Err(bad(format!(
                "DXGI format {other:?} is not supported; expected R8_UNORM, R16_UNORM or R32_FLOAT"
            )));
        }
    };
    let data = dds.data.get(..cells * size).ok_or_else(|| {
        bad(format!(
            "holds {} bytes of texels; {w}x{h}x{} of {size}-byte texels needs {}",
            dds.data.len(),
            d * layers,
            cells * size
        ))
    })?;
    Ok(LoadedMask {
        dims,
        samples: decode(format.map(|_| size), data),
    })
}

fn decode(size: Option<usize>, data: &[u8]) -> Samples {
    match size {
        Some(1) => Samples::U8(data.to_vec()),
        Some(2) => Samples::U16(
            data.chunks_exact(2)
                .map(|c| u16::from_le_bytes([c[0], c[1]]))
                .collect(),
        ),
        _ => Samples::F32(
            data.chunks_exact(4)
                .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect(),
        ),
    }
}

/// Writes `samples` (u8, u16 or f32) as an uncompressed KTX2 3D texture with one level.
pub fn write_ktx2(path: &Path, dims: &[usize], samples: &Samples) -> Result<(), IoError> {
    let (width, height, depth) = extent(path, dims)?;
    let format = match samples {
        Samples::U8(_) => ktx2::Format::R8_UNORM,
        Samples::U16(_) => ktx2::Format::R16_UNORM,
        Samples::F32(_) => ktx2::Format::R32_SFLOAT,
        Samples::U32(_) => return Err(unsupported(path)),
    };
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
    let data = texel_bytes(samples);
    let data_offset = (dfd_offset + dfd_length).next_multiple_of(16);
    let header = ktx2::Header {
        format: Some(format),
        type_size,
        pixel_width: width,
        pixel_height: height,
        pixel_depth: if depth > 1 { depth } else { 0 },
        layer_count: 0,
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

/// Reads an uncompressed KTX2 2D or 3D texture (or 2D array) of R8/R16 UNORM or R32 float.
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
    let size = match h.format {
        Some(ktx2::Format::R8_UNORM) => 1,
        Some(ktx2::Format::R16_UNORM) => 2,
        Some(ktx2::Format::R32_SFLOAT) => 4,
        other => {
            return Err(bad(format!(
                "format {other:?} is not supported; expected R8_UNORM, R16_UNORM or R32_SFLOAT"
            )));
        }
    };
    let (w, hh) = (h.pixel_width as usize, h.pixel_height.max(1) as usize);
    let d = h.pixel_depth.max(1) as usize * h.layer_count.max(1) as usize;
    let dims = if d > 1 { vec![w, hh, d] } else { vec![w, hh] };
    stbn_core::Shape::new(&dims)?;
    let level = r
        .levels()
        .next()
        .ok_or_else(|| bad("has no mip level".into()))?;
    let need = w * hh * d * size;
    let data = level.data.get(..need).ok_or_else(|| {
        bad(format!(
            "level 0 holds {} bytes; {w}x{hh}x{d} of {size}-byte texels needs {need}",
            level.data.len()
        ))
    })?;
    Ok(LoadedMask {
        dims,
        samples: decode(Some(size), data),
    })
}
