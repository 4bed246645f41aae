//! The mask model's fixed limits.

/// Most axes a mask may have.
pub const MAX_AXES: usize = 8;
