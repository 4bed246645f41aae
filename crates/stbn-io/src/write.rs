//! Writing whole scalar masks in a chosen format, one file per slice or one packed file.

use std::path::Path;

use stbn_core::{Ranks, ScalarMask};

use crate::npy::write_npy;
use crate::png::{split, write_gray_png};
use crate::{Format, IoError, LoadedMask, Samples};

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
