//! Stored mask data in its native sample type, and the encodings between samples and
//! ranks, values and vector components.

use stbn_core::{Ranks, ScalarMask, VectorMask};

use crate::SampleType;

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

    /// The sample type.
    pub fn sample_type(&self) -> SampleType {
        match self {
            Samples::U8(_) => SampleType::U8,
            Samples::U16(_) => SampleType::U16,
            Samples::U32(_) => SampleType::U32,
            Samples::F32(_) => SampleType::F32,
        }
    }

    /// Short type name (`u8`, `u16`, `u32`, `f32`).
    pub fn type_name(&self) -> &'static str {
        self.sample_type().name()
    }

    /// An error naming the first NaN or infinite float and its index.
    pub(crate) fn check_finite(&self, path: &std::path::Path) -> Result<(), crate::IoError> {
        if let Samples::F32(v) = self
            && let Some(i) = v.iter().position(|x| !x.is_finite())
        {
            return Err(crate::IoError::format(
                path,
                format!(
                    "value {} at index {i} is not finite; expected finite values",
                    v[i]
                ),
            ));
        }
        Ok(())
    }

    /// Every `step`-th sample from `start` (one channel of interleaved samples).
    pub(crate) fn strided(&self, start: usize, step: usize) -> Samples {
        fn pick<T: Copy>(v: &[T], start: usize, step: usize) -> Vec<T> {
            v.iter().skip(start).step_by(step).copied().collect()
        }
        match self {
            Samples::U8(v) => Samples::U8(pick(v, start, step)),
            Samples::U16(v) => Samples::U16(pick(v, start, step)),
            Samples::U32(v) => Samples::U32(pick(v, start, step)),
            Samples::F32(v) => Samples::F32(pick(v, start, step)),
        }
    }

    /// Little-endian bytes of the samples.
    pub(crate) fn to_le_bytes(&self) -> Vec<u8> {
        match self {
            Samples::U8(v) => v.clone(),
            Samples::U16(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Samples::U32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Samples::F32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
        }
    }

    /// Samples of `sample` type from little-endian `bytes` (whole samples only).
    pub(crate) fn from_le_bytes(sample: SampleType, bytes: &[u8]) -> Samples {
        match sample {
            SampleType::U8 => Samples::U8(bytes.to_vec()),
            SampleType::U16 => Samples::U16(
                bytes
                    .chunks_exact(2)
                    .map(|c| u16::from_le_bytes([c[0], c[1]]))
                    .collect(),
            ),
            SampleType::U32 => Samples::U32(
                bytes
                    .chunks_exact(4)
                    .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                    .collect(),
            ),
            SampleType::F32 => Samples::F32(
                bytes
                    .chunks_exact(4)
                    .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                    .collect(),
            ),
        }
    }

    /// Ranks stored as `sample`: ⌊r·2^bits/N⌋, the rank itself, or (r + 0.5)/N.
    pub fn from_ranks(ranks: &Ranks, sample: SampleType) -> Samples {
        match sample {
            SampleType::U8 => Samples::U8(ranks.to_u8()),
            SampleType::U16 => Samples::U16(ranks.to_u16()),
            SampleType::U32 => Samples::U32(ranks.as_slice().to_vec()),
            SampleType::F32 => Samples::F32(ranks.to_f32()),
        }
    }

    /// Values in [0, 1) stored as `sample`: ⌊v·2^bits⌋ or the value (u32 keeps ⌊v·2^32⌋).
    pub fn from_values(values: &[f32], sample: SampleType) -> Samples {
        let quantize = |levels: f64| {
            values
                .iter()
                .map(move |&v| (v as f64 * levels).floor().clamp(0.0, levels - 1.0))
        };
        match sample {
            SampleType::U8 => Samples::U8(quantize(256.0).map(|v| v as u8).collect()),
            SampleType::U16 => Samples::U16(quantize(65536.0).map(|v| v as u16).collect()),
            SampleType::U32 => Samples::U32(quantize(4294967296.0).map(|v| v as u32).collect()),
            SampleType::F32 => Samples::F32(values.to_vec()),
        }
    }

    /// Vector components in [−1, 1] stored as `sample`: NVIDIA's ⌊(v·0.5 + 0.5)·2^bits⌋, or
    /// the component.
    pub fn from_components(values: &[f32], sample: SampleType) -> Samples {
        let half: Vec<f32> = values.iter().map(|&v| v * 0.5 + 0.5).collect();
        match sample {
            SampleType::F32 => Samples::F32(values.to_vec()),
            s => Samples::from_values(&half, s),
        }
    }

    /// Vector components back in [−1, 1]: the centre of each integer bin, floats as stored.
    pub fn to_components(&self) -> Vec<f32> {
        let centre = |u: f64, levels: f64| ((u + 0.5) / levels * 2.0 - 1.0) as f32;
        match self {
            Samples::U8(v) => v.iter().map(|&u| centre(u as f64, 256.0)).collect(),
            Samples::U16(v) => v.iter().map(|&u| centre(u as f64, 65536.0)).collect(),
            Samples::U32(v) => v.iter().map(|&u| centre(u as f64, 4294967296.0)).collect(),
            Samples::F32(v) => v.clone(),
        }
    }
}

/// A mask read from disk.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedMask {
    /// Axis sizes, x first.
    pub dims: Vec<usize>,
    /// Samples per cell (1 for scalar masks; vector components interleaved per cell).
    pub channels: usize,
    /// The samples, channels fastest, then x.
    pub samples: Samples,
}

impl LoadedMask {
    /// A one-channel mask.
    pub fn scalar(dims: Vec<usize>, samples: Samples) -> LoadedMask {
        LoadedMask {
            dims,
            channels: 1,
            samples,
        }
    }

    /// Values in [0, 1) of channel 0: u8 as (v + 0.5)/256, u16 as (v + 0.5)/65536, ranks as
    /// (r + 0.5)/(max rank + 1), floats as they are.
    pub fn to_scalar(&self) -> ScalarMask {
        let samples = if self.channels > 1 {
            self.samples.strided(0, self.channels)
        } else {
            self.samples.clone()
        };
        match samples {
            Samples::U8(v) => ScalarMask::from_u8(&self.dims, &v),
            Samples::U16(v) => ScalarMask::from_u16(&self.dims, &v),
            Samples::U32(v) => {
                let levels = v.iter().copied().max().map_or(1.0, |m| m as f64 + 1.0);
                let vals = v
                    .iter()
                    .map(|&r| ((r as f64 + 0.5) / levels) as f32)
                    .collect();
                ScalarMask::new(&self.dims, vals).expect("dims checked on load")
            }
            Samples::F32(v) => ScalarMask::new(&self.dims, v).expect("dims checked on load"),
        }
    }

    /// The vector mask these samples encode (components decoded by
    /// [`Samples::to_components`]).
    pub fn to_vectors(&self) -> Result<VectorMask, stbn_core::CoreError> {
        VectorMask::new(&self.dims, self.channels, self.samples.to_components())
    }

    /// Channel `k` as a scalar mask: integer samples as stored (NVIDIA's encoding is already
    /// a value in [0, 1)), float components mapped from [−1, 1] to [0, 1).
    pub(crate) fn channel(&self, k: usize) -> LoadedMask {
        let part = self.samples.strided(k, self.channels);
        let samples = match part {
            Samples::F32(v) => Samples::F32(
                v.into_iter()
                    .map(|x| ((x + 1.0) * 0.5).clamp(0.0, 1.0 - f32::EPSILON / 2.0))
                    .collect(),
            ),
            other => other,
        };
        LoadedMask::scalar(self.dims.clone(), samples)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn component_encodings_invert_on_bin_centres() {
        for s in [SampleType::U8, SampleType::U16] {
            let stored = match s {
                SampleType::U8 => Samples::U8((0..=255).collect()),
                _ => Samples::U16((0..=65535).collect()),
            };
            let again = Samples::from_components(&stored.to_components(), s);
            assert_eq!(again, stored);
        }
        let v = [-1.0f32, -0.25, 0.0, 0.999];
        let f = Samples::from_components(&v, SampleType::F32);
        assert_eq!(f.to_components(), v);
        let bytes = Samples::U16(vec![1, 65535, 258]).to_le_bytes();
        assert_eq!(
            Samples::from_le_bytes(SampleType::U16, &bytes),
            Samples::U16(vec![1, 65535, 258])
        );
    }
}
