//! The dashboard's tiles and their arrangement: which views there are, the default layout,
//! and which are shown.

use eframe::egui;
use egui_tiles::{Tiles, Tree};
use serde::{Deserialize, Serialize};

/// A view of the dashboard.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Pane {
    /// The plane of the mask (or of the live generation).
    Slice,
    /// DFT magnitude images.
    Dft,
    /// Radial power spectrum and autocorrelation.
    Spectrum,
    /// Histogram.
    Histogram,
    /// RMSE against frames.
    Convergence,
    /// A vector mask as vectors: channel, directions, half-space scores.
    Vectors,
    /// The scenes player.
    Scenes,
}

impl Pane {
    /// Every pane.
    pub const ALL: [Pane; 7] = [
        Pane::Slice,
        Pane::Dft,
        Pane::Spectrum,
        Pane::Histogram,
        Pane::Convergence,
        Pane::Vectors,
        Pane::Scenes,
    ];

    /// Tab title.
    pub fn title(self) -> &'static str {
        match self {
            Pane::Slice => "Slice",
            Pane::Dft => "DFT magnitude",
            Pane::Spectrum => "Spectrum and autocorrelation",
            Pane::Histogram => "Histogram of values",
            Pane::Convergence => "Convergence (RMSE)",
            Pane::Vectors => "Vectors",
            Pane::Scenes => "Scenes player",
        }
    }
}

/// The default layout, for 1280×800 and up: the slice on the left half (the vectors view and
/// the scenes player tabs beside it); on the right the DFT planes above the spectrum, the
/// histogram and convergence side by side below.
pub fn default_layout() -> Tree<Pane> {
    let mut tiles = Tiles::default();
    let [
        slice,
        dft,
        spectrum,
        histogram,
        convergence,
        vectors,
        scenes,
    ] = Pane::ALL.map(|p| tiles.insert_pane(p));
    let left = tiles.insert_tab_tile(vec![slice, vectors, scenes]);
    let below = tiles.insert_horizontal_tile(vec![histogram, convergence]);
    let right = tiles.insert_vertical_tile(vec![dft, spectrum, below]);
    let root = tiles.insert_horizontal_tile(vec![left, right]);
    Tree::new(egui::Id::unique("stbn-dashboard"), root, tiles)
}

/// Shows or hides the tile of `pane`.
pub fn set_visible(tree: &mut Tree<Pane>, pane: Pane, visible: bool) {
    if let Some(id) = tree.tiles.find_pane(&pane)
        && tree.tiles.is_visible(id) != visible
    {
        tree.tiles.set_visible(id, visible);
    }
}

/// Whether the tile of `pane` is shown.
pub fn is_visible(tree: &Tree<Pane>, pane: Pane) -> bool {
    tree.tiles
        .find_pane(&pane)
        .is_some_and(|id| tree.tiles.is_visible(id))
}
