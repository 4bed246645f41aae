//! What `--kind` asks for, resolved once from its value enum and the kind's settings.

use stbn_core::baselines::BaselineKind;
use stbn_core::curves::Curve;
use stbn_core::swap::SampleSpace;

use crate::args::{GenerateArgs, KindArg};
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
    use KindArg as K;
    Ok(match args.kind {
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
        K::Vec1 => Kind::Vector(SampleSpace::Uniform(1)),
        K::Vec2 => Kind::Vector(SampleSpace::Uniform(2)),
        K::Vec3 => Kind::Vector(SampleSpace::Uniform(3)),
        K::Vec4 => Kind::Vector(SampleSpace::Uniform(4)),
        K::Circle => Kind::Vector(SampleSpace::Circle),
        K::Sphere => Kind::Vector(SampleSpace::Sphere),
        K::Hemisphere => Kind::Vector(SampleSpace::Hemisphere),
        K::Image => Kind::Vector(super::vector::image_space(args)?),
    })
}
