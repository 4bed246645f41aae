//! Generates a 64×64×32 STBN mask and saves it as an R8 UNORM KTX2 3D texture with its
//! manifest: `cargo run --release -p stbn-io --example save_ktx2 -- OUT_DIR`.

use stbn_core::{Silent, VoidAndClusterBuilder};
use stbn_io::{Content, Format, Manifest, write_ranks};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::path::PathBuf::from(std::env::args().nth(1).unwrap_or("stbn-ktx2".into()));
    std::fs::create_dir_all(&dir)?;
    let ranks = VoidAndClusterBuilder::new(&[64, 64, 32])
        .seed(7)
        .build()?
        .generate(&mut Silent)?;
    let format: Format = "ktx2".parse()?;
    let files = write_ranks(&dir, "stbn_64x64x32", &ranks, format)?;
    let manifest = Manifest::new(
        "scalar",
        &[64, 64, 32],
        Content::Ranks,
        format,
        files.clone(),
    );
    manifest.write(&dir.join(stbn_io::MANIFEST_NAME))?;
    println!("wrote {} in {}", files.join(", "), dir.display());
    Ok(())
}
