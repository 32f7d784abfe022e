//! The float types the networks run in.

use ndarray::{LinalgScalar, ScalarOperand};
use num_traits::Float;
use std::fmt::Debug;

/// f32 (training) or f64 (gradient checks).
pub trait Scalar:
    LinalgScalar + Float + ScalarOperand + Debug + Default + Send + Sync + 'static
{
    /// Converts from f64 (rounding for f32).
    fn of(x: f64) -> Self;
    /// Widens to f64.
    fn f64(self) -> f64;
    /// The safetensors dtype of this type.
    const DTYPE: safetensors::Dtype;
    /// Little-endian bytes of one value, appended to `out`.
    fn push_le(self, out: &mut Vec<u8>);
    /// Reads one value from little-endian bytes of the right length.
    fn from_le(bytes: &[u8]) -> Self;
}

impl Scalar for f32 {
    fn of(x: f64) -> f32 {
        x as f32
    }
    fn f64(self) -> f64 {
        self as f64
    }
    const DTYPE: safetensors::Dtype = safetensors::Dtype::F32;
    fn push_le(self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
    fn from_le(bytes: &[u8]) -> f32 {
        let mut b = [0u8; 4];
        b.copy_from_slice(bytes);
        f32::from_le_bytes(b)
    }
}

impl Scalar for f64 {
    fn of(x: f64) -> f64 {
        x
    }
    fn f64(self) -> f64 {
        self
    }
    const DTYPE: safetensors::Dtype = safetensors::Dtype::F64;
    fn push_le(self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
    fn from_le(bytes: &[u8]) -> f64 {
        let mut b = [0u8; 8];
        b.copy_from_slice(bytes);
        f64::from_le_bytes(b)
    }
}
