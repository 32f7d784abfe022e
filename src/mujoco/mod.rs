//! Safe, owned wrappers around MuJoCo 2.2.2: [`Model`] and [`Data`].
//!
//! All `unsafe` code of the crate that touches MuJoCo lives in this module. Every raw
//! pointer has exactly one owner that frees it on drop. Fallible MuJoCo calls run inside
//! a C guard (`csrc/mj_guard.c`) so that `mju_error` comes back as [`MjError`] instead of
//! ending the process.

mod ffi;
pub mod render;

use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int};
use std::path::Path;
use std::sync::{Arc, OnceLock};

/// An error reported by MuJoCo or by this wrapper.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MjError {
    /// The library found at run time is not the version the bindings were made for.
    #[error("MuJoCo library version {found} does not match the header version {expected} the bindings were generated from; install Debian's libmujoco-dev 2.2.2 or rebuild against the library you have")]
    VersionMismatch { expected: i32, found: i32 },
    /// MuJoCo's XML compiler rejected a model.
    #[error("MuJoCo could not load {source_name}: {message}")]
    Load {
        source_name: String,
        message: String,
    },
    /// `mju_error` was raised inside a MuJoCo call (the data is reset before reuse).
    #[error("MuJoCo error in {call}: {message}")]
    Fatal { call: &'static str, message: String },
    /// A simulation became unstable (MuJoCo warning, e.g. bad qacc, or a non-finite state).
    #[error("unstable simulation at t = {time}: {message}")]
    Unstable { time: f64, message: String },
    /// Offscreen rendering is not available or failed (no EGL, no GL context...).
    #[error("cannot render: {message}")]
    Render { message: String },
}

/// The MuJoCo version number of the headers the bindings were generated from (222 = 2.2.2).
pub const HEADER_VERSION: i32 = ffi::mjVERSION_HEADER as i32;

/// The version number reported by the linked library (`mj_version()`).
pub fn library_version() -> i32 {
    // SAFETY: mj_version has no preconditions.
    unsafe { ffi::mj_version() }
}

/// "2.2.2" style string for `library_version()`.
pub fn version_string() -> String {
    let v = library_version();
    format!("{}.{}.{}", v / 100, (v / 10) % 10, v % 10)
}

/// Checks the library version against the header once and installs the error handlers.
pub fn init() -> Result<(), MjError> {
    static INIT: OnceLock<Result<(), MjError>> = OnceLock::new();
    INIT.get_or_init(|| {
        let found = library_version();
        if found != HEADER_VERSION {
            return Err(MjError::VersionMismatch {
                expected: HEADER_VERSION,
                found,
            });
        }
        // SAFETY: installs plain C function pointers; done once, before any other call.
        unsafe { ffi::abq_install_handlers() };
        Ok(())
    })
    .clone()
}

fn last_error(call: &'static str) -> MjError {
    // SAFETY: returns a pointer to a NUL-terminated thread-local buffer.
    let msg = unsafe { CStr::from_ptr(ffi::abq_last_error()) };
    MjError::Fatal {
        call,
        message: msg.to_string_lossy().trim().to_string(),
    }
}

/// Takes the MuJoCo warnings raised on this thread since the last call: (count, first text).
pub fn take_warnings() -> (usize, String) {
    let mut buf = [0 as c_char; 1024];
    // SAFETY: buf is writable for its full length.
    let n = unsafe { ffi::abq_take_warnings(buf.as_mut_ptr(), buf.len() as c_int) };
    // SAFETY: the shim always NUL-terminates within len.
    let text = unsafe { CStr::from_ptr(buf.as_ptr()) }
        .to_string_lossy()
        .trim()
        .to_string();
    (n.max(0) as usize, text)
}

struct ModelPtr(*mut ffi::mjModel);
// SAFETY: an mjModel is only read after compilation; MuJoCo allows sharing it across threads.
unsafe impl Send for ModelPtr {}
unsafe impl Sync for ModelPtr {}
impl Drop for ModelPtr {
    fn drop(&mut self) {
        // SAFETY: we own the pointer, made by mj_loadXML.
        unsafe { ffi::mj_deleteModel(self.0) }
    }
}

/// A compiled MuJoCo model (`mjModel`), cheap to clone and shared read-only.
#[derive(Clone)]
pub struct Model {
    ptr: Arc<ModelPtr>,
}

struct Vfs(*mut ffi::mjVFS);
impl Drop for Vfs {
    fn drop(&mut self) {
        // SAFETY: allocated below with the layout of mjVFS; mj_deleteVFS frees the file buffers.
        unsafe {
            ffi::mj_deleteVFS(self.0);
            std::alloc::dealloc(self.0 as *mut u8, std::alloc::Layout::new::<ffi::mjVFS>());
        }
    }
}

impl Model {
    /// Compiles a model from an XML file on disk.
    pub fn from_xml_path(path: &Path) -> Result<Model, MjError> {
        init()?;
        let name = path.display().to_string();
        let c_path = CString::new(name.clone()).map_err(|_| MjError::Load {
            source_name: name.clone(),
            message: "path contains a NUL byte".into(),
        })?;
        if !path.exists() {
            return Err(MjError::Load {
                source_name: name,
                message: "file not found".into(),
            });
        }
        Self::load(&c_path, std::ptr::null(), name)
    }

    /// Compiles a model from XML bytes held in memory, through MuJoCo's virtual file system.
    /// `name` is the file name MuJoCo sees (it must end in `.xml`).
    pub fn from_xml_bytes(name: &str, xml: &[u8]) -> Result<Model, MjError> {
        init()?;
        let c_name = CString::new(name).map_err(|_| MjError::Load {
            source_name: name.into(),
            message: "name contains a NUL byte".into(),
        })?;
        let layout = std::alloc::Layout::new::<ffi::mjVFS>();
        // SAFETY: mjVFS is plain data (~2 MB, too big for the stack); zeroed then initialised
        // by mj_defaultVFS. The Vfs guard frees it on every path.
        let vfs = unsafe {
            let p = std::alloc::alloc_zeroed(layout) as *mut ffi::mjVFS;
            if p.is_null() {
                std::alloc::handle_alloc_error(layout);
            }
            ffi::mj_defaultVFS(p);
            Vfs(p)
        };
        // SAFETY: vfs.0 is a valid, initialised VFS; the slot index comes from MuJoCo itself.
        unsafe {
            let rc = ffi::mj_makeEmptyFileVFS(vfs.0, c_name.as_ptr(), xml.len() as c_int);
            if rc != 0 {
                return Err(MjError::Load {
                    source_name: name.into(),
                    message: format!("cannot add the file to MuJoCo's VFS (code {rc})"),
                });
            }
            let idx = ffi::mj_findFileVFS(vfs.0, c_name.as_ptr());
            if idx < 0 {
                return Err(MjError::Load {
                    source_name: name.into(),
                    message: "file vanished from MuJoCo's VFS".into(),
                });
            }
            let dst = (*vfs.0).filedata[idx as usize] as *mut u8;
            std::ptr::copy_nonoverlapping(xml.as_ptr(), dst, xml.len());
        }
        Self::load(&c_name, vfs.0, name.to_string())
    }

    fn load(c_name: &CStr, vfs: *const ffi::mjVFS, source_name: String) -> Result<Model, MjError> {
        let mut err = [0 as c_char; 1000];
        let mut out: *mut ffi::mjModel = std::ptr::null_mut();
        // SAFETY: all pointers are valid for the call; err is writable for its length.
        let rc = unsafe {
            ffi::abq_load_xml(
                c_name.as_ptr(),
                vfs,
                err.as_mut_ptr(),
                err.len() as c_int,
                &mut out,
            )
        };
        if rc != 0 {
            return Err(last_error("mj_loadXML"));
        }
        if out.is_null() {
            // SAFETY: MuJoCo NUL-terminates the error buffer.
            let message = unsafe { CStr::from_ptr(err.as_ptr()) }
                .to_string_lossy()
                .trim()
                .to_string();
            return Err(MjError::Load {
                source_name,
                message,
            });
        }
        take_warnings(); // compiler warnings are not simulation warnings
        Ok(Model {
            ptr: Arc::new(ModelPtr(out)),
        })
    }

    fn raw(&self) -> &ffi::mjModel {
        // SAFETY: the pointer is valid for as long as self lives.
        unsafe { &*self.ptr.0 }
    }

    /// Number of position coordinates.
    pub fn nq(&self) -> usize {
        self.raw().nq as usize
    }
    /// Number of degrees of freedom.
    pub fn nv(&self) -> usize {
        self.raw().nv as usize
    }
    /// Number of actuators.
    pub fn nu(&self) -> usize {
        self.raw().nu as usize
    }
    /// Number of bodies, world included.
    pub fn nbody(&self) -> usize {
        self.raw().nbody as usize
    }
    /// Number of sites.
    pub fn nsite(&self) -> usize {
        self.raw().nsite as usize
    }
    /// Simulation timestep (`opt.timestep`).
    pub fn timestep(&self) -> f64 {
        self.raw().opt.timestep
    }
    /// `qpos0`, the reference configuration (nq).
    pub fn qpos0(&self) -> &[f64] {
        self.slice(self.raw().qpos0, self.nq())
    }
    /// Body masses (nbody).
    pub fn body_mass(&self) -> &[f64] {
        self.slice(self.raw().body_mass, self.nbody())
    }
    /// Actuator control ranges, row-major (nu x 2).
    pub fn actuator_ctrlrange(&self) -> &[f64] {
        self.slice(self.raw().actuator_ctrlrange, 2 * self.nu())
    }

    /// Id of a named body, if any.
    pub fn body_id(&self, name: &str) -> Option<usize> {
        let c = CString::new(name).ok()?;
        // SAFETY: valid model and NUL-terminated name.
        let id =
            unsafe { ffi::mj_name2id(self.ptr.0, ffi::mjtObj__mjOBJ_BODY as c_int, c.as_ptr()) };
        (id >= 0).then_some(id as usize)
    }

    fn slice(&self, p: *const f64, n: usize) -> &[f64] {
        if n == 0 {
            return &[];
        }
        // SAFETY: MuJoCo allocates model arrays of exactly these sizes; they live with the model.
        unsafe { std::slice::from_raw_parts(p, n) }
    }
}

/// Simulation state (`mjData`) for one [`Model`], freed on drop.
pub struct Data {
    model: Model,
    ptr: *mut ffi::mjData,
    poisoned: bool,
}

// SAFETY: an mjData is used by one thread at a time (we take &mut for every call).
unsafe impl Send for Data {}

macro_rules! field {
    ($(#[$doc:meta])* $name:ident, $name_mut:ident, $len:expr) => {
        $(#[$doc])*
        pub fn $name(&self) -> &[f64] {
            let n = $len(&self.model);
            // SAFETY: mjData arrays have the documented sizes and live as long as self.
            unsafe { std::slice::from_raw_parts((*self.ptr).$name, n) }
        }
        $(#[$doc])*
        pub fn $name_mut(&mut self) -> &mut [f64] {
            let n = $len(&self.model);
            // SAFETY: as above, and &mut self gives exclusive access.
            unsafe { std::slice::from_raw_parts_mut((*self.ptr).$name, n) }
        }
    };
}

impl Data {
    /// Allocates data for `model` (`mj_makeData`), in the state of `mj_resetData`.
    pub fn new(model: &Model) -> Result<Data, MjError> {
        let mut out: *mut ffi::mjData = std::ptr::null_mut();
        // SAFETY: valid model pointer.
        let rc = unsafe { ffi::abq_make_data(model.ptr.0, &mut out) };
        if rc != 0 || out.is_null() {
            return Err(last_error("mj_makeData"));
        }
        Ok(Data {
            model: model.clone(),
            ptr: out,
            poisoned: false,
        })
    }

    /// The model this data belongs to.
    pub fn model(&self) -> &Model {
        &self.model
    }

    fn guarded(
        &mut self,
        call: &'static str,
        f: impl FnOnce(*const ffi::mjModel, *mut ffi::mjData) -> c_int,
    ) -> Result<(), MjError> {
        if self.poisoned {
            // A previous mju_error left the data half-updated; start from a clean state.
            self.reset()?;
        }
        if f(self.model.ptr.0, self.ptr) != 0 {
            self.poisoned = true;
            return Err(last_error(call));
        }
        Ok(())
    }

    /// `mj_resetData`: qpos = qpos0, qvel = 0, warm start = 0, time = 0.
    pub fn reset(&mut self) -> Result<(), MjError> {
        // SAFETY: model and data belong together.
        let rc = unsafe { ffi::abq_reset_data(self.model.ptr.0, self.ptr) };
        if rc != 0 {
            return Err(last_error("mj_resetData"));
        }
        self.poisoned = false;
        Ok(())
    }

    /// `mj_forward` (note: it also writes `qacc_warmstart` and normalises quaternions).
    pub fn forward(&mut self) -> Result<(), MjError> {
        // SAFETY: model and data belong together.
        self.guarded("mj_forward", |m, d| unsafe { ffi::abq_forward(m, d) })?;
        self.check_stable()
    }

    /// `n` calls of `mj_step`.
    pub fn step(&mut self, n: usize) -> Result<(), MjError> {
        // SAFETY: model and data belong together.
        self.guarded("mj_step", |m, d| unsafe { ffi::abq_step(m, d, n as c_int) })?;
        self.check_stable()
    }

    /// `mj_rnePostConstraint`: fills cacc, cfrc_int and cfrc_ext.
    pub fn rne_post_constraint(&mut self) -> Result<(), MjError> {
        // SAFETY: model and data belong together.
        self.guarded("mj_rnePostConstraint", |m, d| unsafe {
            ffi::abq_rne_post_constraint(m, d)
        })
    }

    /// MuJoCo resets the data itself when it meets a bad qacc; we report it instead of
    /// letting the episode go on from a silently reset state.
    fn check_stable(&mut self) -> Result<(), MjError> {
        let (n, text) = take_warnings();
        // SAFETY: reading plain fields of a valid mjData.
        let badqacc =
            unsafe { (*self.ptr).warning[ffi::mjtWarning__mjWARN_BADQACC as usize].number };
        if n > 0 || badqacc > 0 {
            let message = if text.is_empty() {
                "bad number in qacc (MuJoCo reset the state)".to_string()
            } else {
                text
            };
            // Clear the counters so the next episode starts clean after a reset.
            // SAFETY: as above; writing plain ints.
            unsafe {
                for w in (*self.ptr).warning.iter_mut() {
                    w.number = 0;
                }
            }
            return Err(MjError::Unstable {
                time: self.time(),
                message,
            });
        }
        Ok(())
    }

    /// Simulation time.
    pub fn time(&self) -> f64 {
        // SAFETY: plain field of a valid mjData.
        unsafe { (*self.ptr).time }
    }

    field!(/// Positions (nq).
        qpos, qpos_mut, |m: &Model| m.nq());
    field!(/// Velocities (nv).
        qvel, qvel_mut, |m: &Model| m.nv());
    field!(/// Controls (nu).
        ctrl, ctrl_mut, |m: &Model| m.nu());
    field!(/// Warm start accelerations (nv).
        qacc_warmstart, qacc_warmstart_mut, |m: &Model| m.nv());
    field!(/// Body frame positions (nbody x 3).
        xpos, xpos_mut, |m: &Model| 3 * m.nbody());
    field!(/// Body centre-of-mass positions (nbody x 3).
        xipos, xipos_mut, |m: &Model| 3 * m.nbody());
    field!(/// COM-based body inertias (nbody x 10).
        cinert, cinert_mut, |m: &Model| 10 * m.nbody());
    field!(/// COM-based body velocities (nbody x 6).
        cvel, cvel_mut, |m: &Model| 6 * m.nbody());
    field!(/// Actuator forces in joint space (nv).
        qfrc_actuator, qfrc_actuator_mut, |m: &Model| m.nv());
    field!(/// External contact forces per body (nbody x 6), after `rne_post_constraint`.
        cfrc_ext, cfrc_ext_mut, |m: &Model| 6 * m.nbody());
    field!(/// Site positions (nsite x 3).
        site_xpos, site_xpos_mut, |m: &Model| 3 * m.nsite());
    field!(/// Constraint forces in joint space (nv).
        qfrc_constraint, qfrc_constraint_mut, |m: &Model| m.nv());
}

impl Drop for Data {
    fn drop(&mut self) {
        // SAFETY: we own the pointer, made by mj_makeData.
        unsafe { ffi::mj_deleteData(self.ptr) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BOX: &str =
        r#"<mujoco><worldbody><body><freejoint/><geom size="0.1"/></body></worldbody></mujoco>"#;

    #[test]
    fn version_matches_header() {
        init().unwrap();
        assert_eq!(library_version(), 222);
        assert_eq!(version_string(), "2.2.2");
    }

    #[test]
    fn xml_error_is_an_err_with_mujocos_message() {
        let err = Model::from_xml_bytes(
            "bad.xml",
            b"<mujoco><worldbody><body><geom type='nosuch'/></body></worldbody></mujoco>",
        )
        .err()
        .unwrap();
        let text = err.to_string();
        assert!(text.contains("bad.xml"), "{text}");
        assert!(
            text.to_lowercase().contains("invalid") || text.contains("nosuch"),
            "{text}"
        );
    }

    #[test]
    fn missing_file_is_an_err() {
        let err = Model::from_xml_path(Path::new("/nonexistent/model.xml"))
            .err()
            .unwrap();
        assert!(err.to_string().contains("file not found"));
    }

    #[test]
    fn fatal_mujoco_error_does_not_end_the_process() {
        // The stack is big enough for the contact-free forward pass the compiler runs,
        // too small once the falling box touches the floor: mj_stackAlloc raises mju_error.
        let xml = r#"<mujoco><size nstack="200"/><worldbody><geom type="plane" size="5 5 .1"/>
            <body pos="0 0 0.3"><freejoint/><geom type="box" size=".1 .1 .1"/></body></worldbody></mujoco>"#;
        let model = Model::from_xml_bytes("tiny.xml", xml.as_bytes()).unwrap();
        let mut data = Data::new(&model).unwrap();
        let Err(err) = data.step(200) else {
            panic!("stack overflow must be an error")
        };
        match &err {
            MjError::Fatal { call, message } => {
                assert_eq!(*call, "mj_step");
                assert!(message.to_lowercase().contains("stack"), "{message}");
            }
            other => panic!("unexpected {other:?}"),
        }
        // The process is alive, and another simulation on this thread works normally.
        let good = Model::from_xml_bytes("box.xml", BOX.as_bytes()).unwrap();
        let mut d2 = Data::new(&good).unwrap();
        d2.step(10).unwrap();
        assert!(d2.qpos()[2] < 0.0, "the box falls under gravity");
    }

    #[test]
    fn bad_qacc_is_reported_as_unstable() {
        let model = Model::from_xml_bytes("box.xml", BOX.as_bytes()).unwrap();
        let mut data = Data::new(&model).unwrap();
        data.qvel_mut()[0] = f64::NAN;
        let Err(err) = data.step(1) else {
            panic!("NaN velocity must be reported")
        };
        assert!(matches!(err, MjError::Unstable { .. }), "{err:?}");
        // After the report the data is usable again.
        data.reset().unwrap();
        data.step(1).unwrap();
    }
}
