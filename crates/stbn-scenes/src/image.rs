//! Images as scenes produce them: linear f32, axes (channel, y, x); the built-in procedural
//! pictures; display encoding and the small filters the scenes apply.

use ndarray::{Array3, ArrayView3};

/// A linear image, axes (channel, y, x): 1 channel (gray) or 3 (RGB).
pub type Image = Array3<f32>;

/// The image as 8-bit sRGB, 3 bytes a pixel, rows top to bottom (gray is repeated).
pub fn to_srgb8(img: ArrayView3<f32>) -> Vec<u8> {
    let (c, h, w) = img.dim();
    let enc = |v: f32| {
        let v = v.clamp(0.0, 1.0);
        let s = if v <= 0.003_130_8 {
            12.92 * v
        } else {
            1.055 * v.powf(1.0 / 2.4) - 0.055
        };
        (s * 255.0 + 0.5) as u8
    };
    let mut out = Vec::with_capacity(w * h * 3);
    for y in 0..h {
        for x in 0..w {
            for ch in 0..3 {
                out.push(enc(img[[ch.min(c - 1), y, x]]));
            }
        }
    }
    out
}

/// One pass of the 3×3 binomial à-trous filter (taps ¼, ½, ¼ per axis), wrapping at the
/// edges: the spatial half of a small real-time denoiser.
pub fn atrous3x3(img: ArrayView3<f32>) -> Image {
    let (c, h, w) = img.dim();
    let mut tmp = Array3::<f32>::zeros((c, h, w));
    let mut out = Array3::<f32>::zeros((c, h, w));
    for ch in 0..c {
        for y in 0..h {
            for x in 0..w {
                let l = img[[ch, y, (x + w - 1) % w]];
                let r = img[[ch, y, (x + 1) % w]];
                tmp[[ch, y, x]] = 0.25 * l + 0.5 * img[[ch, y, x]] + 0.25 * r;
            }
        }
        for y in 0..h {
            for x in 0..w {
                let u = tmp[[ch, (y + h - 1) % h, x]];
                let d = tmp[[ch, (y + 1) % h, x]];
                out[[ch, y, x]] = 0.25 * u + 0.5 * tmp[[ch, y, x]] + 0.25 * d;
            }
        }
    }
    out
}

/// Images side by side with `gap` white pixels between them, top-aligned, as 8-bit RGB.
pub(crate) fn hstack(tiles: &[(usize, usize, Vec<u8>)], gap: usize) -> (usize, usize, Vec<u8>) {
    let h = tiles.iter().map(|t| t.1).max().unwrap_or(0);
    let w = tiles.iter().map(|t| t.0).sum::<usize>() + gap * tiles.len().saturating_sub(1);
    let mut out = vec![255u8; w * h * 3];
    let mut x0 = 0;
    for (tw, th, rgb) in tiles {
        for y in 0..*th {
            let dst = (y * w + x0) * 3;
            out[dst..dst + tw * 3].copy_from_slice(&rgb[y * tw * 3..(y + 1) * tw * 3]);
        }
        x0 += tw + gap;
    }
    (w, h, out)
}

/// Rows stacked top to bottom with `gap` white pixels between them, left-aligned.
pub(crate) fn vstack(rows: &[(usize, usize, Vec<u8>)], gap: usize) -> (usize, usize, Vec<u8>) {
    let w = rows.iter().map(|t| t.0).max().unwrap_or(0);
    let h = rows.iter().map(|t| t.1).sum::<usize>() + gap * rows.len().saturating_sub(1);
    let mut out = vec![255u8; w * h * 3];
    let mut y0 = 0;
    for (tw, th, rgb) in rows {
        for y in 0..*th {
            let dst = ((y0 + y) * w) * 3;
            out[dst..dst + tw * 3].copy_from_slice(&rgb[y * tw * 3..(y + 1) * tw * 3]);
        }
        y0 += th + gap;
    }
    (w, h, out)
}

/// An 8-bit gray buffer as RGB bytes.
pub(crate) fn gray_to_rgb(gray: &[u8]) -> Vec<u8> {
    gray.iter().flat_map(|&g| [g, g, g]).collect()
}

fn smooth(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Transparency's background: a soft checkerboard with a diagonal ramp, gray in [0.05, 0.6].
pub(crate) fn background(w: usize, h: usize) -> Image {
    Array3::from_shape_fn((1, h, w), |(_, y, x)| {
        let (u, v) = (x as f32 / w as f32, y as f32 / h as f32);
        let cell = 8.0;
        let cx = (u * cell * std::f32::consts::PI).sin();
        let cy = (v * cell * std::f32::consts::PI).sin();
        let check = smooth(-0.2, 0.2, cx * cy);
        0.05 + 0.35 * check + 0.2 * (u + v) * 0.5
    })
}

/// Dithering's picture: colour gradients, a soft disc and a ring, RGB in [0, 1].
pub(crate) fn picture(w: usize, h: usize) -> Image {
    Array3::from_shape_fn((3, h, w), |(c, y, x)| {
        let (u, v) = (x as f32 / w as f32, y as f32 / h as f32);
        let base = match c {
            0 => u,
            1 => v,
            _ => 1.0 - 0.5 * (u + v),
        };
        let d1 = ((u - 0.35).powi(2) + (v - 0.4).powi(2)).sqrt();
        let disc = 1.0 - smooth(0.16, 0.2, d1);
        let d2 = ((u - 0.7).powi(2) + (v - 0.68).powi(2)).sqrt();
        let ring = smooth(0.1, 0.12, d2) * (1.0 - smooth(0.18, 0.2, d2));
        let disc_colour = [0.95, 0.8, 0.2][c];
        let ring_colour = [0.1, 0.3, 0.7][c];
        let mut val = base * (1.0 - disc) + disc_colour * disc;
        val = val * (1.0 - ring) + ring_colour * ring;
        val.clamp(0.0, 1.0)
    })
}

/// The G-buffer albedo: flat material regions (a seeded Voronoi partition with a small
/// palette) with a gentle texture, RGB in [0, 1].
pub(crate) fn albedo(w: usize, h: usize) -> Image {
    const PALETTE: [[f32; 3]; 6] = [
        [0.80, 0.75, 0.68],
        [0.55, 0.27, 0.18],
        [0.30, 0.45, 0.25],
        [0.20, 0.30, 0.55],
        [0.85, 0.65, 0.20],
        [0.40, 0.40, 0.42],
    ];
    let mut rng = stbn_core::rng::SplitMix64::new(0x00A1_BED0, 0);
    let sites: Vec<(f32, f32, usize)> = (0..24)
        .map(|i| {
            (
                rng.next_f64() as f32,
                rng.next_f64() as f32,
                i % PALETTE.len(),
            )
        })
        .collect();
    let mut region = vec![0usize; w * h];
    for y in 0..h {
        for x in 0..w {
            let (u, v) = (x as f32 / w as f32, y as f32 / h as f32);
            let torus = |a: f32, b: f32| {
                let d = (a - b).abs();
                d.min(1.0 - d)
            };
            region[y * w + x] = sites
                .iter()
                .map(|s| torus(u, s.0).powi(2) + torus(v, s.1).powi(2))
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(i, _)| sites[i].2)
                .unwrap_or(0);
        }
    }
    let mut img = Array3::from_shape_fn((3, h, w), |(c, y, x)| {
        let (u, v) = (x as f32 / w as f32, y as f32 / h as f32);
        let tex = 0.06 * ((u * 40.0).sin() * (v * 23.0).cos());
        PALETTE[region[y * w + x]][c] * (1.0 + tex)
    });
    img.mapv_inplace(|v| v.clamp(0.0, 1.0));
    img
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atrous_preserves_the_mean_and_wraps() {
        let img = Array3::from_shape_fn((1, 5, 7), |(_, y, x)| ((x * 3 + y * 5) % 4) as f32);
        let out = atrous3x3(img.view());
        assert!((out.sum() - img.sum()).abs() < 1e-4);
        // Pixel (0, 0) mixes its wrapped neighbours directly.
        let mut want = 0.0;
        for (dy, wy) in [(4usize, 0.25f32), (0, 0.5), (1, 0.25)] {
            for (dx, wx) in [(6usize, 0.25f32), (0, 0.5), (1, 0.25)] {
                want += wy * wx * img[[0, dy, dx]];
            }
        }
        assert!((out[[0, 0, 0]] - want).abs() < 1e-6);
    }

    #[test]
    fn procedural_images_stay_in_range() {
        for img in [background(32, 24), picture(32, 24), albedo(32, 24)] {
            assert!(img.iter().all(|v| (0.0..=1.0).contains(v)));
            let (min, max) = img
                .iter()
                .fold((1f32, 0f32), |(a, b), &v| (a.min(v), b.max(v)));
            assert!(max - min > 0.3, "the picture has contrast");
        }
        let rgb = to_srgb8(picture(4, 3).view());
        assert_eq!(rgb.len(), 36);
        assert_eq!(to_srgb8(Array3::ones((1, 1, 1)).view()), [255, 255, 255]);
    }
}
