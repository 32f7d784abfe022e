//! The experiment file's schema (YAML), and the job config every (env, algorithm, seed)
//! resolves to, with its identity hash.
//!
//! ```yaml
//! name: quick
//! seeds: [0, 1]
//! train_episodes: 30          # shared defaults ... (or `train_steps: 300000`: env steps)
//! test_episodes: 5
//! algorithms:                 # named algorithm configs: kind + every hyperparameter
//!   abq: {kind: abq, lr: 1.0e-4}
//!   td3: {kind: td3}
//! envs:
//!   - id: HalfCheetah-v4
//!     kwargs: {ctrl_cost_weight: 0.1}   # Gymnasium constructor kwargs
//!     train_episodes: 50                # ... with per-env overrides (or train_steps)
//!     algorithms: [abq, td3]            # subset (default: all)
//!     overrides:                        # per-env hyperparameter overrides
//!       abq: {lr: 5.0e-5}
//!     seeds: {abq: [0, 1, 2, 3]}        # more seeds for some (or `[..]`: all) algorithms
//! ```
//! Algorithm mappings may use YAML anchors and merge keys (`<<: *name`), with the shared
//! blocks kept under the top-level `shared:` key.

use crate::agent::AgentConfig;
use crate::results::JobKey;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::time::Duration;

/// An experiment file that cannot be used; the message names file, line, column and key.
#[derive(Debug, thiserror::Error)]
#[error("{file}{}: {message}", location.map(|(l, c)| format!(":{l}:{c}")).unwrap_or_default())]
pub struct ConfigError {
    /// The experiment file.
    pub file: String,
    /// 1-based line and column, when known.
    pub location: Option<(usize, usize)>,
    /// What is wrong, naming the key.
    pub message: String,
}

fn default_test_episodes() -> usize {
    100
}

/// The most training or test episodes a job may have (and `play` or `env random-score`
/// may run): 500 times the paper's 2000. A job keeps a row per episode in memory, so a
/// count far past this is a typo that would end in an aborted allocation, not a run.
pub const MAX_EPISODES: usize = 1_000_000;

/// The most training env steps a job may have (`train_steps`): 500 times the largest
/// budget of the zoo's MuJoCo tables (2M); a count past it is a typo, not a run.
pub const MAX_TRAIN_STEPS: u64 = 1_000_000_000;

/// What ends a job's training: a number of episodes (the paper's protocol), or a number
/// of env steps (rl-baselines3-zoo's `n_timesteps`, CleanRL's `total_timesteps`), where the
/// episode in progress is cut at exactly that step, as SB3 and CleanRL stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrainBudget {
    /// Whole training episodes.
    Episodes(usize),
    /// Env steps in all; the last episode is cut there.
    Steps(u64),
}

impl TrainBudget {
    /// The budget a job's two fields hold: `train_steps` when set, else `train_episodes`.
    pub fn of(train_episodes: usize, train_steps: Option<u64>) -> TrainBudget {
        match train_steps {
            Some(n) => TrainBudget::Steps(n),
            None => TrainBudget::Episodes(train_episodes),
        }
    }

    /// Whether training is over after `episodes` episodes and `steps` env steps.
    pub fn reached(self, episodes: usize, steps: u64) -> bool {
        match self {
            TrainBudget::Episodes(n) => episodes >= n,
            TrainBudget::Steps(n) => steps >= n,
        }
    }

    /// The env steps the episode that starts after `steps` may take before the budget
    /// cuts it (`None`: an episode budget, which never cuts one).
    pub fn steps_left(self, steps: u64) -> Option<u64> {
        match self {
            TrainBudget::Episodes(_) => None,
            TrainBudget::Steps(n) => Some(n.saturating_sub(steps)),
        }
    }

    /// The most env steps training can take, with episodes of at most `time_limit` steps.
    pub fn max_steps(self, time_limit: usize) -> u64 {
        match self {
            TrainBudget::Episodes(n) => (n as u64).saturating_mul(time_limit as u64),
            TrainBudget::Steps(n) => n,
        }
    }

    /// The fewest training episodes there can be, with episodes of at most `time_limit`
    /// steps (a step budget: its steps in episodes that all run to the limit).
    pub fn min_episodes(self, time_limit: usize) -> usize {
        match self {
            TrainBudget::Episodes(n) => n,
            TrainBudget::Steps(n) => n.div_ceil(time_limit.max(1) as u64) as usize,
        }
    }

    /// "2000 episodes", "300000 env steps".
    pub fn describe(self) -> String {
        match self {
            TrainBudget::Episodes(n) => format!("{n} episodes"),
            TrainBudget::Steps(n) => format!("{n} env steps"),
        }
    }
}

/// A step budget out of bounds, naming its key.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum StepsError {
    /// No steps at all.
    #[error("{key} must be at least 1, found 0")]
    Zero {
        /// The budget's key.
        key: String,
    },
    /// More than [`MAX_TRAIN_STEPS`].
    #[error("{key}: {n} is more than the {MAX_TRAIN_STEPS} env steps a job may train for")]
    TooMany {
        /// The budget's key.
        key: String,
        /// The count.
        n: u64,
    },
}

/// Refuses 0 and more than [`MAX_TRAIN_STEPS`] for the step budget `key`.
pub fn check_train_steps(key: &str, n: u64) -> Result<(), StepsError> {
    let key = key.to_string();
    match n {
        0 => Err(StepsError::Zero { key }),
        n if n > MAX_TRAIN_STEPS => Err(StepsError::TooMany { key, n }),
        _ => Ok(()),
    }
}

/// An episode count out of bounds, naming its key (a YAML key or a CLI flag).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EpisodesError {
    /// No episodes at all.
    #[error("{key} must be at least 1, found 0")]
    Zero {
        /// The count's key.
        key: String,
    },
    /// More than [`MAX_EPISODES`].
    #[error("{key}: {n} is more than the {MAX_EPISODES} episodes a job may have")]
    TooMany {
        /// The count's key.
        key: String,
        /// The count.
        n: usize,
    },
}

/// The message, for the CLI's value parsers, whose errors are text.
impl From<EpisodesError> for String {
    fn from(e: EpisodesError) -> String {
        e.to_string()
    }
}

/// Refuses 0 and more than [`MAX_EPISODES`] for the count `key`.
pub fn check_episodes(key: &str, n: usize) -> Result<(), EpisodesError> {
    let key = key.to_string();
    match n {
        0 => Err(EpisodesError::Zero { key }),
        n if n > MAX_EPISODES => Err(EpisodesError::TooMany { key, n }),
        _ => Ok(()),
    }
}

/// One environment of a sweep.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvEntry {
    /// Gymnasium id, e.g. `Ant-v4`.
    pub id: String,
    /// Gymnasium constructor kwargs.
    #[serde(default)]
    pub kwargs: Option<serde_yaml::Value>,
    /// Overrides the file's training budget for this env with a number of episodes.
    #[serde(default)]
    pub train_episodes: Option<usize>,
    /// Overrides the file's training budget for this env with a number of env steps
    /// (one of `train_episodes` and `train_steps`).
    #[serde(default)]
    pub train_steps: Option<u64>,
    /// Overrides the file's `test_episodes` for this env.
    #[serde(default)]
    pub test_episodes: Option<usize>,
    /// Only these algorithm names (default: all of the file's).
    #[serde(default)]
    pub algorithms: Option<Vec<String>>,
    /// Per-algorithm hyperparameter overrides for this env (merged over the shared config).
    #[serde(default)]
    pub overrides: BTreeMap<String, serde_yaml::Value>,
    /// Overrides the file's `seeds` for this env: one list for all its algorithms, or a
    /// list per algorithm name (algorithms not named keep the file's seeds). More seeds
    /// where a comparison needs them (`abq-bench plan`) without rerunning the rest.
    #[serde(default)]
    pub seeds: Option<EnvSeeds>,
}

/// An env entry's `seeds`: `[0, 1, 2]`, or `{abq: [0, ..., 9], bdq: [0, ..., 9]}`.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum EnvSeeds {
    /// The same seeds for every algorithm of the env.
    All(Vec<u64>),
    /// Seeds per algorithm name; the others keep the file's.
    PerAlgorithm(BTreeMap<String, Vec<u64>>),
}

/// The top level of an experiment file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExperimentFile {
    /// Name of the sweep (used for the default output folder).
    pub name: String,
    /// Free text, e.g. where the protocol comes from.
    #[serde(default)]
    pub description: Option<String>,
    /// Seeds; one job per (env, algorithm, seed).
    pub seeds: Vec<u64>,
    /// Training episodes per job (paper: 2000); one of this and `train_steps`.
    #[serde(default)]
    pub train_episodes: Option<usize>,
    /// Training env steps per job, the episode in progress cut at the last one (the zoo's
    /// `n_timesteps`); one of this and `train_episodes`.
    #[serde(default)]
    pub train_steps: Option<u64>,
    /// Greedy test episodes per job after training (paper: 100).
    #[serde(default = "default_test_episodes")]
    pub test_episodes: usize,
    /// Shared hyperparameter blocks, to be pulled into algorithms with YAML anchors and
    /// merge keys (`<<: *name`); not used otherwise.
    #[serde(default)]
    pub shared: Option<serde_yaml::Value>,
    /// Named algorithm configs (`kind` + hyperparameters; defaults fill the rest).
    pub algorithms: BTreeMap<String, serde_yaml::Value>,
    /// Environments, in order.
    pub envs: Vec<EnvEntry>,
    /// Wall time between mid-job checkpoints (`10m` by default, `0` turns them off).
    #[serde(default)]
    pub checkpoint_every: Option<String>,
    /// Layout of each job's random streams (`rng::JobStreams`): 1, the default, is the
    /// layout every committed result was made with; 2 gives every consumer its own stream.
    #[serde(default = "rng_streams_v1")]
    pub rng_streams: u32,
}

/// The stream layout of every job made before the key existed.
fn rng_streams_v1() -> u32 {
    1
}

/// Left out of a job's JSON at 1, so that every hash written before the key stays valid.
fn is_rng_streams_v1(v: &u32) -> bool {
    *v == 1
}

/// One (env, algorithm, seed) job, fully resolved: everything its result depends on.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct JobConfig {
    /// The sweep's name.
    pub experiment: String,
    /// Gymnasium env id.
    pub env: String,
    /// Gymnasium constructor kwargs (JSON object, or null for the defaults).
    pub env_kwargs: serde_json::Value,
    /// The algorithm's name in the experiment file.
    pub algo: String,
    /// Every hyperparameter of the agent, defaults included.
    pub agent: AgentConfig,
    /// Seed of the agent, the env resets and the exploration.
    pub seed: u64,
    /// Training episodes; 0 (and left out of the JSON) when `train_steps` is the
    /// budget. Read the budget with [`JobConfig::budget`].
    #[serde(default, skip_serializing_if = "is_zero")]
    pub train_episodes: usize,
    /// Training env steps, when they are the budget instead of episodes; left out of the
    /// JSON otherwise, so that every hash written before the key stays valid.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub train_steps: Option<u64>,
    /// Greedy test episodes.
    pub test_episodes: usize,
    /// Layout of the job's random streams (`rng::JobStreams`); absent means 1, the layout
    /// of every job made before the key existed.
    #[serde(default = "rng_streams_v1", skip_serializing_if = "is_rng_streams_v1")]
    pub rng_streams: u32,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

impl JobConfig {
    /// What ends the job's training: `train_steps` when set, else `train_episodes`.
    pub fn budget(&self) -> TrainBudget {
        TrainBudget::of(self.train_episodes, self.train_steps)
    }

    /// The job's key: its folder under the results root and its name.
    pub fn job_key(&self) -> JobKey {
        JobKey::new(&self.env, &self.algo, self.seed)
    }

    /// `<env>/<algo>/seed-<k>`, the text of [`JobConfig::job_key`].
    pub fn key(&self) -> String {
        self.job_key().to_string()
    }

    /// sha256 of the canonical JSON of the config (first 16 hex digits): the job's
    /// identity, which its results folder and checkpoints carry. It survives growth by one
    /// rule: a key added later reproduces the old behaviour at its default and is left out
    /// of the JSON while at that default (`agent::config::is_default`), so every hash
    /// written before stays valid; `tests/data/config-hashes.tsv` holds the hash of every
    /// job of `experiments/*.yaml` and a test fails when one changes.
    pub fn hash(&self) -> String {
        identity_hash(self)
    }
}

/// sha256 of `value`'s JSON, first 16 hex digits. serde_json writes struct fields in
/// declaration order and map keys sorted, so the text, and the hash, depend only on the
/// values (and on which fields are written: see [`JobConfig::hash`]).
pub fn identity_hash<T: Serialize>(value: &T) -> String {
    let json = serde_json::to_string(value).expect("configs serialise");
    Sha256::digest(json.as_bytes())
        .iter()
        .take(8)
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// A name that is safe as a folder, a TSV field and a word of a shell script: ASCII
/// letters, digits, `-`, `_` and `.`, not empty and not starting with `.`.
pub fn is_plain_name(name: &str) -> bool {
    !name.is_empty()
        && !name.starts_with('.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
}

/// A duration that [`parse_duration`] cannot read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DurationError {
    /// A leading `-`.
    #[error("a duration cannot be negative, found {0:?}")]
    Negative(String),
    /// Not in humantime's units.
    #[error("expected a duration such as 90s, 45m or 2h30m, found {text:?} ({reason})")]
    Unreadable {
        /// The text as given.
        text: String,
        /// humantime's reason.
        reason: String,
    },
}

/// Parses `90s`, `45m`, `2h30m`, `1h 5m` (humantime's units); `0` alone means zero.
pub fn parse_duration(text: &str) -> Result<Duration, DurationError> {
    let t = text.trim();
    if t == "0" {
        return Ok(Duration::ZERO);
    }
    if t.starts_with('-') {
        return Err(DurationError::Negative(text.to_string()));
    }
    humantime::parse_duration(t).map_err(|e| DurationError::Unreadable {
        text: text.to_string(),
        reason: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_key_added_at_its_old_default_leaves_the_hash_unchanged() {
        use crate::agent::config::is_default;
        #[derive(Serialize)]
        struct Before {
            lr: f64,
            bins: usize,
        }
        #[derive(Serialize)]
        struct After {
            lr: f64,
            bins: usize,
            #[serde(skip_serializing_if = "is_default")]
            n_step_extra: usize,
        }
        let before = identity_hash(&Before { lr: 1e-4, bins: 25 });
        let same = After {
            lr: 1e-4,
            bins: 25,
            n_step_extra: 0,
        };
        assert_eq!(identity_hash(&same), before);
        let used = After {
            n_step_extra: 2,
            ..same
        };
        assert_ne!(identity_hash(&used), before);
    }

    #[test]
    fn episode_counts() {
        assert_eq!(check_episodes("train_episodes", 1), Ok(()));
        assert_eq!(check_episodes("train_episodes", MAX_EPISODES), Ok(()));
        let e = check_episodes("--episodes", 0).unwrap_err();
        assert_eq!(e.to_string(), "--episodes must be at least 1, found 0");
        let e = check_episodes("test_episodes", MAX_EPISODES + 1).unwrap_err();
        assert_eq!(
            String::from(e),
            "test_episodes: 1000001 is more than the 1000000 episodes a job may have"
        );
    }

    #[test]
    fn durations() {
        assert_eq!(parse_duration("0"), Ok(Duration::ZERO));
        assert_eq!(parse_duration(" 2h30m "), Ok(Duration::from_secs(9000)));
        let e = parse_duration("-5m").unwrap_err();
        assert_eq!(e, DurationError::Negative("-5m".into()));
        assert_eq!(
            e.to_string(),
            "a duration cannot be negative, found \"-5m\""
        );
        let e = parse_duration("soon").unwrap_err().to_string();
        assert!(
            e.starts_with("expected a duration such as 90s, 45m or 2h30m, found \"soon\" ("),
            "{e}"
        );
    }
}
