//! OpenEXR through the `exr` crate: reads what other tools write (any compression, scanline
//! or tiled, half, float or uint channels, 1–4 of them) and writes float channels R, G, B, A
//! (as many as the mask has components), ZIP-compressed. Vector masks, one file per XY slice.

use std::path::Path;

use exr::prelude::{
    AnyChannel, AnyChannels, Encoding, FlatSamples, Image, Layer, LayerAttributes, ReadChannels,
    ReadLayers, WritableImage,
};

use crate::IoError;
use crate::atomic::write_atomic;

const NAMES: [&str; 4] = ["R", "G", "B", "A"];

/// Most samples (pixels × channels) one file may declare: 2^28, a 1 GiB float image.
pub const MAX_EXR_SAMPLES: usize = 1 << 28;

/// Writes a `w`×`h` image of `c` float channels (1 to 4, interleaved per pixel, rows top
/// to bottom) atomically.
pub fn write_exr(path: &Path, w: usize, h: usize, c: usize, pixels: &[f32]) -> Result<(), IoError> {
    if !(1..=4).contains(&c) || pixels.len() != w * h * c || w == 0 || h == 0 {
        return Err(IoError::geometry(
            path,
            format!(
                "EXR of {w}x{h} with {c} channels needs {} floats, got {}",
                w * h * c,
                pixels.len()
            ),
        ));
    }
    let channels: Vec<AnyChannel<FlatSamples>> = (0..c)
        .map(|k| {
            let plane: Vec<f32> = pixels.iter().skip(k).step_by(c).copied().collect();
            AnyChannel::new(NAMES[k], FlatSamples::F32(plane))
        })
        .collect();
    let layer = Layer::new(
        (w, h),
        LayerAttributes::default(),
        Encoding::SMALL_LOSSLESS,
        AnyChannels::sort(channels.into()),
    );
    let image = Image::from_layer(layer);
    write_atomic(path, |out| {
        image
            .write()
            .to_buffered(out)
            .map_err(|e| IoError::format(path, format!("cannot write OpenEXR: {e}")))
    })
}

/// Reads a single-layer OpenEXR image: returns (width, height, channels, interleaved floats),
/// channels R, G, B, A in that order when named so, else in the file's (alphabetical) order.
pub fn read_exr(path: &Path) -> Result<(usize, usize, usize, Vec<f32>), IoError> {
    let bad = |m: String| IoError::format(path, m);
    // The header first: a file may declare any size, so the size is checked before reading.
    let meta = exr::meta::MetaData::read_from_file(path, false)
        .map_err(|e| bad(format!("not a readable OpenEXR file: {e}")))?;
    let header = meta
        .headers
        .first()
        .ok_or_else(|| bad("has no image layer".into()))?;
    let size = header.layer_size;
    let c = header.channels.list.len();
    let declared = size.width().saturating_mul(size.height()).saturating_mul(c);
    if !(1..=4).contains(&c) || declared == 0 || declared > MAX_EXR_SAMPLES {
        return Err(bad(format!(
            "declares {}x{} with {c} channels; expected 1 to 4 channels and at most {MAX_EXR_SAMPLES} samples",
            size.width(),
            size.height()
        )));
    }
    let image = exr::prelude::read()
        .no_deep_data()
        .largest_resolution_level()
        .all_channels()
        .first_valid_layer()
        .all_attributes()
        .from_file(path)
        .map_err(|e| bad(format!("cannot read OpenEXR: {e}")))?;
    let layer = image.layer_data;
    let (w, h) = (layer.size.width(), layer.size.height());
    let list = &layer.channel_data.list;
    let names: Vec<String> = list.iter().map(|ch| ch.name.to_string()).collect();
    // R, G, B, A go to components 0..3 when the file uses those names.
    let order: Vec<usize> = if names.iter().all(|n| NAMES.contains(&n.as_str())) {
        let mut o: Vec<usize> = (0..list.len()).collect();
        o.sort_by_key(|&i| NAMES.iter().position(|k| *k == names[i]));
        o
    } else {
        (0..list.len()).collect()
    };
    let mut out = vec![0f32; w * h * c];
    for (slot, &i) in order.iter().enumerate() {
        let samples = &list[i].sample_data;
        for p in 0..w * h {
            out[p * c + slot] = samples.value_by_flat_index(p).to_f32();
        }
    }
    Ok((w, h, c, out))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_refuses_garbage() {
        let dir = std::env::temp_dir().join(format!("stbn-exr-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for c in 1..=4 {
            let px: Vec<f32> = (0..5 * 3 * c).map(|i| i as f32 * 0.25 - 1.0).collect();
            let p = dir.join(format!("t{c}.exr"));
            write_exr(&p, 5, 3, c, &px).unwrap();
            assert_eq!(read_exr(&p).unwrap(), (5, 3, c, px));
        }
        let p = dir.join("bad.exr");
        std::fs::write(&p, b"not an exr").unwrap();
        assert!(read_exr(&p).unwrap_err().to_string().contains("OpenEXR"));
        let good = std::fs::read(dir.join("t2.exr")).unwrap();
        std::fs::write(&p, &good[..good.len() - 5]).unwrap();
        assert!(read_exr(&p).unwrap_err().to_string().contains("bad.exr"));
        assert!(write_exr(&p, 2, 2, 2, &[0.0; 3]).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
