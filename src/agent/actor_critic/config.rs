//! DDPG's and TD3's hyperparameters (YAML `kind: ddpg` / `kind: td3`), from the TD3
//! author code (sfujim/TD3, `TD3.py` / `OurDDPG.py`): one generic type whose extras are
//! what sets the kinds apart.

use crate::agent::config::{
    at_least, non_negative, positive, unit_interval, widths, InvalidValue, ReplayKeysMut,
};
use crate::agent::kind::AgentKind;
use serde::{Deserialize, Serialize};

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

impl<X: ActorCriticKind> ActorCriticConfig<X> {
    /// Rejects impossible values, naming the key.
    pub fn validate(&self) -> Result<(), InvalidValue> {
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
    pub fn replay_keys_mut(&mut self) -> ReplayKeysMut<'_> {
        ReplayKeysMut {
            buffer_size: &mut self.buffer_size,
            batch_size: &mut self.batch_size,
            learning_start: &mut self.start_steps,
        }
    }
}
