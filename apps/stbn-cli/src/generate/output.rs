//! What every kind shares: the manifest's last step, and the quality report
//! printed after generating.

use stbn_core::{BaselineBuilder, BaselineKind, ScalarMask, Silent};
use stbn_io::{MANIFEST_NAME, Manifest};

pub use crate::staging::Staging;

use super::plan::Output;
use crate::error::{CliError, output};
use crate::quality::{fmt, fmt_temporal, nvidia, scores};

/// Prints the scores of 8-bit values beside independent 2D blue noise and white noise of the
/// same shape (made on the fly, seed 0), and NVIDIA's published figures for its own shape.
pub fn report(mask: &ScalarMask) {
    let refs = [BaselineKind::Independent2d, BaselineKind::White]
        .into_iter()
        .filter_map(|k| {
            let m = BaselineBuilder::new(mask.dims(), k)
                .build()
                .ok()?
                .generate(&mut Silent)
                .ok()?;
            Some((
                format!("{} same shape", k.name()),
                scores(&m.quantized_u8()),
            ))
        })
        .collect::<Vec<_>>();
    print_report(mask, &refs);
}

/// The scores of one channel of a vector mask, beside NVIDIA's published scalar figures.
pub fn channel_report(mask: &ScalarMask) {
    print_report(mask, &[]);
}

fn print_report(mask: &ScalarMask, refs: &[(String, stbn_analysis::Scores)]) {
    let s = scores(mask);
    let nv = mask.dims() == [128, 128, 64] || refs.is_empty();
    let mut head = format!("{:<34}{:>10}", "quality of the 8-bit values", "this mask");
    for (name, _) in refs {
        head += &format!("   {name:>20}");
    }
    if nv {
        head += "   NVIDIA 128x128x64 (published)";
    }
    outln!("{head}");
    type Pick = fn(&stbn_analysis::Scores) -> Option<f64>;
    let rows: [(&str, Pick, Option<f64>, bool); 5] = [
        (
            "FAST temporal metric (last 32)",
            |s| s.temporal,
            Some(nvidia::TEMPORAL),
            true,
        ),
        (
            "MC RMSE, blurred, t 0.5, k 4",
            |s| s.mc_k4,
            Some(nvidia::MC_K4),
            false,
        ),
        (
            "MC RMSE, blurred, t 0.5, k 16",
            |s| s.mc_k16,
            Some(nvidia::MC_K16),
            false,
        ),
        ("XY low-frequency ratio", |s| s.xy, Some(nvidia::XY), false),
        ("Z low-frequency ratio", |s| s.z, Some(nvidia::Z), false),
    ];
    for (label, pick, published, temporal) in rows {
        let f = |v: Option<f64>| if temporal { fmt_temporal(v) } else { fmt(v) };
        let mut line = format!("  {label:<32}{:>10}", f(pick(&s)));
        for (_, r) in refs {
            line += &format!("   {:>20}", f(pick(r)));
        }
        if nv {
            line += &format!("   {}", f(published));
        }
        outln!("{line}");
    }
}

/// Writes the manifest beside the staged files and moves them all into the output folder.
pub fn finish(out: &Output, manifest: &Manifest, stage: Staging) -> Result<(), CliError> {
    manifest
        .write(&stage.dir().join(MANIFEST_NAME))
        .map_err(output)?;
    stage.commit()?;
    let n = manifest.files.len();
    outln!(
        "wrote {n} file{} and {MANIFEST_NAME} to {} ({})",
        if n == 1 { "" } else { "s" },
        out.out.display(),
        manifest.format
    );
    Ok(())
}
