//! What `--kind` asks for, parsed once.

use stbn_core::baselines::BaselineKind;
use stbn_core::curves::Curve;

use crate::args::GenerateArgs;
use crate::error::CliError;

/// Every `--kind`.
pub const KIND_NAMES: &str = "stbn, fast, white, indep2d, golden, golden-naive, golden-mod, ign, bayer, bayer-offset, hilbert, morton, vec1, vec2, vec3, vec4, circle, sphere, hemisphere, image";

/// What `--kind` asks for.
pub enum Kind {
    Stbn,
    /// Filter-adapted void and cluster (FAST's loss).
    Fast,
    Baseline(BaselineKind),
    Curve(Curve),
    Vector(stbn_core::swap::SampleSpace),
}

pub fn parse_kind(args: &GenerateArgs) -> Result<Kind, CliError> {
    Ok(match args.kind.trim().to_ascii_lowercase().as_str() {
        "stbn" => Kind::Stbn,
        "fast" => Kind::Fast,
        "white" => Kind::Baseline(BaselineKind::White),
        "indep2d" => Kind::Baseline(BaselineKind::Independent2d),
        "golden" => Kind::Baseline(BaselineKind::Golden),
        "golden-naive" => Kind::Baseline(BaselineKind::GoldenNaive),
        "golden-mod" => Kind::Baseline(BaselineKind::GoldenMod {
            period: args.period,
        }),
        "ign" => Kind::Baseline(BaselineKind::Ign),
        "bayer" => Kind::Baseline(BaselineKind::Bayer),
        "bayer-offset" => Kind::Baseline(BaselineKind::BayerOffset),
        "hilbert" => Kind::Curve(Curve::Hilbert),
        "morton" => Kind::Curve(Curve::Morton),
        "vec1" | "vec2" | "vec3" | "vec4" => {
            let d = args.kind.trim()[3..].parse().expect("matched");
            Kind::Vector(stbn_core::swap::SampleSpace::Uniform(d))
        }
        "circle" => Kind::Vector(stbn_core::swap::SampleSpace::Circle),
        "sphere" => Kind::Vector(stbn_core::swap::SampleSpace::Sphere),
        "hemisphere" => Kind::Vector(stbn_core::swap::SampleSpace::Hemisphere),
        "image" => Kind::Vector(super::vector::image_space(args)?),
        other => {
            return Err(CliError::Usage(format!(
                "unknown kind '{other}'; expected one of {KIND_NAMES}"
            )));
        }
    })
}
