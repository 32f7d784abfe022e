//! Jobs that outlive their process: a job stopped at episode boundaries (--max-episodes,
//! --max-time, SIGTERM, Ctrl-C, kill -9) and resumed, once or many times, ends with the
//! same files as an uninterrupted run, for every agent on a MuJoCo env and on
//! BipedalWalker-v3; bad checkpoints are refused by name; two runs on one folder train
//! each job once.

mod common;

use common::{assert_same_results, bin, run_into, text, walk, write};
use std::path::{Path, PathBuf};
use std::process::{Child, Stdio};
use std::time::Duration;

/// Every agent on HalfCheetah-v4 and BipedalWalker-v3 with tiny networks and a small
/// replay buffer that wraps around (so the ring position matters); updates start inside
/// the first episodes; BDQ copies its target by steps, ABQ by episodes.
fn sweep(train: usize) -> String {
    format!(
        "name: resume
seeds: [0]
train_episodes: {train}
test_episodes: 2
algorithms:
  abq: {{kind: abq, trunk: [16], value_hidden: 8, branch_hidden: 8, learning_starts: 300, batch_size: 8, buffer_size: 2500, lr: 1.0e-3, exploration: {{kind: epsilon_greedy, start: 1.0, end: 0.05, decay_episodes: 3}}}}
  bdq: {{kind: bdq, trunk: [16], value_hidden: 8, branch_hidden: 8, learning_starts: 300, batch_size: 8, buffer_size: 2500, lr: 1.0e-3, target_update: {{every: 700, unit: steps}}}}
  ddpg: {{kind: ddpg, actor_hidden: [16], critic_hidden: [16], start_steps: 700, batch_size: 8, buffer_size: 2500}}
  td3: {{kind: td3, actor_hidden: [16], critic_hidden: [16], start_steps: 700, batch_size: 8, buffer_size: 2500}}
envs:
  - id: HalfCheetah-v4
  - id: BipedalWalker-v3
"
    )
}

struct Case {
    _dir: tempfile::TempDir,
    file: PathBuf,
    reference: PathBuf,
    out: PathBuf,
}

/// A sweep file and its uninterrupted run.
fn case(train: usize) -> Case {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "resume.yaml", &sweep(train));
    let reference = dir.path().join("reference");
    let o = run_into(&file, &reference, &["--quiet", "--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let out = dir.path().join("out");
    Case {
        _dir: dir,
        file,
        reference,
        out,
    }
}

fn spawn(file: &Path, out: &Path, extra: &[&str]) -> Child {
    let child = bin()
        .args([
            "run",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .arg("--quiet")
        .args(if extra.contains(&"--jobs") {
            &[][..]
        } else {
            &["--jobs", "2"][..]
        })
        .args(extra)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    wait_until_catching(&child);
    child
}

/// Waits until the child has installed its SIGINT and SIGTERM handlers (bits 1 and 14 of
/// `SigCgt` in /proc/PID/status) or has already exited: a signal sent before that would
/// kill it with the default action, which is a race of the test, not a bug of the binary.
fn wait_until_catching(child: &Child) {
    const WANT: u64 = (1 << (2 - 1)) | (1 << (15 - 1));
    let status = format!("/proc/{}/status", child.id());
    let ready = || {
        let Ok(s) = std::fs::read_to_string(&status) else {
            return true;
        };
        let field = |name: &str| {
            s.lines()
                .find_map(|l| l.strip_prefix(name))
                .map(str::trim)
                .unwrap_or("")
                .to_string()
        };
        let caught = u64::from_str_radix(&field("SigCgt:"), 16).unwrap_or(0);
        caught & WANT == WANT || field("State:").starts_with('Z')
    };
    common::wait_for(ready, Duration::from_secs(120));
}

fn signal(child: &Child, sig: &str) {
    let st = std::process::Command::new("kill")
        .args([sig, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
}

fn checkpoints(out: &Path) -> usize {
    walk(out)
        .iter()
        .filter(|p| p.ends_with("checkpoint/checkpoint.json"))
        .count()
}

/// Stops the sweep with `stop` (which starts a run and returns its output) until a run
/// exits 0; returns how many runs were stopped (exit `code`).
fn stop_until_done(
    c: &Case,
    code: i32,
    mut stop: impl FnMut(&Case) -> std::process::Output,
) -> usize {
    let mut stopped = 0;
    for _ in 0..60 {
        let o = stop(c);
        match o.status.code() {
            Some(0) => return stopped,
            Some(x) if x == code => {
                stopped += 1;
                assert!(
                    checkpoints(&c.out) > 0 || text(&o).contains("not started"),
                    "a stopped run leaves checkpoints: {}",
                    text(&o)
                );
            }
            other => panic!("exit {other:?}: {}", text(&o)),
        }
    }
    panic!("the sweep never finished");
}

#[test]
fn stopped_at_every_few_episodes_and_resumed_gives_identical_files() {
    let c = case(5);
    // 2 + 2 + 1 episodes: three runs, two stops at different episodes of every job.
    let mut runs = Vec::new();
    for _ in 0..3 {
        let o = run_into(
            &c.file,
            &c.out,
            &["--quiet", "--jobs", "2", "--max-episodes", "2"],
        );
        runs.push(o.status.code());
        if o.status.code() == Some(3) {
            assert!(text(&o).contains("resumable"), "{}", text(&o));
            assert!(text(&o).contains("8 stopped"), "{}", text(&o));
        }
        if runs.len() == 1 {
            // `status` sees every job resumable at episode 2 of 5, with a projection.
            let s = common::run(&["status", c.out.to_str().unwrap(), "--json"]);
            assert_eq!(s.status.code(), Some(0), "{}", text(&s));
            let v: serde_json::Value = serde_json::from_slice(&s.stdout).unwrap();
            let jobs = v["jobs"].as_array().unwrap();
            assert_eq!(jobs.len(), 8);
            for j in jobs {
                assert_eq!(j["state"], "resumable", "{j}");
                assert_eq!(j["episode"], 2, "{j}");
                assert!(j["seconds_left"].as_f64().unwrap() > 0.0, "{j}");
            }
            assert_eq!(v["episodes_done"], 16);
            assert_eq!(v["episodes_total"], 40);
            let t = common::run(&["status", c.out.to_str().unwrap()]);
            assert!(text(&t).contains("8 resumable"), "{}", text(&t));
        }
    }
    assert_eq!(runs, [Some(3), Some(3), Some(0)]);
    assert_same_results(&c.reference, &c.out);
    assert_eq!(
        checkpoints(&c.out),
        0,
        "checkpoints are deleted when a job finishes"
    );
    let t = common::run(&["status", c.out.to_str().unwrap()]);
    assert!(text(&t).contains("8 jobs: 8 done"), "{}", text(&t));
}

#[test]
fn max_time_stops_with_exit_3_and_resumes_to_identical_files() {
    let c = case(8);
    let stops = stop_until_done(&c, 3, |c| {
        run_into(
            &c.file,
            &c.out,
            &["--quiet", "--jobs", "2", "--max-time", "400ms"],
        )
    });
    assert!(stops >= 2, "stopped {stops} times");
    assert_same_results(&c.reference, &c.out);
}

#[test]
fn sigterm_stops_with_exit_3_and_resumes_to_identical_files() {
    let c = case(8);
    let stops = stop_until_done(&c, 3, |c| {
        let child = spawn(&c.file, &c.out, &[]);
        std::thread::sleep(Duration::from_millis(500));
        signal(&child, "-TERM");
        child.wait_with_output().unwrap()
    });
    assert!(stops >= 2, "stopped {stops} times");
    assert_same_results(&c.reference, &c.out);
}

#[test]
fn ctrl_c_stops_with_exit_130_and_resumes_to_identical_files() {
    let c = case(8);
    let stops = stop_until_done(&c, 130, |c| {
        let child = spawn(&c.file, &c.out, &[]);
        std::thread::sleep(Duration::from_millis(500));
        signal(&child, "-INT");
        child.wait_with_output().unwrap()
    });
    assert!(stops >= 2, "stopped {stops} times");
    assert_same_results(&c.reference, &c.out);

    // A second Ctrl-C leaves at once, still 130; the jobs resume from what was written.
    let again = c.out.with_file_name("again");
    let child = spawn(&c.file, &again, &["--checkpoint-every", "100ms"]);
    std::thread::sleep(Duration::from_millis(700));
    signal(&child, "-INT");
    // Apart, so that the handler sees two (back to back they may coalesce into one);
    // the second leaves at once while the workers step and update, which once crashed.
    std::thread::sleep(Duration::from_millis(30));
    signal(&child, "-INT");
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{:?}: {}", o.status, text(&o));
    let o = run_into(&c.file, &again, &["--quiet", "--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert_same_results(&c.reference, &again);
}

#[test]
fn kill_9_resumes_from_the_last_checkpoint_to_identical_files() {
    let c = case(8);
    let child = spawn(&c.file, &c.out, &["--checkpoint-every", "100ms"]);
    common::wait_for(|| checkpoints(&c.out) >= 2, Duration::from_secs(60));
    std::thread::sleep(Duration::from_millis(150));
    signal(&child, "-KILL");
    let killed = child.wait_with_output().unwrap();
    assert_eq!(killed.status.code(), None, "killed by the signal");
    let o = run_into(&c.file, &c.out, &["--jobs", "2", "--quiet"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(
        text(&o).contains("resuming at episode"),
        "resumed rather than restarted: {}",
        text(&o)
    );
    assert_same_results(&c.reference, &c.out);
}

/// Runs the single job `only` for `episodes` more episodes; returns the output.
fn step(c: &Case, only: &str, episodes: &str) -> std::process::Output {
    run_into(
        &c.file,
        &c.out,
        &[
            "--quiet",
            "--jobs",
            "1",
            "--only",
            only,
            "--max-episodes",
            episodes,
        ],
    )
}

#[test]
fn corrupt_torn_and_foreign_checkpoints_are_refused_by_name() {
    let c = case(5);
    let job = "HalfCheetah-v4/abq/seed-0";
    let ck = c.out.join(job).join("checkpoint");
    let refused = |o: &std::process::Output, what: &str, reason: &str| {
        let t = text(o);
        assert!(t.contains("checkpoint refused, starting over"), "{t}");
        assert!(
            t.contains(what) && t.contains(reason),
            "names {what} and {reason}: {t}"
        );
    };

    // A flipped byte in the replay buffer.
    assert_eq!(step(&c, job, "2").status.code(), Some(3));
    let replay = ck.join("replay-2.bin");
    let mut bytes = std::fs::read(&replay).unwrap();
    let mid = bytes.len() / 2;
    bytes[mid] ^= 0x40;
    std::fs::write(&replay, bytes).unwrap();
    let o = step(&c, job, "1");
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    refused(&o, "replay-2.bin", "checksum mismatch");
    // It started over: the new checkpoint is at episode 1.
    assert!(ck.join("replay-1.bin").exists());

    // A torn manifest.
    let manifest = ck.join("checkpoint.json");
    let m = std::fs::read(&manifest).unwrap();
    std::fs::write(&manifest, &m[..m.len() / 2]).unwrap();
    let o = step(&c, job, "1");
    refused(&o, "checkpoint.json", "torn or corrupt");

    // Written by another build.
    let m = std::fs::read_to_string(&manifest).unwrap();
    let v: serde_json::Value = serde_json::from_str(&m).unwrap();
    let id = v["build_id"].as_str().unwrap().to_string();
    std::fs::write(&manifest, m.replace(&id, &"0".repeat(64))).unwrap();
    let o = step(&c, job, "1");
    refused(&o, "checkpoint.json", "written by abq-bench");

    // Another job's (another config's) checkpoint.
    let other = c.out.join("HalfCheetah-v4/bdq/seed-0/checkpoint");
    std::fs::create_dir_all(other.parent().unwrap()).unwrap();
    let o = step(&c, "HalfCheetah-v4/bdq/seed-0", "1");
    assert_eq!(o.status.code(), Some(3));
    std::fs::remove_dir_all(&other).unwrap();
    std::fs::create_dir_all(&other).unwrap();
    for f in walk(&ck) {
        std::fs::copy(&f, other.join(f.file_name().unwrap())).unwrap();
    }
    let o = step(&c, "HalfCheetah-v4/bdq/seed-0", "1");
    refused(
        &o,
        "checkpoint.json",
        "written for job HalfCheetah-v4/abq/seed-0",
    );

    // Refused checkpoints were never used: the sweep still ends with the same results.
    let o = run_into(&c.file, &c.out, &["--quiet", "--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert_same_results(&c.reference, &c.out);
}

/// The "N done" of a run's summary line; 0 when it was refused before running (exit 2).
fn done_count(o: &std::process::Output) -> usize {
    let t = String::from_utf8_lossy(&o.stdout).to_string();
    let n = t
        .split(" done,")
        .next()
        .filter(|_| t.contains(" done,"))
        .and_then(|s| s.rsplit(' ').next())
        .and_then(|n| n.parse().ok());
    match n {
        Some(n) => n,
        None => {
            assert_eq!(o.status.code(), Some(2), "no done count: {}", text(o));
            0
        }
    }
}

#[test]
fn two_runs_on_one_folder_train_each_job_once() {
    let c = case(5);
    let a = spawn(&c.file, &c.out, &["--jobs", "1"]);
    let b = spawn(&c.file, &c.out, &["--jobs", "1"]);
    let (a, b) = (a.wait_with_output().unwrap(), b.wait_with_output().unwrap());
    for o in [&a, &b] {
        assert!(matches!(o.status.code(), Some(0) | Some(2)), "{}", text(o));
    }
    assert_eq!(
        done_count(&a) + done_count(&b),
        8,
        "{}\n{}",
        text(&a),
        text(&b)
    );
    assert!(
        text(&a).contains("being run by pid") || text(&b).contains("being run by pid"),
        "the second run says who holds a busy job:\n{}\n{}",
        text(&a),
        text(&b)
    );
    assert_same_results(&c.reference, &c.out);
}

#[test]
fn two_runs_with_different_configs_never_overwrite_each_other() {
    let c = case(5);
    let other = write(
        c.file.parent().unwrap(),
        "other.yaml",
        &sweep(5).replace("lr: 1.0e-3", "lr: 3.0e-3"),
    );
    let other_ref = c.out.with_file_name("other-reference");
    let o = run_into(&other, &other_ref, &["--quiet", "--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0));
    let a = spawn(&c.file, &c.out, &["--jobs", "1"]);
    let b = spawn(&other, &c.out, &["--jobs", "1"]);
    let (a, b) = (a.wait_with_output().unwrap(), b.wait_with_output().unwrap());
    let done = done_count(&a) + done_count(&b);
    // Every job folder is wholly one config's result, and each job was trained once.
    let mut finished = 0;
    for job in std::fs::read_dir(&c.reference).unwrap().flatten() {
        if !job.path().is_dir() {
            continue;
        }
        for algo in std::fs::read_dir(job.path()).unwrap().flatten() {
            let rel = Path::new(&job.file_name())
                .join(algo.file_name())
                .join("seed-0");
            if !c.out.join(&rel).join("summary.json").exists() {
                continue;
            }
            finished += 1;
            let same = |root: &Path| {
                [
                    "config.yaml",
                    "test.csv",
                    "summary.json",
                    "train.csv",
                    "agent.safetensors",
                ]
                .iter()
                .all(|f| {
                    common::comparable(&root.join(&rel).join(f))
                        == common::comparable(&c.out.join(&rel).join(f))
                })
            };
            // (ddpg and td3 have no `lr`: both files give them the same config.)
            assert!(
                same(&c.reference) || same(&other_ref),
                "{} is wholly one config's result",
                rel.display()
            );
        }
    }
    assert_eq!(finished, done, "{}\n{}", text(&a), text(&b));
}

#[test]
fn bad_durations_are_refused_with_the_key_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(
        dir.path(),
        "bad.yaml",
        &sweep(2).replace(
            "train_episodes: 2\n",
            "train_episodes: 2\ncheckpoint_every: soon\n",
        ),
    );
    let o = common::run(&["validate", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("bad.yaml:4:") && text(&o).contains("checkpoint_every"),
        "{}",
        text(&o)
    );
    let ok = write(dir.path(), "ok.yaml", &sweep(2));
    let o = run_into(&ok, &dir.path().join("o"), &["--max-time", "ten minutes"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).contains("--max-time"), "{}", text(&o));
}

#[test]
fn checkpoint_dir_keeps_checkpoints_outside_the_results_and_cleans_up() {
    let c = case(3);
    let ck = c.out.with_file_name("ckpts");
    let args = [
        "--quiet",
        "--jobs",
        "2",
        "--max-episodes",
        "2",
        "--checkpoint-dir",
        ck.to_str().unwrap(),
    ];
    let o = run_into(&c.file, &c.out, &args);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    assert!(ck
        .join("HalfCheetah-v4/td3/seed-0/checkpoint.json")
        .exists());
    assert_eq!(checkpoints(&c.out), 0, "nothing inside the results folder");
    let s = common::run(&[
        "status",
        c.out.to_str().unwrap(),
        "--checkpoint-dir",
        ck.to_str().unwrap(),
    ]);
    assert!(text(&s).contains("8 resumable"), "{}", text(&s));
    let o = run_into(&c.file, &c.out, &args);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("8 done"), "{}", text(&o));
    assert_same_results(&c.reference, &c.out);
    assert!(
        walk(&ck).is_empty(),
        "finished jobs leave no checkpoint: {:?}",
        walk(&ck)
    );
}
