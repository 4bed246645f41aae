//! Vector masks on disk: RGBA PNG per slice with NVIDIA's encoding
//! (u8 = ⌊(v·0.5 + 0.5)·256⌋, unused channels 0, alpha 255 unless a 4th channel exists),
//! float `.npy` of shape (…, Z, Y, X, C), and a float OpenEXR per slice.

use std::path::{Path, PathBuf};

use stbn_core::VectorMask;

use crate::npy::{read_npy, write_npy};
use crate::png::write_rgba_png;
use crate::slices::{check_cells, load_slices};
use crate::{Format, IoError, LoadedMask, Manifest, Samples};

/// NVIDIA's 8-bit encoding of a component in [−1, 1].
pub fn encode_unorm8(v: f32) -> u8 {
    ((v * 0.5 + 0.5) * 256.0).floor().clamp(0.0, 255.0) as u8
}

/// The centre of the 8-bit bin back in [−1, 1].
pub fn decode_unorm8(u: u8) -> f32 {
    (u as f32 + 0.5) / 256.0 * 2.0 - 1.0
}

/// Writes `mask` into `dir` as `png8` (RGBA per slice, alpha 255) or `npy-f32`; returns the
/// file names.
pub fn write_vectors(
    dir: &Path,
    stem: &str,
    mask: &VectorMask,
    format: Format,
) -> Result<Vec<String>, IoError> {
    write_vectors_with_alpha(dir, stem, mask, format, None)
}

/// [`write_vectors`] with an alpha byte per cell for the PNGs (e.g. the normalized pdf of each
/// value, as NVIDIA stores it); ignored by `npy-f32` and for 4-channel masks.
pub fn write_vectors_with_alpha(
    dir: &Path,
    stem: &str,
    mask: &VectorMask,
    format: Format,
    alpha: Option<&[u8]>,
) -> Result<Vec<String>, IoError> {
    std::fs::create_dir_all(dir).map_err(|e| IoError::io(dir, e))?;
    let dims = mask.dims();
    let c = mask.channels();
    match format {
        Format::Png8 => {
            let (w, h) = (dims[0], dims.get(1).copied().unwrap_or(1));
            let s = w * h;
            let slices = dims.iter().product::<usize>() / s;
            let mut names = Vec::with_capacity(slices);
            for z in 0..slices {
                let mut rgba = vec![0u8; s * 4];
                for (p, px) in rgba.chunks_exact_mut(4).enumerate() {
                    let v = mask.cell(z * s + p);
                    for (k, &x) in v.iter().enumerate() {
                        px[k] = encode_unorm8(x);
                    }
                    if c < 4 {
                        px[3] = alpha.map_or(255, |a| a[z * s + p]);
                    }
                }
                let name = format!("{stem}_{z}.png");
                write_rgba_png(&dir.join(&name), w, h, rgba)?;
                names.push(name);
            }
            Ok(names)
        }
        Format::Exr => {
            let (w, h) = (dims[0], dims.get(1).copied().unwrap_or(1));
            let s = w * h;
            let slices = dims.iter().product::<usize>() / s;
            let mut names = Vec::with_capacity(slices);
            for z in 0..slices {
                let name = format!("{stem}_{z}.exr");
                crate::exr::write_exr(
                    &dir.join(&name),
                    w,
                    h,
                    c,
                    &mask.values()[z * s * c..(z + 1) * s * c],
                )?;
                names.push(name);
            }
            Ok(names)
        }
        Format::NpyF32 => {
            let name = format!("{stem}.npy");
            let mut npy_dims = vec![c];
            npy_dims.extend_from_slice(dims);
            write_npy(
                &dir.join(&name),
                &npy_dims,
                &Samples::F32(mask.values().to_vec()),
            )?;
            Ok(vec![name])
        }
        other => Err(IoError::format(
            dir,
            format!(
                "vector masks are written as png8 (RGBA), npy-f32 or exr, not {}",
                other.name()
            ),
        )),
    }
}

/// Reads back a vector mask written by [`write_vectors`] (a folder or its manifest).
pub fn load_vectors(path: &Path) -> Result<VectorMask, IoError> {
    let (dir, m) = manifest_of(path)?;
    let c = m.channels;
    if !m.is_vector() {
        return Err(IoError::format(
            dir.join(crate::MANIFEST_NAME),
            format!("manifest describes a mask of {c} channel(s); expected a vector mask"),
        ));
    }
    let files: Vec<PathBuf> = m.files.iter().map(|f| dir.join(f)).collect();
    let cells: usize = m.shape.iter().product();
    let values = match m.format.as_str() {
        "png8" => {
            let mut v = vec![0f32; cells * c];
            for ch in 0..c {
                let part = load_slices(&dir, &files, Some(&m.shape), ch)?;
                let Samples::U8(bytes) = part.samples else {
                    return Err(IoError::format(&dir, "vector PNGs must be 8-bit"));
                };
                for (i, b) in bytes.into_iter().enumerate() {
                    v[i * c + ch] = decode_unorm8(b);
                }
            }
            v
        }
        "exr" => read_vector_exr(&dir, &files, &m.shape, c)?,
        "npy-f32" => {
            let (dims, values) = read_vector_npy(&dir, &files)?;
            if dims[0] != c || dims[1..] != m.shape[..] {
                return Err(IoError::geometry(
                    &dir,
                    format!(
                        "npy holds {:?} (channels first) but the manifest says {c} x {:?}",
                        dims, m.shape
                    ),
                ));
            }
            values
        }
        other => {
            return Err(IoError::format(
                &dir,
                format!("vector masks are stored as png8, npy-f32 or exr, not {other}"),
            ));
        }
    };
    VectorMask::new(&m.shape, c, values).map_err(IoError::from)
}

/// The slices of an EXR vector mask, checked against the manifest's shape and channels.
fn read_vector_exr(
    dir: &Path,
    files: &[PathBuf],
    shape: &[usize],
    c: usize,
) -> Result<Vec<f32>, IoError> {
    let (w, h) = (shape[0], shape.get(1).copied().unwrap_or(1));
    let slices = shape.iter().product::<usize>() / (w * h);
    if files.len() != slices {
        return Err(IoError::geometry(
            dir,
            format!(
                "manifest lists {} EXR files for {slices} slices",
                files.len()
            ),
        ));
    }
    let mut v = Vec::with_capacity(w * h * c * slices);
    for f in files {
        let (fw, fh, fc, px) = crate::exr::read_exr(f)?;
        if (fw, fh, fc) != (w, h, c) {
            return Err(IoError::geometry(
                f,
                format!("slice is {fw}x{fh} with {fc} channels; expected {w}x{h} with {c}"),
            ));
        }
        v.extend(px);
    }
    Ok(v)
}

fn manifest_of(path: &Path) -> Result<(PathBuf, Manifest), IoError> {
    if path.is_dir() {
        let m = Manifest::read(&path.join(crate::MANIFEST_NAME))?;
        Ok((path.to_path_buf(), m))
    } else {
        let m = Manifest::read(path)?;
        Ok((path.parent().unwrap_or(Path::new(".")).to_path_buf(), m))
    }
}

fn read_vector_npy(dir: &Path, files: &[PathBuf]) -> Result<(Vec<usize>, Vec<f32>), IoError> {
    let p = files
        .first()
        .ok_or_else(|| IoError::geometry(dir, "manifest lists no .npy file"))?;
    let loaded = read_npy(p)?;
    match loaded.samples {
        Samples::F32(v) => Ok((loaded.dims, v)),
        other => Err(IoError::format(
            p,
            format!("vector .npy must hold f32, not {}", other.type_name()),
        )),
    }
}

/// One channel of a vector mask as a scalar mask: PNG channels as stored (8-bit), float
/// components mapped from [−1, 1] to [0, 1).
pub(crate) fn load_vector_channel(
    dir: &Path,
    m: &Manifest,
    channel: usize,
) -> Result<LoadedMask, IoError> {
    if channel >= m.channels {
        return Err(IoError::format(
            dir.join(crate::MANIFEST_NAME),
            format!(
                "channel {channel} asked for, but the mask has {} channels",
                m.channels
            ),
        ));
    }
    let files: Vec<PathBuf> = m.files.iter().map(|f| dir.join(f)).collect();
    match m.format.as_str() {
        "png8" => load_slices(dir, &files, Some(&m.shape), channel),
        "exr" => {
            let values = read_vector_exr(dir, &files, &m.shape, m.channels)?;
            let scalar = VectorMask::new(&m.shape, m.channels, values)
                .map_err(IoError::from)?
                .channel(channel);
            Ok(LoadedMask {
                dims: m.shape.clone(),
                samples: Samples::F32(scalar.values().to_vec()),
            })
        }
        "npy-f32" => {
            let (dims, values) = read_vector_npy(dir, &files)?;
            let c = m.channels;
            if dims[0] != c {
                return Err(IoError::geometry(
                    dir,
                    format!("npy holds {} channels but the manifest says {c}", dims[0]),
                ));
            }
            let scalar = VectorMask::new(&dims[1..], c, values)
                .map_err(IoError::from)?
                .channel(channel);
            let samples = Samples::F32(scalar.values().to_vec());
            check_cells(dir, &dims[1..], &samples)?;
            Ok(LoadedMask {
                dims: dims[1..].to_vec(),
                samples,
            })
        }
        other => Err(IoError::format(
            dir,
            format!("vector masks are stored as png8, npy-f32 or exr, not {other}"),
        )),
    }
}
