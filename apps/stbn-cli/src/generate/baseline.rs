//! `stbn generate --kind …` for everything but STBN itself: the baselines of design notes §5
//! and 2-D vector masks by curve inversion of an STBN mask.

use std::time::Instant;

use stbn_core::baselines::BaselineKind;
use stbn_core::curves::{Curve, invert};
use stbn_core::{BaselineBuilder, ScalarMask};
use stbn_io::{Content, Manifest};

use super::output::{Staging, channel_report, finish, output_format, report};
use super::scalar::{configure, vac_provenance};
use crate::args::{GenerateArgs, Sigmas};
use crate::error::{CliError, output};
use crate::progress::Bar;

pub fn run_baseline(args: &GenerateArgs, kind: BaselineKind) -> Result<(), CliError> {
    let dims = args.size.dims().to_vec();
    let sigma = single_sigma(&args.kernel.sigma)?;
    let mut b = BaselineBuilder::new(&dims, kind)
        .seed(args.seed)
        .sigma(sigma)
        .first_frame(args.baseline.first_frame);
    if let Some(o) = args.baseline.bayer_order {
        b = b.bayer_order(o);
    }
    let config = b.build()?;
    let format = output_format(args, Content::Values)?;
    let mut bar = Bar::new(args.output.quiet);
    let start = Instant::now();
    let mask = config.generate(&mut bar)?;
    bar.finish();
    let secs = start.elapsed().as_secs_f64();
    let shape = config.shape();
    outln!(
        "generated {} {} (seed {}) in {secs:.3} s",
        shape.size_string(),
        kind.name(),
        args.seed
    );
    let stem = format!("{}_{}", kind.name(), shape.size_string());
    let stage = Staging::new(&args.output.out)?;
    let files = stbn_io::write_values(stage.dir(), &stem, &mask, format).map_err(output)?;
    let uses_vac = matches!(
        kind,
        BaselineKind::Independent2d
            | BaselineKind::Golden
            | BaselineKind::GoldenNaive
            | BaselineKind::GoldenMod { .. }
    );
    let algorithm = match kind {
        BaselineKind::White => "white noise, SplitMix64 per cell".to_string(),
        BaselineKind::Independent2d => {
            "independent 2-D void and cluster per slice (seed per slice from the master seed)"
                .into()
        }
        BaselineKind::Golden => format!(
            "2-D void and cluster + golden ratio, exact 64-bit fixed point, first frame {}",
            args.baseline.first_frame
        ),
        BaselineKind::GoldenNaive => format!(
            "2-D void and cluster + golden ratio in f32 (shader formula), first frame {}",
            args.baseline.first_frame
        ),
        BaselineKind::GoldenMod { period } => format!(
            "2-D void and cluster + golden ratio with frame index mod {period}, first frame {}",
            args.baseline.first_frame
        ),
        BaselineKind::Ign => format!(
            "interleaved gradient noise (Jimenez 2014), frame mod 64 offset 5.588238, first frame {}",
            args.baseline.first_frame
        ),
        BaselineKind::Bayer => {
            format!("Bayer matrix {0}x{0}, static", 1u32 << config.bayer_order())
        }
        BaselineKind::BayerOffset => format!(
            "Bayer matrix {0}x{0} + exact golden-ratio offset per frame, first frame {1}",
            1u32 << config.bayer_order(),
            args.baseline.first_frame
        ),
    };
    let manifest = Manifest {
        sigma: if uses_vac { vec![sigma] } else { vec![] },
        toroidal: shape.toroidal().to_vec(),
        seed: args.seed,
        algorithm,
        wall_time_s: secs,
        ..Manifest::new(kind.name(), shape.dims(), Content::Values, format, files)
    };
    finish(args, &manifest, stage)?;
    if !args.output.no_report {
        report(&mask.quantized_u8());
    }
    Ok(())
}

pub fn run_curve(args: &GenerateArgs, curve: Curve) -> Result<(), CliError> {
    let (config, format) = configure(args, Content::Vectors(2))?;
    // Check the order before spending time on the scalar mask.
    let probe = ScalarMask::new(&[1], vec![0.0])?;
    invert(&probe, curve, args.baseline.curve_order)?;
    let mut bar = Bar::new(args.output.quiet);
    let start = Instant::now();
    let ranks = config.generate(&mut bar)?;
    bar.finish();
    let ranks = if args.kernel.per_slice {
        ranks.per_slice()
    } else {
        ranks
    };
    let vectors = invert(
        &ScalarMask::from_ranks(&ranks),
        curve,
        args.baseline.curve_order,
    )?;
    let secs = start.elapsed().as_secs_f64();
    let shape = config.shape();
    outln!(
        "generated {} {} vectors (STBN {} through a {side}x{side} {} curve, seed {}) in {secs:.3} s",
        shape.size_string(),
        curve.name(),
        config.groups(),
        curve.name(),
        config.seed(),
        side = 1u32 << args.baseline.curve_order
    );
    let stem = format!(
        "{}_vec2_{}_{}",
        curve.name(),
        config.groups(),
        shape.size_string()
    );
    let stage = Staging::new(&args.output.out)?;
    let files = stbn_io::write_vectors(stage.dir(), &stem, &vectors, format).map_err(output)?;
    let base = Manifest::new(
        curve.name(),
        shape.dims(),
        Content::Vectors(2),
        format,
        files,
    );
    let manifest = Manifest {
        algorithm: format!(
            "void and cluster, then curve inversion through a {} curve of order {}",
            curve.name(),
            args.baseline.curve_order
        ),
        wall_time_s: secs,
        ..vac_provenance(base, &config, args.kernel.per_slice)
    };
    finish(args, &manifest, stage)?;
    if !args.output.no_report {
        for c in 0..2 {
            outln!("channel {c} ({})", ["x", "y"][c]);
            channel_report(&vectors.channel(c).quantized_u8());
        }
    }
    Ok(())
}

fn single_sigma(sigma: &Sigmas) -> Result<f64, CliError> {
    let v = &sigma.0;
    if v.iter().any(|&s| s != v[0]) {
        return Err(CliError::Usage(format!(
            "--sigma {v:?}: baselines use one σ for their 2-D masks; expected a single value"
        )));
    }
    Ok(v[0])
}
