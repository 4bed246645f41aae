//! The masks a run reads, as textures: stbn-scenes' own sources (white, STBN, the AO scene's
//! hemisphere vectors) as float textures of the values the CPU renderer reads, or a mask file
//! in the format it declares.

use std::path::Path;

use stbn_scenes::{Noise, NoiseCache, NoiseKind, SceneConfig};

use crate::{GpuError, MaskTexture, Scene};

/// Where the noise comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum NoiseChoice {
    /// Seeded uniform values (stbn-scenes' white noise), `depth` slices looped.
    White,
    /// STBN: for transparency the 2Dx1D mask, for AO the cosine-hemisphere vector mask.
    Stbn,
    /// A scalar mask file (8-bit UNORM or float), read by stbn-io (transparency only).
    File(std::path::PathBuf),
}

/// A mask as uploaded, and how the scene reads it.
pub struct Texture {
    /// The texture.
    pub mask: MaskTexture,
    /// 8 or 16 for UNORM texels read in the published convention, 0 for float values.
    pub unorm_bits: u32,
    /// Whether texels are directions (a hemisphere vector mask) rather than (u1, u2).
    pub directions: bool,
}

fn values((mask, unorm_bits): (MaskTexture, u32)) -> Texture {
    Texture {
        mask,
        unorm_bits,
        directions: false,
    }
}

/// A texture of what `scene` reads for `config`; `unorm16` if the device takes 16-bit UNORM
/// textures.
pub fn texture(
    choice: &NoiseChoice,
    scene: Scene,
    config: &SceneConfig,
    unorm16: bool,
) -> Result<Texture, GpuError> {
    match (choice, scene) {
        (NoiseChoice::File(path), Scene::Ao) => directions(path),
        (NoiseChoice::File(path), Scene::Transparency(_)) => file(path, unorm16).map(values),
        (c, _) => made(*c == NoiseChoice::White, scene, config).map(values),
    }
}

/// stbn-scenes' own noise for `scene` (white, or its STBN mask) as float texels.
fn made(white: bool, scene: Scene, config: &SceneConfig) -> Result<(MaskTexture, u32), GpuError> {
    let scene_err = |e: stbn_scenes::SceneError| GpuError(e.to_string());
    let mut cache = NoiseCache::default();
    let depth = config.depth;
    let (w, h) = config.size;
    // Float texels of `channels` values per cell, one texture slice per mask slice.
    let floats = |dims: [usize; 3], channels: usize, values: Vec<f32>| {
        let mask = stbn_io::LoadedMask {
            dims: dims.to_vec(),
            channels,
            samples: stbn_io::Samples::F32(values),
        };
        Ok((MaskTexture::from_loaded(&mask, false)?, 0))
    };
    match (white, scene) {
        (_, Scene::Transparency(_)) => {
            let kind = if white {
                NoiseKind::White
            } else {
                NoiseKind::Stbn
            };
            let source = cache
                .source(&Noise::Kind(kind), config)
                .map_err(scene_err)?;
            let (tw, th) = source.tile();
            let mask = source.volume(0, depth);
            let values = mask.values().to_vec();
            floats([tw, th, depth], 1, values)
        }
        (false, Scene::Ao) => {
            let source = cache
                .source(&Noise::Kind(NoiseKind::Hemisphere(None)), config)
                .map_err(scene_err)?;
            let (tw, th) = source.tile();
            let slices = source.restart_period().unwrap_or(1) as usize;
            let values: Vec<f32> = (0..slices as u64)
                .flat_map(|z| source.pairs(z).expect("a vector source").to_vec())
                .collect();
            floats([tw, th, slices], 2, values)
        }
        (true, Scene::Ao) => {
            // Two independent white volumes, interleaved as (u1, u2).
            let mut pair = Vec::new();
            for seed in [config.seed, config.seed.wrapping_add(1)] {
                let c = SceneConfig::builder(w, h)
                    .depth(depth)
                    .seed(seed)
                    .build()
                    .map_err(scene_err)?;
                let s = cache
                    .source(&Noise::Kind(NoiseKind::White), &c)
                    .map_err(scene_err)?;
                pair.push(s.volume(0, depth).values().to_vec());
            }
            let values = pair[0]
                .iter()
                .zip(&pair[1])
                .flat_map(|(&a, &b)| [a, b])
                .collect();
            floats([w, h, depth], 2, values)
        }
    }
}

/// A scalar mask file as a texture: 8- and 16-bit files as the UNORM texture they declare
/// (read in the published convention; 16-bit where the adapter has it), any other as the
/// float values stbn-io reads.
fn file(path: &Path, unorm16: bool) -> Result<(MaskTexture, u32), GpuError> {
    let loaded = stbn_io::load(path, &stbn_io::LoadOptions::default())
        .map_err(|e| GpuError(e.to_string()))?;
    if loaded.channels != 1 {
        return Err(GpuError(format!(
            "--noise {}: {} channels; expected a scalar mask",
            path.display(),
            loaded.channels
        )));
    }
    let array = is_array(path)?;
    match loaded.samples {
        stbn_io::Samples::U8(_) => return Ok((MaskTexture::from_loaded(&loaded, array)?, 8)),
        stbn_io::Samples::U16(_) if unorm16 => {
            return Ok((MaskTexture::from_loaded(&loaded, array)?, 16));
        }
        _ => {}
    }
    let values = loaded.to_scalar().values().to_vec();
    let floats = stbn_io::LoadedMask::scalar(loaded.dims.clone(), stbn_io::Samples::F32(values));
    Ok((MaskTexture::from_loaded(&floats, array)?, 0))
}

/// A hemisphere vector mask file (x, y, z per cell, as stbn writes `--kind hemisphere`) as
/// directions: 8-bit RGBA as the Rgba8Unorm texture it declares, floats as Rgba32Float.
fn directions(path: &Path) -> Result<Texture, GpuError> {
    let loaded = stbn_io::load_all(path, &stbn_io::LoadOptions::default())
        .map_err(|e| GpuError(e.to_string()))?;
    let c = loaded.channels;
    if !(c == 3 || c == 4) {
        return Err(GpuError(format!(
            "--noise {}: {c} channel(s); --scene ao reads a hemisphere vector mask (x, y, z)",
            path.display()
        )));
    }
    let unorm_bits = match loaded.samples {
        stbn_io::Samples::U8(_) => 8,
        stbn_io::Samples::F32(_) => 0,
        ref other => {
            return Err(GpuError(format!(
                "--noise {}: {} vector components; expected 8-bit or float",
                path.display(),
                other.sample_type().name()
            )));
        }
    };
    Ok(Texture {
        mask: MaskTexture::from_loaded(&loaded, is_array(path)?)?,
        unorm_bits,
        directions: true,
    })
}

/// Whether a texture file declares a 2D array (KTX2 and DDS; anything else is a volume).
fn is_array(path: &Path) -> Result<bool, GpuError> {
    let layout = match path.extension().and_then(|e| e.to_str()) {
        Some("ktx2") => stbn_io::ktx2_layout(path),
        Some("dds") => stbn_io::dds_layout(path),
        _ => return Ok(false),
    };
    Ok(layout.map_err(|e| GpuError(e.to_string()))? == stbn_io::Layout::Array)
}
