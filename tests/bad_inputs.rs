//! The bad-input corpus (tests/bad_inputs/cases.txt over the files in tests/bad_inputs/files):
//! every case exits with its code and one line naming what is wrong, never panics, and writes
//! nothing. docs/reliability.md tables the cases.

mod common;

use std::path::Path;

use common::{listing, stbn, temp};

/// (exit code, message fragment, arguments) of every case.
fn cases() -> Vec<(i32, String, Vec<String>)> {
    let text = include_str!("bad_inputs/cases.txt");
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            let mut parts = l.splitn(3, '|').map(str::trim);
            let code = parts.next().unwrap().parse().expect("an exit code");
            let fragment = parts.next().expect("a fragment").to_string();
            let args = parts
                .next()
                .expect("arguments")
                .split_whitespace()
                .map(String::from)
                .collect();
            (code, fragment, args)
        })
        .collect()
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dst = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &dst);
        } else {
            std::fs::copy(e.path(), dst).unwrap();
        }
    }
}

#[test]
fn every_bad_input_is_one_line_with_its_exit_code_and_writes_nothing() {
    let dir = temp("corpus");
    copy_dir(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/bad_inputs/files"),
        &dir,
    );
    std::fs::create_dir_all(dir.join("empty_dir")).unwrap();
    let before = listing(&dir);
    let cases = cases();
    assert!(cases.len() >= 40, "{} cases", cases.len());
    let mut failures = Vec::new();
    for (code, fragment, args) in &cases {
        let args: Vec<&str> = args
            .iter()
            .map(|a| if a == "OUT" { "out-never" } else { a.as_str() })
            .collect();
        let o = stbn(&args, &dir);
        let err = String::from_utf8_lossy(&o.stderr).to_string();
        let lines = err.trim_end().lines().count();
        let ok = o.status.code() == Some(*code)
            && err.contains(fragment.as_str())
            && lines == 1
            && !err.contains("panicked")
            && !dir.join("out-never").exists();
        if !ok {
            failures.push(format!(
                "{args:?}: exit {:?} (want {code}), {lines} line(s), want '{fragment}' in: {err}",
                o.status.code()
            ));
        }
        let _ = std::fs::remove_dir_all(dir.join("out-never"));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // Nothing was written anywhere else either (no stray temporary or partial files).
    assert_eq!(listing(&dir), before);
    std::fs::remove_dir_all(&dir).unwrap();
}
