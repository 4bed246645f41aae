//! Noise types the scenes compare, and what a scene reads from them.

use std::fmt;
use std::str::FromStr;
use std::sync::Arc;

use stbn_core::{ScalarMask, Spread};

use crate::SceneError;

/// A noise that stbn makes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NoiseKind {
    /// Seeded uniform values, new in every frame.
    White,
    /// A separate 2-D void-and-cluster mask per slice.
    Independent2d,
    /// One 2-D blue noise mask animated by the golden ratio, exactly (fixed point).
    Golden,
    /// The same in f32 as a shader writes it (drifts after many frames).
    GoldenNaive,
    /// The same with the frame index taken modulo a period (default: the mask depth).
    GoldenMod(Option<u64>),
    /// Interleaved gradient noise, animated per frame.
    Ign,
    /// A Bayer matrix with a golden-ratio offset per frame.
    BayerOffset,
    /// STBN 2Dx1D by void and cluster (ranks over the whole volume).
    Stbn,
    /// The same ranks re-ranked within each slice: exactly flat histogram per frame.
    StbnPerSlice,
    /// Blue in space, stratified per pixel over time (supplement §4.3; swap optimizer).
    Stratified,
    /// STBN read by advancing z for each value a pixel needs (§4.1), not at R2 offsets.
    StbnAdvanceZ,
    /// Two values per pixel: one STBN mask through a Hilbert curve (curve inversion).
    Hilbert,
    /// Two values per pixel: a cosine-weighted hemisphere vector mask from the swap
    /// optimizer, baked for this many milliseconds (default: the run's vector budget), read
    /// back through the inverse cosine map.
    Hemisphere(Option<u64>),
}

impl NoiseKind {
    /// The scalar noises most scenes compare: white, independent 2D, golden ratio, STBN.
    pub const BASIC: [NoiseKind; 4] = [
        NoiseKind::White,
        NoiseKind::Independent2d,
        NoiseKind::Golden,
        NoiseKind::Stbn,
    ];

    /// Every kind, in the order tables list them.
    pub const ALL: [NoiseKind; 13] = [
        NoiseKind::White,
        NoiseKind::Independent2d,
        NoiseKind::Golden,
        NoiseKind::GoldenNaive,
        NoiseKind::GoldenMod(None),
        NoiseKind::Ign,
        NoiseKind::BayerOffset,
        NoiseKind::Stbn,
        NoiseKind::StbnPerSlice,
        NoiseKind::Stratified,
        NoiseKind::StbnAdvanceZ,
        NoiseKind::Hilbert,
        NoiseKind::Hemisphere(None),
    ];

    /// Values it gives per pixel per frame when fixed (vector kinds), `None` for scalars
    /// read as the scene asks.
    pub fn values_per_pixel(self) -> Option<usize> {
        matches!(self, NoiseKind::Hilbert | NoiseKind::Hemisphere(_)).then_some(2)
    }

    /// The name on the command line and in reports.
    pub fn name(self) -> String {
        match self {
            NoiseKind::White => "white".into(),
            NoiseKind::Independent2d => "indep2d".into(),
            NoiseKind::Golden => "golden".into(),
            NoiseKind::GoldenNaive => "golden-naive".into(),
            NoiseKind::GoldenMod(None) => "golden-mod".into(),
            NoiseKind::GoldenMod(Some(p)) => format!("golden-mod:{p}"),
            NoiseKind::Ign => "ign".into(),
            NoiseKind::BayerOffset => "bayer-offset".into(),
            NoiseKind::Stbn => "stbn".into(),
            NoiseKind::StbnPerSlice => "stbn-per-slice".into(),
            NoiseKind::Stratified => "stratified".into(),
            NoiseKind::StbnAdvanceZ => "stbn-z".into(),
            NoiseKind::Hilbert => "hilbert".into(),
            NoiseKind::Hemisphere(None) => "hemisphere".into(),
            NoiseKind::Hemisphere(Some(ms)) if ms % 1000 == 0 => {
                format!("hemisphere:{}s", ms / 1000)
            }
            NoiseKind::Hemisphere(Some(ms)) if ms > 1000 => {
                format!("hemisphere:{}s", ms as f64 / 1000.0)
            }
            NoiseKind::Hemisphere(Some(ms)) => format!("hemisphere:{ms}ms"),
        }
    }
}

impl fmt::Display for NoiseKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

impl FromStr for NoiseKind {
    type Err = SceneError;

    fn from_str(s: &str) -> Result<Self, SceneError> {
        if let Some(p) = s.strip_prefix("golden-mod:") {
            return match p.parse::<u64>() {
                Ok(p) if p >= 1 => Ok(NoiseKind::GoldenMod(Some(p))),
                _ => Err(SceneError::parameter(
                    "golden-mod period",
                    p,
                    "a whole number of frames ≥ 1",
                )),
            };
        }
        if let Some(t) = s.strip_prefix("hemisphere:") {
            let ms = match t.strip_suffix("ms") {
                Some(n) => n.parse::<f64>().ok(),
                None => t
                    .strip_suffix('s')
                    .and_then(|n| n.parse::<f64>().ok())
                    .map(|s| s * 1e3),
            };
            return match ms {
                Some(ms) if (1.0..=3.6e6).contains(&ms) => {
                    Ok(NoiseKind::Hemisphere(Some(ms.round() as u64)))
                }
                _ => Err(SceneError::parameter(
                    "hemisphere bake time",
                    t,
                    "a duration from 1ms to 3600s, like 500ms or 10s",
                )),
            };
        }
        NoiseKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| SceneError::UnknownNoise(s.to_string()))
    }
}

/// A noise to run a scene with: one stbn makes, or a mask read from a file.
#[derive(Debug, Clone)]
pub enum Noise {
    /// Made by stbn at the scene's size and depth.
    Kind(NoiseKind),
    /// A scalar mask read by the caller (ours, NVIDIA's, FAST's), tiled over the image and
    /// looped over frames.
    Mask {
        /// Name in reports (e.g. the file's stem).
        name: String,
        /// The values.
        mask: Arc<ScalarMask>,
    },
}

impl Noise {
    /// The name in reports.
    pub fn name(&self) -> String {
        match self {
            Noise::Kind(k) => k.name(),
            Noise::Mask { name, .. } => name.clone(),
        }
    }
}

/// What a scene reads per pixel per frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reads {
    /// `per_pixel` scalars, spread over z or over R2 offsets (supplement §4.1).
    Scalars {
        /// Values per pixel per frame.
        per_pixel: usize,
        /// Where value i comes from.
        spread: Spread,
    },
    /// The whole mask volume (analyses of the mask itself: thresholded point sets, spectra
    /// per frame).
    Volume,
}

impl fmt::Display for Reads {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Reads::Scalars {
                per_pixel: 1,
                spread: _,
            } => f.write_str("1 scalar per pixel per frame"),
            Reads::Scalars { per_pixel, spread } => write!(
                f,
                "{per_pixel} scalars per pixel per frame, {}",
                match spread {
                    Spread::R2 => "one mask read at R2 offsets",
                    Spread::AdvanceZ => "advancing z",
                }
            ),
            Reads::Volume => f.write_str("the whole scalar mask (W×H×depth)"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_bad_names_are_refused() {
        for k in NoiseKind::ALL {
            assert_eq!(k.name().parse::<NoiseKind>().unwrap(), k);
        }
        assert_eq!(
            "golden-mod:64".parse::<NoiseKind>().unwrap(),
            NoiseKind::GoldenMod(Some(64))
        );
        assert!("golden-mod:0".parse::<NoiseKind>().is_err());
        for (text, ms) in [
            ("hemisphere:500ms", 500),
            ("hemisphere:2s", 2000),
            ("hemisphere:2.5s", 2500),
        ] {
            let k = text.parse::<NoiseKind>().unwrap();
            assert_eq!(k, NoiseKind::Hemisphere(Some(ms)));
            assert_eq!(k.name().parse::<NoiseKind>().unwrap(), k);
        }
        for bad in [
            "hemisphere:0s",
            "hemisphere:2h",
            "hemisphere:-1s",
            "hemisphere:",
        ] {
            assert!(bad.parse::<NoiseKind>().is_err(), "{bad}");
        }
        let e = "blue".parse::<NoiseKind>().unwrap_err().to_string();
        assert!(e.contains("'blue'"), "{e}");
    }
}
