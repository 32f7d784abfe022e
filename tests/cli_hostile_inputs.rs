//! What a hostile user types, as cases: names and paths that would inject shell code into
//! the Slurm script, counts that would size an allocation past any machine, options that
//! make no sense, input files that are not files (`/dev/zero`), and a stdout that goes
//! away while `play` records a video. Each case asserts the documented exit code (2 for
//! unusable input, never 101 or 134), the message, and what was (not) written.

mod common;

use common::{run, text, write};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

const SWEEP: &str = "name: hostile
seeds: [0]
train_episodes: 3
test_episodes: 2
algorithms:
  abq: {kind: abq, trunk: [8], value_hidden: 4, branch_hidden: 4, learning_starts: 50, batch_size: 4, buffer_size: 500}
envs:
  - id: Pendulum-v1
";

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Asserts exit 2, no panic or abort, and a message containing each of `needles`.
fn unusable(o: &Output, needles: &[&str]) {
    let t = text(o);
    assert_eq!(o.status.code(), Some(2), "{t}");
    assert!(!t.contains("panicked"), "{t}");
    for n in needles {
        assert!(t.contains(n), "expected {n:?} in: {t}");
    }
}

fn paper_job(env: &str, algo: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("results/paper/{env}/{algo}/seed-0"))
}

fn paper() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("results/paper")
}

// ---- bad case 1: the Slurm script -------------------------------------------------

/// Runs the written array script as task 0 with bash, in `cwd`, with a sweep file that
/// no longer matches its checksum: the script must stop at that check (exit 2) having
/// run nothing else.
fn run_script_as_task(script: &Path, cwd: &Path) -> Output {
    Command::new("bash")
        .arg(script)
        .current_dir(cwd)
        .env("SLURM_ARRAY_TASK_ID", "0")
        .env("SLURM_JOB_ID", "1")
        .stdin(Stdio::null())
        .output()
        .unwrap()
}

#[test]
fn a_newline_in_the_sweep_path_is_refused_not_pasted_into_the_script() {
    let dir = tempfile::tempdir().unwrap();
    let inj = dir.path().join("inj");
    std::fs::create_dir(&inj).unwrap();
    let file = write(&inj, "nl2\ntouch pwned\n#.yaml", SWEEP);
    let out = dir.path().join("out");
    let o = run(&["slurm", s(&file), "--out", s(&out)]);
    unusable(&o, &["control character", "rename it"]);
    let script = out.join("slurm/sweep.sbatch");
    if script.exists() {
        // (Before the fix: the script was written, and running it ran the line.)
        run_script_as_task(&script, dir.path());
    }
    assert!(!script.exists(), "no script is written");
    assert!(!dir.path().join("pwned").exists());
}

#[test]
fn shell_syntax_in_paths_stays_data_in_the_script_and_the_submit_line() {
    let dir = tempfile::tempdir().unwrap();
    // Quotes, `$(...)` and `%a` in the sweep path; `$(...)` and `%a` in the results
    // folder (whitespace and quotes there are refused: #SBATCH lines cannot hold them).
    let sub = dir.path().join("a'b$(touch pwned1)`touch pwned2`%a");
    std::fs::create_dir(&sub).unwrap();
    let file = write(&sub, "x$(touch pwned3).yaml", SWEEP);
    let out = dir.path().join("o$(touch${IFS}pwned4)%a");
    let o = run(&["slurm", s(&file), "--out", s(&out)]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(0), "{t}");
    let script_path = out.join("slurm/sweep.sbatch");
    let script = std::fs::read_to_string(&script_path).unwrap();
    // Slurm expands %a in --output: the folder's own % is escaped.
    let logs = out.join("slurm/logs").display().to_string();
    assert!(
        script.contains(&format!(
            "#SBATCH --output={}/%A_%a.out",
            logs.replace('%', "%%")
        )),
        "{script}"
    );
    // Every #SBATCH line comes before the first shell line (sbatch stops at it).
    let first_code = script
        .lines()
        .position(|l| !l.is_empty() && !l.starts_with('#'))
        .unwrap();
    assert!(script
        .lines()
        .skip(first_code)
        .all(|l| !l.starts_with("#SBATCH")));
    // The submit line, copied into a shell, runs sbatch on the script and nothing else.
    let line = t
        .lines()
        .find_map(|l| l.strip_prefix("submit with: "))
        .unwrap();
    let bin = dir.path().join("bin");
    std::fs::create_dir(&bin).unwrap();
    let fake = write(
        &bin,
        "sbatch",
        "#!/bin/sh\nprintf '%s' \"$1\" > \"$SBATCH_GOT\"\n",
    );
    std::fs::set_permissions(&fake, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    let got = dir.path().join("got");
    let sh = Command::new("bash")
        .args(["-c", line])
        .current_dir(dir.path())
        .env(
            "PATH",
            format!("{}:{}", bin.display(), std::env::var("PATH").unwrap()),
        )
        .env("SBATCH_GOT", &got)
        .output()
        .unwrap();
    assert_eq!(sh.status.code(), Some(0), "{}", text(&sh));
    assert_eq!(std::fs::read_to_string(&got).unwrap(), s(&script_path));
    // The script itself, run as a task with the file changed, stops at its checksum.
    std::fs::write(&file, format!("{SWEEP}# edited\n")).unwrap();
    let r = run_script_as_task(&script_path, dir.path());
    assert_eq!(r.status.code(), Some(2), "{}", text(&r));
    assert!(text(&r).contains("changed since this script was written"));
    for k in 1..=4 {
        assert!(!dir.path().join(format!("pwned{k}")).exists(), "pwned{k}");
    }
}

#[test]
fn slurm_options_that_cannot_be_written_safely_or_make_no_sense_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "s.yaml", SWEEP);
    let out = dir.path().join("out");
    let cases: &[(&[&str], &str)] = &[
        (&["--partition", "gpu\nrm -rf x"], "--partition"),
        (&["--partition", "a b"], "--partition"),
        (&["--account", "$(id)"], "--account"),
        (&["--sbatch-arg=--qos=long\necho hi"], "--sbatch-arg"),
        (&["--sbatch-arg=--comment=a b"], "--sbatch-arg"),
        (&["--mem", "1K"], "--mem"),
        (&["--mem", "99999999999T"], "--mem"),
        (&["--grace", "99999999999"], "--grace"),
        (&["--time", "213503982334602-00:00:00"], "--time"),
        (&["--time", "366-00:00:00"], "--time"),
    ];
    for (extra, what) in cases {
        let mut args = vec!["slurm", s(&file), "--out", s(&out)];
        args.extend_from_slice(extra);
        let o = run(&args);
        unusable(&o, &[what]);
        assert!(!out.join("slurm/sweep.sbatch").exists(), "{extra:?}");
    }
    // A results folder with a newline, a quote or a space in it.
    for bad in ["o\nx", "o'x", "o x"] {
        let o = run(&["slurm", s(&file), "--out", s(&dir.path().join(bad))]);
        unusable(&o, &["--out"]);
    }
}

// ---- names: algorithm names are folder names -------------------------------------

#[test]
fn algorithm_names_that_are_not_plain_folder_names_are_refused_at_their_line() {
    let dir = tempfile::tempdir().unwrap();
    for name in [
        "\"a\\nb\"",
        "\"$(touch pwned)\"",
        "\"a\\tb\"",
        ".hidden",
        "\"a b\"",
    ] {
        let body = SWEEP.replace("  abq: {", &format!("  {name}: {{"));
        let f = write(dir.path(), "n.yaml", &body);
        let o = run(&["validate", s(&f)]);
        unusable(&o, &["n.yaml:", "plain folder name"]);
    }
    // The names the committed sweeps use stay valid.
    let body = SWEEP.replace("  abq: {", "  decqn-25_v1.2: {");
    let f = write(dir.path(), "ok.yaml", &body);
    let o = run(&["validate", s(&f)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
}

// ---- bad case 3: huge counts ------------------------------------------------------

#[test]
fn huge_episode_counts_are_refused_by_validate_at_their_line() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("train_episodes: 3", "train_episodes: 1000000000", 3),
        ("test_episodes: 2", "test_episodes: 1000000000000", 4),
        (
            "  - id: Pendulum-v1\n",
            "  - id: Pendulum-v1\n    train_episodes: 1000000000\n",
            9,
        ),
    ];
    for (from, to, line) in cases {
        let f = write(dir.path(), "big.yaml", &SWEEP.replace(from, to));
        for cmd in ["validate", "run"] {
            let mut args = vec![cmd, s(&f)];
            let out = dir.path().join("out");
            if cmd == "run" {
                args.extend(["--out", s(&out), "--quiet"]);
            }
            let o = run(&args);
            unusable(
                &o,
                &[
                    &format!("big.yaml:{line}:"),
                    "more than the 1000000 episodes",
                ],
            );
            assert!(!out.exists(), "nothing runs");
        }
    }
}

#[test]
fn huge_episode_counts_on_the_command_line_exit_2_not_abort() {
    let job = paper_job("Pendulum-v1", "abq");
    for n in ["18446744073709551615", "1000000000000", "0"] {
        let o = run(&["play", s(&job), "--episodes", n]);
        unusable(&o, &["--episodes"]);
        let o = run(&[
            "env",
            "random-score",
            "--env",
            "Pendulum-v1",
            "--episodes",
            n,
        ]);
        unusable(&o, &["--episodes"]);
    }
}

// ---- bad case 4: a baseline check would refuse is never written -------------------

#[test]
fn write_baseline_refuses_a_min_effect_check_would_refuse_before_writing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("b.yaml");
    for d in ["-1", "NaN", "inf", "1e308"] {
        let o = run(&[
            "check",
            s(&paper()),
            "--write-baseline",
            s(&out),
            &format!("--min-effect={d}"),
        ]);
        unusable(&o, &["--min-effect"]);
        assert!(!out.exists(), "--min-effect {d}: nothing is written");
        assert!(
            !text(&o).contains("00000000000000000000"),
            "no 309-digit number: {}",
            text(&o)
        );
    }
    // A sane one is written, and check reads it back.
    let o = run(&[
        "check",
        s(&paper()),
        "--write-baseline",
        s(&out),
        "--min-effect",
        "0.3",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let o = run(&["check", s(&paper()), "--baseline", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
}

// ---- bad case 5: play --video and a stdout that goes away --------------------------

fn video_args<'a>(job: &'a Path, video: &'a Path) -> Vec<&'a str> {
    vec![
        "play",
        s(job),
        "--video",
        s(video),
        "--size",
        "48x32",
        "--max-frames",
        "4",
    ]
}

#[test]
fn a_closed_stdout_does_not_lose_the_video() {
    let dir = tempfile::tempdir().unwrap();
    let job = paper_job("Pendulum-v1", "abq");
    let video = dir.path().join("v.gif");
    let mut child = common::bin()
        .args(video_args(&job, &video))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // `| head -1`: one line read, then the reader goes away.
    let mut stdout = child.stdout.take().unwrap();
    let mut first = [0u8; 1];
    stdout.read_exact(&mut first).unwrap();
    drop(stdout);
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(0), "{err}");
    assert!(err.contains("video: "), "{err}");
    assert!(video.is_file(), "the video is written: {err}");
    assert!(std::fs::metadata(&video).unwrap().len() > 0);
}

#[test]
fn a_full_stdout_keeps_the_video_and_exits_1_saying_so() {
    let dir = tempfile::tempdir().unwrap();
    let job = paper_job("Pendulum-v1", "abq");
    let video = dir.path().join("v.gif");
    let o = common::bin()
        .args(video_args(&job, &video))
        .stdout(
            std::fs::File::options()
                .write(true)
                .open("/dev/full")
                .unwrap(),
        )
        .output()
        .unwrap();
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "{t}");
    assert!(t.contains("writing to standard output"), "{t}");
    assert!(video.is_file(), "the video is written: {t}");
}

// ---- play's other inputs ----------------------------------------------------------

#[test]
fn play_checks_its_options_and_paths_before_playing() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let job = paper_job("Pendulum-v1", "abq");
    // An existing folder as the video: refused up front, nothing left behind.
    let folder = d.join("v.gif");
    std::fs::create_dir(&folder).unwrap();
    let o = run(&video_args(&job, &folder));
    unusable(&o, &["a directory"]);
    assert!(!d.join("v.gif.partial").exists());
    assert!(
        !text(&o).contains("episode,return"),
        "refused before playing"
    );
    let ok = d.join("ok.gif");
    for bad in [&["--max-frames", "0"][..], &["--fps", "1e-9"][..]] {
        let mut args = vec!["play", s(&job), "--video", s(&ok)];
        args.extend_from_slice(bad);
        let o = run(&args);
        unusable(&o, &[bad[0]]);
        assert!(!ok.exists());
    }
    // An experiment file is not a job folder.
    let f = write(d, "some.yaml", SWEEP);
    let o = run(&["play", s(&f)]);
    unusable(&o, &["is a file", "job folder"]);
    // Weights that are a folder, or a link to a device, are named as what they are.
    let copy = d.join("job");
    std::fs::create_dir(&copy).unwrap();
    for f in ["config.yaml", "test.csv", "summary.json"] {
        std::fs::copy(job.join(f), copy.join(f)).unwrap();
    }
    std::fs::create_dir(copy.join("agent.safetensors")).unwrap();
    let o = run(&["play", s(&copy)]);
    unusable(&o, &["agent.safetensors", "a directory"]);
    std::fs::remove_dir(copy.join("agent.safetensors")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", copy.join("agent.safetensors")).unwrap();
    let o = run(&["play", s(&copy)]);
    unusable(&o, &["agent.safetensors", "a character device"]);
}

#[test]
fn mp4_names_that_look_like_ffmpeg_options_or_protocols_are_file_names() {
    if Command::new("ffmpeg").arg("-version").output().is_err() {
        eprintln!("skipped: no ffmpeg");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let job = paper_job("Pendulum-v1", "abq");
    for name in ["-x.mp4", "pipe:1.mp4"] {
        let o = common::bin()
            .current_dir(dir.path())
            .args([
                "play",
                s(&job),
                &format!("--video={name}"),
                "--size",
                "48x32",
                "--max-frames",
                "4",
            ])
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(0), "{name}: {}", text(&o));
        let f = dir.path().join(name);
        assert!(
            f.is_file() && std::fs::metadata(&f).unwrap().len() > 0,
            "{name}"
        );
    }
}

// ---- inputs that are not small regular files --------------------------------------

#[test]
fn input_files_that_are_devices_or_folders_are_refused_by_type_without_reading() {
    let dir = tempfile::tempdir().unwrap();
    let cases: Vec<Vec<String>> = vec![
        vec!["env".into(), "replay".into(), "/dev/zero".into()],
        vec![
            "check".into(),
            s(&paper()).into(),
            "--baseline".into(),
            "/dev/zero".into(),
        ],
        vec!["validate".into(), "/dev/zero".into()],
        vec![
            "report".into(),
            s(&paper()).into(),
            "--normalization".into(),
            "/dev/zero".into(),
        ],
        vec!["validate".into(), s(dir.path()).into()],
        vec!["slurm".into(), "/dev/zero".into()],
    ];
    for args in cases {
        let o = common::bin().args(&args).output().unwrap();
        let t = text(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {t}");
        assert!(
            t.contains("a character device") || t.contains("a directory"),
            "{args:?}: {t}"
        );
    }
}

#[test]
fn an_empty_trace_is_not_conforming() {
    let dir = tempfile::tempdir().unwrap();
    let src = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/conformance/HalfCheetah-v4_seed0_uniform.json");
    let mut v: serde_json::Value = serde_json::from_slice(&std::fs::read(src).unwrap()).unwrap();
    v["steps"] = serde_json::json!([]);
    v["n_steps"] = serde_json::json!(0);
    let f = write(dir.path(), "empty.json", &v.to_string());
    let o = run(&["env", "replay", s(&f)]);
    unusable(&o, &["empty.json", "'steps' is empty"]);
    assert!(!text(&o).contains("1 of 1 traces conform"), "{}", text(&o));
}

// ---- malformed tables -------------------------------------------------------------

#[test]
fn a_baseline_that_is_not_yaml_gets_the_parse_error_at_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(
        dir.path(),
        "b.yaml",
        "min_effect: 0.2\njobs: [\n  {env: Pendulum-v1, algo: abq, seed: 0, test_mean: 1.0},\n",
    );
    let o = run(&["check", s(&paper()), "--baseline", s(&f)]);
    unusable(&o, &["b.yaml:"]);
    assert!(!text(&o).contains("invalid type"), "{}", text(&o));
}

#[test]
fn a_negative_random_std_in_a_normalisation_file_is_refused_by_key() {
    let dir = tempfile::tempdir().unwrap();
    let text0 = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("results/normalization.yaml"),
    )
    .unwrap();
    let mut v: serde_yaml::Value = serde_yaml::from_str(&text0).unwrap();
    v["envs"][0]["random_std"] = serde_yaml::Value::from(-5.0);
    let f = write(dir.path(), "n.yaml", &serde_yaml::to_string(&v).unwrap());
    let o = run(&["report", s(&paper()), "--normalization", s(&f)]);
    unusable(&o, &["n.yaml", "random_std"]);
}

// ---- agent configs ----------------------------------------------------------------

#[test]
fn a_batch_larger_than_the_buffer_is_refused_for_every_kind_at_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let kinds = [
        "abq: {kind: abq, batch_size: 5000, buffer_size: 1000}",
        "bdq: {kind: bdq, batch_size: 5000, buffer_size: 1000}",
        "ddpg: {kind: ddpg, batch_size: 5000, buffer_size: 1000}",
        "td3: {kind: td3, batch_size: 5000, buffer_size: 1000}",
        "decqn: {kind: decqn, batch_size: 5000, buffer_size: 1000}",
    ];
    for k in kinds {
        let body = format!(
            "name: b\nseeds: [0]\ntrain_episodes: 3\nalgorithms:\n  {k}\nenvs:\n  - id: Pendulum-v1\n"
        );
        let f = write(dir.path(), "b.yaml", &body);
        let o = run(&["validate", s(&f)]);
        unusable(
            &o,
            &[
                "b.yaml:5:",
                "batch_size 5000 is larger than buffer_size 1000",
            ],
        );
    }
}

// ---- bench counts -----------------------------------------------------------------

#[test]
fn bench_counts_of_zero_are_refused_not_run_once() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "s.yaml", SWEEP);
    let cases: &[&[&str]] = &[
        &["bench", "agent", "--reps", "0"],
        &["bench", "env", "--reps", "0", "--env", "Pendulum-v1"],
        &["bench", "env", "--steps", "0", "--env", "Pendulum-v1"],
        &["bench", "sweep", s(&f), "--steps", "0"],
    ];
    for args in cases {
        let o = run(args);
        unusable(&o, &[args[2 + usize::from(args[1] == "sweep")]]);
    }
}

#[test]
fn bench_sweep_checks_that_its_copies_fit_in_memory_before_starting() {
    // Each job's buffer takes 60% of the machine: one fits, two at once do not.
    // The memory the preflight itself compares against.
    let Some(mem_bytes) = abq_bench::agent::memory::machine_memory() else {
        return;
    };
    let per = mem_bytes * 6 / 10 / 3030;
    let dir = tempfile::tempdir().unwrap();
    let body = SWEEP
        .replace("buffer_size: 500", &format!("buffer_size: {per}"))
        .replace("Pendulum-v1", "Humanoid-v4");
    let f = write(dir.path(), "two.yaml", &body);
    let o = run(&["bench", "sweep", s(&f), "--jobs", "2"]);
    unusable(&o, &["--jobs 2", "this machine has"]);
}
