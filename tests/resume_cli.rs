//! `generate --checkpoint` and `stbn resume`: a run killed with SIGKILL while it
//! works continues from its last checkpoint to the bytes of a run that was never stopped,
//! for void and cluster and for swap optimization; bad checkpoints are refused in one line.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{assert_refused, ok, outputs, stbn, temp};

/// Starts `stbn args` in `dir` and SIGKILLs it as soon as `ckpt` has held two states (each
/// write is a new file: a new inode); returns whether it was killed before finishing.
#[cfg(unix)]
fn killed_after_two_checkpoints(dir: &Path, args: &[&str], ckpt: &str) -> bool {
    use std::os::unix::fs::MetadataExt;
    let mut child = Command::new(env!("CARGO_BIN_EXE_stbn"))
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let mut states = Vec::new();
    loop {
        if child.try_wait().unwrap().is_some() {
            return false;
        }
        if let Ok(m) = std::fs::metadata(dir.join(ckpt))
            && m.len() > 1024
            && !states.contains(&m.ino())
        {
            states.push(m.ino());
        }
        if states.len() >= 2 {
            child.kill().unwrap();
            child.wait().unwrap();
            return true;
        }
        assert!(start.elapsed() < Duration::from_secs(60), "no state saved");
        std::thread::sleep(Duration::from_millis(5));
    }
}

#[cfg(unix)]
#[test]
fn a_killed_run_resumes_to_the_same_bytes() {
    let dir = temp("killed");
    let runs: [(&str, &[&str]); 2] = [
        ("stbn", &["--size", "256x256x16"]),
        ("vec2", &["--size", "32x32x16", "--swaps", "300000"]),
    ];
    for (kind, extra) in runs {
        let mut whole = vec!["generate", "--kind", kind, "-q", "--no-report", "--out"];
        whole.push("whole");
        whole.extend_from_slice(extra);
        let o = stbn(&whole, &dir);
        ok(&o);

        let mut part = vec!["generate", "--kind", kind, "-q", "--no-report", "--out"];
        part.extend_from_slice(&["part", "--checkpoint", "run.ckpt", "--checkpoint-every"]);
        part.push("50ms");
        part.extend_from_slice(extra);
        assert!(
            killed_after_two_checkpoints(&dir, &part, "run.ckpt"),
            "{kind}: finished before it could be killed"
        );
        assert!(
            !dir.join("part").exists(),
            "{kind}: a killed run wrote output"
        );

        let o = stbn(&["resume", "run.ckpt"], &dir);
        let said = String::from_utf8_lossy(&o.stdout);
        ok(&o);
        let line = said.lines().next().unwrap_or_default();
        let done: u64 = line
            .split(": ")
            .nth(1)
            .and_then(|t| t.split(' ').next())
            .and_then(|t| t.parse().ok())
            .unwrap_or_else(|| panic!("{kind}: {line}"));
        assert!(done > 0, "{kind}: resumed from nothing: {line}");
        eprintln!("{kind}: {line}");
        assert!(
            outputs(&dir.join("part")) == outputs(&dir.join("whole")),
            "{kind}: the resumed run wrote other bytes"
        );
        assert!(
            !dir.join("run.ckpt").exists(),
            "{kind}: checkpoint left after success"
        );
        std::fs::remove_dir_all(dir.join("part")).unwrap();
        std::fs::remove_dir_all(dir.join("whole")).unwrap();
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_checkpoints_and_arguments_are_refused() {
    let dir = temp("refused");
    std::fs::write(dir.join("junk.ckpt"), b"not a checkpoint at all").unwrap();
    std::fs::write(dir.join("empty.ckpt"), b"").unwrap();
    assert_refused(&["resume", "junk.ckpt"], "is not an stbn checkpoint", &dir);
    assert_refused(&["resume", "empty.ckpt"], "is not an stbn checkpoint", &dir);
    assert_refused(&["resume", "missing.ckpt"], "missing.ckpt", &dir);
    assert_refused(
        &[
            "generate",
            "--kind",
            "white",
            "--checkpoint",
            "a.ckpt",
            "--out",
            "never",
        ],
        "only void and cluster",
        &dir,
    );
    assert_refused(
        &[
            "generate",
            "--checkpoint",
            "no/such/dir/a.ckpt",
            "--out",
            "never",
        ],
        "--checkpoint",
        &dir,
    );
    assert_refused(
        &[
            "generate",
            "--checkpoint",
            "a.ckpt",
            "--checkpoint-every",
            "soon",
            "--out",
            "never",
        ],
        "expected a duration",
        &dir,
    );
    // A finished run removes its checkpoint.
    let o = stbn(
        &[
            "generate",
            "--size",
            "16x16x4",
            "-q",
            "--no-report",
            "--out",
            "made",
            "--checkpoint",
            "keep.ckpt",
        ],
        &dir,
    );
    ok(&o);
    assert!(!dir.join("keep.ckpt").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
