//! A vector-valued mask: `channels` values per cell, in the sample space's units
//! (e.g. [−1, 1] per component).

use crate::{CoreError, ScalarMask, Shape};

/// Values per cell, channel fastest, then x, y, … .
#[derive(Debug, Clone, PartialEq)]
pub struct VectorMask {
    dims: Vec<usize>,
    channels: usize,
    values: Vec<f32>,
}

impl VectorMask {
    /// Wraps values; their count must be cells × channels (1 to 4 channels).
    pub fn new(dims: &[usize], channels: usize, values: Vec<f32>) -> Result<Self, CoreError> {
        Shape::new(dims)?;
        if !(1..=4).contains(&channels) {
            return Err(CoreError::InvalidParameter(format!(
                "{channels} channels; expected 1 to 4"
            )));
        }
        let cells: usize = dims.iter().product::<usize>() * channels;
        if values.len() != cells {
            return Err(CoreError::ValueCount {
                values: values.len(),
                cells,
            });
        }
        Ok(Self {
            dims: dims.to_vec(),
            channels,
            values,
        })
    }

    /// Axis sizes, x first.
    pub fn dims(&self) -> &[usize] {
        &self.dims
    }

    /// Values per cell.
    pub fn channels(&self) -> usize {
        self.channels
    }

    /// All values, channel fastest.
    pub fn values(&self) -> &[f32] {
        &self.values
    }

    /// The vector of cell `i` (flat index, x fastest).
    pub fn cell(&self, i: usize) -> &[f32] {
        &self.values[i * self.channels..(i + 1) * self.channels]
    }

    /// Channel `c` mapped from [−1, 1] to [0, 1), for the scalar measures.
    pub fn channel(&self, c: usize) -> ScalarMask {
        let below_one = 1.0 - f32::EPSILON / 2.0;
        let v = self
            .values
            .iter()
            .skip(c)
            .step_by(self.channels)
            .map(|&v| ((v + 1.0) * 0.5).clamp(0.0, below_one))
            .collect();
        ScalarMask::new(&self.dims, v).expect("same shape")
    }
}
