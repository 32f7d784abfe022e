//! SAC's hyperparameters (YAML `kind: sac`). The defaults are Stable-Baselines3's `SAC`
//! (sac/sac.py, sac/policies.py) as rl-baselines3-zoo runs it on the MuJoCo tasks;
//! `docs/reference/HYPERPARAMETERS.md` cites each one and CleanRL's differences.

use crate::agent::config::{at_least, positive, unit_interval, widths, InvalidValue};
use serde::{Deserialize, Serialize};

/// Soft Actor-Critic (Haarnoja et al. 2018, "Soft Actor-Critic Algorithms and
/// Applications") with the learned temperature.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SacConfig {
    /// Actor hidden widths, ReLU (SB3: `net_arch` 256, 256).
    pub actor_hidden: Vec<usize>,
    /// Hidden widths of each of the two critics, ReLU (256, 256).
    pub critic_hidden: Vec<usize>,
    /// Actor learning rate (SB3: `learning_rate` 3e-4, one rate for all three).
    pub actor_lr: f64,
    /// Critic learning rate (3e-4; CleanRL: `q_lr` 1e-3).
    pub critic_lr: f64,
    /// Learning rate of log alpha (3e-4).
    pub alpha_lr: f64,
    /// Adam epsilon (PyTorch's 1e-8).
    pub adam_eps: f64,
    /// Discount (0.99).
    pub gamma: f64,
    /// Polyak factor of the critic targets (0.005).
    pub tau: f64,
    /// Minibatch size (256).
    pub batch_size: usize,
    /// Replay capacity in transitions (1e6).
    pub buffer_size: usize,
    /// Uniformly random actions for this many env steps; the first update comes after
    /// the step that follows them (SB3: `num_timesteps > learning_starts`; zoo MuJoCo:
    /// 10 000; CleanRL: 5000).
    pub learning_starts: usize,
    /// One update every this many env steps (SB3: `train_freq` 1, `gradient_steps` 1).
    pub train_every: usize,
    /// Temperature at the start (SB3: `ent_coef: "auto"` starts at 1.0).
    pub initial_alpha: f64,
    /// Target entropy; null: -|A| (SB3's and CleanRL's `-prod(action_space.shape)`).
    pub target_entropy: Option<f64>,
}

impl Default for SacConfig {
    fn default() -> Self {
        SacConfig {
            actor_hidden: vec![256, 256],
            critic_hidden: vec![256, 256],
            actor_lr: 3e-4,
            critic_lr: 3e-4,
            alpha_lr: 3e-4,
            adam_eps: 1e-8,
            gamma: 0.99,
            tau: 0.005,
            batch_size: 256,
            buffer_size: 1_000_000,
            learning_starts: 10_000,
            train_every: 1,
            initial_alpha: 1.0,
            target_entropy: None,
        }
    }
}

impl SacConfig {
    /// Rejects impossible values, naming the key.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        widths("actor_hidden", &self.actor_hidden)?;
        widths("critic_hidden", &self.critic_hidden)?;
        positive("actor_lr", self.actor_lr)?;
        positive("critic_lr", self.critic_lr)?;
        positive("alpha_lr", self.alpha_lr)?;
        positive("adam_eps", self.adam_eps)?;
        unit_interval("gamma", self.gamma)?;
        unit_interval("tau", self.tau)?;
        at_least("batch_size", self.batch_size, 1)?;
        at_least("buffer_size", self.buffer_size, 1)?;
        at_least("train_every", self.train_every, 1)?;
        positive("initial_alpha", self.initial_alpha)?;
        if let Some(h) = self.target_entropy {
            if !h.is_finite() {
                return Err(InvalidValue {
                    key: "target_entropy",
                    problem: format!("must be a finite number or null, found {h}"),
                });
            }
        }
        Ok(())
    }

    /// (parameters, summed layer widths) of the actor and both critics for `obs_dim`
    /// inputs and `action_dim` dimensions, for the memory estimate.
    pub fn sizes(&self, obs_dim: usize, action_dim: usize) -> (u64, usize) {
        let params = |inp: usize, hidden: &[usize], out: usize| -> u64 {
            let mut w = vec![inp];
            w.extend(hidden);
            w.push(out);
            w.windows(2)
                .map(|p| (p[0] as u64).saturating_mul(p[1] as u64) + p[1] as u64)
                .sum()
        };
        let actor = params(obs_dim, &self.actor_hidden, 2 * action_dim);
        let critic = params(obs_dim + action_dim, &self.critic_hidden, 1);
        let w = self.actor_hidden.iter().sum::<usize>()
            + 2 * action_dim
            + 2 * (self.critic_hidden.iter().sum::<usize>() + 1);
        (actor.saturating_add(critic.saturating_mul(2)), w)
    }
}
