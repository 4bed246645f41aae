//! Property tests of every reader on arbitrary bytes and on mutated valid files (byte
//! flips, truncations, insertions, lying length fields): each returns a mask or an error,
//! never panics. Bounded to a few seconds in the normal test run.

use std::path::PathBuf;

use proptest::prelude::*;
use stbn_io::{Format, LoadOptions, load_all, write_ranks};

/// A valid file of each reader's format, made once: (extension, bytes).
fn seeds() -> Vec<(&'static str, Vec<u8>)> {
    let dir = std::env::temp_dir().join(format!("stbn-fuzz-seeds-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let ranks = stbn_core::VoidAndClusterBuilder::new(&[8, 6, 3])
        .build()
        .unwrap()
        .generate(&mut stbn_core::Silent)
        .unwrap();
    let mut out = Vec::new();
    for (name, ext) in [
        ("strip", "png"),
        ("npy", "npy"),
        ("npy-f32", "npy"),
        ("exr", "exr"),
        ("dds", "dds"),
        ("ktx2-array-16", "ktx2"),
        ("bin-f32", "bin"),
    ] {
        let f: Format = name.parse().unwrap();
        let d = dir.join(name);
        let files = write_ranks(&d, "m", &ranks, f).unwrap();
        out.push((ext, std::fs::read(d.join(&files[0])).unwrap()));
    }
    let npz = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/one_array.npz");
    out.push(("npz", std::fs::read(npz).unwrap()));
    let _ = std::fs::remove_dir_all(&dir);
    out
}

/// Reads `bytes` as a file of `ext` (a `.bin` with a valid sidecar for the seed's shape).
fn read(case: usize, ext: &str, bytes: &[u8]) {
    let dir = std::env::temp_dir().join(format!("stbn-fuzz-{}-{case}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(format!("m.{ext}"));
    std::fs::write(&p, bytes).unwrap();
    if ext == "bin" {
        let side = r#"{"shape":[8,6,3],"channels":1,"sample":"f32","byte_order":"little","order":"","bytes":576,"values":""}"#;
        std::fs::write(dir.join("m.bin.json"), side).unwrap();
    }
    // Ok or Err are both fine; a panic fails the property.
    let _ = load_all(&p, &LoadOptions::default());
    let _ = std::fs::remove_dir_all(&dir);
}

/// One edit of a valid file.
#[derive(Debug, Clone)]
enum Edit {
    Flip(usize, u8),
    Truncate(usize),
    Insert(usize, Vec<u8>),
    /// A little-endian u32 written over bytes (header lengths, sizes, counts).
    Word(usize, u32),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), 1..=255u8).prop_map(|(i, b)| Edit::Flip(i, b)),
        any::<usize>().prop_map(Edit::Truncate),
        (
            any::<usize>(),
            proptest::collection::vec(any::<u8>(), 1..16)
        )
            .prop_map(|(i, v)| Edit::Insert(i, v)),
        (
            any::<usize>(),
            prop_oneof![Just(0u32), Just(u32::MAX), Just(1 << 31), any::<u32>()]
        )
            .prop_map(|(i, w)| Edit::Word(i, w)),
    ]
}

fn apply(mut b: Vec<u8>, edits: &[Edit]) -> Vec<u8> {
    for e in edits {
        if b.is_empty() {
            break;
        }
        let n = b.len();
        match e {
            Edit::Flip(i, x) => b[i % n] ^= x,
            Edit::Truncate(i) => b.truncate(i % n),
            Edit::Insert(i, v) => {
                let at = i % n;
                b.splice(at..at, v.iter().copied());
            }
            Edit::Word(i, w) => {
                let at = (i % n).min(n.saturating_sub(4));
                for (k, byte) in w.to_le_bytes().iter().enumerate() {
                    if at + k < n {
                        b[at + k] = *byte;
                    }
                }
            }
        }
    }
    b
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1024, ..ProptestConfig::default() })]

    #[test]
    fn mutated_valid_files_never_panic(which in 0usize..8, edits in proptest::collection::vec(edit(), 1..6), case in any::<u32>()) {
        let seeds = seeds_cached();
        let (ext, bytes) = &seeds[which % seeds.len()];
        read(case as usize, ext, &apply(bytes.clone(), &edits));
    }

    #[test]
    fn arbitrary_bytes_never_panic(which in 0usize..8, bytes in proptest::collection::vec(any::<u8>(), 0..2048), case in any::<u32>()) {
        let ext = ["png", "npy", "npz", "exr", "dds", "ktx2", "bin", "json"][which];
        read(case as usize, ext, &bytes);
    }
}

fn seeds_cached() -> &'static [(&'static str, Vec<u8>)] {
    static SEEDS: std::sync::OnceLock<Vec<(&'static str, Vec<u8>)>> = std::sync::OnceLock::new();
    SEEDS.get_or_init(seeds)
}

#[test]
fn a_ktx2_texel_block_dimension_of_256_is_an_error_not_a_panic() {
    // Found by the property above: the ktx2 crate adds 1 to this byte in u8.
    let (_, bytes) = seeds_cached().iter().find(|(e, _)| *e == "ktx2").unwrap();
    let mut b = bytes.clone();
    let dfd = u32::from_le_bytes([b[48], b[49], b[50], b[51]]) as usize;
    b[dfd + 4 + 12] = 255;
    let dir = std::env::temp_dir().join(format!("stbn-ktx2-dim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("dim.ktx2");
    std::fs::write(&p, b).unwrap();
    let e = load_all(&p, &LoadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("texel block dimension"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_dds_cube_array_too_large_to_count_is_an_error_not_a_panic() {
    // Found by the property above in CI: ddsfile counts a DX10 cube array's layers as
    // array_size * 6 in u32.
    let (_, bytes) = seeds_cached().iter().find(|(e, _)| *e == "dds").unwrap();
    let mut b = bytes.clone();
    assert_eq!(&b[84..88], b"DX10", "the seed has a DX10 header");
    b[136..140].copy_from_slice(&4u32.to_le_bytes()); // misc flag: TEXTURECUBE
    b[140..144].copy_from_slice(&0x3000_0000u32.to_le_bytes()); // array size
    let dir = std::env::temp_dir().join(format!("stbn-dds-cube-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("cube.dds");
    std::fs::write(&p, b).unwrap();
    assert!(load_all(&p, &LoadOptions::default()).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The long harness: `STBN_FUZZ_SECONDS=600 STBN_FUZZ_TARGET=npy cargo test --release -p
/// stbn-io --test fuzz_readers long_fuzz -- --nocapture` mutates the seed of one reader (or
/// `all`) for that long and prints the executions and crashes (docs/reliability.md). Without
/// the variable it returns at once.
#[test]
fn long_fuzz() {
    use proptest::test_runner::{Config, TestRunner};
    let Some(secs) = std::env::var("STBN_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse::<u64>().ok())
    else {
        return;
    };
    let target = std::env::var("STBN_FUZZ_TARGET").unwrap_or_else(|_| "all".into());
    let seeds = seeds_cached();
    let picks: Vec<usize> = (0..seeds.len())
        .filter(|&i| target == "all" || seeds[i].0 == target)
        .collect();
    assert!(!picks.is_empty(), "unknown target {target}");
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(secs);
    let runs = std::cell::Cell::new(0u64);
    let mut crashes = 0u64;
    let mut round = 0u64;
    while std::time::Instant::now() < deadline {
        // A fresh runner per round of 1000 cases, each with its own seed.
        round += 1;
        let mut seed = [0u8; 32];
        seed[..8].copy_from_slice(&round.to_le_bytes());
        let mut runner = TestRunner::new_with_rng(
            Config {
                cases: 1000,
                failure_persistence: None,
                ..Config::default()
            },
            proptest::test_runner::TestRng::from_seed(
                proptest::test_runner::RngAlgorithm::ChaCha,
                &seed,
            ),
        );
        let strategy = (
            proptest::sample::select(picks.clone()),
            proptest::collection::vec(edit(), 1..8),
            any::<u32>(),
        );
        let result = runner.run(&strategy, |(which, edits, case)| {
            let (ext, bytes) = &seeds[which];
            read(case as usize, ext, &apply(bytes.clone(), &edits));
            runs.set(runs.get() + 1);
            Ok(())
        });
        if let Err(e) = result {
            crashes += 1;
            eprintln!("crash: {e}");
        }
    }
    let runs = runs.get();
    eprintln!("fuzz {target}: {runs} executions in {secs} s, {crashes} crashes");
    assert_eq!(crashes, 0);
}
