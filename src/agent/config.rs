//! Every agent hyperparameter, deserialised from YAML (`kind: abq|bdq|ddpg|td3|decqn`;
//! DecQN's keys live with the agent, in `decqn.rs`).
//!
//! Defaults: network sizes, 25 bins, epsilon-greedy and the episode-wise hard target copy
//! come from the ABQ paper (Sec. 3.3, Algorithm 1); what the paper leaves open comes from
//! BDQ's reference code (atavakol/action-branching-agents) for ABQ/BDQ, and from the TD3
//! author code (sfujim/TD3, `TD3.py` / `OurDDPG.py`) for TD3/DDPG. ABQ and BDQ share one
//! config type so that they can only differ where the YAML says so, and in one default:
//! ABQ's TD target is the paper's per-branch one (Eq. 7), BDQ's its reference's mean.

use super::branching::net::TargetMode;
pub use super::decqn::DecqnConfig;
use super::kind::AgentKind;
pub use super::sac::SacConfig;
use crate::nn::loss::LossKind;
use serde::{Deserialize, Serialize};

/// Whether `v` is its type's default. A key added to a config after results exist must
/// reproduce the old behaviour at its default and carry
/// `#[serde(default, skip_serializing_if = "is_default")]` (or a function naming the old
/// value), so that it is left out of the job's JSON while unused and no existing config
/// hash changes (CONTRIBUTING.md, "Config identity").
pub fn is_default<T: Default + PartialEq>(v: &T) -> bool {
    *v == T::default()
}

/// One agent's configuration; the variant is the agent's kind ([`AgentConfig::kind`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum AgentConfig {
    /// Advantage Branching Dueling Q-network (the paper); without a `target_mode` key it
    /// takes the paper's per-branch target ([`ABQ_TARGET_MODE`]).
    Abq(#[serde(deserialize_with = "abq_config")] BranchingConfig),
    /// Branching Dueling Q-network (Tavakoli et al. 2018).
    Bdq(BranchingConfig),
    /// DDPG as in the TD3 authors' "OurDDPG".
    Ddpg(DdpgConfig),
    /// TD3 (Fujimoto et al. 2018).
    Td3(Td3Config),
    /// DecQN (Seyde et al. 2023): decoupled per-dimension utilities.
    Decqn(DecqnConfig),
    /// Soft Actor-Critic (Haarnoja et al. 2018).
    Sac(SacConfig),
}

/// Exploration of the branching agents.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BranchExploration {
    /// The paper: with probability epsilon a uniformly random action (all branches),
    /// epsilon linear in the episode index from `start` to `end` over `decay_episodes`.
    EpsilonGreedy {
        /// Epsilon in the first episode.
        start: f64,
        /// Epsilon from episode `decay_episodes` on.
        end: f64,
        /// Episodes of the linear decay.
        decay_episodes: usize,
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
fn abq_config<'de, D: serde::Deserializer<'de>>(d: D) -> Result<BranchingConfig, D::Error> {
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
                decay_episodes: 200,
            },
            target_update: TargetUpdate {
                every: 1,
                unit: TargetUnit::Episodes,
            },
        }
    }
}

/// DDPG and TD3 hyperparameters (TD3 author code `TD3.py` / `OurDDPG.py`): the keys the
/// two share, with what sets the kind apart in `extras` ([`DdpgExtras`]: nothing,
/// [`Td3Extras`]: target smoothing and the delayed actor). The extras sit between
/// `exploration_noise` and `train_every` so that the serialised key order, and with it
/// every job's config hash, is that of the YAML keys as they always were.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ActorCriticConfig<X> {
    /// Actor hidden widths (256, 256).
    pub actor_hidden: Vec<usize>,
    /// Critic hidden widths, each of the critics (256, 256).
    pub critic_hidden: Vec<usize>,
    /// Actor learning rate (3e-4).
    pub actor_lr: f64,
    /// Critic learning rate (3e-4).
    pub critic_lr: f64,
    /// Adam epsilon (1e-8).
    pub adam_eps: f64,
    /// Discount (0.99).
    pub gamma: f64,
    /// Polyak factor of the target update (0.005).
    pub tau: f64,
    /// Minibatch size (256).
    pub batch_size: usize,
    /// Replay capacity (1e6).
    pub buffer_size: usize,
    /// Uniformly random actions for this many env steps; updates start after them
    /// (25 000 in the author code, 10 000 in the 2018 paper).
    pub start_steps: usize,
    /// Exploration noise std as a fraction of the half action range (0.1).
    pub exploration_noise: f64,
    /// The keys of this kind only.
    #[serde(flatten)]
    pub extras: X,
    /// One update every this many env steps (1).
    pub train_every: usize,
}

/// DDPG ("OurDDPG" of the TD3 authors).
pub type DdpgConfig = ActorCriticConfig<DdpgExtras>;
/// TD3 (Fujimoto et al. 2018).
pub type Td3Config = ActorCriticConfig<Td3Extras>;

impl<X: Default> Default for ActorCriticConfig<X> {
    fn default() -> Self {
        ActorCriticConfig {
            actor_hidden: vec![256, 256],
            critic_hidden: vec![256, 256],
            actor_lr: 3e-4,
            critic_lr: 3e-4,
            adam_eps: 1e-8,
            gamma: 0.99,
            tau: 0.005,
            batch_size: 256,
            buffer_size: 1_000_000,
            start_steps: 25_000,
            exploration_noise: 0.1,
            extras: X::default(),
            train_every: 1,
        }
    }
}

/// What TD3 adds to DDPG (author code `TD3.py`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Td3Extras {
    /// Target policy smoothing noise std, fraction of the half range (0.2).
    pub policy_noise: f64,
    /// Clip of the smoothing noise, fraction of the half range (0.5).
    pub noise_clip: f64,
    /// Actor and target updates every this many critic updates (2).
    pub policy_delay: usize,
}

impl Default for Td3Extras {
    fn default() -> Self {
        Td3Extras {
            policy_noise: 0.2,
            noise_clip: 0.5,
            policy_delay: 2,
        }
    }
}

/// DDPG has no keys of its own: it is TD3 with one critic, no smoothing, no delay.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct DdpgExtras {}

/// DDPG or TD3: what the one actor-critic agent needs to know of its kind.
pub trait ActorCriticKind: Clone + Send + 'static {
    /// The kind (the tag of saved weights and states).
    const KIND: AgentKind;
    /// Two critics and the clipped double-Q target (TD3) or one (DDPG).
    const TWIN: bool;
    /// Smoothing noise, its clip and the actor delay (DDPG: 0, 0, 1: none of them).
    fn td3(&self) -> Td3Extras;
}

impl ActorCriticKind for DdpgExtras {
    const KIND: AgentKind = AgentKind::Ddpg;
    const TWIN: bool = false;
    fn td3(&self) -> Td3Extras {
        Td3Extras {
            policy_noise: 0.0,
            noise_clip: 0.0,
            policy_delay: 1,
        }
    }
}

impl ActorCriticKind for Td3Extras {
    const KIND: AgentKind = AgentKind::Td3;
    const TWIN: bool = true;
    fn td3(&self) -> Td3Extras {
        *self
    }
}

/// A config value that cannot work: the key's dotted path (`exploration.end`) and what is
/// wrong with it, so that a caller can point at the key without reading the message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key} {problem}")]
pub struct InvalidValue {
    /// The key, dotted from the agent's block (`lr`, `exploration.end`).
    pub key: &'static str,
    /// What was expected and what was found (`must be in [0, 1], found 1.5`).
    pub problem: String,
}

impl InvalidValue {
    /// The last part of the key's path (`end` of `exploration.end`).
    pub fn leaf(&self) -> &'static str {
        self.key.rsplit('.').next().unwrap_or(self.key)
    }
}

fn invalid(key: &'static str, problem: String) -> InvalidValue {
    InvalidValue { key, problem }
}

pub(super) fn positive(key: &'static str, v: f64) -> Result<(), InvalidValue> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(invalid(
            key,
            format!("must be a finite number > 0, found {v}"),
        ))
    }
}

pub(super) fn at_least(key: &'static str, v: usize, min: usize) -> Result<(), InvalidValue> {
    if v >= min {
        Ok(())
    } else {
        Err(invalid(key, format!("must be at least {min}, found {v}")))
    }
}

pub(super) fn unit_interval(key: &'static str, v: f64) -> Result<(), InvalidValue> {
    if (0.0..=1.0).contains(&v) {
        Ok(())
    } else {
        Err(invalid(key, format!("must be in [0, 1], found {v}")))
    }
}

pub(super) fn non_negative(key: &'static str, v: f64) -> Result<(), InvalidValue> {
    if v >= 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(invalid(
            key,
            format!("must be a finite number >= 0, found {v}"),
        ))
    }
}

pub(super) fn widths(key: &'static str, w: &[usize]) -> Result<(), InvalidValue> {
    if w.is_empty() || w.contains(&0) {
        Err(invalid(
            key,
            format!("must be a non-empty list of widths >= 1, found {w:?}"),
        ))
    } else {
        Ok(())
    }
}

/// Bins are stored as `u8` in the replay buffer.
pub(super) fn at_most_256_bins(bins: usize) -> Result<(), InvalidValue> {
    if bins > 256 {
        return Err(invalid(
            "bins",
            format!("must be at most 256 (stored as u8), found {bins}"),
        ));
    }
    Ok(())
}

impl BranchingConfig {
    fn validate(&self) -> Result<(), InvalidValue> {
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
            BranchExploration::EpsilonGreedy { start, end, .. } => {
                unit_interval("exploration.start", *start)?;
                unit_interval("exploration.end", *end)?;
            }
            BranchExploration::Gaussian { sigma } => non_negative("exploration.sigma", *sigma)?,
        }
        at_least("target_update.every", self.target_update.every, 1)
    }
}

impl<X: ActorCriticKind> ActorCriticConfig<X> {
    fn validate(&self) -> Result<(), InvalidValue> {
        widths("actor_hidden", &self.actor_hidden)?;
        widths("critic_hidden", &self.critic_hidden)?;
        positive("actor_lr", self.actor_lr)?;
        positive("critic_lr", self.critic_lr)?;
        positive("adam_eps", self.adam_eps)?;
        unit_interval("gamma", self.gamma)?;
        unit_interval("tau", self.tau)?;
        at_least("batch_size", self.batch_size, 1)?;
        at_least("buffer_size", self.buffer_size, 1)?;
        at_least("train_every", self.train_every, 1)?;
        let td3 = self.extras.td3();
        at_least("policy_delay", td3.policy_delay, 1)?;
        non_negative("exploration_noise", self.exploration_noise)?;
        non_negative("policy_noise", td3.policy_noise)?;
        non_negative("noise_clip", td3.noise_clip)
    }

    /// The replay keys, by reference.
    fn replay_keys_mut(&mut self) -> ReplayKeysMut<'_> {
        ReplayKeysMut {
            buffer_size: &mut self.buffer_size,
            batch_size: &mut self.batch_size,
            learning_start: &mut self.start_steps,
        }
    }
}

/// The replay keys every kind has, by reference (DDPG and TD3 call the learning start
/// `start_steps`, ABQ and BDQ `learning_starts`).
pub struct ReplayKeysMut<'a> {
    /// `buffer_size`.
    pub buffer_size: &'a mut usize,
    /// `batch_size`.
    pub batch_size: &'a mut usize,
    /// Env steps (DDPG/TD3) or stored transitions (ABQ/BDQ) before the first update.
    pub learning_start: &'a mut usize,
}

impl AgentConfig {
    /// Rejects impossible values, naming the key.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        match self {
            AgentConfig::Abq(c) | AgentConfig::Bdq(c) => c.validate(),
            AgentConfig::Ddpg(c) => c.validate(),
            AgentConfig::Td3(c) => c.validate(),
            AgentConfig::Decqn(c) => c.validate(),
            AgentConfig::Sac(c) => c.validate(),
        }?;
        // Every kind samples its batches from its buffer: a batch larger than the buffer
        // would draw the same transitions over and over, never what was asked for.
        let mut c = self.clone();
        let keys = c.replay_keys_mut();
        if *keys.batch_size > *keys.buffer_size {
            return Err(invalid(
                "batch_size",
                format!(
                    "{} is larger than buffer_size {}: a batch is drawn from the buffer",
                    keys.batch_size, keys.buffer_size
                ),
            ));
        }
        Ok(())
    }

    /// Which agent this configures.
    pub fn kind(&self) -> AgentKind {
        match self {
            AgentConfig::Abq(_) => AgentKind::Abq,
            AgentConfig::Bdq(_) => AgentKind::Bdq,
            AgentConfig::Ddpg(_) => AgentKind::Ddpg,
            AgentConfig::Td3(_) => AgentKind::Td3,
            AgentConfig::Decqn(_) => AgentKind::Decqn,
            AgentConfig::Sac(_) => AgentKind::Sac,
        }
    }

    /// Bins per action dimension (ABQ, BDQ and DecQN).
    pub fn bins(&self) -> Option<usize> {
        match self {
            AgentConfig::Abq(c) | AgentConfig::Bdq(c) => Some(c.bins),
            AgentConfig::Decqn(c) => Some(c.bins),
            AgentConfig::Ddpg(_) | AgentConfig::Td3(_) | AgentConfig::Sac(_) => None,
        }
    }

    /// The replay keys every kind has, to read or change them whatever the kind.
    pub fn replay_keys_mut(&mut self) -> ReplayKeysMut<'_> {
        match self {
            AgentConfig::Abq(c) | AgentConfig::Bdq(c) => ReplayKeysMut {
                buffer_size: &mut c.buffer_size,
                batch_size: &mut c.batch_size,
                learning_start: &mut c.learning_starts,
            },
            AgentConfig::Ddpg(c) => c.replay_keys_mut(),
            AgentConfig::Td3(c) => c.replay_keys_mut(),
            AgentConfig::Decqn(c) => ReplayKeysMut {
                buffer_size: &mut c.buffer_size,
                batch_size: &mut c.batch_size,
                learning_start: &mut c.learning_starts,
            },
            AgentConfig::Sac(c) => ReplayKeysMut {
                buffer_size: &mut c.buffer_size,
                batch_size: &mut c.batch_size,
                learning_start: &mut c.learning_starts,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yaml_with_kind_and_partial_keys_uses_the_defaults() {
        let c: AgentConfig = serde_yaml::from_str(
            "kind: abq\nlr: 0.001\nexploration: {kind: epsilon_greedy, start: 1.0, end: 0.1, decay_episodes: 50}\ntarget_update: {every: 500, unit: steps}\ntarget_mode: independent\n",
        )
        .expect("valid yaml");
        let AgentConfig::Abq(b) = &c else {
            panic!("wrong kind {c:?}")
        };
        assert_eq!(b.lr, 0.001);
        assert_eq!(b.bins, 25);
        assert_eq!(b.target_mode, TargetMode::Independent);
        assert_eq!(
            b.target_update,
            TargetUpdate {
                every: 500,
                unit: TargetUnit::Steps
            }
        );
        assert!(c.validate().is_ok());
        assert_eq!(c.kind().name(), "abq");
        let t: AgentConfig = serde_yaml::from_str("kind: td3\nstart_steps: 1000\n").expect("valid");
        assert_eq!(
            t,
            AgentConfig::Td3(Td3Config {
                start_steps: 1000,
                ..Td3Config::default()
            })
        );
    }

    #[test]
    fn abq_defaults_to_the_papers_per_branch_target_and_bdq_to_the_mean() {
        let mode = |y: &str| match serde_yaml::from_str::<AgentConfig>(y).expect("parses") {
            AgentConfig::Abq(c) | AgentConfig::Bdq(c) => c.target_mode,
            other => panic!("{other:?}"),
        };
        assert_eq!(mode("kind: abq\n"), TargetMode::Independent);
        assert_eq!(mode("kind: abq\nlr: 0.01\n"), TargetMode::Independent);
        assert_eq!(mode("kind: abq\ntarget_mode: mean\n"), TargetMode::Mean);
        assert_eq!(mode("kind: bdq\n"), TargetMode::Mean);
        assert_eq!(
            mode("kind: bdq\ntarget_mode: independent\n"),
            TargetMode::Independent
        );
        // The resolved value is written out, so a job's config says which target it used.
        let json = serde_json::to_string(&AgentKind::Abq.default_config()).expect("json");
        assert!(json.contains(r#""target_mode":"independent""#), "{json}");
        let back: AgentConfig = serde_json::from_str(&json).expect("reads back");
        assert_eq!(back, AgentKind::Abq.default_config());
        let e = serde_yaml::from_str::<AgentConfig>("kind: abq\nlrr: 1\n").unwrap_err();
        assert!(e.to_string().contains("unknown field `lrr`"), "{e}");
    }

    #[test]
    fn unknown_keys_and_impossible_values_are_named() {
        let e = serde_yaml::from_str::<AgentConfig>("kind: bdq\nlearning_rate: 0.1\n").unwrap_err();
        assert!(e.to_string().contains("learning_rate"), "{e}");
        let e = serde_yaml::from_str::<AgentConfig>(
            "kind: bdq\nexploration: {kind: gaussian, sigma: 0.2, mu: 1}\n",
        )
        .unwrap_err();
        assert!(e.to_string().contains("mu"), "{e}");
        assert!(serde_yaml::from_str::<AgentConfig>("kind: dqn\n").is_err());
        let bad = |y: &str| {
            serde_yaml::from_str::<AgentConfig>(y)
                .expect("parses")
                .validate()
                .unwrap_err()
        };
        let e = bad("kind: abq\nexploration: {kind: epsilon_greedy, start: 1.0, end: 1.5, decay_episodes: 50}\n");
        assert_eq!((e.key, e.leaf()), ("exploration.end", "end"));
        assert_eq!(
            e.to_string(),
            "exploration.end must be in [0, 1], found 1.5"
        );
        let e = bad("kind: ddpg\nbatch_size: 9\nbuffer_size: 8\n");
        assert_eq!(e.key, "batch_size");
        assert!(e
            .to_string()
            .starts_with("batch_size 9 is larger than buffer_size 8"));
        assert_eq!(bad("kind: abq\nbins: 1\n").key, "bins");
        assert_eq!(bad("kind: abq\nbins: 300\n").key, "bins");
        assert_eq!(bad("kind: bdq\nlr: 0\n").key, "lr");
        assert_eq!(bad("kind: ddpg\nbatch_size: 0\n").key, "batch_size");
        assert_eq!(bad("kind: td3\ngamma: 1.5\n").key, "gamma");
        assert_eq!(bad("kind: td3\npolicy_delay: 0\n").key, "policy_delay");
    }
}
