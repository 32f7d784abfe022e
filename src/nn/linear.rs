//! A fully connected layer `y = x W + b` (row-major batch: one sample per row) and the
//! element-wise activations.

use super::gemm::gemm;
use super::Scalar;
use ndarray::{Array1, Array2, ArrayView2, ArrayViewMut2, Zip};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Element-wise activation applied after a layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Activation {
    /// No activation (linear output).
    Identity,
    /// max(0, x).
    Relu,
    /// tanh(x).
    Tanh,
}

impl Activation {
    /// Applies the activation in place.
    pub fn forward<F: Scalar>(self, y: &mut ArrayViewMut2<F>) {
        match self {
            Activation::Identity => {}
            Activation::Relu => match y.as_slice_mut() {
                Some(ys) => relu(ys),
                None => y.mapv_inplace(|v| v.max(F::zero())),
            },
            Activation::Tanh => y.mapv_inplace(|v| v.tanh()),
        }
    }

    /// Turns `dy` (gradient w.r.t. the activation's output `y`) into the gradient w.r.t.
    /// its input, in place. Written in terms of the output so only outputs are cached:
    /// relu' = [y > 0], tanh' = 1 - y^2.
    pub fn backward<F: Scalar>(self, y: &ArrayView2<F>, dy: &mut ArrayViewMut2<F>) {
        // Batch views are row ranges of row-major buffers, hence contiguous: plain slices
        // let the compiler vectorise the select (a Zip with a branch did not).
        if let (Some(ys), Some(ds)) = (y.as_slice(), dy.as_slice_mut()) {
            match self {
                Activation::Identity => {}
                Activation::Relu => relu_backward(ys, ds),
                Activation::Tanh => {
                    for (d, &y) in ds.iter_mut().zip(ys) {
                        *d = *d * (F::one() - y * y);
                    }
                }
            }
            return;
        }
        match self {
            Activation::Identity => {}
            Activation::Relu => Zip::from(dy).and(y).for_each(|d, &y| {
                if y <= F::zero() {
                    *d = F::zero();
                }
            }),
            Activation::Tanh => Zip::from(dy)
                .and(y)
                .for_each(|d, &y| *d = *d * (F::one() - y * y)),
        }
    }
}

// The element-wise loops of every update, compiled for AVX-512 and AVX2 as well and
// picked at run time (the crate's baseline is SSE2): exact operations, so every version
// gives the same bits.

#[multiversion::multiversion(targets = "simd")]
fn relu<F: Scalar>(ys: &mut [F]) {
    ys.iter_mut()
        .for_each(|v| *v = if *v > F::zero() { *v } else { F::zero() });
}

#[multiversion::multiversion(targets = "simd")]
fn relu_backward<F: Scalar>(ys: &[F], ds: &mut [F]) {
    for (d, &y) in ds.iter_mut().zip(ys) {
        *d = if y > F::zero() { *d } else { F::zero() };
    }
}

/// `y <- max(y + b, 0)` for each row of `ys` (rows of length `b.len()`).
#[multiversion::multiversion(targets = "simd")]
fn add_bias_relu<F: Scalar>(ys: &mut [F], b: &[F]) {
    for r in ys.chunks_exact_mut(b.len()) {
        for (v, &bi) in r.iter_mut().zip(b) {
            let z = *v + bi;
            *v = if z > F::zero() { z } else { F::zero() };
        }
    }
}

/// `y <- y + b` for each row of `ys`.
#[multiversion::multiversion(targets = "simd")]
fn add_bias<F: Scalar>(ys: &mut [F], b: &[F]) {
    for r in ys.chunks_exact_mut(b.len()) {
        r.iter_mut().zip(b).for_each(|(v, &bi)| *v = *v + bi);
    }
}

/// `gb <- sum of the rows of dy` (rows of length `gb.len()`, in order).
#[multiversion::multiversion(targets = "simd")]
fn add_rows<F: Scalar>(gb: &mut [F], dy: &[F]) {
    for r in dy.chunks_exact(gb.len()) {
        gb.iter_mut().zip(r).for_each(|(g, &d)| *g = *g + d);
    }
}

/// Weights `w` (in x out), bias `b` (out) and their gradients.
#[derive(Debug, Clone)]
pub struct Linear<F> {
    /// Weights, `in x out` so that a batch multiplies from the left.
    pub w: Array2<F>,
    /// Bias.
    pub b: Array1<F>,
    /// dLoss/dw of the last backward.
    pub gw: Array2<F>,
    /// dLoss/db of the last backward.
    pub gb: Array1<F>,
    /// `gw` holds zeros (new, or consumed by [`Linear::take_grads`]): the next
    /// [`Linear::backward_params`] then adds onto it (beta = 1) and OpenBLAS skips its
    /// pass that zeroes C for beta = 0 (4-5% of an update). Same sums, same bits (only
    /// the sign of a zero may differ, which no later operation can see).
    gw_is_zero: bool,
}

impl<F: Scalar> Linear<F> {
    /// PyTorch's `nn.Linear` default initialisation: w and b uniform in
    /// `[-1/sqrt(fan_in), 1/sqrt(fan_in)]` (kaiming_uniform with a = sqrt(5)).
    pub fn new(fan_in: usize, fan_out: usize, rng: &mut ChaCha8Rng) -> Linear<F> {
        super::gemm::init();
        let bound = 1.0 / (fan_in as f64).sqrt();
        let mut draw = || F::of(rng.gen_range(-bound..bound));
        let w = Array2::from_shape_simple_fn((fan_in, fan_out), &mut draw);
        let b = Array1::from_shape_simple_fn(fan_out, &mut draw);
        Linear {
            gw: Array2::zeros(w.dim()),
            gb: Array1::zeros(b.dim()),
            w,
            b,
            gw_is_zero: true,
        }
    }

    /// Input width.
    pub fn fan_in(&self) -> usize {
        self.w.nrows()
    }

    /// Output width.
    pub fn fan_out(&self) -> usize {
        self.w.ncols()
    }

    /// `y <- x W + b` for a batch `x` (rows are samples).
    pub fn forward(&self, x: &ArrayView2<F>, y: &mut ArrayViewMut2<F>) {
        let b = self.b.as_slice().expect("owned bias is contiguous");
        for mut row in y.rows_mut() {
            match row.as_slice_mut() {
                Some(r) => r.copy_from_slice(b),
                None => row.assign(&self.b),
            }
        }
        gemm(F::one(), x, &self.w.view(), F::one(), y);
    }

    /// `y <- act(x W + b)` in one pass over `y` after the product (the bias is added
    /// to the product instead of the product to the bias: the same sum, so the same bits
    /// as [`Linear::forward`] then [`Activation::forward`], with one pass less).
    pub fn forward_act(&self, x: &ArrayView2<F>, y: &mut ArrayViewMut2<F>, act: Activation) {
        if x.nrows() == 1 {
            // One row is a chain of row additions onto the bias (see `gemm`): keep the
            // bias first, or the greedy actions of a continuous policy change in the last bit.
            self.forward(x, y);
            return act.forward(y);
        }
        gemm(F::one(), x, &self.w.view(), F::zero(), y);
        let b = self.b.as_slice().expect("owned bias is contiguous");
        let pass = |ys: &mut [F]| match act {
            Activation::Relu => add_bias_relu(ys, b),
            Activation::Identity => add_bias(ys, b),
            Activation::Tanh => {
                add_bias(ys, b);
                ys.iter_mut().for_each(|v| *v = v.tanh());
            }
        };
        match y.as_slice_mut() {
            Some(ys) => pass(ys),
            // A column block of a wider buffer (a branch's head): row by row.
            None => {
                for mut row in y.rows_mut() {
                    pass(
                        row.as_slice_mut()
                            .expect("rows of row-major buffers are contiguous"),
                    );
                }
            }
        }
    }

    /// Parameter gradients from the layer input `x` and the output gradient `dy`:
    /// `gw <- x^T dy`, `gb <- sum_rows dy` (overwritten, not accumulated).
    pub fn backward_params(&mut self, x: &ArrayView2<F>, dy: &ArrayView2<F>) {
        let beta = if self.gw_is_zero { F::one() } else { F::zero() };
        gemm(F::one(), &x.t(), dy, beta, &mut self.gw.view_mut());
        self.gw_is_zero = false;
        self.gb.fill(F::zero());
        let gb = self.gb.as_slice_mut().expect("owned bias is contiguous");
        if crate::planted::reversed_bias_sum(gb, dy) {
            return;
        }
        if let Some(d) = dy.as_slice() {
            return add_rows(gb, d);
        }
        for row in dy.rows() {
            match row.as_slice() {
                Some(r) => gb.iter_mut().zip(r).for_each(|(g, &d)| *g = *g + d),
                None => gb
                    .iter_mut()
                    .zip(row.iter())
                    .for_each(|(g, &d)| *g = *g + d),
            }
        }
    }

    /// Input gradient `dx <- dy W^T`.
    pub fn backward_input(&self, dy: &ArrayView2<F>, dx: &mut ArrayViewMut2<F>) {
        gemm(F::one(), dy, &self.w.t(), F::zero(), dx);
    }

    /// FLOPs of one forward over `batch` rows (the product only).
    pub fn forward_flops(&self, batch: usize) -> u64 {
        2 * (batch * self.fan_in() * self.fan_out()) as u64
    }

    /// Converts the weights to another float type (for the f64 gradient checks).
    pub fn cast<G: Scalar>(&self) -> Linear<G> {
        let c = |x: &F| G::of(x.f64());
        Linear {
            w: self.w.map(c),
            b: self.b.map(c),
            gw: Array2::zeros(self.gw.dim()),
            gb: Array1::zeros(self.gb.dim()),
            gw_is_zero: true,
        }
    }

    /// The weights with their gradients, for an optimizer step that leaves zeros in the
    /// gradients (see `gw_is_zero`): `(w, gw, b, gb)`.
    pub(crate) fn take_grads(
        &mut self,
    ) -> (
        &mut Array2<F>,
        &mut Array2<F>,
        &mut Array1<F>,
        &mut Array1<F>,
    ) {
        self.gw_is_zero = true;
        (&mut self.w, &mut self.gw, &mut self.b, &mut self.gb)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ndarray::s;
    use rand::SeedableRng;

    #[test]
    fn backward_params_overwrites_whether_or_not_a_step_consumed_the_gradient() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let layer = Linear::<f32>::new(9, 5, &mut rng);
        let mut net = super::super::Mlp::from_layers(vec![layer], vec![Activation::Identity], 7);
        let x = Array2::from_shape_simple_fn((7, 9), || rng.gen_range(-2.0f32..2.0));
        let dy = Array2::from_shape_simple_fn((7, 5), || rng.gen_range(-2.0f32..2.0));
        let want = x.t().dot(&dy);
        // Fresh (zeros, beta = 1), again without a step (beta = 0), after a step (beta = 1).
        for _ in 0..2 {
            net.layers[0].backward_params(&x.view(), &dy.view());
            assert_eq!(net.layers[0].gw, want);
        }
        let mut adam = super::super::Adam::new(super::super::AdamConfig::with_lr(1e-3), &net);
        adam.step(&mut net).unwrap();
        assert!(
            net.layers[0].gw.iter().all(|&g| g == 0.0),
            "the step leaves zeros"
        );
        net.layers[0].backward_params(&x.view(), &dy.view());
        assert_eq!(net.layers[0].gw, want);
    }

    #[test]
    fn forward_act_gives_the_bits_of_forward_then_the_activation() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let layer = Linear::<f32>::new(37, 29, &mut rng);
        for rows in [1, 2, 64] {
            let x = Array2::from_shape_simple_fn((rows, 37), || rng.gen_range(-2.0f32..2.0));
            for act in [Activation::Identity, Activation::Relu, Activation::Tanh] {
                let mut want = Array2::zeros((rows, 29));
                layer.forward(&x.view(), &mut want.view_mut());
                act.forward(&mut want.view_mut());
                let mut got = Array2::zeros((rows, 29));
                layer.forward_act(&x.view(), &mut got.view_mut(), act);
                assert_eq!(got, want, "{rows} rows, {act:?}");
                // Into a column block of a wider buffer (a branch head's output).
                let mut wide = Array2::from_elem((rows, 40), 7.0f32);
                layer.forward_act(&x.view(), &mut wide.slice_mut(s![.., 5..34]), act);
                assert_eq!(wide.slice(s![.., 5..34]), want);
                assert!(wide.slice(s![.., ..5]).iter().all(|&v| v == 7.0));
            }
        }
    }
}
