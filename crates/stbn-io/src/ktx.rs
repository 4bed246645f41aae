//! KTX2 textures, uncompressed, one level, with a basic data format descriptor built by the
//! `ktx2` crate (which reads but does not write files): 3D textures and 2D texture arrays.

use std::io::Write;
use std::path::Path;

use crate::atomic::write_atomic;
use crate::texture::{Layout, TEXEL_FORMATS, extent, texel_bytes, texel_format, texture};
use crate::{IoError, LoadedMask};

/// Writes a mask's samples as an uncompressed KTX2 3D texture or 2D array, one level.
pub fn write_ktx2(path: &Path, mask: &LoadedMask, layout: Layout) -> Result<(), IoError> {
    let (width, height, depth) = extent(path, &mask.dims)?;
    let format = texel_format(path, mask)?.3;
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
    let data = texel_bytes(mask);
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
    dfd_guard(&bytes).map_err(bad)?;
    let r = ktx2::Reader::new(&bytes[..])
        .map_err(|e| bad(format!("not a readable KTX2 file: {e:?}")))?;
    let h = r.header();
    if h.supercompression_scheme.is_some() {
        return Err(bad(
            "supercompressed KTX2 is not supported; expected uncompressed texels".into(),
        ));
    }
    let (sample, channels) = TEXEL_FORMATS
        .iter()
        .find(|t| Some(t.3) == h.format)
        .map(|t| (t.0, t.1))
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

/// Whether a KTX2 file holds a 3D texture or a 2D array (its header's layer count).
pub fn ktx2_layout(path: &Path) -> Result<Layout, IoError> {
    let bytes = std::fs::read(path).map_err(|e| IoError::io(path, e))?;
    let r = ktx2::Reader::new(&bytes[..])
        .map_err(|e| IoError::format(path, format!("not a readable KTX2 file: {e:?}")))?;
    Ok(if r.header().layer_count > 0 {
        Layout::Array
    } else {
        Layout::Volume
    })
}

/// ktx2 0.5 panics on a basic data format descriptor whose texel block dimension byte is 255
/// (it adds 1 in u8; found by tests/fuzz_readers.rs). Such a descriptor is corrupt, so it is
/// refused before the crate parses it; anything else malformed is left to the crate's checks.
fn dfd_guard(bytes: &[u8]) -> Result<(), String> {
    let word = |at: usize| {
        bytes
            .get(at..at + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
    };
    // Header: 48 bytes of format and extent, then the DFD's offset and length.
    let (Some(offset), Some(len)) = (word(48), word(52)) else {
        return Ok(());
    };
    let Some(mut blocks) = offset
        .checked_add(4)
        .zip(offset.checked_add(len))
        .and_then(|(a, b)| bytes.get(a..b))
    else {
        return Ok(());
    };
    while blocks.len() >= 8 {
        let kind = u32::from_le_bytes([blocks[0], blocks[1], blocks[2], blocks[3]]);
        let version = u16::from_le_bytes([blocks[4], blocks[5]]);
        let size = usize::from(u16::from_le_bytes([blocks[6], blocks[7]]));
        if size < 8 || size > blocks.len() {
            return Ok(());
        }
        if kind == 0 && version == 2 && blocks.get(12..16).is_some_and(|d| d.contains(&255)) {
            return Err(
                "corrupt data format descriptor: a texel block dimension of 256; expected 1 to 255"
                    .into(),
            );
        }
        blocks = &blocks[size..];
    }
    Ok(())
}
