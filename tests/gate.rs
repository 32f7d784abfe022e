//! The statistical regression gate over synthetic result folders: seeds compared as
//! distributions (disjoint seed sets pass, a shifted distribution fails), the one-seed
//! rule, failed and missing cells, the exact mode, and the baseline file's two forms.

mod common;

use abq_bench::report::{
    baseline_from, check_exact, gate, Baseline, Intervals, NormEntry, Normalization, Verdict,
};
use abq_bench::results::{job_dir, scan, to_csv, write_atomic, Failure, Summary, TestRow};
use common::{run, text};
use std::path::Path;

fn done(root: &Path, env: &str, algo: &str, seed: u64, test_mean: f64) {
    let dir = job_dir(root, env, algo, seed);
    let tests = [TestRow {
        episode: 0,
        ret: test_mean,
        length: 10,
    }];
    write_atomic(&dir.join("test.csv"), &to_csv(&tests)).unwrap();
    write_atomic(
        &dir.join("train.csv"),
        b"episode,env_steps,return,length,exploration,loss,wall_seconds\n",
    )
    .unwrap();
    let s = Summary {
        env: env.into(),
        algo: algo.into(),
        kind: None,
        seed,
        train_episodes: 3,
        env_steps: 30,
        test_returns: vec![test_mean],
        test_mean,
        test_std: 0.0,
        wall_seconds: 1.0,
        abq_bench_version: "0.1.0".into(),
        mujoco_version: "2.2.2".into(),
        blas: None,
        config_hash: "abc".into(),
        other_builds: vec![],
    };
    write_atomic(
        &dir.join("summary.json"),
        &serde_json::to_vec_pretty(&s).unwrap(),
    )
    .unwrap();
}

fn failed(root: &Path, env: &str, algo: &str, seed: u64) {
    let f = Failure {
        env: env.into(),
        algo: algo.into(),
        seed,
        error: "agent: non-finite loss".into(),
        episode: Some(3),
        config_hash: "abc".into(),
    };
    write_atomic(
        &job_dir(root, env, algo, seed).join("failure.json"),
        &serde_json::to_vec(&f).unwrap(),
    )
    .unwrap();
}

/// Random policy at 0 on "Task-v0", so a score is the return over the baseline's mean.
fn norm() -> Normalization {
    Normalization {
        random_command: "test".into(),
        random_policy: "test".into(),
        envs: vec![NormEntry {
            env: "Task-v0".into(),
            random: 0.0,
            random_std: 1.0,
            random_episodes: 10,
            reference: None,
            reference_source: None,
        }],
    }
}

const BASE: [f64; 5] = [100.0, 110.0, 95.0, 105.0, 102.0];

/// A baseline of seeds 0-4 with BASE's means, for algorithms `a` and `b`.
fn baseline() -> Baseline {
    let dir = tempfile::tempdir().unwrap();
    for (seed, m) in BASE.iter().enumerate() {
        done(dir.path(), "Task-v0", "a", seed as u64, *m);
        done(dir.path(), "Task-v0", "b", seed as u64, *m);
    }
    baseline_from(&scan(dir.path()).unwrap())
}

fn judge(results: &[(&str, u64, f64)], delta: f64) -> abq_bench::report::GateReport {
    let dir = tempfile::tempdir().unwrap();
    for (algo, seed, m) in results {
        done(dir.path(), "Task-v0", algo, *seed, *m);
    }
    gate(
        &scan(dir.path()).unwrap(),
        &baseline(),
        &norm(),
        delta,
        &Intervals::default(),
    )
}

#[test]
fn disjoint_seeds_of_the_same_distribution_pass_and_a_shifted_one_fails() {
    // Seeds 10-14 of the same spread for `a`; 30% of the gain lost for `b`.
    let same = [98.0, 107.0, 101.0, 104.0, 96.0];
    let weak: Vec<f64> = same.iter().map(|x| x * 0.7).collect();
    let mut rows = Vec::new();
    for (i, (s, w)) in same.iter().zip(&weak).enumerate() {
        rows.push(("a", 10 + i as u64, *s));
        rows.push(("b", 10 + i as u64, *w));
    }
    let r = judge(&rows, 0.1);
    let a = &r.cells[0];
    let b = &r.cells[1];
    assert_eq!((a.algo.as_str(), b.algo.as_str()), ("a", "b"));
    assert_eq!(a.baseline_seeds, [0, 1, 2, 3, 4]);
    assert_eq!(a.result_seeds, [10, 11, 12, 13, 14]);
    assert_eq!(a.verdict, Verdict::Ok, "{a:?}");
    let [lo, hi] = a.ci95.unwrap();
    assert!(lo < 0.0 && hi > 0.0, "{a:?}");
    assert_eq!(b.verdict, Verdict::Regressed, "{b:?}");
    let d = b.diff.unwrap();
    assert!((-0.35..-0.25).contains(&d), "about -0.3 of the gain: {b:?}");
    assert!(b.ci95.unwrap()[1] < -0.1);
    assert!(r.regressed());
    let t = r.render_table();
    assert!(
        t.contains("REGRESSED") && t.contains("10-14") && t.contains("FAIL"),
        "{t}"
    );
    let v: serde_json::Value = serde_json::from_str(&r.to_json()).unwrap();
    assert_eq!(v["regressed"], true);
    assert_eq!(v["cells"][1]["verdict"], "REGRESSED");
    // The same 30% loss with a minimum effect above it passes: δ decides.
    assert!(!judge(&rows, 0.5).regressed());
}

#[test]
fn the_same_results_pass_with_a_zero_difference() {
    let rows: Vec<(&str, u64, f64)> = BASE
        .iter()
        .enumerate()
        .flat_map(|(s, m)| [("a", s as u64, *m), ("b", s as u64, *m)])
        .collect();
    let r = judge(&rows, 0.0);
    for c in &r.cells {
        assert_eq!(c.diff, Some(0.0), "{c:?}");
        assert_eq!(c.verdict, Verdict::Ok, "{c:?}");
    }
}

#[test]
fn one_seed_a_side_is_judged_by_its_point_difference() {
    let dir = tempfile::tempdir().unwrap();
    done(dir.path(), "Task-v0", "a", 0, 100.0);
    let base = baseline_from(&scan(dir.path()).unwrap());
    let at = |m: f64| {
        let d = tempfile::tempdir().unwrap();
        done(d.path(), "Task-v0", "a", 7, m);
        gate(
            &scan(d.path()).unwrap(),
            &base,
            &norm(),
            0.25,
            &Intervals::default(),
        )
        .cells[0]
            .clone()
    };
    assert_eq!(at(76.0).verdict, Verdict::Ok);
    assert_eq!(at(74.0).verdict, Verdict::Regressed);
    assert_eq!(at(74.0).ci95, None);
    // (A non-finite test mean never reaches the gate: the results scan refuses it.)
}

#[test]
fn failed_missing_and_new_cells() {
    let dir = tempfile::tempdir().unwrap();
    done(dir.path(), "Task-v0", "a", 0, 100.0);
    failed(dir.path(), "Task-v0", "a", 1);
    done(dir.path(), "Task-v0", "c", 0, 5.0);
    let r = gate(
        &scan(dir.path()).unwrap(),
        &baseline(),
        &norm(),
        0.25,
        &Intervals::default(),
    );
    let v: Vec<(&str, Verdict)> = r
        .cells
        .iter()
        .map(|c| (c.algo.as_str(), c.verdict))
        .collect();
    assert_eq!(
        v,
        [
            ("a", Verdict::Failed),
            ("b", Verdict::Missing),
            ("c", Verdict::New)
        ]
    );
    assert!(r.cells[0].error.as_deref().unwrap().contains("non-finite"));
    assert!(r.regressed());
}

#[test]
fn exact_mode_wants_every_bit() {
    let dir = tempfile::tempdir().unwrap();
    for (seed, m) in BASE.iter().enumerate() {
        done(dir.path(), "Task-v0", "a", seed as u64, *m);
    }
    let jobs = scan(dir.path()).unwrap();
    let base = baseline_from(&jobs);
    assert!(!check_exact(&jobs, &base).regressed());
    let nudged = tempfile::tempdir().unwrap();
    for (seed, m) in BASE.iter().enumerate() {
        let m = if seed == 2 {
            f64::from_bits(m.to_bits() + 1)
        } else {
            *m
        };
        done(nudged.path(), "Task-v0", "a", seed as u64, m);
    }
    let r = check_exact(&scan(nudged.path()).unwrap(), &base);
    assert_eq!(r.count(Verdict::Differs), 1);
    assert!(r.regressed());
    assert!(r
        .render_table()
        .contains("exact: the same test mean bit for bit"));
}

#[test]
fn both_baseline_forms_read_and_min_effect_is_checked() {
    let list = "- {env: Task-v0, algo: a, seed: 0, test_mean: 1.5}\n";
    let b = Baseline::parse(list, "b.yaml").unwrap();
    assert_eq!((b.entries.len(), b.min_effect), (1, None));
    let map = format!("min_effect: 0.3\njobs:\n{}", list.replace("- ", "  - "));
    let b = Baseline::parse(&map, "b.yaml").unwrap();
    assert_eq!((b.entries.len(), b.min_effect), (1, Some(0.3)));
    // It round-trips through its own YAML.
    assert_eq!(Baseline::parse(&b.to_yaml(), "again.yaml").unwrap(), b);
    let bad = map.replace("0.3", "-1");
    let e = Baseline::parse(&bad, "b.yaml").unwrap_err().to_string();
    assert!(e.contains("b.yaml") && e.contains("min_effect"), "{e}");
    let e = Baseline::parse("min_effect: 0.3\njbos: []\n", "b.yaml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("b.yaml:") && e.contains("jbos"), "{e}");
}

#[test]
fn the_cli_runs_each_mode_on_the_committed_reproduction() {
    let root = env!("CARGO_MANIFEST_DIR");
    let paper = format!("{root}/results/paper");
    let base = format!("{root}/results/baseline-paper.yaml");
    let o = run(&["check", &paper, "--baseline", &base]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(
        text(&o).contains("95% interval") && text(&o).contains(": pass"),
        "{}",
        text(&o)
    );
    let o = run(&["check", &paper, "--baseline", &base, "--exact"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let o = run(&["check", &paper, "--baseline", &base, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["mode"], "statistical");
    assert_eq!(v["regressed"], false);
    let o = run(&[
        "check",
        &paper,
        "--baseline",
        &base,
        "--exact",
        "--min-effect",
        "0.1",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
}

#[test]
fn the_baseline_files_random_score_is_the_zero() {
    // One seed a side (the point rule): 80 against a baseline of 100 is -0.2 of the gain
    // over a random policy at 0 (passes at δ 0.25), but -0.4 over one at 50 (fails).
    let dir = tempfile::tempdir().unwrap();
    done(dir.path(), "Task-v0", "a", 0, 100.0);
    let mut base = baseline_from(&scan(dir.path()).unwrap());
    let ours = tempfile::tempdir().unwrap();
    done(ours.path(), "Task-v0", "a", 9, 80.0);
    let jobs = scan(ours.path()).unwrap();
    let judge =
        |b: &Baseline| gate(&jobs, b, &norm(), 0.25, &Intervals::default()).cells[0].clone();
    assert_eq!(judge(&base).verdict, Verdict::Ok);
    base.random.insert("Task-v0".into(), 50.0);
    let c = judge(&base);
    assert_eq!((c.verdict, c.random), (Verdict::Regressed, 50.0), "{c:?}");
    assert!((c.diff.unwrap() + 0.4).abs() < 1e-12, "{c:?}");
    // The field round-trips through the file, and a non-finite one is refused.
    let again = Baseline::parse(&base.to_yaml(), "b.yaml").unwrap();
    assert_eq!(again, base);
    let bad = base.to_yaml().replace("Task-v0: 50.0", "Task-v0: .nan");
    let e = Baseline::parse(&bad, "b.yaml").unwrap_err().to_string();
    assert!(e.contains("random.Task-v0"), "{e}");
}

#[test]
fn the_cli_writes_a_baseline_with_its_zero_and_checks_only_the_selected_jobs() {
    let root = tempfile::tempdir().unwrap();
    let (base_dir, ours_dir) = (root.path().join("base"), root.path().join("ours"));
    for (seed, m) in BASE.iter().enumerate() {
        done(&base_dir, "Task-v0", "a", seed as u64, *m);
        done(&base_dir, "Task-v0", "b", seed as u64, *m);
        // Seeds 10-14: `a` as before, `b` at a tenth of its gain.
        done(&ours_dir, "Task-v0", "a", 10 + seed as u64, m + 1.0);
        done(&ours_dir, "Task-v0", "b", 10 + seed as u64, m * 0.1);
    }
    let norm_file = root.path().join("norm.yaml");
    std::fs::write(&norm_file, serde_yaml::to_string(&norm()).unwrap()).unwrap();
    let baseline = root.path().join("baseline.yaml");
    let (b, n, o) = (
        baseline.to_str().unwrap(),
        norm_file.to_str().unwrap(),
        ours_dir.to_str().unwrap(),
    );
    let w = run(&[
        "check",
        base_dir.to_str().unwrap(),
        "--write-baseline",
        b,
        "--normalization",
        n,
        "--min-effect",
        "0.2",
    ]);
    assert_eq!(w.status.code(), Some(0), "{}", text(&w));
    let written = Baseline::load(&baseline).unwrap();
    assert_eq!(written.min_effect, Some(0.2));
    assert_eq!(written.random.get("Task-v0"), Some(&0.0));
    assert_eq!(written.entries.len(), 10);
    let all = run(&["check", o, "--baseline", b]);
    assert_eq!(all.status.code(), Some(1), "{}", text(&all));
    assert!(text(&all).contains("REGRESSED") && text(&all).contains("FAIL"));
    let only_a = run(&["check", o, "--baseline", b, "--only", "Task-v0/a/*"]);
    assert_eq!(only_a.status.code(), Some(0), "{}", text(&only_a));
    assert!(!text(&only_a).contains("Task-v0  b"), "{}", text(&only_a));
    let none = run(&["check", o, "--baseline", b, "--only", "Nothing-v9"]);
    assert_eq!(none.status.code(), Some(2), "{}", text(&none));
    assert!(
        text(&none).contains("no job of the baseline"),
        "{}",
        text(&none)
    );
}
