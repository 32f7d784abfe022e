//! `abq-bench report` and `abq-bench check` on a real (tiny) sweep: table, plots,
//! baseline round trip, regression exit codes, unusable input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_abq-bench"))
        .args(args)
        .output()
        .unwrap()
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

fn tiny_results(dir: &Path) -> PathBuf {
    let file = dir.join("tiny.yaml");
    std::fs::write(
        &file,
        "name: tiny
seeds: [0, 1]
train_episodes: 3
test_episodes: 2
algorithms:
  abq: {kind: abq, trunk: [32], value_hidden: 16, branch_hidden: 16, learning_starts: 100, batch_size: 16}
  ddpg: {kind: ddpg, actor_hidden: [32], critic_hidden: [32], start_steps: 100, batch_size: 16}
envs:
  - id: Pendulum-v1
",
    )
    .unwrap();
    let out = dir.join("out");
    let o = run(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    out
}

#[test]
fn report_prints_table_2_and_writes_plots() {
    let dir = tempfile::tempdir().unwrap();
    let out = tiny_results(dir.path());
    let plots = dir.path().join("plots");
    let o = run(&[
        "report",
        out.to_str().unwrap(),
        "--plots",
        plots.to_str().unwrap(),
        "--paper",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let t = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(t.contains("| Environment | ABQ"), "{t}");
    assert!(t.contains("| Pendulum-v1 |"), "{t}");
    assert!(
        t.contains("ABQ (paper)"),
        "--paper adds the published columns: {t}"
    );
    for f in ["Pendulum-v1.png", "Pendulum-v1_steps.png"] {
        let bytes = std::fs::read(plots.join(f)).unwrap();
        assert!(bytes.len() > 10_000 && bytes.starts_with(b"\x89PNG"), "{f}");
    }
    // Per-env plots and, with both columns finished on a normalised env, the aggregates.
    for f in [
        "aggregate_iqm_steps.png",
        "aggregate_estimates.png",
        "probability_of_improvement.png",
        "performance_profile.png",
    ] {
        assert!(plots.join(f).is_file(), "{f}: {}", text(&o));
    }
    assert!(
        t.contains("| Normalised score | IQM | Mean | Median | Optimality gap |"),
        "{t}"
    );
    assert!(t.contains("| ABQ > DDPG | "), "{t}");
    assert!(t.lines().last().unwrap().starts_with("Reading: "), "{t}");
    let o = run(&["report", out.to_str().unwrap(), "--format", "json"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["rows"][0]["env"], "Pendulum-v1");
    assert_eq!(v["algos"][0]["kind"], "abq");
    assert_eq!(v["aggregate"]["envs"][0], "Pendulum-v1");
    assert!(
        v["aggregate"]["algos"][1]["iqm"]["ci95"][0].is_number(),
        "{v}"
    );
    assert!(
        v["improvement"][0]["probability"]["value"].is_number(),
        "{v}"
    );
    // The runner records each job's kind in its summary.
    let summary: serde_json::Value = serde_json::from_slice(
        &std::fs::read(out.join("Pendulum-v1/ddpg/seed-0/summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(summary["kind"], "ddpg");
    for fmt in ["csv", "latex"] {
        let o = run(&["report", out.to_str().unwrap(), "--format", fmt]);
        assert_eq!(o.status.code(), Some(0), "{fmt}: {}", text(&o));
    }
}

#[test]
fn random_score_writes_the_normalisation_that_report_reads() {
    let dir = tempfile::tempdir().unwrap();
    let out = tiny_results(dir.path());
    let norm = dir.path().join("normalization.yaml");
    let committed = concat!(env!("CARGO_MANIFEST_DIR"), "/results/normalization.yaml");
    std::fs::copy(committed, &norm).unwrap();
    let args = [
        "env",
        "random-score",
        "--env",
        "Pendulum-v1",
        "--episodes",
        "3",
        "--seed",
        "5",
        "--write",
        norm.to_str().unwrap(),
    ];
    let o = run(&args);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let yaml = std::fs::read_to_string(&norm).unwrap();
    assert!(
        yaml.contains("random_command: abq-bench env random-score --episodes 3 --seed 5 --env Pendulum-v1 --write"),
        "{yaml}"
    );
    // Pendulum's random score is re-measured (3 episodes); its reference and the other
    // envs are kept.
    assert!(
        yaml.contains("random_episodes: 3") && yaml.contains("reference: -152.0"),
        "{yaml}"
    );
    assert!(yaml.contains("env: Humanoid-v4"), "{yaml}");
    assert_eq!(run(&args).stdout, o.stdout, "reproducible");
    let o = run(&[
        "report",
        out.to_str().unwrap(),
        "--format",
        "json",
        "--normalization",
        norm.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["rows"][0]["normalization"]["random_episodes"], 3);
    // A broken normalisation file is unusable input: exit 2 naming it.
    std::fs::write(&norm, "random_command: x\nenvs: 3\n").unwrap();
    let o = run(&[
        "report",
        out.to_str().unwrap(),
        "--normalization",
        norm.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("normalization.yaml"), "{}", text(&o));
}

#[test]
fn check_passes_on_its_own_baseline_and_fails_on_a_higher_one() {
    let dir = tempfile::tempdir().unwrap();
    let out = tiny_results(dir.path());
    let base = dir.path().join("baseline.yaml");
    let o = run(&[
        "check",
        out.to_str().unwrap(),
        "--write-baseline",
        base.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let o = run(&[
        "check",
        out.to_str().unwrap(),
        "--baseline",
        base.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    // The statistical gate judges the two cells (two seeds each); --exact the four jobs.
    assert!(text(&o).contains("2 cells: 2 ok"), "{}", text(&o));
    let o = run(&[
        "check",
        out.to_str().unwrap(),
        "--baseline",
        base.to_str().unwrap(),
        "--exact",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("4 jobs: 4 ok"), "{}", text(&o));

    // Raise both seeds of the first cell far above what the run reached: a regression,
    // exit 1. (One seed of two raised is not: resampling may draw the other twice.)
    let yaml = std::fs::read_to_string(&base).unwrap();
    let mut lines: Vec<String> = yaml.lines().map(String::from).collect();
    let means: Vec<usize> = (0..lines.len())
        .filter(|&i| lines[i].trim_start().starts_with("test_mean:"))
        .collect();
    assert!(lines[means[0] - 2].contains("algo: abq") && lines[means[1] - 2].contains("algo: abq"));
    for &i in &means[..2] {
        lines[i] = "  test_mean: 5000.0".into();
    }
    let high = dir.path().join("high.yaml");
    std::fs::write(&high, lines.join("\n") + "\n").unwrap();
    let o = run(&[
        "check",
        out.to_str().unwrap(),
        "--baseline",
        high.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        text(&o).contains("REGRESSED") || text(&o).contains("regressed"),
        "{}",
        text(&o)
    );

    // Unusable input: exit 2 naming the file (and line for YAML).
    let bad = dir.path().join("bad.yaml");
    std::fs::write(
        &bad,
        "- env: Pendulum-v1\n  algo: abq\n  seed: 0\n  tset_mean: 1.0\n",
    )
    .unwrap();
    let o = run(&[
        "check",
        out.to_str().unwrap(),
        "--baseline",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        text(&o).contains("bad.yaml:") && text(&o).contains("tset_mean"),
        "{}",
        text(&o)
    );
    let o = run(&[
        "check",
        out.to_str().unwrap(),
        "--baseline",
        base.to_str().unwrap(),
        "--rel-tol",
        "-1",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
}

#[test]
fn corrupt_or_missing_results_exit_2_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = tiny_results(dir.path());
    let summary = out.join("Pendulum-v1/abq/seed-1/summary.json");
    std::fs::write(&summary, b"{\"env\": \"Pendulum-v1\", \"algo\"").unwrap();
    let o = run(&["report", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("seed-1/summary.json"), "{}", text(&o));
    let o = run(&["report", dir.path().join("nothing").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    // A run into the corrupt folder refuses rather than overwriting silently.
    let o = run(&[
        "run",
        dir.path().join("tiny.yaml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("summary.json"), "{}", text(&o));
}

#[test]
fn report_puts_two_result_folders_side_by_side_and_refuses_a_job_in_both() {
    let dir = tempfile::tempdir().unwrap();
    let paper = tiny_results(dir.path());
    let file = dir.path().join("dq.yaml");
    std::fs::write(
        &file,
        "name: dq
seeds: [0, 1]
train_episodes: 3
test_episodes: 2
algorithms:
  decqn: {kind: decqn, hidden: [32], learning_starts: 100, batch_size: 16}
envs:
  - id: Pendulum-v1
",
    )
    .unwrap();
    let dq = dir.path().join("dq");
    let o = run(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        dq.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let o = run(&[
        "report",
        paper.to_str().unwrap(),
        dq.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let kinds: Vec<&str> = v["algos"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a["kind"].as_str().unwrap())
        .collect();
    assert_eq!(kinds, ["abq", "ddpg", "decqn"], "{v}");
    assert_eq!(
        v["rows"].as_array().unwrap().len(),
        1,
        "one row per env: {v}"
    );
    let o = run(&["report", paper.to_str().unwrap(), dq.to_str().unwrap()]);
    let t = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(t.contains("| Environment | ABQ | DDPG | DecQN"), "{t}");
    // --paper adds the paper's columns of its own four kinds only.
    let o = run(&[
        "report",
        paper.to_str().unwrap(),
        dq.to_str().unwrap(),
        "--paper",
    ]);
    let t = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(t.contains("| DDPG (paper) | DecQN |"), "{t}");
    assert!(!t.contains("DecQN (paper)"), "{t}");
    // The same folder twice: every job is in both.
    let o = run(&["report", paper.to_str().unwrap(), paper.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let t = text(&o);
    assert!(
        t.contains("Pendulum-v1/abq/seed-0 is in both") && t.contains("algorithm names differ"),
        "{t}"
    );
}

#[test]
fn report_reads_out_a_named_pair_and_refuses_a_pair_it_does_not_have() {
    let dir = tempfile::tempdir().unwrap();
    let out = tiny_results(dir.path());
    let d = out.to_str().unwrap();
    let o = run(&["report", d, "--pair", "abq:ddpg", "--readings"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let t = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(t.starts_with("**ABQ against DDPG**"), "{t}");
    assert!(t.contains("- **Pendulum-v1** (2 v 2 seeds): "), "{t}");
    assert!(t.contains("- **Over envs**: "), "{t}");
    // The markdown table compares the pair asked for.
    let o = run(&["report", d, "--pair", "abq:ddpg"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("| ABQ vs DDPG | ABQ − DDPG |"));
    for (pair, says) in [
        ("abq:sac", "--pair abq:sac: no algorithm sac in"),
        ("abq", "expected X:Y"),
        ("ddpg:ddpg", "a column against itself"),
    ] {
        let o = run(&["report", d, "--pair", pair]);
        assert_eq!(o.status.code(), Some(2), "{pair}: {}", text(&o));
        assert!(text(&o).contains(says), "{pair}: {}", text(&o));
        assert!(o.stdout.is_empty(), "{pair}: nothing printed on stdout");
    }
    let o = run(&["report", d, "--claims", "--readings"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
}
