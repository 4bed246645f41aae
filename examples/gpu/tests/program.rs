//! The `stbn-gpu` program: what it writes, and bad arguments refused in one line.

use std::path::{Path, PathBuf};
use std::process::Command;

mod common;

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stbn-gpu-program-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn stbn_gpu(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_stbn-gpu"))
        .args(args)
        .output()
        .unwrap()
}

/// Runs `stbn-gpu` with `args` and `--out out`, which must succeed; its `error.csv`.
fn rendered(args: &[&str], out: &Path) -> String {
    let mut all = args.to_vec();
    all.extend(["--out", out.to_str().unwrap()]);
    let o = stbn_gpu(&all);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    std::fs::read_to_string(out.join("error.csv")).unwrap()
}

/// The MC error after the last frame in an `error.csv`.
fn last_mc(csv: &str) -> f64 {
    let row = csv.lines().last().unwrap();
    row.split(',').nth(1).unwrap().parse().unwrap()
}

#[test]
fn a_run_writes_frames_accumulations_and_the_error_against_frames() {
    if common::gpu().is_none() {
        return;
    }
    for scene in ["transparency", "ao"] {
        let dir = temp(scene);
        let out = dir.join("out");
        let csv = rendered(
            &[
                "--scene",
                scene,
                "--size",
                "40x24",
                "--frames",
                "6",
                "--keep-frames",
                "99",
            ],
            &out,
        );
        assert!(!out.join("frame_0006.png").exists());
        for f in [
            "frame_0000.png",
            "frame_0005.png",
            "mean.png",
            "ema.png",
            "truth.png",
        ] {
            assert!(out.join(f).exists(), "{scene}: {f}");
        }
        let rows: Vec<Vec<f64>> = csv
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), 6, "{csv}");
        // The mean of six frames is closer to the truth than one frame.
        assert!(rows[5][1] < rows[0][1], "{csv}");
        let png = image::open(out.join("mean.png")).unwrap();
        assert_eq!((png.width(), png.height()), (40, 24));
    }
}

#[test]
fn bad_arguments_are_one_line_and_write_nothing() {
    let dir = temp("bad");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    for (args, code, says) in [
        (vec!["--size", "0x5"], 2, "expected WxH, each 1 to 8192"),
        (
            vec!["--noise", "nosuch.ktx2"],
            2,
            "neither white, stbn nor an existing mask file",
        ),
        (vec!["--frames", "0"], 2, "--frames"),
        (vec!["--scene", "volume"], 2, "volume"),
    ] {
        let mut a = args.clone();
        a.extend(["--out", o]);
        let r = stbn_gpu(&a);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(code), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} wrote {}", out.display());
    }
    // --window without a display: one line, exit 1.
    let r = Command::new(env!("CARGO_BIN_EXE_stbn-gpu"))
        .args(["--window"])
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(1), "{err}");
    assert!(err.contains("--window: no display"), "{err}");
    let r = stbn_gpu(&["--window", "--bench"]);
    assert_eq!(r.status.code(), Some(2));
    if common::gpu().is_none() {
        return;
    }
    // A scalar file where the AO scene reads directions: refused before anything is written.
    let file = dir.join("m.npy");
    stbn_io::write_npy(&file, &[4, 4, 2], &stbn_io::Samples::F32(vec![0.5; 32])).unwrap();
    let r = stbn_gpu(&[
        "--scene",
        "ao",
        "--noise",
        file.to_str().unwrap(),
        "--out",
        o,
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(1), "{err}");
    let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("error")).collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(
        lines[0].contains("--scene ao reads a hemisphere vector mask"),
        "{err}"
    );
    assert!(!out.exists());
}

#[test]
fn mask_files_of_8_and_16_bits_and_floats_render_alike() {
    if common::gpu().is_none() {
        return;
    }
    let dir = temp("files");
    let ranks = stbn_core::VoidAndClusterBuilder::new(&[32, 32, 8])
        .build()
        .unwrap()
        .generate(&mut stbn_core::Silent)
        .unwrap();
    let mask = |samples| stbn_io::LoadedMask::scalar(vec![32, 32, 8], samples);
    let u8_file = dir.join("m8.ktx2");
    stbn_io::write_ktx2(
        &u8_file,
        &mask(stbn_io::Samples::U8(ranks.to_u8())),
        stbn_io::Layout::Volume,
    )
    .unwrap();
    let u16_file = dir.join("m16.dds");
    stbn_io::write_dds(
        &u16_file,
        &mask(stbn_io::Samples::U16(ranks.to_u16())),
        stbn_io::Layout::Volume,
    )
    .unwrap();
    let f32_file = dir.join("m.npy");
    let values: Vec<f32> = ranks
        .as_slice()
        .iter()
        .map(|&r| (r as f32 + 0.5) / 8192.0)
        .collect();
    stbn_io::write_npy(&f32_file, &[32, 32, 8], &stbn_io::Samples::F32(values)).unwrap();
    let mut last = Vec::new();
    for (name, file) in [("u8", &u8_file), ("u16", &u16_file), ("f32", &f32_file)] {
        let args = [
            "--noise",
            file.to_str().unwrap(),
            "--size",
            "64x48",
            "--frames",
            "8",
        ];
        last.push(last_mc(&rendered(&args, &dir.join(name))));
    }
    // The same ranks at three precisions give nearly the same image after 8 frames.
    assert!(
        (last[0] - last[2]).abs() < 0.01 && (last[1] - last[2]).abs() < 0.002,
        "{last:?}"
    );
}

#[test]
fn ao_reads_a_hemisphere_vector_file_as_directions() {
    if common::gpu().is_none() {
        return;
    }
    use stbn_core::swap::{SampleSpace, SwapOptimizerBuilder};
    let dir = temp("hemisphere");
    let dims = [32usize, 32, 8];
    let opt = SwapOptimizerBuilder::new(&dims, SampleSpace::Hemisphere)
        .max_swaps(20_000)
        .build()
        .unwrap();
    let mask = opt.optimize(&mut stbn_core::Silent).unwrap().mask;
    let bytes: Vec<u8> = mask
        .values()
        .iter()
        .map(|&v| stbn_io::encode_unorm8(v))
        .collect();
    let loaded = stbn_io::LoadedMask {
        dims: dims.to_vec(),
        channels: 3,
        samples: stbn_io::Samples::U8(bytes),
    };
    let file = dir.join("hemisphere.ktx2");
    stbn_io::write_ktx2(&file, &loaded, stbn_io::Layout::Volume).unwrap();
    let mut errors = Vec::new();
    for noise in [file.to_str().unwrap(), "white"] {
        let out = dir.join(if noise == "white" { "white" } else { "file" });
        let args = [
            "--scene", "ao", "--noise", noise, "--size", "64x48", "--frames", "8",
        ];
        errors.push(last_mc(&rendered(&args, &out)));
    }
    // The blue-noise directions converge faster than white noise's.
    assert!(
        errors[0] < errors[1],
        "hemisphere file {} against white {}",
        errors[0],
        errors[1]
    );
}

#[test]
fn a_2d_array_file_renders_as_its_3d_twin() {
    if common::gpu().is_none() {
        return;
    }
    let dir = temp("arrays");
    let ranks = stbn_core::VoidAndClusterBuilder::new(&[32, 32, 8])
        .seed(2)
        .build()
        .unwrap()
        .generate(&mut stbn_core::Silent)
        .unwrap();
    let mask = stbn_io::LoadedMask::scalar(vec![32, 32, 8], stbn_io::Samples::U8(ranks.to_u8()));
    let mut csvs = Vec::new();
    for (name, layout) in [
        ("v.ktx2", stbn_io::Layout::Volume),
        ("a.ktx2", stbn_io::Layout::Array),
        ("a.dds", stbn_io::Layout::Array),
        ("v.dds", stbn_io::Layout::Volume),
    ] {
        let file = dir.join(name);
        if name.ends_with("ktx2") {
            stbn_io::write_ktx2(&file, &mask, layout).unwrap();
            assert_eq!(stbn_io::ktx2_layout(&file).unwrap(), layout);
        } else {
            stbn_io::write_dds(&file, &mask, layout).unwrap();
            assert_eq!(stbn_io::dds_layout(&file).unwrap(), layout);
        }
        let args = [
            "--noise",
            file.to_str().unwrap(),
            "--size",
            "48x40",
            "--frames",
            "12",
        ];
        csvs.push(rendered(&args, &dir.join(format!("out-{name}"))));
    }
    for c in &csvs[1..] {
        assert_eq!(c, &csvs[0]);
    }
}
