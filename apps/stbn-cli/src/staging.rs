//! Outputs appear whole or not at all: files are written into a staging folder beside the
//! output folder, then renamed into it; an interrupt (Ctrl-C, SIGTERM) or a failure removes
//! the staging folder and any parent folders it made, so no partial file, temporary file or
//! new empty folder is left and an existing output stays untouched.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use crate::error::CliError;

/// The staging folder being written (and the outermost folder made for it), for the
/// interrupt handler; held locked while files move into place.
static ACTIVE: Mutex<Option<(PathBuf, PathBuf)>> = Mutex::new(None);

/// Exits with 130 on Ctrl-C / SIGTERM after removing what a run had staged.
pub fn install_interrupt_handler() {
    let _ = ctrlc::set_handler(|| {
        let active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, made)) = active.as_ref() {
            let _ = std::fs::remove_dir_all(made);
        }
        eprintln!("error: interrupted; nothing was written");
        std::process::exit(130);
    });
}

/// A run's files on their way into `out`.
pub struct Staging {
    out: PathBuf,
    dir: PathBuf,
    /// The outermost folder made for the staging folder (it, or a new parent of `out`).
    made: PathBuf,
    committed: bool,
}

impl Staging {
    /// A new staging folder beside `out` (its parents are made if missing).
    pub fn new(out: &Path) -> Result<Staging, CliError> {
        let out = if out.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            out.to_path_buf()
        };
        let name = out
            .file_name()
            .map_or("out".into(), |n| n.to_string_lossy().to_string());
        let parent = out.parent().unwrap_or(Path::new("")).to_path_buf();
        let dir = parent.join(format!(".{name}.stbn-partial-{}", std::process::id()));
        let mut made = dir.clone();
        let mut p = parent.as_path();
        while !p.as_os_str().is_empty() && !p.exists() {
            made = p.to_path_buf();
            p = p.parent().unwrap_or(Path::new(""));
        }
        let mut active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
        std::fs::create_dir_all(&dir)
            .map_err(|e| CliError::Failed(format!("cannot create {}: {e}", dir.display())))?;
        *active = Some((dir.clone(), made.clone()));
        Ok(Staging {
            out,
            dir,
            made,
            committed: false,
        })
    }

    /// Where the run writes its files.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Moves every staged file into the output folder (made if missing; files of the same
    /// name replaced) and removes the staging folder.
    pub fn commit(mut self) -> Result<(), CliError> {
        let mut active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
        let fail = |e: std::io::Error| {
            CliError::Failed(format!(
                "cannot move files into {}: {e}",
                self.out.display()
            ))
        };
        let entries = std::fs::read_dir(&self.dir).map_err(fail)?;
        if self.out.exists() {
            for e in entries {
                let e = e.map_err(fail)?;
                std::fs::rename(e.path(), self.out.join(e.file_name())).map_err(fail)?;
            }
            std::fs::remove_dir(&self.dir).map_err(fail)?;
        } else {
            // A new output folder: the staging folder becomes it in one rename.
            drop(entries);
            std::fs::rename(&self.dir, &self.out).map_err(fail)?;
        }
        self.committed = true;
        *active = None;
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            let mut active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
            let _ = std::fs::remove_dir_all(&self.made);
            *active = None;
        }
    }
}
