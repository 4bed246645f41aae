//! The formats a scalar mask is stored in, and how their samples relate to ranks and values.

use std::str::FromStr;

use stbn_core::Ranks;

use crate::Samples;

/// How a mask is stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// One 8-bit gray PNG per XY slice.
    Png8,
    /// One 16-bit gray PNG per XY slice.
    Png16,
    /// One 8-bit gray PNG, slices stacked top to bottom.
    Strip8,
    /// One 16-bit gray PNG, slices stacked top to bottom.
    Strip16,
    /// `.npy` of u32 ranks.
    NpyRanks,
    /// `.npy` of f32 values (rank + 0.5)/N.
    NpyF32,
    /// `.npy` of 8-bit values.
    NpyU8,
    /// `.npy` of 16-bit values.
    NpyU16,
    /// One float OpenEXR per XY slice (vector masks).
    Exr,
    /// One DDS 3D texture, R8_UNORM.
    Dds8,
    /// One DDS 3D texture, R16_UNORM.
    Dds16,
    /// One DDS 3D texture, R32_FLOAT values (rank + 0.5)/N.
    DdsF32,
    /// One KTX2 3D texture, R8_UNORM.
    Ktx2U8,
    /// One KTX2 3D texture, R16_UNORM.
    Ktx2U16,
    /// One KTX2 3D texture, R32_SFLOAT values (rank + 0.5)/N.
    Ktx2F32,
}

/// Every format name, for help and error messages.
pub const FORMAT_NAMES: &str = "png8, png16, strip, strip16, npy, npy-f32, npy-u8, npy-u16, exr, dds, dds16, dds-f32, ktx2, ktx2-16, ktx2-f32";

impl FromStr for Format {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Ok(match s {
            "png8" | "png" => Format::Png8,
            "png16" => Format::Png16,
            "strip" | "strip8" => Format::Strip8,
            "strip16" => Format::Strip16,
            "npy" | "npy-u32" => Format::NpyRanks,
            "npy-f32" => Format::NpyF32,
            "npy-u8" => Format::NpyU8,
            "npy-u16" => Format::NpyU16,
            "exr" => Format::Exr,
            "dds" | "dds8" => Format::Dds8,
            "dds16" => Format::Dds16,
            "dds-f32" => Format::DdsF32,
            "ktx2" | "ktx2-8" => Format::Ktx2U8,
            "ktx2-16" => Format::Ktx2U16,
            "ktx2-f32" => Format::Ktx2F32,
            other => {
                return Err(format!(
                    "unknown format '{other}'; expected one of {FORMAT_NAMES}"
                ));
            }
        })
    }
}

impl Format {
    /// The canonical name.
    pub fn name(self) -> &'static str {
        match self {
            Format::Png8 => "png8",
            Format::Png16 => "png16",
            Format::Strip8 => "strip",
            Format::Strip16 => "strip16",
            Format::NpyRanks => "npy",
            Format::NpyF32 => "npy-f32",
            Format::NpyU8 => "npy-u8",
            Format::NpyU16 => "npy-u16",
            Format::Exr => "exr",
            Format::Dds8 => "dds",
            Format::Dds16 => "dds16",
            Format::DdsF32 => "dds-f32",
            Format::Ktx2U8 => "ktx2",
            Format::Ktx2U16 => "ktx2-16",
            Format::Ktx2F32 => "ktx2-f32",
        }
    }

    /// How stored values relate to ranks (for the manifest).
    pub fn value_rule(self) -> &'static str {
        match self {
            Format::Png8 | Format::Strip8 | Format::NpyU8 | Format::Dds8 | Format::Ktx2U8 => {
                "floor(rank*256/levels)"
            }
            Format::Png16 | Format::Strip16 | Format::NpyU16 | Format::Dds16 | Format::Ktx2U16 => {
                "floor(rank*65536/levels)"
            }
            Format::NpyRanks => "rank",
            Format::NpyF32 | Format::Exr | Format::DdsF32 | Format::Ktx2F32 => "(rank+0.5)/levels",
        }
    }

    /// The sample type the format stores: `u8`, `u16`, `u32` or `f32`.
    pub fn sample_type(self) -> &'static str {
        match self {
            Format::Png8 | Format::Strip8 | Format::NpyU8 | Format::Dds8 | Format::Ktx2U8 => "u8",
            Format::Png16 | Format::Strip16 | Format::NpyU16 | Format::Dds16 | Format::Ktx2U16 => {
                "u16"
            }
            Format::NpyRanks => "u32",
            Format::NpyF32 | Format::Exr | Format::DdsF32 | Format::Ktx2F32 => "f32",
        }
    }

    /// Every scalar format storing samples of `sample_type`.
    pub fn storing(sample_type: &str) -> Vec<Format> {
        [
            Format::Png8,
            Format::Png16,
            Format::Strip8,
            Format::Strip16,
            Format::NpyRanks,
            Format::NpyF32,
            Format::NpyU8,
            Format::NpyU16,
            Format::Dds8,
            Format::Dds16,
            Format::DdsF32,
            Format::Ktx2U8,
            Format::Ktx2U16,
            Format::Ktx2F32,
        ]
        .into_iter()
        .filter(|f| f.sample_type() == sample_type)
        .collect()
    }

    pub(crate) fn samples(self, ranks: &Ranks) -> Samples {
        match self {
            Format::Png8 | Format::Strip8 | Format::NpyU8 | Format::Dds8 | Format::Ktx2U8 => {
                Samples::U8(ranks.to_u8())
            }
            Format::Png16 | Format::Strip16 | Format::NpyU16 | Format::Dds16 | Format::Ktx2U16 => {
                Samples::U16(ranks.to_u16())
            }
            Format::NpyRanks => Samples::U32(ranks.as_slice().to_vec()),
            Format::NpyF32 | Format::Exr | Format::DdsF32 | Format::Ktx2F32 => {
                Samples::F32(ranks.to_f32())
            }
        }
    }
}

/// How [`write_values`](crate::write_values) stores values, for the manifest.
pub fn values_rule(format: Format) -> &'static str {
    match format {
        Format::Png8 | Format::Strip8 | Format::NpyU8 | Format::Dds8 | Format::Ktx2U8 => {
            "floor(value*256)"
        }
        Format::Png16 | Format::Strip16 | Format::NpyU16 | Format::Dds16 | Format::Ktx2U16 => {
            "floor(value*65536)"
        }
        Format::NpyF32 | Format::NpyRanks | Format::Exr | Format::DdsF32 | Format::Ktx2F32 => {
            "value"
        }
    }
}
