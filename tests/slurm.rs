//! `abq-bench slurm`: the array script and jobs.tsv it writes, resubmits that skip done
//! jobs, sbatch missing or refusing, the script run as a task would run it; and, with
//! ABQ_SLURM_TEST=1 (scripts/test.sh sets it when root), a real one-node cluster
//! (scripts/slurm-local.sh) running seed 0 of experiments/ci.yaml's Pendulum jobs as an
//! array, with one task requeued mid-job, into the same files as a local `run`.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_abq-bench");
/// The four jobs of experiments/ci.yaml the cluster test runs (Pendulum, seed 0).
const CI_ONLY: &str = "Pendulum-v1/*/seed-0";
const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn bin() -> Command {
    Command::new(BIN)
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// Four tiny Pendulum jobs: abq and td3, seeds 0 and 1 (indices 0..4 in that order).
const TINY: &str = "name: tiny
seeds: [0, 1]
train_episodes: 3
test_episodes: 2
algorithms:
  abq: {kind: abq, trunk: [32], value_hidden: 16, branch_hidden: 16, learning_starts: 100, batch_size: 16, buffer_size: 5000}
  td3: {kind: td3, actor_hidden: [32], critic_hidden: [32], start_steps: 100, batch_size: 16, buffer_size: 5000}
envs:
  - id: Pendulum-v1
";

fn write(dir: &Path, name: &str, body: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, body).unwrap();
    p
}

fn slurm(file: &Path, out: &Path, extra: &[&str]) -> Output {
    bin()
        .args([
            "slurm",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .args(extra)
        .output()
        .unwrap()
}

fn script(out: &Path) -> String {
    std::fs::read_to_string(out.join("slurm/sweep.sbatch")).unwrap()
}

fn sbatch_line<'a>(script: &'a str, option: &str) -> Option<&'a str> {
    script
        .lines()
        .find_map(|l| l.strip_prefix(&format!("#SBATCH --{option}=")))
}

fn tsv(out: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(out.join("slurm/jobs.tsv"))
        .unwrap()
        .lines()
        .map(|l| l.split('\t').map(str::to_string).collect())
        .collect()
}

#[test]
fn writes_an_array_script_and_the_index_map() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "tiny.yaml", TINY);
    let out = dir.path().join("out");
    let o = slurm(
        &file,
        &out,
        &[
            "--time",
            "02:00:00",
            "--partition",
            "gpu-free",
            "--account",
            "lab",
            "--max-parallel",
            "2",
            "--sbatch-arg=--qos=long",
            "--sbatch-arg",
            "--mail-type=END",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let path = out.join("slurm/sweep.sbatch");
    let t = text(&o);
    assert!(t.contains(&format!("wrote {}", path.display())), "{t}");
    assert!(
        t.contains(&format!("submit with: sbatch {}", path.display())),
        "{t}"
    );
    let s = script(&out);
    assert!(s.starts_with("#!/bin/bash\n"), "{s}");
    assert_eq!(sbatch_line(&s, "array"), Some("0-3%2"));
    assert_eq!(sbatch_line(&s, "time"), Some("02:00:00"));
    assert_eq!(sbatch_line(&s, "partition"), Some("gpu-free"));
    assert_eq!(sbatch_line(&s, "account"), Some("lab"));
    assert_eq!(sbatch_line(&s, "cpus-per-task"), Some("1"));
    assert_eq!(sbatch_line(&s, "signal"), Some("B:TERM@300"));
    assert_eq!(sbatch_line(&s, "open-mode"), Some("append"));
    assert_eq!(sbatch_line(&s, "qos"), Some("long"));
    assert_eq!(sbatch_line(&s, "mail-type"), Some("END"));
    assert!(s.contains("\n#SBATCH --requeue\n"), "{s}");
    let logs = out.join("slurm/logs");
    assert!(logs.is_dir());
    assert_eq!(
        sbatch_line(&s, "output"),
        Some(format!("{}/%A_%a.out", logs.display()).as_str())
    );
    // Tiny buffers: the base dominates, a few hundred MB.
    let mem: u64 = sbatch_line(&s, "mem")
        .and_then(|m| m.strip_suffix('M'))
        .unwrap()
        .parse()
        .unwrap();
    assert!((256..600).contains(&mem), "{mem}");
    // The same binary on the same file, by absolute paths, one thread.
    let canon = std::fs::canonicalize(&file).unwrap();
    assert!(s.contains(&format!("\nBIN={BIN}\n")), "{s}");
    assert!(s.contains(&format!("\nFILE={}\n", canon.display())), "{s}");
    assert!(s.contains(&format!("\nOUT={}\n", out.display())), "{s}");
    assert!(
        s.contains(r#""$BIN" run "$FILE" --out "$OUT" --job-index "$task" &"#),
        "{s}"
    );
    assert!(s.contains("OPENBLAS_NUM_THREADS=1"), "{s}");
    assert!(s.contains("scontrol requeue \"$SLURM_JOB_ID\""), "{s}");
    // #SBATCH lines must all come before the first command, or sbatch ignores them.
    let first_cmd = s
        .lines()
        .position(|l| !l.is_empty() && !l.starts_with('#'))
        .unwrap();
    let last_directive = s
        .lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("#SBATCH"))
        .map(|(i, _)| i)
        .max()
        .unwrap();
    assert!(last_directive < first_cmd);
    let syntax = Command::new("bash").arg("-n").arg(&path).output().unwrap();
    assert!(syntax.status.success(), "{}", text(&syntax));

    let rows = tsv(&out);
    assert_eq!(
        rows[0],
        [
            "index",
            "key",
            "env",
            "algo",
            "seed",
            "config_hash",
            "mem_mib",
            "state"
        ]
    );
    let keys: Vec<&str> = rows[1..].iter().map(|r| r[1].as_str()).collect();
    assert_eq!(
        keys,
        [
            "Pendulum-v1/abq/seed-0",
            "Pendulum-v1/abq/seed-1",
            "Pendulum-v1/td3/seed-0",
            "Pendulum-v1/td3/seed-1"
        ]
    );
    for (i, r) in rows[1..].iter().enumerate() {
        assert_eq!(r[0], i.to_string());
        assert_eq!(r[7], "queued");
        assert_eq!(r[5].len(), 16, "config hash {r:?}");
    }
}

#[test]
fn memory_comes_from_the_buffer_unless_given() {
    let dir = tempfile::tempdir().unwrap();
    let big = TINY.replace("buffer_size: 5000}", "buffer_size: 1000000}");
    let file = write(dir.path(), "big.yaml", &big);
    let out = dir.path().join("out");
    let o = slurm(&file, &out, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let mem = |out: &Path| -> u64 {
        sbatch_line(&script(out), "mem")
            .and_then(|m| m.strip_suffix('M'))
            .unwrap()
            .parse()
            .unwrap()
    };
    // Pendulum's 1e6 transitions: 30 MB (abq, u8 bins) and 33 MB (td3, f32 actions).
    let rows = tsv(&out);
    let td3: u64 = rows[3][6].parse().unwrap();
    let abq: u64 = rows[1][6].parse().unwrap();
    assert!(td3 > abq, "{rows:?}");
    assert_eq!(mem(&out), td3, "the array asks for its largest job");
    let o = slurm(&file, &out, &["--mem", "4G"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert_eq!(mem(&out), 4096);
}

#[test]
fn a_sweep_too_big_for_this_machine_still_goes_to_the_cluster() {
    // 5e10 transitions (about 1.5 TB) fit no machine here: `validate` and `run` refuse
    // the file naming the key, but `slurm` sizes tasks for the compute nodes, not for the
    // machine it runs on (a login node, typically).
    let dir = tempfile::tempdir().unwrap();
    let huge = TINY.replace("buffer_size: 5000}", "buffer_size: 50000000000}");
    let file = write(dir.path(), "huge.yaml", &huge);
    let v = bin()
        .args(["validate", file.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(v.status.code(), Some(2), "{}", text(&v));
    assert!(
        text(&v).contains("buffer_size") && text(&v).contains("this machine has"),
        "{}",
        text(&v)
    );
    let out = dir.path().join("out");
    let o = slurm(&file, &out, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let mem: u64 = sbatch_line(&script(&out), "mem")
        .and_then(|m| m.strip_suffix('M'))
        .unwrap()
        .parse()
        .unwrap();
    assert!(mem > 1_000_000, "{mem}M for 5e10 transitions");
}

#[test]
fn a_resubmit_runs_only_what_is_not_done() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "tiny.yaml", TINY);
    let out = dir.path().join("out");
    let o = bin()
        .args([
            "run",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .args(["--quiet", "--only", "abq/seed-0"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let o = slurm(&file, &out, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("1 done, 3 to run"), "{}", text(&o));
    assert_eq!(sbatch_line(&script(&out), "array"), Some("1-3"));
    let states: Vec<String> = tsv(&out)[1..].iter().map(|r| r[7].clone()).collect();
    assert_eq!(states, ["done", "queued", "queued", "queued"]);

    // --only keeps the file's indices.
    let o = slurm(&file, &out, &["--only", "td3"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert_eq!(sbatch_line(&script(&out), "array"), Some("2-3"));
    let states: Vec<String> = tsv(&out)[1..].iter().map(|r| r[7].clone()).collect();
    assert_eq!(states, ["not-selected", "not-selected", "queued", "queued"]);
    let o = slurm(&file, &out, &["--only", "*/seed-1"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert_eq!(sbatch_line(&script(&out), "array"), Some("1,3"));

    // Nothing left: no script to submit by mistake.
    let o = slurm(&file, &out, &["--only", "abq/seed-0", "--submit"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("nothing to submit"), "{}", text(&o));
    assert!(!out.join("slurm/sweep.sbatch").exists());

    // A folder made by another config is refused, as `run` refuses it.
    let other = write(
        dir.path(),
        "other.yaml",
        &TINY.replace(
            "batch_size: 16, buffer_size: 5000}\n  td3",
            "batch_size: 32, buffer_size: 5000}\n  td3",
        ),
    );
    let o = slurm(&other, &out, &[]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        text(&o).contains("made by a different config"),
        "{}",
        text(&o)
    );
}

#[test]
fn unusable_options_exit_2_naming_the_option() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "tiny.yaml", TINY);
    let out = dir.path().join("out");
    for (args, says) in [
        (&["--time", "12:00"][..], "--time"),
        (&["--time", "00:04:00"][..], "--grace"),
        (&["--mem", "4X"][..], "--mem"),
        (&["--only", "Humanoid"][..], "--only"),
        (&["--partition", "a b"][..], "--partition"),
        (&["--cpus-per-task", "0"][..], "--cpus-per-task"),
        (&["--max-parallel", "0"][..], "--max-parallel"),
    ] {
        let o = slurm(&file, &out, args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
        assert!(text(&o).contains(says), "{args:?}: {}", text(&o));
    }
    let o = slurm(&dir.path().join("missing.yaml"), &out, &[]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(!out.join("slurm/sweep.sbatch").exists());
}

/// A folder holding a fake `sbatch` (and nothing else) to put first on PATH.
fn fake_sbatch(dir: &Path, body: &str) -> PathBuf {
    let bin = dir.join("fakebin");
    std::fs::create_dir_all(&bin).unwrap();
    let p = bin.join("sbatch");
    std::fs::write(&p, format!("#!/bin/sh\n{body}\n")).unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
    bin
}

#[test]
fn submit_reports_sbatch_missing_refusing_or_the_array_id() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "tiny.yaml", TINY);
    let out = dir.path().join("out");
    let args = [
        "slurm",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--submit",
    ];

    let empty = dir.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let o = bin().args(args).env("PATH", &empty).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let t = text(&o);
    assert!(
        t.contains("`sbatch` was not found") && t.contains("slurm-client"),
        "{t}"
    );
    assert!(
        out.join("slurm/sweep.sbatch").exists(),
        "the script is written anyway"
    );

    let refusing = fake_sbatch(
        &dir.path().join("r"),
        "echo 'sbatch: error: invalid partition specified: nope' >&2\nexit 1",
    );
    let o = bin().args(args).env("PATH", &refusing).output().unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    let t = text(&o);
    assert!(
        t.contains("sbatch refused") && t.contains("invalid partition specified: nope"),
        "{t}"
    );

    let log = dir.path().join("sbatch-args");
    let taking = fake_sbatch(
        &dir.path().join("t"),
        &format!("echo \"$@\" > {}\necho '4242;cluster'", log.display()),
    );
    let o = bin().args(args).env("PATH", &taking).output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(
        text(&o).contains("submitted array 4242 (4 tasks)"),
        "{}",
        text(&o)
    );
    let called = std::fs::read_to_string(&log).unwrap();
    assert_eq!(
        called.trim(),
        format!("--parsable {}", out.join("slurm/sweep.sbatch").display())
    );
}

/// Runs sweep.sbatch as Slurm would run array task `task` (no scontrol on PATH: the
/// requeue branch is not taken).
fn run_task(out: &Path, task: usize) -> Output {
    Command::new("bash")
        .arg(out.join("slurm/sweep.sbatch"))
        .env("SLURM_ARRAY_TASK_ID", task.to_string())
        .env("SLURM_JOB_ID", "1")
        .env("PATH", "/usr/bin:/bin")
        .output()
        .unwrap()
}

#[test]
fn the_script_runs_exactly_its_job_and_a_done_job_exits_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "tiny.yaml", TINY);
    let out = dir.path().join("out");
    let o = slurm(&file, &out, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let o = run_task(&out, 2);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("abq-bench exited 0"), "{}", text(&o));
    assert!(out.join("Pendulum-v1/td3/seed-0/summary.json").exists());
    for other in ["abq/seed-0", "abq/seed-1", "td3/seed-1"] {
        assert!(!out.join("Pendulum-v1").join(other).exists(), "{other}");
    }
    let o = run_task(&out, 2);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("1 skipped"), "{}", text(&o));

    // An index past the file's jobs, and a file edited after the script was written.
    let o = run_task(&out, 4);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("has 4 jobs"), "{}", text(&o));
    std::fs::write(&file, TINY.replace("seeds: [0, 1]", "seeds: [1, 0]")).unwrap();
    let o = run_task(&out, 0);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        text(&o).contains("changed since this script was written"),
        "{}",
        text(&o)
    );
    assert!(!out.join("Pendulum-v1/abq").exists());
}

#[test]
fn the_script_forwards_the_time_limit_term_to_abq_bench() {
    let dir = tempfile::tempdir().unwrap();
    // Long enough to be caught mid-training.
    let file = write(
        dir.path(),
        "long.yaml",
        &TINY.replace("train_episodes: 3", "train_episodes: 400"),
    );
    let out = dir.path().join("out");
    let o = slurm(&file, &out, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    // A scontrol that says the job is RUNNING (the time-limit warning's case) and logs
    // what it is asked.
    let calls = dir.path().join("scontrol-calls");
    let fake = dir.path().join("fakebin");
    std::fs::create_dir_all(&fake).unwrap();
    let sc = fake.join("scontrol");
    std::fs::write(
        &sc,
        format!(
            "#!/bin/sh\necho \"$@\" >> {}\n[ \"$1\" = show ] && echo 'JobId=7 JobState=RUNNING'\nexit 0\n",
            calls.display()
        ),
    )
    .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&sc, std::fs::Permissions::from_mode(0o755)).unwrap();
    let log = dir.path().join("task.log");
    let mut child = Command::new("bash")
        .arg(out.join("slurm/sweep.sbatch"))
        .env("SLURM_ARRAY_TASK_ID", "0")
        .env("SLURM_JOB_ID", "7")
        .env("PATH", format!("{}:/usr/bin:/bin", fake.display()))
        .stdout(std::fs::File::create(&log).unwrap())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // config.yaml is written once abq-bench has its signal handlers: mid-job from then.
    let t = Instant::now();
    while !out.join("Pendulum-v1/abq/seed-0/config.yaml").exists() {
        assert!(
            t.elapsed() < Duration::from_secs(600),
            "the job never started"
        );
        std::thread::sleep(Duration::from_millis(20)); // poll
    }
    // What `--signal=B:TERM@grace` does: TERM to the batch shell only.
    let st = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
    let status = child.wait().unwrap();
    let log = std::fs::read_to_string(&log).unwrap();
    assert!(
        !out.join("Pendulum-v1/abq/seed-0/summary.json").exists(),
        "stopped mid-job: {log}"
    );
    let calls = std::fs::read_to_string(&calls).unwrap_or_default();
    assert!(calls.contains("show job 7"), "{calls}");
    if log.contains("abq-bench exited 3 ") {
        // Stopped with a checkpoint: the task requeues itself.
        assert!(calls.contains("requeue 7"), "{calls}");
        assert_eq!(status.code(), Some(0), "{log}");
    } else {
        // Without SIGTERM handling abq-bench dies of the forwarded signal: no requeue.
        assert!(log.contains("abq-bench exited 143 "), "{log}");
        assert!(!calls.contains("requeue"), "{calls}");
        assert_eq!(status.code(), Some(143), "{log}");
    }
}

// ---------------------------------------------------------------------------------
// The real cluster.

/// Starts the local cluster and stops it when dropped (pass or fail), unless it was
/// running before the test.
struct Cluster {
    started: bool,
}

fn slurm_local(cmd: &str) -> Output {
    Command::new("bash")
        .arg(Path::new(ROOT).join("scripts/slurm-local.sh"))
        .arg(cmd)
        .output()
        .unwrap()
}

impl Cluster {
    fn start() -> Cluster {
        let was_up = slurm_local("status").status.success();
        let o = slurm_local("start");
        // Stop whatever part came up even if start failed.
        let c = Cluster { started: !was_up };
        assert!(o.status.success(), "slurm-local.sh start:\n{}", text(&o));
        eprintln!("{}", text(&o));
        c
    }

    fn stop(mut self) {
        if self.started {
            self.started = false;
            let o = slurm_local("stop");
            assert!(o.status.success(), "slurm-local.sh stop:\n{}", text(&o));
        }
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        if self.started {
            let o = slurm_local("stop");
            eprintln!("slurm-local.sh stop (cleanup):\n{}", text(&o));
        }
    }
}

fn sh(cmd: &str, args: &[&str]) -> String {
    let o = Command::new(cmd).args(args).output().unwrap();
    assert!(o.status.success(), "{cmd} {args:?}: {}", text(&o));
    String::from_utf8_lossy(&o.stdout).to_string()
}

/// `task id -> state` of every task of `array` Slurm still knows (MinJobAge keeps
/// finished ones for five minutes).
fn tasks(array: &str) -> BTreeMap<String, (String, String)> {
    sh(
        "squeue",
        &["-h", "--states=all", "-j", array, "-o", "%i %T %r"],
    )
    .lines()
    .filter_map(|l| {
        let mut w = l.split_whitespace();
        Some((
            w.next()?.to_string(),
            (w.next()?.to_string(), w.next().unwrap_or("").to_string()),
        ))
    })
    .collect()
}

const FINAL: &[&str] = &[
    "COMPLETED",
    "FAILED",
    "CANCELLED",
    "TIMEOUT",
    "OUT_OF_MEMORY",
    "NODE_FAIL",
    "BOOT_FAIL",
    "DEADLINE",
    "PREEMPTED",
];

/// Waits (bounded) until all `n` tasks of `array` are in a final state; `tick` runs
/// every poll with the current states.
fn wait_array(
    array: &str,
    n: usize,
    limit: Duration,
    mut tick: impl FnMut(&BTreeMap<String, (String, String)>),
) -> BTreeMap<String, (String, String)> {
    let t = Instant::now();
    loop {
        let s = tasks(array);
        tick(&s);
        if s.len() == n && s.values().all(|(st, _)| FINAL.contains(&st.as_str())) {
            return s;
        }
        assert!(
            t.elapsed() < limit,
            "array {array} not finished after {limit:?}: {s:?}\n{}",
            sh("squeue", &[])
        );
        std::thread::sleep(Duration::from_millis(100)); // poll squeue
    }
}

fn submit_ci(out: &Path) -> String {
    let o = bin()
        .args([
            "slurm",
            &format!("{ROOT}/experiments/ci.yaml"),
            "--only",
            CI_ONLY,
            "--out",
            out.to_str().unwrap(),
            "--submit",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    eprintln!("{}", text(&o));
    text(&o)
        .lines()
        .find_map(|l| l.strip_prefix("submitted array "))
        .and_then(|l| l.split_whitespace().next())
        .unwrap_or_else(|| panic!("no array id in {}", text(&o)))
        .to_string()
}

fn files(root: &Path, skip: &str) -> Vec<PathBuf> {
    fn walk(p: &Path, root: &Path, skip: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(p).unwrap().flatten() {
            let q = e.path();
            if q == skip {
                continue;
            }
            if q.is_dir() {
                walk(&q, root, skip, out);
            } else {
                out.push(q.strip_prefix(root).unwrap().to_path_buf());
            }
        }
    }
    let mut v = Vec::new();
    walk(root, root, &root.join(skip), &mut v);
    v.sort();
    v
}

/// The two results folders hold the same files with the same bytes, wall-clock fields
/// aside (`DIR/slurm/` is the array's own folder and not compared).
fn assert_same_results(local: &Path, cluster: &Path) {
    let (a, b) = (files(local, "slurm"), files(cluster, "slurm"));
    assert_eq!(a, b, "same file names");
    assert!(a.iter().filter(|p| p.ends_with("summary.json")).count() == 4);
    for rel in &a {
        let (x, y) = (local.join(rel), cluster.join(rel));
        assert!(
            common::comparable(&x) == common::comparable(&y),
            "{} differs",
            rel.display()
        );
    }
}

#[test]
fn ci_sweep_on_a_local_slurm_cluster_matches_a_local_run() {
    if std::env::var("ABQ_SLURM_TEST").as_deref() != Ok("1") {
        eprintln!(
            "skipped: set ABQ_SLURM_TEST=1 (as root) to run the sweep on a local Slurm cluster"
        );
        return;
    }
    let cluster = Cluster::start();
    let dir = tempfile::tempdir().unwrap();
    let local = dir.path().join("local");
    let t = Instant::now();
    let o = bin()
        .args([
            "run",
            &format!("{ROOT}/experiments/ci.yaml"),
            "--only",
            CI_ONLY,
            "--out",
            local.to_str().unwrap(),
            "--quiet",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    // The array does what the local run did, one job per task: scheduling aside, it takes
    // about as long on this machine, however fast or loaded it is.
    let limit = Duration::from_secs(300) + 10 * t.elapsed();

    // 1. The whole array, untouched.
    let out = dir.path().join("cluster");
    let array = submit_ci(&out);
    let mut shown = false;
    let end = wait_array(&array, 4, limit, |s| {
        if !shown && s.values().any(|(st, _)| st == "RUNNING") {
            eprintln!("squeue while the array runs:\n{}", sh("squeue", &[]));
            shown = true;
        }
    });
    // squeue's `%i` of a task, `<array>_<index>`, is the log's `%A_%a`.
    let logs = |out: &Path, task: &str| {
        std::fs::read_to_string(out.join("slurm/logs").join(format!("{task}.out")))
            .unwrap_or_default()
    };
    for (task, (st, _)) in &end {
        assert_eq!(st, "COMPLETED", "{task}: {}", logs(&out, task));
    }
    assert_same_results(&local, &out);
    let o = slurm_args_ci(&out);
    assert!(
        text(&o).contains("4 done, 0 to run") && text(&o).contains("nothing to submit"),
        "{}",
        text(&o)
    );

    // 2. One task requeued while it runs (after it wrote its config, before its summary):
    // killed, pending again, started again, and the same files in the end.
    let out = dir.path().join("requeued");
    let array = submit_ci(&out);
    let rows = tsv(&out);
    let mut victim: Option<String> = None;
    let end = wait_array(&array, 4, limit, |s| {
        if victim.is_none() {
            for (task, (st, _)) in s {
                let Some(k) = task.strip_prefix(&format!("{array}_")) else {
                    continue;
                };
                let Ok(k) = k.parse::<usize>() else { continue };
                let job = out.join(&rows[k + 1][1]);
                if st == "RUNNING"
                    && job.join("config.yaml").exists()
                    && !job.join("summary.json").exists()
                {
                    sh("scontrol", &["requeue", task]);
                    eprintln!("requeued {task} ({}) mid-job", rows[k + 1][1]);
                    victim = Some(task.clone());
                    break;
                }
            }
        }
        // Slurm holds a requeued job back for two minutes; let it start now.
        for (task, (st, reason)) in s {
            if st == "PENDING" && reason == "BeginTime" {
                let _ = Command::new("scontrol")
                    .args(["update", &format!("JobId={task}"), "StartTime=now"])
                    .output();
            }
        }
    });
    let victim = victim.expect("no task was caught running mid-job");
    for (task, (st, _)) in &end {
        assert_eq!(st, "COMPLETED", "{task}: {}", logs(&out, task));
    }
    let log = logs(&out, &victim);
    assert!(log.contains("DUE TO JOB REQUEUE"), "{log}");
    assert!(
        log.contains(", restart 0,") && log.contains(", restart 1,"),
        "{log}"
    );
    assert_same_results(&local, &out);
    cluster.stop();
}

fn slurm_args_ci(out: &Path) -> Output {
    bin()
        .args([
            "slurm",
            &format!("{ROOT}/experiments/ci.yaml"),
            "--only",
            CI_ONLY,
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap()
}
