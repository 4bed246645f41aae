//! DDS textures through `ddsfile` (DX10 header): 3D textures and 2D texture arrays.

use std::path::Path;

use ddsfile::{AlphaMode, Caps2, D3D10ResourceDimension, Dds, NewDxgiParams};

use crate::atomic::write_atomic;
use crate::texture::{Layout, TEXEL_FORMATS, extent, texel_bytes, texel_format, texture};
use crate::{IoError, LoadedMask};

/// Writes a mask's samples (`channels` per cell) as a DDS 3D texture or 2D texture array.
pub fn write_dds(path: &Path, mask: &LoadedMask, layout: Layout) -> Result<(), IoError> {
    let (width, height, depth) = extent(path, &mask.dims)?;
    let format = texel_format(path, mask)?.2;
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
    dds.data = texel_bytes(mask);
    write_atomic(path, |w| {
        dds.write(w)
            .map_err(|e| IoError::format(path, format!("cannot write DDS: {e}")))
    })
}

/// Whether a DDS file holds a 3D texture or a 2D texture (array): its DX10 header's
/// dimension, else the volume flag.
pub fn dds_layout(path: &Path) -> Result<Layout, IoError> {
    let file = std::fs::File::open(path).map_err(|e| IoError::io(path, e))?;
    let dds = Dds::read(std::io::BufReader::new(file))
        .map_err(|e| IoError::format(path, format!("not a readable DDS file: {e}")))?;
    let volume = match &dds.header10 {
        Some(h) => h.resource_dimension == D3D10ResourceDimension::Texture3D,
        None => dds.header.caps2.contains(Caps2::VOLUME),
    };
    Ok(if volume {
        Layout::Volume
    } else {
        Layout::Array
    })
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
    // Layers (cube faces included) counted here: ddsfile 0.6 multiplies the array size by 6
    // in u32 for cube maps, which overflows (a panic in checked builds) on a lying header.
    let layers = match &dds.header10 {
        Some(h) if h.misc_flag.contains(ddsfile::MiscFlag::TEXTURECUBE) => {
            h.array_size as usize * 6
        }
        Some(h) => h.array_size as usize,
        None if dds.header.caps2.contains(Caps2::CUBEMAP) => 6,
        None => 1,
    }
    .max(1);
    let format = dds.get_dxgi_format();
    let (sample, channels) = TEXEL_FORMATS
        .iter()
        .find(|t| Some(t.2) == format)
        .map(|t| (t.0, t.1))
        .ok_or_else(|| {
        bad(format!(
            "DXGI format {format:?} is not supported; expected R8/R8G8/R8G8B8A8 or R16/R16G16/R16G16B16A16 UNORM, or R32/R32G32/R32G32B32A32 FLOAT"
        ))
    })?;
    texture(path, [w, h, d * layers], sample, channels, &dds.data)
}
