//! The ABQ and BDQ agents: one type over [`BranchingNet`], differing only in its
//! [`Aggregation`] (paper Algorithm 1).

pub mod config;
pub mod net;

use crate::agent::config::{BranchExploration, BranchingConfig, TargetUnit};
use crate::agent::replay::{ActionStorage, ReplayBuffer};
use crate::agent::state::{check_kind, collect_nets, load_nets, Counters, OnlineTarget, StateMeta};
use crate::agent::{Agent, AgentError, AgentKind};
use crate::nn::{hard_update, io, Adam, AdamConfig, Network};
use crate::space::Discretiser;
use net::{
    td_loss, Aggregation, BranchBatch, BranchingNet, BranchingShape, TdLossParams, TdScratch,
};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use std::path::Path;

/// How the weights file lays out the tensors.
const LAYOUT: &str = "w is in x out; body = trunk + fused [value|branch] hidden; then value, heads";

/// A branching dueling Q agent (ABQ or BDQ).
pub struct BranchingAgent {
    cfg: BranchingConfig,
    /// The online network and its target copy.
    q: OnlineTarget<BranchingNet<f32>>,
    adam: Adam<f32>,
    scratch: TdScratch<f32>,
    /// Mean Q of the last update (not checkpointed: the logs read it only right after an
    /// update).
    last_q: Option<f32>,
    batch: BranchBatch<f32>,
    idx: Vec<usize>,
    buffer: ReplayBuffer,
    disc: Discretiser,
    low: Vec<f64>,
    high: Vec<f64>,
    last_bins: Vec<u8>,
    epsilon: f64,
    progress: Counters,
    params: TdLossParams,
}

impl BranchingAgent {
    /// A fresh agent; `aggregation` decides ABQ vs BDQ.
    pub fn new(
        cfg: &BranchingConfig,
        aggregation: Aggregation,
        obs_dim: usize,
        low: &[f64],
        high: &[f64],
        rng: &mut ChaCha8Rng,
    ) -> BranchingAgent {
        let n = low.len();
        let shape = BranchingShape {
            obs_dim,
            trunk: cfg.trunk.clone(),
            value_hidden: cfg.value_hidden,
            branch_hidden: cfg.branch_hidden,
            branches: n,
            bins: cfg.bins,
        };
        let b = cfg.batch_size;
        // s and s' share one forward through the online net, hence 2b rows.
        let online = BranchingNet::new(&shape, aggregation, 2 * b, rng);
        let mut target = online.clone();
        hard_update(&mut target, &online); // Algorithm 1 line 3: theta- <- theta
        let adam = Adam::new(
            AdamConfig {
                eps: cfg.adam_eps,
                clip_norm: cfg.grad_clip_norm,
                ..AdamConfig::with_lr(cfg.lr)
            },
            &online,
        );
        let epsilon = match cfg.exploration {
            BranchExploration::EpsilonGreedy { start, .. } => start,
            BranchExploration::Gaussian { .. } => 0.0,
        };
        BranchingAgent {
            params: TdLossParams {
                gamma: cfg.gamma,
                target_mode: cfg.target_mode,
                loss: cfg.loss,
                trunk_scale: if cfg.scale_trunk_grad {
                    1.0 / (n as f64 + 1.0)
                } else {
                    1.0
                },
            },
            cfg: cfg.clone(),
            q: OnlineTarget { online, target },
            adam,
            scratch: TdScratch::new(b, n),
            last_q: None,
            batch: BranchBatch::zeros(b, obs_dim, n),
            idx: vec![0; b],
            buffer: ReplayBuffer::new(cfg.buffer_size, obs_dim, n, ActionStorage::Bins),
            disc: Discretiser::new(low, high, cfg.bins),
            low: low.to_vec(),
            high: high.to_vec(),
            last_bins: vec![0; n],
            epsilon,
            progress: Counters::default(),
        }
    }

    /// The online network.
    pub fn online(&self) -> &BranchingNet<f32> {
        &self.q.online
    }

    /// Lines 13-16 of Algorithm 1: V, A <- Q(s); B <- baseline(A); Q <- tune(A, B, V);
    /// a <- argmax Q per branch (into `last_bins`).
    fn greedy(&mut self, obs: &[f32]) {
        for (dst, &x) in self.q.online.input_mut(1).iter_mut().zip(obs) {
            *dst = x;
        }
        self.q.online.forward(1);
        self.q.online.greedy_row(0, &mut self.last_bins);
    }
}

impl Agent for BranchingAgent {
    fn kind(&self) -> AgentKind {
        self.q.online.aggregation.kind()
    }

    fn num_params(&self) -> usize {
        self.q.online.num_params()
    }

    fn act(&mut self, obs: &[f32], explore: bool, rng: &mut ChaCha8Rng, action: &mut [f64]) {
        if !explore {
            self.greedy(obs);
            self.disc.to_action(&self.last_bins, action);
            return;
        }
        match self.cfg.exploration {
            // Line 10: with probability epsilon a random action.
            BranchExploration::EpsilonGreedy { .. } => {
                if rng.gen::<f64>() < self.epsilon {
                    for b in self.last_bins.iter_mut() {
                        *b = rng.gen_range(0..self.cfg.bins) as u8;
                    }
                } else {
                    self.greedy(obs);
                }
                self.disc.to_action(&self.last_bins, action);
            }
            BranchExploration::Gaussian { sigma } => {
                self.greedy(obs);
                for (d, a) in action.iter_mut().enumerate() {
                    let half = 0.5 * (self.high[d] - self.low[d]);
                    let z: f64 = StandardNormal.sample(rng);
                    *a = (self.disc.value(d, self.last_bins[d] as usize) + sigma * half * z)
                        .clamp(self.low[d], self.high[d]);
                    self.last_bins[d] = self.disc.nearest(d, *a) as u8;
                }
            }
        }
    }

    fn observe(
        &mut self,
        obs: &[f32],
        _action: &[f64],
        reward: f64,
        next_obs: &[f32],
        terminated: bool,
    ) {
        // Line 20: store (s, a, r, s'); a as the bins chosen by the last explored act.
        self.buffer
            .push_bins(obs, &self.last_bins, reward, next_obs, terminated);
        self.progress.env_steps += 1;
        if let BranchExploration::EpsilonGreedy {
            start,
            end,
            decay_steps: Some(n),
            ..
        } = self.cfg.exploration
        {
            self.epsilon = linear_decay(start, end, self.progress.env_steps, n);
        }
    }

    fn update(&mut self, rng: &mut ChaCha8Rng) -> Result<Option<f32>, AgentError> {
        let mut loss = None;
        let steps = self.progress.env_steps;
        if self.buffer.len() >= self.cfg.learning_starts.max(1)
            && steps.is_multiple_of(self.cfg.train_every)
        {
            loss = Some(self.train_step(rng)?);
        }
        if self.cfg.target_update.unit == TargetUnit::Steps
            && steps.is_multiple_of(self.cfg.target_update.every)
        {
            hard_update(&mut self.q.target, &self.q.online);
        }
        Ok(loss)
    }

    /// One gradient step on a uniformly sampled minibatch (Algorithm 1 lines 22-24).
    fn train_step(&mut self, rng: &mut ChaCha8Rng) -> Result<f32, AgentError> {
        // Subnormals flushed for the whole update (see nn::denormal: up to 5x on late training).
        let _ftz = crate::nn::denormal::FlushDenormals::new();
        let bb = &mut self.batch;
        self.buffer
            .sample(rng, &mut self.idx, &mut bb.tr, Some(&mut bb.bins), None);
        // Line 23: loss of Eq. 7 (Double Q) and its gradient.
        let loss = td_loss(
            &mut self.q.online,
            &mut self.q.target,
            &self.batch,
            &mut self.scratch,
            &self.params,
        );
        self.progress.check_finite("TD loss", loss)?;
        // Line 24: Adam step (per-parameter clipping inside).
        self.progress
            .adam_step(&mut self.adam, &mut self.q.online, "gradient")?;
        self.progress.updates += 1;
        self.last_q = Some(self.scratch.q_mean);
        Ok(loss)
    }

    fn end_episode(&mut self, episode: usize) {
        self.progress.episodes = episode + 1;
        let episodes = self.progress.episodes;
        // Line 28: every T episodes Q- <- Q.
        let tu = self.cfg.target_update;
        if tu.unit == TargetUnit::Episodes && episodes.is_multiple_of(tu.every) {
            hard_update(&mut self.q.target, &self.q.online);
        }
        if let BranchExploration::EpsilonGreedy {
            start,
            end,
            decay_episodes: Some(n),
            ..
        } = self.cfg.exploration
        {
            self.epsilon = linear_decay(start, end, episodes, n);
        }
    }

    fn exploration(&self) -> f64 {
        match self.cfg.exploration {
            BranchExploration::EpsilonGreedy { .. } => self.epsilon,
            BranchExploration::Gaussian { sigma } => sigma,
        }
    }

    fn mean_q(&self) -> Option<f32> {
        self.last_q
    }

    fn episodes_trained(&self) -> usize {
        self.progress.episodes
    }

    fn save(&self, path: &Path) -> Result<(), AgentError> {
        self.q.save(path, self.kind(), self.cfg.bins, LAYOUT)
    }

    fn load(&mut self, path: &Path) -> Result<(), AgentError> {
        let (kind, counters) = (self.kind(), self.progress);
        self.q.load(path, kind, &counters)
    }

    fn save_state(&self) -> Result<Vec<u8>, AgentError> {
        let mut t = Vec::new();
        collect_nets(&self.q.named(), &mut t);
        self.adam.collect("adam", &mut t);
        let mut m = StateMeta::new(self.kind());
        self.progress.put(&mut m);
        m.put_f64("epsilon", self.epsilon);
        m.put_u64("adam_t", self.adam.steps() as u64);
        Ok(io::to_bytes::<f32>(Path::new("agent state"), &t, m.0)?)
    }

    fn load_state(&mut self, path: &Path, bytes: &[u8]) -> Result<(), AgentError> {
        let meta = check_kind(path, bytes, self.kind())?;
        let st = io::parse(path, bytes)?;
        load_nets(path, &st, self.q.named_mut())?;
        let t = meta.steps("adam_t")?;
        self.adam.load(path, &st, "adam", t)?;
        self.progress = Counters::read(&meta)?;
        self.epsilon = meta.f64("epsilon")?;
        Ok(())
    }

    fn replay(&self) -> &ReplayBuffer {
        &self.buffer
    }

    fn replay_mut(&mut self) -> &mut ReplayBuffer {
        &mut self.buffer
    }
}

/// Epsilon after `done` of the decay's `over` episodes or steps: linear from `start` to
/// `end`, then `end` (at once when `over` is 0).
fn linear_decay(start: f64, end: f64, done: usize, over: usize) -> f64 {
    let frac = if over == 0 {
        1.0
    } else {
        (done as f64 / over as f64).min(1.0)
    };
    start + (end - start) * frac
}
