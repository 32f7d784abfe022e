//! Bad input refused up front, as classes: each case runs the binary and asserts the exit
//! code, a message naming the cause and the place, and that an earlier result is intact.

mod common;

use common::{run, text, walk, write};
use std::path::Path;

const GOOD: &str = "name: hard
seeds: [0]
train_episodes: 2
test_episodes: 1
algorithms:
  abq: {kind: abq, trunk: [8], value_hidden: 4, branch_hidden: 4, learning_starts: 50, batch_size: 4, buffer_size: 500}
envs:
  - id: Pendulum-v1
";

fn snapshot(root: &Path) -> Vec<(String, Vec<u8>)> {
    walk(root)
        .into_iter()
        .map(|p| (p.display().to_string(), std::fs::read(&p).unwrap()))
        .collect()
}

#[test]
fn bad_sweeps_exit_2_naming_cause_and_place_and_change_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let good = write(dir.path(), "good.yaml", GOOD);
    let o = run(&[
        "run",
        good.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let before = snapshot(&out);
    // (what is changed in GOOD, the words the message must hold)
    let cases: &[(&str, &str, &[&str])] = &[
        // Duplicate keys: an error with both lines, never last-one-wins.
        (
            "  abq: {kind: abq, trunk",
            "  abq: {kind: bdq}\n  abq: {kind: abq, trunk",
            &["bad.yaml:6:", "'abq' is given twice", "lines 6 and 7"],
        ),
        (
            "learning_starts: 50",
            "learning_starts: 50, batch_size: 8",
            &["bad.yaml:6:", "'batch_size' is given twice", "line 6"],
        ),
        // Sizes no machine has: refused with the key and the figure, before running.
        (
            "buffer_size: 500",
            "buffer_size: 900000000000",
            &[
                "bad.yaml:6:",
                "algorithms.abq.buffer_size",
                "needs about",
                "this machine has",
            ],
        ),
        (
            "trunk: [8]",
            "trunk: [9000000000]",
            &["bad.yaml:6:", "algorithms.abq.trunk", "needs about"],
        ),
        // A sweep name that is a path would write outside results/.
        (
            "name: hard",
            "name: ../../etc",
            &["bad.yaml:1:", "name:", "plain folder name"],
        ),
        (
            "name: hard",
            "name: /tmp/x",
            &["bad.yaml:1:", "plain folder name"],
        ),
    ];
    for (from, to, words) in cases {
        let body = GOOD.replacen(from, to, 1);
        assert_ne!(body, GOOD, "case {to} changes the file");
        let bad = write(dir.path(), "bad.yaml", &body);
        for cmd in [
            &["validate", bad.to_str().unwrap()][..],
            &["run", bad.to_str().unwrap(), "--out", out.to_str().unwrap()][..],
        ] {
            let o = run(cmd);
            assert_eq!(o.status.code(), Some(2), "{cmd:?} {to}: {}", text(&o));
            for w in *words {
                assert!(
                    text(&o).contains(w),
                    "{cmd:?} {to}: no {w:?} in {}",
                    text(&o)
                );
            }
        }
        assert_eq!(snapshot(&out), before, "{to}: an earlier result changed");
    }
}

#[test]
fn jobs_that_fit_alone_but_not_together_are_refused_for_that_jobs_count() {
    // The memory the preflight itself compares against.
    let Some(mem_bytes) = abq_bench::agent::memory::machine_memory() else {
        return;
    };
    // Each Humanoid job's buffer takes 60% of the machine: one fits, two do not.
    let per = mem_bytes * 6 / 10 / 3030;
    let dir = tempfile::tempdir().unwrap();
    let body = GOOD
        .replace("buffer_size: 500", &format!("buffer_size: {per}"))
        .replace("seeds: [0]", "seeds: [0, 1]")
        .replace("Pendulum-v1", "Humanoid-v4");
    let f = write(dir.path(), "two.yaml", &body);
    let v = run(&["validate", f.to_str().unwrap()]);
    assert_eq!(v.status.code(), Some(0), "{}", text(&v));
    let out = dir.path().join("out");
    let o = run(&[
        "run",
        f.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "2",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        text(&o).contains("--jobs 2: the 2 largest jobs"),
        "{}",
        text(&o)
    );
    assert!(!out.exists(), "nothing written");
}

#[test]
fn an_unwritable_results_folder_is_one_error_up_front() {
    let dir = tempfile::tempdir().unwrap();
    let good = write(dir.path(), "good.yaml", GOOD);
    let file_as_out = write(dir.path(), "not-a-dir", "x");
    let o = run(&[
        "run",
        good.to_str().unwrap(),
        "--out",
        file_as_out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("not-a-dir"), "{}", text(&o));
    assert_eq!(
        text(&o).matches("error:").count(),
        1,
        "one error, not one per job: {}",
        text(&o)
    );
}

const TRACE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/conformance/Pendulum-v1_seed1_grid25.json"
);

/// The Pendulum trace with `edit` applied, written to `dir/name`.
fn edited_trace(
    dir: &Path,
    name: &str,
    edit: impl Fn(&mut serde_json::Value),
) -> std::path::PathBuf {
    let mut v: serde_json::Value = serde_json::from_slice(&std::fs::read(TRACE).unwrap()).unwrap();
    edit(&mut v);
    write(dir, name, &v.to_string())
}

#[test]
fn unusable_traces_exit_2_and_never_hide_the_others() {
    let dir = tempfile::tempdir().unwrap();
    type Edit = Box<dyn Fn(&mut serde_json::Value)>;
    let cases: Vec<(&str, Edit, &str)> = vec![
        (
            "short.json",
            Box::new(|v| v["n_steps"] = 150.into()),
            "n_steps is 150 but 'steps' holds 200",
        ),
        (
            "no-count.json",
            Box::new(|v| {
                v.as_object_mut().unwrap().remove("n_steps");
            }),
            "missing integer field 'n_steps'",
        ),
        (
            "state.json",
            Box::new(|v| v["steps"][7]["state"] = serde_json::json!([0.0, 1.0, 2.0])),
            "step 7: state has 3 values",
        ),
    ];
    for (name, edit, words) in &cases {
        let bad = edited_trace(dir.path(), name, edit);
        let o = run(&["env", "replay", TRACE, bad.to_str().unwrap(), TRACE]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", text(&o));
        assert!(
            text(&o).contains(name) && text(&o).contains(words),
            "{name}: {}",
            text(&o)
        );
        // The good traces around it are still replayed and reported.
        assert_eq!(
            text(&o).matches("CONFORMS").count(),
            2,
            "{name}: {}",
            text(&o)
        );
    }
}

#[test]
fn bad_kwargs_and_bench_options_name_the_cause() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&str, &[&str])] = &[
        (
            "    kwargs: {g: .nan}\n",
            &["bad.yaml:", "kwargs.g: .nan is not a finite number"],
        ),
        (
            "    kwargs: [1, 2]\n",
            &["bad.yaml:", "kwargs must be a mapping", "a list"],
        ),
    ];
    for (kw, words) in cases {
        let f = write(dir.path(), "bad.yaml", &format!("{GOOD}{kw}"));
        let o = run(&["validate", f.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{kw}: {}", text(&o));
        for w in *words {
            assert!(text(&o).contains(w), "{kw}: no {w:?} in {}", text(&o));
        }
    }
    // `validate --models DIR` checks the models the run will use.
    let cheetah = write(
        dir.path(),
        "c.yaml",
        &GOOD.replace("Pendulum-v1", "HalfCheetah-v4"),
    );
    let empty = dir.path().join("no-models");
    std::fs::create_dir_all(&empty).unwrap();
    let o = run(&[
        "--models",
        empty.to_str().unwrap(),
        "validate",
        cheetah.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        text(&o).contains("no-models") && text(&o).contains("half_cheetah"),
        "{}",
        text(&o)
    );
    for (args, words) in [
        (
            &["bench", "agent", "--agent", "abx"][..],
            "[possible values: abq, bdq, ddpg, td3, decqn, sac]",
        ),
        (
            &["bench", "agent", "--gemm-size", "100000"][..],
            "at most 16384",
        ),
    ] {
        let o = run(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
        assert!(text(&o).contains(words), "{args:?}: {}", text(&o));
    }
}

#[test]
fn plots_of_a_job_without_rows_say_why_they_are_missing() {
    let dir = tempfile::tempdir().unwrap();
    let good = write(dir.path(), "good.yaml", GOOD);
    let out = dir.path().join("out");
    assert_eq!(
        run(&[
            "run",
            good.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--quiet"
        ])
        .status
        .code(),
        Some(0)
    );
    let csv = out.join("Pendulum-v1/abq/seed-0/train.csv");
    let header = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .next()
        .unwrap()
        .to_string();
    std::fs::write(&csv, format!("{header}\n")).unwrap();
    let o = run(&[
        "report",
        out.to_str().unwrap(),
        "--plots",
        dir.path().join("p").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("train.csv has no rows"), "{}", text(&o));
    assert!(
        text(&o).contains("no Pendulum-v1.png written"),
        "{}",
        text(&o)
    );
}
