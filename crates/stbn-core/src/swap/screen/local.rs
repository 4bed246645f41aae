//! Every cell's energy before the first swap, over the padded copy: the half window's sums
//! ([`Energy::half_window`]) in its order, so the bits of [`Energy::local_energies`]. A pair
//! whose cells share an xy plane has its term computed once, into a buffer read for both
//! cells; a pair across planes is computed from each side. In parallel by planes (by bands
//! of rows where there are few planes: every sum is the same either way).

use rayon::prelude::*;

use super::Screen;
use crate::swap::Energy;
use crate::swap::energy::with_term;

/// One offset o of the half window in the padded layout.
#[derive(Debug, Clone, Copy)]
struct Pair {
    off: isize,
    w: f32,
    /// (dx, dy) where o and its mirror stay in an xy plane.
    plane: Option<(isize, isize)>,
    /// Its own mirror: its term counted once.
    once: bool,
}

/// The vector loop's inputs: the form, the values one component per plane, the table.
#[cfg(not(target_arch = "x86_64"))]
struct Lanes;

/// The vector loop's inputs: the form, the values one component per plane, the table.
#[cfg(target_arch = "x86_64")]
struct Lanes {
    form: super::super::screen_simd::Form,
    planes: Vec<f32>,
    table: super::super::energies_simd::Table,
}

impl<const D: usize> Screen<D> {
    /// [`Energy::local_energies`] of `values` (the values this screen pads).
    pub(in crate::swap) fn local_energies(&self, energy: &Energy, values: &[[f32; D]]) -> Vec<f64> {
        let Some(half) = energy.half_window() else {
            return energy.local_energies(values);
        };
        let d: Vec<Vec<isize>> = energy.offsets().map(|(d, _)| d).collect();
        let pairs: Vec<Pair> = half
            .iter()
            .map(|h| {
                let o = &d[h.index];
                let in_plane = o.iter().skip(2).all(|&x| x == 0);
                Pair {
                    off: self.offsets[h.index],
                    w: self.weights[h.index],
                    plane: (in_plane && !h.once).then(|| (o[0], o.get(1).copied().unwrap_or(0))),
                    once: h.once,
                }
            })
            .collect();
        #[cfg(target_arch = "x86_64")]
        let lanes = self.simd.as_ref().map(|s| {
            let (values, scale) = energy.table();
            Lanes {
                form: s.form(),
                planes: self.planes(),
                table: super::super::energies_simd::Table::new(values, scale),
            }
        });
        #[cfg(not(target_arch = "x86_64"))]
        let lanes: Option<Lanes> = None;
        let nx = self.dims[0];
        let ny = self.dims.get(1).copied().unwrap_or(1);
        let n = values.len();
        let planes = n / (nx * ny);
        let parts = 2 * rayon::current_num_threads();
        let band = if planes >= parts {
            ny
        } else {
            ny.div_ceil(parts.div_ceil(planes)).clamp(8.min(ny), ny)
        };
        let mut out = vec![0f64; n];
        out.par_chunks_mut(nx * ny)
            .enumerate()
            .for_each(|(pi, plane)| {
                plane.par_chunks_mut(band * nx).enumerate().for_each_init(
                    Vec::new,
                    |buf, (bi, e)| {
                        self.band(energy, &pairs, (pi, bi * band), e, buf, lanes.as_ref());
                    },
                );
            });
        out
    }

    /// The energies `e` of the rows from `y0` of plane `pi`; `buf` holds the terms.
    fn band(
        &self,
        energy: &Energy,
        pairs: &[Pair],
        (pi, y0): (usize, usize),
        e: &mut [f64],
        buf: &mut Vec<f32>,
        lanes: Option<&Lanes>,
    ) {
        let nx = self.dims[0];
        let rows = e.len() / nx;
        let mut coords = vec![0usize; self.dims.len()];
        let mut rest = pi;
        for (c, &n) in coords.iter_mut().zip(&self.dims).skip(2) {
            *c = rest % n;
            rest /= n;
        }
        let p0 = self.index(&coords) as isize;
        let sy = self.strides.get(1).copied().unwrap_or(0) as isize;
        let at = |x: isize, y: isize| (p0 + x + y * sy) as usize;
        let padded = &self.padded;
        with_term!(energy, D, term, {
            // The terms of the cells from padded index `start` with their neighbours at
            // `off`, one per entry of `dst`.
            let terms = |start: usize, off: isize, w: f32, dst: &mut [f32]| {
                #[allow(unused_mut)]
                let mut k = 0;
                #[cfg(target_arch = "x86_64")]
                if let Some(l) = lanes {
                    // SAFETY: `Simd::new` checked AVX2; the cells from `start` and their
                    // neighbours at `off` lie in the padded copy (a run of one row, every
                    // offset within the halo).
                    #[allow(unsafe_code)]
                    {
                        k = unsafe {
                            super::super::energies_simd::row::<D>(
                                &l.planes,
                                padded.len(),
                                (start, off, w),
                                &l.table,
                                l.form,
                                dst,
                            )
                        };
                    }
                }
                #[cfg(not(target_arch = "x86_64"))]
                let _ = lanes;
                for (j, t) in dst.iter_mut().enumerate().skip(k) {
                    let p = start + j;
                    *t = w * term(&padded[p], &padded[(p as isize + off) as usize]);
                }
            };
            for pr in pairs {
                if pr.once {
                    buf.resize(nx, 0.0);
                    for y in 0..rows {
                        terms(at(0, (y0 + y) as isize), pr.off, pr.w, &mut buf[..]);
                        for (c, &m) in e[y * nx..(y + 1) * nx].iter_mut().zip(&buf[..]) {
                            *c += m as f64;
                        }
                    }
                    continue;
                }
                match pr.plane {
                    Some((dx, dy)) => {
                        // Every term of a cell of the band or of its cell at −o, once.
                        let xlo = (-dx).min(0);
                        let rx = ((nx as isize - dx).max(nx as isize) - xlo) as usize;
                        let ylo = (-dy).min(0);
                        let ry = (rows as isize + dy.abs()) as usize;
                        buf.resize(rx * ry, 0.0);
                        for r in 0..ry {
                            let yy = y0 as isize + ylo + r as isize;
                            terms(at(xlo, yy), pr.off, pr.w, &mut buf[r * rx..(r + 1) * rx]);
                        }
                        for y in 0..rows {
                            let (y, x0) = (y as isize, -xlo);
                            let mine = &buf[((y - ylo) * rx as isize + x0) as usize..][..nx];
                            let back = (y - dy - ylo) * rx as isize + x0 - dx;
                            let theirs = &buf[back as usize..][..nx];
                            let row = e[y as usize * nx..(y as usize + 1) * nx].iter_mut();
                            for ((c, &m), &t) in row.zip(mine).zip(theirs) {
                                *c += m as f64;
                                *c += t as f64;
                            }
                        }
                    }
                    None => {
                        buf.resize(2 * nx, 0.0);
                        let (mine, theirs) = buf.split_at_mut(nx);
                        for y in 0..rows {
                            let s = at(0, (y0 + y) as isize);
                            terms(s, pr.off, pr.w, mine);
                            terms(
                                (s as isize - pr.off) as usize,
                                pr.off,
                                pr.w,
                                &mut theirs[..nx],
                            );
                            for ((c, &m), &t) in
                                e[y * nx..(y + 1) * nx].iter_mut().zip(&*mine).zip(&*theirs)
                            {
                                *c += m as f64;
                                *c += t as f64;
                            }
                        }
                    }
                }
            }
        });
    }
}
