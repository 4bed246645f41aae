//! What a scene adds to its report beyond the per-noise curves: a section of its own type,
//! charts and pictures.

use serde::Serialize;

use crate::report::SectionData;
use crate::{Chart, Picture, Section};

/// A scene's additions to its report.
#[derive(Debug, Default)]
pub struct Extras {
    /// Its own measurements.
    pub section: Option<Section>,
    /// Its charts.
    pub charts: Vec<Chart>,
    /// Its figures.
    pub pictures: Vec<Picture>,
}

impl Extras {
    /// A section with its charts and pictures.
    pub fn new<T: SectionData>(section: T, charts: Vec<Chart>, pictures: Vec<Picture>) -> Self {
        Self {
            section: Some(Section::new(section)),
            charts,
            pictures,
        }
    }

    /// `self` with `more` added (a section already here is kept).
    pub(crate) fn and(mut self, more: Extras) -> Self {
        self.section = self.section.or(more.section);
        self.charts.extend(more.charts);
        self.pictures.extend(more.pictures);
        self
    }
}

/// One noise's correlation of two quantities (ao's pair of values, heitz-belcour's error
/// against the stylized pattern).
#[derive(Debug, Clone, Serialize)]
pub struct PairCorrelation {
    /// The noise.
    pub name: String,
    /// Pearson correlation.
    pub r: f64,
}
