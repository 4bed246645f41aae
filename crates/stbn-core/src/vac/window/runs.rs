//! Adding and removing a run of kernel weights: the inner loop of every window update.

#[inline(always)]
pub(super) fn op<const ADD: bool>(v: u32, w: u32) -> u32 {
    if ADD {
        v.wrapping_add(w)
    } else {
        v.wrapping_sub(w)
    }
}

#[inline(always)]
pub(super) fn add_run<const ADD: bool>(dst: &mut [u32], w: &[u32]) {
    for (d, &k) in dst.iter_mut().zip(w) {
        *d = op::<ADD>(*d, k);
    }
}
