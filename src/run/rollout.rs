//! One episode of the paper's Algorithm 1 (lines 6-28): act, step, store, update, and the
//! end-of-episode bookkeeping. No printing; the caller records the stats.

use crate::agent::{Agent, AgentError};
use crate::env::{Env, EnvError};
use rand_chacha::ChaCha8Rng;

/// What one episode gave.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EpisodeStats {
    /// Undiscounted return.
    pub ret: f64,
    /// Env steps.
    pub length: usize,
    /// Mean loss over the updates of the episode (None if none happened or not training).
    pub loss: Option<f64>,
    /// Exploration value (epsilon or sigma) in force during the episode.
    pub exploration: f64,
    /// Mean over the episode's updates of their minibatch's mean Q (None without updates).
    pub mean_q: Option<f64>,
    /// The agent's own metrics ([`Agent::metric_names`]), each the mean over the
    /// episode's updates (None without updates).
    pub metrics: Vec<(&'static str, Option<f64>)>,
}

/// Why an episode could not finish.
#[derive(Debug, thiserror::Error)]
pub enum RolloutError {
    /// The env failed (physics error, non-finite state...).
    #[error("env: {0}")]
    Env(#[from] EnvError),
    /// The agent diverged.
    #[error("agent: {0}")]
    Agent(#[from] AgentError),
    /// What watched the episode failed (e.g. writing a video frame).
    #[error("{0}")]
    Watcher(String),
}

/// Runs one episode. `train = true`: explore, store every transition, update after each
/// step and call `end_episode` with the agent's episode count; `train = false`: greedy
/// actions, the agent is not changed. `seed` goes to `env.reset` (None continues the env's
/// stream).
pub fn run_episode(
    env: &mut dyn Env,
    agent: &mut dyn Agent,
    train: bool,
    seed: Option<u64>,
    rng: &mut ChaCha8Rng,
) -> Result<EpisodeStats, RolloutError> {
    run_episode_watched(env, agent, train, seed, rng, |_| Ok(()))
}

/// [`run_episode`], with `watch` called on the env after the reset and after every step
/// (what `play` records a video from); an error from `watch` ends the episode.
pub fn run_episode_watched(
    env: &mut dyn Env,
    agent: &mut dyn Agent,
    train: bool,
    seed: Option<u64>,
    rng: &mut ChaCha8Rng,
    watch: impl FnMut(&dyn Env) -> Result<(), String>,
) -> Result<EpisodeStats, RolloutError> {
    episode(env, agent, train, seed, rng, None, watch)
}

/// One training episode ([`run_episode`] with `train = true`, the env's own reset stream)
/// that a step budget cuts after `max_steps` env steps (`None`: it runs to its end). The
/// cut is a truncation, as SB3 and CleanRL stop at `total_timesteps`: the last transition
/// is stored as it came (it bootstraps unless the env terminated there), and the episode's
/// row has the steps it ran.
pub fn run_training_episode(
    env: &mut dyn Env,
    agent: &mut dyn Agent,
    rng: &mut ChaCha8Rng,
    max_steps: Option<u64>,
) -> Result<EpisodeStats, RolloutError> {
    episode(env, agent, true, None, rng, max_steps, |_| Ok(()))
}

fn episode(
    env: &mut dyn Env,
    agent: &mut dyn Agent,
    train: bool,
    seed: Option<u64>,
    rng: &mut ChaCha8Rng,
    max_steps: Option<u64>,
    mut watch: impl FnMut(&dyn Env) -> Result<(), String>,
) -> Result<EpisodeStats, RolloutError> {
    let action_dim = env.spec().action_dim();
    let mut obs: Vec<f32> = env.reset(seed)?.iter().map(|&x| x as f32).collect();
    watch(env).map_err(RolloutError::Watcher)?;
    let mut next_obs = vec![0.0f32; obs.len()];
    let mut action = vec![0.0f64; action_dim];
    let exploration = agent.exploration();
    let (mut ret, mut length) = (0.0, 0);
    let (mut loss_sum, mut q_sum, mut updates) = (0.0f64, 0.0f64, 0usize);
    // The agent's metrics: summed over the updates, read into `last` after each one.
    let names = agent.metric_names();
    let (mut sums, mut last) = (vec![0.0f64; names.len()], vec![0.0f64; names.len()]);
    loop {
        agent.act(&obs, train, rng, &mut action);
        let out = env.step(&action)?;
        watch(env).map_err(RolloutError::Watcher)?;
        for (dst, &x) in next_obs.iter_mut().zip(env.obs()) {
            *dst = x as f32;
        }
        ret += out.reward;
        length += 1;
        if train {
            // Truncation bootstraps: only `terminated` ends the target.
            let terminated = crate::planted::stored_terminated(out.terminated);
            agent.observe(&obs, &action, out.reward, &next_obs, terminated);
            if let Some(l) = agent.update(rng)? {
                loss_sum += l as f64;
                q_sum += agent.mean_q().map_or(0.0, f64::from);
                agent.metrics(&mut last);
                sums.iter_mut().zip(&last).for_each(|(s, &v)| *s += v);
                updates += 1;
            }
        }
        if out.terminated || out.truncated || max_steps.is_some_and(|m| length as u64 >= m) {
            break;
        }
        std::mem::swap(&mut obs, &mut next_obs);
    }
    if train {
        agent.end_episode(agent.episodes_trained());
    }
    Ok(EpisodeStats {
        ret,
        length,
        loss: (updates > 0).then(|| loss_sum / updates as f64),
        exploration,
        mean_q: (updates > 0).then(|| q_sum / updates as f64),
        metrics: names
            .iter()
            .zip(&sums)
            .map(|(m, &s)| (m.0, (updates > 0).then(|| s / updates as f64)))
            .collect(),
    })
}

/// One episode of the uniform random policy (actions from `rng`), for the planted
/// `weaker-30` change (`crate::planted`).
pub fn run_random_episode(
    env: &mut dyn Env,
    seed: Option<u64>,
    rng: &mut ChaCha8Rng,
) -> Result<EpisodeStats, RolloutError> {
    let (ret, length) = crate::env::random_policy::random_episode(env, seed, rng)?;
    Ok(EpisodeStats {
        ret,
        length,
        loss: None,
        exploration: 0.0,
        mean_q: None,
        metrics: Vec::new(),
    })
}
