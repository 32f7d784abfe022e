//! Step budgets (`train_steps`): training stops at exactly N env steps, the episode in
//! progress cut there (as SB3's and CleanRL's `total_timesteps`), through run, resume,
//! status, report, plan and Slurm.

mod common;

use common::{assert_same_results, run, run_into, text, write};

/// Pendulum's episodes are 200 steps: a budget of 500 is two whole episodes and a third
/// cut at 100 steps. HalfCheetah keeps an episode budget beside it.
const SWEEP: &str = "name: steps
seeds: [0, 1]
train_steps: 500
test_episodes: 2
algorithms:
  abq: {kind: abq, trunk: [16], value_hidden: 8, branch_hidden: 8, learning_starts: 100, batch_size: 8, buffer_size: 1000}
  td3: {kind: td3, actor_hidden: [16], critic_hidden: [16], start_steps: 150, batch_size: 8, buffer_size: 1000}
envs:
  - id: Pendulum-v1
";

fn rows(path: &std::path::Path) -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

#[test]
fn a_step_budget_cuts_the_last_episode_and_resumes_to_identical_files() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "steps.yaml", SWEEP);
    let v = run(&["validate", file.to_str().unwrap()]);
    assert_eq!(v.status.code(), Some(0), "{}", text(&v));
    let reference = dir.path().join("reference");
    let o = run_into(&file, &reference, &["--quiet", "--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    for algo in ["abq", "td3"] {
        for seed in [0, 1] {
            let job = reference.join(format!("Pendulum-v1/{algo}/seed-{seed}"));
            let train = rows(&job.join("train.csv"));
            // episode, env_steps, return, length, ...
            let steps: Vec<&str> = train.iter().map(|r| r[1].as_str()).collect();
            let lengths: Vec<&str> = train.iter().map(|r| r[3].as_str()).collect();
            assert_eq!(steps, ["200", "400", "500"], "{algo} seed {seed}");
            assert_eq!(lengths, ["200", "200", "100"], "{algo} seed {seed}");
            let s: serde_json::Value =
                serde_json::from_slice(&std::fs::read(job.join("summary.json")).unwrap()).unwrap();
            assert_eq!(s["env_steps"], 500, "{s}");
            assert_eq!(s["train_episodes"], 3, "{s}");
            assert_eq!(s["test_returns"].as_array().unwrap().len(), 2, "{s}");
            // Test episodes are whole: a step budget bounds training only.
            let test = rows(&job.join("test.csv"));
            assert!(test.iter().all(|r| r[2] == "200"), "{test:?}");
            let cfg = std::fs::read_to_string(job.join("config.yaml")).unwrap();
            assert!(
                cfg.contains("train_steps: 500") && !cfg.contains("train_episodes"),
                "{cfg}"
            );
        }
    }

    // Stopped after every episode (the cut one included) and resumed: the same files.
    let out = dir.path().join("out");
    let mut codes = Vec::new();
    for _ in 0..10 {
        let o = run_into(
            &file,
            &out,
            &["--quiet", "--jobs", "2", "--max-episodes", "1"],
        );
        codes.push(o.status.code());
        if codes.len() == 2 {
            let s = run(&["status", out.to_str().unwrap(), "--json"]);
            assert_eq!(s.status.code(), Some(0), "{}", text(&s));
            let v: serde_json::Value = serde_json::from_slice(&s.stdout).unwrap();
            for j in v["jobs"].as_array().unwrap() {
                assert_eq!(j["state"], "resumable", "{j}");
                assert_eq!(j["train_steps"], 500, "{j}");
                assert_eq!(j["env_steps"], 400, "{j}");
                assert_eq!(j["steps_left"].as_u64().unwrap(), 100 + 2 * 200, "{j}");
            }
            let t = run(&["status", out.to_str().unwrap()]);
            assert!(text(&t).contains("400 of 500 env steps"), "{}", text(&t));
        }
        if o.status.code() == Some(0) {
            break;
        }
        assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    }
    // Three training episodes and two test episodes, one a run: four runs stop, the
    // fifth finishes.
    assert_eq!(codes.len(), 5, "{codes:?}");
    assert_same_results(&reference, &out);
    let t = run(&["status", out.to_str().unwrap()]);
    assert!(text(&t).contains("4 jobs: 4 done"), "{}", text(&t));
    assert!(text(&t).contains("500 of 500 env steps"), "{}", text(&t));

    // The report reads it as any other results folder.
    let r = run(&["report", out.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(0), "{}", text(&r));
    assert!(text(&r).contains("| Pendulum-v1 |"), "{}", text(&r));

    // plan --write keeps the step budget, and validate accepts what it writes.
    let plan_file = dir.path().join("more.yaml");
    let p = run(&[
        "plan",
        out.to_str().unwrap(),
        "--pair",
        "abq:td3",
        "--max-seeds",
        "1000000",
        "--write",
        plan_file.to_str().unwrap(),
    ]);
    assert_eq!(p.status.code(), Some(0), "{}", text(&p));
    if plan_file.exists() {
        let y = std::fs::read_to_string(&plan_file).unwrap();
        assert!(
            y.contains("train_steps: 500") && !y.contains("train_episodes"),
            "{y}"
        );
        let v = run(&["validate", plan_file.to_str().unwrap()]);
        assert_eq!(v.status.code(), Some(0), "{}", text(&v));
    }

    // Slurm: the array's jobs are the sweep's, each run by `run --only`.
    let slurm = run(&[
        "slurm",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(slurm.status.code(), Some(0), "{}", text(&slurm));
    let tsv = std::fs::read_to_string(out.join("slurm/jobs.tsv")).unwrap();
    assert!(tsv.contains("Pendulum-v1/abq/seed-1"), "{tsv}");
}

#[test]
fn both_budgets_or_neither_are_refused_at_their_line() {
    let dir = tempfile::tempdir().unwrap();
    let both = write(
        dir.path(),
        "both.yaml",
        &SWEEP.replace("train_steps: 500", "train_steps: 500\ntrain_episodes: 3"),
    );
    let o = run(&["validate", both.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        text(&o).contains("give one training budget"),
        "{}",
        text(&o)
    );
    let none = write(
        dir.path(),
        "none.yaml",
        &SWEEP.replace("train_steps: 500\n", ""),
    );
    let o = run(&["validate", none.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("train_steps"), "{}", text(&o));
}
