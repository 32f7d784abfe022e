//! Where an update's time goes: a per-thread clock that the matrix products, Adam, the
//! replay gather and the target updates charge while it is switched on. `bench agent`
//! switches it on for one extra repetition after the timed ones; everything else never
//! does, and then a phase costs one thread-local read.
//!
//! The phases do not nest (no product runs inside Adam, the gather or a target update), so
//! their sum is at most the update's time and the remainder is the crate's own loops:
//! biases, activations, aggregation, losses, noise.

use std::cell::{Cell, RefCell};
use std::time::Instant;

/// A timed part of an update.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Section {
    /// Matrix products (every call of [`super::gemm::gemm`], the backend's packing and
    /// C scaling included).
    Gemm = 0,
    /// Adam steps (clipping included).
    Adam = 1,
    /// Minibatch sampling and the replay rows' gather.
    Gather = 2,
    /// Hard and soft target updates.
    Target = 3,
}

/// Number of [`Section`]s.
pub const PHASES: usize = 4;

/// One matrix product as the update issued it: `c (m x n) <- a (m x k) b (k x n)`, with
/// the element strides (row, column) of each operand and whether `beta` was zero.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ProductShape {
    /// Rows of `a` and `c`.
    pub m: usize,
    /// Columns of `a`, rows of `b`.
    pub k: usize,
    /// Columns of `b` and `c`.
    pub n: usize,
    /// Strides of `a`, `b` and `c` (transposed views and column blocks keep theirs).
    pub strides: [(usize, usize); 3],
    /// Addresses of the first elements of `a`, `b` and `c`, so that a replay can share
    /// memory between products the way the update did (one layer's output is the next
    /// one's input).
    pub addrs: [usize; 3],
    /// `c` was overwritten (beta = 0) rather than added onto.
    pub beta_zero: bool,
}

thread_local! {
    static ON: Cell<bool> = const { Cell::new(false) };
    static RECORDING: Cell<bool> = const { Cell::new(false) };
    static PRODUCTS: RefCell<Option<Vec<ProductShape>>> = const { RefCell::new(None) };
    static PARAMS_STEPPED: Cell<u64> = const { Cell::new(0) };
    static NANOS: [Cell<u64>; PHASES] = const {
        [Cell::new(0), Cell::new(0), Cell::new(0), Cell::new(0)]
    };
}

/// Switches this thread's clock on (with zeroed totals and counts) or off.
pub fn set_enabled(on: bool) {
    NANOS.with(|n| n.iter().for_each(|c| c.set(0)));
    PARAMS_STEPPED.with(|c| c.set(0));
    ON.with(|c| c.set(on));
}

/// Starts (with an empty list) or stops listing this thread's matrix products. Listing
/// allocates, so only benchmarks turn it on.
pub fn set_recording(on: bool) {
    PRODUCTS.with(|p| *p.borrow_mut() = on.then(Vec::new));
    RECORDING.with(|r| r.set(on));
}

/// The products listed since [`set_recording`]`(true)`; listing stops.
pub fn take_products() -> Vec<ProductShape> {
    RECORDING.with(|r| r.set(false));
    PRODUCTS.with(|p| p.borrow_mut().take()).unwrap_or_default()
}

/// Lists `shape` if listing is on (called by the GEMM wrapper).
#[inline]
pub fn note_product(shape: impl FnOnce() -> ProductShape) {
    if !RECORDING.with(Cell::get) {
        return;
    }
    PRODUCTS.with(|p| {
        if let Some(list) = p.borrow_mut().as_mut() {
            list.push(shape());
        }
    });
}

/// Counts the parameters an optimiser steps (`n`, asked only while the clock is on, so
/// that the update never pays for counting).
#[inline]
pub fn count_params_stepped(n: impl FnOnce() -> usize) {
    if ON.with(Cell::get) {
        PARAMS_STEPPED.with(|c| c.set(c.get() + n() as u64));
    }
}

/// Parameters stepped since [`set_enabled`]`(true)`.
pub fn params_stepped() -> u64 {
    PARAMS_STEPPED.with(Cell::get)
}

/// Nanoseconds charged to each phase (in [`Section`] order) since [`set_enabled`].
pub fn totals() -> [u64; PHASES] {
    NANOS.with(|n| std::array::from_fn(|i| n[i].get()))
}

/// Runs `f`, charging its wall time to `phase` when the clock is on.
#[inline]
pub fn timed<R>(phase: Section, f: impl FnOnce() -> R) -> R {
    if !ON.with(Cell::get) {
        return f();
    }
    let t = Instant::now();
    let r = f();
    let ns = t.elapsed().as_nanos() as u64;
    NANOS.with(|n| {
        let c = &n[phase as usize];
        c.set(c.get() + ns);
    });
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn charges_only_while_on_and_only_the_named_phase() {
        let spin = || {
            let t = Instant::now();
            while t.elapsed().as_micros() < 200 {}
        };
        set_enabled(false);
        timed(Section::Adam, spin);
        assert_eq!(totals(), [0; PHASES]);
        set_enabled(true);
        timed(Section::Adam, spin);
        let t = totals();
        assert!(t[Section::Adam as usize] >= 200_000, "{t:?}");
        assert_eq!(t[Section::Gemm as usize] + t[Section::Gather as usize], 0);
        set_enabled(false);
        assert_eq!(totals(), [0; PHASES]);
    }
}
