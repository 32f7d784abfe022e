//! `abq-bench bench checkpoint`: size, write time and read time of a job's checkpoint
//! at an experiment file's settings, with the replay buffer as full as the job can make
//! it (its capacity, or every step of `train_episodes` at the time limit if fewer), so
//! the cost of checkpointing every `checkpoint_every` can be read off per env.

use crate::agent::{make_agent_for, AgentError};
use crate::env::{self, EnvError, ModelSource};
use crate::results::TrainRow;
use crate::run::checkpoint::{self, CheckpointError};
use crate::run::state::{JobState, Phase};
use crate::sweep::config::JobConfig;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// One measured checkpoint.
#[derive(Debug, Clone, Serialize)]
pub struct CheckpointBench {
    /// `env/algo`.
    pub job: String,
    /// Transitions in the buffer.
    pub transitions: usize,
    /// Bytes of the checkpoint (all files).
    pub bytes: u64,
    /// Seconds to write it (fsyncs included).
    pub write_seconds: f64,
    /// Seconds to read and verify it into a fresh agent.
    pub read_seconds: f64,
}

/// Why a checkpoint could not be measured.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointBenchError {
    /// The job's env cannot be made.
    #[error("{0}")]
    Env(EnvError),
    /// The job's agent cannot be made.
    #[error("{0}")]
    Agent(AgentError),
    /// Writing the checkpoint failed.
    #[error("{0}")]
    Checkpoint(CheckpointError),
}

/// Measures the checkpoint of `cfg` in a folder under `scratch` (removed afterwards).
pub fn bench_checkpoint(
    cfg: &JobConfig,
    models: &ModelSource,
    scratch: &Path,
) -> Result<CheckpointBench, CheckpointBenchError> {
    let env = env::make(&cfg.env, &cfg.env_kwargs, models).map_err(CheckpointBenchError::Env)?;
    let spec = env.spec().clone();
    let mut rng = crate::rng::JobStreams::of(cfg.seed, cfg.rng_streams).agent_init();
    let make = |rng: &mut ChaCha8Rng| {
        make_agent_for(&cfg.agent, spec.spaces(), rng).map_err(CheckpointBenchError::Agent)
    };
    let mut agent = make(&mut rng)?;
    let reachable = cfg.budget().max_steps(spec.time_limit) as usize;
    let n = agent.replay().capacity().min(reachable);
    // Random transitions: what the bytes are does not change their cost.
    let mut obs: Vec<f32> = (0..spec.obs_dim).map(|_| rng.gen()).collect();
    let mut next = obs.clone();
    let mut action = vec![0.0; spec.action_dim()];
    for i in 0..n {
        for (a, (lo, hi)) in action
            .iter_mut()
            .zip(spec.action_low.iter().zip(&spec.action_high))
        {
            *a = rng.gen_range(*lo..=*hi);
        }
        next[i % spec.obs_dim] = rng.gen();
        agent.observe(&obs, &action, rng.gen(), &next, i % 997 == 0);
        std::mem::swap(&mut obs, &mut next);
    }
    // A checkpoint follows an episode's end (an n-step agent stores its last steps there).
    agent.end_episode(0);
    let rows: Vec<TrainRow> = (0..cfg.budget().min_episodes(spec.time_limit) / 2)
        .map(|e| TrainRow {
            episode: e,
            env_steps: (e * spec.time_limit) as u64,
            ret: 0.0,
            length: spec.time_limit,
            exploration: 0.0,
            loss: Some(0.0),
            wall_seconds: 0.0,
            mean_q: None,
            metrics: Vec::new(),
        })
        .collect();
    let dir = scratch.join(format!("{}-{}", cfg.env, cfg.algo));
    let w = checkpoint::write(
        &dir,
        cfg,
        &JobState {
            rows,
            env_steps: 0,
            wall_seconds: 0.0,
            rng: rng.clone(),
            env_rng: env.reset_rng().clone(),
            phase: Phase::Train,
            stalled_runs: 0,
            other_builds: Vec::new(),
        },
        agent.as_ref(),
    )
    .map_err(CheckpointBenchError::Checkpoint)?;
    drop(agent);
    let mut fresh = make(&mut crate::rng::JobStreams::of(cfg.seed, cfg.rng_streams).agent_init())?;
    let t = Instant::now();
    // The rows do not match the step and episode counters on purpose (no training
    // happened): the read is complete, checksums included, before those last checks
    // refuse it.
    let _ = checkpoint::read(&dir, cfg, fresh.as_mut(), false);
    let read_seconds = t.elapsed().as_secs_f64();
    checkpoint::remove(&dir);
    Ok(CheckpointBench {
        job: format!("{}/{}", cfg.env, cfg.algo),
        transitions: n,
        bytes: w.bytes,
        write_seconds: w.seconds,
        read_seconds,
    })
}
