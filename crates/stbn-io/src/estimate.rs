//! How many samples loading a path would produce, from headers and file sizes alone, so a
//! caller can refuse an input whose memory would exceed its limit before anything is read.

use std::path::Path;

use crate::IoError;
use crate::manifest::{MANIFEST_NAME, Manifest};

/// An upper estimate of the samples (cells × channels) [`crate::load_all`] would decode from
/// `path`: uncompressed formats (`.npy`, `.bin`, DDS, KTX2) hold at most one sample per byte;
/// PNG and OpenEXR are read from their headers, `.npz` from its entry sizes, manifests from
/// their shape. Unreadable headers give 0: the reader itself then reports them.
pub fn estimate_samples(path: &Path) -> Result<u64, IoError> {
    let meta = std::fs::metadata(path).map_err(|e| IoError::io(path, e))?;
    if meta.is_dir() {
        let manifest = path.join(MANIFEST_NAME);
        if let Ok(m) = Manifest::read(&manifest) {
            let cells = m
                .shape
                .iter()
                .try_fold(m.channels.max(1) as u64, |a, &d| a.checked_mul(d as u64));
            return Ok(cells.unwrap_or(u64::MAX));
        }
        let slices = crate::png::numbered_slices(path).unwrap_or_default();
        let first = slices.first().map_or(0, |p| png_samples(p));
        return Ok(first.saturating_mul(slices.len() as u64));
    }
    Ok(match path.extension().and_then(|e| e.to_str()) {
        Some("png") => png_samples(path),
        Some("exr") => exr::meta::MetaData::read_from_file(path, false)
            .ok()
            .and_then(|m| {
                m.headers.first().map(|h| {
                    let s = h.layer_size;
                    (s.width() as u64) * (s.height() as u64) * h.channels.list.len() as u64
                })
            })
            .unwrap_or(0),
        Some("npz") => std::fs::File::open(path)
            .ok()
            .and_then(|f| zip::ZipArchive::new(f).ok())
            .map(|mut z| {
                (0..z.len())
                    .filter_map(|i| z.by_index(i).ok().map(|e| e.size()))
                    .sum::<u64>()
            })
            .unwrap_or(0),
        // Uncompressed: at most one sample per byte of the file (a header that claims more
        // is refused by the reader before it allocates).
        _ => meta.len(),
    })
}

/// Pixels × channels a PNG's header declares.
fn png_samples(path: &Path) -> u64 {
    image::ImageReader::open(path)
        .ok()
        .and_then(|r| r.with_guessed_format().ok())
        .and_then(|r| r.into_dimensions().ok())
        .map_or(0, |(w, h)| u64::from(w) * u64::from(h) * 4)
}
