//! Gray PNG slices (one file per XY slice) and vertical strips (all slices stacked).

use std::path::{Path, PathBuf};

use image::{DynamicImage, ImageBuffer, ImageFormat, Luma};

use crate::atomic::write_atomic;
use crate::{IoError, Samples};

/// Writes one `w`×`h` gray PNG atomically; `data` is u8 or u16 samples.
pub fn write_gray_png(path: &Path, w: usize, h: usize, data: &Samples) -> Result<(), IoError> {
    // `from_raw` takes longer buffers too, which the encoder then refuses with a panic.
    if data.len() != w * h {
        return Err(IoError::geometry(
            path,
            format!(
                "{} samples for a {w}×{h} image; expected {}",
                data.len(),
                w * h
            ),
        ));
    }
    let img = match data {
        Samples::U8(v) => DynamicImage::ImageLuma8(
            ImageBuffer::<Luma<u8>, _>::from_raw(w as u32, h as u32, v.clone())
                .ok_or_else(|| IoError::geometry(path, "sample count does not match w×h"))?,
        ),
        Samples::U16(v) => DynamicImage::ImageLuma16(
            ImageBuffer::<Luma<u16>, _>::from_raw(w as u32, h as u32, v.clone())
                .ok_or_else(|| IoError::geometry(path, "sample count does not match w×h"))?,
        ),
        other => {
            return Err(IoError::format(
                path,
                format!("PNG stores u8 or u16 samples, not {}", other.type_name()),
            ));
        }
    };
    write_atomic(path, |out| {
        img.write_to(out, ImageFormat::Png)
            .map_err(|e| IoError::format(path, format!("PNG encoding failed: {e}")))
    })
}

/// Writes one `w`×`h` 8-bit RGB PNG atomically (figures); `rgb` holds 3 bytes per pixel.
pub fn write_rgb_png(path: &Path, w: usize, h: usize, rgb: &[u8]) -> Result<(), IoError> {
    if rgb.len() != w * h * 3 {
        return Err(IoError::geometry(
            path,
            format!(
                "{} bytes for a {w}×{h} RGB image; expected {}",
                rgb.len(),
                w * h * 3
            ),
        ));
    }
    let img = image::RgbImage::from_raw(w as u32, h as u32, rgb.to_vec())
        .ok_or_else(|| IoError::geometry(path, "byte count does not match w×h×3"))?;
    write_atomic(path, |out| {
        DynamicImage::ImageRgb8(img)
            .write_to(out, ImageFormat::Png)
            .map_err(|e| IoError::format(path, format!("PNG encoding failed: {e}")))
    })
}

/// Reads a PNG as gray samples: channel 0 of gray, gray-alpha, RGB or RGBA images, keeping
/// 8 or 16 bits. Returns (width, height, samples).
pub fn read_gray_png(path: &Path) -> Result<(usize, usize, Samples), IoError> {
    read_png_channel(path, 0)
}

/// Reads channel `c` of a PNG (gray 1, gray-alpha 2, RGB 3, RGBA 4 channels), keeping 8 or
/// 16 bits. Returns (width, height, samples).
pub fn read_png_channel(path: &Path, c: usize) -> Result<(usize, usize, Samples), IoError> {
    let bytes = std::fs::read(path).map_err(|e| IoError::io(path, e))?;
    let img = image::load_from_memory_with_format(&bytes, ImageFormat::Png)
        .map_err(|e| IoError::format(path, format!("not a readable PNG: {e}")))?;
    let (w, h) = (img.width() as usize, img.height() as usize);
    let n = img.color().channel_count() as usize;
    if c >= n {
        return Err(IoError::format(
            path,
            format!("channel {c} asked for, but the PNG has {n} channel(s)"),
        ));
    }
    let samples = match img {
        DynamicImage::ImageLuma8(b) => Samples::U8(b.into_raw()),
        DynamicImage::ImageLuma16(b) => Samples::U16(b.into_raw()),
        DynamicImage::ImageLumaA8(b) => Samples::U8(channel(b.as_raw(), 2, c)),
        DynamicImage::ImageRgb8(b) => Samples::U8(channel(b.as_raw(), 3, c)),
        DynamicImage::ImageRgba8(b) => Samples::U8(channel(b.as_raw(), 4, c)),
        DynamicImage::ImageLumaA16(b) => Samples::U16(channel(b.as_raw(), 2, c)),
        DynamicImage::ImageRgb16(b) => Samples::U16(channel(b.as_raw(), 3, c)),
        DynamicImage::ImageRgba16(b) => Samples::U16(channel(b.as_raw(), 4, c)),
        other => Samples::U8(other.to_luma8().into_raw()),
    };
    Ok((w, h, samples))
}

/// Writes one `w`×`h` 8-bit RGBA PNG atomically; `rgba` holds 4 bytes per pixel.
pub fn write_rgba_png(path: &Path, w: usize, h: usize, rgba: Vec<u8>) -> Result<(), IoError> {
    let img = image::RgbaImage::from_raw(w as u32, h as u32, rgba)
        .ok_or_else(|| IoError::geometry(path, "byte count does not match w×h×4"))?;
    write_atomic(path, |out| {
        DynamicImage::ImageRgba8(img)
            .write_to(out, ImageFormat::Png)
            .map_err(|e| IoError::format(path, format!("PNG encoding failed: {e}")))
    })
}

fn channel<T: Copy>(raw: &[T], channels: usize, c: usize) -> Vec<T> {
    raw.iter().skip(c).step_by(channels).copied().collect()
}

/// Splits samples into `n` equal consecutive parts.
pub(crate) fn split(samples: &Samples, n: usize) -> Vec<Samples> {
    let per = samples.len() / n.max(1);
    match samples {
        Samples::U8(v) => v.chunks(per).map(|c| Samples::U8(c.to_vec())).collect(),
        Samples::U16(v) => v.chunks(per).map(|c| Samples::U16(c.to_vec())).collect(),
        Samples::U32(v) => v.chunks(per).map(|c| Samples::U32(c.to_vec())).collect(),
        Samples::F32(v) => v.chunks(per).map(|c| Samples::F32(c.to_vec())).collect(),
    }
}

/// Joins parts of one sample type; `None` if the types differ.
pub(crate) fn join(parts: Vec<Samples>) -> Option<Samples> {
    let mut it = parts.into_iter();
    let mut acc = it.next()?;
    for p in it {
        match (&mut acc, p) {
            (Samples::U8(a), Samples::U8(b)) => a.extend(b),
            (Samples::U16(a), Samples::U16(b)) => a.extend(b),
            (Samples::U32(a), Samples::U32(b)) => a.extend(b),
            (Samples::F32(a), Samples::F32(b)) => a.extend(b),
            _ => return None,
        }
    }
    Some(acc)
}

/// PNG files in `dir` whose names end in `_<number>.png`, sorted by that number.
pub fn numbered_slices(dir: &Path) -> Result<Vec<PathBuf>, IoError> {
    let mut found: Vec<(u64, PathBuf)> = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| IoError::io(dir, e))? {
        let path = entry.map_err(|e| IoError::io(dir, e))?.path();
        let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
            continue;
        };
        let Some(stem) = name.strip_suffix(".png") else {
            continue;
        };
        if let Some(num) = stem.rsplit('_').next().and_then(|s| s.parse::<u64>().ok()) {
            found.push((num, path));
        }
    }
    found.sort();
    for pair in found.windows(2) {
        if pair[0].0 == pair[1].0 {
            return Err(IoError::geometry(
                dir,
                format!("two slices are numbered {}", pair[0].0),
            ));
        }
    }
    Ok(found.into_iter().map(|(_, p)| p).collect())
}
