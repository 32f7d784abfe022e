//! Small dense networks on ndarray with hand-written backpropagation: linear layers,
//! ReLU/tanh, an MLP with preallocated forward caches, Adam, losses, PyTorch-style
//! initialisation, hard/soft target updates and safetensors save/load.
//!
//! Everything is generic over [`Scalar`] (f32 for training, f64 for the finite-difference
//! gradient checks) and nothing in a forward/backward/Adam step allocates: buffers are
//! sized for a maximum batch at construction and sliced to the batch in use.

pub mod adam;
#[allow(unsafe_code)]
pub mod denormal;
#[allow(unsafe_code)]
pub mod gemm;
pub mod io;
pub mod linear;
pub mod loss;
pub mod mlp;
pub mod profile;
pub mod scalar;

pub use adam::{Adam, AdamConfig};
pub use linear::{Activation, Linear};
pub use mlp::Mlp;
pub use scalar::Scalar;

/// A network made of [`Linear`] layers, visited in a fixed order (for Adam, target
/// updates and save/load).
pub trait Network<F: Scalar> {
    /// The layers in a fixed order.
    fn linears(&self) -> impl Iterator<Item = &Linear<F>>;
    /// The same layers, mutably, in the same order.
    fn linears_mut(&mut self) -> impl Iterator<Item = &mut Linear<F>>;

    /// Number of trainable scalars.
    fn num_params(&self) -> usize {
        self.linears().map(|l| l.w.len() + l.b.len()).sum()
    }

    /// True when every weight is finite.
    fn all_finite(&self) -> bool {
        self.linears()
            .all(|l| l.w.iter().all(|x| x.is_finite()) && l.b.iter().all(|x| x.is_finite()))
    }
}

/// Hard target update: `target <- online`.
pub fn hard_update<F: Scalar, N: Network<F>>(target: &mut N, online: &N) {
    profile::timed(profile::Section::Target, || {
        for (t, o) in target.linears_mut().zip(online.linears()) {
            t.w.assign(&o.w);
            t.b.assign(&o.b);
        }
    })
}

/// Soft (Polyak) target update: `target <- tau * online + (1 - tau) * target`.
pub fn soft_update<F: Scalar, N: Network<F>>(target: &mut N, online: &N, tau: F) {
    let keep = F::one() - tau;
    const C: &str = "owned arrays are contiguous";
    profile::timed(profile::Section::Target, || {
        for (t, o) in target.linears_mut().zip(online.linears()) {
            polyak(
                t.w.as_slice_mut().expect(C),
                o.w.as_slice().expect(C),
                tau,
                keep,
            );
            polyak(
                t.b.as_slice_mut().expect(C),
                o.b.as_slice().expect(C),
                tau,
                keep,
            );
        }
    })
}

/// `t <- keep t + tau o`, multiversioned like the update loops (same bits in every version).
#[multiversion::multiversion(targets = "simd")]
fn polyak<F: Scalar>(t: &mut [F], o: &[F], tau: F, keep: F) {
    t.iter_mut()
        .zip(o)
        .for_each(|(t, &o)| *t = keep * *t + tau * o);
}
