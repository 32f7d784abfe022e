//! Gymnasium's `TimeLimit` wrapper, once for every env: it counts the steps since reset,
//! sets `truncated` at the registry's time limit, and holds the env's `np_random` (what
//! `gym.Env.reset(seed=...)` reseeds), so each env only simulates.

use super::{Env, EnvError, EnvSpec, EnvState, StepOutcome, View};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// An env without its TimeLimit (Gymnasium's `env.unwrapped`).
pub trait Unwrapped {
    /// Spaces, dt and time limit.
    fn spec(&self) -> &EnvSpec;
    /// Starts an episode, drawing its random start from `rng`.
    fn reset(&mut self, rng: &mut ChaCha8Rng) -> Result<(), EnvError>;
    /// Applies one action; returns the reward and whether the MDP terminated.
    fn step(&mut self, action: &[f64]) -> Result<(f64, bool), EnvError>;
    /// The current observation.
    fn obs(&self) -> &[f64];
    /// Gymnasium's float info terms of the last step (empty after reset).
    fn info(&self) -> &[(&'static str, f64)] {
        &[]
    }
    /// Starts an episode from an explicit state (replay).
    fn reset_to(&mut self, state: &EnvState) -> Result<(), EnvError>;
    /// The current simulator state.
    fn state(&self) -> EnvState;
    /// What a renderer draws of the current state.
    fn view(&self) -> View<'_>;
}

/// `TimeLimit(env, max_episode_steps = spec.time_limit)`, with the env's reset RNG.
pub struct TimeLimit<E> {
    env: E,
    /// The env's spec with this wrapper's time limit.
    spec: EnvSpec,
    elapsed: usize,
    rng: ChaCha8Rng,
}

impl<E: Unwrapped> TimeLimit<E> {
    /// Wraps `env`; its reset RNG starts from seed 0 until `reset(Some(seed))`.
    pub fn new(env: E) -> TimeLimit<E> {
        TimeLimit {
            spec: env.spec().clone(),
            env,
            elapsed: 0,
            rng: ChaCha8Rng::seed_from_u64(0),
        }
    }

    /// Wraps `env` with `max_episode_steps` instead of the registry's limit
    /// (`gym.make(id, max_episode_steps=n)`).
    pub fn with_max_episode_steps(env: E, max_episode_steps: usize) -> TimeLimit<E> {
        let mut wrapped = TimeLimit::new(env);
        wrapped.spec.time_limit = max_episode_steps;
        wrapped
    }

    /// The env inside (for what only that env can tell, e.g. BipedalWalker's bodies).
    pub fn unwrapped(&self) -> &E {
        &self.env
    }
}

/// The step count belongs to the wrapper, so it completes the env's `NonFinite` errors.
fn at_step(e: EnvError, step: usize) -> EnvError {
    match e {
        EnvError::NonFinite { id, what, .. } => EnvError::NonFinite { id, what, step },
        e => e,
    }
}

impl<E: Unwrapped> Env for TimeLimit<E> {
    fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f64], EnvError> {
        if let Some(s) = seed {
            self.rng = ChaCha8Rng::seed_from_u64(s);
        }
        self.env.reset(&mut self.rng).map_err(|e| at_step(e, 0))?;
        self.elapsed = 0;
        Ok(self.env.obs())
    }

    fn step(&mut self, action: &[f64]) -> Result<StepOutcome, EnvError> {
        let (reward, terminated) = self
            .env
            .step(action)
            .map_err(|e| at_step(e, self.elapsed))?;
        self.elapsed += 1;
        Ok(StepOutcome {
            reward,
            terminated,
            truncated: self.elapsed >= self.spec.time_limit,
        })
    }

    fn obs(&self) -> &[f64] {
        self.env.obs()
    }

    fn info(&self) -> &[(&'static str, f64)] {
        self.env.info()
    }

    fn elapsed_steps(&self) -> usize {
        self.elapsed
    }

    fn reset_to(&mut self, state: &EnvState) -> Result<&[f64], EnvError> {
        self.env.reset_to(state).map_err(|e| at_step(e, 0))?;
        self.elapsed = 0;
        Ok(self.env.obs())
    }

    fn state(&self) -> EnvState {
        self.env.state()
    }

    fn view(&self) -> View<'_> {
        self.env.view()
    }

    fn reset_rng(&self) -> &ChaCha8Rng {
        &self.rng
    }

    fn set_reset_rng(&mut self, rng: ChaCha8Rng) {
        self.rng = rng;
    }
}
