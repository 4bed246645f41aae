//! Loading any supported layout: our outputs, NVIDIA's numbered slice PNGs, FAST's vertical
//! strips, `.npy` / `.npz`, DDS and KTX2 textures.

use std::path::{Path, PathBuf};

use crate::manifest::{MANIFEST_NAME, Manifest};
use crate::npy::read_npy;
use crate::png::{numbered_slices, read_png_channel};
use crate::slices::{check_cells, load_slices};
use crate::{FORMAT_NAMES, IoError, LoadedMask};

/// Options for [`load`].
#[derive(Debug, Clone, Default)]
pub struct LoadOptions {
    /// Height of one slice in a strip (default: from a manifest, else the strip's width).
    pub slice_height: Option<usize>,
    /// Channel to read from multi-channel PNGs and vector masks (default 0).
    pub channel: usize,
}

/// Loads a mask from a folder (with a manifest, or of numbered slice PNGs), a strip PNG, or
/// a `.npy` file.
pub fn load(path: &Path, opts: &LoadOptions) -> Result<LoadedMask, IoError> {
    let meta = std::fs::metadata(path).map_err(|e| IoError::io(path, e))?;
    if meta.is_dir() {
        let manifest = path.join(MANIFEST_NAME);
        if manifest.exists() {
            return load_manifest(path, &Manifest::read(&manifest)?, opts.channel);
        }
        return load_slices(path, &numbered_slices(path)?, None, opts.channel);
    }
    match path.extension().and_then(|e| e.to_str()) {
        Some("npy") => read_npy(path),
        Some("npz") => crate::npy::read_npz(path),
        Some("dds") => crate::engine::read_dds(path),
        Some("ktx2") => crate::engine::read_ktx2(path),
        Some("png") => {
            let beside = path
                .parent()
                .map(|p| p.join(MANIFEST_NAME))
                .filter(|m| m.exists());
            if let Some(m) = beside {
                let m = Manifest::read(&m)?;
                let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
                if m.files.len() == 1 && m.files[0] == name {
                    return load_strip(path, Some(&m.shape), opts.slice_height, opts.channel);
                }
            }
            load_strip(path, None, opts.slice_height, opts.channel)
        }
        Some("json") => load_manifest(
            path.parent().unwrap_or(Path::new(".")),
            &Manifest::read(path)?,
            opts.channel,
        ),
        _ => Err(IoError::format(
            path,
            "unknown file type; expected a folder, a .png strip, a .npy, .npz, .dds, .ktx2 or a manifest.json",
        )),
    }
}

fn load_manifest(dir: &Path, m: &Manifest, channel: usize) -> Result<LoadedMask, IoError> {
    if m.is_vector() {
        return crate::vectors::load_vector_channel(dir, m, channel);
    }
    let files: Vec<PathBuf> = m.files.iter().map(|f| dir.join(f)).collect();
    let mask = match m.format.as_str() {
        "png8" | "png16" => load_slices(dir, &files, Some(&m.shape), channel)?,
        "strip" | "strip16" => {
            let f = files
                .first()
                .ok_or_else(|| IoError::geometry(dir, "manifest lists no strip file"))?;
            load_strip(f, Some(&m.shape), None, channel)?
        }
        f if f.starts_with("npy") => {
            let p = files
                .first()
                .ok_or_else(|| IoError::geometry(dir, "manifest lists no .npy file"))?;
            read_npy(p)?
        }
        f if f.starts_with("dds") || f.starts_with("ktx2") => {
            let p = files
                .first()
                .ok_or_else(|| IoError::geometry(dir, "manifest lists no texture file"))?;
            let mut t = if f.starts_with("dds") {
                crate::engine::read_dds(p)?
            } else {
                crate::engine::read_ktx2(p)?
            };
            // A texture stacks the axes after y in its depth; the manifest has them apart.
            if t.dims.iter().product::<usize>() == m.shape.iter().product::<usize>()
                && t.dims[..2] == m.shape[..2.min(m.shape.len())]
            {
                t.dims = m.shape.clone();
            }
            t
        }
        other => {
            return Err(IoError::format(
                dir.join(MANIFEST_NAME),
                format!("unknown format '{other}'; expected one of {FORMAT_NAMES}"),
            ));
        }
    };
    if mask.dims != m.shape {
        return Err(IoError::geometry(
            dir,
            format!(
                "files hold shape {:?} but the manifest says {:?}",
                mask.dims, m.shape
            ),
        ));
    }
    Ok(mask)
}

fn load_strip(
    path: &Path,
    shape: Option<&[usize]>,
    slice_height: Option<usize>,
    channel: usize,
) -> Result<LoadedMask, IoError> {
    let (w, h, samples) = read_png_channel(path, channel)?;
    let sh = slice_height
        .or_else(|| shape.and_then(|s| s.get(1).copied()))
        .unwrap_or(w);
    if sh == 0 || h % sh != 0 {
        return Err(IoError::geometry(
            path,
            format!("strip is {w}x{h}; its height must be a multiple of the slice height {sh}"),
        ));
    }
    let dims = match shape {
        Some(s) => s.to_vec(),
        None if h == sh => vec![w, h],
        None => vec![w, sh, h / sh],
    };
    check_cells(path, &dims, &samples)?;
    Ok(LoadedMask { dims, samples })
}
