//! The GPU every test needs, or a skip outside CI.

use stbn_gpu::Gpu;

/// The GPU, or `None` outside CI when there is none (said on stderr); under `CI=true` no
/// adapter fails the test.
pub fn gpu() -> Option<Gpu> {
    match Gpu::new() {
        Ok(g) => Some(g),
        Err(e) if std::env::var("CI").is_ok_and(|v| v == "true") => panic!("{e}"),
        Err(e) => {
            eprintln!("skipped: {e}");
            None
        }
    }
}
