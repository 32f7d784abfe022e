//! Replays every Gymnasium trace shipped in tests/data/conformance with the default
//! (exact) tolerance.

use abq_bench::env::conformance::{replay_file, Tolerance};
use abq_bench::env::ModelSource;
use std::path::PathBuf;

fn traces(sub: &str) -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/conformance")
        .join(sub);
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let name = p.to_string_lossy();
            (name.ends_with(".json") || name.ends_with(".json.gz")) && !p.ends_with("manifest.json")
        })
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

/// The 6 traces of ../shared/conformance/box2d, and (in `recorded/`) traces from other
/// seeds and a walking policy made with tools/reference/record_bipedal_traces.py, which reach the
/// end of the course and, in hardcore mode, touch the obstacles (polygon-polygon contacts).
#[cfg(feature = "box2d")]
#[test]
fn every_bipedal_trace_replays_exactly() {
    let shipped = traces("box2d");
    let recorded = traces("box2d/recorded");
    assert!(
        shipped.len() >= 6 && recorded.len() >= 3,
        "expected 6 shipped and 3 recorded BipedalWalker traces, found {} and {}",
        shipped.len(),
        recorded.len()
    );
    let files: Vec<PathBuf> = shipped.into_iter().chain(recorded).collect();
    let mut bad = Vec::new();
    for f in &files {
        let r = replay_file(f, &ModelSource::Embedded, Tolerance::default()).unwrap();
        assert!(r.steps > 0);
        eprintln!(
            "{}: {} steps, max |dev| per field: {:?}",
            r.file,
            r.steps,
            r.fields
                .iter()
                .filter(|(_, s)| s.max_abs > 0.0)
                .map(|(k, s)| (k, s.max_abs, s.first_violation))
                .collect::<Vec<_>>()
        );
        if !r.conforms() {
            bad.push(format!(
                "{}: first violation at step {:?}, error {:?}, fields {:?}",
                r.file,
                r.first_violation,
                r.error,
                r.fields
                    .iter()
                    .filter(|(_, s)| s.first_violation.is_some())
                    .map(|(k, s)| (k, s.max_abs, s.first_violation))
                    .collect::<Vec<_>>()
            ));
        }
    }
    assert!(bad.is_empty(), "non-conformant traces:\n{}", bad.join("\n"));
}
