//! A and B: each slot holds a mask shown, its analyses and its loading state, so A/B is
//! `[Slot; 2]` rather than pairs of fields.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crossbeam_channel::{Receiver, bounded};
use stbn_core::{Ranks, ScalarMask, VectorMask};

use crate::jobs::Jobs;

/// A mask being shown.
pub struct Shown {
    /// Where it came from (file path or "generated …").
    pub name: String,
    /// Its values in [0, 1).
    pub mask: Arc<ScalarMask>,
    /// Ranks, when it was generated here (saved exactly).
    pub ranks: Option<Ranks>,
    /// Changes whenever the mask does, so cached images refresh.
    pub id: u64,
}

/// A loaded mask: the scalar the views analyse (channel 0 of a vector mask) and the
/// vectors, if it has several components.
pub type Loaded = (ScalarMask, Option<VectorMask>);

/// One side of the comparison.
#[derive(Default)]
pub struct Slot {
    /// The mask shown, if any.
    pub shown: Option<Shown>,
    /// Its analyses.
    pub jobs: Jobs,
    /// A file being loaded into it.
    pub loading: Option<(PathBuf, Receiver<Result<Loaded, String>>)>,
}

/// Index of slot A.
pub const A: usize = 0;
/// Index of slot B.
pub const B: usize = 1;

impl Slot {
    /// Shows `mask` (its analyses start afresh).
    pub fn show(&mut self, name: String, mask: ScalarMask, ranks: Option<Ranks>, id: u64) {
        let mask = Arc::new(mask);
        self.jobs.set_mask(Some(mask.clone()));
        self.shown = Some(Shown {
            name,
            mask,
            ranks,
            id,
        });
    }

    /// Shows nothing.
    pub fn clear(&mut self) {
        self.shown = None;
        self.jobs.set_mask(None);
        self.loading = None;
    }

    /// Starts loading `path` on a worker thread.
    pub fn load(&mut self, path: &Path) {
        self.loading = Some((path.to_path_buf(), load(path)));
    }

    /// Axis sizes of the mask shown.
    pub fn dims(&self) -> Option<&[usize]> {
        self.shown.as_ref().map(|s| s.mask.dims())
    }
}

/// Loads `path` on a worker thread (every format stbn-io reads, vectors included).
fn load(path: &Path) -> Receiver<Result<Loaded, String>> {
    let (tx, rx) = bounded(1);
    let p = path.to_path_buf();
    std::thread::spawn(move || {
        let r = stbn_io::load_all(&p, &stbn_io::LoadOptions::default())
            .map_err(|e| e.to_string())
            .and_then(|m| {
                if m.channels > 1 {
                    let v = m.to_vectors().map_err(|e| e.to_string())?;
                    Ok((v.channel(0), Some(v)))
                } else {
                    Ok((m.to_scalar(), None))
                }
            });
        let _ = tx.send(r);
    });
    rx
}
