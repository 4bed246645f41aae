//! Loops compiled for the form of the value term: [`with_term`] binds a closure that is the
//! energy's term without its per-term branches (distance, exponent, channel terms).

/// Binds `$t` to the term of energy `$e` on `[f32; $D]` values, compiled for the energy's form
/// (L2 with each power, with and without channel terms; the general term otherwise), and
/// evaluates `$body` with it: a hot loop inside `$body` then has no per-term branches.
macro_rules! with_term {
    ($e:expr, $D:ident, $t:ident, $body:expr) => {{
        let e: &$crate::swap::Energy = $e;
        match e.l2_form() {
            Some((0, false)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| e.term_l2::<$D, 0, false>(a, b);
                $body
            }
            Some((0, true)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| e.term_l2::<$D, 0, true>(a, b);
                $body
            }
            Some((1, false)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| e.term_l2::<$D, 1, false>(a, b);
                $body
            }
            Some((1, true)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| e.term_l2::<$D, 1, true>(a, b);
                $body
            }
            Some((2, ch)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| {
                    if ch {
                        e.term_l2::<$D, 2, true>(a, b)
                    } else {
                        e.term_l2::<$D, 2, false>(a, b)
                    }
                };
                $body
            }
            Some((_, ch)) => {
                let $t = |a: &[f32; $D], b: &[f32; $D]| {
                    if ch {
                        e.term_l2::<$D, 3, true>(a, b)
                    } else {
                        e.term_l2::<$D, 3, false>(a, b)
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
