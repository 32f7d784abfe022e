//! A multi-layer perceptron with forward caches for a maximum batch size.

use super::linear::{Activation, Linear};
use super::{Network, Scalar};
use ndarray::{s, Array2, ArrayView2, ArrayViewMut2};
use rand_chacha::ChaCha8Rng;

/// Layers with one activation after each, plus the buffers of the last forward and
/// backward (outputs `ys[l]` of layer `l - 1`, `ys[0]` = input; gradients `ds` alike).
#[derive(Debug, Clone)]
pub struct Mlp<F> {
    /// The layers.
    pub layers: Vec<Linear<F>>,
    /// Activation after each layer.
    pub acts: Vec<Activation>,
    ys: Vec<Array2<F>>,
    ds: Vec<Array2<F>>,
    batch: usize,
}

impl<F: Scalar> Mlp<F> {
    /// `sizes = [in, h1, ..., out]`; `hidden` after every hidden layer, `output` after
    /// the last; buffers for up to `max_batch` rows.
    pub fn new(
        sizes: &[usize],
        hidden: Activation,
        output: Activation,
        max_batch: usize,
        rng: &mut ChaCha8Rng,
    ) -> Mlp<F> {
        assert!(sizes.len() >= 2, "an MLP needs an input and an output size");
        let n = sizes.len() - 1;
        let layers = (0..n)
            .map(|i| Linear::new(sizes[i], sizes[i + 1], rng))
            .collect();
        let acts = (0..n)
            .map(|i| if i + 1 == n { output } else { hidden })
            .collect();
        Mlp::from_layers(layers, acts, max_batch)
    }

    /// An MLP around given layers.
    pub fn from_layers(layers: Vec<Linear<F>>, acts: Vec<Activation>, max_batch: usize) -> Mlp<F> {
        assert_eq!(layers.len(), acts.len());
        let mut widths = vec![layers[0].fan_in()];
        widths.extend(layers.iter().map(|l| l.fan_out()));
        let bufs = || {
            widths
                .iter()
                .map(|&w| Array2::zeros((max_batch, w)))
                .collect()
        };
        Mlp {
            layers,
            acts,
            ys: bufs(),
            ds: bufs(),
            batch: 0,
        }
    }

    /// Largest batch the buffers hold.
    pub fn max_batch(&self) -> usize {
        self.ys[0].nrows()
    }

    /// Mutable input buffer for `batch` rows: write the input here, then [`Mlp::forward`]
    /// (avoids a copy when the caller assembles the input anyway).
    pub fn input_mut(&mut self, batch: usize) -> ArrayViewMut2<'_, F> {
        self.ys[0].slice_mut(s![..batch, ..])
    }

    /// Forward of the first `batch` rows of the input buffer; returns the output.
    pub fn forward(&mut self, batch: usize) -> ArrayView2<'_, F> {
        assert!(
            batch <= self.max_batch(),
            "batch {batch} exceeds the buffers"
        );
        self.batch = batch;
        for (l, layer) in self.layers.iter().enumerate() {
            let (lo, hi) = self.ys.split_at_mut(l + 1);
            let x = lo[l].slice(s![..batch, ..]);
            let mut y = hi[0].slice_mut(s![..batch, ..]);
            layer.forward_act(&x, &mut y, self.acts[l]);
        }
        self.output()
    }

    /// Copies `x` into the input buffer and runs the forward.
    pub fn forward_from(&mut self, x: &ArrayView2<F>) -> ArrayView2<'_, F> {
        let b = x.nrows();
        self.input_mut(b).assign(x);
        self.forward(b)
    }

    /// Output of the last forward.
    pub fn output(&self) -> ArrayView2<'_, F> {
        self.ys[self.ys.len() - 1].slice(s![..self.batch, ..])
    }

    /// Buffer for dLoss/dOutput of the first `batch` rows of the last forward (`batch`
    /// may be smaller than the forward's, e.g. when the forward also ran on next states).
    pub fn output_grad_mut(&mut self, batch: usize) -> ArrayViewMut2<'_, F> {
        let last = self.ds.len() - 1;
        self.ds[last].slice_mut(s![..batch, ..])
    }

    /// The output of the last forward and the output-gradient buffer for `batch` rows,
    /// together (heads stacked on the MLP read one and write the other).
    pub fn output_and_grad_mut(
        &mut self,
        batch: usize,
    ) -> (ArrayView2<'_, F>, ArrayViewMut2<'_, F>) {
        let last = self.ys.len() - 1;
        (
            self.ys[last].slice(s![..batch, ..]),
            self.ds[last].slice_mut(s![..batch, ..]),
        )
    }

    /// Backward from the output gradient in [`Mlp::output_grad_mut`] over `batch` rows.
    /// `param_grads`: write each layer's `gw`/`gb`; `input_grad`: compute dLoss/dInput
    /// (read it with [`Mlp::input_grad`]).
    pub fn backward(&mut self, batch: usize, param_grads: bool, input_grad: bool) {
        assert!(
            batch <= self.batch,
            "backward over more rows than the forward"
        );
        for l in (0..self.layers.len()).rev() {
            let (dlo, dhi) = self.ds.split_at_mut(l + 1);
            let mut dz = dhi[0].slice_mut(s![..batch, ..]);
            let y = self.ys[l + 1].slice(s![..batch, ..]);
            self.acts[l].backward(&y, &mut dz);
            if param_grads {
                let x = self.ys[l].slice(s![..batch, ..]);
                self.layers[l].backward_params(&x, &dz.view());
            }
            if l > 0 || input_grad {
                let mut dx = dlo[l].slice_mut(s![..batch, ..]);
                self.layers[l].backward_input(&dz.view(), &mut dx);
            }
        }
    }

    /// dLoss/dInput of the last backward with `input_grad`.
    pub fn input_grad(&self, batch: usize) -> ArrayView2<'_, F> {
        self.ds[0].slice(s![..batch, ..])
    }

    /// FLOPs of a forward over `batch` rows.
    pub fn forward_flops(&self, batch: usize) -> u64 {
        self.layers.iter().map(|l| l.forward_flops(batch)).sum()
    }

    /// Converts to another float type with buffers for `max_batch` rows.
    pub fn cast<G: Scalar>(&self, max_batch: usize) -> Mlp<G> {
        Mlp::from_layers(
            self.layers.iter().map(|l| l.cast()).collect(),
            self.acts.clone(),
            max_batch,
        )
    }
}

impl<F: Scalar> Network<F> for Mlp<F> {
    fn linears(&self) -> impl Iterator<Item = &Linear<F>> {
        self.layers.iter()
    }
    fn linears_mut(&mut self) -> impl Iterator<Item = &mut Linear<F>> {
        self.layers.iter_mut()
    }
}
