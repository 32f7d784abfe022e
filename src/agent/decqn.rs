//! DecQN (Seyde et al., "Solving Continuous Control via Q-learning", ICLR 2023): one
//! critic whose output layer holds a utility per (action dimension, bin), the joint value
//! being their mean over dimensions, `Q(s, a) = 1/M sum_d Q_d(s, a_d)`, learned by
//! Double-Q n-step Q-learning from prioritised replay. Where the paper is silent this
//! follows its authors' code (tseyde/decqn: `config_default.py`, `agents/dqn/agent.py`,
//! `agents/dqn/learning.py`, `misc/utils.py`); `experiments/decqn.yaml` cites each value.
//!
//! The update (`learning.py`, `utils.double_qlearning` with `decouple`):
//! `a*_d = argmax_b Q_d(s', b)` (online net), `y = R + gamma^k mean_d Q-_d(s', a*_d)`
//! (target net; no bootstrap after termination), `td = y - mean_d Q_d(s, a_d)`,
//! `L = 1/B sum_i w_i huber(td_i)`, gradients clipped by their global norm, Adam, a hard
//! target copy every `target_update_every` updates (right after the first one too), and
//! `|td_i|` as the sampled transitions' new priorities.

use super::config::{
    at_least, at_most_256_bins, non_negative, positive, unit_interval, widths, InvalidValue,
};
use super::priority::SumTree;
use super::replay::{ActionStorage, ReplayBuffer, Transitions};
use super::state::{check_kind, collect_nets, load_nets, Counters, OnlineTarget, StateMeta};
use super::{Agent, AgentError, AgentKind};
use crate::nn::loss::LossKind;
use crate::nn::{hard_update, io, Activation, Adam, AdamConfig, Mlp, Network, Scalar};
use crate::space::Discretiser;
use ndarray::{s, Array1};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// How the weights file lays out the tensors.
const LAYOUT: &str =
    "w is in x out; MLP whose output is dims x bins utilities, row-major by dimension";

/// DecQN's hyperparameters; the defaults are the authors' (`config_default.py`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DecqnConfig {
    /// Bins per action dimension (2: bang-bang, the reference's default). At most 256.
    pub bins: usize,
    /// Hidden widths of the critic (512, 512), ReLU.
    pub hidden: Vec<usize>,
    /// Adam learning rate (1e-4).
    pub lr: f64,
    /// Adam epsilon (1e-8, Sonnet's Adam).
    pub adam_eps: f64,
    /// Discount (0.99).
    pub gamma: f64,
    /// Steps of the bootstrapped return (3); a shorter tail at the end of an episode
    /// bootstraps with gamma to its own length.
    pub n_step: usize,
    /// Minibatch size (256).
    pub batch_size: usize,
    /// Replay capacity in transitions (1e6).
    pub buffer_size: usize,
    /// Env steps before the first update (1000).
    pub learning_starts: usize,
    /// One update every this many env steps (8: 256-sample batches at 32 samples per
    /// inserted transition).
    pub train_every: usize,
    /// Regression loss of the TD error (Huber, threshold 1).
    pub loss: LossKind,
    /// Clip the gradients by their global norm (40); null: no clipping.
    pub grad_clip_norm: Option<f64>,
    /// Per dimension, the probability of a uniformly random bin (0.1, constant).
    pub epsilon: f64,
    /// Hard target copy every this many updates (100).
    pub target_update_every: usize,
    /// Sampling probability proportional to priority^this (0.6; 0: uniform replay).
    pub priority_exponent: f64,
    /// Importance weights (1/P(i))^this, over their batch maximum (0.2).
    pub importance_exponent: f64,
}

impl Default for DecqnConfig {
    fn default() -> Self {
        DecqnConfig {
            bins: 2,
            hidden: vec![512, 512],
            lr: 1e-4,
            adam_eps: 1e-8,
            gamma: 0.99,
            n_step: 3,
            batch_size: 256,
            buffer_size: 1_000_000,
            learning_starts: 1000,
            train_every: 8,
            loss: LossKind::Huber,
            grad_clip_norm: Some(40.0),
            epsilon: 0.1,
            target_update_every: 100,
            priority_exponent: 0.6,
            importance_exponent: 0.2,
        }
    }
}

impl DecqnConfig {
    /// Rejects impossible values, naming the key.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        at_least("bins", self.bins, 2)?;
        at_most_256_bins(self.bins)?;
        widths("hidden", &self.hidden)?;
        positive("lr", self.lr)?;
        positive("adam_eps", self.adam_eps)?;
        unit_interval("gamma", self.gamma)?;
        at_least("n_step", self.n_step, 1)?;
        at_least("batch_size", self.batch_size, 1)?;
        at_least("buffer_size", self.buffer_size, 1)?;
        at_least("train_every", self.train_every, 1)?;
        if let Some(c) = self.grad_clip_norm {
            positive("grad_clip_norm", c)?;
        }
        unit_interval("epsilon", self.epsilon)?;
        at_least("target_update_every", self.target_update_every, 1)?;
        non_negative("priority_exponent", self.priority_exponent)?;
        unit_interval("importance_exponent", self.importance_exponent)
    }

    /// (parameters, summed layer widths) of the critic for `obs_dim` inputs and
    /// `action_dim` dimensions, for the memory estimate.
    pub fn sizes(&self, obs_dim: usize, action_dim: usize) -> (u64, usize) {
        let mut w = vec![obs_dim];
        w.extend(&self.hidden);
        w.push(action_dim.saturating_mul(self.bins));
        let params = w
            .windows(2)
            .map(|p| (p[0] as u64).saturating_mul(p[1] as u64) + p[1] as u64)
            .sum();
        (params, w[1..].iter().sum())
    }

    /// What the agent keeps per replay slot besides the buffer: the priority sum tree and
    /// each transition's bootstrap discount.
    pub fn side_bytes(&self) -> u64 {
        SumTree::bytes(self.buffer_size).saturating_add(4 * self.buffer_size as u64)
    }
}

/// A gathered minibatch: transitions, taken bins, bootstrap discounts, importance weights.
#[derive(Debug, Clone)]
pub struct DecqnBatch<F> {
    /// obs, next obs (s_{t+k}), n-step return R; `terminated` is not read (see `discount`).
    pub tr: Transitions<F>,
    /// Taken bin per dimension, row-major.
    pub bins: Vec<u8>,
    /// gamma^k, or 0 when the episode terminated within the k steps.
    pub discount: Array1<F>,
    /// Importance weights.
    pub weight: Array1<F>,
}

impl<F: Scalar> DecqnBatch<F> {
    /// Zeroed buffers for `batch` rows (weights 1).
    pub fn zeros(batch: usize, obs_dim: usize, dims: usize) -> DecqnBatch<F> {
        DecqnBatch {
            tr: Transitions::zeros(batch, obs_dim),
            bins: vec![0; batch * dims],
            discount: Array1::zeros(batch),
            weight: Array1::ones(batch),
        }
    }
}

/// Buffers of [`decqn_loss`], and what it leaves for the caller.
#[derive(Debug, Clone)]
pub struct DecqnScratch<F> {
    best: Vec<usize>,
    dq: Vec<F>,
    /// `y_i - Q(s_i, a_i)` of the last loss (the new priorities).
    pub td: Vec<F>,
    /// Mean over the minibatch of `Q(s_i, a_i)` of the last loss.
    pub q_mean: F,
}

impl<F: Scalar> DecqnScratch<F> {
    /// Buffers for `batch` rows and `dims` dimensions.
    pub fn new(batch: usize, dims: usize) -> DecqnScratch<F> {
        DecqnScratch {
            best: vec![0; batch * dims],
            dq: vec![F::zero(); batch],
            td: vec![F::zero(); batch],
            q_mean: F::zero(),
        }
    }
}

/// The critic: `obs -> hidden (ReLU) -> dims x bins` utilities, row-major by dimension.
pub fn decqn_net<F: Scalar>(
    obs_dim: usize,
    hidden: &[usize],
    dims: usize,
    bins: usize,
    max_batch: usize,
    rng: &mut ChaCha8Rng,
) -> Mlp<F> {
    let mut sizes = vec![obs_dim];
    sizes.extend(hidden);
    sizes.push(dims * bins);
    Mlp::new(
        &sizes,
        Activation::Relu,
        Activation::Identity,
        max_batch,
        rng,
    )
}

/// The first index of the largest of `xs`.
fn argmax<F: Scalar>(xs: impl Iterator<Item = F>) -> usize {
    let mut best = (0, F::neg_infinity());
    for (j, x) in xs.enumerate() {
        if x > best.1 {
            best = (j, x);
        }
    }
    best.0
}

/// DecQN's TD loss (module docs), with its gradient left in `online`'s layers. `online`
/// needs buffers for 2 x batch rows (s and s' in one forward), `target` for batch rows.
pub fn decqn_loss<F: Scalar>(
    online: &mut Mlp<F>,
    target: &mut Mlp<F>,
    batch: &DecqnBatch<F>,
    scratch: &mut DecqnScratch<F>,
    bins: usize,
    loss: LossKind,
) -> f64 {
    let b = batch.tr.obs.nrows();
    let dims = batch.bins.len() / b;
    {
        let mut x = online.input_mut(2 * b);
        x.slice_mut(s![..b, ..]).assign(&batch.tr.obs);
        x.slice_mut(s![b.., ..]).assign(&batch.tr.next_obs);
    }
    online.forward(2 * b);
    {
        // Double Q: the online net picks each dimension's bin at s'.
        let q = online.output();
        for i in 0..b {
            let row = q.row(b + i);
            for d in 0..dims {
                scratch.best[i * dims + d] =
                    argmax(row.slice(s![d * bins..(d + 1) * bins]).iter().copied());
            }
        }
    }
    target.input_mut(b).assign(&batch.tr.next_obs);
    target.forward(b);
    let inv_dims = F::of(1.0 / dims as f64);
    let scale = F::of(1.0 / b as f64) * inv_dims;
    let (mut total, mut q_sum) = (0.0f64, 0.0f64);
    {
        let (q, qt) = (online.output(), target.output());
        for i in 0..b {
            let (mut q_sa, mut q_next) = (F::zero(), F::zero());
            for d in 0..dims {
                q_sa = q_sa + q[[i, d * bins + batch.bins[i * dims + d] as usize]];
                q_next = q_next + qt[[i, d * bins + scratch.best[i * dims + d]]];
            }
            let (q_sa, q_next) = (q_sa * inv_dims, q_next * inv_dims);
            let y = batch.tr.reward[i] + batch.discount[i] * q_next;
            let (l, g) = loss.value_and_grad(q_sa - y);
            let w = batch.weight[i];
            total += (w * l).f64();
            q_sum += q_sa.f64();
            scratch.td[i] = y - q_sa;
            scratch.dq[i] = w * g * scale;
        }
    }
    let (_, mut dout) = online.output_and_grad_mut(b);
    dout.fill(F::zero());
    for i in 0..b {
        for d in 0..dims {
            dout[[i, d * bins + batch.bins[i * dims + d] as usize]] = scratch.dq[i];
        }
    }
    online.backward(b, true, false);
    scratch.q_mean = F::of(q_sum / b as f64);
    total / b as f64
}

/// The steps of the current episode not yet stored: the last `n_step` observations, bins
/// and rewards (a ring), and the newest next observation.
#[derive(Debug, Clone)]
struct PendingSteps {
    obs: Vec<f32>,
    bins: Vec<u8>,
    rewards: Vec<f64>,
    next_obs: Vec<f32>,
    /// Ring slot of the oldest pending step.
    head: usize,
    len: usize,
}

impl PendingSteps {
    fn new(n: usize, obs_dim: usize, dims: usize) -> PendingSteps {
        PendingSteps {
            obs: vec![0.0; n * obs_dim],
            bins: vec![0; n * dims],
            rewards: vec![0.0; n],
            next_obs: vec![0.0; obs_dim],
            head: 0,
            len: 0,
        }
    }
}

/// A DecQN agent.
pub struct DecqnAgent {
    cfg: DecqnConfig,
    /// The online network and its target copy.
    q: OnlineTarget<Mlp<f32>>,
    adam: Adam<f32>,
    scratch: DecqnScratch<f32>,
    batch: DecqnBatch<f32>,
    idx: Vec<usize>,
    buffer: ReplayBuffer,
    priorities: SumTree,
    /// Bootstrap discount of each replay slot.
    discounts: Vec<f32>,
    /// Slots whose priority and discount this agent wrote (the buffer's length, but after
    /// `bench sweep` grows it with copies, [`ReplayBuffer::replicate_to`], or `bench
    /// agent` fills it through `replay_mut()`).
    known: usize,
    pending: PendingSteps,
    disc: Discretiser,
    obs_dim: usize,
    dims: usize,
    last_bins: Vec<u8>,
    /// Mean Q of the last update (not checkpointed: the logs read it right after one).
    last_q: Option<f32>,
    progress: Counters,
}

impl DecqnAgent {
    /// A fresh agent for `obs_dim` observations and the given action bounds.
    pub fn new(
        cfg: &DecqnConfig,
        obs_dim: usize,
        low: &[f64],
        high: &[f64],
        rng: &mut ChaCha8Rng,
    ) -> DecqnAgent {
        let (dims, b) = (low.len(), cfg.batch_size);
        let online = decqn_net(obs_dim, &cfg.hidden, dims, cfg.bins, 2 * b, rng);
        let mut target = decqn_net(obs_dim, &cfg.hidden, dims, cfg.bins, b, rng);
        hard_update(&mut target, &online);
        let adam = Adam::new(
            AdamConfig {
                eps: cfg.adam_eps,
                global_clip_norm: cfg.grad_clip_norm,
                ..AdamConfig::with_lr(cfg.lr)
            },
            &online,
        );
        DecqnAgent {
            cfg: cfg.clone(),
            q: OnlineTarget { online, target },
            adam,
            scratch: DecqnScratch::new(b, dims),
            batch: DecqnBatch::zeros(b, obs_dim, dims),
            idx: vec![0; b],
            buffer: ReplayBuffer::new(cfg.buffer_size, obs_dim, dims, ActionStorage::Bins),
            priorities: SumTree::new(cfg.buffer_size),
            discounts: vec![0.0; cfg.buffer_size],
            known: 0,
            pending: PendingSteps::new(cfg.n_step, obs_dim, dims),
            disc: Discretiser::new(low, high, cfg.bins),
            obs_dim,
            dims,
            last_bins: vec![0; dims],
            last_q: None,
            progress: Counters::default(),
        }
    }

    /// The online critic.
    pub fn online(&self) -> &Mlp<f32> {
        &self.q.online
    }

    /// Each dimension's best bin at `obs` into `last_bins`.
    fn greedy(&mut self, obs: &[f32]) {
        for (dst, &x) in self.q.online.input_mut(1).iter_mut().zip(obs) {
            *dst = x;
        }
        let q = self.q.online.forward(1);
        let bins = self.cfg.bins;
        for (d, b) in self.last_bins.iter_mut().enumerate() {
            *b = argmax(q.row(0).slice(s![d * bins..(d + 1) * bins]).iter().copied()) as u8;
        }
    }

    /// Stores the oldest pending step as a transition of `k` steps (its return, and the
    /// newest next observation), bootstrapped with gamma^k unless `terminated`.
    fn store_oldest(&mut self, k: usize, terminated: bool) {
        let (n, od, dims) = (self.cfg.n_step, self.obs_dim, self.dims);
        let p = &self.pending;
        let (mut ret, mut g) = (0.0, 1.0);
        for j in 0..k {
            ret += g * p.rewards[(p.head + j) % n];
            g *= self.cfg.gamma;
        }
        let slot = self.buffer.position();
        let h = p.head;
        self.buffer.push_bins(
            &p.obs[h * od..(h + 1) * od],
            &p.bins[h * dims..(h + 1) * dims],
            ret,
            &p.next_obs,
            terminated,
        );
        self.discounts[slot] = if terminated { 0.0 } else { g as f32 };
        // New transitions enter at priority 1 (Acme's adder without a priority function).
        self.priorities.set(slot, 1.0);
        self.known = self.known.max(slot + 1);
        self.pending.head = (h + 1) % n;
        self.pending.len -= 1;
    }

    /// Stores every pending step (the episode ended).
    fn flush(&mut self, terminated: bool) {
        while self.pending.len > 0 {
            self.store_oldest(self.pending.len, terminated);
        }
        self.pending.head = 0;
    }

    /// A prioritised minibatch into `batch` (indices into `idx`, importance weights).
    fn sample(&mut self, rng: &mut ChaCha8Rng) {
        let len = self.buffer.len();
        // Rows this agent did not store enter as new transitions do: the copies
        // `replicate_to` makes (slot j repeats slot j mod known) with their original's
        // discount, rows pushed into `replay_mut()` directly (`bench agent`) as full
        // n-step ones.
        if len > self.known {
            let full = self.cfg.gamma.powi(self.cfg.n_step as i32) as f32;
            for j in self.known..len {
                self.discounts[j] = match self.known {
                    0 => full,
                    k => self.discounts[j % k],
                };
                self.priorities.set(j, 1.0);
            }
            self.known = len;
        }
        for i in self.idx.iter_mut() {
            *i = self.priorities.sample(rng, len);
        }
        let bb = &mut self.batch;
        self.buffer.gather(
            &self.idx,
            bb.tr.obs.view_mut(),
            bb.tr.next_obs.view_mut(),
            bb.tr.reward.view_mut(),
            bb.tr.terminated.view_mut(),
            Some(&mut bb.bins),
            None,
        );
        // w_i = (1/P(i))^beta / max_j (1/P(j))^beta = (p_min / p_i)^beta over the batch.
        let p_min = self
            .idx
            .iter()
            .map(|&i| self.priorities.get(i))
            .fold(f32::INFINITY, f32::min);
        let beta = self.cfg.importance_exponent;
        for (r, &i) in self.idx.iter().enumerate() {
            bb.discount[r] = self.discounts[i];
            let p = self.priorities.get(i);
            bb.weight[r] = if p > 0.0 && p_min > 0.0 {
                ((p_min as f64 / p as f64).powf(beta)) as f32
            } else {
                1.0
            };
        }
    }
}

impl Agent for DecqnAgent {
    fn kind(&self) -> AgentKind {
        AgentKind::Decqn
    }

    fn num_params(&self) -> usize {
        self.q.online.num_params()
    }

    fn act(&mut self, obs: &[f32], explore: bool, rng: &mut ChaCha8Rng, action: &mut [f64]) {
        self.greedy(obs);
        if explore {
            // Epsilon-greedy in each dimension on its own (the decoupled policy).
            for b in self.last_bins.iter_mut() {
                if rng.gen::<f64>() < self.cfg.epsilon {
                    *b = rng.gen_range(0..self.cfg.bins) as u8;
                }
            }
        }
        self.disc.to_action(&self.last_bins, action);
    }

    fn observe(
        &mut self,
        obs: &[f32],
        _action: &[f64],
        reward: f64,
        next_obs: &[f32],
        terminated: bool,
    ) {
        let (n, od, dims) = (self.cfg.n_step, self.obs_dim, self.dims);
        let p = &mut self.pending;
        let slot = (p.head + p.len) % n;
        p.obs[slot * od..(slot + 1) * od].copy_from_slice(obs);
        p.bins[slot * dims..(slot + 1) * dims].copy_from_slice(&self.last_bins);
        p.rewards[slot] = reward;
        p.next_obs.copy_from_slice(next_obs);
        p.len += 1;
        self.progress.env_steps += 1;
        if terminated {
            self.flush(true);
        } else if self.pending.len == n {
            self.store_oldest(n, false);
        }
    }

    fn update(&mut self, rng: &mut ChaCha8Rng) -> Result<Option<f32>, AgentError> {
        let steps = self.progress.env_steps;
        let start = self.cfg.learning_starts;
        // The reference's schedule: from `learning_starts` observations on, one update
        // every `train_every` of them.
        if steps >= start
            && (steps - start).is_multiple_of(self.cfg.train_every)
            && !self.buffer.is_empty()
        {
            return Ok(Some(self.train_step(rng)?));
        }
        Ok(None)
    }

    fn train_step(&mut self, rng: &mut ChaCha8Rng) -> Result<f32, AgentError> {
        let _ftz = crate::nn::denormal::FlushDenormals::new();
        crate::nn::profile::timed(crate::nn::profile::Section::Gather, || self.sample(rng));
        let loss = decqn_loss(
            &mut self.q.online,
            &mut self.q.target,
            &self.batch,
            &mut self.scratch,
            self.cfg.bins,
            self.cfg.loss,
        );
        let update = self.progress.updates;
        self.progress.check_finite("TD loss", loss)?;
        self.progress
            .adam_step(&mut self.adam, &mut self.q.online, "gradient")?;
        let alpha = self.cfg.priority_exponent;
        for (&i, &td) in self.idx.iter().zip(&self.scratch.td) {
            self.priorities.set(i, (td.abs() as f64).powf(alpha) as f32);
        }
        // learning.py: the copy follows the update whose count (from 0) is a multiple.
        if update.is_multiple_of(self.cfg.target_update_every) {
            hard_update(&mut self.q.target, &self.q.online);
        }
        self.progress.updates += 1;
        self.last_q = Some(self.scratch.q_mean);
        Ok(loss as f32)
    }

    fn end_episode(&mut self, episode: usize) {
        // A truncated episode's last steps bootstrap from its last observation.
        self.flush(false);
        self.progress.episodes = episode + 1;
    }

    fn exploration(&self) -> f64 {
        self.cfg.epsilon
    }

    fn episodes_trained(&self) -> usize {
        self.progress.episodes
    }

    fn mean_q(&self) -> Option<f32> {
        self.last_q
    }

    fn save(&self, path: &Path) -> Result<(), AgentError> {
        self.q.save(path, self.kind(), self.cfg.bins, LAYOUT)
    }

    fn load(&mut self, path: &Path) -> Result<(), AgentError> {
        let (kind, counters) = (self.kind(), self.progress);
        self.q.load(path, kind, &counters)
    }

    fn save_state(&self) -> Result<Vec<u8>, AgentError> {
        if self.pending.len > 0 {
            return Err(AgentError::State(format!(
                "a checkpoint mid-episode would lose {} unstored steps (end_episode first)",
                self.pending.len
            )));
        }
        let mut t = Vec::new();
        collect_nets(&self.q.named(), &mut t);
        self.adam.collect("adam", &mut t);
        let len = self.buffer.len();
        let prio = Array1::from_iter(self.priorities.leaves(len));
        io::push_tensor("replay.priority".into(), &prio, &mut t);
        let disc = Array1::from(self.discounts[..len].to_vec());
        io::push_tensor("replay.discount".into(), &disc, &mut t);
        let mut m = StateMeta::new(self.kind());
        self.progress.put(&mut m);
        m.put_u64("adam_t", self.adam.steps() as u64);
        Ok(io::to_bytes::<f32>(Path::new("agent state"), &t, m.0)?)
    }

    fn load_state(&mut self, path: &Path, bytes: &[u8]) -> Result<(), AgentError> {
        let meta = check_kind(path, bytes, self.kind())?;
        let st = io::parse(path, bytes)?;
        load_nets(path, &st, self.q.named_mut())?;
        let t = meta.steps("adam_t")?;
        self.adam.load(path, &st, "adam", t)?;
        let len = st
            .tensor("replay.priority")
            .map(|v| v.shape().iter().product::<usize>())
            .map_err(|e| AgentError::State(format!("{}: replay.priority: {e}", path.display())))?;
        if len > self.cfg.buffer_size {
            return Err(AgentError::State(format!(
                "{}: {len} replay priorities for a buffer of {}",
                path.display(),
                self.cfg.buffer_size
            )));
        }
        let mut prio = Array1::<f32>::zeros(len);
        io::load_tensor(path, &st, "replay.priority", &mut prio)?;
        if let Some(p) = prio.iter().find(|p| !(p.is_finite() && **p >= 0.0)) {
            return Err(AgentError::State(format!(
                "{}: replay priority {p} (must be finite and >= 0)",
                path.display()
            )));
        }
        let mut disc = Array1::<f32>::zeros(len);
        io::load_tensor(path, &st, "replay.discount", &mut disc)?;
        self.priorities
            .restore(prio.as_slice().expect("owned arrays are contiguous"));
        self.discounts[..len].copy_from_slice(disc.as_slice().expect("contiguous"));
        self.discounts[len..].iter_mut().for_each(|d| *d = 0.0);
        self.known = len;
        self.progress = Counters::read(&meta)?;
        self.pending.len = 0;
        self.pending.head = 0;
        Ok(())
    }

    fn replay(&self) -> &ReplayBuffer {
        &self.buffer
    }

    fn replay_mut(&mut self) -> &mut ReplayBuffer {
        &mut self.buffer
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn cfg() -> DecqnConfig {
        DecqnConfig {
            bins: 3,
            hidden: vec![8],
            batch_size: 4,
            buffer_size: 64,
            learning_starts: 6,
            train_every: 2,
            target_update_every: 3,
            gamma: 0.5,
            ..DecqnConfig::default()
        }
    }

    fn agent(c: &DecqnConfig) -> DecqnAgent {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        DecqnAgent::new(c, 1, &[-1.0, -1.0], &[1.0, 1.0], &mut rng)
    }

    /// Observes the steps `t = first..first+rewards.len()` (obs `[t]`, reward `r`, next obs
    /// `[t + 1]`), the last one terminated if `terminated`.
    fn steps(a: &mut DecqnAgent, first: usize, rewards: &[f64], terminated: bool) {
        for (j, &r) in rewards.iter().enumerate() {
            let t = (first + j) as f32;
            a.last_bins = vec![j as u8 % 3, 2];
            let last = j + 1 == rewards.len();
            a.observe(&[t], &[0.0, 0.0], r, &[t + 1.0], terminated && last);
        }
    }

    /// (obs, n-step return, next obs, discount) of every stored slot.
    fn stored(a: &DecqnAgent) -> Vec<(f32, f32, f32, f32)> {
        let idx: Vec<usize> = (0..a.buffer.len()).collect();
        let (obs, next, rew, _, _) = a.buffer.gather_bins(&idx);
        (0..idx.len())
            .map(|i| (obs[[i, 0]], rew[i], next[[i, 0]], a.discounts[i]))
            .collect()
    }

    #[test]
    fn n_step_returns_shorten_at_the_end_and_bootstrap_only_after_truncation() {
        let c = cfg();
        let mut a = agent(&c);
        // A terminated episode of 4 steps: two full 3-step returns are stored as the steps
        // come, then the 2- and 1-step tails at termination, none bootstrapped.
        steps(&mut a, 0, &[1.0, 2.0, 4.0, 8.0], true);
        assert_eq!(a.pending.len, 0);
        // A truncated episode of 2 steps: nothing is stored until the episode ends, then
        // the 2- and 1-step tails bootstrap with gamma^2 and gamma from the last next obs.
        steps(&mut a, 10, &[1.0, 2.0], false);
        assert_eq!(a.buffer.len(), 4);
        a.end_episode(0);
        assert_eq!(
            stored(&a),
            vec![
                (0.0, 1.0 + 0.5 * 2.0 + 0.25 * 4.0, 3.0, 0.125),
                (1.0, 2.0 + 0.5 * 4.0 + 0.25 * 8.0, 4.0, 0.0),
                (2.0, 4.0 + 0.5 * 8.0, 4.0, 0.0),
                (3.0, 8.0, 4.0, 0.0),
                (10.0, 1.0 + 0.5 * 2.0, 12.0, 0.25),
                (11.0, 2.0, 12.0, 0.5),
            ]
        );
        // Bins are the stored step's own.
        let (.., bins) = a.buffer.gather_bins(&[0, 1, 4]);
        assert_eq!(bins, vec![0, 2, 1, 2, 0, 2]);
        // New transitions enter at priority 1.
        assert!((0..6).all(|i| a.priorities.get(i) == 1.0));
    }

    #[test]
    fn updates_follow_the_schedule_copy_the_target_and_reprioritise() {
        let c = cfg();
        let mut a = agent(&c);
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let mut updated = Vec::new();
        let mut copies = Vec::new();
        for t in 0..16 {
            a.last_bins = vec![(t % 3) as u8, 1];
            a.observe(
                &[t as f32 * 0.1],
                &[0.0; 2],
                t as f64,
                &[t as f32 * 0.1 + 0.1],
                false,
            );
            let before = a.q.target.layers[0].w.clone();
            if a.update(&mut rng).unwrap().is_some() {
                updated.push(a.progress.env_steps);
                copies.push(before != a.q.target.layers[0].w);
                assert_eq!(
                    a.q.target.layers[0].w == a.q.online.layers[0].w,
                    *copies.last().unwrap()
                );
            }
        }
        // From 6 observations on, every second one; the copy after updates 0 and 3.
        assert_eq!(updated, vec![6, 8, 10, 12, 14, 16]);
        assert_eq!(copies, vec![true, false, false, true, false, false]);
        // The last update's samples carry |td|^0.6 as priority (a slot drawn twice: its
        // last draw's).
        for (r, (&i, &td)) in a.idx.iter().zip(&a.scratch.td).enumerate() {
            if a.idx[r + 1..].contains(&i) {
                continue;
            }
            let want = (td.abs() as f64).powf(0.6) as f32;
            assert_eq!(a.priorities.get(i), want);
        }
        assert!((0..a.buffer.len()).any(|i| a.priorities.get(i) != 1.0));
        assert!(a.mean_q().is_some());
    }

    #[test]
    fn a_state_round_trip_restores_priorities_and_discounts_and_refuses_mid_episode() {
        let c = cfg();
        let mut a = agent(&c);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        steps(&mut a, 0, &[1.0; 9], false);
        a.update(&mut rng).unwrap();
        a.train_step(&mut rng).unwrap();
        let e = a.save_state().unwrap_err().to_string();
        assert!(e.contains("mid-episode") && e.contains("2 unstored"), "{e}");
        a.end_episode(0);
        let bytes = a.save_state().unwrap();
        let mut b = agent(&c);
        *b.replay_mut() = a.replay().clone();
        b.load_state(Path::new("s"), &bytes).unwrap();
        let n = a.buffer.len();
        assert_eq!(
            a.priorities.leaves(n).collect::<Vec<_>>(),
            b.priorities.leaves(n).collect::<Vec<_>>()
        );
        assert_eq!(a.priorities.total(), b.priorities.total());
        assert_eq!(a.discounts, b.discounts);
        // Both continue identically.
        let (mut ra, mut rb) = (ChaCha8Rng::seed_from_u64(4), ChaCha8Rng::seed_from_u64(4));
        assert_eq!(
            a.train_step(&mut ra).unwrap().to_bits(),
            b.train_step(&mut rb).unwrap().to_bits()
        );
    }

    #[test]
    fn exploration_is_per_dimension_and_greedy_acts_do_not_explore() {
        let c = DecqnConfig {
            epsilon: 0.5,
            ..cfg()
        };
        let mut a = agent(&c);
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let obs = [0.3f32];
        let mut greedy = [0.0; 2];
        a.act(&obs, false, &mut rng, &mut greedy);
        assert!(
            greedy.iter().all(|x| [-1.0, 0.0, 1.0].contains(x)),
            "{greedy:?}"
        );
        let (mut one, mut both) = (0, 0);
        for _ in 0..2000 {
            let mut x = [0.0; 2];
            a.act(&obs, true, &mut rng, &mut x);
            let off = (x[0] != greedy[0]) as usize + (x[1] != greedy[1]) as usize;
            one += (off == 1) as usize;
            both += (off == 2) as usize;
            let mut g = [0.0; 2];
            a.act(&obs, false, &mut rng, &mut g);
            assert_eq!(g, greedy);
        }
        // Each dimension leaves its greedy bin with probability 0.5 * 2/3 on its own:
        // one of the two with 2 (1/3)(2/3) = 0.444, both with 1/9 = 0.111.
        assert!((one as f64 / 2000.0 - 0.444).abs() < 0.04, "{one}");
        assert!((both as f64 / 2000.0 - 0.111).abs() < 0.03, "{both}");
    }

    #[test]
    fn rows_copied_in_by_replicate_to_are_sampled_like_new_ones() {
        let c = cfg();
        let mut a = agent(&c);
        steps(&mut a, 0, &[1.0, 2.0, 4.0, 8.0], true);
        a.replay_mut().replicate_to(12);
        let mut rng = ChaCha8Rng::seed_from_u64(6);
        let mut seen = [false; 12];
        for _ in 0..50 {
            a.sample(&mut rng);
            a.idx.iter().for_each(|&i| seen[i] = true);
        }
        assert!(seen.iter().all(|&s| s), "{seen:?}");
        assert_eq!(
            a.discounts[4..12],
            [0.125, 0.0, 0.0, 0.0, 0.125, 0.0, 0.0, 0.0]
        );
        assert!((4..12).all(|i| a.priorities.get(i) == 1.0));
        // Rows pushed into the buffer directly (bench agent) count as full 3-step ones.
        let mut b = agent(&c);
        for t in 0..5 {
            b.replay_mut()
                .push_bins(&[t as f32], &[0, 1], 1.0, &[t as f32 + 1.0], false);
        }
        b.sample(&mut rng);
        assert_eq!(b.discounts[..5], [0.125; 5]);
        assert!((0..5).all(|i| b.priorities.get(i) == 1.0));
    }
}
