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
    #[arg(long)]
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
    #[arg(long, requires = "video")]
    fps: Option<f64>,
    /// Keep every k-th frame only (smaller files).
    #[arg(long, value_name = "K", default_value_t = 1, requires = "video")]
    every: usize,
    /// Stop recording after N frames (the episodes still run to their end).
    #[arg(long, value_name = "N", requires = "video")]
    max_frames: Option<usize>,
}

/// `640x480` -> (640, 480).
fn parse_size(s: &str) -> Result<(usize, usize), String> {
    let bad = || format!("{s:?}: expected WIDTHxHEIGHT, e.g. 480x480");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (usize, usize) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    if w == 0 || h == 0 || w > 4096 || h > 4096 {
        return Err(format!("{s:?}: each side must be 1 to 4096 pixels"));
    }
    Ok((w, h))
}

pub fn play(models: &ModelSource, a: &PlayArgs) -> Result<ExitCode> {
    use abq_bench::play::{
        self, Job, PlayError, PlayOptions, Recorder, Reproduction, VideoOptions,
    };
    if let Some(path) = &a.video {
        play::video::Format::of(path).map_err(anyhow::Error::msg)?;
    }
    let mut job = Job::open(&a.job_dir, models)?;
    let episodes = a.episodes.unwrap_or(match a.video {
        Some(_) => 1,
        None => job.cfg.test_episodes,
    });
    if episodes == 0 {
        anyhow::bail!("--episodes must be at least 1");
    }
    if a.fps.is_some_and(|f| !(f.is_finite() && f > 0.0)) {
        anyhow::bail!("--fps must be a positive number");
    }
    if a.every == 0 {
        anyhow::bail!("--every must be at least 1");
    }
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
    outln!(
        "{env} {algo} seed {seed}: {episodes} greedy episodes from env seed {}",
        opts.seed
    )?;
    outln!("episode,return,length")?;
    let played = play::play(&mut job, &opts, models, recorder.as_mut(), |row| {
        let _ = outln!("{},{},{}", row.episode, row.ret, row.length);
    });
    let rows = match played {
        Ok(rows) => rows,
        Err(e @ (PlayError::Episode { .. } | PlayError::Video(_))) => {
            errln!("error: {e}");
            return Ok(ExitCode::from(exit::FAILED));
        }
        Err(e) => return Err(e.into()),
    };
    let mean = rows.iter().map(|r| r.ret).sum::<f64>() / rows.len() as f64;
    outln!("mean return {mean:.3} over {} episodes", rows.len())?;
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
            outln!(
                "test.csv reproduced: {episodes} of {episodes} returns and lengths bit for bit"
            )?;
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
    Ok(ExitCode::SUCCESS)
}
