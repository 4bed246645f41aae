//! What `--kind` asks for, resolved once from its value enum and the kind's settings.

use stbn_core::baselines::BaselineKind;
use stbn_core::curves::Curve;
use stbn_core::swap::SampleSpace;

use crate::args::{GenerateArgs, KindArg, MaskKind};
use crate::error::CliError;

/// What `--kind` asks for.
pub enum Kind {
    Stbn,
    /// Filter-adapted void and cluster (FAST's loss).
    Fast,
    Baseline(BaselineKind),
    Curve(Curve),
    Vector(SampleSpace),
}

pub fn parse_kind(args: &GenerateArgs) -> Result<Kind, CliError> {
    use MaskKind as K;
    let kind = match args.kind {
        KindArg::Space(space) => return Ok(Kind::Vector(space.space())),
        KindArg::Mask(kind) => kind,
    };
    Ok(match kind {
        K::Stbn => Kind::Stbn,
        K::Fast => Kind::Fast,
        K::White => Kind::Baseline(BaselineKind::White),
        K::Indep2d => Kind::Baseline(BaselineKind::Independent2d),
        K::Golden => Kind::Baseline(BaselineKind::Golden),
        K::GoldenNaive => Kind::Baseline(BaselineKind::GoldenNaive),
        K::GoldenMod => Kind::Baseline(BaselineKind::GoldenMod {
            period: args.baseline.period,
        }),
        K::Ign => Kind::Baseline(BaselineKind::Ign),
        K::Bayer => Kind::Baseline(BaselineKind::Bayer),
        K::BayerOffset => Kind::Baseline(BaselineKind::BayerOffset),
        K::Hilbert => Kind::Curve(Curve::Hilbert),
        K::Morton => Kind::Curve(Curve::Morton),
        K::Image => Kind::Vector(super::vector::image_space(args)?),
    })
}
