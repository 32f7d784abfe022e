//! The branching dueling Q-network shared by ABQ and BDQ, and its Double-Q TD loss.
//!
//! Layout (paper Sec. 3.3, fused for speed): the trunk (obs -> 256 -> 128, ReLU) and one
//! wide ReLU layer holding the value hidden layer (64) and every branch's hidden layer
//! (64 each) side by side, i.e. `128 -> 64 (1 + n)`: the same function as separate
//! 128 -> 64 heads, as one GEMM. Then the value output (64 -> 1) and one output layer
//! per branch (64 -> bins), each reading its column block. The two agents differ only in
//! [`Aggregation`].

use crate::agent::replay::Transitions;
use crate::nn::loss::LossKind;
use crate::nn::{Activation, Linear, Mlp, Network, Scalar};
use crate::planted;
use ndarray::{s, Array2, ArrayView1, ArrayView2};
use rand_chacha::ChaCha8Rng;

/// How branch advantages and the state value combine into per-branch Q values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Aggregation {
    /// BDQ: `Q_d(s,a) = V(s) + A_d(s,a) - mean_a' A_d(s,a')`.
    Bdq,
    /// ABQ (paper Eq. 5-6): `Q_d(s,a) = V(s) + A_d(s,a) - B`,
    /// `B = max_d mean_a' A_d(s,a')`; the gradient of B flows to the arg-max branch.
    Abq,
}

/// Which bootstrap target each branch regresses to (Double Q in both).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TargetMode {
    /// BDQ's shared target `y = r + gamma mean_d Q-_d(s', argmax_a Q_d(s', a))`.
    Mean,
    /// The paper's Eq. 7 read per branch: `y_d = r + gamma Q-_d(s', argmax_a Q_d(s', a))`.
    Independent,
}

/// Sizes of a branching network.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchingShape {
    /// Observation length.
    pub obs_dim: usize,
    /// Trunk widths (paper: 256, 128).
    pub trunk: Vec<usize>,
    /// Value hidden width (paper: 64).
    pub value_hidden: usize,
    /// Hidden width of each branch (paper: 64).
    pub branch_hidden: usize,
    /// Number of branches (action dimensions).
    pub branches: usize,
    /// Sub-actions per branch.
    pub bins: usize,
}

/// The network with its forward/backward buffers.
#[derive(Debug, Clone)]
pub struct BranchingNet<F> {
    /// Trunk plus the fused value/branch hidden layer (all ReLU).
    pub body: Mlp<F>,
    /// Value output, `value_hidden -> 1`.
    pub value: Linear<F>,
    /// One output layer per branch, `branch_hidden -> bins`.
    pub heads: Vec<Linear<F>>,
    /// The aggregation module.
    pub aggregation: Aggregation,
    shape: BranchingShape,
    batch: usize,
    v: Array2<F>,
    adv: Array2<F>,
    q: Array2<F>,
    means: Array2<F>,
    best: Vec<usize>,
    dv: Array2<F>,
    dadv: Array2<F>,
    dq: Array2<F>,
}

impl<F: Scalar> BranchingNet<F> {
    /// A freshly initialised network with buffers for `max_batch` rows.
    pub fn new(
        shape: &BranchingShape,
        aggregation: Aggregation,
        max_batch: usize,
        rng: &mut ChaCha8Rng,
    ) -> BranchingNet<F> {
        let mut sizes = vec![shape.obs_dim];
        sizes.extend(&shape.trunk);
        sizes.push(shape.value_hidden + shape.branches * shape.branch_hidden);
        let body = Mlp::new(&sizes, Activation::Relu, Activation::Relu, max_batch, rng);
        let value = Linear::new(shape.value_hidden, 1, rng);
        let heads = (0..shape.branches)
            .map(|_| Linear::new(shape.branch_hidden, shape.bins, rng))
            .collect();
        BranchingNet::from_parts(shape.clone(), body, value, heads, aggregation, max_batch)
    }

    fn from_parts(
        shape: BranchingShape,
        body: Mlp<F>,
        value: Linear<F>,
        heads: Vec<Linear<F>>,
        aggregation: Aggregation,
        max_batch: usize,
    ) -> BranchingNet<F> {
        let (n, bins) = (shape.branches, shape.bins);
        BranchingNet {
            body,
            value,
            heads,
            aggregation,
            batch: 0,
            v: Array2::zeros((max_batch, 1)),
            adv: Array2::zeros((max_batch, n * bins)),
            q: Array2::zeros((max_batch, n * bins)),
            means: Array2::zeros((max_batch, n)),
            best: vec![0; max_batch],
            dv: Array2::zeros((max_batch, 1)),
            dadv: Array2::zeros((max_batch, n * bins)),
            dq: Array2::zeros((max_batch, n * bins)),
            shape,
        }
    }

    /// Converts to another float type (gradient checks run the f32 model in f64).
    pub fn cast<G: Scalar>(&self, max_batch: usize) -> BranchingNet<G> {
        BranchingNet::from_parts(
            self.shape.clone(),
            self.body.cast(max_batch),
            self.value.cast(),
            self.heads.iter().map(|h| h.cast()).collect(),
            self.aggregation,
            max_batch,
        )
    }

    /// The sizes.
    pub fn shape(&self) -> &BranchingShape {
        &self.shape
    }

    /// Columns of the fused hidden layer read by the value output.
    fn value_cols(&self) -> std::ops::Range<usize> {
        0..self.shape.value_hidden
    }

    /// Columns of the fused hidden layer read by branch `d`.
    fn branch_cols(&self, d: usize) -> std::ops::Range<usize> {
        let (vh, bh) = (self.shape.value_hidden, self.shape.branch_hidden);
        vh + d * bh..vh + (d + 1) * bh
    }

    /// Input buffer for `batch` rows (write observations here, then [`Self::forward`]).
    pub fn input_mut(&mut self, batch: usize) -> ndarray::ArrayViewMut2<'_, F> {
        self.body.input_mut(batch)
    }

    /// Forward of `batch` rows of the input buffer; Q values are in [`Self::q`].
    pub fn forward(&mut self, batch: usize) {
        let (n, bins) = (self.shape.branches, self.shape.bins);
        self.batch = batch;
        self.body.forward(batch);
        let h = self.body.output();
        self.value.forward_act(
            &h.slice(s![.., self.value_cols()]),
            &mut self.v.slice_mut(s![..batch, ..]),
            Activation::Identity,
        );
        for d in 0..n {
            let cols = self.branch_cols(d);
            self.heads[d].forward_act(
                &h.slice(s![.., cols]),
                &mut self.adv.slice_mut(s![..batch, d * bins..(d + 1) * bins]),
                Activation::Identity,
            );
        }
        let inv_bins = F::one() / F::of(bins as f64);
        let nb = n * bins;
        let adv = self.adv.as_slice().expect(OWNED);
        let q = self.q.as_slice_mut().expect(OWNED);
        let means = self.means.as_slice_mut().expect(OWNED);
        for i in 0..batch {
            let adv = &adv[i * nb..(i + 1) * nb];
            let means = &mut means[i * n..(i + 1) * n];
            for (d, m) in means.iter_mut().enumerate() {
                *m = sum(&adv[d * bins..(d + 1) * bins]) * inv_bins;
            }
            // ABQ's baseline B = max_d mean_a A_d (Eq. 5); ties go to the first branch.
            let mut best = 0;
            for d in 1..n {
                if means[d] > means[best] {
                    best = d;
                }
            }
            self.best[i] = best;
            let v = self.v[[i, 0]];
            let q = &mut q[i * nb..(i + 1) * nb];
            for d in 0..n {
                let baseline = match self.aggregation {
                    Aggregation::Bdq => means[d],
                    Aggregation::Abq => planted::abq_baseline(means[best], F::zero()),
                };
                // Eq. 6 (ABQ) / BDQ's dueling aggregation.
                let (qd, ad) = (
                    &mut q[d * bins..(d + 1) * bins],
                    &adv[d * bins..(d + 1) * bins],
                );
                for (q, &a) in qd.iter_mut().zip(ad) {
                    *q = v + a - baseline;
                }
            }
        }
    }

    /// Q values of the last forward, `batch x (branches * bins)`, branch-major.
    pub fn q(&self) -> ArrayView2<'_, F> {
        self.q.slice(s![..self.batch, ..])
    }

    /// Row `i` of the last forward's Q values.
    pub fn q_row(&self, i: usize) -> &[F] {
        let nb = self.q.ncols();
        &self.q.as_slice().expect(OWNED)[i * nb..(i + 1) * nb]
    }

    /// State values of the last forward.
    pub fn values(&self) -> ArrayView1<'_, F> {
        self.v.slice(s![..self.batch, 0])
    }

    /// The branch whose mean advantage is ABQ's baseline, per row of the last forward.
    pub fn baseline_branch(&self) -> &[usize] {
        &self.best[..self.batch]
    }

    /// Per-branch arg-max of row `i` of the last forward, written to `out`.
    pub fn greedy_row(&self, i: usize, out: &mut [u8]) {
        let bins = self.shape.bins;
        let q = self.q_row(i);
        for (d, o) in out.iter_mut().enumerate() {
            *o = argmax(&q[d * bins..(d + 1) * bins]) as u8;
        }
    }

    /// dLoss/dQ buffer for the first `batch` rows of the last forward (zero it first).
    pub fn q_grad_mut(&mut self, batch: usize) -> ndarray::ArrayViewMut2<'_, F> {
        self.dq.slice_mut(s![..batch, ..])
    }

    /// Backward from [`Self::q_grad_mut`] over `batch` rows; parameter gradients land in
    /// the layers. `trunk_scale` multiplies the trunk's gradients (BDQ: 1/(n+1)).
    pub fn backward(&mut self, batch: usize, trunk_scale: F) {
        let (n, bins) = (self.shape.branches, self.shape.bins);
        let inv_bins = F::one() / F::of(bins as f64);
        let nb = n * bins;
        let dq_all = self.dq.as_slice().expect(OWNED);
        let dadv_all = self.dadv.as_slice_mut().expect(OWNED);
        for i in 0..batch {
            let dq = &dq_all[i * nb..(i + 1) * nb];
            let dadv = &mut dadv_all[i * nb..(i + 1) * nb];
            // dQ_d,a/dV = 1 for every (d, a).
            self.dv[[i, 0]] = sum(dq);
            dadv.copy_from_slice(dq);
            match self.aggregation {
                Aggregation::Bdq => {
                    // Each branch's mean subtracts (1/N) sum_a dQ_d,a from its own advantages.
                    for d in 0..n {
                        let g = sum(&dq[d * bins..(d + 1) * bins]) * inv_bins;
                        dadv[d * bins..(d + 1) * bins]
                            .iter_mut()
                            .for_each(|x| *x = *x - g);
                    }
                }
                Aggregation::Abq if planted::abq_baseline_has_gradient() => {
                    // B is subtracted from every Q, and B is the arg-max branch's mean.
                    let g = sum(dq) * inv_bins;
                    let b = self.best[i];
                    dadv[b * bins..(b + 1) * bins]
                        .iter_mut()
                        .for_each(|x| *x = *x - g);
                }
                Aggregation::Abq => {}
            }
        }
        let vcols = self.value_cols();
        let (vh, bh) = (self.shape.value_hidden, self.shape.branch_hidden);
        let (h, mut dh) = self.body.output_and_grad_mut(batch);
        let dv = self.dv.slice(s![..batch, ..]);
        self.value
            .backward_params(&h.slice(s![.., vcols.clone()]), &dv);
        self.value
            .backward_input(&dv, &mut dh.slice_mut(s![.., vcols]));
        for d in 0..n {
            let cols = vh + d * bh..vh + (d + 1) * bh;
            let da = self.dadv.slice(s![..batch, d * bins..(d + 1) * bins]);
            self.heads[d].backward_params(&h.slice(s![.., cols.clone()]), &da);
            self.heads[d].backward_input(&da, &mut dh.slice_mut(s![.., cols]));
        }
        self.body.backward(batch, true, false);
        if trunk_scale != F::one() {
            let trunk_layers = self.shape.trunk.len();
            for l in &mut self.body.layers[..trunk_layers] {
                l.gw.mapv_inplace(|g| g * trunk_scale);
                l.gb.mapv_inplace(|g| g * trunk_scale);
            }
        }
    }

    /// FLOPs of one forward over `batch` rows (matrix products).
    pub fn forward_flops(&self, batch: usize) -> u64 {
        self.body.forward_flops(batch)
            + self.value.forward_flops(batch)
            + self
                .heads
                .iter()
                .map(|h| h.forward_flops(batch))
                .sum::<u64>()
    }
}

impl<F: Scalar> Network<F> for BranchingNet<F> {
    fn linears(&self) -> impl Iterator<Item = &Linear<F>> {
        self.body
            .layers
            .iter()
            .chain(std::iter::once(&self.value))
            .chain(self.heads.iter())
    }
    fn linears_mut(&mut self) -> impl Iterator<Item = &mut Linear<F>> {
        self.body
            .layers
            .iter_mut()
            .chain(std::iter::once(&mut self.value))
            .chain(self.heads.iter_mut())
    }
}

/// Index of the largest value (the first on ties).
pub fn argmax<F: Scalar>(x: &[F]) -> usize {
    let mut best = 0;
    for (i, &v) in x.iter().enumerate() {
        if v > x[best] {
            best = i;
        }
    }
    best
}

/// ndarray's sum of a slice (its 8-way unrolled fold), so the bits are those of
/// `ArrayView1::sum` wherever a row is summed.
fn sum<F: Scalar>(x: &[F]) -> F {
    ArrayView1::from(x).sum()
}

const OWNED: &str = "owned buffers are contiguous";

/// A minibatch for the TD loss: `batch` rows of s, s', bins (row-major, batch x n), r and
/// the termination flag (1 = no bootstrap).
#[derive(Debug, Clone)]
pub struct BranchBatch<F> {
    /// Observations, rewards, terminations (truncation is stored as 0 and bootstraps),
    /// next observations.
    pub tr: Transitions<F>,
    /// Taken bin per branch.
    pub bins: Vec<u8>,
}

impl<F: Scalar> BranchBatch<F> {
    /// Zeroed buffers for `batch` rows.
    pub fn zeros(batch: usize, obs_dim: usize, branches: usize) -> BranchBatch<F> {
        BranchBatch {
            tr: Transitions::zeros(batch, obs_dim),
            bins: vec![0; batch * branches],
        }
    }
}

/// Constants of the TD loss.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TdLossParams {
    /// Discount.
    pub gamma: f64,
    /// Shared or per-branch target.
    pub target_mode: TargetMode,
    /// Squared error or Huber.
    pub loss: LossKind,
    /// Factor on the trunk's gradients (1 or 1/(n+1)).
    pub trunk_scale: f64,
}

/// Scratch space of the TD loss (next-state arg-max and targets).
#[derive(Debug, Clone)]
pub struct TdScratch<F> {
    next_best: Vec<usize>,
    y: Array2<F>,
    /// Mean over the minibatch and the branches of `Q_d(s_i, a_id)` (the taken
    /// sub-actions), from the last loss: what the logs call mean Q.
    pub q_mean: F,
}

impl<F: Scalar> TdScratch<F> {
    /// Buffers for `batch` rows and `branches` branches.
    pub fn new(batch: usize, branches: usize) -> TdScratch<F> {
        TdScratch {
            next_best: vec![0; batch * branches],
            y: Array2::zeros((batch, branches)),
            q_mean: F::zero(),
        }
    }
}

/// The Double-Q TD loss of Algorithm 1 line 23, with its gradient left in `online`'s
/// layers. `online` needs buffers for 2 x batch rows (s and s' go through it in one
/// forward), `target` for batch rows.
///
/// `L = 1/(B n) sum_i sum_d loss(Q_d(s_i, a_id) - y_id)` with
/// `a*_d = argmax_a Q_d(s', a)` (online net, Double Q) and
/// `y_id = r_i + gamma (1 - term_i) Q-_d(s'_i, a*_d)` (Eq. 7, `independent`) or its mean
/// over d (`mean`, BDQ).
pub fn td_loss<F: Scalar>(
    online: &mut BranchingNet<F>,
    target: &mut BranchingNet<F>,
    batch: &BranchBatch<F>,
    scratch: &mut TdScratch<F>,
    p: &TdLossParams,
) -> F {
    let b = batch.tr.obs.nrows();
    let (n, bins) = (online.shape.branches, online.shape.bins);
    {
        let mut x = online.input_mut(2 * b);
        x.slice_mut(s![..b, ..]).assign(&batch.tr.obs);
        x.slice_mut(s![b.., ..]).assign(&batch.tr.next_obs);
    }
    online.forward(2 * b);
    // Double Q: the online network picks the next sub-action of each branch...
    for i in 0..b {
        let q = online.q_row(b + i);
        for d in 0..n {
            scratch.next_best[i * n + d] = argmax(&q[d * bins..(d + 1) * bins]);
        }
    }
    // ...and the target network evaluates it.
    target.input_mut(b).assign(&batch.tr.next_obs);
    target.forward(b);
    let gamma = F::of(p.gamma);
    let inv_n = F::one() / F::of(n as f64);
    for i in 0..b {
        let q = target.q_row(i);
        let boot = gamma * (F::one() - batch.tr.terminated[i]);
        let mut y = scratch.y.row_mut(i);
        for d in 0..n {
            let e = planted::target_branch(d, n);
            y[d] = q[e * bins + scratch.next_best[i * n + e]];
        }
        match p.target_mode {
            TargetMode::Independent => y.mapv_inplace(|qd| batch.tr.reward[i] + boot * qd),
            TargetMode::Mean => {
                let m = y.sum() * inv_n;
                y.fill(batch.tr.reward[i] + boot * m);
            }
        }
    }
    let scale = F::one() / F::of((b * n) as f64);
    let mut total = F::zero();
    let mut q_sum = F::zero();
    online.dq.slice_mut(s![..b, ..]).fill(F::zero());
    for i in 0..b {
        for d in 0..n {
            let col = d * bins + batch.bins[i * n + d] as usize;
            let (l, g) = p
                .loss
                .value_and_grad(online.q[[i, col]] - scratch.y[[i, d]]);
            total = total + l;
            q_sum = q_sum + online.q[[i, col]];
            // Only the taken sub-action of each branch enters the loss.
            online.dq[[i, col]] = g * scale;
        }
    }
    scratch.q_mean = q_sum * scale;
    online.backward(b, F::of(p.trunk_scale));
    total * scale
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn q_of(
        agg: Aggregation,
        branches: usize,
        x: &Array2<f64>,
    ) -> (Array2<f64>, BranchingNet<f64>) {
        let shape = BranchingShape {
            obs_dim: 4,
            trunk: vec![8],
            value_hidden: 4,
            branch_hidden: 4,
            branches,
            bins: 5,
        };
        let mut net =
            BranchingNet::<f64>::new(&shape, agg, x.nrows(), &mut ChaCha8Rng::seed_from_u64(1));
        net.input_mut(x.nrows()).assign(x);
        net.forward(x.nrows());
        (net.q().to_owned(), net)
    }

    #[test]
    fn abq_subtracts_the_largest_branch_mean_and_equals_bdq_with_one_branch() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let x = Array2::from_shape_simple_fn((6, 4), || rng.gen_range(-3.0..3.0));
        let (qa, net) = q_of(Aggregation::Abq, 3, &x);
        let (qb, _) = q_of(Aggregation::Bdq, 3, &x);
        for i in 0..6 {
            // Q_d,a - Q_d',a' differences: BDQ centres each branch, ABQ shares one B.
            let adv = net.adv.row(i);
            let means: Vec<f64> = (0..3)
                .map(|d| adv.slice(s![d * 5..(d + 1) * 5]).mean().unwrap())
                .collect();
            let b = means.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            let v = net.values()[i];
            for a in 0..15 {
                assert!((qa[[i, a]] - (v + adv[a] - b)).abs() < 1e-12);
                assert!((qb[[i, a]] - (v + adv[a] - means[a / 5])).abs() < 1e-12);
            }
        }
        assert_ne!(qa, qb);
        // One branch: max over one mean is that mean, so the two agents coincide.
        let (qa1, _) = q_of(Aggregation::Abq, 1, &x);
        let (qb1, _) = q_of(Aggregation::Bdq, 1, &x);
        assert_eq!(qa1, qb1);
    }
}
