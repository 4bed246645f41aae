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

/// `bytes` as text a terminal shows safely: control characters escaped (`\u{1b}`), invalid
/// UTF-8 replaced, cut to `max` characters with an ellipsis.
pub(crate) fn quote(bytes: &[u8], max: usize) -> String {
    let mut out = String::new();
    for (i, c) in String::from_utf8_lossy(bytes).chars().enumerate() {
        if i == max {
            out.push('…');
            break;
        }
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// A library's multi-line diagnostic as one line: its first line, and the `= …` note of a
/// parser's report, quoted.
pub(crate) fn one_line(message: &str) -> String {
    let mut lines = message.lines();
    let mut out = quote(lines.next().unwrap_or_default().trim_end().as_bytes(), 200);
    if let Some(note) = lines.find_map(|l| l.trim().strip_prefix("= ")) {
        out.push_str(": ");
        out.push_str(&quote(note.as_bytes(), 120));
    }
    out
}
