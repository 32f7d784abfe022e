//! Gymnasium-shaped environments: the [`Env`] trait, the v4/v1 tasks, BipedalWalker-v3 and
//! the registry that makes an env from its Gymnasium id and kwargs.

/// Declares a Gymnasium constructor-kwargs struct with every field's Gymnasium default
/// next to it, so names and defaults are written once (serde fills a missing field from
/// `Default` and rejects an unknown one, naming it).
macro_rules! gym_kwargs {
    ($(
        $(#[$meta:meta])*
        pub struct $name:ident { $($(#[$fmeta:meta])* $field:ident: $ty:ty = $default:expr,)* }
    )*) => {$(
        $(#[$meta])*
        #[derive(Debug, Clone, serde::Deserialize)]
        #[serde(deny_unknown_fields, default)]
        pub struct $name { $($(#[$fmeta])* pub $field: $ty,)* }

        impl Default for $name {
            fn default() -> Self {
                $name { $($field: $default,)* }
            }
        }
    )*};
}

pub mod bipedal;
pub mod conformance;
pub mod mujoco_envs;
pub mod pendulum;
pub mod random_policy;
pub mod registry;
pub mod tables;
pub mod time_limit;

pub use registry::{make, EnvInfo, Family, ModelSource, RegisteredEnv, ENV_IDS};
pub use time_limit::{TimeLimit, Unwrapped};

use crate::mujoco::MjError;
use rand_chacha::ChaCha8Rng;

/// Static facts about an environment (Gymnasium's spaces, `dt` and the TimeLimit).
#[derive(Debug, Clone, PartialEq)]
pub struct EnvSpec {
    /// Gymnasium id, e.g. `HalfCheetah-v4`.
    pub id: &'static str,
    /// Length of the observation vector.
    pub obs_dim: usize,
    /// Lower action bounds (float32 values widened to f64, as Gymnasium's Box holds them).
    pub action_low: Vec<f64>,
    /// Upper action bounds.
    pub action_high: Vec<f64>,
    /// Seconds of simulated time per env step.
    pub dt: f64,
    /// TimeLimit: `truncated` becomes true on this step count.
    pub time_limit: usize,
}

impl EnvSpec {
    /// Number of action dimensions.
    pub fn action_dim(&self) -> usize {
        self.action_low.len()
    }

    /// The observation length and action box, what an agent is built for.
    pub fn spaces(&self) -> crate::space::Spaces<'_> {
        crate::space::Spaces {
            obs_dim: self.obs_dim,
            action_low: &self.action_low,
            action_high: &self.action_high,
        }
    }
}

/// What `step` returns besides the observation and info (read through [`Env::obs`] and
/// [`Env::info`], so that stepping allocates nothing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    /// The reward of this step.
    pub reward: f64,
    /// The MDP ended (no bootstrap).
    pub terminated: bool,
    /// The time limit ended the episode (bootstrap from the next state).
    pub truncated: bool,
}

/// A full simulator state to reset to, for replaying a recorded episode.
#[derive(Debug, Clone, PartialEq)]
pub enum EnvState {
    /// MuJoCo generalised positions and velocities as they are after Gymnasium's
    /// `set_state` (quaternions already normalised); kept as given.
    Mujoco { qpos: Vec<f64>, qvel: Vec<f64> },
    /// The arguments Gymnasium's `reset_model` passed to `set_state` (before `mj_forward`
    /// normalised the quaternions), which reproduces a reset exactly.
    MujocoSetState { qpos: Vec<f64>, qvel: Vec<f64> },
    /// Pendulum's `[theta, thetadot]`.
    Pendulum { theta: f64, theta_dot: f64 },
    /// BipedalWalker's episode start: terrain and hull force (Box2D's contact caches
    /// cannot be captured mid-episode, so an episode is reset to from its start).
    Bipedal(Box<bipedal::BipedalScenario>),
}

/// What a picture of the env's current state needs (for `play`'s renderers), borrowed
/// from the env: drawing never changes the simulation.
// Made once per drawn frame and passed by value: boxing the large variant would allocate
// per frame for nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy)]
pub enum View<'a> {
    /// Nothing to draw yet (before the first reset).
    Empty,
    /// A MuJoCo env's generalised positions and velocities (a renderer runs its own
    /// `mj_forward` on its own `mjData`).
    Mujoco { qpos: &'a [f64], qvel: &'a [f64] },
    /// Pendulum's angle (0 = upright).
    Pendulum { theta: f64 },
    /// BipedalWalker's bodies in world coordinates (metres) and the episode's terrain.
    #[cfg(feature = "box2d")]
    Bipedal(bipedal::Picture<'a>),
}

/// Errors of environment construction and stepping.
#[derive(Debug, thiserror::Error)]
pub enum EnvError {
    /// The id is not in the registry.
    #[error("unknown environment '{id}'; known: {}", ENV_IDS.join(", "))]
    UnknownEnv { id: String },
    /// A constructor kwarg is unknown or has the wrong type or value.
    #[error("bad kwargs for {id}: {message}")]
    BadKwargs { id: String, message: String },
    /// The action has the wrong length or a non-finite value.
    #[error("{id}: action must have {expected} finite values, got {found}")]
    BadAction {
        id: &'static str,
        expected: usize,
        found: String,
    },
    /// The reset state does not fit the model.
    #[error("{id}: cannot reset to the given state: {message}")]
    BadState { id: &'static str, message: String },
    /// A model file could not be read.
    #[error("cannot read model {path}: {message}")]
    ModelFile { path: String, message: String },
    /// MuJoCo reported an error or an unstable simulation.
    #[error("{id}: {source}")]
    Physics { id: &'static str, source: MjError },
    /// step() before reset().
    #[error("{id}: step() called before reset()")]
    NotReset { id: &'static str },
    /// The simulation produced a non-finite state or reward (`step` counts the steps
    /// since reset; [`TimeLimit`], which counts them, fills it in).
    #[error("{id}: non-finite {what} at step {step}")]
    NonFinite {
        id: &'static str,
        what: &'static str,
        step: usize,
    },
    /// Any other environment failure (e.g. the Box2D backend).
    #[error("{id}: {message}")]
    Other { id: &'static str, message: String },
}

/// A Gymnasium environment with its TimeLimit wrapper (what `gym.make` returns; every env
/// here is a [`TimeLimit`] around an [`Unwrapped`] env).
///
/// `reset(Some(seed))` seeds the env's own RNG (ChaCha8) like Gymnasium's
/// `reset(seed=...)`; `reset(None)` continues the stream. Observations are f64 (the
/// MuJoCo envs' float64; float32 envs widen their values).
pub trait Env {
    /// Spaces, dt and time limit.
    fn spec(&self) -> &EnvSpec;
    /// Starts an episode and returns the first observation.
    fn reset(&mut self, seed: Option<u64>) -> Result<&[f64], EnvError>;
    /// Applies one action; the new observation is in [`Env::obs`].
    fn step(&mut self, action: &[f64]) -> Result<StepOutcome, EnvError>;
    /// The current observation.
    fn obs(&self) -> &[f64];
    /// Gymnasium's float info terms of the last step (empty after reset).
    fn info(&self) -> &[(&'static str, f64)];
    /// Steps since the last reset (what TimeLimit counts).
    fn elapsed_steps(&self) -> usize;
    /// Starts an episode from an explicit state (replay); returns the first observation.
    fn reset_to(&mut self, state: &EnvState) -> Result<&[f64], EnvError>;
    /// The current simulator state.
    fn state(&self) -> EnvState;
    /// The RNG of the reset noise (all the state that carries from one episode into the
    /// next: every reset rebuilds the simulation), for checkpoints.
    fn reset_rng(&self) -> &ChaCha8Rng;
    /// Puts the reset-noise RNG back (resume from a checkpoint).
    fn set_reset_rng(&mut self, rng: ChaCha8Rng);
    /// What a renderer draws of the current state.
    fn view(&self) -> View<'_>;
}

/// Checks the length and finiteness of an action.
pub(crate) fn check_action(spec: &EnvSpec, action: &[f64]) -> Result<(), EnvError> {
    if action.len() != spec.action_dim() || action.iter().any(|a| !a.is_finite()) {
        let found = if action.len() != spec.action_dim() {
            format!("{} values", action.len())
        } else {
            format!("{action:?}")
        };
        return Err(EnvError::BadAction {
            id: spec.id,
            expected: spec.action_dim(),
            found,
        });
    }
    Ok(())
}
