//! Typed experiment arguments: noise names or mask files, image sizes, opacity, importance.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use stbn_scenes::{Noise, NoiseKind, Opacity, Scene};

use crate::error::{CliError, input};

/// A noise stbn makes, or a mask file.
#[derive(Debug, Clone, PartialEq)]
pub enum NoiseArg {
    /// Made by stbn.
    Kind(NoiseKind),
    /// Read with stbn-io.
    File(PathBuf),
}

pub fn parse_noise(text: &str) -> Result<NoiseArg, String> {
    match text.parse::<NoiseKind>() {
        Ok(k) => Ok(NoiseArg::Kind(k)),
        Err(stbn_scenes::SceneError::UnknownNoise(_))
            if text.contains(['/', '.']) || Path::new(text).exists() =>
        {
            Ok(NoiseArg::File(PathBuf::from(text)))
        }
        Err(e) => Err(e.to_string()),
    }
}

/// WxH, optionally xZ (the mask depth).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ImageSize {
    pub width: usize,
    pub height: usize,
    pub depth: Option<usize>,
}

pub fn parse_image_size(text: &str) -> Result<ImageSize, String> {
    let dims = stbn_core::parse_size(text)?;
    match dims[..] {
        [width, height] => Ok(ImageSize {
            width,
            height,
            depth: None,
        }),
        [width, height, d] => Ok(ImageSize {
            width,
            height,
            depth: Some(d),
        }),
        _ => Err(format!(
            "size '{text}' has {} axes; expected WxH (e.g. 256x256) or WxHxZ",
            dims.len()
        )),
    }
}

pub fn parse_opacity(text: &str) -> Result<Opacity, String> {
    if text == "gradient" {
        return Ok(Opacity::Gradient);
    }
    text.parse::<f64>()
        .ok()
        .filter(|a| (0.0..=1.0).contains(a))
        .map(Opacity::Constant)
        .ok_or_else(|| format!("'{text}' is not an opacity in [0, 1] or 'gradient'"))
}

/// Sparse sampling's importance map.
#[derive(Debug, Clone, PartialEq)]
pub enum ImportanceArg {
    /// 0.3 at the centre down to 0.02 at the corners.
    Radial,
    /// The same everywhere.
    Constant(f32),
    /// A gray PNG of the image size.
    Png(PathBuf),
}

pub fn parse_importance(text: &str) -> Result<ImportanceArg, String> {
    if text == "radial" {
        return Ok(ImportanceArg::Radial);
    }
    if let Some(v) = text.strip_prefix("constant:") {
        return v
            .parse::<f32>()
            .ok()
            .filter(|f| (0.0..=1.0).contains(f))
            .map(ImportanceArg::Constant)
            .ok_or_else(|| format!("'{text}': '{v}' is not a number in [0, 1]"));
    }
    if text.ends_with(".png") {
        return Ok(ImportanceArg::Png(PathBuf::from(text)));
    }
    Err(format!(
        "'{text}' is not an importance map; expected radial, constant:F or a .png file"
    ))
}

/// The map's values (`None`: the scene's radial default).
pub fn importance_map(
    arg: &ImportanceArg,
    w: usize,
    h: usize,
) -> Result<Option<Vec<f32>>, CliError> {
    Ok(match arg {
        ImportanceArg::Radial => None,
        ImportanceArg::Constant(f) => Some(vec![*f; w * h]),
        ImportanceArg::Png(path) => {
            let (pw, ph, samples) = stbn_io::read_gray_png(path).map_err(input)?;
            if (pw, ph) != (w, h) {
                return Err(CliError::Usage(format!(
                    "--importance {} is {pw}x{ph}; expected the image size {w}x{h}",
                    path.display()
                )));
            }
            Some(match samples {
                stbn_io::Samples::U8(v) => v.iter().map(|&b| b as f32 / 255.0).collect(),
                stbn_io::Samples::U16(v) => v.iter().map(|&b| b as f32 / 65535.0).collect(),
                _ => unreachable!("PNG samples are u8 or u16"),
            })
        }
    })
}

/// Reads every mask file named in `--noise` once, refusing vector masks and values outside
/// [0, 1].
pub fn load_noises(args: &[NoiseArg]) -> Result<Vec<(PathBuf, Noise)>, CliError> {
    let mut out = Vec::new();
    for a in args {
        let NoiseArg::File(path) = a else { continue };
        let manifest = path.join(stbn_io::MANIFEST_NAME);
        if path.is_dir() && manifest.exists() {
            let m = stbn_io::Manifest::read(&manifest).map_err(input)?;
            if m.is_vector() {
                return Err(CliError::Usage(format!(
                    "mask {} holds vectors ({}); the scenes read scalar masks",
                    path.display(),
                    m.kind
                )));
            }
        }
        let loaded = stbn_io::load(path, &stbn_io::LoadOptions::default()).map_err(input)?;
        let mask = loaded.to_scalar();
        if let Some(i) = mask.values().iter().position(|v| !(0.0..=1.0).contains(v)) {
            return Err(CliError::Usage(format!(
                "mask {} has value {} at index {i}; expected values in [0, 1]",
                path.display(),
                mask.values()[i]
            )));
        }
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("mask")
            .to_string();
        out.push((
            path.clone(),
            Noise::Mask {
                name,
                mask: Arc::new(mask),
            },
        ));
    }
    Ok(out)
}

/// The noises of `scene`: those asked for, else the scene's defaults.
pub fn noises_for(
    scene: &dyn Scene,
    config: &stbn_scenes::SceneConfig,
    args: &[NoiseArg],
    files: &[(PathBuf, Noise)],
) -> Result<Vec<Noise>, CliError> {
    if args.is_empty() {
        return Ok(scene
            .default_noise_kinds(config)
            .into_iter()
            .map(Noise::Kind)
            .collect());
    }
    Ok(args
        .iter()
        .map(|a| match a {
            NoiseArg::Kind(k) => Noise::Kind(*k),
            NoiseArg::File(p) => files
                .iter()
                .find(|(q, _)| q == p)
                .map(|(_, n)| n.clone())
                .expect("every file was loaded"),
        })
        .collect())
}
