//! Loops compiled for the form of the value term: [`with_term`] binds a closure that is the
//! energy's term without its per-term branches (distance, exponent, channel terms).

/// Binds `$t` to the term of energy `$e` on `[f32; $D]` values, compiled for the energy's form
/// (L2 with each power, with and without channel terms; the general term otherwise), and
/// evaluates `$body` with it: a hot loop inside `$body` then has no per-term branches.
macro_rules! with_term {
    ($e:expr, $D:ident, $t:ident, $body:expr) => {{
        use $crate::swap::energy::Power;
        use $crate::swap::form::{PowHalf, PowOne, PowOneAndHalf, PowTwo};
        let e: &$crate::swap::Energy = $e;
        match e.l2_form() {
            Some((Power::One, false)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| e.term_l2::<$D, PowOne, false>(a, b);
                $body
            }
            Some((Power::One, true)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| e.term_l2::<$D, PowOne, true>(a, b);
                $body
            }
            Some((Power::Half, false)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| e.term_l2::<$D, PowHalf, false>(a, b);
                $body
            }
            Some((Power::Half, true)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| e.term_l2::<$D, PowHalf, true>(a, b);
                $body
            }
            Some((Power::OneAndHalf, ch)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| {
                    if ch {
                        e.term_l2::<$D, PowOneAndHalf, true>(a, b)
                    } else {
                        e.term_l2::<$D, PowOneAndHalf, false>(a, b)
                    }
                };
                $body
            }
            Some((_, ch)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| {
                    if ch {
                        e.term_l2::<$D, PowTwo, true>(a, b)
                    } else {
                        e.term_l2::<$D, PowTwo, false>(a, b)
                    }
                };
                $body
            }
            None => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| e.general_term(a, b);
                $body
            }
        }
    }};
}
pub(crate) use with_term;

/// The exponent e of an L2 value term as a type, so that a loop compiles for one
/// ([`with_term`] picks it from the energy's [`Power`](super::energy::Power)).
pub(crate) trait L2Power {
    /// d^e.
    fn pow(d: f32) -> f32;
}

/// e = 1.
pub(crate) struct PowOne;
/// e = 1/2.
pub(crate) struct PowHalf;
/// e = 3/2.
pub(crate) struct PowOneAndHalf;
/// e = 2.
pub(crate) struct PowTwo;

impl L2Power for PowOne {
    #[inline(always)]
    fn pow(d: f32) -> f32 {
        d
    }
}

impl L2Power for PowHalf {
    #[inline(always)]
    fn pow(d: f32) -> f32 {
        d.sqrt()
    }
}

impl L2Power for PowOneAndHalf {
    #[inline(always)]
    fn pow(d: f32) -> f32 {
        d * d.sqrt()
    }
}

impl L2Power for PowTwo {
    #[inline(always)]
    fn pow(d: f32) -> f32 {
        d * d
    }
}
