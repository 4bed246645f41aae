//! Writing whole masks — ranks, values, vectors or loaded samples — in any [`Format`], one
//! file per slice or one packed file. Each file is written atomically.

use std::path::Path;

use stbn_core::{Ranks, ScalarMask, VectorMask};

use crate::format::{Container, Content};
use crate::npy::write_npy;
use crate::png::{split, write_gray_png, write_rgba_png};
use crate::texture::Layout;
use crate::{Format, IoError, LoadedMask, Samples};

/// Writes `ranks` into `dir` (created if missing) as files named `<stem>…`; returns their
/// names in slice order.
pub fn write_ranks(
    dir: &Path,
    stem: &str,
    ranks: &Ranks,
    format: Format,
) -> Result<Vec<String>, IoError> {
    if format.sample == crate::SampleType::F32 {
        ranks
            .domain()
            .check_f32(ranks.shape())
            .map_err(|e| IoError::format(dir, e.to_string()))?;
    }
    let mask = LoadedMask::scalar(
        ranks.shape().dims().to_vec(),
        Samples::from_ranks(ranks, format.sample),
    );
    write_as(dir, stem, &mask, format, Content::Ranks, None)
}

/// Writes a mask of values in [0, 1) (baselines): 8-bit formats store ⌊v·256⌋, 16-bit
/// ⌊v·65536⌋, float formats the values; u32 formats (ranks) are refused.
pub fn write_values(
    dir: &Path,
    stem: &str,
    mask: &ScalarMask,
    format: Format,
) -> Result<Vec<String>, IoError> {
    check(dir, format, Content::Values)?;
    let loaded = LoadedMask::scalar(
        mask.dims().to_vec(),
        Samples::from_values(mask.values(), format.sample),
    );
    write_as(dir, stem, &loaded, format, Content::Values, None)
}

/// Writes a vector mask: integer formats store NVIDIA's ⌊(v·0.5 + 0.5)·2^bits⌋, float formats
/// the components. `alpha` (one byte per cell, e.g. the normalized pdf as NVIDIA stores it)
/// fills the alpha of RGBA PNGs of fewer than 4 components; elsewhere it is not stored.
pub fn write_vectors_with_alpha(
    dir: &Path,
    stem: &str,
    mask: &VectorMask,
    format: Format,
    alpha: Option<&[u8]>,
) -> Result<Vec<String>, IoError> {
    let content = Content::Vectors(mask.channels());
    check(dir, format, content)?;
    let loaded = LoadedMask {
        dims: mask.dims().to_vec(),
        channels: mask.channels(),
        samples: Samples::from_components(mask.values(), format.sample),
    };
    write_as(dir, stem, &loaded, format, content, alpha)
}

/// [`write_vectors_with_alpha`] with alpha 255.
pub fn write_vectors(
    dir: &Path,
    stem: &str,
    mask: &VectorMask,
    format: Format,
) -> Result<Vec<String>, IoError> {
    write_vectors_with_alpha(dir, stem, mask, format, None)
}

/// Writes a loaded mask's samples unchanged in `format`, which must store the same sample
/// type (conversion between formats keeps every value exactly). Several channels are
/// vectors; one channel of u32 is ranks.
pub fn write_loaded(
    dir: &Path,
    stem: &str,
    mask: &LoadedMask,
    format: Format,
) -> Result<Vec<String>, IoError> {
    let content = content_of(mask);
    check(dir, format, content)?;
    let have = mask.samples.sample_type();
    if format.sample != have {
        let fits: Vec<&str> = Format::storing(have, content)
            .into_iter()
            .map(Format::name)
            .collect();
        return Err(IoError::format(
            dir,
            format!(
                "format {} stores {} samples but the mask holds {}; expected one of {}",
                format.name(),
                format.sample.name(),
                have.name(),
                fits.join(", ")
            ),
        ));
    }
    write_as(dir, stem, mask, format, content, None)
}

/// What a loaded mask holds.
pub fn content_of(mask: &LoadedMask) -> Content {
    match (mask.channels, &mask.samples) {
        (1, Samples::U32(_)) => Content::Ranks,
        (1, _) => Content::Values,
        (c, _) => Content::Vectors(c),
    }
}

fn check(dir: &Path, format: Format, content: Content) -> Result<(), IoError> {
    format
        .supports(content)
        .map_err(|msg| IoError::format(dir, msg))
}

/// Writes `mask` (samples already in `format`'s sample type) in `format`'s layout.
fn write_as(
    dir: &Path,
    stem: &str,
    mask: &LoadedMask,
    format: Format,
    content: Content,
    alpha: Option<&[u8]>,
) -> Result<Vec<String>, IoError> {
    check(dir, format, content)?;
    std::fs::create_dir_all(dir).map_err(|e| IoError::io(dir, e))?;
    let dims = &mask.dims;
    let c = mask.channels;
    let (w, h) = (dims[0], dims.get(1).copied().unwrap_or(1));
    let slices = dims.iter().product::<usize>() / (w * h);
    let one = |name: String| -> Vec<String> { vec![name] };
    let ext = format.extension();
    let single = dir.join(format!("{stem}.{ext}"));
    let names = match format.container {
        Container::Png if c == 1 => {
            let mut names = Vec::with_capacity(slices);
            for (i, part) in split(&mask.samples, slices).iter().enumerate() {
                let name = format!("{stem}_{i}.png");
                write_gray_png(&dir.join(&name), w, h, part)?;
                names.push(name);
            }
            names
        }
        Container::Png => {
            let Samples::U8(bytes) = &mask.samples else {
                return Err(IoError::format(dir, "RGBA PNG vectors must be 8-bit"));
            };
            let s = w * h;
            let mut names = Vec::with_capacity(slices);
            for z in 0..slices {
                let mut rgba = vec![0u8; s * 4];
                for (p, px) in rgba.chunks_exact_mut(4).enumerate() {
                    let cell = z * s + p;
                    px[..c].copy_from_slice(&bytes[cell * c..(cell + 1) * c]);
                    if c < 4 {
                        px[3] = alpha.map_or(255, |a| a[cell]);
                    }
                }
                let name = format!("{stem}_{z}.png");
                write_rgba_png(&dir.join(&name), w, h, rgba)?;
                names.push(name);
            }
            names
        }
        Container::Strip => {
            let name = format!("{stem}_strip.png");
            write_gray_png(&dir.join(&name), w, h * slices, &mask.samples)?;
            one(name)
        }
        Container::Exr => {
            let Samples::F32(v) = &mask.samples else {
                return Err(IoError::format(dir, "OpenEXR slices hold f32 samples"));
            };
            let per = w * h * c;
            let mut names = Vec::with_capacity(slices);
            for z in 0..slices {
                let name = format!("{stem}_{z}.exr");
                crate::exr::write_exr(&dir.join(&name), w, h, c, &v[z * per..(z + 1) * per])?;
                names.push(name);
            }
            names
        }
        Container::Npy => {
            let mut npy_dims = if c > 1 { vec![c] } else { vec![] };
            npy_dims.extend_from_slice(dims);
            write_npy(&single, &npy_dims, &mask.samples)?;
            one(format!("{stem}.npy"))
        }
        Container::Dds | Container::DdsArray => {
            let layout = layout(format.container);
            crate::dds::write_dds(&single, mask, layout)?;
            one(format!("{stem}.dds"))
        }
        Container::Ktx2 | Container::Ktx2Array => {
            let layout = layout(format.container);
            crate::ktx::write_ktx2(&single, mask, layout)?;
            one(format!("{stem}.ktx2"))
        }
        Container::Bin => {
            let rule = match content {
                Content::Ranks => format.rank_rule(),
                Content::Values => format.value_rule(),
                Content::Vectors(_) => format.vector_rule(),
            };
            crate::bin::write_bin(&single, mask, rule)?;
            vec![format!("{stem}.bin"), format!("{stem}.bin.json")]
        }
    };
    Ok(names)
}

fn layout(container: Container) -> Layout {
    match container {
        Container::DdsArray | Container::Ktx2Array => Layout::Array,
        _ => Layout::Volume,
    }
}
