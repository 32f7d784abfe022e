//! `abq-bench run` / `validate`: exit codes, result files, skip/redo/refuse, determinism,
//! and interruption (SIGINT and SIGKILL) followed by a resume.

mod common;

use common::{bin, run, run_into, text, wait_for, walk, write};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

/// A small but real sweep: tiny networks, a handful of Pendulum episodes.
fn sweep(train: usize, seeds: &str) -> String {
    format!(
        "name: tiny
seeds: {seeds}
train_episodes: {train}
test_episodes: 2
algorithms:
  abq: {{kind: abq, trunk: [32], value_hidden: 16, branch_hidden: 16, learning_starts: 100, batch_size: 16, lr: 1.0e-3}}
  td3: {{kind: td3, actor_hidden: [32], critic_hidden: [32], start_steps: 100, batch_size: 16}}
envs:
  - id: Pendulum-v1
"
    )
}

fn summary(root: &Path, algo: &str, seed: u64) -> serde_json::Value {
    let p = root
        .join("Pendulum-v1")
        .join(algo)
        .join(format!("seed-{seed}"))
        .join("summary.json");
    serde_json::from_slice(&std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())))
        .unwrap()
}

/// train.csv without the wall-clock column (the only field that may differ run to run).
fn curve(root: &Path, algo: &str, seed: u64) -> Vec<String> {
    let p = root
        .join("Pendulum-v1")
        .join(algo)
        .join(format!("seed-{seed}"))
        .join("train.csv");
    std::fs::read_to_string(p)
        .unwrap()
        .lines()
        .map(|l| l.rsplit_once(',').unwrap().0.to_string())
        .collect()
}

#[test]
fn run_writes_results_skips_done_jobs_and_refuses_other_configs() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "tiny.yaml", &sweep(3, "[0]"));
    let out = dir.path().join("out");
    let o = run_into(&file, &out, &["--quiet"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    for algo in ["abq", "td3"] {
        let s = summary(&out, algo, 0);
        assert_eq!(s["train_episodes"], 3);
        // Which matrix-product backend made it (the default build: OpenBLAS).
        let blas = s["blas"].as_str().unwrap_or_default();
        let expect = if cfg!(feature = "xsmm") {
            "libxsmm"
        } else if cfg!(feature = "mkl") {
            "mkl"
        } else {
            "openblas"
        };
        assert!(blas.starts_with(expect), "blas = {blas:?}");
        assert_eq!(s["env_steps"], 600);
        assert_eq!(s["test_returns"].as_array().unwrap().len(), 2);
        assert_eq!(s["mujoco_version"], "2.2.2");
        let c = curve(&out, algo, 0);
        assert_eq!(c.len(), 4, "header + 3 episodes");
        assert_eq!(
            c[0],
            "episode,env_steps,return,length,exploration,loss,mean_q"
        );
        let job = out.join("Pendulum-v1").join(algo).join("seed-0");
        assert!(job.join("config.yaml").exists() && job.join("test.csv").exists());
    }
    let before = std::fs::read(out.join("Pendulum-v1/abq/seed-0/summary.json")).unwrap();

    // Same config: everything is skipped and nothing is rewritten.
    let o = run_into(&file, &out, &["--quiet"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("0 done, 2 skipped"), "{}", text(&o));
    assert_eq!(
        std::fs::read(out.join("Pendulum-v1/abq/seed-0/summary.json")).unwrap(),
        before
    );

    // Another config into the same folder: refused with exit 2, then --force redoes it.
    let other = write(
        dir.path(),
        "other.yaml",
        &sweep(3, "[0]").replace("lr: 1.0e-3", "lr: 2.0e-3"),
    );
    let o = run_into(&other, &out, &["--quiet"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        text(&o).contains("abq/seed-0: made by a different config"),
        "{}",
        text(&o)
    );
    assert_eq!(
        std::fs::read(out.join("Pendulum-v1/abq/seed-0/summary.json")).unwrap(),
        before,
        "refusal must not touch results"
    );
    let o = run_into(&other, &out, &["--quiet", "--force", "--only", "abq"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("1 done"), "{}", text(&o));
}

#[test]
fn results_depend_only_on_config_and_seed() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "tiny.yaml", &sweep(3, "[0, 1]"));
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    let o = run_into(&file, &a, &["--quiet", "--jobs", "1"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let o = run_into(&file, &b, &["--quiet", "--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    for algo in ["abq", "td3"] {
        for seed in [0, 1] {
            assert_eq!(
                summary(&a, algo, seed)["test_returns"],
                summary(&b, algo, seed)["test_returns"],
                "{algo} seed {seed}"
            );
            assert_eq!(
                curve(&a, algo, seed),
                curve(&b, algo, seed),
                "{algo} seed {seed}"
            );
        }
        assert_ne!(
            summary(&a, algo, 0)["test_returns"],
            summary(&a, algo, 1)["test_returns"],
            "seeds must differ"
        );
    }
}

#[test]
fn bad_experiment_files_exit_2_with_file_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(
        dir.path(),
        "bad.yaml",
        &sweep(3, "[0]").replace("batch_size: 16, lr", "batch_sise: 16, lr"),
    );
    for cmd in ["validate", "run"] {
        let o = run(&[
            cmd,
            file.to_str().unwrap(),
            "--out",
            dir.path().join("o").to_str().unwrap(),
        ]
        .iter()
        .copied()
        .take(if cmd == "run" { 4 } else { 2 })
        .collect::<Vec<_>>());
        assert_eq!(o.status.code(), Some(2), "{}", text(&o));
        let t = text(&o);
        assert!(t.contains("bad.yaml:6:") && t.contains("batch_sise"), "{t}");
    }
    assert!(
        !dir.path().join("o").exists(),
        "nothing is written for a bad file"
    );
    let file = write(dir.path(), "zero.yaml", &sweep(0, "[0]"));
    let o = run(&["validate", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("zero.yaml:3:") && text(&o).contains("train_episodes"),
        "{}",
        text(&o)
    );
    let file = write(
        dir.path(),
        "env.yaml",
        &sweep(3, "[0]").replace("Pendulum-v1", "Pendulum-v0"),
    );
    let o = run(&["validate", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("unknown environment 'Pendulum-v0'"),
        "{}",
        text(&o)
    );
    let o = run(&[
        "validate",
        dir.path().join("missing.yaml").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("missing.yaml: cannot read"),
        "{}",
        text(&o)
    );
    let o = run(&[
        "validate",
        concat!(env!("CARGO_MANIFEST_DIR"), "/experiments/paper.yaml"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
}

#[test]
fn nan_in_training_fails_the_job_and_the_sweep_goes_on() {
    let dir = tempfile::tempdir().unwrap();
    let body = sweep(2, "[0]").replace("lr: 1.0e-3}", "lr: 1.0e+30, grad_clip_norm: null}");
    let file = write(dir.path(), "nan.yaml", &body);
    let out = dir.path().join("out");
    let o = run_into(&file, &out, &["--quiet"]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    let f: serde_json::Value = serde_json::from_slice(
        &std::fs::read(out.join("Pendulum-v1/abq/seed-0/failure.json")).unwrap(),
    )
    .unwrap();
    assert!(f["error"].as_str().unwrap().contains("non-finite"), "{f}");
    assert!(!out.join("Pendulum-v1/abq/seed-0/summary.json").exists());
    // The other job of the sweep finished.
    assert_eq!(summary(&out, "td3", 0)["train_episodes"], 2);
}

/// Every result file parses and no CSV row is torn. `after_kill`: a writer killed mid-write
/// may leave its hidden temp file (never read as a result; the redo removes it).
fn all_files_consistent(root: &Path, after_kill: bool) {
    for e in walk(root) {
        let name = e.file_name().unwrap().to_string_lossy().to_string();
        if name.ends_with(".tmp") {
            assert!(
                after_kill && name.starts_with('.'),
                "temp file left: {}",
                e.display()
            );
            continue;
        }
        if name.ends_with(".json") {
            serde_json::from_slice::<serde_json::Value>(&std::fs::read(&e).unwrap())
                .unwrap_or_else(|x| panic!("{}: {x}", e.display()));
        }
        if name == "train.csv" {
            let t = std::fs::read_to_string(&e).unwrap();
            let cols = t.lines().next().unwrap().split(',').count();
            assert!(t.ends_with('\n'), "torn file {}", e.display());
            for l in t.lines() {
                assert_eq!(
                    l.split(',').count(),
                    cols,
                    "torn row in {}: {l}",
                    e.display()
                );
            }
        }
    }
}

fn interrupted_then_resumed(signal: &str) {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "tiny.yaml", &sweep(40, "[0, 1, 2]"));
    let (full, cut) = (dir.path().join("full"), dir.path().join("cut"));
    let o = run_into(&file, &full, &["--quiet", "--jobs", "1"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));

    let mut child = bin()
        .args([
            "run",
            file.to_str().unwrap(),
            "--out",
            cut.to_str().unwrap(),
            "--quiet",
            "--jobs",
            "1",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // Interrupt after the first job is done and while a later one runs.
    wait_for(
        || {
            cut.join("Pendulum-v1/abq/seed-0/summary.json").exists()
                && cut.join("Pendulum-v1/abq/seed-1/config.yaml").exists()
        },
        Duration::from_secs(600),
    );
    let st = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
    let status = child.wait().unwrap();
    if signal == "-INT" {
        assert_eq!(status.code(), Some(130), "Ctrl-C exits 130");
    } else {
        assert!(status.code().is_none(), "killed by a signal");
    }
    all_files_consistent(&cut, signal == "-KILL");
    let done = walk(&cut)
        .iter()
        .filter(|p| p.ends_with("summary.json"))
        .count();
    assert!((1..6).contains(&done), "{done} jobs done at the interrupt");

    let o = run_into(&file, &cut, &["--quiet", "--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(
        text(&o).contains(&format!("{} skipped", done)),
        "{}",
        text(&o)
    );
    all_files_consistent(&cut, false);
    for algo in ["abq", "td3"] {
        for seed in 0..3 {
            assert_eq!(
                summary(&full, algo, seed)["test_returns"],
                summary(&cut, algo, seed)["test_returns"],
                "{algo} {seed}"
            );
            assert_eq!(
                curve(&full, algo, seed),
                curve(&cut, algo, seed),
                "no duplicate or torn rows: {algo} {seed}"
            );
        }
    }
}

#[test]
fn ctrl_c_stops_cleanly_and_a_rerun_finishes_the_same_results() {
    interrupted_then_resumed("-INT");
}

#[test]
fn kill_9_loses_only_unfinished_jobs() {
    interrupted_then_resumed("-KILL");
}
