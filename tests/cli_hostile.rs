//! What a hostile user does to a results folder, a checkpoint or the output streams, as
//! cases: a closed or full stdout, a manifest that is not one, a checkpoint that cannot be
//! written or read, a done job with a file missing, stray folders, options that make no
//! sense. Each case asserts the exit code, a message naming the cause, and that what was
//! already written is intact. None of them depends on how fast the machine is.

mod common;

use common::{run, run_into, text, walk, write};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

const SWEEP: &str = "name: hostile
seeds: [0]
train_episodes: 3
test_episodes: 2
algorithms:
  abq: {kind: abq, trunk: [8], value_hidden: 4, branch_hidden: 4, learning_starts: 50, batch_size: 4, buffer_size: 500}
  td3: {kind: td3, actor_hidden: [8], critic_hidden: [8], start_steps: 100, batch_size: 4, buffer_size: 500}
envs:
  - id: Pendulum-v1
";

struct Folder {
    _dir: tempfile::TempDir,
    file: PathBuf,
    out: PathBuf,
}

/// The sweep file, and its results when `finished`.
fn folder(finished: bool) -> Folder {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "hostile.yaml", SWEEP);
    let out = dir.path().join("out");
    if finished {
        let o = run_into(&file, &out, &["--quiet"]);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    }
    Folder {
        _dir: dir,
        file,
        out,
    }
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Runs abq-bench with its stdout a pipe whose reader is gone before anything is written.
fn with_closed_stdout(args: &[&str]) -> Output {
    let mut child = common::bin()
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    Output {
        status,
        stdout: Vec::new(),
        stderr: err.into_bytes(),
    }
}

/// Runs abq-bench with its stdout on /dev/full.
fn with_full_stdout(args: &[&str]) -> Output {
    common::bin()
        .args(args)
        .stdout(
            std::fs::File::options()
                .write(true)
                .open("/dev/full")
                .unwrap(),
        )
        .output()
        .unwrap()
}

fn no_panic(o: &Output, what: &str) {
    assert!(
        !text(o).contains("panicked") && o.status.code() != Some(101),
        "{what}: {:?}: {}",
        o.status,
        text(o)
    );
}

#[test]
fn a_closed_stdout_ends_every_command_quietly_with_0() {
    let f = folder(true);
    let cases: Vec<Vec<&str>> = vec![
        vec!["env", "list"],
        vec!["validate", path(&f.file), "--jobs"],
        vec!["report", path(&f.out)],
        vec!["report", path(&f.out), "--format", "json"],
        vec!["status", path(&f.out)],
    ];
    for args in &cases {
        let o = with_closed_stdout(args);
        no_panic(&o, &args.join(" "));
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", text(&o));
        assert!(o.stderr.is_empty(), "{args:?}: quiet: {}", text(&o));
    }
}

#[test]
fn a_full_stdout_is_exit_1_naming_the_cause() {
    let f = folder(true);
    for args in [
        vec!["env", "list"],
        vec!["report", path(&f.out)],
        vec!["status", path(&f.out), "--json"],
    ] {
        let o = with_full_stdout(&args);
        no_panic(&o, &args.join(" "));
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", text(&o));
        assert!(
            text(&o).contains("writing to standard output") && text(&o).contains("No space"),
            "{args:?}: {}",
            text(&o)
        );
    }
}

#[test]
fn a_sweep_whose_log_reader_goes_away_still_finishes_its_jobs() {
    let f = folder(false);
    let reference = f.out.with_file_name("reference");
    let o = run_into(&f.file, &reference, &["--quiet"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    // Progress lines on stderr and the summary on stdout, both closed from the start.
    let mut child = common::bin()
        .args(["run", path(&f.file), "--out", path(&f.out), "--jobs", "1"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    drop(child.stderr.take());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(0), "{status:?}");
    common::assert_same_results(&reference, &f.out);
    // And on a full disk.
    let full = f.out.with_file_name("full");
    let o = common::bin()
        .args(["run", path(&f.file), "--out", path(&full)])
        .stdout(
            std::fs::File::options()
                .write(true)
                .open("/dev/full")
                .unwrap(),
        )
        .stderr(
            std::fs::File::options()
                .write(true)
                .open("/dev/full")
                .unwrap(),
        )
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{:?}", o.status);
    common::assert_same_results(&reference, &full);
}

/// Stops every job after `n` episodes; returns the run's output.
fn stop_after(f: &Folder, n: &str, extra: &[&str]) -> Output {
    let mut args = vec!["--quiet", "--max-episodes", n];
    args.extend_from_slice(extra);
    run_into(&f.file, &f.out, &args)
}

#[test]
fn a_manifest_of_absurd_size_is_refused_before_it_is_read() {
    let f = folder(false);
    assert_eq!(stop_after(&f, "1", &[]).status.code(), Some(3));
    let m = f
        .out
        .join("Pendulum-v1/abq/seed-0/checkpoint/checkpoint.json");
    std::fs::write(&m, vec![b' '; 3 << 20]).unwrap();
    let o = stop_after(&f, "1", &[]);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    assert!(
        text(&o).contains("checkpoint refused, starting over")
            && text(&o).contains("a manifest is at most"),
        "{}",
        text(&o)
    );
}

#[test]
fn exit_3_means_a_checkpoint_exists_and_exit_4_that_none_could_be_written() {
    let f = folder(false);
    let blocked = write(f.out.parent().unwrap(), "a-file", "in the way");
    let o = stop_after(&f, "1", &["--checkpoint-dir", path(&blocked)]);
    assert_eq!(o.status.code(), Some(4), "{}", text(&o));
    assert!(
        text(&o).contains("could not write the checkpoint")
            && text(&o).contains("WITHOUT a checkpoint"),
        "{}",
        text(&o)
    );
    assert_eq!(std::fs::read_to_string(&blocked).unwrap(), "in the way");
    assert!(
        !walk(f.out.parent().unwrap())
            .iter()
            .any(|p| p.to_string_lossy().ends_with(".tmp")),
        "no temp file is left behind"
    );
    // The same with a checkpoint folder that works: 3, and the checkpoint is there.
    let o = stop_after(&f, "1", &[]);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    assert!(f
        .out
        .join("Pendulum-v1/td3/seed-0/checkpoint/checkpoint.json")
        .is_file());
}

#[test]
fn an_unreadable_checkpoint_is_kept_and_reported_not_started_over() {
    let f = folder(false);
    assert_eq!(stop_after(&f, "2", &[]).status.code(), Some(3));
    let ck = f.out.join("Pendulum-v1/abq/seed-0/checkpoint");
    let state = walk(&ck)
        .into_iter()
        .find(|p| {
            p.file_name()
                .unwrap()
                .to_string_lossy()
                .starts_with("state-")
        })
        .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&state, std::fs::Permissions::from_mode(0o000)).unwrap();
    let before = std::fs::read(ck.join("checkpoint.json")).unwrap();
    // Root reads any file: run as an unprivileged user then, on a folder it may write.
    let root = unsafe_is_root();
    let mut cmd = if root {
        let mut c = Command::new("setpriv");
        c.args(["--reuid=65534", "--regid=65534", "--clear-groups"]);
        c.arg(env!("CARGO_BIN_EXE_abq-bench"));
        open_up(f.out.parent().unwrap());
        c
    } else {
        common::bin()
    };
    let o = cmd
        .args(["run", path(&f.file), "--out", path(&f.out), "--quiet"])
        .args(["--only", "Pendulum-v1/abq/*"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        text(&o).contains("cannot read the checkpoint (kept")
            && text(&o).contains("Permission denied")
            && !text(&o).contains("starting over"),
        "{}",
        text(&o)
    );
    assert_eq!(std::fs::read(ck.join("checkpoint.json")).unwrap(), before);
    // Readable again: the job resumes from it.
    std::fs::set_permissions(&state, std::fs::Permissions::from_mode(0o644)).unwrap();
    let o = run_into(&f.file, &f.out, &["--only", "Pendulum-v1/abq/*"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("resuming at episode 2"), "{}", text(&o));
}

fn unsafe_is_root() -> bool {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("Uid:"))
                .and_then(|l| l.split_whitespace().nth(2).map(|u| u == "0"))
        })
        .unwrap_or(false)
}

/// Every folder and file under `dir` writable by anyone (for the unprivileged run).
fn open_up(dir: &Path) {
    use std::os::unix::fs::PermissionsExt;
    let mut all = vec![dir.to_path_buf()];
    let mut i = 0;
    while i < all.len() {
        if let Ok(rd) = std::fs::read_dir(&all[i]) {
            all.extend(rd.flatten().map(|e| e.path()));
        }
        i += 1;
    }
    for p in all {
        let m = std::fs::metadata(&p).unwrap();
        if m.permissions().mode() & 0o777 == 0 {
            continue;
        }
        let mode = if m.is_dir() { 0o777 } else { 0o666 };
        std::fs::set_permissions(&p, std::fs::Permissions::from_mode(mode)).unwrap();
    }
}

#[test]
fn status_takes_env_steps_from_the_checkpoint_when_train_csv_lags_behind() {
    let f = folder(false);
    assert_eq!(stop_after(&f, "2", &[]).status.code(), Some(3));
    // What a kill -9 leaves: train.csv flushed earlier than the checkpoint.
    let csv = f.out.join("Pendulum-v1/abq/seed-0/train.csv");
    let t = std::fs::read_to_string(&csv).unwrap();
    let first_two: Vec<&str> = t.lines().take(2).collect();
    std::fs::write(&csv, first_two.join("\n") + "\n").unwrap();
    let s = run(&["status", path(&f.out), "--json"]);
    assert_eq!(s.status.code(), Some(0), "{}", text(&s));
    let v: serde_json::Value = serde_json::from_slice(&s.stdout).unwrap();
    let job = v["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|j| j["key"] == "Pendulum-v1/abq/seed-0")
        .unwrap();
    assert_eq!(job["state"], "resumable", "{job}");
    assert_eq!(job["env_steps"], 400, "two 200-step episodes: {job}");
}

#[test]
fn a_done_job_with_a_result_file_missing_is_refused_by_name() {
    for missing in ["train.csv", "test.csv"] {
        let f = folder(true);
        let job = f.out.join("Pendulum-v1/td3/seed-0");
        std::fs::remove_file(job.join(missing)).unwrap();
        let baseline = f.out.with_file_name("baseline.yaml");
        let w = run(&["check", path(&f.out), "--write-baseline", path(&baseline)]);
        assert_eq!(w.status.code(), Some(2), "{}", text(&w));
        for args in [
            vec!["status", path(&f.out)],
            vec!["report", path(&f.out)],
            vec!["run", path(&f.file), "--out", path(&f.out), "--quiet"],
        ] {
            let o = run(&args);
            assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
            assert!(
                text(&o).contains(&format!("seed-0/{missing}"))
                    && text(&o).contains("missing, though summary.json says the job is done"),
                "{args:?}: {}",
                text(&o)
            );
        }
        assert!(job.join("summary.json").is_file(), "nothing was deleted");
    }
}

#[test]
fn stray_empty_folders_are_not_jobs() {
    let f = folder(true);
    let clean = run(&["report", path(&f.out)]);
    assert_eq!(clean.status.code(), Some(0), "{}", text(&clean));
    for i in 0..300 {
        std::fs::create_dir_all(f.out.join(format!("Pendulum-v1/phantom{i}/seed-0"))).unwrap();
    }
    std::fs::create_dir_all(f.out.join("Nowhere-v0/abq/seed-3")).unwrap();
    for cmd in ["report", "status"] {
        let o = run(&[cmd, path(&f.out)]);
        assert_eq!(o.status.code(), Some(0), "{cmd}: {}", text(&o));
        assert!(
            !text(&o).contains("phantom") && !text(&o).contains("Nowhere"),
            "{cmd}: {}",
            text(&o)
        );
    }
    assert_eq!(run(&["report", path(&f.out)]).stdout, clean.stdout);
}

#[test]
fn options_that_make_no_sense_are_refused_with_exit_2() {
    let f = folder(false);
    for (args, words) in [
        (vec!["--jobs", "0"], "--jobs 0"),
        (vec!["--only", ""], "--only ''"),
        (vec!["--max-time", "0"], "--max-time 0"),
        (vec!["--max-time", "-1s"], "cannot be negative"),
        (vec!["--checkpoint-every", "-5m"], "cannot be negative"),
    ] {
        let mut all = vec!["run", path(&f.file), "--out", path(&f.out)];
        all.extend_from_slice(&args);
        let o = run(&all);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
        assert!(text(&o).contains(words), "{args:?}: {}", text(&o));
        assert!(!f.out.exists(), "{args:?}: nothing written");
    }
}

#[test]
fn status_names_a_checkpoint_that_run_would_refuse() {
    let f = folder(false);
    assert_eq!(stop_after(&f, "1", &[]).status.code(), Some(3));
    let ck = f
        .out
        .join("Pendulum-v1/abq/seed-0/checkpoint/checkpoint.json");
    let ours = std::fs::read_to_string(&ck).unwrap();
    let line = |f: &Folder| {
        let o = run(&["status", path(&f.out)]);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o));
        text(&o)
            .lines()
            .find(|l| l.starts_with("Pendulum-v1/abq/seed-0"))
            .map(str::to_string)
            .unwrap()
    };
    assert!(line(&f).contains("resumable"), "{}", line(&f));
    // Another build's checkpoint, sealed as it would seal it.
    let mut v: serde_json::Value = serde_json::from_str(&ours).unwrap();
    v["build_id"] = "0123456789abcdef-another-build".into();
    std::fs::write(&ck, common::sealed(v.clone())).unwrap();
    let l = line(&f);
    assert!(
        l.contains("restart") && l.contains("written by another build (0123456789ab, this is"),
        "{l}"
    );
    // A body that fails its digest.
    v["build_id"] = serde_json::from_str::<serde_json::Value>(&ours).unwrap()["build_id"].clone();
    v["episode"] = 7.into();
    std::fs::write(&ck, serde_json::to_string(&v).unwrap()).unwrap();
    let l = line(&f);
    assert!(
        l.contains("restart") && l.contains("checkpoint unusable ("),
        "{l}"
    );
}

// ---- Every write path, with a symlink, a FIFO or a folder in place of its file. ----

/// What a hostile user leaves where the harness will write a file.
#[derive(Debug, Clone, Copy)]
enum Trap {
    /// A symlink to a file of theirs (the victim).
    Symlink,
    /// A named pipe: opening it for writing waits for a reader for ever.
    Fifo,
    /// A folder.
    Folder,
}

const TRAPS: [Trap; 3] = [Trap::Symlink, Trap::Fifo, Trap::Folder];
const VICTIM: &str = "the victim's own data\n";

/// Plants `trap` at `p` (its folders made); symlinks point at `victim`.
fn plant(p: &Path, trap: Trap, victim: &Path) {
    std::fs::create_dir_all(p.parent().unwrap()).unwrap();
    match trap {
        Trap::Symlink => std::os::unix::fs::symlink(victim, p).unwrap(),
        Trap::Fifo => assert!(Command::new("mkfifo").arg(p).status().unwrap().success()),
        Trap::Folder => std::fs::create_dir(p).unwrap(),
    }
}

/// Runs abq-bench; a command still running after `limit` is killed and fails the test
/// (a hang is the failure looked for, not a measure of speed: the limit is generous).
fn run_bounded(args: &[&str], limit: std::time::Duration) -> Output {
    let logs = tempfile::tempdir().unwrap();
    let (out, err) = (logs.path().join("out"), logs.path().join("err"));
    let mut child = common::bin()
        .args(args)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out).unwrap())
        .stderr(std::fs::File::create(&err).unwrap())
        .spawn()
        .unwrap();
    let t = std::time::Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if t.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!(
                "{args:?} still running after {limit:?}: hung; stderr: {}",
                std::fs::read_to_string(&err).unwrap_or_default()
            );
        }
        std::thread::sleep(std::time::Duration::from_millis(50)); // poll interval
    };
    Output {
        status,
        stdout: std::fs::read(&out).unwrap(),
        stderr: std::fs::read(&err).unwrap(),
    }
}

/// The command failed cleanly (not 0, no panic or abort, not killed by a signal) with a
/// message naming `at`, the victim is untouched, and the trap is still what it was.
fn refused_by_name(o: &Output, what: &str, at: &Path, trap: Trap, victim: &Path) {
    let code = o.status.code();
    assert!(
        code.is_some_and(|c| c != 0 && c != 101 && c != 134),
        "{what}: {trap:?}: exit {:?}: {}",
        o.status,
        text(o)
    );
    no_panic(o, what);
    assert!(
        text(o).contains(path(at)),
        "{what}: {trap:?}: the message names {}: {}",
        at.display(),
        text(o)
    );
    assert_eq!(
        std::fs::read_to_string(victim).unwrap(),
        VICTIM,
        "{what}: {trap:?}: the victim was written through"
    );
    let m = std::fs::symlink_metadata(at).unwrap();
    let same = match trap {
        Trap::Symlink => m.file_type().is_symlink(),
        Trap::Fifo => std::os::unix::fs::FileTypeExt::is_fifo(&m.file_type()),
        Trap::Folder => m.is_dir(),
    };
    assert!(same, "{what}: {trap:?}: the trap was replaced");
}

const LIMIT: std::time::Duration = std::time::Duration::from_secs(300);

#[test]
fn no_write_of_run_follows_a_symlink_or_waits_on_a_fifo_or_lands_in_a_folder() {
    let job = "Pendulum-v1/abq/seed-0";
    // (file under OUT, extra options): every file a run of the job writes.
    let cases: &[(&str, &[&str])] = &[
        ("Pendulum-v1/abq/seed-0/.lock", &[]),
        ("Pendulum-v1/abq/seed-0/config.yaml", &[]),
        ("Pendulum-v1/abq/seed-0/train.csv", &[]),
        ("Pendulum-v1/abq/seed-0/test.csv", &[]),
        ("Pendulum-v1/abq/seed-0/summary.json", &[]),
        ("Pendulum-v1/abq/seed-0/failure.json", &[]),
        ("Pendulum-v1/abq/seed-0/agent.safetensors", &[]),
        ("Pendulum-v1/abq/seed-0/tb", &[]),
        (
            "Pendulum-v1/abq/seed-0/tb/events.out.tfevents.abq-bench",
            &[],
        ),
        ("jobs.json", &[]),
        (
            "Pendulum-v1/abq/seed-0/checkpoint",
            &["--max-episodes", "1"],
        ),
        (
            "Pendulum-v1/abq/seed-0/checkpoint/checkpoint.json",
            &["--max-episodes", "1"],
        ),
    ];
    for (file, extra) in cases {
        for trap in TRAPS {
            // A folder is what belongs at a folder's name.
            let a_folder = file.ends_with("/tb") || file.ends_with("/checkpoint");
            if a_folder && matches!(trap, Trap::Folder) {
                continue;
            }
            let f = folder(false);
            let victim = write(f.out.parent().unwrap(), "victim.txt", VICTIM);
            let at = f.out.join(file);
            plant(&at, trap, &victim);
            let mut args = vec!["run", path(&f.file), "--out", path(&f.out), "--quiet"];
            args.extend_from_slice(&["--only", "Pendulum-v1/abq/*"]);
            args.extend_from_slice(extra);
            let o = run_bounded(&args, LIMIT);
            refused_by_name(&o, file, &at, trap, &victim);
            let summary = std::fs::symlink_metadata(f.out.join(job).join("summary.json"));
            assert!(
                !summary.is_ok_and(|m| m.is_file()),
                "{file}: {trap:?}: the job was not reported done"
            );
        }
    }
}

#[test]
fn a_lock_linked_to_a_file_or_to_dev_zero_is_refused_by_name_with_exit_2() {
    // The two cases: the victim was truncated to 0 bytes, /dev/zero hung the run.
    for target in ["victim", "/dev/zero"] {
        let f = folder(false);
        let victim = write(f.out.parent().unwrap(), "victim.txt", VICTIM);
        let lock = f.out.join("Pendulum-v1/abq/seed-0/.lock");
        std::fs::create_dir_all(lock.parent().unwrap()).unwrap();
        let to = if target == "victim" {
            victim.clone()
        } else {
            PathBuf::from(target)
        };
        std::os::unix::fs::symlink(&to, &lock).unwrap();
        let o = run_bounded(
            &["run", path(&f.file), "--out", path(&f.out), "--quiet"],
            LIMIT,
        );
        assert_eq!(o.status.code(), Some(2), "{target}: {}", text(&o));
        assert!(
            text(&o).contains(&format!("{}: is a symbolic link", lock.display())),
            "{target}: {}",
            text(&o)
        );
        assert_eq!(std::fs::read_to_string(&victim).unwrap(), VICTIM);
        // The other job ran all the same.
        assert!(f.out.join("Pendulum-v1/td3/seed-0/summary.json").is_file());
    }
}

#[test]
fn no_write_of_report_check_tensorboard_or_play_follows_a_trap() {
    let f = folder(true);
    let job = f.out.join("Pendulum-v1/td3/seed-0");
    let plots = f.out.with_file_name("plots");
    let baseline = f.out.with_file_name("baseline.yaml");
    let video = f.out.with_file_name("v.gif");
    let partial = f.out.with_file_name("v.gif.partial");
    let tb = job.join("tb/events.out.tfevents.abq-bench");
    std::fs::remove_dir_all(job.join("tb")).unwrap();
    let report = |_: &Path| vec!["report", path(&f.out), "--plots", path(&plots)];
    let cases: Vec<(PathBuf, Vec<&str>)> = vec![
        (plots.join("Pendulum-v1.png"), report(&plots)),
        (plots.join("Pendulum-v1_steps.png"), report(&plots)),
        (
            baseline.clone(),
            vec!["check", path(&f.out), "--write-baseline", path(&baseline)],
        ),
        (tb.clone(), vec!["tensorboard", path(&f.out)]),
        (
            video.clone(),
            vec![
                "play",
                path(&job),
                "--video",
                path(&video),
                "--max-frames",
                "3",
            ],
        ),
        (
            partial.clone(),
            vec![
                "play",
                path(&job),
                "--video",
                path(&video),
                "--max-frames",
                "3",
            ],
        ),
    ];
    for (at, args) in &cases {
        for trap in TRAPS {
            let victim = write(f.out.parent().unwrap(), "victim.txt", VICTIM);
            plant(at, trap, &victim);
            let o = run_bounded(args, LIMIT);
            refused_by_name(&o, &args.join(" "), at, trap, &victim);
            match trap {
                Trap::Folder => std::fs::remove_dir(at).unwrap(),
                _ => std::fs::remove_file(at).unwrap(),
            }
        }
    }
}

/// The job's line of `status DIR --json`.
fn status_of(out: &Path, key: &str) -> (serde_json::Value, serde_json::Value) {
    let s = run(&["status", path(out), "--json"]);
    assert_eq!(s.status.code(), Some(0), "{}", text(&s));
    let v: serde_json::Value = serde_json::from_slice(&s.stdout).unwrap();
    let job = v["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|j| j["key"] == key)
        .cloned()
        .unwrap();
    (job, v)
}

#[test]
fn status_of_a_running_and_of_a_killed_job_reads_its_checkpoints_progress() {
    let dir = tempfile::tempdir().unwrap();
    let long = SWEEP
        .replace("train_episodes: 3", "train_episodes: 100000")
        .replace("  td3: {", "  #td3: {");
    let file = write(dir.path(), "long.yaml", &long);
    let out = dir.path().join("out");
    let mut child = common::bin()
        .args(["run", path(&file), "--out", path(&out), "--quiet"])
        .args(["--checkpoint-every", "1s"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let manifest = out.join("Pendulum-v1/abq/seed-0/checkpoint/checkpoint.json");
    common::wait_for(|| manifest.is_file(), std::time::Duration::from_secs(300));
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&manifest).unwrap()).unwrap();
    let (episode, steps) = (
        m["episode"].as_u64().unwrap(),
        m["env_steps"].as_u64().unwrap(),
    );
    assert!(episode > 0 && steps > 0, "{m}");
    let (job, _) = status_of(&out, "Pendulum-v1/abq/seed-0");
    assert_eq!(job["state"], "running", "{job}");
    assert!(job["episode"].as_u64().unwrap() >= episode, "{job}");
    assert!(job["env_steps"].as_u64().unwrap() >= steps, "{job}");
    assert!(job["steps_left"].as_u64().unwrap() > 0, "{job}");
    child.kill().unwrap();
    child.wait().unwrap();
    // kill -9: train.csv may hold fewer rows than the checkpoint, or none.
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&manifest).unwrap()).unwrap();
    let (job, all) = status_of(&out, "Pendulum-v1/abq/seed-0");
    assert_eq!(job["state"], "resumable", "{job}");
    assert_eq!(job["episode"], m["episode"], "{job}");
    assert_eq!(job["env_steps"], m["env_steps"], "{job}");
    assert!(job["steps_left"].as_u64().unwrap() > 0, "{job}");
    assert!(all["core_hours_left"].as_f64().unwrap() > 0.0, "{all}");
}

#[test]
fn a_checkpoint_that_cannot_be_updated_names_the_one_that_remains() {
    let f = folder(false);
    let only = ["--only", "Pendulum-v1/abq/*"];
    assert_eq!(stop_after(&f, "1", &only).status.code(), Some(3));
    // The next checkpoint's first file cannot be written (as on a full disk).
    let ck = f.out.join("Pendulum-v1/abq/seed-0/checkpoint");
    std::fs::create_dir(ck.join("state-2.safetensors")).unwrap();
    let before = std::fs::read(ck.join("checkpoint.json")).unwrap();
    let mut args = vec!["--max-episodes", "1"];
    args.extend_from_slice(&only);
    let o = run_into(&f.file, &f.out, &args);
    assert_eq!(o.status.code(), Some(3), "resumable: {}", text(&o));
    assert!(
        text(&o).contains("could not write the checkpoint")
            && text(&o).contains("state-2.safetensors")
            && text(&o).contains(
                "the checkpoint at episode 1 of 3 remains, and the next run resumes from it"
            )
            && !text(&o).contains("WITHOUT a checkpoint"),
        "{}",
        text(&o)
    );
    assert_eq!(std::fs::read(ck.join("checkpoint.json")).unwrap(), before);
    std::fs::remove_dir(ck.join("state-2.safetensors")).unwrap();
    let o = run_into(&f.file, &f.out, &only);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(
        text(&o).contains("resuming at episode 1 of 3"),
        "{}",
        text(&o)
    );
}

// ---- Checkpoints that are another build's, or another config's under a shared root. ----

/// The folders directly in `dir` whose names start with `prefix`.
fn named(dir: &Path, prefix: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.file_name().unwrap().to_string_lossy().starts_with(prefix))
        .collect();
    v.sort();
    v
}

#[test]
fn another_builds_checkpoint_is_moved_aside_until_the_job_is_done_and_any_build_rescues_it() {
    let reference = folder(true);
    let f = folder(false);
    let only = ["--only", "Pendulum-v1/abq/*"];
    let o = stop_after(&f, "2", &only);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    let job = f.out.join("Pendulum-v1/abq/seed-0");
    let m = job.join("checkpoint/checkpoint.json");
    let mut v: serde_json::Value = serde_json::from_slice(&std::fs::read(&m).unwrap()).unwrap();
    v["build_id"] = "f".repeat(64).into();
    std::fs::write(&m, common::sealed(v)).unwrap();
    // Refused (another build), and kept beside the job's own checkpoint folder.
    let o = stop_after(&f, "1", &only);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    let aside = job.join("checkpoint.build-ffffffffffff");
    assert!(
        text(&o).contains("checkpoint refused, starting over")
            && text(&o).contains(&format!("moved aside to {}", aside.display()))
            && text(&o).contains("--resume-any-build"),
        "{}",
        text(&o)
    );
    let kept: serde_json::Value =
        serde_json::from_slice(&std::fs::read(aside.join("checkpoint.json")).unwrap()).unwrap();
    assert_eq!(kept["episode"], 2, "{kept}");
    assert_eq!(named(&job, "checkpoint.build-").len(), 1);
    // This build's own checkpoint is at episode 1 now.
    let own: serde_json::Value = serde_json::from_slice(&std::fs::read(&m).unwrap()).unwrap();
    assert_eq!(own["episode"], 1, "{own}");
    // Asked to, the run takes the further one (episode 2 of the other build) and, once
    // the job is done, deletes every checkpoint of it.
    let o = run_into(&f.file, &f.out, &["--resume-any-build", only[0], only[1]]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(
        text(&o).contains("is further")
            && text(&o).contains("resuming at episode 2")
            && text(&o).contains("written by another build"),
        "{}",
        text(&o)
    );
    assert!(named(&job, "checkpoint").is_empty(), "{:?}", walk(&job));
    let (a, b) = (
        reference.out.join("Pendulum-v1/abq/seed-0/train.csv"),
        job.join("train.csv"),
    );
    assert_eq!(common::comparable(&a), common::comparable(&b));
}

/// The hostile sweep with ABQ's batch size set to `batch` (the same job keys, another
/// config).
fn with_batch(dir: &Path, name: &str, batch: u32) -> PathBuf {
    write(
        dir,
        name,
        &SWEEP.replace(
            "batch_size: 4, buffer_size: 500}\n  td3",
            &format!("batch_size: {batch}, buffer_size: 500}}\n  td3"),
        ),
    )
}

#[test]
fn a_shared_checkpoint_dir_keeps_each_configs_checkpoint_and_reads_the_unkeyed_one() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (
        with_batch(dir.path(), "a.yaml", 4),
        with_batch(dir.path(), "b.yaml", 8),
    );
    let ck = dir.path().join("ckpts");
    let ckarg = ["--only", "Pendulum-v1/abq/*", "--checkpoint-dir", path(&ck)];
    let go = |file: &Path, out: &str, extra: &[&str]| {
        let mut args = vec!["--quiet"];
        args.extend_from_slice(&ckarg);
        args.extend_from_slice(extra);
        run_into(file, &dir.path().join(out), &args)
    };
    for (file, out) in [(&a, "out-a"), (&b, "out-b")] {
        let o = go(file, out, &["--max-episodes", "1"]);
        assert_eq!(o.status.code(), Some(3), "{}", text(&o));
        assert!(!text(&o).contains("refused"), "{}", text(&o));
    }
    let seed = ck.join("Pendulum-v1/abq/seed-0");
    let keyed = named(&seed, "config-");
    assert_eq!(keyed.len(), 2, "one checkpoint per config: {:?}", walk(&ck));
    // Each sweep resumes its own.
    for (file, out) in [(&a, "out-a"), (&b, "out-b")] {
        let o = run_into(
            file,
            &dir.path().join(out),
            &[&ckarg[..], &["--max-episodes", "1"]].concat(),
        );
        assert_eq!(o.status.code(), Some(3), "{}", text(&o));
        assert!(text(&o).contains("resuming at episode 1"), "{}", text(&o));
    }
    // A checkpoint at the unkeyed path of earlier builds, of this config, is resumed; one
    // of another config there is left alone.
    let index: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("out-a/jobs.json")).unwrap())
            .unwrap();
    let hash = index["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|j| j["key"] == "Pendulum-v1/abq/seed-0")
        .unwrap()["config_hash"]
        .as_str()
        .unwrap()
        .to_string();
    let a_dir = seed.join(format!("config-{hash}"));
    assert!(keyed.contains(&a_dir), "{keyed:?}");
    for f in walk(&a_dir) {
        let name = f.file_name().unwrap().to_owned();
        if name != ".lock" {
            std::fs::rename(&f, seed.join(name)).unwrap();
        }
    }
    std::fs::remove_dir_all(&a_dir).unwrap();
    let o = go(&a, "out-a", &[]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("resuming at episode 2"), "{}", text(&o));
    assert!(!seed.join("checkpoint.json").exists(), "{:?}", walk(&ck));
    let left = walk(&ck);
    assert!(
        !left.is_empty() && left.iter().all(|p| !p.starts_with(&a_dir)),
        "b's checkpoint stays, a's is gone: {left:?}"
    );
    let o = go(&b, "out-b", &[]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("resuming at episode 2"), "{}", text(&o));
    assert!(walk(&ck).is_empty(), "{:?}", walk(&ck));
}

#[test]
fn a_checkpoint_held_by_another_sweep_is_busy_not_shared() {
    let dir = tempfile::tempdir().unwrap();
    let file = with_batch(dir.path(), "a.yaml", 4);
    let ck = dir.path().join("ckpts");
    let args = [
        "--quiet",
        "--only",
        "Pendulum-v1/abq/*",
        "--checkpoint-dir",
        path(&ck),
        "--max-episodes",
        "1",
    ];
    let o = run_into(&file, &dir.path().join("one"), &args);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    let keyed = named(&ck.join("Pendulum-v1/abq/seed-0"), "config-");
    assert_eq!(keyed.len(), 1);
    // Another sweep's run holds it (flock, as a run does); this one, into another --out,
    // leaves it alone.
    let mut holder = Command::new("flock")
        .arg(keyed[0].join(".lock"))
        .args(["-c", "echo held; exec sleep 600"])
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = [0u8; 5];
    holder.stdout.take().unwrap().read_exact(&mut line).unwrap();
    let before = std::fs::read(keyed[0].join("checkpoint.json")).unwrap();
    let o = run_into(&file, &dir.path().join("two"), &args);
    let _ = holder.kill();
    let _ = holder.wait();
    assert!(
        text(&o).contains("busy") && text(&o).contains(&keyed[0].display().to_string()),
        "{}",
        text(&o)
    );
    assert_eq!(
        std::fs::read(keyed[0].join("checkpoint.json")).unwrap(),
        before
    );
}

// ---- A job is done only with all its files. ----

#[test]
fn a_done_job_without_its_config_is_incomplete_for_status_and_run_runs_it_again() {
    let reference = folder(true);
    let f = folder(true);
    let job = f.out.join("Pendulum-v1/abq/seed-0");
    std::fs::remove_file(job.join("config.yaml")).unwrap();
    std::fs::remove_file(f.out.join("jobs.json")).unwrap();
    let s = run(&["status", path(&f.out)]);
    assert_eq!(s.status.code(), Some(0), "{}", text(&s));
    let line = text(&s)
        .lines()
        .find(|l| l.starts_with("Pendulum-v1/abq/seed-0"))
        .map(str::to_string)
        .unwrap_or_else(|| panic!("listed: {}", text(&s)));
    assert!(
        line.contains("incomplete") && line.contains("without config.yaml"),
        "{line}"
    );
    let (j, _) = status_of(&f.out, "Pendulum-v1/abq/seed-0");
    assert_eq!(j["state"], "incomplete", "{j}");
    assert_eq!(j["missing"], serde_json::json!(["config.yaml"]), "{j}");
    // `report` and `check` need only the summary and the two CSVs, which are there.
    assert_eq!(run(&["report", path(&f.out)]).status.code(), Some(0));
    let o = run_into(&f.file, &f.out, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(
        text(&o)
            .contains("config.yaml is missing: the folder is incomplete, so the job runs again")
            && text(&o).contains("1 done, 1 skipped"),
        "{}",
        text(&o)
    );
    assert!(job.join("config.yaml").is_file() && f.out.join("jobs.json").is_file());
    let (j, _) = status_of(&f.out, "Pendulum-v1/abq/seed-0");
    assert_eq!(j["state"], "done", "{j}");
    common::assert_same_results(&reference.out, &f.out);
}

#[test]
fn a_results_folder_deleted_while_a_job_runs_comes_back_whole() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(
        dir.path(),
        "long.yaml",
        &SWEEP.replace("train_episodes: 3", "train_episodes: 30"),
    );
    let (out, reference) = (dir.path().join("out"), dir.path().join("reference"));
    let o = run_into(&file, &reference, &["--quiet"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let mut child = common::bin()
        .args(["run", path(&file), "--out", path(&out), "--jobs", "1"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let pid = child.id().to_string();
    let (mut so, mut se) = (child.stdout.take().unwrap(), child.stderr.take().unwrap());
    let drain_out = std::thread::spawn(move || {
        let mut t = String::new();
        let _ = so.read_to_string(&mut t);
        t
    });
    let drain_err = std::thread::spawn(move || {
        let mut t = String::new();
        let _ = se.read_to_string(&mut t);
        t
    });
    // Once the first job has written its config, stop the process, delete the whole
    // results folder, and let it go on.
    let first = out.join("Pendulum-v1/abq/seed-0");
    let t = std::time::Instant::now();
    while !first.join("config.yaml").is_file() && child.try_wait().unwrap().is_none() {
        assert!(t.elapsed().as_secs() < 300, "timed out");
        std::thread::sleep(std::time::Duration::from_millis(5)); // poll interval
    }
    let kill = |sig: &str| {
        assert!(Command::new("kill")
            .args([sig, &pid])
            .status()
            .unwrap()
            .success())
    };
    kill("-STOP");
    let mid_job = !first.join("summary.json").exists() && first.join("config.yaml").is_file();
    std::fs::remove_dir_all(&out).unwrap();
    kill("-CONT");
    let status = child.wait().unwrap();
    let said = drain_out.join().unwrap() + &drain_err.join().unwrap();
    assert_eq!(status.code(), Some(0), "{said}");
    if mid_job {
        assert!(
            said.contains("config.yaml") && said.contains("deleted while the job ran"),
            "{said}"
        );
    }
    // Every job folder with a summary has all its files; the job list is back.
    for key in ["Pendulum-v1/abq/seed-0", "Pendulum-v1/td3/seed-0"] {
        let d = out.join(key);
        if d.join("summary.json").exists() {
            for f in [
                "config.yaml",
                "train.csv",
                "test.csv",
                "agent.safetensors",
                "tb",
            ] {
                assert!(d.join(f).exists(), "{key}: {f} missing: {said}");
            }
        }
    }
    assert!(out.join("jobs.json").is_file(), "{said}");
    // status lists every job; a rerun finishes whatever is missing, to the same results.
    let s = run(&["status", path(&out)]);
    assert_eq!(s.status.code(), Some(0), "{}", text(&s));
    assert!(
        text(&s).contains("Pendulum-v1/abq/seed-0") && text(&s).contains("Pendulum-v1/td3/seed-0"),
        "{}",
        text(&s)
    );
    let o = run_into(&file, &out, &["--quiet"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    common::assert_same_results(&reference, &out);
}
