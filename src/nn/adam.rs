//! Adam (Kingma & Ba 2015, PyTorch's formulation, bias corrections folded into one factor) with optional gradient norm clipping,
//! per parameter tensor (BDQ's reference clips each variable's gradient to norm 10) or
//! over all of them at once (TensorFlow's `clip_by_global_norm`, DecQN's 40).

use super::io::{self, Tensor, WeightsError};
use super::{Network, Scalar};
use ndarray::{Array1, Array2};
use safetensors::SafeTensors;
use std::path::Path;

/// Adam's constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdamConfig {
    /// Learning rate.
    pub lr: f64,
    /// First-moment decay.
    pub beta1: f64,
    /// Second-moment decay.
    pub beta2: f64,
    /// Denominator constant.
    pub eps: f64,
    /// Clip each parameter tensor's gradient to this L2 norm before the step.
    pub clip_norm: Option<f64>,
    /// Scale all gradients together so that their joint L2 norm is at most this
    /// (`clip_by_global_norm`; computed on the raw gradients, like the per-tensor norm).
    pub global_clip_norm: Option<f64>,
}

impl AdamConfig {
    /// PyTorch/TensorFlow defaults (0.9, 0.999, 1e-8) at learning rate `lr`.
    pub fn with_lr(lr: f64) -> AdamConfig {
        AdamConfig {
            lr,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
            clip_norm: None,
            global_clip_norm: None,
        }
    }
}

#[derive(Debug, Clone)]
struct Moments<F> {
    mw: Array2<F>,
    vw: Array2<F>,
    mb: Array1<F>,
    vb: Array1<F>,
}

/// Adam state for one network (moments preallocated in the network's layer order).
#[derive(Debug, Clone)]
pub struct Adam<F> {
    /// The constants.
    pub cfg: AdamConfig,
    moments: Vec<Moments<F>>,
    t: i32,
}

/// A gradient was NaN or infinite.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("non-finite gradient in layer {layer}")]
pub struct NonFiniteGradient {
    /// Index of the layer in the network's order.
    pub layer: usize,
}

impl<F: Scalar> Adam<F> {
    /// Zero moments shaped like `net`.
    pub fn new<N: Network<F>>(cfg: AdamConfig, net: &N) -> Adam<F> {
        let moments = net
            .linears()
            .map(|l| Moments {
                mw: Array2::zeros(l.w.dim()),
                vw: Array2::zeros(l.w.dim()),
                mb: Array1::zeros(l.b.dim()),
                vb: Array1::zeros(l.b.dim()),
            })
            .collect();
        Adam { cfg, moments, t: 0 }
    }

    /// One step on the gradients stored in `net`'s layers.
    pub fn step<N: Network<F>>(&mut self, net: &mut N) -> Result<(), NonFiniteGradient> {
        super::profile::count_params_stepped(|| net.num_params());
        super::profile::timed(super::profile::Section::Adam, || self.step_untimed(net))
    }

    fn step_untimed<N: Network<F>>(&mut self, net: &mut N) -> Result<(), NonFiniteGradient> {
        self.t += 1;
        let c = self.cfg;
        let (b1, b2) = (F::of(c.beta1), F::of(c.beta2));
        let (one_b1, one_b2) = (F::one() - b1, F::one() - b2);
        // PyTorch's step, p - lr/bc1 m / (sqrt(v)/sqrt(bc2) + eps), with numerator and
        // denominator multiplied by sqrt(bc2) (Kingma & Ba's "more efficient" order, Sec. 2,
        // keeping PyTorch's eps): p - (lr sqrt(bc2)/bc1) m / (sqrt(v) + eps sqrt(bc2)). The
        // same function of m and v, one division per element instead of two; it rounds
        // differently (the regression gate judged the change: docs/performance.md).
        let bc1 = 1.0 - c.beta1.powi(self.t);
        let bc2 = 1.0 - c.beta2.powi(self.t);
        let lr = crate::planted::learning_rate(c.lr);
        let step = F::of(lr * bc2.sqrt() / bc1);
        let eps = F::of(c.eps * bc2.sqrt());
        let global = match c.global_clip_norm {
            Some(clip) => Some(global_clip_scale(net, clip)?),
            None => None,
        };
        for (layer, (lin, m)) in net.linears_mut().zip(self.moments.iter_mut()).enumerate() {
            let mut scale_w = clip_scale(lin.gw.as_slice().expect(CONTIGUOUS), c.clip_norm)
                .ok_or(NonFiniteGradient { layer })?;
            let mut scale_b = clip_scale(lin.gb.as_slice().expect(CONTIGUOUS), c.clip_norm)
                .ok_or(NonFiniteGradient { layer })?;
            if let Some(g) = global {
                scale_w = scale_w * g;
                scale_b = scale_b * g;
            }
            let (w, gw, b, gb) = lin.take_grads();
            adam_slice(
                as_slices(w, gw, &mut m.mw, &mut m.vw),
                scale_w,
                (b1, b2, one_b1, one_b2, step, eps),
            );
            adam_slice(
                as_slices(b, gb, &mut m.mb, &mut m.vb),
                scale_b,
                (b1, b2, one_b1, one_b2, step, eps),
            );
        }
        Ok(())
    }

    /// Steps taken so far (Adam's `t`).
    pub fn steps(&self) -> i32 {
        self.t
    }

    /// Appends the moments as `{prefix}.{layer}.{m_w,v_w,m_b,v_b}` (checkpoints).
    pub fn collect(&self, prefix: &str, out: &mut Vec<Tensor>) {
        for (i, m) in self.moments.iter().enumerate() {
            io::push_tensor(format!("{prefix}.{i}.m_w"), &m.mw, out);
            io::push_tensor(format!("{prefix}.{i}.v_w"), &m.vw, out);
            io::push_tensor(format!("{prefix}.{i}.m_b"), &m.mb, out);
            io::push_tensor(format!("{prefix}.{i}.v_b"), &m.vb, out);
        }
    }

    /// Puts back moments written by [`Adam::collect`] and the step count `t`.
    pub fn load(
        &mut self,
        path: &Path,
        st: &SafeTensors,
        prefix: &str,
        t: i32,
    ) -> Result<(), WeightsError> {
        for (i, m) in self.moments.iter_mut().enumerate() {
            io::load_tensor(path, st, &format!("{prefix}.{i}.m_w"), &mut m.mw)?;
            io::load_tensor(path, st, &format!("{prefix}.{i}.v_w"), &mut m.vw)?;
            io::load_tensor(path, st, &format!("{prefix}.{i}.m_b"), &mut m.mb)?;
            io::load_tensor(path, st, &format!("{prefix}.{i}.v_b"), &mut m.vb)?;
        }
        self.t = t;
        Ok(())
    }
}

const CONTIGUOUS: &str = "owned arrays are contiguous";

type Slices<'a, F> = (&'a mut [F], &'a mut [F], &'a mut [F], &'a mut [F]);

/// Parameters, gradients and moments as plain slices (all are owned, contiguous arrays),
/// so the update loop vectorises.
fn as_slices<'a, F: Scalar, D: ndarray::Dimension>(
    p: &'a mut ndarray::Array<F, D>,
    g: &'a mut ndarray::Array<F, D>,
    m: &'a mut ndarray::Array<F, D>,
    v: &'a mut ndarray::Array<F, D>,
) -> Slices<'a, F> {
    const C: &str = "owned arrays are contiguous";
    (
        p.as_slice_mut().expect(C),
        g.as_slice_mut().expect(C),
        m.as_slice_mut().expect(C),
        v.as_slice_mut().expect(C),
    )
}

/// `m <- b1 m + (1-b1) g; v <- b2 v + (1-b2) g^2; p <- p - step m / (sqrt(v) + eps)` with
/// `g` scaled by the clip factor `s`, leaving `g` zero; `step` and `eps` carry both bias
/// corrections (see `step_untimed`), so there is one division per element. Compiled for
/// AVX-512 and AVX2 as well and picked at run time (the crate's baseline is SSE2 for
/// portability): the same IEEE operations in the same order, so every lane gives the bits
/// the scalar loop gives.
#[multiversion::multiversion(targets = "simd")]
fn adam_slice<F: Scalar>(
    (p, g, m, v): Slices<'_, F>,
    s: F,
    (b1, b2, one_b1, one_b2, step, eps): (F, F, F, F, F, F),
) {
    let n = p.len();
    let (g, m, v) = (&mut g[..n], &mut m[..n], &mut v[..n]);
    // Indexed over equal-length slices: no bounds checks, so the loop vectorises. The
    // gradient is consumed: zeros are left for the next backward to add onto.
    for i in 0..n {
        let g = std::mem::replace(&mut g[i], F::zero()) * s;
        m[i] = b1 * m[i] + one_b1 * g;
        v[i] = b2 * v[i] + one_b2 * g * g;
        p[i] = p[i] - step * m[i] / (v[i].sqrt() + eps);
    }
}

/// Seconds that moving Adam's bytes for `params` parameters takes at best: read weight,
/// gradient and both moments, write them back (32 bytes a parameter, what
/// [`adam_slice`] moves), with no arithmetic beyond an add, on a working set of the same
/// size (the best of `reps` passes after one warm-up). `bench agent` sets Adam's measured
/// time beside it: when the two are close, Adam is bound by memory and only fewer bytes
/// would make it faster.
pub fn memory_floor_seconds(params: usize, reps: usize) -> f64 {
    let n = params.max(1);
    let (mut p, mut g, mut m, mut v) = (
        vec![1.0f32; n],
        vec![0.0f32; n],
        vec![1.0f32; n],
        vec![1.0f32; n],
    );
    let mut best = f64::INFINITY;
    for rep in 0..=reps.max(1) {
        let t = std::time::Instant::now();
        touch_like_adam(&mut p, &mut g, &mut m, &mut v);
        std::hint::black_box((&p, &g, &m, &v));
        if rep > 0 {
            best = best.min(t.elapsed().as_secs_f64());
        }
    }
    best
}

#[multiversion::multiversion(targets = "simd")]
fn touch_like_adam(p: &mut [f32], g: &mut [f32], m: &mut [f32], v: &mut [f32]) {
    let n = p.len();
    let (g, m, v) = (&mut g[..n], &mut m[..n], &mut v[..n]);
    for i in 0..n {
        let gi = std::mem::replace(&mut g[i], 0.0);
        m[i] += gi;
        v[i] += gi;
        p[i] += gi;
    }
}

/// The factor that brings the gradient to at most `clip` in L2 norm (1 without clipping);
/// None if the gradient is not finite. Multiversioned like [`adam_slice`]; the 16
/// partial sums are the same in every version.
fn clip_scale<F: Scalar>(g: &[F], clip: Option<f64>) -> Option<F> {
    let sq = sum_of_squares(g);
    if !sq.is_finite() {
        return None;
    }
    Some(match clip {
        Some(c) if sq.sqrt() > c => F::of(c / sq.sqrt()),
        _ => F::one(),
    })
}

/// The factor that brings all of `net`'s gradients together to at most `clip` in L2 norm
/// (TensorFlow's `clip_norm / max(norm, clip_norm)`); Err names the first non-finite layer.
fn global_clip_scale<F: Scalar, N: Network<F>>(net: &N, clip: f64) -> Result<F, NonFiniteGradient> {
    let mut sq = 0.0;
    for (layer, lin) in net.linears().enumerate() {
        let s = sum_of_squares(lin.gw.as_slice().expect(CONTIGUOUS))
            + sum_of_squares(lin.gb.as_slice().expect(CONTIGUOUS));
        if !s.is_finite() {
            return Err(NonFiniteGradient { layer });
        }
        sq += s;
    }
    Ok(if sq.sqrt() > clip {
        F::of(clip / sq.sqrt())
    } else {
        F::one()
    })
}

#[multiversion::multiversion(targets = "simd")]
fn sum_of_squares<F: Scalar>(g: &[F]) -> f64 {
    // 16 independent partial sums: a single running sum is a serial dependency chain
    // that cost more than the whole Adam update.
    let mut acc = [F::zero(); 16];
    let chunks = g.chunks_exact(16);
    let rest = chunks.remainder();
    for c in chunks {
        for k in 0..16 {
            acc[k] = acc[k] + c[k] * c[k];
        }
    }
    acc.iter().fold(0.0, |s, a| s + a.f64()) + rest.iter().map(|x| x.f64() * x.f64()).sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nn::{Activation, Mlp};
    use ndarray::Array2;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A small MLP with the gradient of a large output gradient stored in its layers.
    fn with_grads() -> Mlp<f32> {
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut net = Mlp::<f32>::new(
            &[4, 8, 3],
            Activation::Relu,
            Activation::Identity,
            5,
            &mut rng,
        );
        let x = Array2::from_shape_simple_fn((5, 4), || rng.gen_range(-1.0f32..1.0));
        net.forward_from(&x.view());
        net.output_grad_mut(5)
            .iter_mut()
            .for_each(|g| *g = rng.gen_range(-50.0f32..50.0));
        net.backward(5, true, false);
        net
    }

    #[test]
    fn global_clipping_scales_every_gradient_by_one_factor() {
        let norm = |n: &Mlp<f32>| {
            n.linears()
                .flat_map(|l| l.gw.iter().chain(l.gb.iter()))
                .map(|&g| g as f64 * g as f64)
                .sum::<f64>()
                .sqrt()
        };
        let mut clipped = with_grads();
        let raw = norm(&clipped);
        let clip = raw / 7.0;
        assert!(raw > 1.0, "{raw}");
        // The same step by hand: every gradient times clip / norm, then an unclipped step.
        let mut by_hand = clipped.clone();
        let s: f32 = global_clip_scale(&clipped, clip).unwrap();
        assert!((s as f64 - 1.0 / 7.0).abs() < 1e-5, "{s}");
        for l in by_hand.linears_mut() {
            l.gw.iter_mut().for_each(|g| *g *= s);
            l.gb.iter_mut().for_each(|g| *g *= s);
        }
        let cfg = AdamConfig::with_lr(0.01);
        let mut a = Adam::new(
            AdamConfig {
                global_clip_norm: Some(clip),
                ..cfg
            },
            &clipped,
        );
        let mut b = Adam::new(cfg, &by_hand);
        a.step(&mut clipped).unwrap();
        b.step(&mut by_hand).unwrap();
        for (x, y) in clipped.linears().zip(by_hand.linears()) {
            assert_eq!(x.w, y.w);
            assert_eq!(x.b, y.b);
        }
        // Below the threshold nothing is scaled.
        let mut free = with_grads();
        let mut loose = free.clone();
        let mut a = Adam::new(cfg, &free);
        let mut b = Adam::new(
            AdamConfig {
                global_clip_norm: Some(raw * 2.0),
                ..cfg
            },
            &loose,
        );
        a.step(&mut free).unwrap();
        b.step(&mut loose).unwrap();
        for (x, y) in free.linears().zip(loose.linears()) {
            assert_eq!(x.w, y.w);
        }
    }

    #[test]
    fn steps_follow_pytorchs_adam_written_out_in_f64() {
        // PyTorch's torch.optim.Adam, in f64 by hand: m, v, then
        // p - lr/bc1 m / (sqrt(v)/sqrt(bc2) + eps). The folded f32 loop must stay within
        // rounding of it over many steps, including the first (bias corrections largest)
        // and gradients whose v is near eps^2 (where eps's correction matters).
        let mut net = with_grads();
        let cfg = AdamConfig {
            eps: 1e-3,
            ..AdamConfig::with_lr(0.01)
        };
        let mut adam = Adam::new(cfg, &net);
        let mut p: Vec<f64> = net
            .linears()
            .flat_map(|l| l.w.iter())
            .map(|&x| x as f64)
            .collect();
        let (mut m, mut v) = (vec![0.0f64; p.len()], vec![0.0f64; p.len()]);
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        for t in 1..=30 {
            let scale = if t % 2 == 0 { 1e-4 } else { 3.0 };
            let grads: Vec<Vec<f32>> = net
                .linears()
                .map(|l| {
                    (0..l.gw.len())
                        .map(|_| rng.gen_range(-1.0f32..1.0) * scale)
                        .collect()
                })
                .collect();
            for (l, g) in net.linears_mut().zip(&grads) {
                l.gw.iter_mut().zip(g).for_each(|(x, &y)| *x = y);
                l.gb.fill(0.0);
            }
            adam.step(&mut net).unwrap();
            let (bc1, bc2) = (1.0 - 0.9f64.powi(t), 1.0 - 0.999f64.powi(t));
            for (i, &g) in grads.iter().flatten().enumerate() {
                let g = g as f64;
                m[i] = 0.9 * m[i] + 0.1 * g;
                v[i] = 0.999 * v[i] + 0.001 * g * g;
                p[i] -= 0.01 / bc1 * m[i] / (v[i].sqrt() / bc2.sqrt() + 1e-3);
            }
            let ours = net.linears().flat_map(|l| l.w.iter());
            for (i, (&x, &y)) in ours.zip(&p).enumerate() {
                assert!(
                    (x as f64 - y).abs() < 1e-5 * (1.0 + y.abs()),
                    "step {t}, {i}: {x} vs {y}"
                );
            }
        }
    }
}
