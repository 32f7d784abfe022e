//! `abq-bench play`: the committed results/paper agents reproduce their test.csv bit for
//! bit (ABQ, TD3, BipedalWalker), videos of each env family are valid files with frames
//! that are drawn, move, and repeat for a seed; unusable input exits 2 and writes nothing.
//! And the TensorBoard event files of a stopped and resumed run hold exactly train.csv's
//! curve.

mod common;

use common::{run, text};
use std::path::{Path, PathBuf};

fn paper_job(env: &str, algo: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("results/paper/{env}/{algo}/seed-0"))
}

fn play_verifies(env: &str, algo: &str) {
    let job = paper_job(env, algo);
    let o = run(&["play", job.to_str().unwrap(), "--verify"]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(0), "{t}");
    let csv = std::fs::read_to_string(job.join("test.csv")).unwrap();
    let n = csv.lines().count() - 1;
    assert!(
        t.contains(&format!(
            "test.csv reproduced: {n} of {n} returns and lengths bit for bit"
        )),
        "{t}"
    );
    // The printed rows are test.csv's rows, in its format.
    let printed: Vec<&str> = t.lines().filter(|l| l.matches(',').count() == 2).collect();
    let recorded: Vec<&str> = csv.lines().collect();
    assert_eq!(printed, recorded, "play's rows are test.csv's");
}

#[test]
fn abq_pendulum_reproduces_its_test_csv() {
    play_verifies("Pendulum-v1", "abq");
}

#[test]
fn td3_halfcheetah_reproduces_its_test_csv() {
    play_verifies("HalfCheetah-v4", "td3");
}

#[test]
fn abq_bipedalwalker_reproduces_its_test_csv() {
    play_verifies("BipedalWalker-v3", "abq");
}

#[test]
fn another_seed_plays_but_cannot_verify() {
    let job = paper_job("Pendulum-v1", "bdq");
    let o = run(&[
        "play",
        job.to_str().unwrap(),
        "--seed",
        "7",
        "--episodes",
        "3",
    ]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(0), "{t}");
    assert!(t.contains("3 greedy episodes from env seed 7"), "{t}");
    assert!(!t.contains("reproduced"), "{t}");
    let o = run(&["play", job.to_str().unwrap(), "--seed", "7", "--verify"]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "--seed conflicts with --verify: {}",
        text(&o)
    );
}

/// Decoded GIF frames (RGBA, full canvas) and the canvas size.
fn gif_frames(path: &Path) -> (Vec<Vec<u8>>, (u16, u16)) {
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts
        .read_info(std::fs::File::open(path).unwrap())
        .unwrap_or_else(|e| panic!("{} is not a GIF: {e}", path.display()));
    let size = (dec.width(), dec.height());
    let mut frames = Vec::new();
    while let Some(f) = dec.read_next_frame().unwrap() {
        assert_eq!((f.width, f.height), size, "full-canvas frames");
        frames.push(f.buffer.to_vec());
    }
    (frames, size)
}

fn distinct_colours(rgba: &[u8]) -> usize {
    let mut c: Vec<&[u8]> = rgba.chunks_exact(4).collect();
    c.sort_unstable();
    c.dedup();
    c.len()
}

fn gif_of(env: &str, algo: &str, out: &Path, extra: &[&str]) -> Vec<Vec<u8>> {
    let job = paper_job(env, algo);
    let mut args = vec![
        "play",
        job.to_str().unwrap(),
        "--video",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(&["--size", "96x64", "--max-frames", "12", "--every", "5"]);
    args.extend_from_slice(extra);
    let o = run(&args);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(0), "{t}");
    assert!(t.contains("video: ") && t.contains("(12 frames"), "{t}");
    let (frames, size) = gif_frames(out);
    assert_eq!(size, (96, 64));
    assert_eq!(frames.len(), 12);
    for (k, f) in frames.iter().enumerate() {
        assert!(distinct_colours(f) >= 3, "{env} frame {k} is blank");
    }
    let moved = frames.windows(2).filter(|w| w[0] != w[1]).count();
    assert!(moved >= 8, "{env}: only {moved} of 11 frame pairs differ");
    frames
}

fn video_family(env: &str, algo: &str) {
    let dir = tempfile::tempdir().unwrap();
    let (a, b, c) = (
        dir.path().join("a.gif"),
        dir.path().join("b.gif"),
        dir.path().join("c.gif"),
    );
    let first = gif_of(env, algo, &a, &[]);
    // Deterministic for a seed: the same frames again, byte for byte in the file too.
    let again = gif_of(env, algo, &b, &[]);
    assert!(first == again, "{env}: the same seed drew other frames");
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    let other = gif_of(env, algo, &c, &["--seed", "3"]);
    assert!(first != other, "{env}: another seed drew the same frames");
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(left.len(), 3, "no partial files left: {left:?}");
}

#[test]
fn mujoco_frames_are_drawn_move_and_repeat_for_a_seed() {
    video_family("HalfCheetah-v4", "abq");
}

#[test]
fn bipedalwalker_frames_are_drawn_move_and_repeat_for_a_seed() {
    video_family("BipedalWalker-v3", "td3");
}

#[test]
fn pendulum_frames_are_drawn_move_and_repeat_for_a_seed() {
    video_family("Pendulum-v1", "ddpg");
}

#[test]
fn mp4_is_a_valid_h264_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ant.mp4");
    let job = paper_job("Ant-v4", "abq");
    let o = run(&[
        "play",
        job.to_str().unwrap(),
        "--video",
        out.to_str().unwrap(),
        "--size",
        "120x90",
        "--max-frames",
        "30",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let probe = std::process::Command::new("ffprobe")
        .args(["-v", "error", "-count_frames", "-select_streams", "v:0"])
        .args([
            "-show_entries",
            "stream=codec_name,width,height,nb_read_frames,r_frame_rate",
        ])
        .args(["-of", "default=noprint_wrappers=1"])
        .arg(&out)
        .output()
        .expect("ffprobe (Debian's ffmpeg; scripts/setup.sh installs it)");
    let p = String::from_utf8_lossy(&probe.stdout).to_string();
    assert!(
        probe.status.success(),
        "ffprobe: {p}{}",
        String::from_utf8_lossy(&probe.stderr)
    );
    for want in [
        "codec_name=h264",
        "width=120",
        "height=90",
        "nb_read_frames=30",
        "r_frame_rate=20/1",
    ] {
        assert!(p.contains(want), "{want} in {p}");
    }
}

#[test]
fn unusable_input_exits_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = run(&["play", d.join("nope").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).contains("no such folder"), "{}", text(&o));
    // A folder that is not a job.
    let o = run(&["play", d.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).contains("config.yaml"), "{}", text(&o));
    // A job without weights (copied without agent.safetensors).
    let src = paper_job("Pendulum-v1", "abq");
    let job = d.join("job");
    std::fs::create_dir(&job).unwrap();
    for f in ["config.yaml", "test.csv", "summary.json"] {
        std::fs::copy(src.join(f), job.join(f)).unwrap();
    }
    let o = run(&["play", job.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("agent.safetensors: not found"),
        "{}",
        text(&o)
    );
    // Weights that do not fit: another kind's file.
    std::fs::copy(
        paper_job("Pendulum-v1", "td3").join("agent.safetensors"),
        job.join("agent.safetensors"),
    )
    .unwrap();
    let o = run(&["play", job.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        text(&o).contains("written by agent kind td3"),
        "{}",
        text(&o)
    );
    // A video name without a known container, a bad size.
    let bad = d.join("x.avi");
    let o = run(&[
        "play",
        src.to_str().unwrap(),
        "--video",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains(".mp4 or .gif"), "{}", text(&o));
    let gif = d.join("x.gif");
    let o = run(&[
        "play",
        src.to_str().unwrap(),
        "--video",
        gif.to_str().unwrap(),
        "--size",
        "0x5",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(!bad.exists() && !gif.exists());
}

/// A run stopped after 7 episodes and resumed: its event file holds one step per row of
/// train.csv (no duplicates from the stopped run), with the same values, and the test
/// mean; TensorBoard's own reader checks the same in scripts/test.sh.
#[test]
fn tensorboard_file_follows_train_csv_across_a_resume() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let file = common::write(
        dir.path(),
        "tb.yaml",
        "name: tb
seeds: [0]
train_episodes: 12
test_episodes: 3
algorithms:
  bdq: {kind: bdq, trunk: [16], value_hidden: 8, branch_hidden: 8, bins: 5, learning_starts: 200, batch_size: 16}
  td3: {kind: td3, actor_hidden: [16], critic_hidden: [16], start_steps: 200, batch_size: 16}
envs:
  - id: Pendulum-v1
",
    );
    let o = common::run_into(&file, &out, &["--max-episodes", "7"]);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    let o = common::run_into(&file, &out, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    for (algo, explore, loss, q) in [
        ("bdq", "charts/epsilon", "losses/td_loss", "losses/q_values"),
        (
            "td3",
            "charts/exploration_noise",
            "losses/qf_loss",
            "losses/qf1_values",
        ),
    ] {
        let job = out.join(format!("Pendulum-v1/{algo}/seed-0"));
        let events = common::tb_scalars(
            &std::fs::read(job.join("tb/events.out.tfevents.abq-bench")).unwrap(),
        );
        let rows: Vec<serde_json::Map<String, serde_json::Value>> =
            csv::Reader::from_path(job.join("train.csv"))
                .unwrap()
                .deserialize()
                .map(|r| r.unwrap())
                .collect();
        assert_eq!(rows.len(), 12);
        let series = |tag: &str| -> Vec<(i64, f32)> {
            events
                .iter()
                .filter(|e| e.0 == tag)
                .map(|e| (e.1, e.2))
                .collect()
        };
        let num = |r: &serde_json::Map<String, serde_json::Value>, k: &str| -> Option<f64> {
            r[k].as_f64()
                .or_else(|| r[k].as_str().and_then(|s| s.parse().ok()))
        };
        let want = |k: &str| -> Vec<(i64, f32)> {
            rows.iter()
                .filter_map(|r| num(r, k).map(|v| (num(r, "env_steps").unwrap() as i64, v as f32)))
                .collect()
        };
        assert_eq!(series("charts/episodic_return"), want("return"), "{algo}");
        assert_eq!(series("charts/episodic_length"), want("length"), "{algo}");
        assert_eq!(series(explore), want("exploration"), "{algo}");
        assert_eq!(series(loss), want("loss"), "{algo}");
        assert_eq!(series(q), want("mean_q"), "{algo}");
        assert!(
            !want("mean_q").is_empty(),
            "{algo}: mean Q after learning starts"
        );
        assert_eq!(series("charts/SPS").len(), 12);
        let tests: Vec<f64> = std::fs::read_to_string(job.join("test.csv"))
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
            .collect();
        let mean = tests.iter().sum::<f64>() / tests.len() as f64;
        assert_eq!(
            series("eval/mean_reward"),
            vec![(2400, mean as f32)],
            "{algo}"
        );
    }
}

/// `abq-bench tensorboard DIR` writes the event files of finished jobs from their CSVs
/// (the committed results have none); unfinished jobs are left alone.
#[test]
fn tensorboard_command_writes_event_files_from_the_csvs() {
    let dir = tempfile::tempdir().unwrap();
    let src = paper_job("Pendulum-v1", "td3");
    let job = dir.path().join("Pendulum-v1/td3/seed-0");
    std::fs::create_dir_all(&job).unwrap();
    for f in ["config.yaml", "train.csv", "test.csv", "summary.json"] {
        std::fs::copy(src.join(f), job.join(f)).unwrap();
    }
    let unfinished = dir.path().join("Pendulum-v1/abq/seed-0");
    std::fs::create_dir_all(&unfinished).unwrap();
    std::fs::copy(
        paper_job("Pendulum-v1", "abq").join("train.csv"),
        unfinished.join("train.csv"),
    )
    .unwrap();
    let o = run(&["tensorboard", dir.path().to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("wrote 1 event files"), "{}", text(&o));
    assert!(!unfinished.join("tb").exists());
    let events =
        common::tb_scalars(&std::fs::read(job.join("tb/events.out.tfevents.abq-bench")).unwrap());
    let returns: Vec<&(String, i64, f32)> = events
        .iter()
        .filter(|e| e.0 == "charts/episodic_return")
        .collect();
    assert_eq!(returns.len(), 2000);
    assert_eq!(
        returns[1999].1, 400_000,
        "the last step is the env step count"
    );
    let eval: Vec<_> = events
        .iter()
        .filter(|e| e.0 == "eval/mean_reward")
        .collect();
    assert_eq!(eval.len(), 1);
    assert!(
        (eval[0].2 as f64 - (-138.3)).abs() < 0.1,
        "TD3's Pendulum test mean: {}",
        eval[0].2
    );
    let o = run(&["tensorboard", dir.path().join("nope").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
}
