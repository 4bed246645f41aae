//! What views read and what they ask for: [`ViewCtx`] is the shared state, read-only; a
//! view changes it only by returning [`Action`]s, which the app applies after drawing.

use std::path::PathBuf;

use crate::generation::Generation;
use crate::jobs::JobKind;
use crate::layout::Pane;
use crate::live::{LiveResults, LiveView, LiveWant};
use crate::plane::Plane;
use crate::slot::{A, B, Shown, Slot};
use crate::vectors::Vectors;

/// Shared state a view reads while it draws.
pub struct ViewCtx<'a> {
    /// A and B.
    pub slots: &'a [Slot; 2],
    /// The plane the slice and vector views show (shared by A and B).
    pub plane: &'a Plane,
    /// The generation, running or finished, if one was started.
    pub generation: Option<&'a Generation>,
    /// The live analyses' latest results.
    pub live: &'a LiveResults,
    /// What the live views analyse.
    pub live_view: LiveView,
    /// The vector mask open as A, if it has several components.
    pub vectors: Option<&'a Vectors>,
    /// The last error message, if any.
    pub error: Option<&'a str>,
    /// The last notice (a save finished), if any.
    pub notice: Option<&'a str>,
    /// CPU share of the live views (UI thread and live analyses) while generating.
    pub live_cost: Option<f64>,
}

impl ViewCtx<'_> {
    /// The running generation, once it has sent the ranks so far: what views follow live.
    pub fn live_generation(&self) -> Option<&Generation> {
        self.generation
            .filter(|g| g.running() && g.snapshot.is_some())
    }

    /// Whether views follow a generation live.
    pub fn is_live(&self) -> bool {
        self.live_generation().is_some()
    }

    /// A's mask shown.
    pub fn a(&self) -> Option<&Shown> {
        self.slots[A].shown.as_ref()
    }

    /// B's mask shown, unless views follow a generation (then A alone is live).
    pub fn b(&self) -> Option<&Shown> {
        self.slots[B].shown.as_ref().filter(|_| !self.is_live())
    }
}

/// A change a view or panel asks for.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    /// Start the analysis `kind` of a slot's mask.
    Request(usize, JobKind),
    /// The view needs `want` from the live analyses.
    WantLive(LiveWant),
    /// Show this plane.
    SetPlane(Plane),
    /// Analyse the pattern or the ranks live.
    SetLiveView(LiveView),
    /// Analyse channel `c` of the vector mask.
    ShowChannel(usize),
    /// Bring a tile to the front.
    ShowPane(Pane),
    /// Open a file into a slot.
    Open(usize, PathBuf),
    /// Open the file dialog for a slot.
    OpenDialog(usize),
    /// Close B.
    CloseB,
    /// Start the generator set up in the panel.
    StartGeneration,
    /// Stop the running generation.
    CancelGeneration,
    /// Save A's mask in a format, into a folder.
    Save(stbn_io::Format, PathBuf),
    /// Hide the error shown.
    DismissError,
}
