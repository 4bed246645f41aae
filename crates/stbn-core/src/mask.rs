//! A scalar mask as values in [0, 1): what analyses and renderers read.

use crate::{CoreError, Ranks, Shape};

/// Values per cell, x fastest, with the axis sizes.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarMask {
    dims: Vec<usize>,
    values: Vec<f32>,
}

impl ScalarMask {
    /// Wraps values; their count must equal the product of `dims`.
    pub fn new(dims: &[usize], values: Vec<f32>) -> Result<Self, CoreError> {
        Shape::new(dims)?;
        let cells: usize = dims.iter().product();
        if values.len() != cells {
            return Err(CoreError::ValueCount {
                values: values.len(),
                cells,
            });
        }
        Ok(Self {
            dims: dims.to_vec(),
            values,
        })
    }

    /// 8-bit values read as `(v + 0.5) / 256`, the convention of the published figures.
    ///
    /// # Panics
    /// If `values.len()` is not the product of `dims`.
    pub fn from_u8(dims: &[usize], values: &[u8]) -> Self {
        assert_eq!(values.len(), dims.iter().product::<usize>());
        Self {
            dims: dims.to_vec(),
            values: values.iter().map(|&v| (v as f32 + 0.5) / 256.0).collect(),
        }
    }

    /// 16-bit values read as `(v + 0.5) / 65536`.
    ///
    /// # Panics
    /// If `values.len()` is not the product of `dims`.
    pub fn from_u16(dims: &[usize], values: &[u16]) -> Self {
        assert_eq!(values.len(), dims.iter().product::<usize>());
        Self {
            dims: dims.to_vec(),
            values: values.iter().map(|&v| (v as f32 + 0.5) / 65536.0).collect(),
        }
    }

    /// Full-precision values `(rank + 0.5) / levels`.
    pub fn from_ranks(ranks: &Ranks) -> Self {
        Self {
            dims: ranks.shape().dims().to_vec(),
            values: ranks.to_f32(),
        }
    }

    /// 8-bit storage ⌊v·256⌋ (clamped), the inverse of [`Self::from_u8`] up to its bin.
    pub fn to_u8(&self) -> Vec<u8> {
        self.values
            .iter()
            .map(|&v| (v * 256.0).floor().clamp(0.0, 255.0) as u8)
            .collect()
    }

    /// The mask as its 8-bit storage reads back: what engines and published figures see.
    pub fn quantized_u8(&self) -> Self {
        Self::from_u8(&self.dims, &self.to_u8())
    }

    /// Axis sizes, x first.
    pub fn dims(&self) -> &[usize] {
        &self.dims
    }

    /// Values, x fastest.
    pub fn values(&self) -> &[f32] {
        &self.values
    }

    /// Width × height of one XY slice.
    pub fn slice_cells(&self) -> usize {
        self.dims.iter().take(2).product()
    }

    /// Number of XY slices (product of the axes after y; 1 for 2-D masks).
    pub fn slices(&self) -> usize {
        self.dims.iter().skip(2).product()
    }
}
