//! Reads a scalar mask from a `.npy` file (any dtype numpy writes, axes (…, z, y, x)) and
//! prints its spectral quality and FAST's temporal metric:
//! `cargo run --release -p stbn-analysis --example analyze_npy -- mask.npy`.

use stbn_analysis::{
    TemporalParams, fast_temporal_metric, xy_low_frequency_ratio, z_low_frequency_ratio,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: analyze_npy MASK.npy")?;
    let mask = stbn_io::read_npy(std::path::Path::new(&path))?.to_scalar();
    println!("{path}: {:?}", mask.dims());
    println!("XY low-frequency ratio {:?}", xy_low_frequency_ratio(&mask));
    println!("Z low-frequency ratio  {:?}", z_low_frequency_ratio(&mask));
    let t = fast_temporal_metric(&mask, &TemporalParams::default())?;
    println!("FAST temporal metric   {:.5}", t.score());
    Ok(())
}
