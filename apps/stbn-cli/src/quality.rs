//! The quality scores printed after generating and by `stbn compare`.

pub use stbn_analysis::scores::{nvidia, scores};

pub fn fmt(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |v| format!("{v:.4}"))
}

pub fn fmt_temporal(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |v| format!("{v:.5}"))
}
