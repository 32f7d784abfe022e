//! DDPG/TD3 networks and losses: a tanh actor and one or two critics Q(s, u), with their
//! targets. Actions inside the networks and the buffer are normalised to [-1, 1]
//! (`u = (a - mid) / half`), so the actor's tanh output is the action without a scale,
//! and noise fractions of the half range are plain numbers.

use crate::agent::replay::Transitions;
use crate::nn::{Activation, Mlp, Network, Scalar};
use ndarray::{s, Array1, Array2, ArrayView2};
use rand_chacha::ChaCha8Rng;

/// Actor, critics and their targets.
#[derive(Debug, Clone)]
pub struct ActorCriticNets<F> {
    /// pi(s) in [-1, 1]^m (tanh output).
    pub actor: Mlp<F>,
    /// pi-.
    pub actor_target: Mlp<F>,
    /// Q_1 (and Q_2 for TD3) of [s, u].
    pub critics: Vec<Mlp<F>>,
    /// Q-_1 (and Q-_2).
    pub critic_targets: Vec<Mlp<F>>,
    obs_dim: usize,
    action_dim: usize,
    q_next: Array1<F>,
    y: Array1<F>,
}

impl<F: Scalar> ActorCriticNets<F> {
    /// Fresh networks (targets equal to the online ones) with buffers for `batch` rows.
    pub fn new(
        obs_dim: usize,
        action_dim: usize,
        actor_hidden: &[usize],
        critic_hidden: &[usize],
        twin: bool,
        batch: usize,
        rng: &mut ChaCha8Rng,
    ) -> ActorCriticNets<F> {
        let mut a = vec![obs_dim];
        a.extend(actor_hidden);
        a.push(action_dim);
        let mut c = vec![obs_dim + action_dim];
        c.extend(critic_hidden);
        c.push(1);
        let actor = Mlp::new(&a, Activation::Relu, Activation::Tanh, batch, rng);
        let critics: Vec<Mlp<F>> = (0..if twin { 2 } else { 1 })
            .map(|_| Mlp::new(&c, Activation::Relu, Activation::Identity, batch, rng))
            .collect();
        ActorCriticNets {
            actor_target: actor.clone(),
            actor,
            critic_targets: critics.clone(),
            critics,
            obs_dim,
            action_dim,
            q_next: Array1::zeros(batch),
            y: Array1::zeros(batch),
        }
    }

    /// Converts to another float type (gradient checks).
    pub fn cast<G: Scalar>(&self, batch: usize) -> ActorCriticNets<G> {
        ActorCriticNets {
            actor: self.actor.cast(batch),
            actor_target: self.actor_target.cast(batch),
            critics: self.critics.iter().map(|c| c.cast(batch)).collect(),
            critic_targets: self.critic_targets.iter().map(|c| c.cast(batch)).collect(),
            obs_dim: self.obs_dim,
            action_dim: self.action_dim,
            q_next: Array1::zeros(batch),
            y: Array1::zeros(batch),
        }
    }

    /// FLOPs of one forward of the actor and of one critic over `batch` rows.
    pub fn forward_flops(&self, batch: usize) -> (u64, u64) {
        (
            self.actor.forward_flops(batch),
            self.critics[0].forward_flops(batch),
        )
    }

    /// Greedy normalised action pi(s) for one observation, into `u`.
    pub fn policy(&mut self, obs: &[F], u: &mut [F]) {
        for (d, &x) in self.actor.input_mut(1).iter_mut().zip(obs) {
            *d = x;
        }
        let out = self.actor.forward(1);
        for (d, &x) in u.iter_mut().zip(out.iter()) {
            *d = x;
        }
    }
}

/// A minibatch: s, u (normalised action), r, termination flag, s', and the target policy
/// smoothing noise already drawn (so the loss is a deterministic function).
#[derive(Debug, Clone)]
pub struct AcBatch<F> {
    /// Observations, rewards, terminations (1 = no bootstrap), next observations.
    pub tr: Transitions<F>,
    /// Normalised actions.
    pub action: Array2<F>,
    /// Unclipped N(0, policy_noise^2) draws (zeros for DDPG).
    pub noise: Array2<F>,
}

impl<F: Scalar> AcBatch<F> {
    /// Zeroed buffers.
    pub fn zeros(batch: usize, obs_dim: usize, action_dim: usize) -> AcBatch<F> {
        AcBatch {
            tr: Transitions::zeros(batch, obs_dim),
            action: Array2::zeros((batch, action_dim)),
            noise: Array2::zeros((batch, action_dim)),
        }
    }
}

/// Writes `[obs | u]` into the first `obs.nrows()` rows of `critic`'s input (the
/// critics of DDPG, TD3 and SAC read the state and the action side by side).
pub(crate) fn write_sa<F: Scalar>(
    critic: &mut Mlp<F>,
    obs: &ArrayView2<F>,
    u: &ArrayView2<F>,
    obs_dim: usize,
) {
    let b = obs.nrows();
    let mut x = critic.input_mut(b);
    x.slice_mut(s![.., ..obs_dim]).assign(obs);
    x.slice_mut(s![.., obs_dim..]).assign(u);
}

/// Critic loss of TD3 (and DDPG with one critic and zero noise), gradients left in each
/// critic's layers. Returns the summed MSE of the critics (TD3.py:
/// `mse(Q1, y) + mse(Q2, y)`), with
/// - target policy smoothing: `u' = clip(pi-(s') + clip(eps, -c, c), -1, 1)`,
/// - clipped double Q: `y = r + gamma (1 - term) min_i Q-_i(s', u')` (DDPG: Q-_1 alone).
pub fn critic_loss<F: Scalar>(
    nets: &mut ActorCriticNets<F>,
    batch: &AcBatch<F>,
    gamma: f64,
    noise_clip: f64,
) -> F {
    let b = batch.tr.obs.nrows();
    let od = nets.obs_dim;
    let c = F::of(noise_clip);
    let one = F::one();
    let u_next = {
        nets.actor_target.input_mut(b).assign(&batch.tr.next_obs);
        nets.actor_target.forward(b);
        nets.actor_target.output()
    };
    for t in nets.critic_targets.iter_mut() {
        let mut x = t.input_mut(b);
        x.slice_mut(s![.., ..od]).assign(&batch.tr.next_obs);
        ndarray::Zip::from(x.slice_mut(s![.., od..]))
            .and(&u_next)
            .and(&batch.noise)
            .for_each(|x, &u, &e| *x = (u + e.max(-c).min(c)).max(-one).min(one));
    }
    nets.q_next.fill(F::infinity());
    for t in nets.critic_targets.iter_mut() {
        let q = t.forward(b);
        ndarray::Zip::from(&mut nets.q_next)
            .and(q.column(0))
            .for_each(|m, &q| *m = m.min(q));
    }
    let g = F::of(gamma);
    ndarray::Zip::from(&mut nets.y)
        .and(&nets.q_next)
        .and(&batch.tr.reward)
        .and(&batch.tr.terminated)
        .for_each(|y, &q, &r, &d| *y = r + g * (one - d) * q);
    let inv_b = one / F::of(b as f64);
    let mut total = F::zero();
    for critic in nets.critics.iter_mut() {
        write_sa(critic, &batch.tr.obs.view(), &batch.action.view(), od);
        critic.forward(b);
        let (q, mut dq) = critic.output_and_grad_mut(b);
        for i in 0..b {
            let e = q[[i, 0]] - nets.y[i];
            total = total + e * e * inv_b;
            dq[[i, 0]] = (e + e) * inv_b;
        }
        critic.backward(b, true, false);
    }
    total
}

/// Actor loss `-mean_i Q_1(s_i, pi(s_i))` (deterministic policy gradient), gradient left
/// in the actor's layers; the critic's parameter gradients are not touched.
pub fn actor_loss<F: Scalar>(nets: &mut ActorCriticNets<F>, batch: &AcBatch<F>) -> F {
    let b = batch.tr.obs.nrows();
    let od = nets.obs_dim;
    nets.actor.input_mut(b).assign(&batch.tr.obs);
    let u = nets.actor.forward(b);
    let critic = &mut nets.critics[0];
    write_sa(critic, &batch.tr.obs.view(), &u, od);
    let q = critic.forward(b);
    let inv_b = F::one() / F::of(b as f64);
    let loss = -q.sum() * inv_b;
    critic.output_grad_mut(b).fill(-inv_b);
    critic.backward(b, false, true);
    let dx = critic.input_grad(b);
    nets.actor
        .output_grad_mut(b)
        .assign(&dx.slice(s![.., od..]));
    nets.actor.backward(b, true, false);
    loss
}

impl<F: Scalar> ActorCriticNets<F> {
    /// Number of critic networks.
    pub fn num_critics(&self) -> usize {
        self.critics.len()
    }

    /// All trainable scalars of the actor and the critics.
    pub fn num_params(&self) -> usize {
        self.actor.num_params() + self.critics.iter().map(|c| c.num_params()).sum::<usize>()
    }
}
