//! `plan` on the committed results/paper: seeds a side per env for the paper's gap and a
//! stated one, and `--write`'s sweep: `validate` accepts it and every job it makes has the
//! hash the same job has in experiments/paper.yaml. And `report --claims`.

mod common;
use common::{run, text};
use std::collections::HashMap;

/// key -> hash of `validate FILE --jobs`.
fn hashes(file: &str) -> HashMap<String, String> {
    let o = run(&["validate", file, "--jobs"]);
    assert!(o.status.success(), "{}", text(&o));
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            (f.len() == 3).then(|| (f[1].to_string(), f[2].to_string()))
        })
        .collect()
}

#[test]
fn plan_prints_seeds_for_the_papers_gap_and_ten_percent() {
    let o = run(&["plan", "results/paper", "--pair", "abq:bdq", "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let env = |id: &str| {
        v["envs"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["env"] == id)
            .unwrap_or_else(|| panic!("{id} planned: {v}"))
            .clone()
    };
    // HalfCheetah: the paper's +250.8 against a spread of about 1000 a seed: a count in
    // the hundreds a side, beyond the default --max-seeds 20.
    let hc = env("HalfCheetah-v4");
    assert!(
        (hc["paper"]["gap"].as_f64().unwrap() - 250.8).abs() < 0.1,
        "{hc}"
    );
    assert!(hc["paper"]["seeds"].as_u64().unwrap() > 100, "{hc}");
    assert_eq!(hc["paper"]["within_max"], false, "{hc}");
    assert!(hc["paper"]["power_now"].as_f64().unwrap() < 0.2, "{hc}");
    // The stated gap defaults to 10% of |BDQ|.
    for id in ["HalfCheetah-v4", "Ant-v4", "Humanoid-v4"] {
        let e = env(id);
        let stated = e["stated"]["gap"].as_f64().unwrap();
        assert!(stated > 0.0, "{e}");
        // A count, when there is one, lies inside its range.
        let need = &e["paper"];
        if let (Some(n), Some(lo)) = (need["seeds"].as_u64(), need["range"][0].as_u64()) {
            assert!(lo <= n, "{e}");
            if let Some(hi) = need["range"][1].as_u64() {
                assert!(n <= hi, "{e}");
            }
        }
    }
    // Ant and Humanoid's paper gaps are decidable within 20 seeds a side.
    assert_eq!(env("Ant-v4")["paper"]["within_max"], true);
    assert_eq!(env("Humanoid-v4")["paper"]["within_max"], true);
    // The text form: one row per env with both columns, and the legend.
    let o = run(&["plan", "results/paper", "--relative", "10%"]);
    assert!(o.status.success(), "{}", text(&o));
    let t = text(&o);
    assert!(
        t.contains("| Humanoid-v4 |") && t.contains("Welch t test"),
        "{t}"
    );
    // Refused input: exit 2 and a reason.
    for bad in [
        &["plan", "results/paper", "--pair", "abq"][..],
        &["plan", "results/paper", "--pair", "abq:sac"],
        &["plan", "results/paper", "--relative", "ten"],
        &["plan", "results/paper", "--power", "1.5"],
    ] {
        let o = run(bad);
        assert_eq!(o.status.code(), Some(2), "{bad:?}: {}", text(&o));
    }
}

#[test]
fn plan_writes_a_sweep_validate_accepts_with_the_papers_job_hashes() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("more-seeds.yaml");
    let f = file.to_str().unwrap();
    let o = run(&["plan", "results/paper", "--pair", "abq:bdq", "--write", f]);
    assert!(o.status.success(), "{}", text(&o));
    let written = hashes(f);
    assert!(
        !written.is_empty(),
        "{}",
        std::fs::read_to_string(&file).unwrap()
    );
    // Only ABQ and BDQ, only envs the paper's gap is decidable on within 20 seeds, and
    // only seeds not in results/paper yet.
    for key in written.keys() {
        let parts: Vec<&str> = key.split('/').collect();
        assert!(["abq", "bdq"].contains(&parts[1]), "{key}");
        assert_ne!(parts[0], "HalfCheetah-v4", "{key}");
        assert!(
            !std::path::Path::new("results/paper")
                .join(key)
                .join("summary.json")
                .exists(),
            "{key} is done already"
        );
    }
    // The same job in experiments/paper.yaml (which runs ABQ and BDQ to 10 seeds on
    // Humanoid and 6 on Ant) has the same hash: the same configuration.
    let paper = hashes("experiments/paper.yaml");
    let common: Vec<&String> = written.keys().filter(|k| paper.contains_key(*k)).collect();
    assert!(!common.is_empty(), "{written:?}");
    for k in common {
        assert_eq!(written[k], paper[k], "{k}");
    }
}

#[test]
fn report_claims_reads_every_pair_of_the_papers_order() {
    let o = run(&["report", "results/paper", "--claims"]);
    assert!(o.status.success(), "{}", text(&o));
    let t = text(&o);
    for needle in [
        "**Humanoid-v4**:",
        "ABQ > BDQ: *",
        "Of the paper's",
        "excluded",
    ] {
        assert!(t.contains(needle), "{needle}: {t}");
    }
    // The calibrated intervals are wider at three seeds: some verdict differs from the
    // bootstrap's, and the section says which.
    assert!(t.contains("Verdicts that changed"), "{t}");
}
