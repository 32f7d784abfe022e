//! Soft Actor-Critic (Haarnoja et al. 2018, "Soft Actor-Critic Algorithms and
//! Applications"): a tanh-squashed Gaussian policy, twin critics with Polyak targets,
//! the soft Bellman target `min_i Q-_i(s', u') - alpha log pi(u'|s')`, and the
//! temperature learned through `log alpha` towards a target entropy of -|A|. Where the
//! paper leaves a choice, this follows Stable-Baselines3's `SAC` (`sac/sac.py`,
//! `sac/policies.py`), whose defaults the zoo runs on MuJoCo:
//!
//! - before `learning_starts` env steps actions are uniform over the box; an update runs
//!   after every env step once more than `learning_starts` steps are stored;
//! - one update: the critics on the soft target (with the temperature of before this
//!   update), then the actor on the updated critics, then `log alpha`, then the Polyak
//!   step of the critic targets (SB3 steps `log alpha` first; every loss uses the
//!   temperature of before the update either way, so the order does not change a number);
//! - greedy (test) actions are `tanh(mu)`.

pub mod config;
pub mod net;

pub use config::SacConfig;

use crate::agent::replay::{ActionStorage, ReplayBuffer};
use crate::agent::state::{check_kind, load_weights, save_weights, Counters, StateMeta};
use crate::agent::{Agent, AgentError, AgentKind, Metric};
use crate::nn::{io, soft_update, Adam, AdamConfig, Mlp};
use net::{actor_loss, alpha_loss, critic_loss, SacBatch, SacNets, LOG_STD_MAX, LOG_STD_MIN};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use std::path::Path;

/// The per-episode metrics SAC reports, beyond the critic loss and mean Q every agent
/// has (their TensorBoard tags are `losses/<name>`, CleanRL's names).
pub const METRICS: [Metric; 4] = [
    Metric("alpha"),
    Metric("entropy"),
    Metric("actor_loss"),
    Metric("alpha_loss"),
];

/// Adam on one scalar, PyTorch's step in the same folded form as [`Adam`]'s loop.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct ScalarAdam {
    m: f32,
    v: f32,
    t: i32,
}

impl ScalarAdam {
    fn step(&mut self, cfg: &AdamConfig, p: &mut f32, g: f32) {
        self.t += 1;
        let bc1 = 1.0 - cfg.beta1.powi(self.t);
        let bc2 = 1.0 - cfg.beta2.powi(self.t);
        let step = (cfg.lr * bc2.sqrt() / bc1) as f32;
        let eps = (cfg.eps * bc2.sqrt()) as f32;
        let (b1, b2) = (cfg.beta1 as f32, cfg.beta2 as f32);
        self.m = b1 * self.m + (1.0 - b1) * g;
        self.v = b2 * self.v + (1.0 - b2) * g * g;
        *p -= step * self.m / (self.v.sqrt() + eps);
    }
}

/// A SAC agent.
pub struct SacAgent {
    p: SacConfig,
    nets: SacNets<f32>,
    actor_adam: Adam<f32>,
    critic_adams: Vec<Adam<f32>>,
    log_alpha: f32,
    alpha_cfg: AdamConfig,
    alpha_adam: ScalarAdam,
    target_entropy: f32,
    batch: SacBatch<f32>,
    idx: Vec<usize>,
    buffer: ReplayBuffer,
    mid: Vec<f64>,
    half: Vec<f64>,
    u: Vec<f32>,
    u_store: Vec<f32>,
    progress: Counters,
    /// The last update's values of [`METRICS`] (not checkpointed: the run loop reads
    /// them right after an update).
    last: [f64; 4],
    /// Mean Q_1(s, a) of the last critic minibatch (not checkpointed, likewise).
    last_q: Option<f32>,
}

impl SacAgent {
    /// A fresh agent.
    pub fn new(
        p: &SacConfig,
        obs_dim: usize,
        low: &[f64],
        high: &[f64],
        rng: &mut ChaCha8Rng,
    ) -> SacAgent {
        let m = low.len();
        let b = p.batch_size;
        let half: Vec<f64> = low.iter().zip(high).map(|(l, h)| 0.5 * (h - l)).collect();
        let nets = SacNets::new(obs_dim, &half, &p.actor_hidden, &p.critic_hidden, b, rng);
        let adam = |lr: f64| AdamConfig {
            eps: p.adam_eps,
            ..AdamConfig::with_lr(lr)
        };
        SacAgent {
            actor_adam: Adam::new(adam(p.actor_lr), &nets.actor),
            critic_adams: nets
                .critics
                .iter()
                .map(|c| Adam::new(adam(p.critic_lr), c))
                .collect(),
            log_alpha: p.initial_alpha.ln() as f32,
            alpha_cfg: adam(p.alpha_lr),
            alpha_adam: ScalarAdam::default(),
            target_entropy: p.target_entropy.unwrap_or(-(m as f64)) as f32,
            nets,
            batch: SacBatch::zeros(b, obs_dim, m),
            idx: vec![0; b],
            buffer: ReplayBuffer::new(p.buffer_size, obs_dim, m, ActionStorage::Continuous),
            mid: low.iter().zip(high).map(|(l, h)| 0.5 * (l + h)).collect(),
            half,
            u: vec![0.0; m],
            u_store: vec![0.0; m],
            progress: Counters::default(),
            last: [0.0; 4],
            last_q: None,
            p: p.clone(),
        }
    }

    /// The networks.
    pub fn nets(&self) -> &SacNets<f32> {
        &self.nets
    }

    /// The temperature alpha = exp(log alpha).
    pub fn alpha(&self) -> f32 {
        self.log_alpha.exp()
    }

    fn named(&self) -> Vec<(String, &Mlp<f32>)> {
        let n = &self.nets;
        let mut out = vec![("actor".to_string(), &n.actor)];
        for (i, (c, t)) in n.critics.iter().zip(&n.critic_targets).enumerate() {
            out.push((format!("critic{}", i + 1), c));
            out.push((format!("critic{}_target", i + 1), t));
        }
        out
    }

    fn named_mut(&mut self) -> Vec<(String, &mut Mlp<f32>)> {
        let n = &mut self.nets;
        let mut out = vec![("actor".to_string(), &mut n.actor)];
        for (i, (c, t)) in n.critics.iter_mut().zip(&mut n.critic_targets).enumerate() {
            out.push((format!("critic{}", i + 1), c));
            out.push((format!("critic{}_target", i + 1), t));
        }
        out
    }
}

impl Agent for SacAgent {
    fn kind(&self) -> AgentKind {
        AgentKind::Sac
    }

    fn num_params(&self) -> usize {
        self.nets.num_params()
    }

    fn act(&mut self, obs: &[f32], explore: bool, rng: &mut ChaCha8Rng, action: &mut [f64]) {
        if explore && self.progress.env_steps < self.p.learning_starts {
            // SB3 before learning_starts: action_space.sample(), uniform over the box.
            for u in self.u.iter_mut() {
                *u = rng.gen_range(-1.0f32..=1.0);
            }
        } else {
            let m = self.u.len();
            let out = self.nets.actor_row(obs);
            for d in 0..m {
                let mu = out[[0, d]];
                self.u[d] = if explore {
                    let ls = out[[0, m + d]].clamp(LOG_STD_MIN as f32, LOG_STD_MAX as f32);
                    let e: f64 = StandardNormal.sample(rng);
                    (mu + ls.exp() * e as f32).tanh()
                } else {
                    mu.tanh()
                };
            }
        }
        for (d, a) in action.iter_mut().enumerate() {
            *a = self.mid[d] + self.half[d] * self.u[d] as f64;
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
        for (d, u) in self.u_store.iter_mut().enumerate() {
            *u = ((action[d] - self.mid[d]) / self.half[d]).clamp(-1.0, 1.0) as f32;
        }
        self.buffer
            .push_continuous(obs, &self.u_store, reward, next_obs, terminated);
        self.progress.env_steps += 1;
    }

    fn update(&mut self, rng: &mut ChaCha8Rng) -> Result<Option<f32>, AgentError> {
        // SB3's learn(): train once num_timesteps > learning_starts, every train_freq steps.
        let steps = self.progress.env_steps;
        if steps > self.p.learning_starts
            && !self.buffer.is_empty()
            && steps.is_multiple_of(self.p.train_every)
        {
            return self.train_step(rng).map(Some);
        }
        Ok(None)
    }

    /// One SAC update on a sampled minibatch; returns the critic loss.
    fn train_step(&mut self, rng: &mut ChaCha8Rng) -> Result<f32, AgentError> {
        let _ftz = crate::nn::denormal::FlushDenormals::new();
        let bb = &mut self.batch;
        self.buffer.sample(
            rng,
            &mut self.idx,
            &mut bb.tr,
            None,
            Some(bb.action.view_mut()),
        );
        for e in bb.noise.iter_mut().chain(bb.next_noise.iter_mut()) {
            let z: f64 = StandardNormal.sample(rng);
            *e = z as f32;
        }
        let alpha = self.log_alpha.exp();
        let loss = critic_loss(&mut self.nets, &self.batch, self.p.gamma, alpha);
        self.progress.check_finite("critic loss", loss)?;
        self.last_q = Some(self.nets.q1_mean);
        for (c, adam) in self
            .nets
            .critics
            .iter_mut()
            .zip(self.critic_adams.iter_mut())
        {
            self.progress.adam_step(adam, c, "critic gradient")?;
        }
        let a = actor_loss(&mut self.nets, &self.batch, alpha);
        self.progress.check_finite("actor loss", a)?;
        self.progress
            .adam_step(&mut self.actor_adam, &mut self.nets.actor, "actor gradient")?;
        let b = self.idx.len();
        let (al, g) = alpha_loss(&self.nets, b, self.log_alpha, self.target_entropy);
        self.progress.check_finite("alpha loss", al)?;
        self.alpha_adam
            .step(&self.alpha_cfg, &mut self.log_alpha, g);
        self.progress.check_finite("log alpha", self.log_alpha)?;
        let tau = self.p.tau as f32;
        for (t, c) in self
            .nets
            .critic_targets
            .iter_mut()
            .zip(self.nets.critics.iter())
        {
            soft_update(t, c, tau);
        }
        let entropy = -self
            .nets
            .logp
            .iter()
            .take(b)
            .map(|&x| x as f64)
            .sum::<f64>()
            / b as f64;
        self.last = [alpha as f64, entropy, a as f64, al as f64];
        self.progress.updates += 1;
        Ok(loss)
    }

    fn end_episode(&mut self, episode: usize) {
        self.progress.episodes = episode + 1;
    }

    fn exploration(&self) -> f64 {
        // 1.0 while actions are uniformly random, then the temperature alpha (what weighs
        // the entropy bonus that drives SAC's exploration).
        if self.progress.env_steps < self.p.learning_starts {
            1.0
        } else {
            self.log_alpha.exp() as f64
        }
    }

    fn episodes_trained(&self) -> usize {
        self.progress.episodes
    }

    fn mean_q(&self) -> Option<f32> {
        self.last_q
    }

    fn metric_names(&self) -> &'static [Metric] {
        &METRICS
    }

    fn metrics(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.last[..out.len()]);
    }

    fn save(&self, path: &Path) -> Result<(), AgentError> {
        let layout = "w is in x out; actions normalised to [-1, 1]; actor output [mu, log_std] (log_std clamped to [-20, 2]); critic input [s, u]";
        save_weights(
            path,
            AgentKind::Sac,
            &self.named(),
            &[("layout", layout.to_string())],
        )
    }

    fn load(&mut self, path: &Path) -> Result<(), AgentError> {
        let progress = self.progress;
        load_weights(path, AgentKind::Sac, self.named_mut(), &progress)
    }

    fn save_state(&self) -> Result<Vec<u8>, AgentError> {
        let mut t = Vec::new();
        io::collect("actor", &self.nets.actor, &mut t);
        self.actor_adam.collect("actor_adam", &mut t);
        let mut m = StateMeta::new(AgentKind::Sac);
        m.put_u64("actor_adam_t", self.actor_adam.steps() as u64);
        for (i, c) in self.nets.critics.iter().enumerate() {
            io::collect(&format!("critic{}", i + 1), c, &mut t);
            io::collect(
                &format!("critic{}_target", i + 1),
                &self.nets.critic_targets[i],
                &mut t,
            );
            let adam = &self.critic_adams[i];
            adam.collect(&format!("critic{}_adam", i + 1), &mut t);
            m.put_u64(&format!("critic{}_adam_t", i + 1), adam.steps() as u64);
        }
        self.progress.put(&mut m);
        m.put_f64("log_alpha", self.log_alpha as f64);
        m.put_f64("alpha_adam_m", self.alpha_adam.m as f64);
        m.put_f64("alpha_adam_v", self.alpha_adam.v as f64);
        m.put_u64("alpha_adam_t", self.alpha_adam.t as u64);
        Ok(io::to_bytes::<f32>(Path::new("agent state"), &t, m.0)?)
    }

    fn load_state(&mut self, path: &Path, bytes: &[u8]) -> Result<(), AgentError> {
        let meta = check_kind(path, bytes, AgentKind::Sac)?;
        let st = io::parse(path, bytes)?;
        io::load_into(path, &st, "actor", &mut self.nets.actor)?;
        self.actor_adam
            .load(path, &st, "actor_adam", meta.steps("actor_adam_t")?)?;
        for i in 0..self.nets.critics.len() {
            let c = format!("critic{}", i + 1);
            io::load_into(path, &st, &c, &mut self.nets.critics[i])?;
            io::load_into(
                path,
                &st,
                &format!("{c}_target"),
                &mut self.nets.critic_targets[i],
            )?;
            let t = meta.steps(&format!("{c}_adam_t"))?;
            self.critic_adams[i].load(path, &st, &format!("{c}_adam"), t)?;
        }
        self.progress = Counters::read(&meta)?;
        // f32 -> f64 -> f32 is exact.
        self.log_alpha = meta.f64("log_alpha")? as f32;
        self.alpha_adam = ScalarAdam {
            m: meta.f64("alpha_adam_m")? as f32,
            v: meta.f64("alpha_adam_v")? as f32,
            t: meta.steps("alpha_adam_t")?,
        };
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

    #[test]
    fn the_scalar_adam_is_the_network_adam_on_one_parameter() {
        use crate::nn::{Activation, Network};
        // A 1x1 linear layer without input is a scalar: both optimisers, same gradients.
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut net = Mlp::<f32>::new(
            &[1, 1],
            Activation::Identity,
            Activation::Identity,
            1,
            &mut rng,
        );
        let cfg = AdamConfig::with_lr(3e-4);
        let mut adam = Adam::new(cfg, &net);
        let mut p = net.layers[0].w[[0, 0]];
        let mut s = ScalarAdam::default();
        for k in 0..50 {
            let g = ((k as f32) * 0.7).sin() * 3.0;
            net.layers[0].gw[[0, 0]] = g;
            net.layers[0].gb[0] = 0.0;
            adam.step(&mut net).unwrap();
            s.step(&cfg, &mut p, g);
            assert_eq!(p, net.layers[0].w[[0, 0]], "step {k}");
        }
        assert!(net.all_finite());
    }

    #[test]
    fn random_until_learning_starts_then_updates_after_it() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let p = SacConfig {
            actor_hidden: vec![8],
            critic_hidden: vec![8],
            batch_size: 4,
            buffer_size: 100,
            learning_starts: 5,
            ..SacConfig::default()
        };
        let mut a = SacAgent::new(&p, 3, &[-2.0], &[2.0], &mut rng);
        let obs = [0.1f32, -0.2, 0.3];
        let mut act = [0.0];
        let mut updates = 0;
        for step in 1..=8 {
            a.act(&obs, true, &mut rng, &mut act);
            assert!((-2.0..=2.0).contains(&act[0]));
            a.observe(&obs, &act, -1.0, &obs, false);
            let did = a.update(&mut rng).unwrap().is_some();
            // SB3: the first update after step learning_starts + 1.
            assert_eq!(did, step > 5, "step {step}");
            updates += did as usize;
        }
        assert_eq!(updates, 3);
        assert!(a.mean_q().is_some());
        let mut m = [0.0; 4];
        a.metrics(&mut m);
        assert!(m.iter().all(|x| x.is_finite()), "{m:?}");
        assert!(m[0] < 1.0 && m[0] > 0.99, "alpha moved by one lr: {m:?}");
        // Greedy actions are tanh(mu): deterministic, no rng draw.
        let mut g1 = [0.0];
        let mut g2 = [0.0];
        let before = rng.clone();
        a.act(&obs, false, &mut rng, &mut g1);
        a.act(&obs, false, &mut rng, &mut g2);
        assert_eq!(g1, g2);
        assert_eq!(rng, before);
        let out = a.nets.actor_row(&obs);
        assert!((g1[0] - 2.0 * (out[[0, 0]].tanh() as f64)).abs() < 1e-6);
    }
}
