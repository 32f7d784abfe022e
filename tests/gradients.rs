//! Finite-difference gradient checks, in f64, of every layer and of each agent's full
//! loss, plus a deliberately broken backward that the check must reject.
//!
//! Central differences with h = 1e-6 in f64 have truncation error ~h^2 and round-off
//! ~1e-16/h = 1e-10, so analytic and numeric gradients agree to ~1e-8; the tolerance
//! `1e-6 + 1e-5 |g|` leaves margin yet rejects any real bug (a missing term is O(|g|)).
//! ReLU kinks and ABQ's max over branches are non-differentiable points: with random
//! inputs the chance that a +-1e-6 perturbation crosses one is negligible.

use abq_bench::agent::actor_critic::net::{actor_loss, critic_loss, AcBatch, ActorCriticNets};
use abq_bench::agent::branching::net::{
    td_loss, Aggregation, BranchBatch, BranchingNet, BranchingShape, TargetMode, TdLossParams,
    TdScratch,
};
use abq_bench::agent::decqn::{decqn_loss, decqn_net, DecqnBatch, DecqnScratch};
use abq_bench::agent::sac::net::{
    actor_loss as sac_actor_loss, alpha_loss, critic_loss as sac_critic_loss, SacBatch, SacNets,
};
use abq_bench::nn::loss::LossKind;
use abq_bench::nn::{Activation, Mlp, Network};
use ndarray::{Array2, Zip};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const H: f64 = 1e-6;

fn rand2(rng: &mut ChaCha8Rng, r: usize, c: usize) -> Array2<f64> {
    Array2::from_shape_simple_fn((r, c), || rng.gen_range(-1.0..1.0))
}

/// The analytic gradients stored in `net`'s layers, flattened in visit order.
fn analytic<N: Network<f64>>(net: &N) -> Vec<f64> {
    net.linears()
        .flat_map(|l| l.gw.iter().chain(l.gb.iter()).copied().collect::<Vec<_>>())
        .collect()
}

/// Central differences of `loss` w.r.t. every parameter of the network `sel(obj)`.
fn numeric<T, N: Network<f64>>(
    obj: &mut T,
    sel: impl Fn(&mut T) -> &mut N,
    loss: impl Fn(&mut T) -> f64,
) -> Vec<f64> {
    let sizes: Vec<(usize, usize)> = sel(obj).linears().map(|l| (l.w.len(), l.b.len())).collect();
    let mut out = Vec::new();
    for (li, &(nw, nb)) in sizes.iter().enumerate() {
        for k in 0..nw + nb {
            let poke = |obj: &mut T, delta: f64| {
                let lin = sel(obj).linears_mut().nth(li).expect("layer");
                let p = if k < nw {
                    &mut lin.w.as_slice_mut().expect("contiguous")[k]
                } else {
                    &mut lin.b.as_slice_mut().expect("contiguous")[k - nw]
                };
                *p += delta;
            };
            poke(obj, H);
            let lp = loss(obj);
            poke(obj, -2.0 * H);
            let lm = loss(obj);
            poke(obj, H);
            out.push((lp - lm) / (2.0 * H));
        }
    }
    out
}

/// Ok if every component agrees within `1e-6 + 1e-5 |g|`; Err names the worst one.
fn compare(what: &str, analytic: &[f64], numeric: &[f64]) -> Result<(), String> {
    assert_eq!(analytic.len(), numeric.len(), "{what}: gradient lengths");
    assert!(
        numeric.iter().any(|g| g.abs() > 1e-4),
        "{what}: the loss does not depend on the parameters"
    );
    let mut worst = (0usize, 0.0f64);
    for (i, (a, n)) in analytic.iter().zip(numeric).enumerate() {
        let excess = (a - n).abs() - (1e-6 + 1e-5 * a.abs().max(n.abs()));
        if excess > worst.1 {
            worst = (i, excess);
        }
    }
    if worst.1 > 0.0 {
        let i = worst.0;
        Err(format!(
            "{what}: parameter {i}: analytic {} vs numeric {}",
            analytic[i], numeric[i]
        ))
    } else {
        Ok(())
    }
}

/// Loss `sum(C * mlp(X))` for a fixed random `C`: its output gradient is `C`.
struct LinearProbe {
    mlp: Mlp<f64>,
    x: Array2<f64>,
    c: Array2<f64>,
}

impl LinearProbe {
    fn new(sizes: &[usize], hidden: Activation, out: Activation, seed: u64) -> LinearProbe {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mlp = Mlp::new(sizes, hidden, out, 7, &mut rng);
        let x = rand2(&mut rng, 7, sizes[0]) * 2.0;
        let c = rand2(&mut rng, 7, sizes[sizes.len() - 1]);
        LinearProbe { mlp, x, c }
    }
    fn loss(&mut self) -> f64 {
        let y = self.mlp.forward_from(&self.x.view());
        (&y * &self.c).sum()
    }
    fn backward(&mut self) {
        self.loss();
        let c = self.c.clone();
        self.mlp.output_grad_mut(7).assign(&c);
        self.mlp.backward(7, true, true);
    }
}

#[test]
fn every_layer_type_and_the_input_gradient_match_finite_differences() {
    for (name, act) in [
        ("linear", Activation::Identity),
        ("relu", Activation::Relu),
        ("tanh", Activation::Tanh),
    ] {
        let mut p = LinearProbe::new(&[5, 4], act, act, 1);
        p.backward();
        let a = analytic(&p.mlp);
        let n = numeric(&mut p, |p| &mut p.mlp, |p| p.loss());
        compare(name, &a, &n).unwrap();
        // Input gradient, by perturbing the input.
        let dx = p.mlp.input_grad(7).to_owned();
        let mut ndx = Array2::zeros(dx.dim());
        for i in 0..7 {
            for j in 0..5 {
                p.x[[i, j]] += H;
                let lp = p.loss();
                p.x[[i, j]] -= 2.0 * H;
                let lm = p.loss();
                p.x[[i, j]] += H;
                ndx[[i, j]] = (lp - lm) / (2.0 * H);
            }
        }
        compare(
            &format!("{name} input"),
            dx.as_slice().unwrap(),
            ndx.as_slice().unwrap(),
        )
        .unwrap();
    }
    let mut deep = LinearProbe::new(&[6, 9, 8, 3], Activation::Relu, Activation::Tanh, 2);
    deep.backward();
    let a = analytic(&deep.mlp);
    compare("mlp", &a, &numeric(&mut deep, |p| &mut p.mlp, |p| p.loss())).unwrap();
}

/// A wrong ReLU backward (the mask forgotten: gw = x^T dy as for a linear layer), as a
/// test helper: the check must reject it.
fn broken_relu_gradients(p: &LinearProbe) -> Vec<f64> {
    let gw = p.x.t().dot(&p.c);
    let gb = p.c.sum_axis(ndarray::Axis(0));
    gw.iter().chain(gb.iter()).copied().collect()
}

#[test]
fn the_check_rejects_a_broken_backward() {
    let mut p = LinearProbe::new(&[5, 4], Activation::Relu, Activation::Relu, 3);
    let n = numeric(&mut p, |p| &mut p.mlp, |p| p.loss());
    let broken = broken_relu_gradients(&p);
    let err = compare("broken relu", &broken, &n)
        .expect_err("a backward without the ReLU mask must fail");
    assert!(err.contains("broken relu"));
    // ...while the real backward passes on the very same probe.
    p.backward();
    compare("relu", &analytic(&p.mlp), &n).unwrap();
}

fn shape() -> BranchingShape {
    BranchingShape {
        obs_dim: 5,
        trunk: vec![8, 7],
        value_hidden: 4,
        branch_hidden: 3,
        branches: 3,
        bins: 4,
    }
}

/// Loss `sum(C * Q(X))`: checks the aggregation's backward for every (branch, bin).
#[test]
fn branching_aggregations_match_finite_differences() {
    for agg in [Aggregation::Bdq, Aggregation::Abq] {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let net = BranchingNet::<f64>::new(&shape(), agg, 6, &mut rng);
        let x = rand2(&mut rng, 6, 5) * 10.0;
        let c = rand2(&mut rng, 6, 12);
        let mut st = (net, x, c);
        let loss = |st: &mut (BranchingNet<f64>, Array2<f64>, Array2<f64>)| {
            st.0.input_mut(6).assign(&st.1);
            st.0.forward(6);
            (&st.0.q() * &st.2).sum()
        };
        loss(&mut st);
        if agg == Aggregation::Abq {
            // The max must pick different branches across rows, or the test is weak.
            let b = st.0.baseline_branch().to_vec();
            assert!(
                b.iter().any(|&d| d != b[0]),
                "baseline branch is the same in every row: {b:?}"
            );
        }
        let c = st.2.clone();
        st.0.q_grad_mut(6).assign(&c);
        st.0.backward(6, 1.0);
        let a = analytic(&st.0);
        let n = numeric(&mut st, |s| &mut s.0, loss);
        compare(&format!("{agg:?} aggregation"), &a, &n).unwrap();
    }
}

struct TdCase {
    online: BranchingNet<f64>,
    target: BranchingNet<f64>,
    batch: BranchBatch<f64>,
    scratch: TdScratch<f64>,
    p: TdLossParams,
}

impl TdCase {
    fn new(agg: Aggregation, mode: TargetMode, loss: LossKind, seed: u64) -> TdCase {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let b = 8;
        let s = shape();
        let online = BranchingNet::<f64>::new(&s, agg, 2 * b, &mut rng);
        let target = BranchingNet::<f64>::new(&s, agg, b, &mut rng);
        let mut batch = BranchBatch::zeros(b, s.obs_dim, s.branches);
        batch.tr.obs = rand2(&mut rng, b, s.obs_dim) * 2.0;
        batch.tr.next_obs = rand2(&mut rng, b, s.obs_dim) * 2.0;
        batch
            .bins
            .iter_mut()
            .for_each(|x| *x = rng.gen_range(0..s.bins) as u8);
        batch
            .tr
            .reward
            .iter_mut()
            .for_each(|r| *r = rng.gen_range(-2.0..2.0));
        batch
            .tr
            .terminated
            .iter_mut()
            .enumerate()
            .for_each(|(i, d)| *d = (i % 3 == 0) as u8 as f64);
        TdCase {
            online,
            target,
            batch,
            scratch: TdScratch::new(b, s.branches),
            p: TdLossParams {
                gamma: 0.9,
                target_mode: mode,
                loss,
                trunk_scale: 1.0,
            },
        }
    }
    fn loss(&mut self) -> f64 {
        td_loss(
            &mut self.online,
            &mut self.target,
            &self.batch,
            &mut self.scratch,
            &self.p,
        )
    }
}

#[test]
fn branching_td_losses_match_finite_differences() {
    for agg in [Aggregation::Abq, Aggregation::Bdq] {
        for mode in [TargetMode::Mean, TargetMode::Independent] {
            for loss in [LossKind::SquaredError, LossKind::Huber] {
                let mut c = TdCase::new(agg, mode, loss, 5);
                c.loss();
                let a = analytic(&c.online);
                let n = numeric(&mut c, |c| &mut c.online, |c| c.loss());
                compare(&format!("{agg:?} {mode:?} {loss:?} TD loss"), &a, &n).unwrap();
            }
        }
    }
}

#[test]
fn trunk_scaling_scales_only_the_trunk_gradients() {
    let mut c = TdCase::new(
        Aggregation::Abq,
        TargetMode::Mean,
        LossKind::SquaredError,
        6,
    );
    c.loss();
    let full = analytic(&c.online);
    c.p.trunk_scale = 0.25;
    c.loss();
    let scaled = analytic(&c.online);
    let trunk: usize = c.online.body.layers[..2]
        .iter()
        .map(|l| l.w.len() + l.b.len())
        .sum();
    for (i, (f, s)) in full.iter().zip(&scaled).enumerate() {
        let expect = if i < trunk { 0.25 * f } else { *f };
        assert!(
            (s - expect).abs() <= 1e-12 * (1.0 + f.abs()),
            "param {i}: {s} vs {expect}"
        );
    }
}

#[test]
fn td_target_uses_double_q_and_no_bootstrap_on_termination() {
    // With gamma = 0 the loss is the regression to r alone, independent of the target net.
    let mut c = TdCase::new(
        Aggregation::Bdq,
        TargetMode::Independent,
        LossKind::SquaredError,
        7,
    );
    c.p.gamma = 0.0;
    let l0 = c.loss();
    c.target.value.b[0] += 100.0;
    assert_eq!(c.loss(), l0);
    // With gamma > 0, shifting the target's value by 100 moves only bootstrapped rows.
    c.p.gamma = 0.9;
    c.target.value.b[0] -= 100.0;
    let base = c.loss();
    for d in c.batch.tr.terminated.iter_mut() {
        *d = 1.0;
    }
    let all_terminal = c.loss();
    c.target.value.b[0] += 100.0;
    assert_eq!(c.loss(), all_terminal, "terminated rows must not bootstrap");
    assert_ne!(base, all_terminal);
}

#[test]
fn per_branch_targets_are_each_branchs_own_double_q_value() {
    // Eq. 7, written out from the nets' own forwards: y_id = r_i + gamma (1 - term_i)
    // Q-_d(s'_i, argmax_b Q_d(s'_i, b)), and the loss the mean of loss(Q_d(s_i, a_id) - y_id)
    // over rows and branches. (A target taken from another branch, or the mean's, fails.)
    for agg in [Aggregation::Abq, Aggregation::Bdq] {
        let mut c = TdCase::new(agg, TargetMode::Independent, LossKind::SquaredError, 11);
        let got = c.loss();
        let b = c.batch.tr.obs.nrows();
        let (n, bins) = (shape().branches, shape().bins);
        c.online.input_mut(b).assign(&c.batch.tr.next_obs);
        c.online.forward(b);
        let best: Vec<usize> = (0..b * n)
            .map(|k| {
                let (i, d) = (k / n, k % n);
                let q = &c.online.q_row(i)[d * bins..(d + 1) * bins];
                (0..bins).fold(0, |m, j| if q[j] > q[m] { j } else { m })
            })
            .collect();
        c.target.input_mut(b).assign(&c.batch.tr.next_obs);
        c.target.forward(b);
        c.online.input_mut(b).assign(&c.batch.tr.obs);
        c.online.forward(b);
        let mut want = 0.0;
        for i in 0..b {
            let boot = c.p.gamma * (1.0 - c.batch.tr.terminated[i]);
            for d in 0..n {
                let y = c.batch.tr.reward[i] + boot * c.target.q_row(i)[d * bins + best[i * n + d]];
                let q = c.online.q_row(i)[d * bins + c.batch.bins[i * n + d] as usize];
                want += LossKind::SquaredError.value_and_grad(q - y).0;
            }
        }
        want /= (b * n) as f64;
        assert!(
            (got - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{agg:?}: td_loss {got}, Eq. 7 by hand {want}"
        );
    }
}

struct AcCase {
    nets: ActorCriticNets<f64>,
    batch: AcBatch<f64>,
    noise_clip: f64,
}

impl AcCase {
    fn new(twin: bool, seed: u64) -> AcCase {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let (b, od, ad) = (8, 5, 3);
        let mut nets = ActorCriticNets::<f64>::new(od, ad, &[7, 6], &[9, 6], twin, b, &mut rng);
        // Distinct targets, as after training, so the min of the twins matters.
        for t in nets.critic_targets.iter_mut() {
            *t = Mlp::new(
                &[od + ad, 9, 6, 1],
                Activation::Relu,
                Activation::Identity,
                b,
                &mut rng,
            );
        }
        nets.actor_target = Mlp::new(
            &[od, 7, 6, ad],
            Activation::Relu,
            Activation::Tanh,
            b,
            &mut rng,
        );
        let mut batch = AcBatch::zeros(b, od, ad);
        batch.tr.obs = rand2(&mut rng, b, od) * 2.0;
        batch.tr.next_obs = rand2(&mut rng, b, od) * 2.0;
        batch.action = rand2(&mut rng, b, ad);
        batch
            .tr
            .reward
            .iter_mut()
            .for_each(|r| *r = rng.gen_range(-2.0..2.0));
        batch
            .tr
            .terminated
            .iter_mut()
            .enumerate()
            .for_each(|(i, d)| *d = (i % 4 == 0) as u8 as f64);
        if twin {
            batch.noise = rand2(&mut rng, b, ad) * 0.4;
        }
        AcCase {
            nets,
            batch,
            noise_clip: 0.5,
        }
    }
    fn critic(&mut self) -> f64 {
        critic_loss(&mut self.nets, &self.batch, 0.95, self.noise_clip)
    }
    fn actor(&mut self) -> f64 {
        actor_loss(&mut self.nets, &self.batch)
    }
}

#[test]
fn ddpg_and_td3_critic_losses_match_finite_differences() {
    for twin in [false, true] {
        let mut c = AcCase::new(twin, 8);
        c.critic();
        for k in 0..c.nets.num_critics() {
            let a = analytic(&c.nets.critics[k]);
            let n = numeric(&mut c, |c| &mut c.nets.critics[k], |c| c.critic());
            compare(&format!("critic {k} (twin {twin})"), &a, &n).unwrap();
        }
    }
}

#[test]
fn ddpg_and_td3_actor_losses_match_finite_differences() {
    for twin in [false, true] {
        let mut c = AcCase::new(twin, 9);
        c.actor();
        let a = analytic(&c.nets.actor);
        let n = numeric(&mut c, |c| &mut c.nets.actor, |c| c.actor());
        compare(&format!("actor (twin {twin})"), &a, &n).unwrap();
    }
}

#[test]
fn td3_target_is_the_clipped_double_q_with_clipped_smoothing_noise() {
    let mut c = AcCase::new(true, 10);
    let got = c.critic();
    // The same loss written out with plain ndarray operations.
    let (b, od) = (c.batch.tr.obs.nrows(), 5);
    let u = c
        .nets
        .actor_target
        .forward_from(&c.batch.tr.next_obs.view())
        .to_owned();
    let mut x = Array2::zeros((b, 8));
    x.slice_mut(ndarray::s![.., ..od])
        .assign(&c.batch.tr.next_obs);
    Zip::from(x.slice_mut(ndarray::s![.., od..]))
        .and(&u)
        .and(&c.batch.noise)
        .for_each(|x, &u, &e| *x = (u + e.clamp(-0.5, 0.5)).clamp(-1.0, 1.0));
    let q1 = c.nets.critic_targets[0]
        .forward_from(&x.view())
        .column(0)
        .to_owned();
    let q2 = c.nets.critic_targets[1]
        .forward_from(&x.view())
        .column(0)
        .to_owned();
    assert!(q1.iter().zip(&q2).any(|(a, b)| a < b) && q1.iter().zip(&q2).any(|(a, b)| a > b));
    let y: Vec<f64> = (0..b)
        .map(|i| c.batch.tr.reward[i] + 0.95 * (1.0 - c.batch.tr.terminated[i]) * q1[i].min(q2[i]))
        .collect();
    let mut sa = Array2::zeros((b, 8));
    sa.slice_mut(ndarray::s![.., ..od]).assign(&c.batch.tr.obs);
    sa.slice_mut(ndarray::s![.., od..]).assign(&c.batch.action);
    let mut expect = 0.0;
    for k in 0..2 {
        let q = c.nets.critics[k]
            .forward_from(&sa.view())
            .column(0)
            .to_owned();
        expect += (0..b).map(|i| (q[i] - y[i]).powi(2)).sum::<f64>() / b as f64;
    }
    assert!(
        (got - expect).abs() < 1e-12 * expect.abs().max(1.0),
        "{got} vs {expect}"
    );
}

/// A DecQN critic pair and a random minibatch: 3 dimensions of 4 bins, discounts of
/// 3-step, shorter and terminated transitions, uneven importance weights.
struct DecqnCase {
    online: Mlp<f64>,
    target: Mlp<f64>,
    batch: DecqnBatch<f64>,
    scratch: DecqnScratch<f64>,
    loss: LossKind,
}

const DECQN_BINS: usize = 4;

impl DecqnCase {
    fn new(loss: LossKind, seed: u64) -> DecqnCase {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let (b, od, dims) = (8, 5, 3);
        let online = decqn_net::<f64>(od, &[7, 6], dims, DECQN_BINS, 2 * b, &mut rng);
        let target = decqn_net::<f64>(od, &[7, 6], dims, DECQN_BINS, b, &mut rng);
        let mut batch = DecqnBatch::zeros(b, od, dims);
        batch.tr.obs = rand2(&mut rng, b, od) * 2.0;
        batch.tr.next_obs = rand2(&mut rng, b, od) * 2.0;
        batch
            .bins
            .iter_mut()
            .for_each(|x| *x = rng.gen_range(0..DECQN_BINS) as u8);
        batch
            .tr
            .reward
            .iter_mut()
            .for_each(|r| *r = rng.gen_range(-2.0..2.0));
        for (i, d) in batch.discount.iter_mut().enumerate() {
            *d = [0.9f64.powi(3), 0.0, 0.9, 0.81][i % 4];
        }
        batch
            .weight
            .iter_mut()
            .for_each(|w| *w = rng.gen_range(0.3..1.0));
        DecqnCase {
            online,
            target,
            batch,
            scratch: DecqnScratch::new(b, dims),
            loss,
        }
    }
    fn loss(&mut self) -> f64 {
        decqn_loss(
            &mut self.online,
            &mut self.target,
            &self.batch,
            &mut self.scratch,
            DECQN_BINS,
            self.loss,
        )
    }
}

#[test]
fn decqn_losses_match_finite_differences() {
    for loss in [LossKind::Huber, LossKind::SquaredError] {
        let mut c = DecqnCase::new(loss, 11);
        c.loss();
        let a = analytic(&c.online);
        let n = numeric(&mut c, |c| &mut c.online, |c| c.loss());
        compare(&format!("DecQN {loss:?} loss"), &a, &n).unwrap();
    }
}

#[test]
fn decqn_target_is_the_mean_over_dimensions_of_the_double_q_values() {
    // Written out from the nets' own forwards: a*_d = argmax_b Q_d(s', b) (online),
    // y = R + discount mean_d Q-_d(s', a*_d), td = y - mean_d Q_d(s, a_d), and the loss
    // the weighted mean of huber(td).
    let mut c = DecqnCase::new(LossKind::Huber, 12);
    let got = c.loss();
    let (b, dims) = (c.batch.weight.len(), 3);
    let q = c.online.forward_from(&c.batch.tr.obs.view()).to_owned();
    let qn = c
        .online
        .forward_from(&c.batch.tr.next_obs.view())
        .to_owned();
    let qt = c
        .target
        .forward_from(&c.batch.tr.next_obs.view())
        .to_owned();
    let mut expect = 0.0;
    for i in 0..b {
        let (mut q_sa, mut q_next) = (0.0, 0.0);
        for d in 0..dims {
            let cols = d * DECQN_BINS..(d + 1) * DECQN_BINS;
            let best = cols
                .clone()
                .max_by(|&x, &y| qn[[i, x]].partial_cmp(&qn[[i, y]]).unwrap())
                .unwrap();
            q_next += qt[[i, best]] / dims as f64;
            q_sa += q[[i, d * DECQN_BINS + c.batch.bins[i * dims + d] as usize]] / dims as f64;
        }
        let td = c.batch.tr.reward[i] + c.batch.discount[i] * q_next - q_sa;
        assert!((c.scratch.td[i] - td).abs() < 1e-12, "row {i}");
        let h = if td.abs() <= 1.0 {
            0.5 * td * td
        } else {
            td.abs() - 0.5
        };
        expect += c.batch.weight[i] * h / b as f64;
    }
    assert!((got - expect).abs() < 1e-12, "{got} vs {expect}");
    // Terminated rows (discount 0) do not see the target net.
    c.batch.discount.iter_mut().for_each(|d| *d = 0.0);
    let l0 = c.loss();
    c.target.layers[2].b.iter_mut().for_each(|x| *x += 100.0);
    assert_eq!(c.loss(), l0);
}

/// SAC's networks and a random minibatch: 3 action dimensions on a box of half ranges
/// 0.5, 1 and 2 (so the rescale's log-determinant is not 0), terminated rows, the
/// reparameterisation noise of both samples drawn, distinct critic targets, and one
/// dimension's log-std pushed above the clamp on some rows.
struct SacCase {
    nets: SacNets<f64>,
    batch: SacBatch<f64>,
    half: Vec<f64>,
    alpha: f64,
}

impl SacCase {
    /// `clamp`: put dimension 0's log-std at the lower clamp on about half the rows.
    fn new(seed: u64, clamp: bool) -> SacCase {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let (b, od, ad) = (8, 5, 3);
        let half = vec![0.5, 1.0, 2.0];
        let mut nets = SacNets::<f64>::new(od, &half, &[7, 6], &[9, 6], b, &mut rng);
        for t in nets.critic_targets.iter_mut() {
            *t = Mlp::new(
                &[od + ad, 9, 6, 1],
                Activation::Relu,
                Activation::Identity,
                b,
                &mut rng,
            );
        }
        let mut batch = SacBatch::zeros(b, od, ad);
        batch.tr.obs = rand2(&mut rng, b, od) * 2.0;
        if clamp {
            // Log-std of dimension 0 at the lower clamp (-20): rows on both sides of it.
            // (At the upper one, sigma = e^2 saturates the tanh: 1 - u^2 rounds in f64
            // next to the 1e-6 added to it, and finite differences become noise.)
            let mut raw: Vec<f64> = nets
                .actor
                .forward_from(&batch.tr.obs.view())
                .column(ad)
                .to_vec();
            raw.sort_by(f64::total_cmp);
            let last = nets.actor.layers.len() - 1;
            nets.actor.layers[last].b[ad] += -20.0 - 0.5 * (raw[3] + raw[4]);
        }
        batch.tr.next_obs = rand2(&mut rng, b, od) * 2.0;
        batch.action = rand2(&mut rng, b, ad);
        batch
            .tr
            .reward
            .iter_mut()
            .for_each(|r| *r = rng.gen_range(-2.0..2.0));
        batch
            .tr
            .terminated
            .iter_mut()
            .enumerate()
            .for_each(|(i, d)| *d = (i % 4 == 0) as u8 as f64);
        let normal = |rng: &mut ChaCha8Rng| {
            // Box-Muller: standard normal draws without another crate.
            let (u1, u2): (f64, f64) = (rng.gen_range(1e-9..1.0), rng.gen_range(0.0..1.0));
            (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
        };
        batch.noise.iter_mut().for_each(|e| *e = normal(&mut rng));
        batch
            .next_noise
            .iter_mut()
            .for_each(|e| *e = normal(&mut rng));
        SacCase {
            nets,
            batch,
            half,
            alpha: 0.37,
        }
    }
    fn critic(&mut self) -> f64 {
        sac_critic_loss(&mut self.nets, &self.batch, 0.95, self.alpha)
    }
    fn actor(&mut self) -> f64 {
        sac_actor_loss(&mut self.nets, &self.batch, self.alpha)
    }
    /// The actor's raw outputs (mu | log-std before the clamp) at `obs`.
    fn actor_out(&mut self, obs: &Array2<f64>) -> Array2<f64> {
        self.nets.actor.forward_from(&obs.view()).to_owned()
    }
    /// The squashed sample and its log-probability, written out from the paper's
    /// Appendix C: u = tanh(mu + sigma eps), log pi = sum_d [log N(x_d; mu_d, sigma_d)
    /// - ln(1 - u_d^2 + 1e-6) - ln half_d].
    fn sample_by_hand(&mut self, obs: &Array2<f64>, eps: &Array2<f64>) -> (Array2<f64>, Vec<f64>) {
        let out = self.actor_out(obs);
        let (b, m) = eps.dim();
        let mut u = Array2::zeros((b, m));
        let mut logp = vec![0.0; b];
        for i in 0..b {
            for d in 0..m {
                let mu = out[[i, d]];
                let sigma = out[[i, m + d]].clamp(-20.0, 2.0).exp();
                let x = mu + sigma * eps[[i, d]];
                let gauss = -(x - mu).powi(2) / (2.0 * sigma * sigma)
                    - sigma.ln()
                    - 0.5 * (2.0 * std::f64::consts::PI).ln();
                u[[i, d]] = x.tanh();
                logp[i] += gauss - (1.0 - x.tanh().powi(2) + 1e-6).ln() - self.half[d].ln();
            }
        }
        (u, logp)
    }
}

#[test]
fn sac_critic_losses_match_finite_differences() {
    let mut c = SacCase::new(21, true);
    c.critic();
    for k in 0..2 {
        let a = analytic(&c.nets.critics[k]);
        let n = numeric(&mut c, |c| &mut c.nets.critics[k], |c| c.critic());
        compare(&format!("SAC critic {k}"), &a, &n).unwrap();
    }
}

#[test]
fn sac_actor_loss_matches_finite_differences_through_the_sample_and_the_tanh_term() {
    for seed in [22, 23] {
        let mut c = SacCase::new(seed, true);
        // Some rows clamp the log-std of dimension 0, some do not: both branches count.
        let out = c.actor_out(&c.batch.tr.obs.clone());
        let clamped = out.column(3).iter().filter(|&&x| x < -20.0).count();
        assert!(clamped > 0 && clamped < 8, "{clamped} rows clamped");
        c.actor();
        let a = analytic(&c.nets.actor);
        let n = numeric(&mut c, |c| &mut c.nets.actor, |c| c.actor());
        compare(&format!("SAC actor (seed {seed})"), &a, &n).unwrap();
        // The temperature term alone: with the critics' share removed (alpha large), the
        // gradient still matches, so the log-det term is not hidden behind the Q term.
        c.alpha = 50.0;
        c.actor();
        let a = analytic(&c.nets.actor);
        let n = numeric(&mut c, |c| &mut c.nets.actor, |c| c.actor());
        compare(&format!("SAC actor, alpha 50 (seed {seed})"), &a, &n).unwrap();
    }
}

#[test]
fn sac_alpha_loss_gradient_matches_finite_differences() {
    let mut c = SacCase::new(24, false);
    c.actor();
    let (b, target) = (8, -3.0);
    for log_alpha in [-1.3, 0.0, 0.8] {
        let (loss, g) = alpha_loss(&c.nets, b, log_alpha, target);
        let (lp, _) = alpha_loss(&c.nets, b, log_alpha + H, target);
        let (lm, _) = alpha_loss(&c.nets, b, log_alpha - H, target);
        let n = (lp - lm) / (2.0 * H);
        assert!((g - n).abs() < 1e-6 + 1e-5 * g.abs(), "{g} vs {n}");
        // SB3's loss: -mean(log_alpha * (log pi + target entropy)).
        let (_, logp) = c.sample_by_hand(&c.batch.tr.obs.clone(), &c.batch.noise.clone());
        let want = -logp.iter().map(|l| log_alpha * (l + target)).sum::<f64>() / b as f64;
        assert!(
            (loss - want).abs() < 1e-12 * want.abs().max(1.0),
            "{loss} vs {want}"
        );
    }
}

/// A seed whose twin targets each give the minimum on some rows.
const SAC_TARGET_SEED: u64 = 38;

#[test]
fn sac_target_is_the_soft_min_of_the_twin_targets_without_bootstrap_on_termination() {
    let mut c = SacCase::new(SAC_TARGET_SEED, false);
    let got = c.critic();
    let (b, od, ad) = (8, 5, 3);
    // The same loss written out with plain ndarray operations.
    let (u, logp) = c.sample_by_hand(&c.batch.tr.next_obs.clone(), &c.batch.next_noise.clone());
    let mut x = Array2::zeros((b, od + ad));
    x.slice_mut(ndarray::s![.., ..od])
        .assign(&c.batch.tr.next_obs);
    x.slice_mut(ndarray::s![.., od..]).assign(&u);
    let q1 = c.nets.critic_targets[0]
        .forward_from(&x.view())
        .column(0)
        .to_owned();
    let q2 = c.nets.critic_targets[1]
        .forward_from(&x.view())
        .column(0)
        .to_owned();
    assert!(q1.iter().zip(&q2).any(|(a, b)| a < b) && q1.iter().zip(&q2).any(|(a, b)| a > b));
    let y: Vec<f64> = (0..b)
        .map(|i| {
            let soft = q1[i].min(q2[i]) - c.alpha * logp[i];
            c.batch.tr.reward[i] + 0.95 * (1.0 - c.batch.tr.terminated[i]) * soft
        })
        .collect();
    // A terminated row's target is its reward alone.
    assert_eq!(y[0], c.batch.tr.reward[0]);
    let mut sa = Array2::zeros((b, od + ad));
    sa.slice_mut(ndarray::s![.., ..od]).assign(&c.batch.tr.obs);
    sa.slice_mut(ndarray::s![.., od..]).assign(&c.batch.action);
    let mut expect = 0.0;
    for k in 0..2 {
        let q = c.nets.critics[k]
            .forward_from(&sa.view())
            .column(0)
            .to_owned();
        expect += 0.5 * (0..b).map(|i| (q[i] - y[i]).powi(2)).sum::<f64>() / b as f64;
    }
    assert!(
        (got - expect).abs() < 1e-12 * expect.abs().max(1.0),
        "{got} vs {expect}"
    );
    // The actor loss written out likewise: mean(alpha log pi - min_i Q_i(s, u)).
    let got = c.actor();
    let (u, logp) = c.sample_by_hand(&c.batch.tr.obs.clone(), &c.batch.noise.clone());
    sa.slice_mut(ndarray::s![.., od..]).assign(&u);
    let q1 = c.nets.critics[0]
        .forward_from(&sa.view())
        .column(0)
        .to_owned();
    let q2 = c.nets.critics[1]
        .forward_from(&sa.view())
        .column(0)
        .to_owned();
    let expect = (0..b)
        .map(|i| c.alpha * logp[i] - q1[i].min(q2[i]))
        .sum::<f64>()
        / b as f64;
    assert!(
        (got - expect).abs() < 1e-12 * expect.abs().max(1.0),
        "{got} vs {expect}"
    );
    for (i, l) in logp.iter().enumerate() {
        assert!((c.nets.logp[i] - l).abs() < 1e-12 * l.abs().max(1.0));
    }
}
