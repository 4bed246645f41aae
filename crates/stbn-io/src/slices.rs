//! Numbered slice files read into one mask, and the check that samples fill a shape.

use std::path::{Path, PathBuf};

use crate::png::{join, read_png_channel};
use crate::{IoError, LoadedMask, Samples};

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
    Ok(LoadedMask::scalar(dims, samples))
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
