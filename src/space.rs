//! Action spaces, where environments and agents meet: the observation length and action
//! box an agent is built for, and the discretiser that maps per-dimension bin indices to
//! continuous actions and back.

/// What an agent is built for: the observation length and the action box.
#[derive(Debug, Clone, Copy)]
pub struct Spaces<'a> {
    /// Length of the observation vector.
    pub obs_dim: usize,
    /// Lower action bounds, one per dimension.
    pub action_low: &'a [f64],
    /// Upper action bounds.
    pub action_high: &'a [f64],
}

/// Bin `j` of `n` in dimension `d` is `low_d + j (high_d - low_d) / (n - 1)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Discretiser {
    low: Vec<f64>,
    step: Vec<f64>,
    bins: usize,
}

impl Discretiser {
    /// A discretiser with `bins >= 2` values per dimension over `[low, high]`.
    pub fn new(low: &[f64], high: &[f64], bins: usize) -> Discretiser {
        assert!(
            bins >= 2,
            "a discretiser needs at least 2 bins per dimension"
        );
        assert_eq!(
            low.len(),
            high.len(),
            "low and high must have one value per dimension"
        );
        let step = low
            .iter()
            .zip(high)
            .map(|(l, h)| (h - l) / (bins - 1) as f64)
            .collect();
        Discretiser {
            low: low.to_vec(),
            step,
            bins,
        }
    }

    /// Bins per dimension.
    pub fn bins(&self) -> usize {
        self.bins
    }

    /// Number of action dimensions.
    pub fn dims(&self) -> usize {
        self.low.len()
    }

    /// The continuous value of bin `j` in dimension `d`.
    #[inline]
    pub fn value(&self, d: usize, j: usize) -> f64 {
        debug_assert!(j < self.bins);
        self.low[d] + j as f64 * self.step[d]
    }

    /// Writes the continuous action of `indices` into `action`.
    pub fn to_action<I: Copy + Into<usize>>(&self, indices: &[I], action: &mut [f64]) {
        assert_eq!(indices.len(), self.dims());
        assert_eq!(action.len(), self.dims());
        for (d, (a, &j)) in action.iter_mut().zip(indices).enumerate() {
            *a = self.value(d, j.into());
        }
    }

    /// The nearest bin to the continuous value `x` in dimension `d` (clamped to the range).
    pub fn nearest(&self, d: usize, x: f64) -> usize {
        let j = ((x - self.low[d]) / self.step[d]).round();
        j.clamp(0.0, (self.bins - 1) as f64) as usize
    }

    /// Size of the joint discrete action space, `bins^dims`, as f64 (it overflows integers).
    pub fn joint_size(&self) -> f64 {
        (self.bins as f64).powi(self.dims() as i32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_span_the_bounds_exactly() {
        let d = Discretiser::new(&[-1.0, -0.4], &[1.0, 0.4], 25);
        assert_eq!(d.value(0, 0), -1.0);
        assert_eq!(d.value(0, 24), 1.0);
        assert_eq!(d.value(0, 12), 0.0);
        assert!((d.value(1, 24) - 0.4).abs() < 1e-15);
        let mut a = [0.0; 2];
        d.to_action(&[6u8, 18u8], &mut a);
        assert_eq!(a[0], -1.0 + 6.0 * (2.0 / 24.0));
        assert_eq!(d.nearest(0, a[0]), 6);
        assert_eq!(d.nearest(1, 9.0), 24);
        assert_eq!(d.nearest(1, -9.0), 0);
    }

    #[test]
    fn joint_size_matches_the_papers_table_1() {
        let n =
            |dims: usize| Discretiser::new(&vec![-1.0; dims], &vec![1.0; dims], 25).joint_size();
        assert_eq!(n(1), 25.0);
        // The paper prints 3.9e4 for BipedalWalker's 4 dims; 25^4 = 390625 is 3.9e5.
        assert_eq!(format!("{:.1e}", n(4)), "3.9e5");
        assert_eq!(format!("{:.1e}", n(6)), "2.4e8");
        assert_eq!(format!("{:.1e}", n(8)), "1.5e11");
        assert_eq!(format!("{:.1e}", n(17)), "5.8e23");
    }
}
