//! Regression losses: value and derivative w.r.t. the prediction.

use super::Scalar;

/// Which regression loss a TD update minimises.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LossKind {
    /// `(q - y)^2` (BDQ's reference and TD3's MSE).
    SquaredError,
    /// Huber with threshold 1: quadratic `0.5 e^2` inside, linear `|e| - 0.5` outside.
    Huber,
}

impl LossKind {
    /// Loss of the error `e = prediction - target` and its derivative d/de.
    #[inline]
    pub fn value_and_grad<F: Scalar>(self, e: F) -> (F, F) {
        match self {
            LossKind::SquaredError => (e * e, e + e),
            LossKind::Huber => {
                let half = F::of(0.5);
                if e.abs() <= F::one() {
                    (half * e * e, e)
                } else {
                    (e.abs() - half, e.signum())
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        for kind in [LossKind::SquaredError, LossKind::Huber] {
            for &e in &[-3.0f64, -0.7, 0.2, 0.9, 2.5] {
                let h = 1e-6;
                let fd = (kind.value_and_grad(e + h).0 - kind.value_and_grad(e - h).0) / (2.0 * h);
                let (_, g) = kind.value_and_grad(e);
                assert!((fd - g).abs() < 1e-6, "{kind:?} at {e}: fd {fd} vs {g}");
            }
        }
        assert_eq!(LossKind::Huber.value_and_grad(3.0f64), (2.5, 1.0));
        assert_eq!(LossKind::SquaredError.value_and_grad(3.0f64), (9.0, 6.0));
    }
}
