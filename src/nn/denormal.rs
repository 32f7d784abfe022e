//! Subnormal floats flushed to zero during updates.
//!
//! Late in training many gradients are tiny (ReLU units that rarely fire, a converged
//! value head): `g * g` in Adam's second moment underflows to a subnormal, and every
//! `sqrt`, multiply and GEMM that touches a subnormal takes a microcode assist costing
//! ~100 cycles on x86. Measured with `perf` on a Pendulum-v1 ABQ job of paper.yaml after
//! 60 episodes: 61% of the time in Adam's `sqrtps` and the multiply before it, and the
//! time per step rising from 0.9 ms (episode 5) to 2.1-2.4 ms (episodes 11-60) while a
//! fresh network's update costs 0.42 ms. TensorFlow (BDQ's reference code) runs its ops
//! with flush-to-zero on for the same reason.
//!
//! The mode is per thread and set only around a learning update, so the f64 physics of
//! the env (and Gymnasium conformance) are untouched.

/// While alive, this thread's SSE/AVX arithmetic flushes subnormal results to zero (FTZ)
/// and reads subnormal inputs as zero (DAZ); the previous mode comes back on drop. A no-op
/// off x86_64.
pub struct FlushDenormals {
    #[cfg(target_arch = "x86_64")]
    saved: u32,
}

#[cfg(target_arch = "x86_64")]
const FTZ_DAZ: u32 = 0x8000 | 0x0040;

impl FlushDenormals {
    /// Turns FTZ and DAZ on for this thread.
    #[allow(clippy::new_without_default)]
    pub fn new() -> FlushDenormals {
        #[cfg(target_arch = "x86_64")]
        {
            #[allow(deprecated)]
            // SAFETY: reading and writing MXCSR only changes how this thread rounds
            // subnormals; exception masks and rounding mode are kept as they were. SSE is
            // part of the x86_64 baseline.
            let saved = unsafe {
                let saved = std::arch::x86_64::_mm_getcsr();
                std::arch::x86_64::_mm_setcsr(saved | FTZ_DAZ);
                saved
            };
            FlushDenormals { saved }
        }
        #[cfg(not(target_arch = "x86_64"))]
        FlushDenormals {}
    }
}

impl Drop for FlushDenormals {
    fn drop(&mut self) {
        #[cfg(target_arch = "x86_64")]
        #[allow(deprecated)]
        // SAFETY: puts back the MXCSR value read in `new` on this same thread.
        unsafe {
            std::arch::x86_64::_mm_setcsr(self.saved)
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subnormals_are_zero_inside_and_kept_outside() {
        let tiny = std::hint::black_box(1e-20f32);
        assert!((tiny * tiny).is_subnormal());
        {
            let _g = FlushDenormals::new();
            let sq = std::hint::black_box(tiny) * std::hint::black_box(tiny);
            if cfg!(target_arch = "x86_64") {
                assert_eq!(sq, 0.0);
            }
        }
        let sq = std::hint::black_box(tiny) * std::hint::black_box(tiny);
        assert!(sq.is_subnormal(), "mode restored");
    }
}
