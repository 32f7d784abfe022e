//! Helpers shared by the CLI tests: running the binary, reading result folders.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// The abq-bench binary under test.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_abq-bench"))
}

/// stdout then stderr, for assertion messages.
pub fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// Writes `body` to `dir/name`.
pub fn write(dir: &Path, name: &str, body: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, body).unwrap();
    p
}

/// `abq-bench ARGS...`
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

/// `abq-bench run FILE --out OUT EXTRA...`
pub fn run_into(file: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run(&args)
}

/// Polls `pred` every 50 ms; panics after `limit`.
pub fn wait_for(pred: impl Fn() -> bool, limit: Duration) {
    let t = Instant::now();
    while !pred() {
        assert!(t.elapsed() < limit, "timed out");
        std::thread::sleep(Duration::from_millis(50)); // poll interval
    }
}

/// Every file under `p`, recursively.
pub fn walk(p: &Path) -> Vec<PathBuf> {
    let mut v = Vec::new();
    if let Ok(rd) = std::fs::read_dir(p) {
        for e in rd.flatten() {
            let q = e.path();
            if q.is_dir() {
                v.extend(walk(&q));
            } else {
                v.push(q);
            }
        }
    }
    v.sort();
    v
}

/// A result file with its wall-clock fields removed: train.csv without its last column
/// (`wall_seconds`), summary.json without `wall_seconds`; other files as they are.
pub fn comparable(path: &Path) -> Vec<u8> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let name = path.file_name().unwrap().to_string_lossy();
    if name == "train.csv" {
        let t = String::from_utf8(bytes).unwrap();
        let lines: Vec<&str> = t.lines().map(|l| l.rsplit_once(',').unwrap().0).collect();
        return lines.join("\n").into_bytes();
    }
    if name == "summary.json" {
        let mut v: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
        v.as_object_mut().unwrap().remove("wall_seconds");
        return v.to_string().into_bytes();
    }
    bytes
}

/// The result files of a finished folder, relative paths, without locks and the sweep
/// index (which say who ran what, not what came out).
pub fn result_files(root: &Path) -> Vec<PathBuf> {
    walk(root)
        .into_iter()
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n != ".lock" && n != "jobs.json"
        })
        .map(|p| p.strip_prefix(root).unwrap().to_path_buf())
        .collect()
}

/// Asserts that two finished results folders hold the same files with the same content
/// (wall-clock fields aside).
pub fn assert_same_results(a: &Path, b: &Path) {
    let (fa, fb) = (result_files(a), result_files(b));
    assert_eq!(
        fa,
        fb,
        "the same files in {} and {}",
        a.display(),
        b.display()
    );
    assert!(!fa.is_empty());
    for f in &fa {
        assert!(
            comparable(&a.join(f)) == comparable(&b.join(f)),
            "{} differs between {} and {}",
            f.display(),
            a.display(),
            b.display()
        );
    }
}
