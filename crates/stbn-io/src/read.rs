//! Loading any supported layout: our outputs (through their manifest), NVIDIA's numbered
//! slice PNGs, FAST's vertical strips, `.npy` / `.npz`, OpenEXR, DDS, KTX2 and `.bin`.

use std::path::{Path, PathBuf};

use crate::format::Container;
use crate::manifest::{MANIFEST_NAME, Manifest};
use crate::npy::read_npy;
use crate::png::{numbered_slices, read_png_channel};
use crate::slices::{check_cells, load_slices};
use crate::{IoError, LoadedMask, Samples};

/// Options for [`load`].
#[derive(Debug, Clone, Default)]
pub struct LoadOptions {
    /// Height of one slice in a strip (default: from a manifest, else the strip's width).
    pub slice_height: Option<usize>,
    /// Channel to read from multi-channel PNGs, textures and vector masks (default 0).
    pub channel: usize,
    /// Map float values from their range [min, max] onto [0, 1) instead of refusing values
    /// outside [0, 1].
    pub normalize: bool,
}

/// Loads one channel of a mask from a folder (with a manifest, or of numbered slice PNGs), a
/// strip PNG, a `.npy`, `.npz`, `.exr`, `.dds`, `.ktx2` or `.bin` file, or a manifest.
pub fn load(path: &Path, opts: &LoadOptions) -> Result<LoadedMask, IoError> {
    let mut all = load_all(path, opts)?;
    if !is_vector(path, &all) {
        unit_range(path, &mut all, opts.normalize)?;
        return Ok(all);
    }
    if opts.channel >= all.channels {
        return Err(IoError::format(
            path,
            format!(
                "channel {} asked for, but the mask has {} channels",
                opts.channel, all.channels
            ),
        ));
    }
    Ok(all.channel(opts.channel))
}

/// Checks that scalar float values lie in [0, 1], or (with `normalize`) maps [min, max] onto
/// [0, 1) — the largest value just below 1, so thresholds `v < t` keep their meaning.
/// Whether `mask`, read from `path`, is a vector mask (several channels, or a manifest that
/// says so).
pub fn is_vector(path: &Path, mask: &LoadedMask) -> bool {
    mask.channels > 1 || Manifest::find(path).is_some_and(|m| m.is_vector())
}

/// What [`load`] does to a scalar mask's float values: checks that they lie in [0, 1], or
/// with `normalize` maps their range onto [0, 1).
pub fn unit_range(path: &Path, mask: &mut LoadedMask, normalize: bool) -> Result<(), IoError> {
    match &mut mask.samples {
        Samples::F32(v) => in_unit_range(path, v, normalize),
        _ => Ok(()),
    }
}

fn in_unit_range(path: &Path, v: &mut [f32], normalize: bool) -> Result<(), IoError> {
    let (lo, hi) = v
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    if normalize {
        if hi <= lo {
            return Err(IoError::format(
                path,
                format!("every value is {lo}; --normalize needs at least two different values"),
            ));
        }
        let scale = (1.0 - f64::from(f32::EPSILON)) / (f64::from(hi) - f64::from(lo));
        for x in v.iter_mut() {
            *x = ((f64::from(*x) - f64::from(lo)) * scale) as f32;
        }
        return Ok(());
    }
    if let Some(i) = v.iter().position(|x| !(0.0..=1.0).contains(x)) {
        return Err(IoError::format(
            path,
            format!(
                "value {} at index {i} is outside [0, 1] (the values span {lo} to {hi}); expected values in [0, 1], or pass --normalize to map that range onto [0, 1)",
                v[i]
            ),
        ));
    }
    Ok(())
}

/// Loads a mask with all its channels: vector masks through their manifest, multi-channel
/// textures and `.bin` files; PNGs without a manifest give the one channel `opts` names.
pub fn load_all(path: &Path, opts: &LoadOptions) -> Result<LoadedMask, IoError> {
    let meta = std::fs::metadata(path).map_err(|e| IoError::io(path, e))?;
    if meta.is_dir() {
        let manifest = path.join(MANIFEST_NAME);
        if manifest.exists() {
            return load_manifest(path, &Manifest::read(&manifest)?, opts);
        }
        return load_slices(path, &numbered_slices(path)?, None, opts.channel);
    }
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    match path.extension().and_then(|e| e.to_str()) {
        Some("npy") => read_npy(path),
        Some("npz") => crate::npy::read_npz(path),
        Some("dds") => crate::dds::read_dds(path),
        Some("ktx2") => crate::ktx::read_ktx2(path),
        Some("bin") => crate::bin::read_bin(path),
        Some("exr") => read_exr_slices(path, &[path.to_path_buf()], None, None),
        Some("png") => {
            let beside = path
                .parent()
                .map(|p| p.join(MANIFEST_NAME))
                .filter(|m| m.exists());
            if let Some(m) = beside {
                let m = Manifest::read(&m)?;
                if m.files.len() == 1 && m.files[0] == name {
                    return load_strip(path, Some(&m.shape), opts.slice_height, opts.channel);
                }
            }
            load_strip(path, None, opts.slice_height, opts.channel)
        }
        Some("json") if name.ends_with(".bin.json") => {
            crate::bin::read_bin(&path.with_file_name(name.trim_end_matches(".json")))
        }
        Some("json") => load_manifest(
            path.parent().unwrap_or(Path::new(".")),
            &Manifest::read(path)?,
            opts,
        ),
        _ => Err(IoError::format(
            path,
            "unknown file type; expected a folder, a .png strip, a .npy, .npz, .exr, .dds, .ktx2, .bin or a manifest.json",
        )),
    }
}

fn load_manifest(dir: &Path, m: &Manifest, opts: &LoadOptions) -> Result<LoadedMask, IoError> {
    let files: Vec<PathBuf> = m.files.iter().map(|f| dir.join(f)).collect();
    let first = || {
        files
            .first()
            .ok_or_else(|| IoError::geometry(dir, "manifest lists no file"))
    };
    let c = m.channels.max(1);
    let mut mask = match m.format.container {
        Container::Png if c == 1 => load_slices(dir, &files, Some(&m.shape), opts.channel)?,
        Container::Png => {
            let parts = (0..c)
                .map(|ch| load_slices(dir, &files, Some(&m.shape), ch))
                .collect::<Result<Vec<_>, _>>()?;
            interleave(dir, parts)?
        }
        Container::Strip => load_strip(first()?, Some(&m.shape), None, opts.channel)?,
        Container::Exr => read_exr_slices(dir, &files, Some(&m.shape), Some(c))?,
        Container::Npy => {
            let mut a = read_npy(first()?)?;
            if c > 1 {
                // Vectors are stored (…, z, y, x, c): the channel is the first axis, x first.
                if a.dims.first() != Some(&c) {
                    return Err(IoError::geometry(
                        dir,
                        format!(
                            "npy holds {:?} (channels first) but the manifest says {c} x {:?}",
                            a.dims, m.shape
                        ),
                    ));
                }
                a.dims.remove(0);
                a.channels = c;
            }
            a
        }
        Container::Dds | Container::DdsArray => crate::dds::read_dds(first()?)?,
        Container::Ktx2 | Container::Ktx2Array => crate::ktx::read_ktx2(first()?)?,
        Container::Bin => crate::bin::read_bin(first()?)?,
    };
    if c == 3 && mask.channels == 4 {
        // Textures pad three components to RGBA.
        mask.samples = drop_fourth(&mask.samples);
        mask.channels = 3;
    }
    // A texture stacks the axes after y in its depth; the manifest has them apart.
    if mask.dims.iter().product::<usize>() == m.shape.iter().product::<usize>()
        && mask.dims[..2.min(mask.dims.len())] == m.shape[..2.min(m.shape.len())]
    {
        mask.dims = m.shape.clone();
    }
    if mask.dims != m.shape || mask.channels != c {
        return Err(IoError::geometry(
            dir,
            format!(
                "files hold shape {:?} of {} channel(s) but the manifest says {:?} of {c}",
                mask.dims, mask.channels, m.shape
            ),
        ));
    }
    Ok(mask)
}

/// Per-channel masks of one shape interleaved into one mask.
fn interleave(dir: &Path, parts: Vec<LoadedMask>) -> Result<LoadedMask, IoError> {
    let c = parts.len();
    let dims = parts[0].dims.clone();
    let bytes: Vec<&[u8]> = parts
        .iter()
        .map(|p| match &p.samples {
            Samples::U8(v) => Ok(&v[..]),
            _ => Err(IoError::format(dir, "vector PNGs must be 8-bit")),
        })
        .collect::<Result<_, _>>()?;
    let n = bytes[0].len();
    let mut v = vec![0u8; n * c];
    for (ch, b) in bytes.iter().enumerate() {
        for (i, &x) in b.iter().enumerate() {
            v[i * c + ch] = x;
        }
    }
    Ok(LoadedMask {
        dims,
        channels: c,
        samples: Samples::U8(v),
    })
}

fn drop_fourth(samples: &Samples) -> Samples {
    fn drop<T: Copy>(v: &[T]) -> Vec<T> {
        v.chunks_exact(4).flat_map(|c| [c[0], c[1], c[2]]).collect()
    }
    match samples {
        Samples::U8(v) => Samples::U8(drop(v)),
        Samples::U16(v) => Samples::U16(drop(v)),
        Samples::U32(v) => Samples::U32(drop(v)),
        Samples::F32(v) => Samples::F32(drop(v)),
    }
}

/// EXR slices of one size and channel count stacked in z (checked against the manifest's
/// shape and channels when given).
fn read_exr_slices(
    at: &Path,
    files: &[PathBuf],
    shape: Option<&[usize]>,
    channels: Option<usize>,
) -> Result<LoadedMask, IoError> {
    let mut v = Vec::new();
    let mut size = None;
    for f in files {
        let (w, h, c, px) = crate::exr::read_exr(f)?;
        match size {
            None => size = Some((w, h, c)),
            Some(first) if first != (w, h, c) => {
                return Err(IoError::geometry(
                    f,
                    format!(
                        "slice is {w}x{h} with {c} channels but the first is {}x{} with {}",
                        first.0, first.1, first.2
                    ),
                ));
            }
            _ => {}
        }
        v.extend(px);
    }
    let (w, h, c) = size.ok_or_else(|| IoError::geometry(at, "manifest lists no EXR file"))?;
    if let Some(want) = channels.filter(|&k| k != c) {
        return Err(IoError::geometry(
            at,
            format!("EXR slices hold {c} channels; the manifest says {want}"),
        ));
    }
    let dims = match shape {
        Some(s) => s.to_vec(),
        None if files.len() == 1 => vec![w, h],
        None => vec![w, h, files.len()],
    };
    let samples = Samples::F32(v);
    samples.check_finite(at)?;
    stbn_core::Shape::new(&dims)?;
    if dims.iter().product::<usize>() * c != samples.len() {
        return Err(IoError::geometry(
            at,
            format!(
                "EXR slices hold {} samples of {c} channel(s) but shape {dims:?} needs {}",
                samples.len(),
                dims.iter().product::<usize>() * c
            ),
        ));
    }
    Ok(LoadedMask {
        dims,
        channels: c,
        samples,
    })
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
    Ok(LoadedMask::scalar(dims, samples))
}
