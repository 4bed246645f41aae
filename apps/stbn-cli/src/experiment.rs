//! `stbn experiment sparse`: supplement fig. 16 — how many distinct pixels a sparse sampler
//! reaches over frames with STBN and with the baselines.

use std::path::Path;

use serde_json::json;
use stbn_analysis::plot::{self, LinePlot, Series};
use stbn_core::baselines::BaselineKind;
use stbn_core::sampling::sparse_sampling;
use stbn_core::{BaselineBuilder, ScalarMask, Silent, VoidAndClusterBuilder};

use crate::args::SparseArgs;
use crate::error::{CliError, input, output};

pub fn sparse(args: &SparseArgs) -> Result<(), CliError> {
    let dims = stbn_core::parse_size(&args.size).map_err(CliError::Usage)?;
    if dims.len() < 3 {
        return Err(CliError::Usage(format!(
            "--size {}: sparse sampling needs frames; expected a size like 128x128x64",
            args.size
        )));
    }
    if args.frames == 0 || args.frames > 1 << 20 {
        return Err(CliError::Usage(format!(
            "--frames {} is invalid; expected 1 to 1048576",
            args.frames
        )));
    }
    if args.out.is_file() {
        return Err(CliError::Usage(format!(
            "--out {} is a file; expected a folder",
            args.out.display()
        )));
    }
    let (w, h) = (dims[0], dims[1]);
    let importance = importance_map(&args.importance, w, h)?;
    let stbn = VoidAndClusterBuilder::new(&dims)
        .seed(args.seed)
        .build()?
        .generate(&mut Silent)?;
    let mut masks = vec![(
        "STBN".to_string(),
        ScalarMask::from_u8(&dims, &stbn.to_u8()),
    )];
    for kind in [
        BaselineKind::White,
        BaselineKind::Independent2d,
        BaselineKind::Golden,
    ] {
        let m = BaselineBuilder::new(&dims, kind)
            .seed(args.seed)
            .build()?
            .generate(&mut Silent)?;
        masks.push((kind.name().to_string(), m.quantized_u8()));
    }
    let mean_f = importance.iter().map(|&v| v as f64).sum::<f64>() / importance.len() as f64;
    outln!(
        "sparse sampling, {} masks, importance '{}' (mean {mean_f:.3}), {} frames",
        args.size,
        args.importance,
        args.frames
    );
    let checkpoints: Vec<usize> = stbn_analysis::powers_of_two(args.frames);
    let mut header = String::from("| mask |");
    let mut rule = String::from("|---|");
    for k in &checkpoints {
        header += &format!(" k {k} |");
        rule += "---|";
    }
    outln!("fraction of pixels sampled at least once after k frames:");
    outln!("{header}");
    outln!("{rule}");
    let mut series = Vec::new();
    let mut results = serde_json::Map::new();
    for (name, m) in &masks {
        let c = sparse_sampling(m, &importance, args.frames)?;
        let row: String = checkpoints
            .iter()
            .map(|&k| format!(" {:.3} |", c.coverage[k - 1]))
            .collect();
        outln!("| {name} |{row}");
        let x: Vec<f64> = (1..=args.frames).map(|k| k as f64).collect();
        series.push(Series::new(name.clone(), &x, &c.coverage));
        results.insert(
            name.clone(),
            json!({ "coverage": c.coverage, "per_frame": c.per_frame }),
        );
    }
    std::fs::create_dir_all(&args.out).map_err(|e| {
        CliError::Failed(format!(
            "cannot create output folder {}: {e}",
            args.out.display()
        ))
    })?;
    let img = plot::lines(&LinePlot {
        title: format!(
            "Sparse sampling: pixels covered (importance {})",
            args.importance
        ),
        x_label: "frames".into(),
        y_label: "fraction of pixels sampled at least once".into(),
        log_x: true,
        series,
        ..LinePlot::default()
    })
    .map_err(|e| CliError::Failed(e.to_string()))?;
    write_png(&args.out.join("sparse_coverage.png"), &img)?;
    let report = json!({
        "size": dims,
        "importance": args.importance,
        "importance_mean": mean_f,
        "frames": args.frames,
        "seed": args.seed,
        "masks": results,
    });
    let text =
        serde_json::to_string_pretty(&report).map_err(|e| CliError::Failed(e.to_string()))?;
    stbn_io::write_bytes_atomic(&args.out.join("sparse.json"), text.as_bytes()).map_err(output)?;
    outln!(
        "wrote sparse.json and sparse_coverage.png to {}",
        args.out.display()
    );
    Ok(())
}

fn write_png(path: &Path, img: &plot::Rgb) -> Result<(), CliError> {
    stbn_io::write_rgb_png(path, img.width as usize, img.height as usize, &img.data).map_err(output)
}

fn importance_map(spec: &str, w: usize, h: usize) -> Result<Vec<f32>, CliError> {
    if spec == "radial" {
        let (cx, cy) = ((w as f32 - 1.0) / 2.0, (h as f32 - 1.0) / 2.0);
        let rmax = cx.hypot(cy).max(1.0);
        return Ok((0..w * h)
            .map(|i| {
                let r = ((i % w) as f32 - cx).hypot((i / w) as f32 - cy) / rmax;
                0.02 + 0.28 * (1.0 - r)
            })
            .collect());
    }
    if let Some(v) = spec.strip_prefix("constant:") {
        let f: f32 = v
            .parse()
            .ok()
            .filter(|f: &f32| (0.0..=1.0).contains(f))
            .ok_or_else(|| {
                CliError::Usage(format!(
                    "--importance '{spec}': '{v}' is not a number in [0, 1]"
                ))
            })?;
        return Ok(vec![f; w * h]);
    }
    let path = Path::new(spec);
    if path.extension().and_then(|e| e.to_str()) != Some("png") {
        return Err(CliError::Usage(format!(
            "--importance '{spec}': expected radial, constant:F or a .png file"
        )));
    }
    let (pw, ph, samples) = stbn_io::read_gray_png(path).map_err(input)?;
    if (pw, ph) != (w, h) {
        return Err(CliError::Usage(format!(
            "--importance {spec} is {pw}x{ph}; expected the slice size {w}x{h}"
        )));
    }
    Ok(match samples {
        stbn_io::Samples::U8(v) => v.iter().map(|&b| b as f32 / 255.0).collect(),
        stbn_io::Samples::U16(v) => v.iter().map(|&b| b as f32 / 65535.0).collect(),
        _ => unreachable!("PNG samples are u8 or u16"),
    })
}
