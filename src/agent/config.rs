//! An agent's configuration as YAML gives it (`kind: abq|bdq|ddpg|td3|decqn|sac` and the
//! kind's keys): the [`AgentConfig`] enum over the kinds, and what every kind's config
//! shares (the key validators, [`InvalidValue`], the replay keys, [`is_default`]). Each
//! kind's own keys live beside the agent, in its family folder or file:
//! `branching/config.rs` (ABQ, BDQ), `actor_critic/config.rs` (DDPG, TD3), `decqn.rs`,
//! `sac/config.rs`; they are re-exported here.

pub use super::actor_critic::config::{
    ActorCriticConfig, ActorCriticKind, DdpgConfig, DdpgExtras, Td3Config, Td3Extras,
};
use super::branching::config::abq_config;
pub use super::branching::config::{
    BranchExploration, BranchingConfig, TargetUnit, TargetUpdate, ABQ_TARGET_MODE,
};
pub use super::decqn::DecqnConfig;
use super::kind::AgentKind;
pub use super::sac::SacConfig;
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

pub(in crate::agent) fn positive(key: &'static str, v: f64) -> Result<(), InvalidValue> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(invalid(
            key,
            format!("must be a finite number > 0, found {v}"),
        ))
    }
}

pub(in crate::agent) fn at_least(
    key: &'static str,
    v: usize,
    min: usize,
) -> Result<(), InvalidValue> {
    if v >= min {
        Ok(())
    } else {
        Err(invalid(key, format!("must be at least {min}, found {v}")))
    }
}

pub(in crate::agent) fn unit_interval(key: &'static str, v: f64) -> Result<(), InvalidValue> {
    if (0.0..=1.0).contains(&v) {
        Ok(())
    } else {
        Err(invalid(key, format!("must be in [0, 1], found {v}")))
    }
}

pub(in crate::agent) fn non_negative(key: &'static str, v: f64) -> Result<(), InvalidValue> {
    if v >= 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(invalid(
            key,
            format!("must be a finite number >= 0, found {v}"),
        ))
    }
}

pub(in crate::agent) fn widths(key: &'static str, w: &[usize]) -> Result<(), InvalidValue> {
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
pub(in crate::agent) fn at_most_256_bins(bins: usize) -> Result<(), InvalidValue> {
    if bins > 256 {
        return Err(invalid(
            "bins",
            format!("must be at most 256 (stored as u8), found {bins}"),
        ));
    }
    Ok(())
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
    use crate::agent::branching::net::TargetMode;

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
        // The decay in episodes or in env steps, one or the other.
        let e = bad("kind: abq\nexploration: {kind: epsilon_greedy, start: 1.0, end: 0.1, decay_episodes: 5, decay_steps: 500}\n");
        assert_eq!(e.key, "exploration.decay_steps");
        assert!(e.to_string().contains("not both"), "{e}");
        let e = bad("kind: abq\nexploration: {kind: epsilon_greedy, start: 1.0, end: 0.1}\n");
        assert_eq!(e.key, "exploration.decay_episodes");
        let steps: AgentConfig = serde_yaml::from_str(
            "kind: abq\nexploration: {kind: epsilon_greedy, start: 1.0, end: 0.1, decay_steps: 500}\n",
        )
        .unwrap();
        steps.validate().unwrap();
        let text = serde_yaml::to_string(&steps).unwrap();
        assert!(
            text.contains("decay_steps: 500") && !text.contains("decay_episodes"),
            "{text}"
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
