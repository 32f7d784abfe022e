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

/// The last step's (terminated, truncated) of a trace file.
fn end_flags(path: &std::path::Path) -> (String, bool, bool) {
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap();
    let last = v["steps"].as_array().and_then(|s| s.last()).cloned();
    let last = last.unwrap_or_else(|| panic!("{}: no steps", path.display()));
    let flag = |k: &str| last[k].as_bool().unwrap();
    let id = v["env"].as_str().unwrap().to_string();
    (id, flag("terminated"), flag("truncated"))
}

/// The eight envs of issue 42 have recorded traces (replayed by the test below), with
/// episodes that end both ways where the env can terminate at all.
#[test]
fn the_suites_new_envs_have_terminating_and_truncating_traces() {
    let ends: Vec<(String, bool, bool)> = traces("recorded").iter().map(|p| end_flags(p)).collect();
    // (id, can terminate)
    let expect = [
        ("InvertedPendulum-v4", true),
        ("InvertedDoublePendulum-v4", true),
        ("Reacher-v4", false),
        ("Swimmer-v4", false),
        ("Hopper-v4", true),
        ("Walker2d-v4", true),
        ("Pusher-v4", false),
        ("HumanoidStandup-v4", false),
    ];
    for (id, terminates) in expect {
        let mine: Vec<_> = ends.iter().filter(|e| e.0 == id).collect();
        assert!(mine.len() >= 2, "{id}: {} traces", mine.len());
        assert!(mine.iter().any(|e| e.2), "{id}: no truncating trace");
        assert_eq!(
            mine.iter().any(|e| e.1),
            terminates,
            "{id}: terminating traces"
        );
    }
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
