//! `stbn convert IN OUT`: any scalar layout stbn-io reads into any format storing the same
//! sample type, values unchanged, with a manifest.

use stbn_io::{Format, MANIFEST_NAME, Manifest};

use crate::args::ConvertArgs;
use crate::error::{CliError, input, output};

pub fn run(args: &ConvertArgs) -> Result<(), CliError> {
    if args.out.is_file() {
        return Err(CliError::Usage(format!(
            "{} is a file; expected a folder (new or existing)",
            args.out.display()
        )));
    }
    let opts = stbn_io::LoadOptions {
        slice_height: args.slice_height,
        ..Default::default()
    };
    let mask = stbn_io::load(&args.input, &opts).map_err(input)?;
    let have = mask.samples.type_name();
    let format = match args.format {
        Some(f) => f,
        None => match have {
            "u8" => Format::Png8,
            "u16" => Format::Png16,
            "u32" => Format::NpyRanks,
            _ => Format::NpyF32,
        },
    };
    if format == Format::Exr || format.sample_type() != have {
        let fits: Vec<&str> = Format::storing(have).iter().map(|f| f.name()).collect();
        return Err(CliError::Usage(format!(
            "--format {} stores {} samples but {} holds {have}; expected one of {}",
            format.name(),
            format.sample_type(),
            args.input.display(),
            fits.join(", ")
        )));
    }
    let size: Vec<String> = mask.dims.iter().map(ToString::to_string).collect();
    let stem = format!("stbn_{}", size.join("x"));
    let files = stbn_io::write_loaded(&args.out, &stem, &mask, format).map_err(output)?;
    Manifest {
        manifest_version: 1,
        kind: if have == "u32" { "scalar" } else { "values" }.into(),
        channels: 1,
        shape: mask.dims.clone(),
        format: format.name().into(),
        files: files.clone(),
        values: format!(
            "{have} samples copied unchanged from {}",
            args.input.display()
        ),
        algorithm: "stbn convert".into(),
        crate_version: env!("CARGO_PKG_VERSION").into(),
        ..Manifest::default()
    }
    .write(&args.out.join(MANIFEST_NAME))
    .map_err(output)?;
    outln!(
        "converted {} ({} {have}) to {} file{} ({}) in {}",
        args.input.display(),
        size.join("x"),
        files.len(),
        if files.len() == 1 { "" } else { "s" },
        format.name(),
        args.out.display()
    );
    Ok(())
}
