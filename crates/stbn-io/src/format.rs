//! One format model: a container (how files are laid out) × a sample type (what each texel
//! stores), which masks it can hold, and how its samples relate to ranks and values.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// How a mask's files are laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Container {
    /// One PNG per XY slice (gray for scalars, RGBA for vectors).
    Png,
    /// One gray PNG, slices stacked top to bottom.
    Strip,
    /// One `.npy` array of shape (…, z, y, x[, c]).
    Npy,
    /// One float OpenEXR per XY slice (channels R, G, B, A).
    Exr,
    /// One DDS 3D texture (axes after y stacked in depth).
    Dds,
    /// One DDS 2D texture array (axes after y stacked in layers).
    DdsArray,
    /// One KTX2 3D texture.
    Ktx2,
    /// One KTX2 2D texture array.
    Ktx2Array,
    /// Raw little-endian texels in one `.bin`, described by a JSON sidecar.
    Bin,
}

/// The type of one stored sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SampleType {
    /// 8-bit unsigned (UNORM in textures).
    U8,
    /// 16-bit unsigned (UNORM in textures).
    U16,
    /// 32-bit unsigned ranks.
    U32,
    /// 32-bit float.
    F32,
}

impl SampleType {
    /// `u8`, `u16`, `u32` or `f32`.
    pub fn name(self) -> &'static str {
        match self {
            SampleType::U8 => "u8",
            SampleType::U16 => "u16",
            SampleType::U32 => "u32",
            SampleType::F32 => "f32",
        }
    }

    /// Bytes per sample.
    pub fn size(self) -> usize {
        match self {
            SampleType::U8 => 1,
            SampleType::U16 => 2,
            SampleType::U32 | SampleType::F32 => 4,
        }
    }
}

/// What a mask holds, for [`Format::supports`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Content {
    /// Ranks 0…N−1 of a scalar mask.
    Ranks,
    /// Scalar values in [0, 1) without ranks (baselines, converted files).
    Values,
    /// Vectors of this many components in [−1, 1].
    Vectors(usize),
}

/// How a mask is stored: a container and a sample type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Format {
    /// File layout.
    pub container: Container,
    /// Sample type.
    pub sample: SampleType,
}

use Container as C;
use SampleType as S;

/// Every format by canonical name. `FromStr` also takes `<container>-<u8|u16|u32|f32>`.
const TABLE: &[(&str, Container, SampleType)] = &[
    ("png8", C::Png, S::U8),
    ("png16", C::Png, S::U16),
    ("strip", C::Strip, S::U8),
    ("strip16", C::Strip, S::U16),
    ("npy", C::Npy, S::U32),
    ("npy-f32", C::Npy, S::F32),
    ("npy-u8", C::Npy, S::U8),
    ("npy-u16", C::Npy, S::U16),
    ("exr", C::Exr, S::F32),
    ("dds", C::Dds, S::U8),
    ("dds16", C::Dds, S::U16),
    ("dds-f32", C::Dds, S::F32),
    ("dds-array", C::DdsArray, S::U8),
    ("dds-array16", C::DdsArray, S::U16),
    ("dds-array-f32", C::DdsArray, S::F32),
    ("ktx2", C::Ktx2, S::U8),
    ("ktx2-16", C::Ktx2, S::U16),
    ("ktx2-f32", C::Ktx2, S::F32),
    ("ktx2-array", C::Ktx2Array, S::U8),
    ("ktx2-array-16", C::Ktx2Array, S::U16),
    ("ktx2-array-f32", C::Ktx2Array, S::F32),
    ("bin", C::Bin, S::U8),
    ("bin16", C::Bin, S::U16),
    ("bin-u32", C::Bin, S::U32),
    ("bin-f32", C::Bin, S::F32),
];

/// Every format name, for help and error messages.
pub const FORMAT_NAMES: &str = "png8, png16, strip, strip16, npy (u32 ranks), npy-f32, npy-u8, npy-u16, exr, dds, dds16, dds-f32, dds-array, dds-array16, dds-array-f32, ktx2, ktx2-16, ktx2-f32, ktx2-array, ktx2-array-16, ktx2-array-f32, bin, bin16, bin-u32, bin-f32";

impl Format {
    /// 8-bit gray PNG slices.
    pub const PNG8: Format = Format::new(C::Png, S::U8);
    /// 16-bit gray PNG slices.
    pub const PNG16: Format = Format::new(C::Png, S::U16);
    /// 8-bit strip.
    pub const STRIP8: Format = Format::new(C::Strip, S::U8);
    /// 16-bit strip.
    pub const STRIP16: Format = Format::new(C::Strip, S::U16);
    /// `.npy` of u32 ranks.
    pub const NPY_RANKS: Format = Format::new(C::Npy, S::U32);
    /// `.npy` of f32.
    pub const NPY_F32: Format = Format::new(C::Npy, S::F32);
    /// `.npy` of u8.
    pub const NPY_U8: Format = Format::new(C::Npy, S::U8);
    /// `.npy` of u16.
    pub const NPY_U16: Format = Format::new(C::Npy, S::U16);
    /// Float OpenEXR slices.
    pub const EXR: Format = Format::new(C::Exr, S::F32);

    /// The format of `container` and `sample` (whether it exists: [`Format::all`]).
    pub const fn new(container: Container, sample: SampleType) -> Format {
        Format { container, sample }
    }

    /// Every format there is, in table order.
    pub fn all() -> impl Iterator<Item = Format> {
        TABLE.iter().map(|&(_, c, s)| Format::new(c, s))
    }

    /// The canonical name.
    pub fn name(self) -> &'static str {
        TABLE
            .iter()
            .find(|&&(_, c, s)| c == self.container && s == self.sample)
            .map_or("unknown", |&(n, _, _)| n)
    }

    /// Whether this format can store `content`.
    pub fn holds(self, content: Content) -> bool {
        let ok = match content {
            Content::Ranks => true,
            Content::Values => self.sample != S::U32,
            Content::Vectors(c) => {
                (1..=4).contains(&c)
                    && self.sample != S::U32
                    && self.container != C::Strip
                    && (self.container != C::Png || self.sample == S::U8)
            }
        };
        ok && Format::all().any(|f| f == self)
    }

    /// [`Format::holds`], with an error that says which formats would.
    pub fn supports(self, content: Content) -> Result<(), String> {
        if self.holds(content) {
            return Ok(());
        }
        let fits: Vec<&str> = Format::all()
            .filter(|f| f.holds(content))
            .map(Format::name)
            .collect();
        let what = match content {
            Content::Ranks => "a ranked scalar mask".to_string(),
            Content::Values => "scalar values without ranks".to_string(),
            Content::Vectors(c) => format!("vectors of {c} components"),
        };
        Err(format!(
            "format {} cannot store {what}; expected one of {}",
            self.name(),
            fits.join(", ")
        ))
    }

    /// Every format storing samples of `sample` for `content`.
    pub fn storing(sample: SampleType, content: Content) -> Vec<Format> {
        Format::all()
            .filter(|f| f.sample == sample && f.holds(content))
            .collect()
    }

    /// Whether the format writes one file per XY slice.
    pub fn per_slice(self) -> bool {
        matches!(self.container, C::Png | C::Exr)
    }

    /// The file extension of its files.
    pub fn extension(self) -> &'static str {
        match self.container {
            C::Png | C::Strip => "png",
            C::Npy => "npy",
            C::Exr => "exr",
            C::Dds | C::DdsArray => "dds",
            C::Ktx2 | C::Ktx2Array => "ktx2",
            C::Bin => "bin",
        }
    }

    /// How stored samples relate to a mask's ranks (for the manifest).
    pub fn rank_rule(self) -> &'static str {
        match self.sample {
            S::U8 => "floor(rank*256/levels)",
            S::U16 => "floor(rank*65536/levels)",
            S::U32 => "rank",
            S::F32 => "(rank+0.5)/levels",
        }
    }

    /// How stored samples relate to values in [0, 1) (for the manifest).
    pub fn value_rule(self) -> &'static str {
        match self.sample {
            S::U8 => "floor(value*256)",
            S::U16 => "floor(value*65536)",
            S::U32 | S::F32 => "value",
        }
    }

    /// How stored samples relate to vector components in [−1, 1] (for the manifest).
    pub fn vector_rule(self) -> &'static str {
        match self.sample {
            S::U8 => "floor((v*0.5+0.5)*256)",
            S::U16 => "floor((v*0.5+0.5)*65536)",
            S::U32 | S::F32 => "v",
        }
    }
}

impl Default for Format {
    /// 8-bit PNG slices, `stbn generate`'s default.
    fn default() -> Self {
        Format::PNG8
    }
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Format {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let alias = match s {
            "png" => "png8",
            "strip8" => "strip",
            "npy-u32" => "npy",
            "dds8" | "dds-u8" => "dds",
            "dds-u16" => "dds16",
            "dds-array8" | "dds-array-u8" => "dds-array",
            "dds-array-u16" => "dds-array16",
            "ktx2-8" | "ktx2-u8" => "ktx2",
            "ktx2-u16" => "ktx2-16",
            "ktx2-array-8" | "ktx2-array-u8" => "ktx2-array",
            "ktx2-array-u16" => "ktx2-array-16",
            "bin-u8" => "bin",
            "bin-u16" => "bin16",
            "png-u8" => "png8",
            "png-u16" => "png16",
            "exr-f32" => "exr",
            other => other,
        };
        TABLE
            .iter()
            .find(|&&(n, _, _)| n == alias)
            .map(|&(_, c, s)| Format::new(c, s))
            .ok_or_else(|| format!("unknown format '{s}'; expected one of {FORMAT_NAMES}"))
    }
}

impl Serialize for Format {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for Format {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_parses_back_and_serde_round_trips() {
        for f in Format::all() {
            assert_eq!(f.name().parse::<Format>(), Ok(f));
            let json = serde_json::to_string(&f).unwrap();
            assert_eq!(serde_json::from_str::<Format>(&json).unwrap(), f);
        }
        assert_eq!(
            "ktx2-array-u16".parse(),
            Ok(Format::new(C::Ktx2Array, S::U16))
        );
        assert!("dds-u32".parse::<Format>().is_err());
        assert!(serde_json::from_str::<Format>("\"webp\"").is_err());
    }

    #[test]
    fn supports_names_what_fits() {
        assert!(Format::NPY_RANKS.supports(Content::Ranks).is_ok());
        let e = Format::NPY_RANKS.supports(Content::Values).unwrap_err();
        assert!(e.contains("npy-f32") && !e.contains("bin-u32"), "{e}");
        assert!(Format::PNG16.supports(Content::Vectors(2)).is_err());
        assert!(Format::STRIP8.supports(Content::Vectors(2)).is_err());
        assert!(Format::PNG8.supports(Content::Vectors(4)).is_ok());
        assert!(
            Format::new(C::DdsArray, S::U16)
                .supports(Content::Vectors(3))
                .is_ok()
        );
        assert!(Format::EXR.supports(Content::Vectors(5)).is_err());
        assert!(Format::EXR.supports(Content::Ranks).is_ok());
    }
}
