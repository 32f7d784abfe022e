//! Replays every Gymnasium trace shipped in tests/data/conformance with the default
//! (exact) tolerance.

use abq_bench::env::replay::{replay_file, Tolerance};
use abq_bench::env::ModelSource;
use std::path::PathBuf;

fn traces(sub: &str) -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/conformance")
        .join(sub);
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.to_string_lossy().ends_with(".json") && !p.ends_with("manifest.json"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_gymnasium_trace_replays_exactly() {
    let files = traces("");
    assert!(
        files.len() >= 18,
        "expected the 18 shipped traces, found {}",
        files.len()
    );
    let bad = check_all(&files);
    assert!(bad.is_empty(), "non-conformant traces:\n{}", bad.join("\n"));
}

fn check_all(files: &[PathBuf]) -> Vec<String> {
    let mut bad = Vec::new();
    for f in files {
        let r = replay_file(f, &ModelSource::Embedded, Tolerance::default()).unwrap();
        assert!(r.steps > 0);
        if !r.conforms() {
            bad.push(format!(
                "{}: first violation at step {:?}, error {:?}",
                r.file, r.first_violation, r.error
            ));
        }
    }
    bad
}

#[test]
fn traces_recorded_with_other_seeds_and_kwargs_replay_exactly() {
    let files = traces("recorded");
    assert!(files.len() >= 7, "found {}", files.len());
    let bad = check_all(&files);
    assert!(bad.is_empty(), "non-conformant traces:\n{}", bad.join("\n"));
}
