//! NumPy `.npy` (format 1.0/2.0): little-endian u8, u16, u32 or f32, C order.
//! A mask of axes (x, y, z, …) is stored with shape (…, z, y, x).

use std::io::Write;
use std::path::Path;

use crate::atomic::write_atomic;
use crate::{IoError, LoadedMask, Samples};

const MAGIC: &[u8] = b"\x93NUMPY";

/// Writes `samples` of a mask with axis sizes `dims` (x first).
pub fn write_npy(path: &Path, dims: &[usize], samples: &Samples) -> Result<(), IoError> {
    let descr = match samples {
        Samples::U8(_) => "|u1",
        Samples::U16(_) => "<u2",
        Samples::U32(_) => "<u4",
        Samples::F32(_) => "<f4",
    };
    let shape: Vec<String> = dims.iter().rev().map(|d| d.to_string()).collect();
    let shape = if shape.len() == 1 {
        format!("({},)", shape[0])
    } else {
        format!("({})", shape.join(", "))
    };
    let mut header = format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape}, }}");
    // Pad so that magic + version + length + header + '\n' is a multiple of 64.
    let unpadded = MAGIC.len() + 2 + 2 + header.len() + 1;
    header.push_str(&" ".repeat(unpadded.next_multiple_of(64) - unpadded));
    header.push('\n');
    write_atomic(path, |w| {
        let io = |e| IoError::io(path, e);
        w.write_all(MAGIC).map_err(io)?;
        w.write_all(&[1, 0]).map_err(io)?;
        w.write_all(&(header.len() as u16).to_le_bytes())
            .map_err(io)?;
        w.write_all(header.as_bytes()).map_err(io)?;
        match samples {
            Samples::U8(v) => w.write_all(v).map_err(io),
            Samples::U16(v) => v
                .iter()
                .try_for_each(|x| w.write_all(&x.to_le_bytes()).map_err(io)),
            Samples::U32(v) => v
                .iter()
                .try_for_each(|x| w.write_all(&x.to_le_bytes()).map_err(io)),
            Samples::F32(v) => v
                .iter()
                .try_for_each(|x| w.write_all(&x.to_le_bytes()).map_err(io)),
        }
    })
}

/// Reads a `.npy` written by [`write_npy`] or by NumPy (C order, little-endian).
pub fn read_npy(path: &Path) -> Result<LoadedMask, IoError> {
    let bytes = std::fs::read(path).map_err(|e| IoError::io(path, e))?;
    let bad = |msg: String| IoError::format(path, msg);
    if bytes.len() < 10 || &bytes[..6] != MAGIC {
        return Err(bad("not a .npy file (missing \\x93NUMPY magic)".into()));
    }
    let (hlen, hstart) = match bytes[6] {
        1 => (u16::from_le_bytes([bytes[8], bytes[9]]) as usize, 10),
        2 | 3 if bytes.len() >= 12 => (
            u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
            12,
        ),
        v => {
            return Err(bad(format!(
                ".npy version {v} is not supported; expected 1, 2 or 3"
            )));
        }
    };
    let header = bytes
        .get(hstart..hstart + hlen)
        .ok_or_else(|| bad("header is truncated".into()))?;
    let header = std::str::from_utf8(header).map_err(|_| bad("header is not text".into()))?;
    let field = |key: &str| -> Option<&str> {
        let at = header.find(&format!("'{key}'"))? + key.len() + 2;
        Some(header[at..].trim_start().strip_prefix(':')?.trim_start())
    };
    let descr = field("descr")
        .and_then(|s| s.strip_prefix('\''))
        .and_then(|s| s.split('\'').next())
        .ok_or_else(|| bad("header has no 'descr'".into()))?;
    if field("fortran_order").is_some_and(|s| s.starts_with("True")) {
        return Err(bad(
            "Fortran-order arrays are not supported; expected C order".into(),
        ));
    }
    let shape_text = field("shape")
        .and_then(|s| s.strip_prefix('('))
        .and_then(|s| s.split(')').next())
        .ok_or_else(|| bad("header has no 'shape'".into()))?;
    let mut dims: Vec<usize> = Vec::new();
    for part in shape_text
        .split(',')
        .map(str::trim)
        .filter(|p| !p.is_empty())
    {
        dims.push(
            part.parse()
                .map_err(|_| bad(format!("shape entry '{part}' is not a whole number")))?,
        );
    }
    dims.reverse();
    stbn_core::Shape::new(&dims)?;
    let cells: usize = dims.iter().product();
    let data = &bytes[hstart + hlen..];
    let (size, make): (usize, fn(&[u8]) -> Samples) = match descr {
        "|u1" | "<u1" | "u1" => (1, |d| Samples::U8(d.to_vec())),
        "<u2" => (2, |d| {
            Samples::U16(
                d.chunks_exact(2)
                    .map(|c| u16::from_le_bytes([c[0], c[1]]))
                    .collect(),
            )
        }),
        "<u4" => (4, |d| {
            Samples::U32(
                d.chunks_exact(4)
                    .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                    .collect(),
            )
        }),
        "<f4" => (4, |d| {
            Samples::F32(
                d.chunks_exact(4)
                    .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                    .collect(),
            )
        }),
        other => {
            return Err(bad(format!(
                "dtype '{other}' is not supported; expected |u1, <u2, <u4 or <f4"
            )));
        }
    };
    if data.len() != cells * size {
        return Err(bad(format!(
            "data has {} bytes; shape {:?} of {descr} needs {}",
            data.len(),
            shape_text,
            cells * size
        )));
    }
    Ok(LoadedMask {
        dims,
        samples: make(data),
    })
}
