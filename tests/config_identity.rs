//! A job's identity is the hash of its config: results folders and checkpoints carry it,
//! and `run` refuses a folder whose hash differs. These tests fail when a change to the
//! code moves any existing hash (CONTRIBUTING.md, "Config identity").

use abq_bench::sweep::Sweep;
use std::collections::BTreeMap;
use std::path::Path;

/// (file, job key) -> hash, as committed.
fn committed() -> BTreeMap<(String, String), String> {
    let text = std::fs::read_to_string("tests/data/config-hashes.tsv").unwrap();
    text.lines()
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            ((f[0].to_string(), f[1].to_string()), f[2].to_string())
        })
        .collect()
}

#[test]
fn every_job_of_the_experiment_files_keeps_its_hash() {
    let want = committed();
    let mut files: Vec<String> = std::fs::read_dir("experiments")
        .unwrap()
        .map(|e| e.unwrap().path().display().to_string())
        .filter(|p| p.ends_with(".yaml"))
        .collect();
    files.push("tests/data/every-kind.yaml".into());
    let mut got = BTreeMap::new();
    for f in &files {
        let sweep = Sweep::load(Path::new(f)).unwrap();
        for j in &sweep.jobs {
            got.insert((f.clone(), j.key()), j.hash());
        }
    }
    let mut wrong = Vec::new();
    for (k, h) in &want {
        match got.get(k) {
            Some(g) if g == h => {}
            Some(g) => wrong.push(format!("{} {}: {h} became {g}", k.0, k.1)),
            None => wrong.push(format!("{} {}: no longer in the file", k.0, k.1)),
        }
    }
    for (k, h) in got.iter().filter(|(k, _)| !want.contains_key(*k)) {
        wrong.push(format!(
            "{} {}: a new job; add its line to tests/data/config-hashes.tsv: {}\t{}\t{h}",
            k.0, k.1, k.0, k.1
        ));
    }
    assert!(
        wrong.is_empty(),
        "config hashes moved (every result and checkpoint of these jobs would be refused; a new key must be left out of the JSON at its old default):\n{}",
        wrong.join("\n")
    );
}

#[test]
fn committed_results_carry_the_hash_of_their_experiment_file() {
    for (file, root) in [
        ("experiments/paper.yaml", "results/paper"),
        ("experiments/decqn.yaml", "results/decqn"),
    ] {
        let sweep = Sweep::load(Path::new(file)).unwrap();
        let mut seen = 0;
        for j in &sweep.jobs {
            let summary = Path::new(root).join(j.key()).join("summary.json");
            let Ok(text) = std::fs::read_to_string(&summary) else {
                continue;
            };
            let v: serde_json::Value = serde_json::from_str(&text).unwrap();
            assert_eq!(v["config_hash"], j.hash(), "{}", summary.display());
            seen += 1;
        }
        assert!(seen > 0, "no finished job under {root}");
    }
}
