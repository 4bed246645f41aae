//! Reading and writing STBN masks: gray PNG slices and strips (8/16-bit), RGBA PNG slices of
//! vector masks (NVIDIA's encoding), `.npy` / `.npz`, OpenEXR, DDS and KTX2 3D textures and
//! texture arrays, raw `.bin` with a JSON sidecar, and the JSON manifest beside every output.
//! One module per codec, `read` and `write` over them; every write is atomic (temporary file,
//! then rename).
//!
//! ```
//! use stbn_core::{Silent, VoidAndClusterBuilder};
//! use stbn_io::{LoadOptions, load, write_ranks};
//! let ranks = VoidAndClusterBuilder::new(&[16, 16, 4]).seed(1).build()?.generate(&mut Silent)?;
//! let dir = std::env::temp_dir().join(format!("stbn-io-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir)?;
//! // An R8 UNORM 3D texture a shader reads as ⌊rank·256/N⌋/255.
//! let files = write_ranks(&dir, "mask", &ranks, "ktx2".parse()?)?;
//! let back = load(&dir.join(&files[0]), &LoadOptions::default())?;
//! assert_eq!(back.dims, [16, 16, 4]);
//! # std::fs::remove_dir_all(&dir)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod atomic;
mod bin;
mod checkpoint;
mod dds;
mod error;
mod estimate;
mod exr;
mod format;
mod ktx;
mod manifest;
mod npy;
mod png;
mod read;
mod samples;
mod slices;
mod texture;
mod vectors;
mod write;

pub use atomic::{write_atomic, write_bytes_atomic};
pub use bin::{BinSidecar, read_bin, sidecar_path, write_bin};
pub use checkpoint::{
    CHECKPOINT_MAGIC, CHECKPOINT_VERSION, RunCheckpoint, read_checkpoint, write_checkpoint,
};
pub use dds::{dds_layout, read_dds, write_dds};
pub use error::IoError;
pub use estimate::estimate_samples;
pub use exr::{read_exr, write_exr};
pub use format::{Container, Content, FORMAT_NAMES, Format, SampleType};
pub use ktx::{ktx2_layout, read_ktx2, write_ktx2};
pub use manifest::{MANIFEST_NAME, Manifest};
pub use npy::{read_npy, read_npz, write_npy};
pub use png::{
    numbered_slices, read_gray_png, read_png_channel, write_gray_png, write_rgb_png, write_rgba_png,
};
pub use read::{LoadOptions, is_vector, load, load_all, unit_range};
pub use samples::{LoadedMask, Samples};
pub use texture::{Layout, MAX_TEXTURE_SAMPLES, texel_bytes};
pub use vectors::{decode_unorm8, encode_unorm8, load_vectors};
pub use write::{
    content_of, write_loaded, write_ranks, write_values, write_vectors, write_vectors_with_alpha,
};

/// The README's examples, compiled and run as doc tests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
