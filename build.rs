//! Generates the MuJoCo bindings with bindgen and compiles the small C guard that turns
//! MuJoCo's fatal errors into recoverable ones (see `csrc/mj_guard.c`).
//!
//! Headers and library come from `MUJOCO_INCLUDE_DIR` / `MUJOCO_LIB_DIR` when set, else
//! from Debian's `libmujoco-dev` paths.

use std::env;
use std::path::{Path, PathBuf};

const DEBIAN_INCLUDE: &str = "/usr/include";
const DEBIAN_LIB: &str = "/usr/lib/x86_64-linux-gnu";

fn fail(msg: &str) -> ! {
    // cargo shows build-script stderr; one clear line, then stop.
    eprintln!("error: {msg}");
    println!("cargo:warning={msg}");
    std::process::exit(1);
}

/// The `mkl` feature links Intel's single dynamic library (`libmkl_rt.so`, Debian non-free
/// `libmkl-rt`), which carries `cblas_sgemm` and the threading-layer setter; the `openblas`
/// feature links through `openblas-src` instead. One of the two, not both.
fn link_blas() {
    let mkl = env::var_os("CARGO_FEATURE_MKL").is_some();
    if mkl && env::var_os("CARGO_FEATURE_OPENBLAS").is_some() {
        fail("features `mkl` and `openblas` both provide cblas_sgemm: build with `--no-default-features --features mkl,box2d`");
    }
    if mkl {
        let lib = Path::new(DEBIAN_LIB).join("libmkl_rt.so");
        if !lib.exists() {
            fail(&format!(
                "feature `mkl`: {} not found: install Debian's libmkl-rt (non-free; `ABQ_BLAS=mkl scripts/setup.sh` does it)",
                lib.display()
            ));
        }
        println!("cargo:rustc-link-search=native={DEBIAN_LIB}");
        println!("cargo:rustc-link-lib=dylib=mkl_rt");
    }
}

/// The `xsmm` feature links Debian's static libxsmm (`libxsmm-dev`: /usr/lib/libxsmm.a),
/// whose BLAS fallback calls `sgemm_` from the OpenBLAS the feature also links.
fn link_xsmm() {
    if env::var_os("CARGO_FEATURE_XSMM").is_none() {
        return;
    }
    let lib = Path::new("/usr/lib/libxsmm.a");
    if !lib.exists() {
        fail("feature `xsmm`: /usr/lib/libxsmm.a not found: install Debian's libxsmm-dev (`scripts/setup.sh` does it)");
    }
    println!("cargo:rerun-if-changed={}", lib.display());
    println!("cargo:rustc-link-search=native=/usr/lib");
    println!("cargo:rustc-link-lib=static=xsmm");
    for dylib in ["openblas", "pthread", "dl", "rt", "m"] {
        println!("cargo:rustc-link-lib=dylib={dylib}");
    }
}

fn main() {
    println!("cargo:rerun-if-env-changed=MUJOCO_INCLUDE_DIR");
    println!("cargo:rerun-if-env-changed=MUJOCO_LIB_DIR");
    println!("cargo:rerun-if-changed=csrc/mj_guard.c");
    println!("cargo:rerun-if-changed=csrc/mj_render.c");
    println!("cargo:rerun-if-changed=build.rs");
    link_blas();
    link_xsmm();

    let include_dir = env::var("MUJOCO_INCLUDE_DIR").unwrap_or_else(|_| DEBIAN_INCLUDE.into());
    let lib_dir = env::var("MUJOCO_LIB_DIR").unwrap_or_else(|_| DEBIAN_LIB.into());
    let header = Path::new(&include_dir).join("mujoco/mujoco.h");
    if !header.exists() {
        fail(&format!(
            "MuJoCo header not found at {}: install Debian's libmujoco-dev (apt-get install libmujoco-dev, or run scripts/setup.sh), or set MUJOCO_INCLUDE_DIR",
            header.display()
        ));
    }
    println!("cargo:rerun-if-changed={}", header.display());

    // bindgen panics (instead of returning an error) when it cannot load libclang.
    let generated = std::panic::catch_unwind(|| {
        bindgen::Builder::default()
        .header(header.to_string_lossy())
        .clang_arg(format!("-I{include_dir}"))
        .allowlist_function("mj_(version|loadXML|makeData|deleteData|deleteModel|resetData|step|forward|rnePostConstraint|defaultVFS|makeEmptyFileVFS|findFileVFS|deleteVFS|name2id)")
        .allowlist_var("mjVERSION_HEADER")
        .allowlist_type("mjModel|mjData|mjVFS|mjtWarning|mjtObj")
        .layout_tests(false)
        .derive_default(false)
        .generate_comments(false)
        .parse_callbacks(Box::new(bindgen::CargoCallbacks::new()))
            .generate()
    });
    let bindings = match generated {
        Ok(Ok(b)) => b,
        Ok(Err(e)) => fail(&format!("bindgen could not process {} ({e}); if libclang is missing install Debian's libclang-dev (or run scripts/setup.sh)", header.display())),
        Err(_) => fail("bindgen could not load libclang: install Debian's libclang-dev (or run scripts/setup.sh), or set LIBCLANG_PATH"),
    };
    let out = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    bindings
        .write_to_file(out.join("mujoco_bindings.rs"))
        .unwrap_or_else(|e| fail(&format!("cannot write the MuJoCo bindings: {e}")));

    cc::Build::new()
        .file("csrc/mj_guard.c")
        .file("csrc/mj_render.c")
        .include(&include_dir)
        .flag_if_supported("-std=c11")
        .warnings(true)
        .compile("abq_mj_guard");

    let lib_ok = ["libmujoco.so", "libmujoco.so.2.2.2"]
        .iter()
        .any(|f| Path::new(&lib_dir).join(f).exists());
    if !lib_ok {
        fail(&format!(
            "libmujoco.so not found in {lib_dir}: install Debian's libmujoco-dev, or set MUJOCO_LIB_DIR"
        ));
    }
    println!("cargo:rustc-link-search=native={lib_dir}");
    println!("cargo:rustc-link-lib=dylib=mujoco");
}
