//! The one matrix-product entry point of the crate, so that the backend choice, the
//! single-thread setting and the FLOP count live in one place.
//!
//! Backend: with the default `openblas` feature ndarray's `general_mat_mul` calls the
//! system OpenBLAS `cblas_sgemm` (Debian `libopenblas-dev`), forced to one thread; build
//! with `--no-default-features` for ndarray's built-in matrixmultiply, or with
//! `--no-default-features --features mkl,box2d` for Intel's MKL (the same `cblas_sgemm`
//! through `libmkl_rt`, sequential; 9-25% faster updates on the Intel dev machine, see
//! docs/performance.md). Measured with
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

use super::profile::ProductShape;
use super::Scalar;
use ndarray::linalg::general_mat_mul;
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
    if cfg!(feature = "xsmm") {
        "libxsmm (JIT kernels for f32 products up to m n k = 64^3, OpenBLAS for larger ones and f64, 1 thread)"
    } else if cfg!(feature = "openblas") {
        "openblas (ndarray blas feature, cblas_sgemm, 1 thread)"
    } else if cfg!(feature = "mkl") {
        "mkl (ndarray blas feature, cblas_sgemm, sequential)"
    } else {
        "matrixmultiply (ndarray default)"
    }
}

/// The backend and the kernel it picked, for the provenance of results
/// (`openblas SkylakeX`, `mkl Intel(R) Advanced Vector Extensions 512 ...`).
pub fn provenance() -> String {
    let name = backend_name().split(' ').next().unwrap_or_default();
    match blas_kernel() {
        Some(k) => format!("{name} {k}"),
        None => name.to_string(),
    }
}

/// A copy of the C string at `p`, trimmed; None for null.
///
/// # Safety
/// `p` is null or points to a NUL-terminated string that stays valid while it is read
/// (the BLAS libraries' static strings).
#[cfg(any(feature = "openblas", feature = "mkl"))]
#[allow(dead_code)]
unsafe fn static_c_str(p: *const std::ffi::c_char) -> Option<String> {
    // SAFETY: the caller's contract.
    (!p.is_null()).then(|| {
        unsafe { std::ffi::CStr::from_ptr(p) }
            .to_string_lossy()
            .trim()
            .to_string()
    })
}

#[cfg(feature = "mkl")]
mod mkl {
    use std::ffi::{c_char, c_int};

    /// MKL's `MKLVersion` (mkl_types.h).
    #[repr(C)]
    struct MklVersion {
        major: c_int,
        minor: c_int,
        update: c_int,
        product_status: *const c_char,
        build: *const c_char,
        processor: *const c_char,
        platform: *const c_char,
    }

    extern "C" {
        fn MKL_Set_Threading_Layer(code: c_int) -> c_int;
        fn MKL_Set_Num_Threads(n: c_int);
        fn MKL_Get_Version(v: *mut MklVersion);
    }

    /// `MKL_THREADING_SEQUENTIAL` of mkl_service.h.
    const SEQUENTIAL: c_int = 1;

    fn version() -> MklVersion {
        let mut v = MklVersion {
            major: 0,
            minor: 0,
            update: 0,
            product_status: std::ptr::null(),
            build: std::ptr::null(),
            processor: std::ptr::null(),
            platform: std::ptr::null(),
        };
        // SAFETY: MKL fills the struct it is given; the string pointers it writes point to
        // its own static storage.
        unsafe { MKL_Get_Version(&mut v) };
        v
    }

    /// The code path MKL dispatched to, e.g. "Intel(R) Advanced Vector Extensions 512 ...".
    pub fn processor() -> Option<String> {
        // SAFETY: null or MKL's static storage (see `version`).
        unsafe { super::static_c_str(version().processor) }
    }

    /// Version, build and platform.
    pub fn config() -> Option<String> {
        let v = version();
        Some(format!(
            "MKL {}.{}.{} build {} {}",
            v.major,
            v.minor,
            v.update,
            // SAFETY: as in `processor`.
            unsafe { super::static_c_str(v.build) }.unwrap_or_default(),
            unsafe { super::static_c_str(v.platform) }.unwrap_or_default()
        ))
    }

    pub fn single_thread() {
        // SAFETY: plain setters without pointers, called once (under `Once`) before any
        // product, which is when MKL accepts a threading layer. Each job uses one core.
        unsafe {
            MKL_Set_Threading_Layer(SEQUENTIAL);
            MKL_Set_Num_Threads(1);
        }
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
        // SAFETY: OpenBLAS returns a pointer to a NUL-terminated string in its own static
        // storage, valid for the life of the process.
        unsafe { super::static_c_str(p) }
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
    #[cfg(feature = "xsmm")]
    return Some(format!(
        "{} + openblas {}",
        xsmm::target_arch().unwrap_or_else(|| "?".into()),
        openblas::corename().unwrap_or_else(|| "?".into())
    ));
    #[cfg(all(feature = "openblas", not(feature = "xsmm")))]
    return openblas::corename();
    #[cfg(feature = "mkl")]
    return mkl::processor();
    #[cfg(not(any(feature = "openblas", feature = "mkl")))]
    None
}

/// The BLAS build description (OpenBLAS's `openblas_get_config`: version, target, threads).
pub fn blas_config() -> Option<String> {
    #[cfg(feature = "openblas")]
    return openblas::config();
    #[cfg(feature = "mkl")]
    return mkl::config();
    #[cfg(not(any(feature = "openblas", feature = "mkl")))]
    None
}

static INIT: Once = Once::new();

/// Prepares the backend (OpenBLAS: one thread). Network constructors call it; calling it
/// again is free.
pub fn init() {
    INIT.call_once(|| {
        #[cfg(feature = "openblas")]
        openblas::single_thread();
        #[cfg(feature = "xsmm")]
        xsmm::init();
        #[cfg(feature = "mkl")]
        mkl::single_thread();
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
    super::profile::note_product(|| ProductShape {
        m,
        k,
        n,
        strides: [
            strides_of(a.strides()),
            strides_of(b.strides()),
            strides_of(c.strides()),
        ],
        addrs: [
            a.as_ptr() as usize,
            b.as_ptr() as usize,
            c.as_ptr() as usize,
        ],
        beta_zero: beta == F::zero(),
    });
    super::profile::timed(super::profile::Section::Gemm, || {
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
    #[cfg(feature = "xsmm")]
    if xsmm::product(alpha, a, b, beta, c) {
        return;
    }
    #[cfg(any(feature = "openblas", feature = "mkl"))]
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
    #[cfg(not(any(feature = "openblas", feature = "mkl")))]
    general_mat_mul(alpha, a, b, beta, c);
}

/// libxsmm's JIT kernels (Debian `libxsmm-dev` 1.17, linked statically), one per f32
/// shape and layout from `libxsmm_smmdispatch`, for the products it generates one for
/// (small shapes, alpha 1, beta 0 or 1); OpenBLAS does the others. Column-major like
/// BLAS: a row-major `C = A B` is passed as `C^T = B^T A^T`.
#[cfg(feature = "xsmm")]
mod xsmm {
    use super::Scalar;
    use ndarray::{ArrayView2, ArrayViewMut2};
    use std::ffi::{c_char, c_int};

    extern "C" {
        fn libxsmm_init();
        fn libxsmm_get_target_arch() -> *const c_char;
        #[allow(clippy::too_many_arguments)]
        fn libxsmm_smmdispatch(
            m: c_int,
            n: c_int,
            k: c_int,
            lda: *const c_int,
            ldb: *const c_int,
            ldc: *const c_int,
            alpha: *const f32,
            beta: *const f32,
            flags: *const c_int,
            prefetch: *const c_int,
        ) -> Option<Kernel>;
    }

    pub fn init() {
        // SAFETY: libxsmm_init takes no arguments and may be called more than once.
        unsafe { libxsmm_init() }
    }

    /// The instruction set libxsmm generates for (e.g. `avx512_core`).
    pub fn target_arch() -> Option<String> {
        init();
        // SAFETY: a static NUL-terminated string owned by libxsmm (or null).
        unsafe { super::static_c_str(libxsmm_get_target_arch()) }
    }

    /// A 2-D operand as BLAS sees it: `(transposed, leading dimension)` of its column-major
    /// storage, or None when neither axis has unit stride.
    fn layout(dim: (usize, usize), strides: (usize, usize)) -> Option<(bool, usize)> {
        let (rows, cols) = dim;
        match strides {
            // Row-major: as column-major it is the transpose, leading dimension = row stride.
            (rs, 1) if rs >= cols.max(1) => Some((true, rs)),
            (1, cs) if cs >= rows.max(1) => Some((false, cs)),
            _ => None,
        }
    }

    fn positive_strides(dim: (usize, usize), s: &[isize]) -> Option<(usize, usize)> {
        let fixed = super::fixed_strides(dim, s).map(|(a, b)| (a as isize, b as isize));
        let (s0, s1) = fixed.unwrap_or((s[0], s[1]));
        (s0 > 0 && s1 > 0).then_some((s0 as usize, s1 as usize))
    }

    /// `c <- alpha a b + beta c` for f32 through a libxsmm JIT kernel (generated once per
    /// shape and layout, cached per thread); false (nothing done) for f64, for alpha != 1 or
    /// beta not 0 or 1, for empty products, for operands without a unit-stride axis, and
    /// for products above [`MAX_MNK`], and where libxsmm generates no kernel: the caller's
    /// OpenBLAS path does those.
    pub fn product<F: Scalar>(
        alpha: F,
        a: &ArrayView2<F>,
        b: &ArrayView2<F>,
        beta: F,
        c: &mut ArrayViewMut2<F>,
    ) -> bool {
        if std::any::TypeId::of::<F>() != std::any::TypeId::of::<f32>() {
            return false;
        }
        let ((m, k), n) = (a.dim(), b.ncols());
        if m == 0 || n == 0 || k == 0 || m.saturating_mul(n).saturating_mul(k) > MAX_MNK {
            return false;
        }
        let (Some(sa), Some(sb), Some(sc)) = (
            positive_strides(a.dim(), a.strides()),
            positive_strides(b.dim(), b.strides()),
            positive_strides(c.dim(), c.strides()),
        ) else {
            return false;
        };
        // C must be row-major (C^T column-major); A and B either way.
        let (Some((true, ldc)), Some((ta, lda)), Some((tb, ldb))) = (
            layout(c.dim(), sc),
            layout(a.dim(), sa),
            layout(b.dim(), sb),
        ) else {
            return false;
        };
        // C^T (n x m) = op(B^T) (n x k) * op(A^T) (k x m): a row-major operand is its own
        // transpose in column-major storage, so it goes in untransposed.
        let one = F::one();
        if alpha != one || !(beta == F::zero() || beta == one) {
            return false;
        }
        // Always a beta = 0 kernel. For beta = 1 the product goes to a scratch buffer and is
        // then added to C, as OpenBLAS does (C + (A B)): libxsmm's own beta = 1 kernels add
        // the terms onto C one by one, which rounds `b + x W` differently from `x W + b`,
        // and `Linear::forward_act` relies on the two being the same bits.
        let accumulate = beta == one;
        let flags =
            if tb { 0 } else { FLAG_TRANS_A } | if ta { 0 } else { FLAG_TRANS_B } | FLAG_BETA_0;
        let ldk = if accumulate { n } else { ldc };
        let key = [n, m, k, ldb, lda, ldk, flags as usize].map(|x| x as c_int);
        let Some(kernel) = kernel(key) else {
            return false;
        };
        let (pa, pb) = (a.as_ptr() as *const f32, b.as_ptr() as *const f32);
        let pc = c.as_mut_ptr() as *mut f32;
        if !accumulate {
            // SAFETY: F is f32 (checked above), so the pointers are f32 buffers; every
            // operand spans its extent with the strides and leading dimensions the kernel
            // was generated for; the kernel reads a and b and writes only c's m x n elements.
            unsafe { kernel(pb, pa, pc) };
            return true;
        }
        SCRATCH.with(|scratch| {
            let mut t = scratch.borrow_mut();
            if t.len() < m * n {
                t.resize(m * n, 0.0);
            }
            // SAFETY: as above, with the output a row-major m x n block of `t` (ld n),
            // which holds at least m n elements.
            unsafe { kernel(pb, pa, t.as_mut_ptr()) };
            for (i, row) in t[..m * n].chunks_exact(n).enumerate() {
                // SAFETY: row i of C starts at i ldc (C is row-major with row stride ldc,
                // checked by `layout`) and holds n elements.
                let ci = unsafe { std::slice::from_raw_parts_mut(pc.add(i * ldc), n) };
                for (c, &p) in ci.iter_mut().zip(row) {
                    *c += p;
                }
            }
        });
        true
    }

    /// The largest m n k given to libxsmm: its own bound for a "small" product
    /// (`LIBXSMM_MAX_MNK`, 64^3). Without it every f32 shape got a JIT kernel, and at
    /// 1024^3 those ran at a third of OpenBLAS's rate on Zen 3 (28-29 against 88-94
    /// GFLOP/s): larger products go to OpenBLAS, whose kernels are built for them.
    pub const MAX_MNK: usize = 64 * 64 * 64;

    type Kernel = unsafe extern "C" fn(*const f32, *const f32, *mut f32, ...);

    const FLAG_TRANS_A: c_int = 1;
    const FLAG_TRANS_B: c_int = 2;
    const FLAG_BETA_0: c_int = 16;

    thread_local! {
        /// The beta = 1 products' A B before it is added to C (grown once, kept).
        static SCRATCH: std::cell::RefCell<Vec<f32>> = const { std::cell::RefCell::new(Vec::new()) };
        /// JIT kernels by (m, n, k, lda, ldb, ldc, flags), None where libxsmm has none
        /// (those products go to OpenBLAS).
        static KERNELS: std::cell::RefCell<std::collections::HashMap<[c_int; 7], Option<Kernel>>> =
            std::cell::RefCell::new(std::collections::HashMap::new());
    }

    fn kernel(key: [c_int; 7]) -> Option<Kernel> {
        KERNELS.with(|cache| {
            *cache.borrow_mut().entry(key).or_insert_with(|| {
                let [m, n, k, lda, ldb, ldc, flags] = key;
                let (alpha, beta) = (
                    1.0f32,
                    if flags & FLAG_BETA_0 != 0 {
                        0.0f32
                    } else {
                        1.0
                    },
                );
                // SAFETY: plain values and pointers to locals; libxsmm returns a kernel that
                // lives as long as the process, or null.
                unsafe {
                    libxsmm_smmdispatch(
                        m,
                        n,
                        k,
                        &lda,
                        &ldb,
                        &ldc,
                        &alpha,
                        &beta,
                        &flags,
                        std::ptr::null(),
                    )
                }
            })
        })
    }
}

/// BLAS-acceptable strides for the axes of length 1 (1, or the other axis's extent when
/// the other axis has unit stride), the rest unchanged.
#[cfg(any(feature = "openblas", feature = "mkl"))]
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

#[cfg(any(feature = "openblas", feature = "mkl"))]
fn blas_strides<'a, F: Scalar>(v: &ArrayView2<'a, F>) -> ArrayView2<'a, F> {
    match fixed_strides(v.dim(), v.strides()) {
        // SAFETY: same pointer and shape; only the strides of length-1 axes change, and
        // those are never multiplied by a nonzero index, so exactly the same elements are
        // addressed, with the same lifetime.
        Some(st) => unsafe { ArrayView2::from_shape_ptr(v.dim().strides(st), v.as_ptr()) },
        None => *v,
    }
}

#[cfg(any(feature = "openblas", feature = "mkl"))]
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

fn strides_of(s: &[isize]) -> (usize, usize) {
    (s[0].unsigned_abs(), s[1].unsigned_abs())
}

/// A recorded operand: address, length in bytes, shape, strides.
type Operand = (usize, usize, (usize, usize), (usize, usize));

/// Seconds that one pass over `products` (recorded from f32 products) takes with nothing
/// else running: the best of `reps` passes after one warm-up. The operands live in fresh
/// buffers laid out as the recorded ones were: operands whose recorded memory overlapped
/// share one buffer at the same offsets, with the same strides. So one layer's output is
/// the next one's input, column blocks are column blocks, and the working set is the
/// update's; only the work between the products is gone. `bench agent` replays one
/// update's products this way: the rate the products reach with the caches to themselves.
pub fn replay_products(products: &[ProductShape], reps: usize) -> f64 {
    const ELEM: usize = std::mem::size_of::<f32>();
    let extent = |(r, c): (usize, usize), (s0, s1): (usize, usize)| (r - 1) * s0 + (c - 1) * s1 + 1;
    // Every operand's (address, bytes, shape, strides); byte ranges merged where they overlap.
    let operands: Vec<Operand> = products
        .iter()
        .flat_map(|p| {
            let dims = [(p.m, p.k), (p.k, p.n), (p.m, p.n)];
            (0..3).map(move |i| {
                (
                    p.addrs[i],
                    extent(dims[i], p.strides[i]) * ELEM,
                    dims[i],
                    p.strides[i],
                )
            })
        })
        .collect();
    let mut ranges: Vec<(usize, usize)> = operands.iter().map(|o| (o.0, o.0 + o.1)).collect();
    ranges.sort_unstable();
    let mut regions: Vec<(usize, usize)> = Vec::new();
    for (start, end) in ranges {
        match regions.last_mut() {
            Some(last) if start < last.1 => last.1 = last.1.max(end),
            _ => regions.push((start, end)),
        }
    }
    // Small nonzero values: the rate does not depend on them.
    let mut bufs: Vec<Vec<f32>> = regions
        .iter()
        .map(|&(s, e)| {
            (0..(e - s).div_ceil(ELEM))
                .map(|i| ((i % 7) as f32 - 3.0) * 1e-2)
                .collect()
        })
        .collect();
    let ptrs: Vec<*mut f32> = bufs.iter_mut().map(|b| b.as_mut_ptr()).collect();
    let locate = |addr: usize| -> *mut f32 {
        let r = regions.partition_point(|&(s, _)| s <= addr) - 1;
        // The recorded offset is a whole number of elements: views step in elements.
        ptrs[r].wrapping_add((addr - regions[r].0) / ELEM)
    };
    let mut best = f64::INFINITY;
    for rep in 0..=reps.max(1) {
        let t = std::time::Instant::now();
        for (p, ops) in products.iter().zip(operands.chunks_exact(3)) {
            let [a, b, c] = [0, 1, 2].map(|i| (locate(ops[i].0), ops[i].2, ops[i].3));
            // SAFETY: each view lies inside its region's buffer (the region spans the
            // operand's recorded extent at the recorded offset), the buffers outlive the
            // views, and `c` overlaps neither `a` nor `b`, because the recorded views did
            // not: safe code held `&a`, `&b` and `&mut c` at once when it issued the call.
            let (a, b, mut c) = unsafe {
                (
                    ArrayView2::from_shape_ptr(a.1.strides(a.2), a.0 as *const f32),
                    ArrayView2::from_shape_ptr(b.1.strides(b.2), b.0 as *const f32),
                    ArrayViewMut2::from_shape_ptr(c.1.strides(c.2), c.0),
                )
            };
            gemm(1.0f32, &a, &b, if p.beta_zero { 0.0 } else { 1.0 }, &mut c);
        }
        if rep > 0 {
            best = best.min(t.elapsed().as_secs_f64());
        }
    }
    drop(bufs);
    best
}

/// FLOPs of matrix products issued by this thread since the last [`reset_flops`].
pub fn flops() -> u64 {
    FLOPS.with(|f| f.get())
}

/// Resets this thread's FLOP counter.
pub fn reset_flops() {
    FLOPS.with(|f| f.set(0));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nn::profile;
    use ndarray::Array2;

    #[test]
    fn products_are_listed_with_their_memory_and_replay_on_shared_buffers() {
        let (x, w1, w2) = (
            Array2::<f32>::ones((8, 5)),
            Array2::<f32>::ones((5, 3)),
            Array2::<f32>::ones((3, 2)),
        );
        let (mut y, mut z) = (Array2::<f32>::zeros((8, 3)), Array2::<f32>::zeros((8, 2)));
        profile::set_recording(true);
        gemm(1.0, &x.view(), &w1.view(), 0.0, &mut y.view_mut());
        gemm(1.0, &y.view(), &w2.view(), 1.0, &mut z.view_mut());
        let p = profile::take_products();
        assert!(
            profile::take_products().is_empty(),
            "taking stops the listing"
        );
        assert_eq!(p.len(), 2);
        assert_eq!((p[0].m, p[0].k, p[0].n, p[0].beta_zero), (8, 5, 3, true));
        assert_eq!((p[1].m, p[1].k, p[1].n, p[1].beta_zero), (8, 3, 2, false));
        // The first product's output is the second one's input.
        assert_eq!(p[1].addrs[0], p[0].addrs[2]);
        assert_eq!(p[1].strides[0], (3, 1));
        assert_eq!(z, Array2::from_elem((8, 2), 15.0));
        let secs = replay_products(&p, 3);
        assert!(secs > 0.0 && secs.is_finite());
        // A transposed operand and a column block keep their strides in the replay.
        profile::set_recording(true);
        let wide = Array2::<f32>::ones((8, 6));
        let mut g = Array2::<f32>::zeros((5, 3));
        gemm(
            1.0,
            &x.t(),
            &wide.slice(ndarray::s![.., 3..]),
            0.0,
            &mut g.view_mut(),
        );
        let p = profile::take_products();
        assert_eq!(p[0].strides[0], (1, 5));
        assert_eq!(p[0].strides[1], (6, 1));
        assert!(replay_products(&p, 2).is_finite());
    }

    /// Every layout the networks use (row-major, transposed views, column blocks of wider
    /// buffers, length-1 axes, beta 0 and 1, 1 x n rows), in f32 against an f64 sum.
    #[test]
    fn every_operand_layout_gives_the_product() {
        use ndarray::s;
        let mut seed = 7u64;
        let mut rand = |r: usize, c: usize| {
            Array2::<f32>::from_shape_simple_fn((r, c), || {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((seed >> 40) as f32 / (1u64 << 24) as f32) - 0.5
            })
        };
        for &(m, k, n) in &[
            (1, 5, 3),
            (7, 1, 4),
            (64, 3, 1),
            (33, 17, 25),
            (128, 64, 150),
        ] {
            for &(ta, tb, block, beta) in &[
                (false, false, false, 0.0f32),
                (true, false, false, 1.0),
                (false, true, true, 0.0),
                (true, true, true, 1.0),
            ] {
                // A and B stored transposed when asked; C a column block of a wider buffer.
                let a_store = if ta { rand(k, m) } else { rand(m, k) };
                let b_store = if tb { rand(n, k) } else { rand(k, n) };
                let a = if ta { a_store.t() } else { a_store.view() };
                let b = if tb { b_store.t() } else { b_store.view() };
                let mut c_store = rand(m, n + 3);
                let c0 = c_store.slice(s![.., 2..2 + n]).to_owned();
                let before = c_store.clone();
                let mut want = Array2::<f64>::zeros((m, n));
                for i in 0..m {
                    for j in 0..n {
                        let dot: f64 = (0..k).map(|l| a[[i, l]] as f64 * b[[l, j]] as f64).sum();
                        want[[i, j]] = 0.5 * dot + beta as f64 * c0[[i, j]] as f64;
                    }
                }
                let mut c_own = c0.clone();
                let mut c = if block {
                    c_store.slice_mut(s![.., 2..2 + n])
                } else {
                    c_own.view_mut()
                };
                gemm(0.5f32, &a, &b, beta, &mut c);
                for ((i, j), &w) in want.indexed_iter() {
                    let got = c[[i, j]] as f64;
                    assert!(
                        (got - w).abs() <= 1e-5 * (1.0 + w.abs()) * (k as f64).sqrt(),
                        "{m}x{k}x{n} ta={ta} tb={tb} block={block} beta={beta} at ({i},{j}): {got} vs {w}"
                    );
                }
                // The columns outside C's block are untouched.
                assert_eq!(c_store.slice(s![.., ..2]), before.slice(s![.., ..2]));
                assert_eq!(
                    c_store.slice(s![.., 2 + n..]),
                    before.slice(s![.., 2 + n..])
                );
            }
        }
    }
}
