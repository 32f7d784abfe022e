//! SAC's networks and losses, generic over [`Scalar`] so that `tests/gradients.rs` checks
//! every gradient against finite differences in f64.
//!
//! Actions inside the networks and the buffer are normalised to [-1, 1]
//! (`u = (a - mid) / half`), as SB3 stores them. The policy is SB3's
//! `SquashedDiagGaussianDistribution`: the actor's last layer gives the mean `mu` and the
//! log standard deviation `ls` (one linear layer of `2 |A|` outputs is SB3's two heads
//! side by side), `ls` clamped to `[LOG_STD_MIN, LOG_STD_MAX]`, a reparameterised sample
//! `x = mu + exp(ls) eps` with `eps ~ N(0, 1)` drawn by the caller, `u = tanh(x)`, and
//!
//! `log pi(a|s) = sum_d [N(x_d; mu_d, sigma_d) - ln(1 - u_d^2 + 1e-6)] - sum_d ln half_d`
//!
//! (the tanh correction of the paper's Appendix C with SB3's epsilon, and the rescale to
//! the env's bounds, CleanRL's `log(action_scale)`; on a [-1, 1] box the last term is 0).

use crate::agent::actor_critic::net::write_sa;
use crate::agent::replay::Transitions;
use crate::nn::{Activation, Mlp, Network, Scalar};
use ndarray::{s, Array1, Array2, ArrayView2};
use rand_chacha::ChaCha8Rng;

/// Lower clamp of the log standard deviation (SB3 `sac/policies.py`: `LOG_STD_MIN = -20`).
pub const LOG_STD_MIN: f64 = -20.0;
/// Upper clamp (SB3 and CleanRL: `LOG_STD_MAX = 2`).
pub const LOG_STD_MAX: f64 = 2.0;
/// The epsilon inside the tanh correction's logarithm (SB3's `1e-6`).
pub const TANH_EPS: f64 = 1e-6;

/// Actor, twin critics and the critics' Polyak targets (SAC has no actor target).
#[derive(Debug, Clone)]
pub struct SacNets<F> {
    /// `s -> [mu, ls]` (2 |A| outputs, no output activation).
    pub actor: Mlp<F>,
    /// Q_1, Q_2 of `[s, u]`.
    pub critics: Vec<Mlp<F>>,
    /// Q-_1, Q-_2.
    pub critic_targets: Vec<Mlp<F>>,
    obs_dim: usize,
    action_dim: usize,
    /// `sum_d ln half_d`: the log-determinant of the rescale to the env's bounds.
    log_scale: F,
    /// The squashed sample of the last [`SacNets::sample`] (batch x |A|).
    pub u: Array2<F>,
    /// Its log-probability per row.
    pub logp: Array1<F>,
    q_a: Array1<F>,
    q_b: Array1<F>,
    y: Array1<F>,
    /// Mean over the minibatch of Q_1(s, a) of the last critic loss.
    pub q1_mean: F,
    /// Mean of the last actor loss's `exp(ls)` over the minibatch and dimensions.
    pub std_mean: F,
}

impl<F: Scalar> SacNets<F> {
    /// Fresh networks (targets equal to the online critics) with buffers for `batch`
    /// rows; `half` is the half range of each action dimension.
    pub fn new(
        obs_dim: usize,
        half: &[f64],
        actor_hidden: &[usize],
        critic_hidden: &[usize],
        batch: usize,
        rng: &mut ChaCha8Rng,
    ) -> SacNets<F> {
        let m = half.len();
        let mut a = vec![obs_dim];
        a.extend(actor_hidden);
        a.push(2 * m);
        let mut c = vec![obs_dim + m];
        c.extend(critic_hidden);
        c.push(1);
        let actor = Mlp::new(&a, Activation::Relu, Activation::Identity, batch, rng);
        let critics: Vec<Mlp<F>> = (0..2)
            .map(|_| Mlp::new(&c, Activation::Relu, Activation::Identity, batch, rng))
            .collect();
        SacNets {
            actor,
            critic_targets: critics.clone(),
            critics,
            obs_dim,
            action_dim: m,
            log_scale: F::of(half.iter().map(|h| h.ln()).sum()),
            u: Array2::zeros((batch, m)),
            logp: Array1::zeros(batch),
            q_a: Array1::zeros(batch),
            q_b: Array1::zeros(batch),
            y: Array1::zeros(batch),
            q1_mean: F::zero(),
            std_mean: F::zero(),
        }
    }

    /// Converts to another float type with buffers for `batch` rows (gradient checks).
    pub fn cast<G: Scalar>(&self, batch: usize) -> SacNets<G> {
        SacNets {
            actor: self.actor.cast(batch),
            critics: self.critics.iter().map(|c| c.cast(batch)).collect(),
            critic_targets: self.critic_targets.iter().map(|c| c.cast(batch)).collect(),
            obs_dim: self.obs_dim,
            action_dim: self.action_dim,
            log_scale: G::of(self.log_scale.f64()),
            u: Array2::zeros((batch, self.action_dim)),
            logp: Array1::zeros(batch),
            q_a: Array1::zeros(batch),
            q_b: Array1::zeros(batch),
            y: Array1::zeros(batch),
            q1_mean: G::zero(),
            std_mean: G::zero(),
        }
    }

    /// Action dimensions.
    pub fn action_dim(&self) -> usize {
        self.action_dim
    }

    /// All trainable scalars of the actor and the critics.
    pub fn num_params(&self) -> usize {
        self.actor.num_params() + self.critics.iter().map(|c| c.num_params()).sum::<usize>()
    }

    /// FLOPs of one forward of the actor and of one critic over `batch` rows.
    pub fn forward_flops(&self, batch: usize) -> (u64, u64) {
        (
            self.actor.forward_flops(batch),
            self.critics[0].forward_flops(batch),
        )
    }

    /// The actor's forward over one observation: `(mu, ls)` per dimension are columns
    /// `d` and `|A| + d` of the returned row, `ls` not yet clamped.
    pub fn actor_row(&mut self, obs: &[F]) -> ArrayView2<'_, F> {
        for (d, &x) in self.actor.input_mut(1).iter_mut().zip(obs) {
            *d = x;
        }
        self.actor.forward(1)
    }

    /// Actor forward over `obs` (b rows) and the squashed samples with noise `eps`: `u`
    /// and `logp` of the first b rows are left in [`SacNets::u`] and [`SacNets::logp`].
    pub fn sample(&mut self, obs: &ArrayView2<F>, eps: &ArrayView2<F>) {
        let b = obs.nrows();
        let m = self.action_dim;
        self.actor.input_mut(b).assign(obs);
        let out = self.actor.forward(b);
        let half_ln_2pi = F::of(0.5 * (2.0 * std::f64::consts::PI).ln());
        let (lo, hi) = (F::of(LOG_STD_MIN), F::of(LOG_STD_MAX));
        let (one, half, teps) = (F::one(), F::of(0.5), F::of(TANH_EPS));
        let mut std_sum = F::zero();
        for i in 0..b {
            let mut lp = -self.log_scale;
            for d in 0..m {
                let mu = out[[i, d]];
                let ls = out[[i, m + d]].max(lo).min(hi);
                let e = eps[[i, d]];
                let sigma = ls.exp();
                let u = (mu + sigma * e).tanh();
                self.u[[i, d]] = u;
                std_sum = std_sum + sigma;
                lp = lp - half * e * e - ls - half_ln_2pi - (one - u * u + teps).ln();
            }
            self.logp[i] = lp;
        }
        self.std_mean = std_sum / F::of((b * m).max(1) as f64);
    }
}

/// A minibatch: s, u (normalised stored action), r, termination flag, s', and the
/// standard normal draws of the reparameterised samples at s and at s' (drawn by the
/// caller, so every loss is a deterministic function).
#[derive(Debug, Clone)]
pub struct SacBatch<F> {
    /// Observations, rewards, terminations (1 = no bootstrap), next observations.
    pub tr: Transitions<F>,
    /// Normalised actions.
    pub action: Array2<F>,
    /// `eps` of the policy's sample at s (actor and temperature losses).
    pub noise: Array2<F>,
    /// `eps` of the policy's sample at s' (the soft target).
    pub next_noise: Array2<F>,
}

impl<F: Scalar> SacBatch<F> {
    /// Zeroed buffers.
    pub fn zeros(batch: usize, obs_dim: usize, action_dim: usize) -> SacBatch<F> {
        SacBatch {
            tr: Transitions::zeros(batch, obs_dim),
            action: Array2::zeros((batch, action_dim)),
            noise: Array2::zeros((batch, action_dim)),
            next_noise: Array2::zeros((batch, action_dim)),
        }
    }
}

/// Critic loss of SAC (SB3 `sac.py`), gradients left in each critic's layers:
/// `u' ~ pi(.|s')` with `batch.next_noise`,
/// `y = r + gamma (1 - term) (min_i Q-_i(s', u') - alpha log pi(u'|s'))`,
/// `L = 1/2 sum_i mean_b (Q_i(s, a) - y)^2` (SB3's `0.5 * sum(mse)`).
pub fn critic_loss<F: Scalar>(
    nets: &mut SacNets<F>,
    batch: &SacBatch<F>,
    gamma: f64,
    alpha: F,
) -> F {
    let b = batch.tr.obs.nrows();
    let od = nets.obs_dim;
    nets.sample(&batch.tr.next_obs.view(), &batch.next_noise.view());
    let one = F::one();
    for (k, t) in nets.critic_targets.iter_mut().enumerate() {
        write_sa(t, &batch.tr.next_obs.view(), &nets.u.slice(s![..b, ..]), od);
        let q = t.forward(b);
        let dst = if k == 0 { &mut nets.q_a } else { &mut nets.q_b };
        dst.slice_mut(s![..b]).assign(&q.column(0));
    }
    let g = F::of(gamma);
    for i in 0..b {
        let soft = nets.q_a[i].min(nets.q_b[i]) - alpha * nets.logp[i];
        nets.y[i] = batch.tr.reward[i] + g * (one - batch.tr.terminated[i]) * soft;
    }
    let inv_b = one / F::of(b as f64);
    let half = F::of(0.5);
    let mut total = F::zero();
    for (k, critic) in nets.critics.iter_mut().enumerate() {
        write_sa(critic, &batch.tr.obs.view(), &batch.action.view(), od);
        critic.forward(b);
        let (q, mut dq) = critic.output_and_grad_mut(b);
        let mut q_sum = F::zero();
        for i in 0..b {
            let e = q[[i, 0]] - nets.y[i];
            q_sum = q_sum + q[[i, 0]];
            total = total + half * e * e * inv_b;
            dq[[i, 0]] = e * inv_b;
        }
        if k == 0 {
            nets.q1_mean = q_sum * inv_b;
        }
        critic.backward(b, true, false);
    }
    total
}

/// Actor loss `mean_b (alpha log pi(u|s) - min_i Q_i(s, u))`, `u = tanh(mu + sigma eps)`
/// with `batch.noise`, its gradient through the reparameterisation, the tanh correction
/// and the clamp of `ls` left in the actor's layers; the critics' parameter gradients are
/// not touched. `log pi` of the samples stays in [`SacNets::logp`] for [`alpha_loss`].
pub fn actor_loss<F: Scalar>(nets: &mut SacNets<F>, batch: &SacBatch<F>, alpha: F) -> F {
    let b = batch.tr.obs.nrows();
    let (od, m) = (nets.obs_dim, nets.action_dim);
    nets.sample(&batch.tr.obs.view(), &batch.noise.view());
    let one = F::one();
    let inv_b = one / F::of(b as f64);
    for (k, critic) in nets.critics.iter_mut().enumerate() {
        write_sa(critic, &batch.tr.obs.view(), &nets.u.slice(s![..b, ..]), od);
        let q = critic.forward(b);
        let dst = if k == 0 { &mut nets.q_a } else { &mut nets.q_b };
        dst.slice_mut(s![..b]).assign(&q.column(0));
    }
    let mut loss = F::zero();
    for i in 0..b {
        loss = loss + (alpha * nets.logp[i] - nets.q_a[i].min(nets.q_b[i])) * inv_b;
    }
    // dL/dQ_k = -1/B on the rows where Q_k is the minimum (Q_1 on ties, as torch.min).
    for (k, critic) in nets.critics.iter_mut().enumerate() {
        let mut dq = critic.output_grad_mut(b);
        for i in 0..b {
            let first = nets.q_a[i] <= nets.q_b[i];
            dq[[i, 0]] = if first == (k == 0) { -inv_b } else { F::zero() };
        }
        critic.backward(b, false, true);
    }
    let (lo, hi) = (F::of(LOG_STD_MIN), F::of(LOG_STD_MAX));
    let teps = F::of(TANH_EPS);
    let two = one + one;
    let (c1, c2) = (&nets.critics[0], &nets.critics[1]);
    let (d1, d2) = (c1.input_grad(b), c2.input_grad(b));
    let (out, mut g) = nets.actor.output_and_grad_mut(b);
    let a = alpha * inv_b;
    for i in 0..b {
        for d in 0..m {
            let u = nets.u[[i, d]];
            let raw = out[[i, m + d]];
            let ls = raw.max(lo).min(hi);
            let du = d1[[i, od + d]] + d2[[i, od + d]];
            let sq = one - u * u;
            // d log pi / dx = 2 u (1 - u^2) / (1 - u^2 + eps); dx/dmu = 1, dx/dls = sigma eps.
            let dx = du * sq + a * two * u * sq / (sq + teps);
            g[[i, d]] = dx;
            let inside = raw >= lo && raw <= hi;
            g[[i, m + d]] = if inside {
                dx * ls.exp() * batch.noise[[i, d]] - a
            } else {
                F::zero()
            };
        }
    }
    nets.actor.backward(b, true, false);
    loss
}

/// The temperature's loss and its gradient in `log_alpha` (SB3: `-(log_alpha * (log_pi +
/// target_entropy).detach()).mean()`), from the log-probabilities of the last
/// [`actor_loss`] over `b` rows.
pub fn alpha_loss<F: Scalar>(
    nets: &SacNets<F>,
    b: usize,
    log_alpha: F,
    target_entropy: F,
) -> (F, F) {
    let inv_b = F::one() / F::of(b as f64);
    let mut g = F::zero();
    for i in 0..b {
        g = g - (nets.logp[i] + target_entropy) * inv_b;
    }
    (log_alpha * g, g)
}
