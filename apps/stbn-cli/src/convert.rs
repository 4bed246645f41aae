//! `stbn convert IN OUT`: any layout stbn-io reads — scalar or vector — into any format
//! storing the same sample type, samples unchanged, with a manifest (the input's own, when it
//! has one, with the new format and files).

use stbn_io::{Content, Format, MANIFEST_NAME, Manifest, SampleType};

use crate::args::ConvertArgs;
use crate::error::{CliError, input, output};

/// Bytes a converted sample costs at most: its f32 or u32 in memory and the encoded copy.
const CONVERT_BYTES_PER_SAMPLE: u64 = 8;

pub fn run(args: &ConvertArgs) -> Result<(), CliError> {
    if args.out.is_file() {
        return Err(CliError::Usage(format!(
            "{} is a file; expected a folder (new or existing)",
            args.out.display()
        )));
    }
    let opts = args.read.load_options();
    crate::error::check_memory(
        &args.input,
        CONVERT_BYTES_PER_SAMPLE,
        args.read.memory_limit,
    )?;
    let mut mask = stbn_io::load_all(&args.input, &opts).map_err(input)?;
    if opts.normalize {
        // As the scalar reader does; vectors are kept as stored.
        if stbn_io::is_vector(&args.input, &mask) {
            return Err(CliError::Usage(format!(
                "--normalize: {} is a vector mask; expected a scalar mask (vectors are converted as stored)",
                args.input.display()
            )));
        }
        stbn_io::unit_range(&args.input, &mut mask, true).map_err(input)?;
    }
    let source = Manifest::find(&args.input);
    let content = match &source {
        Some(m) if m.is_vector() => Content::Vectors(mask.channels),
        _ => stbn_io::content_of(&mask),
    };
    let have = mask.samples.sample_type();
    let format = args.format.unwrap_or(match (have, content) {
        (SampleType::U8, _) => Format::PNG8,
        (SampleType::U16, Content::Vectors(_)) => Format::NPY_U16,
        (SampleType::U16, _) => Format::PNG16,
        (SampleType::U32, _) => Format::NPY_RANKS,
        (SampleType::F32, _) => Format::NPY_F32,
    });
    let refused = format.supports(content).err().or_else(|| {
        (format.sample != have).then(|| {
            let fits: Vec<&str> = Format::storing(have, content)
                .into_iter()
                .map(Format::name)
                .collect();
            format!(
                "format {format} stores {} samples but {} holds {}; expected one of {}",
                format.sample.name(),
                args.input.display(),
                have.name(),
                fits.join(", ")
            )
        })
    });
    if let Some(msg) = refused {
        return Err(CliError::Usage(format!("--format: {msg}")));
    }
    let size: Vec<String> = mask.dims.iter().map(ToString::to_string).collect();
    let stem = format!("stbn_{}", size.join("x"));
    let stage = crate::staging::Staging::new(&args.out)?;
    let files = stbn_io::write_loaded(stage.dir(), &stem, &mask, format).map_err(output)?;
    let fresh = Manifest::new(
        match content {
            Content::Ranks => "scalar",
            Content::Values => "values",
            Content::Vectors(_) => "vectors",
        },
        &mask.dims,
        content,
        format,
        files.clone(),
    );
    let manifest = match source {
        // Keep how the mask was made; the files and their encoding are new.
        Some(m) => Manifest {
            format,
            files: files.clone(),
            values: fresh.values.clone(),
            channels: fresh.channels,
            shape: mask.dims.clone(),
            ..m
        },
        None => Manifest {
            algorithm: format!("stbn convert of {}", args.input.display()),
            ..fresh
        },
    };
    manifest
        .write(&stage.dir().join(MANIFEST_NAME))
        .map_err(output)?;
    stage.commit()?;
    outln!(
        "converted {} ({} of {} {}) to {} file{} ({format}) in {}",
        args.input.display(),
        size.join("x"),
        mask.channels,
        have.name(),
        files.len(),
        if files.len() == 1 { "" } else { "s" },
        args.out.display()
    );
    Ok(())
}
