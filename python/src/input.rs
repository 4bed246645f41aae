//! A numpy array as a mask the analyses read: axes (…, z, y, x), values read as the command
//! line reads a file's samples (u8 as (v + 0.5)/256, u16 as (v + 0.5)/65536, u32 ranks as
//! (r + 0.5)/(max + 1), floats as they are, each checked to lie in [0, 1]). A C-contiguous
//! float32 array is borrowed, not copied.

use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use stbn_analysis::{MaskView, ScalarMask};
use stbn_io::{LoadedMask, Samples};

use crate::errors::value;

/// A mask read from a numpy array: borrowed float32 values, or values converted from another
/// dtype. `sample` names the dtype as the command line's report does.
pub enum Input<'py> {
    Borrowed(PyReadonlyArrayDyn<'py, f32>),
    Owned { dims: Vec<usize>, values: Vec<f32> },
}

impl<'py> Input<'py> {
    /// Reads `array` (u8, u16, u32, float32 or float64 in native byte order; the Python layer
    /// converts other dtypes).
    pub fn new(array: &Bound<'py, PyAny>) -> PyResult<Self> {
        if let Ok(a) = array.extract::<PyReadonlyArrayDyn<'py, f32>>() {
            check_shape(a.shape())?;
            let view = a.as_array();
            check_unit(view.iter().copied(), a.shape())?;
            if view.is_standard_layout() {
                return Ok(Input::Borrowed(a));
            }
            return Ok(Input::Owned {
                dims: dims_of(a.shape()),
                values: view.iter().copied().collect(),
            });
        }
        if let Ok(a) = array.extract::<PyReadonlyArrayDyn<'py, f64>>() {
            check_shape(a.shape())?;
            let view = a.as_array();
            check_unit(view.iter().copied(), a.shape())?;
            return Ok(Input::Owned {
                dims: dims_of(a.shape()),
                values: view.iter().map(|&v| v as f32).collect(),
            });
        }
        let (dims, samples) = if let Ok(a) = array.extract::<PyReadonlyArrayDyn<'py, u8>>() {
            check_shape(a.shape())?;
            (
                dims_of(a.shape()),
                Samples::U8(a.as_array().iter().copied().collect()),
            )
        } else if let Ok(a) = array.extract::<PyReadonlyArrayDyn<'py, u16>>() {
            check_shape(a.shape())?;
            (
                dims_of(a.shape()),
                Samples::U16(a.as_array().iter().copied().collect()),
            )
        } else if let Ok(a) = array.extract::<PyReadonlyArrayDyn<'py, u32>>() {
            check_shape(a.shape())?;
            (
                dims_of(a.shape()),
                Samples::U32(a.as_array().iter().copied().collect()),
            )
        } else {
            return Err(PyTypeError::new_err(format!(
                "mask of type {}: expected a numpy array of numbers",
                array.get_type().name()?
            )));
        };
        let values = LoadedMask::scalar(dims.clone(), samples)
            .to_scalar()
            .values()
            .to_vec();
        Ok(Input::Owned { dims, values })
    }

    /// The values as a mask of their own (converted values are moved, not copied).
    pub fn into_mask(self) -> Result<ScalarMask, stbn_core::CoreError> {
        match self {
            Input::Borrowed(a) => {
                let dims = dims_of(a.shape());
                ScalarMask::new(&dims, a.as_array().iter().copied().collect())
            }
            Input::Owned { dims, values } => ScalarMask::new(&dims, values),
        }
    }

    /// The mask as the analyses see it.
    pub fn view(&self) -> MaskView<'_> {
        match self {
            Input::Borrowed(a) => {
                MaskView::try_from(a.as_array()).expect("shape checked when read")
            }
            Input::Owned { dims, values } => {
                MaskView::new(dims, values).expect("shape checked when read")
            }
        }
    }
}

/// Axis sizes x first.
fn dims_of(shape: &[usize]) -> Vec<usize> {
    shape.iter().rev().copied().collect()
}

/// 1 to 8 axes, none empty.
fn check_shape(shape: &[usize]) -> PyResult<()> {
    stbn_core::Shape::new(&dims_of(shape))
        .map(|_| ())
        .map_err(|e| value(format!("mask of shape {shape:?}: {e}")))
}

/// Float values finite and within [0, 1]; names the first that is not by its numpy index.
fn check_unit<T: Into<f64> + Copy>(
    values: impl Iterator<Item = T>,
    shape: &[usize],
) -> PyResult<()> {
    for (i, v) in values.enumerate() {
        let v: f64 = v.into();
        if !(0.0..=1.0).contains(&v) {
            let what = if v.is_finite() {
                "outside [0, 1]"
            } else {
                "not finite"
            };
            return Err(value(format!(
                "mask value {v} at index {:?} is {what}; expected values in [0, 1] (or integers: u8, u16, u32 ranks)",
                unravel(i, shape)
            )));
        }
    }
    Ok(())
}

/// The numpy (C-order) index of flat position `i`.
fn unravel(mut i: usize, shape: &[usize]) -> Vec<usize> {
    let mut idx = vec![0; shape.len()];
    for (k, &n) in shape.iter().enumerate().rev() {
        idx[k] = i % n;
        i /= n;
    }
    idx
}
