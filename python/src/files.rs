//! `load` and `save`: every layout stbn-io reads and writes, numpy arrays in and out, with
//! the manifest that travels beside the files.

use std::path::{Path, PathBuf};

use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use stbn_io::{Content, Format, LoadOptions, LoadedMask, MANIFEST_NAME, Manifest, Samples};

use crate::errors::{guarded, io, value};
use crate::generate::samples_array;

/// The format names `save` accepts.
#[pyfunction]
pub fn formats() -> &'static str {
    stbn_io::FORMAT_NAMES
}

/// The manifest of `path`: its own (a folder or a manifest file), or that of the folder a
/// file lies in when the manifest lists the file.
fn manifest_of(path: &Path) -> Option<Manifest> {
    Manifest::find(path).or_else(|| {
        let name = path.file_name()?.to_str()?;
        Manifest::find(path.parent()?).filter(|m| m.files.iter().any(|f| f == name))
    })
}

/// Reads a mask, all its channels, as stored; returns (array, manifest JSON or None).
#[pyfunction]
#[pyo3(signature = (path, slice_height, normalize))]
pub fn load<'py>(
    py: Python<'py>,
    path: PathBuf,
    slice_height: Option<usize>,
    normalize: bool,
) -> PyResult<(Bound<'py, PyAny>, Option<String>)> {
    guarded(|| {
        let opts = LoadOptions {
            slice_height,
            channel: 0,
            normalize,
        };
        let mut mask = py.detach(|| stbn_io::load_all(&path, &opts)).map_err(io)?;
        let manifest = manifest_of(&path);
        let vector = mask.channels > 1 || manifest.as_ref().is_some_and(Manifest::is_vector);
        if !vector {
            stbn_io::unit_range(&path, &mut mask, normalize).map_err(io)?;
        } else if normalize {
            return Err(value(format!(
                "normalize: {} is a vector mask; expected a scalar mask (vectors are read as stored)",
                path.display()
            )));
        }
        let json = manifest
            .map(|m| serde_json::to_string(&m))
            .transpose()
            .map_err(|e| value(format!("manifest: {e}")))?;
        let array = samples_array(py, &mask.dims, mask.channels, mask.samples)?;
        Ok((array, json))
    })
}

/// Samples of a numpy array of u8, u16, u32 or float32, in C order (x fastest), with the
/// axis sizes x first and the channels (last axis when `vector`).
fn samples_of(array: &Bound<'_, PyAny>, vector: bool) -> PyResult<(Vec<usize>, usize, Samples)> {
    fn read<T: numpy::Element + Copy>(a: &PyReadonlyArrayDyn<'_, T>) -> (Vec<usize>, Vec<T>) {
        (a.shape().to_vec(), a.as_array().iter().copied().collect())
    }
    let (shape, samples) = if let Ok(a) = array.extract::<PyReadonlyArrayDyn<'_, u8>>() {
        let (s, v) = read(&a);
        (s, Samples::U8(v))
    } else if let Ok(a) = array.extract::<PyReadonlyArrayDyn<'_, u16>>() {
        let (s, v) = read(&a);
        (s, Samples::U16(v))
    } else if let Ok(a) = array.extract::<PyReadonlyArrayDyn<'_, u32>>() {
        let (s, v) = read(&a);
        (s, Samples::U32(v))
    } else if let Ok(a) = array.extract::<PyReadonlyArrayDyn<'_, f32>>() {
        let (s, v) = read(&a);
        if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(value(format!(
                "mask value {x} at flat index {i} is not finite; expected finite values"
            )));
        }
        (s, Samples::F32(v))
    } else {
        return Err(PyTypeError::new_err(
            "mask: expected a numpy array of uint8, uint16, uint32 (ranks) or float32",
        ));
    };
    let (channels, axes) = match (vector, shape.split_last()) {
        (true, Some((&c, rest))) if !rest.is_empty() => (c, rest.to_vec()),
        (true, _) => return Err(value("vector=True needs an array of axes (…, y, x, c)")),
        (false, _) => (1, shape),
    };
    let dims: Vec<usize> = axes.iter().rev().copied().collect();
    stbn_core::Shape::new(&dims).map_err(|e| value(format!("mask of shape {axes:?}: {e}")))?;
    Ok((dims, channels, samples))
}

/// Writes `array` into the folder `out` in `format` (files named `name…`) with a manifest;
/// `extra` (JSON of manifest fields) adds provenance. Returns the files written.
#[pyfunction]
#[pyo3(signature = (out, array, format, name, vector, extra))]
pub fn save(
    py: Python<'_>,
    out: PathBuf,
    array: &Bound<'_, PyAny>,
    format: &str,
    name: &str,
    vector: bool,
    extra: Option<&str>,
) -> PyResult<Vec<String>> {
    guarded(|| {
        let format: Format = format.parse().map_err(value)?;
        let (dims, channels, samples) = samples_of(array, vector)?;
        let mask = LoadedMask {
            dims: dims.clone(),
            channels,
            samples,
        };
        let content = if vector {
            Content::Vectors(channels)
        } else {
            stbn_io::content_of(&mask)
        };
        // Refused before anything is written (write_loaded checks the sample type, and the
        // folder made for it is removed again if it refuses).
        format
            .supports(content)
            .map_err(|e| value(format!("format {format}: {e}")))?;
        let kind = match content {
            Content::Ranks => "scalar",
            Content::Values => "values",
            Content::Vectors(_) => "vectors",
        };
        let fresh = Manifest {
            algorithm: "saved from Python".into(),
            ..Manifest::new(kind, &dims, content, format, Vec::new())
        };
        let mut manifest = match extra {
            None => fresh,
            Some(json) => merge(fresh, json)?,
        };
        let fresh_dir = !out.exists();
        std::fs::create_dir_all(&out).map_err(|source| {
            io(stbn_io::IoError::Io {
                path: out.clone(),
                source,
            })
        })?;
        let files = match py.detach(|| stbn_io::write_loaded(&out, name, &mask, format)) {
            Ok(f) => f,
            Err(e) => {
                if fresh_dir {
                    let _ = std::fs::remove_dir_all(&out);
                }
                return Err(io(e));
            }
        };
        manifest.files = files.clone();
        manifest.write(&out.join(MANIFEST_NAME)).map_err(io)?;
        Ok(files)
    })
}

/// `base` with the fields of the JSON object `json` laid over it (the files, format, shape,
/// channels and value rule stay those of what is written).
fn merge(base: Manifest, json: &str) -> PyResult<Manifest> {
    let bad = |e: serde_json::Error| value(format!("manifest: {e}"));
    let mut v = serde_json::to_value(&base).map_err(bad)?;
    let extra: serde_json::Value = serde_json::from_str(json).map_err(bad)?;
    let serde_json::Value::Object(extra) = extra else {
        return Err(value("manifest: expected a dict of manifest fields"));
    };
    let obj = v.as_object_mut().expect("a manifest is an object");
    for (k, x) in extra {
        if !matches!(
            k.as_str(),
            "files" | "format" | "shape" | "channels" | "values"
        ) {
            obj.insert(k, x);
        }
    }
    let m: Manifest = serde_json::from_value(v).map_err(bad)?;
    Ok(Manifest {
        files: base.files,
        format: base.format,
        shape: base.shape,
        channels: base.channels,
        values: base.values,
        ..m
    })
}
