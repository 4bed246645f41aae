//! Whole masks on disk: writing ranks in a chosen format, and loading any supported layout
//! (our outputs, NVIDIA's numbered slice PNGs, FAST's vertical strips, `.npy`).

use std::path::{Path, PathBuf};
use std::str::FromStr;

use stbn_core::{Ranks, ScalarMask};

use crate::manifest::{MANIFEST_NAME, Manifest};
use crate::npy::{read_npy, write_npy};
use crate::png::{join, numbered_slices, read_png_channel, split, write_gray_png};
use crate::{IoError, LoadedMask, Samples};

/// How a mask is stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// One 8-bit gray PNG per XY slice.
    Png8,
    /// One 16-bit gray PNG per XY slice.
    Png16,
    /// One 8-bit gray PNG, slices stacked top to bottom.
    Strip8,
    /// One 16-bit gray PNG, slices stacked top to bottom.
    Strip16,
    /// `.npy` of u32 ranks.
    NpyRanks,
    /// `.npy` of f32 values (rank + 0.5)/N.
    NpyF32,
    /// `.npy` of 8-bit values.
    NpyU8,
    /// `.npy` of 16-bit values.
    NpyU16,
    /// One float OpenEXR per XY slice (vector masks).
    Exr,
    /// One DDS 3D texture, R8_UNORM.
    Dds8,
    /// One DDS 3D texture, R16_UNORM.
    Dds16,
    /// One DDS 3D texture, R32_FLOAT values (rank + 0.5)/N.
    DdsF32,
    /// One KTX2 3D texture, R8_UNORM.
    Ktx2U8,
    /// One KTX2 3D texture, R16_UNORM.
    Ktx2U16,
    /// One KTX2 3D texture, R32_SFLOAT values (rank + 0.5)/N.
    Ktx2F32,
}

/// Every format name, for help and error messages.
pub const FORMAT_NAMES: &str = "png8, png16, strip, strip16, npy, npy-f32, npy-u8, npy-u16, exr, dds, dds16, dds-f32, ktx2, ktx2-16, ktx2-f32";

impl FromStr for Format {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Ok(match s {
            "png8" | "png" => Format::Png8,
            "png16" => Format::Png16,
            "strip" | "strip8" => Format::Strip8,
            "strip16" => Format::Strip16,
            "npy" | "npy-u32" => Format::NpyRanks,
            "npy-f32" => Format::NpyF32,
            "npy-u8" => Format::NpyU8,
            "npy-u16" => Format::NpyU16,
            "exr" => Format::Exr,
            "dds" | "dds8" => Format::Dds8,
            "dds16" => Format::Dds16,
            "dds-f32" => Format::DdsF32,
            "ktx2" | "ktx2-8" => Format::Ktx2U8,
            "ktx2-16" => Format::Ktx2U16,
            "ktx2-f32" => Format::Ktx2F32,
            other => {
                return Err(format!(
                    "unknown format '{other}'; expected one of {FORMAT_NAMES}"
                ));
            }
        })
    }
}

impl Format {
    /// The canonical name.
    pub fn name(self) -> &'static str {
        match self {
            Format::Png8 => "png8",
            Format::Png16 => "png16",
            Format::Strip8 => "strip",
            Format::Strip16 => "strip16",
            Format::NpyRanks => "npy",
            Format::NpyF32 => "npy-f32",
            Format::NpyU8 => "npy-u8",
            Format::NpyU16 => "npy-u16",
            Format::Exr => "exr",
            Format::Dds8 => "dds",
            Format::Dds16 => "dds16",
            Format::DdsF32 => "dds-f32",
            Format::Ktx2U8 => "ktx2",
            Format::Ktx2U16 => "ktx2-16",
            Format::Ktx2F32 => "ktx2-f32",
        }
    }

    /// How stored values relate to ranks (for the manifest).
    pub fn value_rule(self) -> &'static str {
        match self {
            Format::Png8 | Format::Strip8 | Format::NpyU8 | Format::Dds8 | Format::Ktx2U8 => {
                "floor(rank*256/levels)"
            }
            Format::Png16 | Format::Strip16 | Format::NpyU16 | Format::Dds16 | Format::Ktx2U16 => {
                "floor(rank*65536/levels)"
            }
            Format::NpyRanks => "rank",
            Format::NpyF32 | Format::Exr | Format::DdsF32 | Format::Ktx2F32 => "(rank+0.5)/levels",
        }
    }

    /// The sample type the format stores: `u8`, `u16`, `u32` or `f32`.
    pub fn sample_type(self) -> &'static str {
        match self {
            Format::Png8 | Format::Strip8 | Format::NpyU8 | Format::Dds8 | Format::Ktx2U8 => "u8",
            Format::Png16 | Format::Strip16 | Format::NpyU16 | Format::Dds16 | Format::Ktx2U16 => {
                "u16"
            }
            Format::NpyRanks => "u32",
            Format::NpyF32 | Format::Exr | Format::DdsF32 | Format::Ktx2F32 => "f32",
        }
    }

    /// Every scalar format storing samples of `sample_type`.
    pub fn storing(sample_type: &str) -> Vec<Format> {
        [
            Format::Png8,
            Format::Png16,
            Format::Strip8,
            Format::Strip16,
            Format::NpyRanks,
            Format::NpyF32,
            Format::NpyU8,
            Format::NpyU16,
            Format::Dds8,
            Format::Dds16,
            Format::DdsF32,
            Format::Ktx2U8,
            Format::Ktx2U16,
            Format::Ktx2F32,
        ]
        .into_iter()
        .filter(|f| f.sample_type() == sample_type)
        .collect()
    }

    fn samples(self, ranks: &Ranks) -> Samples {
        match self {
            Format::Png8 | Format::Strip8 | Format::NpyU8 | Format::Dds8 | Format::Ktx2U8 => {
                Samples::U8(ranks.to_u8())
            }
            Format::Png16 | Format::Strip16 | Format::NpyU16 | Format::Dds16 | Format::Ktx2U16 => {
                Samples::U16(ranks.to_u16())
            }
            Format::NpyRanks => Samples::U32(ranks.as_slice().to_vec()),
            Format::NpyF32 | Format::Exr | Format::DdsF32 | Format::Ktx2F32 => {
                Samples::F32(ranks.to_f32())
            }
        }
    }
}

/// Writes `ranks` into `dir` (created if missing) as files named `<stem>…`; returns their
/// names in slice order. Each file is written atomically.
pub fn write_ranks(
    dir: &Path,
    stem: &str,
    ranks: &Ranks,
    format: Format,
) -> Result<Vec<String>, IoError> {
    refuse_exr(dir, format)?;
    write_samples(
        dir,
        stem,
        ranks.shape().dims(),
        &format.samples(ranks),
        format,
    )
}

fn refuse_exr(dir: &Path, format: Format) -> Result<(), IoError> {
    if format == Format::Exr {
        return Err(IoError::format(
            dir,
            "exr is written for vector masks; scalar masks use png8, png16, strip, strip16 or npy*",
        ));
    }
    Ok(())
}

/// Writes a mask of values in [0, 1) (baselines): 8-bit formats store ⌊v·256⌋, 16-bit
/// ⌊v·65536⌋, `npy-f32` the values; `npy` (u32 ranks) is refused.
pub fn write_values(
    dir: &Path,
    stem: &str,
    mask: &ScalarMask,
    format: Format,
) -> Result<Vec<String>, IoError> {
    refuse_exr(dir, format)?;
    let quantize = |levels: f32| {
        mask.values()
            .iter()
            .map(move |&v| (v * levels).floor().clamp(0.0, levels - 1.0))
    };
    let samples = match format {
        Format::Png8 | Format::Strip8 | Format::NpyU8 | Format::Dds8 | Format::Ktx2U8 => {
            Samples::U8(quantize(256.0).map(|v| v as u8).collect())
        }
        Format::Png16 | Format::Strip16 | Format::NpyU16 | Format::Dds16 | Format::Ktx2U16 => {
            Samples::U16(quantize(65536.0).map(|v| v as u16).collect())
        }
        Format::NpyF32 | Format::Exr | Format::DdsF32 | Format::Ktx2F32 => {
            Samples::F32(mask.values().to_vec())
        }
        Format::NpyRanks => {
            return Err(IoError::format(
                dir,
                "format npy stores u32 ranks, which this mask does not have; expected npy-f32, npy-u8, npy-u16 or a PNG format",
            ));
        }
    };
    write_samples(dir, stem, mask.dims(), &samples, format)
}

/// Writes a loaded mask's samples unchanged in `format`, which must store the same sample
/// type (conversion between formats keeps every value exactly).
pub fn write_loaded(
    dir: &Path,
    stem: &str,
    mask: &LoadedMask,
    format: Format,
) -> Result<Vec<String>, IoError> {
    refuse_exr(dir, format)?;
    let have = mask.samples.type_name();
    if format.sample_type() != have {
        let fits: Vec<&str> = Format::storing(have).iter().map(|f| f.name()).collect();
        return Err(IoError::format(
            dir,
            format!(
                "format {} stores {} samples but the mask holds {have}; expected one of {}",
                format.name(),
                format.sample_type(),
                fits.join(", ")
            ),
        ));
    }
    write_samples(dir, stem, &mask.dims, &mask.samples, format)
}

/// How [`write_values`] stores values, for the manifest.
pub fn values_rule(format: Format) -> &'static str {
    match format {
        Format::Png8 | Format::Strip8 | Format::NpyU8 | Format::Dds8 | Format::Ktx2U8 => {
            "floor(value*256)"
        }
        Format::Png16 | Format::Strip16 | Format::NpyU16 | Format::Dds16 | Format::Ktx2U16 => {
            "floor(value*65536)"
        }
        Format::NpyF32 | Format::NpyRanks | Format::Exr | Format::DdsF32 | Format::Ktx2F32 => {
            "value"
        }
    }
}

fn write_samples(
    dir: &Path,
    stem: &str,
    dims: &[usize],
    samples: &Samples,
    format: Format,
) -> Result<Vec<String>, IoError> {
    std::fs::create_dir_all(dir).map_err(|e| IoError::io(dir, e))?;
    let (w, h) = (dims[0], dims.get(1).copied().unwrap_or(1));
    let slices = dims.iter().product::<usize>() / (w * h);
    let mut names = Vec::new();
    match format {
        Format::Png8 | Format::Png16 => {
            for (i, part) in split(samples, slices).iter().enumerate() {
                let name = format!("{stem}_{i}.png");
                write_gray_png(&dir.join(&name), w, h, part)?;
                names.push(name);
            }
        }
        Format::Strip8 | Format::Strip16 => {
            let name = format!("{stem}_strip.png");
            write_gray_png(&dir.join(&name), w, h * slices, samples)?;
            names.push(name);
        }
        Format::Dds8 | Format::Dds16 | Format::DdsF32 => {
            let name = format!("{stem}.dds");
            crate::engine::write_dds(&dir.join(&name), dims, samples)?;
            names.push(name);
        }
        Format::Ktx2U8 | Format::Ktx2U16 | Format::Ktx2F32 => {
            let name = format!("{stem}.ktx2");
            crate::engine::write_ktx2(&dir.join(&name), dims, samples)?;
            names.push(name);
        }
        _ => {
            let name = format!("{stem}.npy");
            write_npy(&dir.join(&name), dims, samples)?;
            names.push(name);
        }
    }
    Ok(names)
}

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

/// Axis sizes written in a name like `stbn_scalar_2Dx1Dx1D_128x128x64x1_12.png`.
fn dims_from_name(path: &Path) -> Option<Vec<usize>> {
    let stem = path.file_stem()?.to_str()?;
    let mut parts: Vec<&str> = stem.split('_').collect();
    parts.pop();
    parts
        .iter()
        .rev()
        .find_map(|p| stbn_core::parse_size(p).ok().filter(|d| d.len() >= 2))
}

pub(crate) fn load_slices(
    dir: &Path,
    files: &[PathBuf],
    shape: Option<&[usize]>,
    channel: usize,
) -> Result<LoadedMask, IoError> {
    if files.is_empty() {
        return Err(IoError::geometry(
            dir,
            "no slice PNGs named like <name>_<number>.png and no manifest.json",
        ));
    }
    let mut parts = Vec::with_capacity(files.len());
    let mut size = None;
    for f in files {
        let (w, h, s) = read_png_channel(f, channel)?;
        match size {
            None => size = Some((w, h)),
            Some(prev) if prev != (w, h) => {
                return Err(IoError::geometry(
                    f,
                    format!(
                        "slice is {w}x{h} but the first slice is {}x{}",
                        prev.0, prev.1
                    ),
                ));
            }
            _ => {}
        }
        parts.push(s);
    }
    let (w, h) = size.expect("at least one slice");
    let samples =
        join(parts).ok_or_else(|| IoError::geometry(dir, "slices mix 8-bit and 16-bit PNGs"))?;
    let dims = match shape {
        Some(s) => s.to_vec(),
        None => match dims_from_name(&files[0]) {
            Some(d) if d[0] == w && d[1] == h && d.iter().product::<usize>() == samples.len() => d,
            _ => vec![w, h, files.len()],
        },
    };
    check_cells(dir, &dims, &samples)?;
    Ok(LoadedMask { dims, samples })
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

pub(crate) fn check_cells(path: &Path, dims: &[usize], samples: &Samples) -> Result<(), IoError> {
    stbn_core::Shape::new(dims)?;
    let cells: usize = dims.iter().product();
    if cells != samples.len() {
        return Err(IoError::geometry(
            path,
            format!(
                "files hold {} samples but shape {:?} needs {cells}",
                samples.len(),
                dims
            ),
        ));
    }
    Ok(())
}
