//! The DDPG and TD3 agents: one type over [`ActorCriticNets`]; DDPG is the case of one
//! critic, no target smoothing and no actor delay (as "OurDDPG" vs "TD3" of the authors).

pub mod config;
pub mod net;

use crate::agent::config::{ActorCriticConfig, ActorCriticKind, Td3Extras};
use crate::agent::replay::{ActionStorage, ReplayBuffer};
use crate::agent::state::{
    check_kind, load_weights, save_weights, Counters, Named, NamedMut, StateMeta,
};
use crate::agent::{Agent, AgentError, AgentKind};
use crate::nn::{hard_update, io, soft_update, Adam, AdamConfig, Mlp, Network};
use net::{actor_loss, critic_loss, AcBatch, ActorCriticNets};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use std::path::Path;

/// A DDPG (`X` = [`crate::agent::config::DdpgExtras`]) or TD3 (`X` = [`Td3Extras`]) agent.
pub struct ActorCriticAgent<X> {
    p: ActorCriticConfig<X>,
    /// TD3's smoothing and delay (DDPG: none), from `p.extras`.
    td3: Td3Extras,
    nets: ActorCriticNets<f32>,
    actor_adam: Adam<f32>,
    critic_adams: Vec<Adam<f32>>,
    batch: AcBatch<f32>,
    idx: Vec<usize>,
    buffer: ReplayBuffer,
    mid: Vec<f64>,
    half: Vec<f64>,
    u: Vec<f32>,
    u_store: Vec<f32>,
    progress: Counters,
    last_actor_loss: f32,
    /// Mean Q_1(s, a) of the last critic minibatch (not checkpointed: the logs read it
    /// only right after an update).
    last_q: Option<f32>,
}

impl<X: ActorCriticKind> ActorCriticAgent<X> {
    /// The networks by name (`actor`, `actor_target`, `critic1`, `critic1_target`, ...):
    /// the weights file holds these.
    fn named(&self) -> Named<'_, Mlp<f32>> {
        let n = &self.nets;
        let mut out = vec![
            ("actor".to_string(), &n.actor),
            ("actor_target".to_string(), &n.actor_target),
        ];
        for (i, (c, t)) in n.critics.iter().zip(&n.critic_targets).enumerate() {
            out.push((format!("critic{}", i + 1), c));
            out.push((format!("critic{}_target", i + 1), t));
        }
        out
    }

    fn named_mut(&mut self) -> NamedMut<'_, Mlp<f32>> {
        let n = &mut self.nets;
        let mut out = vec![
            ("actor".to_string(), &mut n.actor),
            ("actor_target".to_string(), &mut n.actor_target),
        ];
        for (i, (c, t)) in n.critics.iter_mut().zip(&mut n.critic_targets).enumerate() {
            out.push((format!("critic{}", i + 1), c));
            out.push((format!("critic{}_target", i + 1), t));
        }
        out
    }

    /// A fresh agent.
    pub fn new(
        p: &ActorCriticConfig<X>,
        obs_dim: usize,
        low: &[f64],
        high: &[f64],
        rng: &mut ChaCha8Rng,
    ) -> ActorCriticAgent<X> {
        let m = low.len();
        let b = p.batch_size;
        let mut nets = ActorCriticNets::new(
            obs_dim,
            m,
            &p.actor_hidden,
            &p.critic_hidden,
            X::TWIN,
            b,
            rng,
        );
        hard_update(&mut nets.actor_target, &nets.actor);
        let adam = |lr: f64| AdamConfig {
            eps: p.adam_eps,
            ..AdamConfig::with_lr(lr)
        };
        let actor_adam = Adam::new(adam(p.actor_lr), &nets.actor);
        let critic_adams = nets
            .critics
            .iter()
            .map(|c| Adam::new(adam(p.critic_lr), c))
            .collect();
        ActorCriticAgent {
            p: p.clone(),
            td3: p.extras.td3(),
            actor_adam,
            critic_adams,
            nets,
            batch: AcBatch::zeros(b, obs_dim, m),
            idx: vec![0; b],
            buffer: ReplayBuffer::new(p.buffer_size, obs_dim, m, ActionStorage::Continuous),
            mid: low.iter().zip(high).map(|(l, h)| 0.5 * (l + h)).collect(),
            half: low.iter().zip(high).map(|(l, h)| 0.5 * (h - l)).collect(),
            u: vec![0.0; m],
            u_store: vec![0.0; m],
            progress: Counters::default(),
            last_actor_loss: 0.0,
            last_q: None,
        }
    }

    /// The networks.
    pub fn nets(&self) -> &ActorCriticNets<f32> {
        &self.nets
    }

    /// The actor loss of the last actor update (0 before the first).
    pub fn last_actor_loss(&self) -> f32 {
        self.last_actor_loss
    }
}

impl<X: ActorCriticKind> Agent for ActorCriticAgent<X> {
    fn kind(&self) -> AgentKind {
        X::KIND
    }

    fn num_params(&self) -> usize {
        self.nets.num_params()
    }

    fn act(&mut self, obs: &[f32], explore: bool, rng: &mut ChaCha8Rng, action: &mut [f64]) {
        if explore && self.progress.env_steps < self.p.start_steps {
            // Random start steps: uniform over the action box.
            for u in self.u.iter_mut() {
                *u = rng.gen_range(-1.0f32..=1.0);
            }
        } else {
            self.nets.policy(obs, &mut self.u);
            if explore {
                // Gaussian exploration around pi(s), clipped to the bounds.
                let s = self.p.exploration_noise;
                for u in self.u.iter_mut() {
                    let z: f64 = StandardNormal.sample(rng);
                    *u = (*u as f64 + s * z).clamp(-1.0, 1.0) as f32;
                }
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
        // TD3.py trains from step start_timesteps on, one iteration per env step.
        let steps = self.progress.env_steps;
        if steps >= self.p.start_steps.max(1)
            && !self.buffer.is_empty()
            && steps.is_multiple_of(self.p.train_every)
        {
            return self.train_step(rng).map(Some);
        }
        Ok(None)
    }

    /// One TD3/DDPG iteration on a sampled minibatch; returns the critic loss.
    fn train_step(&mut self, rng: &mut ChaCha8Rng) -> Result<f32, AgentError> {
        // Subnormals flushed for the whole update (see nn::denormal: up to 5x on late training).
        let _ftz = crate::nn::denormal::FlushDenormals::new();
        let bb = &mut self.batch;
        self.buffer.sample(
            rng,
            &mut self.idx,
            &mut bb.tr,
            None,
            Some(bb.action.view_mut()),
        );
        // Target policy smoothing noise eps ~ N(0, sigma^2) (clipped inside the loss).
        if self.td3.policy_noise > 0.0 {
            let sigma = self.td3.policy_noise;
            for e in self.batch.noise.iter_mut() {
                let z: f64 = StandardNormal.sample(rng);
                *e = (sigma * z) as f32;
            }
        }
        // Critic step: y = r + gamma (1 - d) min_i Q-_i(s', u'); minimise sum_i MSE(Q_i, y).
        let loss = critic_loss(
            &mut self.nets,
            &self.batch,
            self.p.gamma,
            self.td3.noise_clip,
        );
        self.progress.check_finite("critic loss", loss)?;
        let q1 = self.nets.critics[0].output();
        self.last_q = Some(q1.sum() / q1.len().max(1) as f32);
        for (c, adam) in self
            .nets
            .critics
            .iter_mut()
            .zip(self.critic_adams.iter_mut())
        {
            self.progress.adam_step(adam, c, "critic gradient")?;
        }
        self.progress.updates += 1;
        let updates = self.progress.updates;
        // Delayed policy update: every d critic updates, the actor ascends Q_1(s, pi(s))
        // and all targets move by Polyak averaging.
        if updates.is_multiple_of(self.td3.policy_delay) {
            let a = actor_loss(&mut self.nets, &self.batch);
            self.progress.check_finite("actor loss", a)?;
            self.last_actor_loss = a;
            if X::KIND == AgentKind::Ddpg {
                for l in self.nets.actor.linears_mut() {
                    crate::planted::ddpg_actor_gradient(l.gw.iter_mut().chain(l.gb.iter_mut()));
                }
            }
            self.progress.adam_step(
                &mut self.actor_adam,
                &mut self.nets.actor,
                "actor gradient",
            )?;
            let tau = match X::KIND {
                AgentKind::Td3 => crate::planted::td3_target_rate(self.p.tau as f32),
                _ => self.p.tau as f32,
            };
            soft_update(&mut self.nets.actor_target, &self.nets.actor, tau);
            for (t, c) in self
                .nets
                .critic_targets
                .iter_mut()
                .zip(self.nets.critics.iter())
            {
                soft_update(t, c, tau);
            }
        }
        Ok(loss)
    }

    fn end_episode(&mut self, episode: usize) {
        self.progress.episodes = episode + 1;
    }

    fn exploration(&self) -> f64 {
        // 1.0 while actions are uniformly random (the start steps), then the noise sigma.
        if self.progress.env_steps < self.p.start_steps {
            1.0
        } else {
            self.p.exploration_noise
        }
    }

    fn mean_q(&self) -> Option<f32> {
        self.last_q
    }

    fn episodes_trained(&self) -> usize {
        self.progress.episodes
    }

    fn save(&self, path: &Path) -> Result<(), AgentError> {
        let layout = "w is in x out; actions normalised to [-1, 1]; critic input [s, u]";
        save_weights(
            path,
            X::KIND,
            &self.named(),
            &[("layout", layout.to_string())],
        )
    }

    fn load(&mut self, path: &Path) -> Result<(), AgentError> {
        let progress = self.progress;
        load_weights(path, X::KIND, self.named_mut(), &progress)
    }

    fn save_state(&self) -> Result<Vec<u8>, AgentError> {
        let mut t = Vec::new();
        io::collect("actor", &self.nets.actor, &mut t);
        io::collect("actor_target", &self.nets.actor_target, &mut t);
        self.actor_adam.collect("actor_adam", &mut t);
        let mut m = StateMeta::new(X::KIND);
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
        m.put_f64("last_actor_loss", self.last_actor_loss as f64);
        Ok(io::to_bytes::<f32>(Path::new("agent state"), &t, m.0)?)
    }

    fn load_state(&mut self, path: &Path, bytes: &[u8]) -> Result<(), AgentError> {
        let meta = check_kind(path, bytes, X::KIND)?;
        let st = io::parse(path, bytes)?;
        io::load_into(path, &st, "actor", &mut self.nets.actor)?;
        io::load_into(path, &st, "actor_target", &mut self.nets.actor_target)?;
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
        self.last_actor_loss = meta.f64("last_actor_loss")? as f32;
        Ok(())
    }

    fn replay(&self) -> &ReplayBuffer {
        &self.buffer
    }

    fn replay_mut(&mut self) -> &mut ReplayBuffer {
        &mut self.buffer
    }
}
