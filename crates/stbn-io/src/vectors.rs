//! Vector masks on disk: NVIDIA's 8-bit encoding of components in [−1, 1], and reading a
//! whole vector mask back through its manifest.

use std::path::Path;

use stbn_core::VectorMask;

use crate::read::load_all;
use crate::{IoError, LoadOptions, MANIFEST_NAME, Manifest};

/// NVIDIA's 8-bit encoding of a component in [−1, 1].
pub fn encode_unorm8(v: f32) -> u8 {
    ((v * 0.5 + 0.5) * 256.0).floor().clamp(0.0, 255.0) as u8
}

/// The centre of the 8-bit bin back in [−1, 1].
pub fn decode_unorm8(u: u8) -> f32 {
    (u as f32 + 0.5) / 256.0 * 2.0 - 1.0
}

/// Reads back a vector mask (a folder or its manifest, or a multi-channel texture or
/// `.bin`): integer samples decoded to the centre of their bin, floats as stored.
pub fn load_vectors(path: &Path) -> Result<VectorMask, IoError> {
    let loaded = load_all(path, &LoadOptions::default())?;
    let vector = loaded.channels > 1 || Manifest::find(path).is_some_and(|m| m.is_vector());
    if !vector {
        return Err(IoError::format(
            if path.is_dir() {
                path.join(MANIFEST_NAME)
            } else {
                path.to_path_buf()
            },
            format!(
                "holds a mask of {} channel(s); expected a vector mask",
                loaded.channels
            ),
        ));
    }
    loaded.to_vectors().map_err(IoError::from)
}
