//! Generates a 128×128×64 2Dx1D STBN mask and prints how long it took and its first ranks:
//! `cargo run --release -p stbn-core --example generate`.

use std::time::Instant;

use stbn_core::{AxisGroups, Silent, VoidAndClusterBuilder};

fn main() -> Result<(), stbn_core::CoreError> {
    let start = Instant::now();
    let vac = VoidAndClusterBuilder::new(&[128, 128, 64])
        .groups(AxisGroups::parse("2Dx1D")?)
        .seed(1)
        .build()?;
    let ranks = vac.generate(&mut Silent)?;
    let secs = start.elapsed().as_secs_f64();
    println!("{} ranks in {secs:.2} s", ranks.as_slice().len());
    println!("first row of slice 0, 8-bit: {:?}", &ranks.to_u8()[..16]);
    Ok(())
}
