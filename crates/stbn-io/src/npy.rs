//! NumPy `.npy` and `.npz` through `ndarray-npy`: every numeric dtype numpy users write
//! (f64, f32, u8, u16, u32, u64, i8…i64, bool), either byte order, C or Fortran order. A mask
//! of axes (x, y, z, …) is the array of shape (…, z, y, x). The header is read and checked
//! against the file's length before any array is allocated, so a header that lies about its
//! shape costs nothing.

use std::io::Cursor;
use std::path::Path;

use ndarray::{ArrayD, ArrayViewD, IxDyn};
use ndarray_npy::{NpzReader, ReadNpyExt, ReadableElement, WriteNpyExt};

use crate::atomic::write_atomic;
use crate::error::{one_line, quote};
use crate::{IoError, LoadedMask, Samples};

/// Writes `samples` of a mask with axis sizes `dims` (x first), little-endian, C order.
pub fn write_npy(path: &Path, dims: &[usize], samples: &Samples) -> Result<(), IoError> {
    let shape: Vec<usize> = dims.iter().rev().copied().collect();
    let bad = |e: ndarray::ShapeError| {
        IoError::format(path, format!("samples do not fit shape {dims:?}: {e}"))
    };
    let fail =
        |e: ndarray_npy::WriteNpyError| IoError::format(path, format!("cannot write .npy: {e}"));
    write_atomic(path, |w| match samples {
        Samples::U8(v) => ArrayViewD::from_shape(IxDyn(&shape), v)
            .map_err(bad)?
            .write_npy(w)
            .map_err(fail),
        Samples::U16(v) => ArrayViewD::from_shape(IxDyn(&shape), v)
            .map_err(bad)?
            .write_npy(w)
            .map_err(fail),
        Samples::U32(v) => ArrayViewD::from_shape(IxDyn(&shape), v)
            .map_err(bad)?
            .write_npy(w)
            .map_err(fail),
        Samples::F32(v) => ArrayViewD::from_shape(IxDyn(&shape), v)
            .map_err(bad)?
            .write_npy(w)
            .map_err(fail),
    })
}

/// Reads a `.npy` file.
pub fn read_npy(path: &Path) -> Result<LoadedMask, IoError> {
    let bytes = std::fs::read(path).map_err(|e| IoError::io(path, e))?;
    decode(path, &bytes)
}

/// Reads the one array of a `.npz` archive (plain or compressed).
pub fn read_npz(path: &Path) -> Result<LoadedMask, IoError> {
    let file = std::fs::File::open(path).map_err(|e| IoError::io(path, e))?;
    let bad = |msg: String| IoError::format(path, msg);
    let mut npz = NpzReader::new(file).map_err(|e| bad(format!("not a .npz archive: {e}")))?;
    let names = npz
        .names()
        .map_err(|e| bad(format!("unreadable .npz: {e}")))?;
    let [name] = &names[..] else {
        return Err(bad(format!(
            "holds {} arrays ({}); expected exactly one",
            names.len(),
            names.join(", ")
        )));
    };
    // The entry's bytes are a whole .npy file; read them with the same checks.
    let archive = std::fs::File::open(path).map_err(|e| IoError::io(path, e))?;
    let mut zip =
        zip::ZipArchive::new(archive).map_err(|e| bad(format!("not a .npz archive: {e}")))?;
    let entry = zip
        .by_index(0)
        .map_err(|e| bad(format!("entry '{name}': {e}")))?;
    let declared = entry.size();
    let limit = std::fs::metadata(path)
        .map_err(|e| IoError::io(path, e))?
        .len()
        .saturating_mul(1032)
        + (1 << 20);
    if declared > limit {
        return Err(bad(format!(
            "entry '{name}' declares {declared} bytes, more than the archive could hold"
        )));
    }
    let mut bytes = Vec::with_capacity(declared as usize);
    std::io::Read::read_to_end(&mut std::io::Read::take(entry, declared), &mut bytes)
        .map_err(|e| bad(format!("entry '{name}': {e}")))?;
    decode(path, &bytes)
}

/// The array in `bytes` (a whole `.npy` file) as samples.
fn decode(path: &Path, bytes: &[u8]) -> Result<LoadedMask, IoError> {
    let bad = |msg: String| IoError::format(path, msg);
    let mut cursor = Cursor::new(bytes);
    let header = ndarray_npy::npy::header::Header::from_reader(&mut cursor).map_err(|e| {
        let text = &bytes[bytes.iter().position(|&b| b == b'{').unwrap_or(0)..];
        bad(format!(
            "not a readable .npy header: {}; the header reads \"{}\"",
            one_line(&e.to_string()),
            quote(text, 80)
        ))
    })?;
    let descr = match &header.type_descriptor {
        py_literal::Value::String(s) => s.clone(),
        other => {
            return Err(bad(format!(
                "dtype {} is not supported; expected a numeric dtype such as <f8, <f4, |u1, <u2",
                quote(other.to_string().as_bytes(), 60)
            )));
        }
    };
    let item = descr
        .get(2..)
        .and_then(|n| n.parse::<usize>().ok())
        .filter(|_| descr.len() >= 3)
        .ok_or_else(|| bad(format!("dtype '{descr}' is not a numeric dtype")))?;
    let cells = header
        .shape
        .iter()
        .try_fold(1usize, |a, &d| a.checked_mul(d))
        .ok_or_else(|| bad(format!("shape {:?} overflows", header.shape)))?;
    let data = bytes.len() as u64 - cursor.position();
    if (cells as u128) * (item as u128) != data as u128 {
        return Err(bad(format!(
            "shape {:?} of {descr} needs {} bytes of data; the file has {data}",
            header.shape,
            cells as u128 * item as u128
        )));
    }
    let mut dims: Vec<usize> = header.shape.clone();
    dims.reverse();
    if dims.is_empty() {
        return Err(bad(
            "a 0-d array is not a mask; expected at least one axis".into()
        ));
    }
    stbn_core::Shape::new(&dims)?;
    let kind = &descr[1..2];
    let samples = match (kind, item) {
        ("u", 1) => Samples::U8(read::<u8>(path, bytes)?),
        ("u", 2) => Samples::U16(read::<u16>(path, bytes)?),
        ("u", 4) => Samples::U32(read::<u32>(path, bytes)?),
        ("u", 8) => ranks(path, read::<u64>(path, bytes)?)?,
        ("i", 1) => ranks(path, read::<i8>(path, bytes)?)?,
        ("i", 2) => ranks(path, read::<i16>(path, bytes)?)?,
        ("i", 4) => ranks(path, read::<i32>(path, bytes)?)?,
        ("i", 8) => ranks(path, read::<i64>(path, bytes)?)?,
        ("f", 4) => finite(path, read::<f32>(path, bytes)?)?,
        ("f", 8) => finite(
            path,
            read::<f64>(path, bytes)?
                .into_iter()
                .map(|v| v as f32)
                .collect(),
        )?,
        ("b", 1) => Samples::F32(
            read::<bool>(path, bytes)?
                .into_iter()
                .map(f32::from)
                .collect(),
        ),
        _ => {
            return Err(bad(format!(
                "dtype '{descr}' is not supported; expected f8, f4, u1, u2, u4, u8, i1…i8 or b1"
            )));
        }
    };
    Ok(LoadedMask::scalar(dims, samples))
}

/// The values in C order (x fastest), whatever the file's order and byte order.
fn read<T: ReadableElement + Clone>(path: &Path, bytes: &[u8]) -> Result<Vec<T>, IoError> {
    let a = ArrayD::<T>::read_npy(bytes)
        .map_err(|e| IoError::format(path, format!("cannot read the array: {e}")))?;
    Ok(if a.is_standard_layout() {
        a.into_raw_vec_and_offset().0
    } else {
        a.as_standard_layout().iter().cloned().collect()
    })
}

/// Integer arrays are ranks: non-negative, below 2^32.
fn ranks<T: Copy + TryInto<u32> + std::fmt::Display>(
    path: &Path,
    v: Vec<T>,
) -> Result<Samples, IoError> {
    let mut out = Vec::with_capacity(v.len());
    for (i, &x) in v.iter().enumerate() {
        out.push(x.try_into().map_err(|_| {
            IoError::format(
                path,
                format!(
                    "value {x} at index {i} is not a rank; expected integers from 0 to 4294967295"
                ),
            )
        })?);
    }
    Ok(Samples::U32(out))
}

/// Float arrays must be finite.
fn finite(path: &Path, v: Vec<f32>) -> Result<Samples, IoError> {
    let s = Samples::F32(v);
    s.check_finite(path)?;
    Ok(s)
}
