//! Proportional prioritised sampling over a replay buffer's slots (Schaul et al. 2016, as
//! DeepMind's Reverb `Prioritized` selector does it): slot `i` is drawn with probability
//! `p_i / sum_j p_j`, where `p_i` is the priority already raised to its exponent.
//!
//! A sum tree over a power-of-two number of leaves: every inner node holds the sum of its
//! two children, recomputed from them on every change, so the tree is a function of its
//! leaves alone and a checkpoint only needs the leaves. Leaves are f32 (what a checkpoint
//! stores), sums f64.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// The sum tree.
#[derive(Debug, Clone)]
pub struct SumTree {
    /// Number of leaves (a power of two, at least the capacity).
    width: usize,
    capacity: usize,
    /// `nodes[1]` is the root, `nodes[width + i]` leaf `i`; `nodes[0]` is unused.
    nodes: Vec<f64>,
}

impl SumTree {
    /// A tree for `capacity >= 1` slots, every priority 0.
    pub fn new(capacity: usize) -> SumTree {
        assert!(capacity >= 1, "a sum tree needs at least one slot");
        let width = capacity.next_power_of_two();
        SumTree {
            width,
            capacity,
            nodes: vec![0.0; 2 * width],
        }
    }

    /// Bytes a tree for `capacity` slots takes.
    pub fn bytes(capacity: usize) -> u64 {
        (capacity.max(1).next_power_of_two() as u64)
            .saturating_mul(2)
            .saturating_mul(8)
    }

    /// Slots.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Sets slot `i`'s priority (finite, >= 0) and the sums above it.
    pub fn set(&mut self, i: usize, priority: f32) {
        assert!(i < self.capacity, "slot {i} of {}", self.capacity);
        debug_assert!(priority.is_finite() && priority >= 0.0, "{priority}");
        let mut n = self.width + i;
        self.nodes[n] = priority as f64;
        while n > 1 {
            n /= 2;
            self.nodes[n] = self.nodes[2 * n] + self.nodes[2 * n + 1];
        }
    }

    /// Slot `i`'s priority.
    pub fn get(&self, i: usize) -> f32 {
        self.nodes[self.width + i] as f32
    }

    /// Sum of all priorities.
    pub fn total(&self) -> f64 {
        self.nodes[1]
    }

    /// Draws a slot among the first `len` with probability proportional to its priority;
    /// uniformly when they sum to 0. `len` must be at least 1.
    pub fn sample(&self, rng: &mut ChaCha8Rng, len: usize) -> usize {
        assert!(
            len >= 1 && len <= self.capacity,
            "sampling from {len} slots"
        );
        let total = self.total();
        if !total.is_finite() || total <= 0.0 {
            return rng.gen_range(0..len);
        }
        let mut u = rng.gen::<f64>() * total;
        let mut n = 1;
        while n < self.width {
            let left = self.nodes[2 * n];
            if u < left || self.nodes[2 * n + 1] <= 0.0 {
                n *= 2;
            } else {
                u -= left;
                n = 2 * n + 1;
            }
        }
        // Rounding can only land on a leaf of priority 0 next to the right one; slots past
        // `len` have priority 0 and are never reached while the sum is positive.
        (n - self.width).min(len - 1)
    }

    /// The priorities of slots `0..len`, in order (for checkpoints).
    pub fn leaves(&self, len: usize) -> impl Iterator<Item = f32> + '_ {
        self.nodes[self.width..self.width + len]
            .iter()
            .map(|&p| p as f32)
    }

    /// Puts back priorities written by [`SumTree::leaves`]; every other slot gets 0.
    pub fn restore(&mut self, leaves: &[f32]) {
        assert!(leaves.len() <= self.capacity);
        self.nodes.iter_mut().for_each(|x| *x = 0.0);
        for (slot, &p) in self.nodes[self.width..].iter_mut().zip(leaves) {
            *slot = p as f64;
        }
        for n in (1..self.width).rev() {
            self.nodes[n] = self.nodes[2 * n] + self.nodes[2 * n + 1];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn draws_follow_the_priorities_and_skip_zero_ones() {
        let mut t = SumTree::new(5);
        for (i, p) in [1.0, 0.0, 3.0, 4.0, 0.0].into_iter().enumerate() {
            t.set(i, p);
        }
        assert_eq!(t.total(), 8.0);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut counts = [0usize; 5];
        let n = 80_000;
        for _ in 0..n {
            counts[t.sample(&mut rng, 5)] += 1;
        }
        assert_eq!((counts[1], counts[4]), (0, 0), "{counts:?}");
        for (i, p) in [(0, 1.0), (2, 3.0), (3, 4.0)] {
            let f = counts[i] as f64 / n as f64;
            assert!((f - p / 8.0).abs() < 0.01, "slot {i}: {f} vs {}", p / 8.0);
        }
    }

    #[test]
    fn restoring_the_leaves_rebuilds_the_same_tree() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let mut t = SumTree::new(37);
        for _ in 0..500 {
            let i = rng.gen_range(0..30);
            t.set(i, rng.gen_range(0.0f32..2.0));
        }
        let leaves: Vec<f32> = t.leaves(30).collect();
        let mut u = SumTree::new(37);
        u.set(3, 9.0);
        u.restore(&leaves);
        assert_eq!(t.nodes, u.nodes, "the tree is a function of its leaves");
    }

    #[test]
    fn all_zero_priorities_sample_uniformly_within_len() {
        let t = SumTree::new(8);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        assert!((0..200).all(|_| t.sample(&mut rng, 3) < 3));
    }
}
