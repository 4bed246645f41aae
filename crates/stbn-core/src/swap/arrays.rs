//! Vector values as fixed-size arrays, the form the swap loops work on.

/// Values of `D` components, channel fastest, as arrays.
pub fn as_arrays<const D: usize>(values: &[f32]) -> Vec<[f32; D]> {
    values
        .chunks_exact(D)
        .map(|c| std::array::from_fn(|k| c[k]))
        .collect()
}
