//! What every kind shares: checked output arguments, number lists, the manifest's last step,
//! and the quality report printed after generating.

use stbn_core::{BaselineBuilder, BaselineKind, ScalarMask, Silent};
use stbn_io::{Content, Format, MANIFEST_NAME, Manifest};

pub use crate::staging::Staging;

use crate::args::GenerateArgs;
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

pub fn join(v: &[f64]) -> String {
    let first = v[0];
    if v.iter().all(|&s| s == first) {
        return first.to_string();
    }
    v.iter()
        .map(|s| s.to_string())
        .collect::<Vec<_>>()
        .join(",")
}

/// Writes the manifest beside the staged files and moves them all into `--out`.
pub fn finish(args: &GenerateArgs, manifest: &Manifest, stage: Staging) -> Result<(), CliError> {
    manifest
        .write(&stage.dir().join(MANIFEST_NAME))
        .map_err(output)?;
    stage.commit()?;
    let n = manifest.files.len();
    outln!(
        "wrote {n} file{} and {MANIFEST_NAME} to {} ({})",
        if n == 1 { "" } else { "s" },
        args.output.out.display(),
        manifest.format
    );
    Ok(())
}

/// The `--format` (for `content`) and `--out` arguments, checked.
pub fn output_format(args: &GenerateArgs, content: Content) -> Result<Format, CliError> {
    let format = args.output.format;
    format
        .supports(content)
        .map_err(|e| CliError::Usage(format!("--format: {e}")))?;
    if content == Content::Ranks && format.sample == stbn_io::SampleType::F32 {
        let levels = if args.kernel.per_slice {
            args.size.slice_cells()
        } else {
            args.size.cells()
        };
        if levels >= stbn_core::F32_DISTINCT_LEVELS {
            return Err(CliError::Usage(format!(
                "--format {format}: a mask of {levels} levels has no distinct f32 values (rank + 0.5)/N (2^24 = 16777216 levels or more); expected a smaller mask, --per-slice, or exact u32 ranks (--format npy or bin-u32)"
            )));
        }
    }
    if args.output.out.exists() && !args.output.out.is_dir() {
        return Err(CliError::Usage(format!(
            "--out {} is a file; expected a folder (new or existing)",
            args.output.out.display()
        )));
    }
    check_writable(&args.output.out)?;
    Ok(format)
}

/// Fails now, before minutes of generation, if files cannot be written in `dir`: creates it
/// if needed, writes and removes a probe file, and removes the folder again if it made it.
pub fn check_writable(dir: &std::path::Path) -> Result<(), CliError> {
    // The outermost folder this check creates, removed again afterwards.
    let mut first_new = None;
    let mut d = Some(dir);
    while let Some(p) = d.filter(|p| !p.as_os_str().is_empty() && !p.exists()) {
        first_new = Some(p.to_path_buf());
        d = p.parent();
    }
    let probe = dir.join(format!(".stbn-probe-{}", std::process::id()));
    let result = std::fs::create_dir_all(dir)
        .and_then(|()| std::fs::write(&probe, b""))
        .and_then(|()| std::fs::remove_file(&probe));
    if let Some(p) = first_new {
        let _ = std::fs::remove_dir_all(p);
    }
    result.map_err(|e| {
        CliError::Usage(format!(
            "--out {}: cannot write there ({e}); expected a writable folder",
            dir.display()
        ))
    })
}
