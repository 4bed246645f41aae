//! The JSON manifest written beside every output: what the files hold and how they were made.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::atomic::write_bytes_atomic;
use crate::format::Content;
use crate::{Format, IoError};

/// File name of the manifest inside an output folder.
pub const MANIFEST_NAME: &str = "manifest.json";

/// Everything needed to read the files back and to reproduce them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Manifest {
    /// Manifest schema version.
    pub manifest_version: u32,
    /// What the mask holds: `scalar`, a baseline (`white`, `golden`, …) or a vector kind
    /// (`vec2`, `hilbert`, …).
    pub kind: String,
    /// Values per cell: 1 for scalar masks (0 in older manifests means 1).
    #[serde(default)]
    pub channels: usize,
    /// Axis sizes, x first.
    pub shape: Vec<usize>,
    /// Storage format, by name (`png8`, `npy-f32`, `ktx2-array-16`, …).
    pub format: Format,
    /// Files of the mask, in slice order, relative to the manifest.
    pub files: Vec<String>,
    /// How stored values relate to ranks.
    #[serde(default)]
    pub values: String,
    /// `global` or `per-slice` ranks.
    #[serde(default)]
    pub rank_domain: String,
    /// Axis groups, e.g. `2Dx1D`.
    #[serde(default)]
    pub groups: String,
    /// σ per axis.
    #[serde(default)]
    pub sigma: Vec<f64>,
    /// Weight per group.
    #[serde(default)]
    pub group_weights: Vec<f64>,
    /// Toroidal flag per axis.
    #[serde(default)]
    pub toroidal: Vec<bool>,
    /// Initial pattern density.
    #[serde(default)]
    pub density: f64,
    /// Seed.
    #[serde(default)]
    pub seed: u64,
    /// Kernel cutoff, or `null` if untruncated.
    #[serde(default)]
    pub kernel_cutoff: Option<f64>,
    /// Generator used.
    #[serde(default)]
    pub algorithm: String,
    /// Version of the stbn crates that wrote it.
    #[serde(default)]
    pub crate_version: String,
    /// Seconds the generation took.
    #[serde(default)]
    pub wall_time_s: f64,
}

impl Manifest {
    /// A manifest of `files` holding `content` of `shape` in `format`: channels, the value
    /// rule and the crate version filled in; provenance fields (groups, σ, seed…) left
    /// default for the caller to set.
    pub fn new(
        kind: impl Into<String>,
        shape: &[usize],
        content: Content,
        format: Format,
        files: Vec<String>,
    ) -> Manifest {
        let (channels, values) = match content {
            Content::Ranks => (1, format.rank_rule().to_string()),
            Content::Values => (1, format.value_rule().to_string()),
            Content::Vectors(c) => (c, vector_layout(format, c)),
        };
        Manifest {
            manifest_version: 1,
            kind: kind.into(),
            channels,
            shape: shape.to_vec(),
            format,
            files,
            values,
            crate_version: env!("CARGO_PKG_VERSION").into(),
            ..Manifest::default()
        }
    }

    /// Whether the files hold vector values in [−1, 1] (RGBA PNGs or (…, C) float arrays)
    /// rather than scalar values in [0, 1).
    pub fn is_vector(&self) -> bool {
        self.channels > 1 || self.kind == "vec1"
    }

    /// The manifest of a folder, or a manifest file itself; `None` for anything else or a
    /// manifest that does not read.
    pub fn find(path: &Path) -> Option<Manifest> {
        let file = if path.is_dir() {
            path.join(MANIFEST_NAME)
        } else if path.file_name().and_then(|n| n.to_str()) == Some(MANIFEST_NAME) {
            path.to_path_buf()
        } else {
            return None;
        };
        Manifest::read(&file).ok()
    }

    /// Writes the manifest atomically.
    pub fn write(&self, path: &Path) -> Result<(), IoError> {
        let text = serde_json::to_string_pretty(self)
            .map_err(|e| IoError::format(path, format!("cannot encode manifest: {e}")))?;
        write_bytes_atomic(path, text.as_bytes())
    }

    /// Reads a manifest.
    pub fn read(path: &Path) -> Result<Self, IoError> {
        let text = std::fs::read_to_string(path).map_err(|e| IoError::io(path, e))?;
        serde_json::from_str(&text)
            .map_err(|e| IoError::format(path, format!("not a valid stbn manifest: {e}")))
    }
}

/// The encoding and layout of `c` vector components in `format`, for the manifest.
fn vector_layout(format: Format, c: usize) -> String {
    use crate::format::Container as K;
    let rule = format.vector_rule();
    match format.container {
        K::Png => format!("RGBA8 per slice: {rule} per component, unused 0, A 255 or the pdf"),
        K::Exr => format!("{c} f32 channels R, G, B, A per slice: {rule}"),
        K::Npy => format!("{rule}, shape (..., Z, Y, X, {c})"),
        K::Dds | K::DdsArray | K::Ktx2 | K::Ktx2Array if c == 3 => {
            format!("RGBA texels: {rule}, A the largest value")
        }
        _ => format!("{c} components per texel: {rule}"),
    }
}
