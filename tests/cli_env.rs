//! The `env` and `bench env` commands: exit codes and output.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_abq-bench"))
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run abq-bench")
}

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/conformance")
        .join(name)
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

#[test]
fn env_list_is_the_papers_table_1() {
    let o = run(&["env", "list", "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    let rows: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let get = |id: &str| {
        rows.as_array()
            .unwrap()
            .iter()
            .find(|r| r["id"] == id)
            .unwrap_or_else(|| panic!("{id} missing"))
            .clone()
    };
    for (id, obs, act, size) in [
        ("Pendulum-v1", 3, 1, "2.5e1"),
        ("HalfCheetah-v4", 17, 6, "2.4e8"),
        ("Ant-v4", 27, 8, "1.5e11"),
        ("Humanoid-v4", 376, 17, "5.8e23"),
        ("InvertedPendulum-v4", 4, 1, "2.5e1"),
        ("InvertedDoublePendulum-v4", 11, 1, "2.5e1"),
        ("Reacher-v4", 11, 2, "6.2e2"),
        ("Swimmer-v4", 8, 2, "6.2e2"),
        ("Hopper-v4", 11, 3, "1.6e4"),
        ("Walker2d-v4", 17, 6, "2.4e8"),
        ("Pusher-v4", 23, 7, "6.1e9"),
        ("HumanoidStandup-v4", 376, 17, "5.8e23"),
    ] {
        let r = get(id);
        assert_eq!(r["obs_dim"], obs, "{id}");
        assert_eq!(r["action_dim"], act, "{id}");
        assert_eq!(
            format!("{:.1e}", r["joint_actions"].as_f64().unwrap()),
            size,
            "{id}"
        );
    }
    assert_eq!(get("Humanoid-v4")["time_limit"], 1000);
    assert_eq!(get("Pendulum-v1")["time_limit"], 200);
    assert_eq!(get("Reacher-v4")["time_limit"], 50);
    assert_eq!(get("Pusher-v4")["time_limit"], 100);
    assert_eq!(get("Hopper-v4")["dt"], 0.008);
    // All thirteen with the box2d feature, the twelve others without it.
    let n = rows.as_array().unwrap().len();
    assert_eq!(n, if cfg!(feature = "box2d") { 13 } else { 12 });
    let plain = run(&["env", "list"]);
    assert!(text(&plain).contains("5.8e23"));
    // The longest id keeps its columns apart.
    assert!(
        text(&plain).contains("InvertedDoublePendulum-v4    11"),
        "{}",
        text(&plain)
    );
}

#[test]
fn replay_conforms_and_reports_json() {
    let o = run(&[
        "env",
        "replay",
        "--json",
        data("HalfCheetah-v4_seed0_grid25.json").to_str().unwrap(),
        data("Pendulum-v1_seed1_uniform.json").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(r["conforms"], true);
    assert_eq!(r["traces"][0]["fields"]["qpos"]["max_abs"], 0.0);
    assert_eq!(r["traces"][0]["steps"], 1000);
}

fn tampered(dir: &Path, f: impl FnOnce(&mut serde_json::Value)) -> PathBuf {
    let mut v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(data("Ant-v4_seed0_uniform.json")).unwrap()).unwrap();
    f(&mut v);
    let p = dir.join("trace.json");
    std::fs::write(&p, serde_json::to_vec(&v).unwrap()).unwrap();
    p
}

#[test]
fn a_deviating_trace_exits_1_and_names_the_step() {
    let dir = tempfile::tempdir().unwrap();
    let p = tampered(dir.path(), |v| {
        let q = &mut v["steps"][7]["qvel"][3];
        *q = serde_json::json!(q.as_f64().unwrap() * (1.0 + 1e-15) + 1e-300);
    });
    let o = run(&["env", "replay", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        text(&o).contains("first step over tolerance: 7"),
        "{}",
        text(&o)
    );
    // Loosened tolerance accepts it.
    let o = run(&["env", "replay", "--tolerance", "1e-9", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
}

#[test]
fn unusable_traces_exit_2_naming_file_and_problem() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("nope.json");
    let o = run(&["env", "replay", missing.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("nope.json") && text(&o).contains("cannot read"),
        "{}",
        text(&o)
    );

    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, b"{\"env\": \"Ant-v4\", ").unwrap();
    let o = run(&["env", "replay", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("bad.json") && text(&o).contains("not valid JSON"),
        "{}",
        text(&o)
    );

    let p = tampered(dir.path(), |v| v["env"] = serde_json::json!("Walker-v9"));
    let o = run(&["env", "replay", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("unknown environment 'Walker-v9'"),
        "{}",
        text(&o)
    );

    let p = tampered(dir.path(), |v| {
        v["steps"][3]["action"] = serde_json::json!([0.0, 0.0])
    });
    let o = run(&["env", "replay", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("step 3: action has 2 values, Ant-v4 takes 8"),
        "{}",
        text(&o)
    );
}

#[test]
fn models_override_and_missing_model_dir() {
    let models = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("models");
    let o = run(&[
        "--models",
        models.to_str().unwrap(),
        "env",
        "replay",
        data("Humanoid-v4_seed0_grid25.json").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let o = run(&["--models", "/nonexistent", "env", "list"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("/nonexistent/half_cheetah.xml") && text(&o).contains("file not found"),
        "{}",
        text(&o)
    );
}

#[test]
fn bench_env_json_has_env_and_raw_rates() {
    let o = run(&["bench", "env", "--json", "--steps", "300", "--reps", "1"]);
    assert!(o.status.success(), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = v["envs"].as_array().unwrap();
    assert!(rows.len() >= 4);
    // The machine the figures belong to, and the reference rate they are read against.
    let m = &v["machine"];
    assert!(m["large_sgemm_gflops"].as_f64().unwrap() > 0.0, "{m}");
    assert!(
        m["blas_backend"].as_str().is_some_and(|b| !b.is_empty()),
        "{m}"
    );
    assert!(
        m.get("cpu_model").is_some() && m.get("blas_kernel").is_some(),
        "{m}"
    );
    for r in rows {
        assert!(r["env_steps_per_s"].as_f64().unwrap() > 0.0);
        if r["env"] != "Pendulum-v1" {
            assert!(r["raw_steps_per_s"].as_f64().unwrap() > 0.0, "{r}");
        }
    }
}

#[test]
fn bench_sweep_projects_and_checks_against_a_results_folder() {
    // A finished job of ci.yaml (Pendulum-v1 abq seed 0) with a made-up time: the report
    // must set its projection beside it.
    let dir = tempfile::tempdir().unwrap();
    let job = dir.path().join("Pendulum-v1/abq/seed-0");
    std::fs::create_dir_all(&job).unwrap();
    let summary = serde_json::json!({
        "env": "Pendulum-v1", "algo": "abq", "seed": 0, "train_episodes": 60,
        "env_steps": 12000, "test_returns": [-150.0], "test_mean": -150.0, "test_std": 0.0,
        "wall_seconds": 1000.0, "abq_bench_version": "0.1.0", "mujoco_version": "2.2.2",
        "config_hash": "0"
    });
    std::fs::write(job.join("summary.json"), summary.to_string()).unwrap();
    std::fs::write(
        job.join("test.csv"),
        "episode,return,length\n0,-150.0,200\n",
    )
    .unwrap();
    std::fs::write(
        job.join("train.csv"),
        "episode,env_steps,return,length,exploration,loss,wall_seconds\n",
    )
    .unwrap();
    let results = dir.path().to_str().unwrap();
    let o = run(&[
        "bench",
        "sweep",
        "experiments/ci.yaml",
        "--only",
        "Pendulum-v1/abq/seed-0",
        "--steps",
        "51",
        "--jobs",
        "1",
        "--results",
        results,
        "--json",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(v["machine"]["large_sgemm_gflops"].as_f64().unwrap() > 0.0);
    let pairs = v["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), 1, "{v}");
    assert!(pairs[0]["train_ms_per_step"].as_f64().unwrap() > 0.0);
    assert_eq!(
        pairs[0]["updates_in_window"], 51,
        "one update per step once learning runs"
    );
    let jobs = v["jobs"].as_array().unwrap();
    assert_eq!(jobs[0]["train_steps"], 60 * 200);
    let core_h = v["core_hours"].as_f64().unwrap();
    let s: f64 = jobs.iter().map(|j| j["seconds"].as_f64().unwrap()).sum();
    assert!((core_h * 3600.0 - s).abs() < 1e-6 * s.max(1.0));
    let m = &v["measured"][0];
    assert_eq!(m["job"], "Pendulum-v1/abq/seed-0");
    assert_eq!(m["status"], "done");
    assert_eq!(m["measured_seconds"], 1000.0);
    let p = m["projected_seconds"].as_f64().unwrap();
    assert!((m["error"].as_f64().unwrap() - (p / 1000.0 - 1.0)).abs() < 1e-9);
    // Everything in the folder is done: nothing remains.
    assert_eq!(v["remaining_wall_hours"], 0.0);
    let o = run(&[
        "bench",
        "sweep",
        "experiments/ci.yaml",
        "--only",
        "nothing-matches",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
}
