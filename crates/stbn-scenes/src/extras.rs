//! What a scene adds to its report beyond the per-noise curves: a section of its own type
//! (serialized as that type, read back typed), charts and pictures.

use std::any::Any;
use std::fmt;
use std::sync::Arc;

use serde::{Serialize, Serializer};

use crate::{Chart, Picture};

/// Data a scene can put in its report: anything serializable, debuggable and shareable.
pub trait SectionData: erased_serde::Serialize + Any + fmt::Debug + Send + Sync {}

impl<T: Serialize + Any + fmt::Debug + Send + Sync> SectionData for T {}

/// A scene's own section of the report (report.json's `extra`): serializes as the scene's
/// type does, and [`Section::get`] reads it back as that type.
#[derive(Clone)]
pub struct Section(Arc<dyn SectionData>);

impl Section {
    /// A section holding `data`.
    pub fn new<T: SectionData>(data: T) -> Self {
        Self(Arc::new(data))
    }

    /// The data, if it is a `T`.
    pub fn get<T: Any>(&self) -> Option<&T> {
        let any: &dyn Any = &*self.0;
        any.downcast_ref()
    }
}

impl fmt::Debug for Section {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

impl Serialize for Section {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        erased_serde::serialize(&*self.0, s)
    }
}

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
