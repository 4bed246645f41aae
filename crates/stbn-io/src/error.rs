//! The one error type of stbn-io.

use std::path::PathBuf;
use thiserror::Error;

/// Why reading or writing a mask failed.
#[derive(Debug, Error)]
pub enum IoError {
    /// The operating system refused (missing file, no permission, disk full…).
    #[error("{}: {source}", path.display())]
    Io {
        /// The file involved.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A file's contents are not what its format requires.
    #[error("{}: {msg}", path.display())]
    Format {
        /// The file involved.
        path: PathBuf,
        /// What is wrong, naming the value and what was expected.
        msg: String,
    },
    /// Slices or strips do not fit together.
    #[error("{}: {msg}", path.display())]
    Geometry {
        /// The file or folder involved.
        path: PathBuf,
        /// What does not fit.
        msg: String,
    },
    /// The mask model refused the shape.
    #[error("{0}")]
    Core(#[from] stbn_core::CoreError),
}

impl IoError {
    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        IoError::Io {
            path: path.into(),
            source,
        }
    }

    pub(crate) fn format(path: impl Into<PathBuf>, msg: impl Into<String>) -> Self {
        IoError::Format {
            path: path.into(),
            msg: msg.into(),
        }
    }

    pub(crate) fn geometry(path: impl Into<PathBuf>, msg: impl Into<String>) -> Self {
        IoError::Geometry {
            path: path.into(),
            msg: msg.into(),
        }
    }
}
