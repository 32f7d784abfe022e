//! ABQ's and BDQ's hyperparameters (YAML `kind: abq` / `kind: bdq`): one type, so that
//! the two agents can only differ where the YAML says so, and in one default: ABQ's TD
//! target is the paper's per-branch one (Eq. 7), BDQ's its reference's mean.
//!
//! Defaults: network sizes, 25 bins, epsilon-greedy and the episode-wise hard target copy
//! come from the ABQ paper (Sec. 3.3, Algorithm 1); what the paper leaves open comes from
//! BDQ's reference code (atavakol/action-branching-agents).

use super::net::TargetMode;
use crate::agent::config::{
    at_least, at_most_256_bins, non_negative, positive, unit_interval, widths, InvalidValue,
};
use crate::nn::loss::LossKind;
use serde::{Deserialize, Serialize};

/// Exploration of the branching agents.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BranchExploration {
    /// The paper: with probability epsilon a uniformly random action (all branches),
    /// epsilon linear from `start` to `end` over the first `decay_episodes` episodes, or
    /// over the first `decay_steps` env steps (one or the other: under a step budget
    /// episodes differ in length from env to env).
    EpsilonGreedy {
        /// Epsilon at the start.
        start: f64,
        /// Epsilon once the decay is over.
        end: f64,
        /// Episodes of the linear decay (epsilon set at each episode's end).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        decay_episodes: Option<usize>,
        /// Env steps of the linear decay (epsilon set at each step); no key, and so the
        /// config hash they always had, for the episode-wise decay.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        decay_steps: Option<usize>,
    },
    /// BDQ's reference: the greedy bin's value plus N(0, (sigma (high - low) / 2)^2),
    /// clipped to the bounds; the buffer stores the nearest bin.
    Gaussian {
        /// Noise standard deviation as a fraction of the half range (BDQ: 0.2).
        sigma: f64,
    },
}

/// When the target network is overwritten with the online one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TargetUnit {
    /// Every `every` training episodes (the paper's Algorithm 1, line 28).
    Episodes,
    /// Every `every` env steps (BDQ's reference: 1000).
    Steps,
}

/// Hard target copy schedule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetUpdate {
    /// Period.
    pub every: usize,
    /// Unit of the period.
    pub unit: TargetUnit,
}

/// ABQ and BDQ hyperparameters (one type: the two agents share structure and values).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BranchingConfig {
    /// Sub-actions per dimension (paper: 25). At most 256 (stored as u8).
    pub bins: usize,
    /// Shared trunk widths (paper: 256, 128).
    pub trunk: Vec<usize>,
    /// State-value hidden width (paper: 64).
    pub value_hidden: usize,
    /// Hidden width of each branch (paper: 64).
    pub branch_hidden: usize,
    /// Adam learning rate (BDQ: 1e-4).
    pub lr: f64,
    /// Adam epsilon (TensorFlow/PyTorch default 1e-8).
    pub adam_eps: f64,
    /// Discount (BDQ: 0.99).
    pub gamma: f64,
    /// Minibatch size (BDQ: 64).
    pub batch_size: usize,
    /// Replay capacity in transitions (BDQ: 1e6).
    pub buffer_size: usize,
    /// Transitions stored before the first update (BDQ: 1000).
    pub learning_starts: usize,
    /// One update every this many env steps (BDQ: 1).
    pub train_every: usize,
    /// Shared (`mean`, BDQ's reference and BDQ's default) or per-branch (`independent`,
    /// the paper's Eq. 7 and ABQ's default) TD target.
    pub target_mode: TargetMode,
    /// Regression loss (BDQ: squared error).
    pub loss: LossKind,
    /// Clip each parameter tensor's gradient to this norm (BDQ: 10); null: no clipping.
    pub grad_clip_norm: Option<f64>,
    /// Scale the trunk's gradients by 1/(branches + 1) (BDQ: yes).
    pub scale_trunk_grad: bool,
    /// Exploration (paper: epsilon-greedy).
    pub exploration: BranchExploration,
    /// Hard target copy (paper: every T episodes; T = 1 here, which on the 1000-step
    /// MuJoCo tasks equals BDQ's 1000 steps).
    pub target_update: TargetUpdate,
}

/// ABQ's `target_mode` when the YAML does not set it: the paper's per-branch TD target
/// (Eq. 7, one target per branch d from `Q-_d(s', argmax_a Q_d(s', a))`).
pub const ABQ_TARGET_MODE: TargetMode = TargetMode::Independent;

/// An ABQ config: [`BranchingConfig`] with [`ABQ_TARGET_MODE`] for a missing `target_mode`
/// (the one default in which ABQ and BDQ differ); every other key as for BDQ.
pub(in crate::agent) fn abq_config<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<BranchingConfig, D::Error> {
    use serde::de::Error;
    let mut v = serde_yaml::Value::deserialize(d)?;
    if let serde_yaml::Value::Mapping(m) = &mut v {
        if !m.contains_key("target_mode") {
            let mode = serde_yaml::to_value(ABQ_TARGET_MODE).map_err(D::Error::custom)?;
            m.insert("target_mode".into(), mode);
        }
    }
    BranchingConfig::deserialize(v).map_err(D::Error::custom)
}

impl Default for BranchingConfig {
    /// BDQ's defaults (ABQ's are these with [`ABQ_TARGET_MODE`]).
    fn default() -> Self {
        BranchingConfig {
            bins: 25,
            trunk: vec![256, 128],
            value_hidden: 64,
            branch_hidden: 64,
            lr: 1e-4,
            adam_eps: 1e-8,
            gamma: 0.99,
            batch_size: 64,
            buffer_size: 1_000_000,
            learning_starts: 1000,
            train_every: 1,
            target_mode: TargetMode::Mean,
            loss: LossKind::SquaredError,
            grad_clip_norm: Some(10.0),
            scale_trunk_grad: true,
            // The paper gives no values; 1 -> 0.05 over the first 10% of its 2000 episodes.
            exploration: BranchExploration::EpsilonGreedy {
                start: 1.0,
                end: 0.05,
                decay_episodes: Some(200),
                decay_steps: None,
            },
            target_update: TargetUpdate {
                every: 1,
                unit: TargetUnit::Episodes,
            },
        }
    }
}

impl BranchingConfig {
    /// Rejects impossible values, naming the key.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        at_least("bins", self.bins, 2)?;
        at_most_256_bins(self.bins)?;
        widths("trunk", &self.trunk)?;
        at_least("value_hidden", self.value_hidden, 1)?;
        at_least("branch_hidden", self.branch_hidden, 1)?;
        positive("lr", self.lr)?;
        positive("adam_eps", self.adam_eps)?;
        unit_interval("gamma", self.gamma)?;
        at_least("batch_size", self.batch_size, 1)?;
        at_least("buffer_size", self.buffer_size, 1)?;
        at_least("train_every", self.train_every, 1)?;
        if let Some(c) = self.grad_clip_norm {
            positive("grad_clip_norm", c)?;
        }
        match &self.exploration {
            BranchExploration::EpsilonGreedy {
                start,
                end,
                decay_episodes,
                decay_steps,
            } => {
                unit_interval("exploration.start", *start)?;
                unit_interval("exploration.end", *end)?;
                match (decay_episodes, decay_steps) {
                    (Some(_), Some(_)) => {
                        return Err(InvalidValue {
                            key: "exploration.decay_steps",
                            problem: "give decay_episodes or decay_steps, not both".into(),
                        })
                    }
                    (None, None) => {
                        return Err(InvalidValue {
                            key: "exploration.decay_episodes",
                            problem: "missing: give decay_episodes or decay_steps".into(),
                        })
                    }
                    _ => {}
                }
            }
            BranchExploration::Gaussian { sigma } => non_negative("exploration.sigma", *sigma)?,
        }
        at_least("target_update.every", self.target_update.every, 1)
    }
}
