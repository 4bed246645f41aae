//! Stored mask data in its native sample type.

use stbn_core::ScalarMask;

/// Samples as stored in a file.
#[derive(Debug, Clone, PartialEq)]
pub enum Samples {
    /// 8-bit values.
    U8(Vec<u8>),
    /// 16-bit values.
    U16(Vec<u16>),
    /// Ranks.
    U32(Vec<u32>),
    /// Floating-point values in [0, 1).
    F32(Vec<f32>),
}

impl Samples {
    /// Number of samples.
    pub fn len(&self) -> usize {
        match self {
            Samples::U8(v) => v.len(),
            Samples::U16(v) => v.len(),
            Samples::U32(v) => v.len(),
            Samples::F32(v) => v.len(),
        }
    }

    /// True if there are no samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Short type name (`u8`, `u16`, `u32`, `f32`).
    pub fn type_name(&self) -> &'static str {
        match self {
            Samples::U8(_) => "u8",
            Samples::U16(_) => "u16",
            Samples::U32(_) => "u32",
            Samples::F32(_) => "f32",
        }
    }
}

/// A mask read from disk.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedMask {
    /// Axis sizes, x first.
    pub dims: Vec<usize>,
    /// The samples, x fastest.
    pub samples: Samples,
}

impl LoadedMask {
    /// Values in [0, 1): u8 as (v + 0.5)/256, u16 as (v + 0.5)/65536, ranks as
    /// (r + 0.5)/(max rank + 1), floats as they are.
    pub fn to_scalar(&self) -> ScalarMask {
        match &self.samples {
            Samples::U8(v) => ScalarMask::from_u8(&self.dims, v),
            Samples::U16(v) => ScalarMask::from_u16(&self.dims, v),
            Samples::U32(v) => {
                let levels = v.iter().copied().max().map_or(1.0, |m| m as f64 + 1.0);
                let vals = v
                    .iter()
                    .map(|&r| ((r as f64 + 0.5) / levels) as f32)
                    .collect();
                ScalarMask::new(&self.dims, vals).expect("dims checked on load")
            }
            Samples::F32(v) => {
                ScalarMask::new(&self.dims, v.clone()).expect("dims checked on load")
            }
        }
    }
}
