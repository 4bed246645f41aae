//! Raw packed texels: `<name>.bin` holds the samples little-endian, channels fastest, then x,
//! y, z, …; `<name>.bin.json` says the shape, channels and sample type. For engines that
//! upload bytes themselves. The sidecar is checked against the file's length before any
//! sample is read.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::atomic::{write_atomic, write_bytes_atomic};
use crate::{IoError, LoadedMask, SampleType, Samples};

/// Most samples a sidecar may declare: 2^30.
const MAX_BIN_SAMPLES: usize = 1 << 30;

/// What a `.bin` holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BinSidecar {
    /// Axis sizes, x first.
    pub shape: Vec<usize>,
    /// Samples per cell.
    pub channels: usize,
    /// `u8`, `u16`, `u32` or `f32`.
    pub sample: String,
    /// Always `little`.
    pub byte_order: String,
    /// Always `channels fastest, then x, y, z, …`.
    pub order: String,
    /// Length of the `.bin` in bytes.
    pub bytes: u64,
    /// How samples relate to ranks, values or components.
    pub values: String,
}

/// The sidecar path of a `.bin`.
pub fn sidecar_path(bin: &Path) -> PathBuf {
    let mut name = bin.file_name().unwrap_or_default().to_os_string();
    name.push(".json");
    bin.with_file_name(name)
}

/// Writes `mask` as `path` (a `.bin`) and its sidecar; `values` describes the encoding.
pub fn write_bin(path: &Path, mask: &LoadedMask, values: &str) -> Result<(), IoError> {
    let bytes = mask.samples.to_le_bytes();
    let sidecar = BinSidecar {
        shape: mask.dims.clone(),
        channels: mask.channels,
        sample: mask.samples.type_name().into(),
        byte_order: "little".into(),
        order: "channels fastest, then x, y, z, …".into(),
        bytes: bytes.len() as u64,
        values: values.into(),
    };
    write_atomic(path, |w| {
        std::io::Write::write_all(w, &bytes).map_err(|e| IoError::io(path, e))
    })?;
    let side = sidecar_path(path);
    let text = serde_json::to_string_pretty(&sidecar)
        .map_err(|e| IoError::format(&side, format!("cannot encode sidecar: {e}")))?;
    write_bytes_atomic(&side, text.as_bytes())
}

/// Reads a `.bin` through its sidecar.
pub fn read_bin(path: &Path) -> Result<LoadedMask, IoError> {
    let side = sidecar_path(path);
    let text = std::fs::read_to_string(&side).map_err(|e| IoError::io(&side, e))?;
    let bad = |msg: String| IoError::format(&side, msg);
    let s: BinSidecar =
        serde_json::from_str(&text).map_err(|e| bad(format!("not a valid .bin sidecar: {e}")))?;
    let sample = match s.sample.as_str() {
        "u8" => SampleType::U8,
        "u16" => SampleType::U16,
        "u32" => SampleType::U32,
        "f32" => SampleType::F32,
        other => {
            return Err(bad(format!(
                "sample '{other}'; expected u8, u16, u32 or f32"
            )));
        }
    };
    if s.byte_order != "little" {
        return Err(bad(format!(
            "byte_order '{}'; expected little",
            s.byte_order
        )));
    }
    if !(1..=4).contains(&s.channels) {
        return Err(bad(format!("channels {}; expected 1 to 4", s.channels)));
    }
    stbn_core::Shape::new(&s.shape).map_err(|e| bad(format!("shape {:?}: {e}", s.shape)))?;
    let n = s
        .shape
        .iter()
        .try_fold(s.channels, |a, &d| a.checked_mul(d))
        .filter(|&n| n <= MAX_BIN_SAMPLES)
        .ok_or_else(|| {
            bad(format!(
                "shape {:?} of {} channel(s) declares more than {MAX_BIN_SAMPLES} samples",
                s.shape, s.channels
            ))
        })?;
    let need = (n * sample.size()) as u64;
    let have = std::fs::metadata(path)
        .map_err(|e| IoError::io(path, e))?
        .len();
    if have != need {
        return Err(IoError::format(
            path,
            format!(
                "holds {have} bytes; the sidecar's shape {:?} of {} {} channel(s) needs {need}",
                s.shape, s.channels, s.sample
            ),
        ));
    }
    let bytes = std::fs::read(path).map_err(|e| IoError::io(path, e))?;
    if bytes.len() as u64 != need {
        return Err(IoError::format(path, "changed size while being read"));
    }
    let samples = Samples::from_le_bytes(sample, &bytes);
    samples.check_finite(path)?;
    Ok(LoadedMask {
        dims: s.shape,
        channels: s.channels,
        samples,
    })
}
