//! Jobs that outlive their process: a job stopped at episode boundaries of its training or
//! of its test phase (--max-episodes, --max-time, SIGTERM, Ctrl-C, kill -9) and resumed,
//! once or many times, ends with the same files as an uninterrupted run, for every agent
//! on a MuJoCo env and on BipedalWalker-v3; every run makes progress, however short its
//! budget; bad checkpoints are refused by name; two runs on one folder train each job once.
//!
//! No test here assumes how fast the machine is: signals are sent once the test has seen
//! a checkpoint move on, and a time budget is either shorter than any episode (its own
//! behaviour is what is tested) or derived from the uninterrupted run's measured time.

mod common;

use common::{assert_same_results, bin, run_into, sealed, text, walk, write};
use std::path::{Path, PathBuf};
use std::process::{Child, Stdio};
use std::time::{Duration, Instant};

/// Every agent on HalfCheetah-v4 and BipedalWalker-v3 with tiny networks and a small
/// replay buffer that wraps around (so the ring position matters); updates start inside
/// the first episodes; BDQ copies its target by steps, ABQ by episodes.
fn sweep(train: usize) -> String {
    sweep_with_tests(train, 2)
}

fn sweep_with_tests(train: usize, tests: usize) -> String {
    format!(
        "name: resume
seeds: [0]
train_episodes: {train}
test_episodes: {tests}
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
    /// Wall time of the uninterrupted run.
    took: Duration,
    /// Training plus test episodes of all jobs.
    episodes: usize,
}

/// A sweep file and its uninterrupted run.
fn case(train: usize) -> Case {
    case_with_tests(train, 2)
}

fn case_with_tests(train: usize, tests: usize) -> Case {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "resume.yaml", &sweep_with_tests(train, tests));
    let reference = dir.path().join("reference");
    let t = Instant::now();
    let o = run_into(&file, &reference, &["--quiet", "--jobs", "2"]);
    let took = t.elapsed();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let out = dir.path().join("out");
    Case {
        _dir: dir,
        file,
        reference,
        out,
        took,
        episodes: 8 * (train + tests),
    }
}

/// How far the files under `out` say the sweep got: all of a finished job's episodes
/// (counted as 1000), plus what each checkpoint holds (training and test episodes). It
/// only grows while runs make progress.
fn progress(out: &Path) -> usize {
    walk(out)
        .iter()
        .map(|p| {
            if p.ends_with("summary.json") {
                return 1000;
            }
            if !p.ends_with("checkpoint.json") {
                return 0;
            }
            let Ok(bytes) = std::fs::read(p) else {
                return 0;
            };
            let Ok(v) = serde_json::from_slice::<serde_json::Value>(&bytes) else {
                return 0;
            };
            let n = |x: &serde_json::Value| x.as_u64().unwrap_or(0) as usize;
            n(&v["episode"]) + n(&v["test"]["episode"])
        })
        .sum()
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

/// Starts a run that checkpoints after every episode and returns once a checkpoint shows
/// it has got further than the files before it (or it has finished): a signal sent then
/// stops a run that made progress, on any machine.
fn spawn_until_progress(c: &Case, extra: &[&str]) -> Child {
    let before = progress(&c.out);
    let mut args = vec!["--checkpoint-every", "1ms"];
    args.extend_from_slice(extra);
    let child = spawn(&c.file, &c.out, &args);
    common::wait_for(
        || progress(&c.out) > before || exited(&child),
        Duration::from_secs(600),
    );
    child
}

/// The child has exited but is not reaped yet (a zombie still takes signals harmlessly).
fn exited(child: &Child) -> bool {
    std::fs::read_to_string(format!("/proc/{}/stat", child.id()))
        .map(|s| {
            s.rsplit(')')
                .next()
                .unwrap_or("")
                .trim_start()
                .starts_with('Z')
        })
        .unwrap_or(true)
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
/// exits 0; returns how many runs were stopped (exit `code`). Every stopped run must have
/// made progress, so the sweep ends within as many runs as it has episodes.
fn stop_until_done(
    c: &Case,
    code: i32,
    mut stop: impl FnMut(&Case) -> std::process::Output,
) -> usize {
    let mut stopped = 0;
    for _ in 0..=c.episodes {
        let before = progress(&c.out);
        let o = stop(c);
        match o.status.code() {
            Some(0) => return stopped,
            Some(x) if x == code => {
                stopped += 1;
                // Every job the run stopped left a checkpoint (jobs it finished, none).
                let t = text(&o);
                let stopped_jobs: usize = t
                    .split(" jobs stopped with")
                    .next()
                    .and_then(|s| s.rsplit(' ').next())
                    .and_then(|n| n.parse().ok())
                    .unwrap_or(0);
                assert!(
                    checkpoints(&c.out) >= stopped_jobs,
                    "each of the {stopped_jobs} stopped jobs leaves a checkpoint: {t}"
                );
                let after = progress(&c.out);
                assert!(
                    after > before,
                    "run {stopped} made no progress ({before} -> {after}): {}",
                    text(&o)
                );
            }
            other => panic!("exit {other:?}: {}", text(&o)),
        }
    }
    panic!(
        "the sweep did not finish in {} runs, though each made progress",
        c.episodes + 1
    );
}

#[test]
fn stopped_at_every_few_episodes_and_resumed_gives_identical_files() {
    let c = case(5);
    // 5 training and 2 test episodes, 2 a run: four runs, three stops at different
    // episodes of every job, the third in the test phase.
    let mut runs = Vec::new();
    for _ in 0..4 {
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
    assert_eq!(runs, [Some(3), Some(3), Some(3), Some(0)]);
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
    // A tenth of what the whole sweep took here: several stops on any machine.
    let budget = format!("{}ms", (c.took.as_millis() / 10).max(1));
    let stops = stop_until_done(&c, 3, |c| {
        run_into(
            &c.file,
            &c.out,
            &["--quiet", "--jobs", "2", "--max-time", &budget],
        )
    });
    assert!(stops >= 2, "stopped {stops} times with --max-time {budget}");
    assert_same_results(&c.reference, &c.out);
}

/// The budget of the livelock report: 400 ms, shorter than loading a job and running its
/// test phase on the machine it was found on. With the progress guarantee the sweep ends
/// whatever the machine's speed; the test asserts progress, never timing.
const ISSUE_BUDGET: &str = "400ms";
/// Spent before any job has finished its first episode, on any machine (an episode is
/// 1000 physics steps at least).
const SHORTER_THAN_ANY_EPISODE: &str = "1ms";

/// The livelock this guards against: a job done training whose test phase is longer
/// than the budget restarted its tests on every run, for ever.
#[test]
fn a_budget_shorter_than_any_episode_still_finishes_the_sweep() {
    let c = case(8);
    let stops = stop_until_done(&c, 3, |c| {
        run_into(
            &c.file,
            &c.out,
            &["--quiet", "--jobs", "2", "--max-time", ISSUE_BUDGET],
        )
    });
    assert_same_results(&c.reference, &c.out);
    // 1 ms passes within any episode: each run finishes exactly one episode per worker.
    let short = c.out.with_file_name("short");
    let mut runs = 0;
    loop {
        let o = run_into(
            &c.file,
            &short,
            &[
                "--quiet",
                "--jobs",
                "2",
                "--max-time",
                SHORTER_THAN_ANY_EPISODE,
            ],
        );
        runs += 1;
        match o.status.code() {
            Some(0) => break,
            Some(3) => assert!(runs < c.episodes, "{runs} runs: {}", text(&o)),
            other => panic!("exit {other:?}: {}", text(&o)),
        }
    }
    assert_eq!(
        runs,
        c.episodes / 2,
        "one episode per worker and run ({stops} stops at 400ms)"
    );
    assert_same_results(&c.reference, &short);
}

#[test]
fn a_resume_in_the_test_phase_continues_at_the_next_test_episode() {
    // 2 training and 3 test episodes, one episode per run: runs 3 and 4 stop between
    // test episodes.
    let c = case_with_tests(2, 3);
    for run in 1..=5 {
        let o = run_into(
            &c.file,
            &c.out,
            &["--quiet", "--jobs", "2", "--max-episodes", "1"],
        );
        let t = text(&o);
        if run < 5 {
            assert_eq!(o.status.code(), Some(3), "run {run}: {t}");
        } else {
            assert_eq!(o.status.code(), Some(0), "run {run}: {t}");
        }
        if run >= 4 {
            let k = run - 3;
            assert_eq!(
                t.matches(&format!("resuming at test episode {k} of 3"))
                    .count(),
                8,
                "run {run}: every job resumes at test episode {k}: {t}"
            );
        }
        if run == 3 || run == 4 {
            let s = common::run(&["status", c.out.to_str().unwrap(), "--json"]);
            let v: serde_json::Value = serde_json::from_slice(&s.stdout).unwrap();
            for j in v["jobs"].as_array().unwrap() {
                assert_eq!(j["state"], "resumable", "{j}");
                assert_eq!(j["episode"], 2, "{j}");
                assert_eq!(j["test_episode"], run - 2, "{j}");
                assert!(j["seconds_left"].as_f64().unwrap() > 0.0, "tests left: {j}");
            }
            assert_eq!(v["test_episodes_done"], 8 * (run - 2));
            assert_eq!(v["test_episodes_total"], 24);
            assert!(
                !walk(&c.out).iter().any(|p| p.ends_with("test.csv")),
                "test.csv is written once, when the tests are done"
            );
        }
    }
    assert_same_results(&c.reference, &c.out);
    assert_eq!(checkpoints(&c.out), 0);
}

#[test]
fn sigterm_stops_with_exit_3_and_resumes_to_identical_files() {
    let c = case(8);
    let stops = stop_until_done(&c, 3, |c| {
        let child = spawn_until_progress(c, &[]);
        signal(&child, "-TERM");
        child.wait_with_output().unwrap()
    });
    assert!(stops >= 2, "stopped {stops} times");
    assert_same_results(&c.reference, &c.out);
}

#[test]
fn sighup_is_a_request_to_terminate_too() {
    let c = case(3);
    let child = spawn_until_progress(&c, &[]);
    signal(&child, "-HUP");
    let o = child.wait_with_output().unwrap();
    if o.status.code() != Some(0) {
        assert_eq!(o.status.code(), Some(3), "{:?}: {}", o.status, text(&o));
        assert!(checkpoints(&c.out) > 0, "{}", text(&o));
        let o = run_into(&c.file, &c.out, &["--quiet", "--jobs", "2"]);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    }
    assert_same_results(&c.reference, &c.out);
}

#[test]
fn ctrl_c_stops_with_exit_130_and_resumes_to_identical_files() {
    let c = case(8);
    let stops = stop_until_done(&c, 130, |c| {
        let child = spawn_until_progress(c, &[]);
        signal(&child, "-INT");
        child.wait_with_output().unwrap()
    });
    assert!(stops >= 2, "stopped {stops} times");
    assert_same_results(&c.reference, &c.out);

    // A second Ctrl-C leaves at once, still 130; the jobs resume from what was written.
    let again = c.out.with_file_name("again");
    let mut child = spawn(&c.file, &again, &["--checkpoint-every", "100ms"]);
    common::wait_for(|| checkpoints(&again) > 0, Duration::from_secs(600));
    let stderr = child.stderr.take().unwrap();
    let (seen, first_seen) = std::sync::mpsc::channel();
    let reader = std::thread::spawn(move || {
        use std::io::BufRead;
        let mut all = String::new();
        for line in std::io::BufReader::new(stderr)
            .lines()
            .map_while(Result::ok)
        {
            if line.contains("interrupt: stopping") {
                let _ = seen.send(());
            }
            all.push_str(&line);
            all.push('\n');
        }
        all
    });
    signal(&child, "-INT");
    // The second once the handler has taken the first (back to back they may coalesce
    // into one); it leaves at once while the workers step and update, which once
    // crashed. (A run that ended first closes stderr, and the signal finds a zombie.)
    let _ = first_seen.recv_timeout(Duration::from_secs(600));
    signal(&child, "-INT");
    let o = child.wait_with_output().unwrap();
    let err = reader.join().unwrap();
    assert_eq!(o.status.code(), Some(130), "{:?}: {err}", o.status);
    let o = run_into(&c.file, &again, &["--quiet", "--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert_same_results(&c.reference, &again);
}

#[test]
fn kill_9_resumes_from_the_last_checkpoint_to_identical_files() {
    let c = case(8);
    let child = spawn(&c.file, &c.out, &["--checkpoint-every", "100ms"]);
    common::wait_for(|| checkpoints(&c.out) >= 2, Duration::from_secs(600));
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

    // One digit of a counter changed: the manifest's digest no longer holds.
    let m = std::fs::read_to_string(&manifest).unwrap();
    let v: serde_json::Value = serde_json::from_str(&m).unwrap();
    let edited = m.replace(
        &format!("\"env_steps\": {}", v["env_steps"]),
        &format!("\"env_steps\": {}", v["env_steps"].as_u64().unwrap() + 1),
    );
    assert_ne!(edited, m);
    std::fs::write(&manifest, edited).unwrap();
    let o = step(&c, job, "1");
    refused(&o, "checkpoint.json", "manifest digest mismatch");

    // Written by another build (a manifest whose digest was made to match).
    let m = std::fs::read_to_string(&manifest).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&m).unwrap();
    v["build_id"] = "0".repeat(64).into();
    std::fs::write(&manifest, sealed(v)).unwrap();
    let o = step(&c, job, "1");
    refused(&o, "checkpoint.json", "written by abq-bench");

    // Not a manifest at all: a symlink to /dev/zero is refused before it is read.
    std::fs::remove_file(&manifest).unwrap();
    std::os::unix::fs::symlink("/dev/zero", &manifest).unwrap();
    let o = step(&c, job, "1");
    refused(&o, "checkpoint.json", "not a regular file");
    // Nor is it written through or replaced at the stop (src/fsafe.rs): removed by hand,
    // the next stop writes a checkpoint again.
    assert!(std::fs::symlink_metadata(&manifest).unwrap().is_symlink());
    std::fs::remove_file(&manifest).unwrap();
    assert_eq!(step(&c, job, "1").status.code(), Some(3));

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
        "3",
        "--checkpoint-dir",
        ck.to_str().unwrap(),
    ];
    let o = run_into(&c.file, &c.out, &args);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    // Keyed by config under the shared root: seed-0/config-<hash>/.
    let keyed: Vec<PathBuf> = walk(&ck.join("HalfCheetah-v4/td3/seed-0"))
        .into_iter()
        .filter(|p| p.file_name().is_some_and(|n| n == "checkpoint.json"))
        .collect();
    assert_eq!(keyed.len(), 1, "{keyed:?}");
    assert!(keyed[0]
        .parent()
        .and_then(|d| d.file_name())
        .is_some_and(|n| n.to_string_lossy().starts_with("config-")));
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

/// DecQN keeps state per replay slot (priorities, n-step discounts) and stores an
/// episode's last steps at its end: stopped every 2 episodes on each env family (Pendulum
/// truncates only, BipedalWalker terminates too), it must still end in the uninterrupted
/// run's files.
#[test]
fn decqn_stopped_every_two_episodes_resumes_to_identical_files() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(
        dir.path(),
        "decqn.yaml",
        "name: decqn-resume
seeds: [0]
train_episodes: 5
test_episodes: 2
algorithms:
  decqn: {kind: decqn, bins: 3, hidden: [16], learning_starts: 300, batch_size: 8, buffer_size: 2500, train_every: 2, target_update_every: 7}
envs:
  - id: Pendulum-v1
  - id: HalfCheetah-v4
  - id: BipedalWalker-v3
",
    );
    let reference = dir.path().join("reference");
    let o = run_into(&file, &reference, &["--quiet", "--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let out = dir.path().join("out");
    let mut runs = Vec::new();
    for _ in 0..5 {
        let o = run_into(
            &file,
            &out,
            &["--quiet", "--jobs", "2", "--max-episodes", "2"],
        );
        runs.push(o.status.code());
        if o.status.code() == Some(0) {
            break;
        }
        assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    }
    assert_eq!(runs, [Some(3), Some(3), Some(3), Some(0)]);
    assert_same_results(&reference, &out);
}

/// SAC, stopped every two episodes, ends with the uninterrupted run's files: its
/// temperature and the temperature's Adam state are in the checkpoint, and its own
/// metric columns come back from the checkpoint's train rows.
#[test]
fn sac_stopped_every_two_episodes_resumes_to_identical_files() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(
        dir.path(),
        "sac.yaml",
        "name: sac-resume
seeds: [0]
train_episodes: 5
test_episodes: 2
algorithms:
  sac: {kind: sac, actor_hidden: [16], critic_hidden: [16], learning_starts: 300, batch_size: 8, buffer_size: 2500, alpha_lr: 0.01}
envs:
  - id: Pendulum-v1
  - id: HalfCheetah-v4
  - id: BipedalWalker-v3
",
    );
    let reference = dir.path().join("reference");
    let o = run_into(&file, &reference, &["--quiet", "--jobs", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let train =
        std::fs::read_to_string(reference.join("HalfCheetah-v4/sac/seed-0/train.csv")).unwrap();
    assert!(
        train.starts_with("episode,env_steps,return,length,exploration,loss,mean_q,alpha,entropy,actor_loss,alpha_loss,wall_seconds\n"),
        "{train}"
    );
    let out = dir.path().join("out");
    let mut runs = Vec::new();
    for _ in 0..5 {
        let o = run_into(
            &file,
            &out,
            &["--quiet", "--jobs", "2", "--max-episodes", "2"],
        );
        runs.push(o.status.code());
        if o.status.code() == Some(0) {
            break;
        }
        assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    }
    assert_eq!(runs, [Some(3), Some(3), Some(3), Some(0)]);
    assert_same_results(&reference, &out);
}

#[test]
fn a_checkpoint_of_another_build_resumes_only_when_asked_and_says_so() {
    let c = case(3);
    let o = run_into(
        &c.file,
        &c.out,
        &["--quiet", "--jobs", "2", "--max-episodes", "2"],
    );
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    // Make every checkpoint look written by another build (its manifest resealed).
    let other = "f".repeat(64);
    let manifests: Vec<PathBuf> = walk(&c.out)
        .into_iter()
        .filter(|p| p.file_name().is_some_and(|n| n == "checkpoint.json"))
        .collect();
    assert_eq!(manifests.len(), 8);
    for m in &manifests {
        let mut v: serde_json::Value = serde_json::from_slice(&std::fs::read(m).unwrap()).unwrap();
        v["build_id"] = other.clone().into();
        std::fs::write(m, sealed(v)).unwrap();
    }
    let s = common::run(&["status", c.out.to_str().unwrap()]);
    assert!(text(&s).contains("another build"), "{}", text(&s));
    // Asked to, the run resumes them (same code here, so the files equal the
    // uninterrupted run's) and each summary names the other build.
    let o = run_into(&c.file, &c.out, &["--jobs", "2", "--resume-any-build"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(
        text(&o).contains("written by another build"),
        "{}",
        text(&o)
    );
    for f in common::result_files(&c.reference) {
        let name = f.file_name().unwrap().to_string_lossy().to_string();
        let (a, b) = (c.reference.join(&f), c.out.join(&f));
        if name == "summary.json" {
            let va: serde_json::Value =
                serde_json::from_slice(&std::fs::read(&a).unwrap()).unwrap();
            let vb: serde_json::Value =
                serde_json::from_slice(&std::fs::read(&b).unwrap()).unwrap();
            assert_eq!(va["test_returns"], vb["test_returns"], "{}", f.display());
            assert!(va.get("other_builds").is_none(), "{va}");
            assert_eq!(
                vb["other_builds"],
                serde_json::json!([other]),
                "{}",
                f.display()
            );
        } else if name.ends_with(".csv") || name.ends_with(".safetensors") {
            assert!(
                common::comparable(&a) == common::comparable(&b),
                "{} differs",
                f.display()
            );
        }
    }
}
