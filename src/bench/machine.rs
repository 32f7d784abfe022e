//! What a speed figure was measured on: the CPU, the BLAS backend and the kernel it picked,
//! and the large-SGEMM rate measured in the same process, so that figures from different
//! machines (or from one machine under different load) are never compared by accident.
//! Every bench report carries one [`MachineInfo`]; speeds are reported as ratios to its
//! SGEMM rate, and to the CPU's own f32 multiply-add peak ([`fma_peak`]), which no BLAS
//! library sets: a figure is then never only a fraction of a slow library.

use crate::nn::gemm;
use ndarray::Array2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::time::Instant;

/// The machine and its reference rate.
#[derive(Debug, Clone, Serialize)]
pub struct MachineInfo {
    /// `model name` of /proc/cpuinfo (None where it cannot be read).
    pub cpu_model: Option<String>,
    /// Logical CPUs the process may use.
    pub logical_cpus: usize,
    /// Whether the CPU reports AVX-512F (the SGEMM kernels differ by a factor ~2).
    pub avx512: bool,
    /// 1-, 5- and 15-minute load averages at the start (other work shares the cores).
    pub load_average: Option<[f64; 3]>,
    /// GEMM backend compiled in.
    pub blas_backend: String,
    /// The kernel the backend picked at run time (OpenBLAS core name).
    pub blas_kernel: Option<String>,
    /// The backend's build description (OpenBLAS config string).
    pub blas_config: Option<String>,
    /// `OPENBLAS_CORETYPE` if set (it forces an older kernel).
    pub openblas_coretype: Option<String>,
    /// Side of the square reference SGEMM.
    pub large_sgemm_size: usize,
    /// Its best rate over the repetitions, GFLOP/s, one thread.
    pub large_sgemm_gflops: f64,
    /// Every repetition's rate, in order (the spread shows how busy the machine was).
    pub large_sgemm_reps_gflops: Vec<f64>,
    /// The core's f32 multiply-add peak, measured (None off x86-64).
    pub fma_peak: Option<FmaPeak>,
}

/// One core's f32 fused multiply-add rate with every operand in registers: the arithmetic
/// limit of any matrix product on this CPU, whatever the library.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FmaPeak {
    /// The widest vector unit used: `avx512f`, `avx2+fma` or `sse2` (no FMA: mul + add).
    pub isa: &'static str,
    /// Best of the repetitions, GFLOP/s (a multiply-add counts 2).
    pub gflops: f64,
}

impl MachineInfo {
    /// Reads the machine facts and times an `n`^3 SGEMM `reps` times (at least once).
    pub fn measure(n: usize, reps: usize) -> MachineInfo {
        let reps_gflops = large_sgemm_reps(n, reps.max(1));
        let fma_peak = fma_peak(reps.max(1));
        let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
        MachineInfo {
            cpu_model: cpu_field(&cpuinfo, "model name"),
            logical_cpus: std::thread::available_parallelism().map_or(1, |n| n.get()),
            avx512: cpu_field(&cpuinfo, "flags")
                .is_some_and(|f| f.split_whitespace().any(|x| x == "avx512f")),
            load_average: load_average(),
            blas_backend: gemm::backend_name().to_string(),
            blas_kernel: gemm::blas_kernel(),
            blas_config: gemm::blas_config(),
            openblas_coretype: std::env::var("OPENBLAS_CORETYPE").ok(),
            large_sgemm_size: n,
            large_sgemm_gflops: reps_gflops.iter().cloned().fold(0.0, f64::max),
            large_sgemm_reps_gflops: reps_gflops,
            fma_peak,
        }
    }

    /// The header lines of a text report.
    pub fn describe(&self) -> String {
        let mut s = format!(
            "CPU: {} ({} logical CPUs{}), load average {}\nBLAS: {}, kernel {}\n",
            self.cpu_model.as_deref().unwrap_or("unknown"),
            self.logical_cpus,
            if self.avx512 { ", AVX-512" } else { "" },
            self.load_average.map_or("unknown".into(), |l| format!(
                "{:.2} {:.2} {:.2}",
                l[0], l[1], l[2]
            )),
            self.blas_backend,
            self.blas_kernel.as_deref().unwrap_or("-"),
        );
        if let Some(c) = &self.openblas_coretype {
            s.push_str(&format!(
                "OPENBLAS_CORETYPE={c} (an older kernel may run)\n"
            ));
        }
        let reps: Vec<String> = self
            .large_sgemm_reps_gflops
            .iter()
            .map(|g| format!("{g:.1}"))
            .collect();
        s.push_str(&format!(
            "large SGEMM {n}x{n}x{n}: {:.1} GFLOP/s best (reps: {}), one thread\n",
            self.large_sgemm_gflops,
            reps.join(", "),
            n = self.large_sgemm_size
        ));
        if let Some(p) = self.fma_peak {
            s.push_str(&format!(
                "CPU f32 multiply-add peak: {:.1} GFLOP/s ({}, operands in registers, one thread); \
                 the large SGEMM reaches {:.0}% of it\n",
                p.gflops,
                p.isa,
                100.0 * self.large_sgemm_gflops / p.gflops
            ));
        }
        s
    }
}

/// The best large-SGEMM rate of `reps` `n`^3 products, GFLOP/s: the reference a bench entry
/// is read against, measured next to it.
pub fn large_sgemm_gflops(n: usize, reps: usize) -> f64 {
    large_sgemm_reps(n, reps.max(1))
        .into_iter()
        .fold(0.0, f64::max)
}

/// Times the widest multiply-add loop this CPU runs (AVX-512F, else AVX2 with FMA, else
/// SSE2 multiply then add) over about 50 ms of this thread's CPU time, `reps` times, after
/// one untimed pass that brings the core to its clock. None off x86-64.
pub fn fma_peak(reps: usize) -> Option<FmaPeak> {
    #[cfg(target_arch = "x86_64")]
    {
        let (isa, lanes, run): (&'static str, usize, fn(u64) -> f32) =
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY (of the call through `run`): AVX-512F was detected at run time.
                ("avx512f", 16, |n| unsafe { peak::avx512(n) })
            } else if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                // SAFETY: AVX2 and FMA were detected at run time.
                ("avx2+fma", 8, |n| unsafe { peak::avx2(n) })
            } else {
                ("sse2", 4, peak::sse2)
            };
        let flops = |iters: u64| (iters * peak::CHAINS as u64 * lanes as u64 * 2) as f64;
        // Timed in this thread's CPU time where the kernel gives it: a register-bound loop
        // runs at the core's rate whenever it is scheduled, so other processes waiting for
        // the same core do not lower the figure (the wall clock otherwise).
        let seconds = |iters: u64| {
            let (c0, t) = (thread_cpu_ns(), Instant::now());
            std::hint::black_box(run(std::hint::black_box(iters)));
            match (c0, thread_cpu_ns()) {
                (Some(a), Some(b)) if b > a => (b - a) as f64 * 1e-9,
                _ => t.elapsed().as_secs_f64(),
            }
        };
        // Calibrate to ~50 ms a repetition (a 3 GHz AVX2 core: ~5 GFLOP).
        let probe = 1u64 << 16;
        let rate = flops(probe) / seconds(probe).max(1e-9);
        let iters = ((0.05 * rate / flops(1)) as u64).max(probe);
        seconds(iters);
        let best = (0..reps.max(1))
            .map(|_| flops(iters) / seconds(iters) / 1e9)
            .fold(0.0, f64::max);
        Some(FmaPeak { isa, gflops: best })
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = reps;
        None
    }
}

/// The multiply-add loops of [`fma_peak`]: `CHAINS` independent accumulators (more than
/// latency x ports on current cores: 4-5 cycles x 2 FMA units), each `a <- a m + c`, which
/// converges to `c / (1 - m)` = 0.1 (no subnormals, no overflow).
#[cfg(target_arch = "x86_64")]
mod peak {
    use std::arch::x86_64::*;

    pub const CHAINS: usize = 12;
    const M: f32 = 0.999;
    const C: f32 = 1e-4;

    /// # Safety
    /// The CPU supports AVX-512F.
    #[target_feature(enable = "avx512f")]
    pub unsafe fn avx512(iters: u64) -> f32 {
        let (m, c) = (_mm512_set1_ps(M), _mm512_set1_ps(C));
        let mut acc = [_mm512_set1_ps(1.0); CHAINS];
        for _ in 0..iters {
            for a in acc.iter_mut() {
                *a = _mm512_fmadd_ps(*a, m, c);
            }
        }
        acc.iter().map(|&a| _mm512_reduce_add_ps(a)).sum()
    }

    /// # Safety
    /// The CPU supports AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn avx2(iters: u64) -> f32 {
        let (m, c) = (_mm256_set1_ps(M), _mm256_set1_ps(C));
        let mut acc = [_mm256_set1_ps(1.0); CHAINS];
        for _ in 0..iters {
            for a in acc.iter_mut() {
                *a = _mm256_fmadd_ps(*a, m, c);
            }
        }
        let mut out = [0.0f32; 8];
        let sum = acc
            .iter()
            .fold(_mm256_setzero_ps(), |s, &a| _mm256_add_ps(s, a));
        // SAFETY: `out` holds the 8 lanes an unaligned store writes.
        unsafe { _mm256_storeu_ps(out.as_mut_ptr(), sum) };
        out.iter().sum()
    }

    /// SSE2 (every x86-64 CPU): a multiply and an add per lane, counted as 2 FLOPs.
    pub fn sse2(iters: u64) -> f32 {
        // SAFETY: SSE2 is part of the x86-64 baseline.
        unsafe {
            let (m, c) = (_mm_set1_ps(M), _mm_set1_ps(C));
            let mut acc = [_mm_set1_ps(1.0); CHAINS];
            for _ in 0..iters {
                for a in acc.iter_mut() {
                    *a = _mm_add_ps(_mm_mul_ps(*a, m), c);
                }
            }
            let mut out = [0.0f32; 4];
            let sum = acc.iter().fold(_mm_setzero_ps(), |s, &a| _mm_add_ps(s, a));
            _mm_storeu_ps(out.as_mut_ptr(), sum);
            out.iter().sum()
        }
    }
}

/// Nanoseconds this thread has run on a CPU (`CLOCK_THREAD_CPUTIME_ID`): unlike the wall
/// clock, not stretched when other processes share the cores.
pub(crate) fn thread_cpu_ns() -> Option<u64> {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec through a pointer to a live local one and
    // reads nothing else; it fails (non-zero) only for an unknown clock.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    (rc == 0).then(|| t.tv_sec as u64 * 1_000_000_000 + t.tv_nsec as u64)
}

fn cpu_field(cpuinfo: &str, key: &str) -> Option<String> {
    cpuinfo.lines().find_map(|l| {
        let (k, v) = l.split_once(':')?;
        (k.trim() == key).then(|| v.trim().to_string())
    })
}

fn load_average() -> Option<[f64; 3]> {
    let s = std::fs::read_to_string("/proc/loadavg").ok()?;
    let mut it = s.split_whitespace().map(|x| x.parse::<f64>().ok());
    Some([it.next()??, it.next()??, it.next()??])
}

/// GFLOP/s of `reps` timed `n`^3 SGEMMs (after one untimed, which faults the pages in and
/// lets the BLAS allocate its buffers).
fn large_sgemm_reps(n: usize, reps: usize) -> Vec<f64> {
    gemm::init();
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let a = Array2::from_shape_simple_fn((n, n), || rng.gen_range(-1.0f32..1.0));
    let b = Array2::from_shape_simple_fn((n, n), || rng.gen_range(-1.0f32..1.0));
    let mut c = Array2::<f32>::zeros((n, n));
    gemm::gemm(1.0, &a.view(), &b.view(), 0.0, &mut c.view_mut());
    (0..reps)
        .map(|_| {
            let t = Instant::now();
            gemm::gemm(1.0, &a.view(), &b.view(), 0.0, &mut c.view_mut());
            2.0 * (n * n * n) as f64 / t.elapsed().as_secs_f64() / 1e9
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_machine_and_a_positive_rate() {
        let m = MachineInfo::measure(64, 2);
        assert_eq!(m.large_sgemm_reps_gflops.len(), 2);
        assert!(m.large_sgemm_gflops > 0.0);
        assert!(m.large_sgemm_gflops >= m.large_sgemm_reps_gflops[0]);
        if cfg!(any(feature = "openblas", feature = "mkl")) {
            assert!(
                m.blas_kernel.as_deref().is_some_and(|k| !k.is_empty()),
                "{m:?}"
            );
        }
        assert!(m.describe().contains("large SGEMM 64x64x64"));
        if cfg!(target_arch = "x86_64") {
            let p = m.fma_peak.expect("measured on x86-64");
            // Any x86-64 core does several GFLOP/s; the loop's result is not folded away.
            assert!(p.gflops > 1.0 && p.gflops.is_finite(), "{p:?}");
            assert!(m.describe().contains("multiply-add peak"));
        }
        assert_eq!(
            cpu_field("model name\t: Xeon X\nflags\t: fpu avx512f\n", "model name").as_deref(),
            Some("Xeon X")
        );
    }
}
