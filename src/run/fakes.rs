//! A fake env and a fake agent for the job state machine's tests: tiny, deterministic,
//! and drawing from every stream a job has (the agent's initialisation, the training
//! loop, both envs' reset noise, the test loop), so a resume that puts any stream, the
//! replay buffer or the agent's state back wrong shows in the rows.

use crate::agent::replay::{ActionStorage, ReplayBuffer};
use crate::agent::{Agent, AgentError, AgentKind};
use crate::env::{Env, EnvError, EnvSpec, EnvState, StepOutcome, View};
use crate::run::job::{JobError, Maker};
use crate::sweep::config::JobConfig;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;
use std::sync::{Arc, Mutex};

/// Observation length of the fake env.
pub const OBS_DIM: usize = 3;
/// Its time limit: an episode ends after 2 to 5 steps, terminated before the limit,
/// truncated at it.
pub const TIME_LIMIT: usize = 5;

/// A job of `train` training and `test` test episodes, for the fakes (its env and
/// agent config are never built: they give the job its key and hash).
pub fn job(train: usize, test: usize) -> JobConfig {
    let yaml = format!(
        "name: unit
seeds: [0]
train_episodes: {train}
test_episodes: {test}
algorithms:
  abq: {{kind: abq, trunk: [8], value_hidden: 4, branch_hidden: 4, learning_starts: 50, batch_size: 4, buffer_size: 500}}
envs:
  - id: Pendulum-v1
"
    );
    let sweep = crate::sweep::config::Sweep::parse(&yaml, "unit.yaml");
    sweep
        .ok()
        .and_then(|s| s.jobs.into_iter().next())
        .expect("the fakes' sweep parses into one job")
}

/// What the fakes were asked to do, summed over every env and agent a [`Fakes`] made.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Calls {
    /// Envs made.
    pub envs: usize,
    /// Agents made.
    pub agents: usize,
    /// Exploring `act` calls.
    pub act_explore: usize,
    /// Greedy `act` calls.
    pub act_greedy: usize,
    /// `observe` calls.
    pub observe: usize,
    /// `observe` calls of a terminal transition (`terminated`).
    pub observe_terminated: usize,
    /// `update` calls.
    pub update: usize,
    /// `end_episode` calls.
    pub end_episode: usize,
    /// `end_episode` called with another index than the agent's episode count.
    pub end_episode_out_of_order: usize,
    /// `save_state` calls (checkpoints).
    pub save_state: usize,
    /// `save_state` calls refused because an episode was under way.
    pub save_state_refused: usize,
    /// `load_state` calls (resumes).
    pub load_state: usize,
}

/// Makes fake envs and agents, counting what they are asked in one shared [`Calls`].
#[derive(Debug, Default, Clone)]
pub struct Fakes {
    /// The calls so far.
    pub calls: Arc<Mutex<Calls>>,
}

impl Fakes {
    /// The calls so far.
    pub fn calls(&self) -> Calls {
        self.calls.lock().map(|c| c.clone()).unwrap_or_default()
    }

    /// Forgets the calls so far (the next run's are then its own).
    pub fn reset_calls(&self) {
        if let Ok(mut c) = self.calls.lock() {
            *c = Calls::default();
        }
    }
}

fn count(calls: &Mutex<Calls>, f: impl FnOnce(&mut Calls)) {
    if let Ok(mut c) = calls.lock() {
        f(&mut c);
    }
}

impl Maker for Fakes {
    fn env(&self, _cfg: &JobConfig) -> Result<Box<dyn Env>, JobError> {
        count(&self.calls, |c| c.envs += 1);
        Ok(Box::new(FakeEnv::new()))
    }

    fn agent(
        &self,
        _cfg: &JobConfig,
        spec: &EnvSpec,
        init: &mut ChaCha8Rng,
    ) -> Result<Box<dyn Agent>, JobError> {
        count(&self.calls, |c| c.agents += 1);
        Ok(Box::new(FakeAgent::new(spec, init, self.calls.clone())))
    }
}

/// A point that drifts towards the action, for 2 to 5 steps (drawn at reset from the
/// reset RNG, as is its start).
pub struct FakeEnv {
    spec: EnvSpec,
    rng: ChaCha8Rng,
    obs: Vec<f64>,
    steps: usize,
    length: usize,
    started: bool,
}

impl FakeEnv {
    /// A fresh env (a reset RNG of seed 0 until one is given, as the registry's envs).
    pub fn new() -> FakeEnv {
        FakeEnv {
            spec: EnvSpec {
                id: "Fake-v0",
                obs_dim: OBS_DIM,
                action_low: vec![-1.0, -1.0],
                action_high: vec![1.0, 1.0],
                dt: 0.05,
                time_limit: TIME_LIMIT,
            },
            rng: ChaCha8Rng::seed_from_u64(0),
            obs: vec![0.0; OBS_DIM],
            steps: 0,
            length: 0,
            started: false,
        }
    }
}

impl Default for FakeEnv {
    fn default() -> Self {
        FakeEnv::new()
    }
}

impl Env for FakeEnv {
    fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f64], EnvError> {
        if let Some(s) = seed {
            self.rng = ChaCha8Rng::seed_from_u64(s);
        }
        for x in self.obs.iter_mut() {
            *x = self.rng.gen_range(-1.0..1.0);
        }
        self.length = self.rng.gen_range(2..=TIME_LIMIT);
        self.steps = 0;
        self.started = true;
        Ok(&self.obs)
    }

    fn step(&mut self, action: &[f64]) -> Result<StepOutcome, EnvError> {
        if !self.started {
            return Err(EnvError::NotReset { id: self.spec.id });
        }
        crate::env::check_action(&self.spec, action)?;
        self.steps += 1;
        for (i, x) in self.obs.iter_mut().enumerate() {
            *x = 0.8 * *x + 0.2 * action[i % action.len()];
        }
        let reward = -self.obs.iter().map(|x| x * x).sum::<f64>() + 0.1 * action[0];
        let end = self.steps >= self.length;
        Ok(StepOutcome {
            reward,
            terminated: end && self.steps < TIME_LIMIT,
            truncated: self.steps >= TIME_LIMIT,
        })
    }

    fn obs(&self) -> &[f64] {
        &self.obs
    }

    fn info(&self) -> &[(&'static str, f64)] {
        &[]
    }

    fn elapsed_steps(&self) -> usize {
        self.steps
    }

    fn reset_to(&mut self, _state: &EnvState) -> Result<&[f64], EnvError> {
        Err(EnvError::BadState {
            id: self.spec.id,
            message: "the fake env has no state to reset to".into(),
        })
    }

    fn state(&self) -> EnvState {
        EnvState::Pendulum {
            theta: self.obs[0],
            theta_dot: self.obs[1],
        }
    }

    fn reset_rng(&self) -> &ChaCha8Rng {
        &self.rng
    }

    fn set_reset_rng(&mut self, rng: ChaCha8Rng) {
        self.rng = rng;
    }

    fn view(&self) -> View<'_> {
        View::Empty
    }
}

/// An agent of one weight: it acts from the weight plus noise from the loop's stream (a
/// little even when greedy, so the test loop's stream counts), stores every transition
/// in a small ring buffer that wraps, and nudges the weight after each step by what a
/// draw from the buffer gives; its state is the weight and its counters.
pub struct FakeAgent {
    w: f64,
    episodes: usize,
    steps: u64,
    updates: u64,
    /// Transitions stored since the last `end_episode`: a checkpoint now is refused.
    mid_episode: bool,
    last_q: Option<f32>,
    replay: ReplayBuffer,
    scratch: Vec<f32>,
    calls: Arc<Mutex<Calls>>,
}

/// Bytes of a saved fake state: a tag, the weight, three counters and the last mean Q.
const STATE_BYTES: usize = 4 + 8 * 5;

impl FakeAgent {
    /// An agent for `spec` whose weight is drawn from `init`.
    pub fn new(spec: &EnvSpec, init: &mut ChaCha8Rng, calls: Arc<Mutex<Calls>>) -> FakeAgent {
        FakeAgent {
            w: init.gen_range(-0.5..0.5),
            episodes: 0,
            steps: 0,
            updates: 0,
            mid_episode: false,
            last_q: None,
            replay: ReplayBuffer::new(
                16,
                spec.obs_dim,
                spec.action_dim(),
                ActionStorage::Continuous,
            ),
            scratch: vec![0.0; spec.action_dim()],
            calls,
        }
    }

    /// The weight and counters as bytes (the checkpoint state and the weights file).
    fn state_bytes(&self) -> Vec<u8> {
        let mut b = b"FAKE".to_vec();
        b.extend_from_slice(&self.w.to_le_bytes());
        for n in [self.episodes as u64, self.steps, self.updates] {
            b.extend_from_slice(&n.to_le_bytes());
        }
        b.extend_from_slice(&self.last_q.map_or(f64::NAN, f64::from).to_le_bytes());
        b
    }

    fn learn(&mut self, rng: &mut ChaCha8Rng) -> f32 {
        let mut idx = [0usize; 2];
        self.replay.sample_indices(rng, &mut idx);
        let pull = (idx[0] as f64 - idx[1] as f64) / 16.0;
        self.w += 0.05 * (pull - self.w) + 0.01 * rng.gen_range(-1.0..1.0);
        self.updates += 1;
        self.last_q = Some(self.w as f32);
        (self.w * self.w) as f32
    }
}

impl Agent for FakeAgent {
    fn kind(&self) -> AgentKind {
        AgentKind::Abq
    }

    fn act(&mut self, obs: &[f32], explore: bool, rng: &mut ChaCha8Rng, action: &mut [f64]) {
        count(&self.calls, |c| match explore {
            true => c.act_explore += 1,
            false => c.act_greedy += 1,
        });
        let noise = if explore { 0.5 } else { 1e-3 };
        for (d, a) in action.iter_mut().enumerate() {
            let x = (self.w * f64::from(obs[d % obs.len()])).tanh();
            *a = (x + rng.gen_range(-noise..noise)).clamp(-1.0, 1.0);
        }
    }

    fn observe(
        &mut self,
        obs: &[f32],
        action: &[f64],
        reward: f64,
        next_obs: &[f32],
        terminated: bool,
    ) {
        count(&self.calls, |c| {
            c.observe += 1;
            c.observe_terminated += usize::from(terminated);
        });
        for (s, a) in self.scratch.iter_mut().zip(action) {
            *s = *a as f32;
        }
        self.replay
            .push_continuous(obs, &self.scratch, reward, next_obs, terminated);
        self.steps += 1;
        self.mid_episode = true;
    }

    fn update(&mut self, rng: &mut ChaCha8Rng) -> Result<Option<f32>, AgentError> {
        count(&self.calls, |c| c.update += 1);
        // Learning starts once the buffer holds a few transitions.
        Ok((self.replay.len() >= 4).then(|| self.learn(rng)))
    }

    fn train_step(&mut self, rng: &mut ChaCha8Rng) -> Result<f32, AgentError> {
        Ok(self.learn(rng))
    }

    fn num_params(&self) -> usize {
        1
    }

    fn end_episode(&mut self, episode: usize) {
        count(&self.calls, |c| {
            c.end_episode += 1;
            if episode != self.episodes {
                c.end_episode_out_of_order += 1;
            }
        });
        self.episodes += 1;
        self.mid_episode = false;
    }

    fn exploration(&self) -> f64 {
        1.0 / (1.0 + self.episodes as f64)
    }

    fn episodes_trained(&self) -> usize {
        self.episodes
    }

    fn mean_q(&self) -> Option<f32> {
        self.last_q
    }

    fn save(&self, path: &Path) -> Result<(), AgentError> {
        crate::fsafe::write_atomic(path, &self.state_bytes())
            .map_err(|e| AgentError::State(e.to_string()))
    }

    fn load(&mut self, path: &Path) -> Result<(), AgentError> {
        let bytes = crate::fsafe::read(path).map_err(|e| AgentError::State(e.to_string()))?;
        self.load_state(path, &bytes)
    }

    fn save_state(&self) -> Result<Vec<u8>, AgentError> {
        count(&self.calls, |c| c.save_state += 1);
        if self.mid_episode {
            count(&self.calls, |c| c.save_state_refused += 1);
            return Err(AgentError::State(
                "asked for in the middle of an episode".into(),
            ));
        }
        Ok(self.state_bytes())
    }

    fn load_state(&mut self, path: &Path, bytes: &[u8]) -> Result<(), AgentError> {
        count(&self.calls, |c| c.load_state += 1);
        if bytes.len() != STATE_BYTES || !bytes.starts_with(b"FAKE") {
            return Err(AgentError::State(format!(
                "{}: not a fake agent's state",
                path.display()
            )));
        }
        let word = |i: usize| {
            let mut w = [0u8; 8];
            w.copy_from_slice(&bytes[4 + 8 * i..12 + 8 * i]);
            w
        };
        self.w = f64::from_le_bytes(word(0));
        self.episodes = u64::from_le_bytes(word(1)) as usize;
        self.steps = u64::from_le_bytes(word(2));
        self.updates = u64::from_le_bytes(word(3));
        let q = f64::from_le_bytes(word(4));
        self.last_q = (!q.is_nan()).then_some(q as f32);
        self.mid_episode = false;
        Ok(())
    }

    fn replay(&self) -> &ReplayBuffer {
        &self.replay
    }

    fn replay_mut(&mut self) -> &mut ReplayBuffer {
        &mut self.replay
    }
}

/// A job folder's train.csv without its wall-clock column (the one column that differs
/// run to run), to compare two runs of one job.
pub fn train_csv_without_wall(dir: &Path) -> String {
    let train = std::fs::read_to_string(dir.join("train.csv")).expect("train.csv");
    let wall = train
        .lines()
        .next()
        .and_then(|h| h.split(',').position(|c| c == "wall_seconds"))
        .expect("train.csv has a wall_seconds column");
    train
        .lines()
        .map(|l| {
            let kept: Vec<&str> = l
                .split(',')
                .enumerate()
                .filter(|&(i, _)| i != wall)
                .map(|(_, c)| c)
                .collect();
            kept.join(",") + "\n"
        })
        .collect()
}
