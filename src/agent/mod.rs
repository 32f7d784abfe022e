//! The agents the run loop drives: ABQ and BDQ (one branching type), DDPG and TD3 (one
//! actor-critic type), DecQN, SAC, behind the [`Agent`] trait, plus the replay buffer.

pub mod actor_critic;
pub mod branching;
pub mod config;
pub mod decqn;
pub mod kind;
pub mod memory;
pub mod priority;
pub mod replay;
pub mod sac;
pub mod state;

pub use branching::net::{Aggregation, TargetMode};
pub use config::{
    ActorCriticConfig, AgentConfig, BranchExploration, BranchingConfig, DdpgConfig, DecqnConfig,
    InvalidValue, TargetUnit, TargetUpdate, Td3Config,
};
pub use kind::AgentKind;
pub use sac::SacConfig;

use actor_critic::ActorCriticAgent;
use branching::BranchingAgent;
use rand_chacha::ChaCha8Rng;
use std::path::Path;

/// A scalar an agent reports after each update beyond the loss and mean Q every agent
/// has (SAC: its temperature, entropy, actor and temperature losses). Its name is the
/// train.csv column holding the mean over an episode's updates and, as `losses/<name>`
/// (CleanRL's tags), its TensorBoard tag; the run loop and the result files know no
/// agent's names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Metric(pub &'static str);

impl Metric {
    /// The TensorBoard tag of a metric column named `name`.
    pub fn tag_of(name: &str) -> String {
        format!("losses/{name}")
    }
}

/// Errors of agent construction, training and weight files.
#[derive(Debug, thiserror::Error)]
pub enum AgentError {
    /// The configuration has an impossible value (the message names the key).
    #[error("invalid agent config: {0}")]
    InvalidConfig(InvalidValue),
    /// The env's action space does not fit the agent.
    #[error("invalid action space: {0}")]
    ActionSpace(String),
    /// Training diverged.
    #[error("non-finite {what} at update {update}")]
    NonFinite {
        /// Which quantity.
        what: &'static str,
        /// Number of updates done before.
        update: usize,
    },
    /// Saving or loading weights failed.
    #[error(transparent)]
    Weights(#[from] crate::nn::io::WeightsError),
    /// A saved training state does not fit this agent.
    #[error("agent state {0}")]
    State(String),
}

/// What the run loop (paper Algorithm 1) drives.
pub trait Agent: Send {
    /// Which algorithm this is (the tag its weights and states carry).
    fn kind(&self) -> AgentKind;
    /// Writes the env action for `obs` into `action`; explore=false is greedy (no
    /// exploration noise, no state change beyond caches).
    fn act(&mut self, obs: &[f32], explore: bool, rng: &mut ChaCha8Rng, action: &mut [f64]);
    /// Stores the transition of the last explored action (branching agents store its bin
    /// indices). terminated=true means no bootstrap; truncation bootstraps (pass
    /// terminated=false).
    fn observe(
        &mut self,
        obs: &[f32],
        action: &[f64],
        reward: f64,
        next_obs: &[f32],
        terminated: bool,
    );
    /// Called once per env step after observe; does the learning update(s) when due;
    /// returns the loss if it updated. Err on NaN/inf in loss or weights.
    fn update(&mut self, rng: &mut ChaCha8Rng) -> Result<Option<f32>, AgentError>;
    /// One learning update on a minibatch sampled now, whatever the schedule says
    /// (benchmarks, tests); returns the loss. The buffer must not be empty.
    fn train_step(&mut self, rng: &mut ChaCha8Rng) -> Result<f32, AgentError>;
    /// Trainable parameters of the online networks.
    fn num_params(&self) -> usize;
    /// Called at the end of every training episode (episode index from 0): epsilon
    /// schedule, hard target copy every T episodes, etc.
    fn end_episode(&mut self, episode: usize);
    /// Current exploration value (epsilon or noise sigma) for train.csv.
    fn exploration(&self) -> f64;
    /// Training episodes ended so far (the index the next `end_episode` gets).
    fn episodes_trained(&self) -> usize;
    /// Mean Q of the last update's minibatch (the online critic's value of the stored
    /// actions; branching agents: over the branches too), None before the first update.
    fn mean_q(&self) -> Option<f32>;
    /// The agent's own metrics, in a fixed order (none unless it reports some).
    fn metric_names(&self) -> &'static [Metric] {
        &[]
    }
    /// The last update's values of [`Agent::metric_names`], in their order, into `out`
    /// (as long as the names); read right after an update returned a loss.
    fn metrics(&self, out: &mut [f64]) {
        debug_assert!(out.is_empty(), "an agent with metrics writes them");
    }
    /// Writes all networks (online and target) as safetensors.
    fn save(&self, path: &Path) -> Result<(), AgentError>;
    /// Reads networks written by [`Agent::save`] for the same config and env.
    fn load(&mut self, path: &Path) -> Result<(), AgentError>;
    /// Everything of the training state but the replay buffer (online and target
    /// networks, optimiser moments and step counts, counters, schedule positions, what an
    /// agent keeps per replay slot) as safetensors bytes, for checkpoints. Called between
    /// episodes only, after `end_episode` (DecQN refuses otherwise: its last n steps are
    /// stored at the episode's end).
    fn save_state(&self) -> Result<Vec<u8>, AgentError>;
    /// Puts back a state written by [`Agent::save_state`] of the same kind and config;
    /// `path` names the file in errors.
    fn load_state(&mut self, path: &Path, bytes: &[u8]) -> Result<(), AgentError>;
    /// The replay buffer.
    fn replay(&self) -> &replay::ReplayBuffer;
    /// The replay buffer, to restore it.
    fn replay_mut(&mut self) -> &mut replay::ReplayBuffer;
}

/// Builds the agent of `cfg` for an env with `obs_dim` observations and the given action
/// bounds; the weights are drawn from `rng`.
pub fn make_agent(
    cfg: &AgentConfig,
    obs_dim: usize,
    action_low: &[f64],
    action_high: &[f64],
    rng: &mut ChaCha8Rng,
) -> Result<Box<dyn Agent>, AgentError> {
    cfg.validate().map_err(AgentError::InvalidConfig)?;
    if action_low.is_empty() || action_low.len() != action_high.len() {
        return Err(AgentError::ActionSpace(format!(
            "expected equal, non-empty low/high, found {} and {} values",
            action_low.len(),
            action_high.len()
        )));
    }
    if let Some(d) = (0..action_low.len()).find(|&d| {
        !(action_low[d].is_finite() && action_high[d].is_finite() && action_low[d] < action_high[d])
    }) {
        return Err(AgentError::ActionSpace(format!(
            "dimension {d}: expected finite low < high, found [{}, {}]",
            action_low[d], action_high[d]
        )));
    }
    if obs_dim == 0 {
        return Err(AgentError::ActionSpace("observation length 0".into()));
    }
    let (low, high) = (action_low, action_high);
    Ok(match cfg {
        AgentConfig::Abq(c) => Box::new(BranchingAgent::new(
            c,
            Aggregation::Abq,
            obs_dim,
            low,
            high,
            rng,
        )),
        AgentConfig::Bdq(c) => Box::new(BranchingAgent::new(
            c,
            Aggregation::Bdq,
            obs_dim,
            low,
            high,
            rng,
        )),
        AgentConfig::Ddpg(c) => Box::new(ActorCriticAgent::new(c, obs_dim, low, high, rng)),
        AgentConfig::Td3(c) => Box::new(ActorCriticAgent::new(c, obs_dim, low, high, rng)),
        AgentConfig::Decqn(c) => Box::new(decqn::DecqnAgent::new(c, obs_dim, low, high, rng)),
        AgentConfig::Sac(c) => Box::new(sac::SacAgent::new(c, obs_dim, low, high, rng)),
    })
}

/// [`make_agent`] for the observation and action spaces of an env.
pub fn make_agent_for(
    cfg: &AgentConfig,
    spaces: crate::space::Spaces<'_>,
    rng: &mut ChaCha8Rng,
) -> Result<Box<dyn Agent>, AgentError> {
    make_agent(
        cfg,
        spaces.obs_dim,
        spaces.action_low,
        spaces.action_high,
        rng,
    )
}
