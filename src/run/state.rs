//! One job's state between episodes, owned in one place: the job's state machine
//! ([`crate::run::job`]) advances it, a checkpoint ([`crate::run::checkpoint`]) writes it
//! and reads it back. The env and the agent live beside it: the agent's training state is
//! the agent's own, and an env holds its reset RNG only for the episode it runs (lent from
//! here, taken back at the episode's end).

use crate::results::{TestRow, TrainRow};
use crate::rng::JobStreams;
use crate::sweep::config::{JobConfig, TrainBudget};
use rand_chacha::ChaCha8Rng;

/// A job at an episode boundary of its training or of its test phase.
#[derive(Debug, Clone, PartialEq)]
pub struct JobState {
    /// The train.csv rows so far: their count is the training episodes done.
    pub rows: Vec<TrainRow>,
    /// Training env steps done.
    pub env_steps: u64,
    /// Wall seconds the job has run, earlier runs included, as of its last episode (or
    /// checkpoint).
    pub wall_seconds: f64,
    /// The training loop's RNG (exploration, minibatch sampling, target-policy noise).
    pub rng: ChaCha8Rng,
    /// The training env's reset-noise RNG.
    pub env_rng: ChaCha8Rng,
    /// Training, or the test phase once training is done.
    pub phase: Phase,
    /// Runs in a row that stopped the job without it finishing an episode.
    pub stalled_runs: u32,
    /// Other builds that ran earlier parts of the job (`run --resume-any-build`), oldest
    /// first.
    pub other_builds: Vec<String>,
}

/// Where the job is: training, or testing its trained agent.
#[derive(Debug, Clone, PartialEq)]
pub enum Phase {
    /// Training episodes are left.
    Train,
    /// Training is done; greedy test episodes run. (Boxed: its two streams are most of
    /// a state's bytes, which training does not need.)
    Test(Box<Tests>),
}

/// The test phase: its rows so far and its own streams.
#[derive(Debug, Clone, PartialEq)]
pub struct Tests {
    /// The test.csv rows so far: their count is the test episodes done.
    pub rows: Vec<TestRow>,
    /// The greedy test loop's RNG.
    pub rng: ChaCha8Rng,
    /// The test env's reset-noise RNG.
    pub env_rng: ChaCha8Rng,
}

impl JobState {
    /// A job about to start training: its streams from the job's seed, the training
    /// loop's given the agent-initialisation stream once the agent is built.
    pub fn fresh(streams: &JobStreams, after_init: ChaCha8Rng) -> JobState {
        JobState {
            // Grown as episodes end: a capacity from the count is an allocation that a
            // large count turns into an abort (the sweep checks the count, not this).
            rows: Vec::new(),
            env_steps: 0,
            wall_seconds: 0.0,
            rng: streams.train_loop(after_init),
            env_rng: streams.train_env(),
            phase: Phase::Train,
            stalled_runs: 0,
            other_builds: Vec::new(),
        }
    }

    /// Training is done: the test phase starts, with its streams from the job's seed.
    pub fn begin_tests(&mut self, streams: &JobStreams) {
        self.phase = Phase::Test(Box::new(Tests {
            rows: Vec::new(), // grown as episodes end, as the training rows
            rng: streams.test_loop(),
            env_rng: streams.test_env(),
        }));
    }

    /// Training episodes done (the index of the next one).
    pub fn episode(&self) -> usize {
        self.rows.len()
    }

    /// The test rows so far (none in training).
    pub fn test_rows(&self) -> &[TestRow] {
        match &self.phase {
            Phase::Train => &[],
            Phase::Test(t) => &t.rows,
        }
    }

    /// Training plus test episodes done: a checkpoint's position, what a run must advance
    /// to make progress.
    pub fn episodes_done(&self) -> usize {
        self.rows.len() + self.test_rows().len()
    }

    /// Every episode of the current phase is done (training: the test phase comes next;
    /// testing: the job is).
    pub fn phase_done(&self, cfg: &JobConfig) -> bool {
        match &self.phase {
            Phase::Train => cfg.budget().reached(self.rows.len(), self.env_steps),
            Phase::Test(t) => t.rows.len() >= cfg.test_episodes,
        }
    }

    /// Where the job stands, as people read it: "episode 25 of 200" in training, "test
    /// episode 3 of 100" in the test phase.
    pub fn position(&self, cfg: &JobConfig) -> String {
        position(cfg, self.episode(), self.test_episode())
    }

    /// Test episodes done, or None in training.
    fn test_episode(&self) -> Option<usize> {
        match &self.phase {
            Phase::Train => None,
            Phase::Test(t) => Some(t.rows.len()),
        }
    }
}

/// "episode 25 of 200" (training episodes done), or "test episode 3 of 100" when
/// `test_episode` (test episodes done) is given.
pub fn position(cfg: &JobConfig, episode: usize, test_episode: Option<usize>) -> String {
    match test_episode {
        None => match cfg.budget() {
            TrainBudget::Episodes(n) => format!("episode {episode} of {n}"),
            TrainBudget::Steps(n) => format!("episode {episode} ({n} env steps in all)"),
        },
        Some(k) => format!("test episode {k} of {}", cfg.test_episodes),
    }
}
