//! `play`: load a finished job's agent, run greedy episodes, check them against its
//! test.csv and optionally record a video.

use crate::exit;
use abq_bench::env::ModelSource;
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
pub struct PlayArgs {
    /// A job folder: RESULTS/<env>/<algo>/seed-<k> (config.yaml and agent.safetensors).
    job_dir: PathBuf,
    /// Greedy episodes (default: the job's test episodes; 1 with --video).
    #[arg(long, value_parser = parse_episodes)]
    episodes: Option<usize>,
    /// Seed of the first reset (default: the job's test seed, which reproduces test.csv).
    #[arg(long)]
    seed: Option<u64>,
    /// Exit 1 unless the episodes reproduce test.csv bit for bit.
    #[arg(long, conflicts_with = "seed")]
    verify: bool,
    /// Record the episodes to FILE (.mp4 through ffmpeg, or .gif).
    #[arg(long, value_name = "FILE")]
    video: Option<PathBuf>,
    /// Frame size (default: Gymnasium's, 480x480 for MuJoCo, 600x400 BipedalWalker).
    #[arg(long, value_name = "WxH", value_parser = parse_size, requires = "video")]
    size: Option<(usize, usize)>,
    /// Frames per second of the video (default: the env's render_fps over --every).
    #[arg(long, requires = "video", value_parser = parse_fps)]
    fps: Option<f64>,
    /// Keep every k-th frame only (smaller files).
    #[arg(long, value_name = "K", default_value_t = 1, requires = "video")]
    every: usize,
    /// Stop recording after N frames (the episodes still run to their end).
    #[arg(long, value_name = "N", requires = "video", value_parser = parse_max_frames)]
    max_frames: Option<usize>,
}

/// `--episodes`: 1 to [`MAX_EPISODES`], refused before the job is even opened.
fn parse_episodes(s: &str) -> Result<usize> {
    let n: usize = s
        .parse()
        .map_err(|e| anyhow::anyhow!("{s:?}: expected a whole number of episodes ({e})"))?;
    abq_bench::sweep::config::check_episodes("--episodes", n).map_err(anyhow::Error::msg)?;
    Ok(n)
}

/// The slowest and fastest `--fps` a player shows as a video (a GIF's delay is at most
/// 655 s a frame, and past 1000 fps nothing displays the frames).
const FPS_RANGE: std::ops::RangeInclusive<f64> = 0.1..=1000.0;

fn parse_fps(s: &str) -> Result<f64> {
    let f: f64 = s
        .parse()
        .map_err(|e| anyhow::anyhow!("{s:?}: not a number ({e})"))?;
    if !FPS_RANGE.contains(&f) {
        anyhow::bail!(
            "{s}: expected {} to {} frames per second",
            FPS_RANGE.start(),
            FPS_RANGE.end()
        );
    }
    Ok(f)
}

fn parse_max_frames(s: &str) -> Result<usize> {
    match s.parse::<usize>() {
        Ok(0) => anyhow::bail!("0: a video needs at least 1 frame"),
        Ok(n) => Ok(n),
        Err(e) => anyhow::bail!("{s:?}: expected a whole number of frames ({e})"),
    }
}

/// Stdout for `play`: with a video being recorded, a write that fails (the reader of
/// `| head -1` went away, a full disk) is kept and returned once the video is written,
/// since the video is what the command is for; without one it ends the command at once.
struct Lines {
    defer: bool,
    failed: Option<crate::cli::output::StdoutError>,
}

impl Lines {
    fn line(&mut self, args: std::fmt::Arguments<'_>) -> Result<()> {
        if self.failed.is_some() {
            return Ok(());
        }
        match crate::cli::output::write_stdout(format_args!("{args}\n")) {
            Ok(()) => Ok(()),
            Err(e) if self.defer => {
                self.failed = Some(e);
                Ok(())
            }
            Err(e) => Err(e.into()),
        }
    }

    /// The kept error, if any, now that nothing else is to be lost.
    fn finish(self) -> Result<()> {
        match self.failed {
            Some(e) => Err(e.into()),
            None => Ok(()),
        }
    }
}

/// `640x480` -> (640, 480).
fn parse_size(s: &str) -> Result<(usize, usize)> {
    let bad = || anyhow::anyhow!("{s:?}: expected WIDTHxHEIGHT, e.g. 480x480");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (usize, usize) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    if w == 0 || h == 0 || w > 4096 || h > 4096 {
        anyhow::bail!("{s:?}: each side must be 1 to 4096 pixels");
    }
    Ok((w, h))
}

pub fn play(models: &ModelSource, a: &PlayArgs) -> Result<ExitCode> {
    use abq_bench::play::{
        self, Job, PlayError, PlayOptions, Recorder, Reproduction, VideoOptions,
    };
    // Every check of the video's path before the job is loaded and an episode played.
    if let Some(path) = &a.video {
        play::video::check_path(path)?;
    }
    if a.every == 0 {
        anyhow::bail!("--every must be at least 1");
    }
    let mut job = Job::open(&a.job_dir, models)?;
    let episodes = a.episodes.unwrap_or(match a.video {
        Some(_) => 1,
        None => job.cfg.test_episodes,
    });
    // (A default from the job's config.yaml, which --episodes did not check.)
    abq_bench::sweep::config::check_episodes("--episodes", episodes).map_err(anyhow::Error::msg)?;
    let opts = PlayOptions {
        episodes,
        seed: a.seed.unwrap_or(job.test_seed()),
    };
    let mut recorder = match &a.video {
        None => None,
        Some(path) => {
            let v = VideoOptions {
                path: path.clone(),
                size: a.size,
                fps: a.fps,
                every: a.every,
                max_frames: a.max_frames,
            };
            match Recorder::new(&job, &v, models) {
                Ok(r) => Some(r),
                Err(e) => {
                    errln!("error: {e}");
                    return Ok(ExitCode::from(exit::FAILED));
                }
            }
        }
    };
    let (env, algo, seed) = (job.cfg.env.clone(), job.cfg.algo.clone(), job.cfg.seed);
    let mut out = Lines {
        defer: recorder.is_some(),
        failed: None,
    };
    out.line(format_args!(
        "{env} {algo} seed {seed}: {episodes} greedy episodes from env seed {}",
        opts.seed
    ))?;
    out.line(format_args!("episode,return,length"))?;
    let mut row_error = None;
    let played = play::play(&mut job, &opts, models, recorder.as_mut(), |row| {
        if row_error.is_none() {
            row_error = out
                .line(format_args!("{},{},{}", row.episode, row.ret, row.length))
                .err();
        }
    });
    if let Some(e) = row_error {
        return Err(e);
    }
    let rows = match played {
        Ok(rows) => rows,
        Err(e @ (PlayError::Episode { .. } | PlayError::Video(_))) => {
            errln!("error: {e}");
            return Ok(ExitCode::from(exit::FAILED));
        }
        Err(e) => return Err(e.into()),
    };
    let mean = rows.iter().map(|r| r.ret).sum::<f64>() / rows.len() as f64;
    out.line(format_args!(
        "mean return {mean:.3} over {} episodes",
        rows.len()
    ))?;
    if let Some(r) = recorder.as_mut() {
        let name = r.renderer_name();
        match r.finish() {
            Ok((path, frames)) => errln!("video: {} ({frames} frames, {name})", path.display()),
            Err(e) => {
                errln!("error: {e}");
                return Ok(ExitCode::from(exit::FAILED));
            }
        }
    }
    match play::compare(&job, &opts, &rows) {
        Reproduction::Same { episodes } => {
            out.line(format_args!(
                "test.csv reproduced: {episodes} of {episodes} returns and lengths bit for bit"
            ))?;
        }
        Reproduction::Differs {
            episode,
            played,
            recorded,
        } => {
            let msg = format!(
                "differs from test.csv at episode {episode}: return {} length {} here, {} and {} there (a binary built with another matrix backend, or another CPU kind, rounds differently: see summary.json)",
                played.0, played.1, recorded.0, recorded.1
            );
            if a.verify {
                errln!("error: {msg}");
                return Ok(ExitCode::from(exit::FAILED));
            }
            errln!("note: {msg}");
        }
        Reproduction::NotCompared(why) if a.verify => {
            errln!("error: cannot verify: {why}");
            return Ok(ExitCode::from(exit::FAILED));
        }
        Reproduction::NotCompared(_) => {}
    }
    // The video is written: a stdout that failed meanwhile is reported now (a reader
    // gone away is exit 0 as for every command, a full disk exit 1).
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}
