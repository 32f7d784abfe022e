//! The one matrix-product entry point of the crate, so that the backend choice, the
//! single-thread setting and the FLOP count live in one place.
//!
//! Backend: with the default `openblas` feature ndarray's `general_mat_mul` calls the
//! system OpenBLAS `cblas_sgemm` (Debian `libopenblas-dev`), forced to one thread; build
//! with `--no-default-features` for ndarray's built-in matrixmultiply. Measured with
//! `bench agent` on an earlier 2-core dev machine (OpenBLAS 0.3.21, COOPERLAKE kernel),
//! same process, shared cores; `bench agent --json` records the CPU and kernel of every
//! run (the machine of the latest figures is an Intel Xeon on the SKYLAKEX kernel):
//!
//! | | OpenBLAS | matrixmultiply |
//! |---|---|---|
//! | 1024^3 SGEMM | 91-95 GFLOP/s | 87 GFLOP/s |
//! | ABQ update, HalfCheetah shape | 1.07-1.09 ms | 1.27 ms |
//! | ABQ update, Humanoid shape | 3.4-3.5 ms | 3.78 ms |
//! | TD3 update, HalfCheetah shape | 5.8 ms | 6.4 ms |
//!
//! Batch-1 products (greedy actions) bypass both: see [`gemm`].

use super::Scalar;
use ndarray::linalg::general_mat_mul;
#[cfg(feature = "openblas")]
use ndarray::ShapeBuilder;
use ndarray::{ArrayView2, ArrayViewMut2};
use std::cell::Cell;
use std::sync::Once;

thread_local! {
    /// FLOPs (2 m k n per product) issued by this thread since the last reset.
    static FLOPS: Cell<u64> = const { Cell::new(0) };
}

/// The GEMM backend compiled in.
pub fn backend_name() -> &'static str {
    if cfg!(feature = "openblas") {
        "openblas (ndarray blas feature, cblas_sgemm, 1 thread)"
    } else {
        "matrixmultiply (ndarray default)"
    }
}

#[cfg(feature = "openblas")]
mod openblas {
    // Links the system OpenBLAS for ndarray's cblas calls.
    extern crate blas_src;

    extern "C" {
        fn openblas_set_num_threads(num_threads: std::ffi::c_int);
        fn openblas_get_corename() -> *const std::ffi::c_char;
        fn openblas_get_config() -> *const std::ffi::c_char;
    }

    fn owned(p: *const std::ffi::c_char) -> Option<String> {
        if p.is_null() {
            return None;
        }
        // SAFETY: OpenBLAS returns a pointer to a NUL-terminated string in its own static
        // storage, valid for the life of the process; it is only read and copied here.
        let s = unsafe { std::ffi::CStr::from_ptr(p) };
        Some(s.to_string_lossy().trim().to_string())
    }

    pub fn corename() -> Option<String> {
        // SAFETY: a getter without arguments returning static storage (see `owned`).
        owned(unsafe { openblas_get_corename() })
    }

    pub fn config() -> Option<String> {
        // SAFETY: as for `corename`.
        owned(unsafe { openblas_get_config() })
    }

    pub fn single_thread() {
        // SAFETY: a plain setter of OpenBLAS's global thread count, with no pointer
        // arguments; it is called once (under `Once`) before any product. Parallelism in
        // this project is across jobs, so each job must use one core.
        unsafe { openblas_set_num_threads(1) }
    }
}

/// The kernel the BLAS picked at run time (OpenBLAS's core name, e.g. `SapphireRapids`,
/// `Cooperlake`, `Haswell`), None for matrixmultiply. `OPENBLAS_CORETYPE` changes it.
pub fn blas_kernel() -> Option<String> {
    #[cfg(feature = "openblas")]
    return openblas::corename();
    #[cfg(not(feature = "openblas"))]
    None
}

/// The BLAS build description (OpenBLAS's `openblas_get_config`: version, target, threads).
pub fn blas_config() -> Option<String> {
    #[cfg(feature = "openblas")]
    return openblas::config();
    #[cfg(not(feature = "openblas"))]
    None
}

static INIT: Once = Once::new();

/// Prepares the backend (OpenBLAS: one thread). Network constructors call it; calling it
/// again is free.
pub fn init() {
    INIT.call_once(|| {
        #[cfg(feature = "openblas")]
        openblas::single_thread();
    });
}

/// `c <- alpha * a * b + beta * c`, counting 2 m k n FLOPs (and its time, see
/// [`super::profile`]).
#[inline]
pub fn gemm<F: Scalar>(
    alpha: F,
    a: &ArrayView2<F>,
    b: &ArrayView2<F>,
    beta: F,
    c: &mut ArrayViewMut2<F>,
) {
    let (m, k) = a.dim();
    let n = b.ncols();
    FLOPS.with(|f| f.set(f.get() + 2 * (m * k * n) as u64));
    super::profile::timed(super::profile::Phase::Gemm, || {
        product(alpha, a, b, beta, c)
    });
}

fn product<F: Scalar>(
    alpha: F,
    a: &ArrayView2<F>,
    b: &ArrayView2<F>,
    beta: F,
    c: &mut ArrayViewMut2<F>,
) {
    let m = a.nrows();
    if m == 1 {
        if let (Some(x), Some(y)) = (a.as_slice(), c.as_slice_mut()) {
            if b.is_standard_layout() {
                return row_times_matrix(alpha, x, b, beta, y);
            }
        }
    }
    #[cfg(feature = "openblas")]
    {
        // ndarray hands a product to BLAS only if every operand has positive strides, but
        // it gives length-1 axes stride 0 (a value or critic output column, its gradient,
        // a weight row). Such products then went to matrixmultiply, which allocates its
        // packing buffers on every call; with the length-1 axes' strides set to values
        // BLAS accepts (they address nothing), every product takes the BLAS path.
        let (a, b) = (blas_strides(a), blas_strides(b));
        let mut c = blas_strides_mut(c);
        general_mat_mul(alpha, &a, &b, beta, &mut c);
    }
    #[cfg(not(feature = "openblas"))]
    general_mat_mul(alpha, a, b, beta, c);
}

/// BLAS-acceptable strides for the axes of length 1 (1, or the other axis's extent when
/// the other axis has unit stride), the rest unchanged.
#[cfg(feature = "openblas")]
fn fixed_strides(dim: (usize, usize), strides: &[isize]) -> Option<(usize, usize)> {
    let (mut s0, mut s1) = (strides[0], strides[1]);
    if dim.0 == 1 {
        s0 = if s1 == 1 { dim.1.max(1) as isize } else { 1 };
    }
    if dim.1 == 1 {
        s1 = if s0 == 1 { dim.0.max(1) as isize } else { 1 };
    }
    let unchanged = (s0, s1) == (strides[0], strides[1]);
    (!unchanged && s0 > 0 && s1 > 0 && dim.0 > 0 && dim.1 > 0).then_some((s0 as usize, s1 as usize))
}

#[cfg(feature = "openblas")]
fn blas_strides<'a, F: Scalar>(v: &ArrayView2<'a, F>) -> ArrayView2<'a, F> {
    match fixed_strides(v.dim(), v.strides()) {
        // SAFETY: same pointer and shape; only the strides of length-1 axes change, and
        // those are never multiplied by a nonzero index, so exactly the same elements are
        // addressed, with the same lifetime.
        Some(st) => unsafe { ArrayView2::from_shape_ptr(v.dim().strides(st), v.as_ptr()) },
        None => *v,
    }
}

#[cfg(feature = "openblas")]
fn blas_strides_mut<'a, F: Scalar>(v: &'a mut ArrayViewMut2<'_, F>) -> ArrayViewMut2<'a, F> {
    match fixed_strides(v.dim(), v.strides()) {
        // SAFETY: as in `blas_strides`; the new view borrows `v` mutably for its lifetime,
        // so it is the only access to those elements meanwhile.
        Some(st) => unsafe { ArrayViewMut2::from_shape_ptr(v.dim().strides(st), v.as_mut_ptr()) },
        None => v.view_mut(),
    }
}

/// `y <- alpha x B + beta y` for one row `x` and a row-major `B`: a sum of scaled rows
/// of B. Greedy actions are batch-1 forwards; both BLAS and matrixmultiply spend more
/// on packing than on arithmetic there.
fn row_times_matrix<F: Scalar>(alpha: F, x: &[F], b: &ArrayView2<F>, beta: F, y: &mut [F]) {
    if beta == F::zero() {
        y.fill(F::zero());
    } else if beta != F::one() {
        y.iter_mut().for_each(|v| *v = *v * beta);
    }
    for (&xi, row) in x.iter().zip(b.rows()) {
        let s = alpha * xi;
        if s == F::zero() {
            continue; // ReLU zeros are common
        }
        let row = row.to_slice().expect("standard layout rows are contiguous");
        for (v, &w) in y.iter_mut().zip(row) {
            *v = *v + s * w;
        }
    }
}

/// FLOPs of matrix products issued by this thread since the last [`reset_flops`].
pub fn flops() -> u64 {
    FLOPS.with(|f| f.get())
}

/// Resets this thread's FLOP counter.
pub fn reset_flops() {
    FLOPS.with(|f| f.set(0));
}
