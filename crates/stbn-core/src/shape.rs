//! Mask shapes: axis sizes and per-axis toroidal flags.

use crate::{CoreError, MAX_AXES};

/// Names of the axes in order: x is the fastest-varying (contiguous) axis.
pub const AXIS_NAMES: [char; MAX_AXES] = ['x', 'y', 'z', 'w', 'v', 'u', 't', 's'];

/// Largest cell count any generator accepts (cell indices and tie keys are `u32`).
pub const MAX_CELLS: u64 = 1 << 31;

/// The name of axis `a` (x, y, z, w, …).
pub fn axis_name(a: usize) -> char {
    AXIS_NAMES.get(a).copied().unwrap_or('?')
}

/// The axis index of a name such as `z`.
pub fn axis_index(name: char) -> Option<usize> {
    AXIS_NAMES
        .iter()
        .position(|&c| c == name.to_ascii_lowercase())
}

/// A validated shape: 1 to 8 axes, each of size ≥ 1, x first (contiguous in memory).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Shape {
    dims: Vec<usize>,
    toroidal: Vec<bool>,
}

impl Shape {
    /// A shape with every axis toroidal.
    pub fn new(dims: &[usize]) -> Result<Self, CoreError> {
        if dims.is_empty() || dims.len() > MAX_AXES {
            return Err(CoreError::AxisCount(dims.len()));
        }
        if let Some(a) = dims.iter().position(|&d| d == 0) {
            return Err(CoreError::ZeroAxis { axis: axis_name(a) });
        }
        let cells = dims
            .iter()
            .fold(1u128, |acc, &d| acc.saturating_mul(d as u128));
        if cells > MAX_CELLS as u128 {
            return Err(CoreError::TooManyCells {
                cells,
                max: MAX_CELLS,
            });
        }
        Ok(Self {
            dims: dims.to_vec(),
            toroidal: vec![true; dims.len()],
        })
    }

    /// The same shape with axis `axis` made non-toroidal (distances do not wrap).
    pub fn with_non_toroidal(mut self, axis: usize) -> Result<Self, CoreError> {
        if axis >= self.dims.len() {
            return Err(CoreError::AxisCount(axis + 1));
        }
        self.toroidal[axis] = false;
        Ok(self)
    }

    /// Axis sizes, x first.
    pub fn dims(&self) -> &[usize] {
        &self.dims
    }

    /// Per-axis toroidal flags.
    pub fn toroidal(&self) -> &[bool] {
        &self.toroidal
    }

    /// Number of axes.
    pub fn ndim(&self) -> usize {
        self.dims.len()
    }

    /// Total number of cells.
    pub fn cells(&self) -> usize {
        self.dims.iter().product()
    }

    /// Cells of one XY slice (x × y, or x alone for a 1-D shape).
    pub fn slice_cells(&self) -> usize {
        self.dims.iter().take(2).product()
    }

    /// Linear-index stride of each axis.
    pub fn strides(&self) -> Vec<usize> {
        let mut s = Vec::with_capacity(self.dims.len());
        let mut acc = 1;
        for &d in &self.dims {
            s.push(acc);
            acc *= d;
        }
        s
    }

    /// Coordinates of linear index `i`.
    pub fn coords(&self, mut i: usize, out: &mut [usize]) {
        for (a, &d) in self.dims.iter().enumerate() {
            out[a] = i % d;
            i /= d;
        }
    }

    /// Sizes written as `128x128x64`.
    pub fn size_string(&self) -> String {
        self.dims
            .iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join("x")
    }
}

impl std::str::FromStr for Shape {
    type Err = String;
    /// `128x128x64`: every axis toroidal.
    fn from_str(text: &str) -> Result<Self, String> {
        Shape::new(&parse_size(text)?).map_err(|e| format!("size '{text}': {e}"))
    }
}

/// Parses `128x128x64` into axis sizes (x first), naming the bad part on error.
pub fn parse_size(text: &str) -> Result<Vec<usize>, String> {
    let parts: Vec<&str> = text.split(['x', 'X', '×']).collect();
    if parts.is_empty() || parts.len() > MAX_AXES {
        return Err(format!(
            "size '{text}' has {} axes; expected 1 to {MAX_AXES}, like 128x128x64",
            parts.len()
        ));
    }
    parts
        .iter()
        .map(|p| {
            p.trim().parse::<usize>().map_err(|_| {
                format!(
                    "size '{text}': '{p}' is not a whole number; expected sizes like 128x128x64"
                )
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_shapes() {
        assert_eq!(Shape::new(&[]), Err(CoreError::AxisCount(0)));
        assert_eq!(Shape::new(&[1; 9]), Err(CoreError::AxisCount(9)));
        assert_eq!(Shape::new(&[4, 0]), Err(CoreError::ZeroAxis { axis: 'y' }));
        assert!(matches!(
            Shape::new(&[1 << 20, 1 << 20]),
            Err(CoreError::TooManyCells { .. })
        ));
    }

    #[test]
    fn coords_and_strides_agree() {
        let s = Shape::new(&[3, 5, 7]).unwrap();
        assert_eq!(s.strides(), vec![1, 3, 15]);
        let mut c = [0; 3];
        s.coords(2 + 2 * 3 + 4 * 15, &mut c);
        assert_eq!(c, [2, 2, 4]);
        assert_eq!(s.size_string(), "3x5x7");
    }

    #[test]
    fn parses_sizes() {
        assert_eq!(parse_size("128x128x64"), Ok(vec![128, 128, 64]));
        assert!(parse_size("12ax3").unwrap_err().contains("'12a'"));
        assert!(parse_size("").is_err());
    }
}
