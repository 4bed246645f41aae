//! CLI errors and their exit codes: 2 for bad input, 1 for failures while working.

use std::fmt;

/// An error ready to print as one line.
#[derive(Debug)]
pub enum CliError {
    /// The user's input is wrong: exit 2.
    Usage(String),
    /// Something failed while working: exit 1.
    Failed(String),
}

impl CliError {
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Usage(_) => 2,
            CliError::Failed(_) => 1,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Usage(m) | CliError::Failed(m) => f.write_str(m),
        }
    }
}

impl From<stbn_core::CoreError> for CliError {
    fn from(e: stbn_core::CoreError) -> Self {
        match e {
            stbn_core::CoreError::Cancelled => CliError::Failed(e.to_string()),
            other => CliError::Usage(other.to_string()),
        }
    }
}

/// Reading inputs: a missing or unreadable input is bad input.
pub fn input(e: stbn_io::IoError) -> CliError {
    CliError::Usage(e.to_string())
}

/// Writing outputs.
pub fn output(e: stbn_io::IoError) -> CliError {
    CliError::Failed(e.to_string())
}

/// Refuses `path` if loading it would need more than `limit` bytes at `bytes_per_sample`
/// (an estimate from its headers and size, made before anything is read).
pub fn check_memory(
    path: &std::path::Path,
    bytes_per_sample: u64,
    limit: u64,
) -> Result<(), CliError> {
    let samples = stbn_io::estimate_samples(path).map_err(input)?;
    let need = samples.saturating_mul(bytes_per_sample);
    if need > limit {
        return Err(CliError::Usage(format!(
            "{}: would need about {} ({samples} samples × {bytes_per_sample} bytes), above the limit of {}; expected a smaller input or a larger --memory-limit",
            path.display(),
            bytesize::ByteSize(need),
            bytesize::ByteSize(limit)
        )));
    }
    Ok(())
}
