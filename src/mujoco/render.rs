//! MuJoCo's own renderer (`mjv_updateScene`, `mjr_render`, `mjr_readPixels`) into an
//! offscreen buffer, on a headless EGL context (Mesa's surfaceless platform, software
//! rendering). The GL side lives in `csrc/mj_render.c`; libEGL is opened at run time, so
//! nothing else in the binary depends on a GL library.

use super::{ffi, Data, MjError, Model};
use std::ffi::{c_char, c_int, CStr, CString};

#[repr(C)]
struct RawRenderer {
    _opaque: [u8; 0],
}

extern "C" {
    fn abq_renderer_new(
        m: *mut ffi::mjModel,
        width: c_int,
        height: c_int,
        out: *mut *mut RawRenderer,
        err: *mut c_char,
        len: c_int,
    ) -> c_int;
    fn abq_renderer_free(r: *mut RawRenderer);
    fn abq_renderer_vendor(r: *const RawRenderer) -> *const c_char;
    fn abq_renderer_camera(
        r: *mut RawRenderer,
        fixed_id: c_int,
        track_body: c_int,
        distance: f64,
        azimuth: f64,
        elevation: f64,
        lookat: *const f64,
    );
    fn abq_renderer_frame(
        r: *mut RawRenderer,
        m: *const ffi::mjModel,
        d: *mut ffi::mjData,
        rgb: *mut u8,
    ) -> c_int;
}

/// Where the camera looks from.
#[derive(Debug, Clone, PartialEq)]
pub enum Camera {
    /// A camera of the model, by name (Gymnasium's v4 envs render from `track`).
    Named(String),
    /// The free camera (MuJoCo's defaults where a value is None).
    Free {
        distance: Option<f64>,
        azimuth: f64,
        elevation: f64,
        lookat: Option<[f64; 3]>,
    },
}

/// An offscreen renderer of one model, with its own copy of the simulation state (a
/// frame never touches the env's `mjData`). Not `Send`: the GL context is current on the
/// thread that made it.
pub struct Renderer {
    raw: *mut RawRenderer,
    data: Data,
    width: usize,
    height: usize,
    /// What OpenGL reads (bottom row first) and the frame (top row first).
    gl: Vec<u8>,
    frame: Vec<u8>,
    _not_send: std::marker::PhantomData<*const ()>,
}

impl Renderer {
    /// A renderer for `model` (which it keeps: its offscreen size is set to fit) drawing
    /// `width` x `height` frames from `camera`.
    pub fn new(
        model: Model,
        width: usize,
        height: usize,
        camera: &Camera,
    ) -> Result<Renderer, MjError> {
        let render_err = |message: String| MjError::Render { message };
        if width == 0 || height == 0 || width > 4096 || height > 4096 {
            return Err(render_err(format!(
                "frame size {width}x{height}: each side must be 1 to 4096 pixels"
            )));
        }
        let data = Data::new(&model)?;
        let mut raw: *mut RawRenderer = std::ptr::null_mut();
        let mut err = [0 as c_char; 1200];
        // SAFETY: the model pointer is valid and owned by `data`'s model, which nothing
        // else renders; err is writable for its length.
        let rc = unsafe {
            abq_renderer_new(
                model.ptr.0,
                width as c_int,
                height as c_int,
                &mut raw,
                err.as_mut_ptr(),
                err.len() as c_int,
            )
        };
        if rc != 0 || raw.is_null() {
            // SAFETY: the shim NUL-terminates err.
            let msg = unsafe { CStr::from_ptr(err.as_ptr()) };
            return Err(render_err(msg.to_string_lossy().into_owned()));
        }
        let mut r = Renderer {
            raw,
            data,
            width,
            height,
            gl: vec![0; width * height * 3],
            frame: vec![0; width * height * 3],
            _not_send: std::marker::PhantomData,
        };
        r.set_camera(camera)?;
        Ok(r)
    }

    /// Points the camera.
    pub fn set_camera(&mut self, camera: &Camera) -> Result<(), MjError> {
        let model = self.data.model().clone();
        let (fixed, distance, azimuth, elevation, lookat) = match camera {
            Camera::Named(name) => {
                let c = CString::new(name.as_str()).map_err(|_| MjError::Render {
                    message: format!("camera name {name:?} has a NUL byte"),
                })?;
                // SAFETY: valid model and NUL-terminated name.
                let id = unsafe {
                    ffi::mj_name2id(model.ptr.0, ffi::mjtObj__mjOBJ_CAMERA as c_int, c.as_ptr())
                };
                if id < 0 {
                    return Err(MjError::Render {
                        message: format!("the model has no camera named {name:?}"),
                    });
                }
                (id, -1.0, 0.0, 0.0, None)
            }
            Camera::Free {
                distance,
                azimuth,
                elevation,
                lookat,
            } => (-1, distance.unwrap_or(-1.0), *azimuth, *elevation, *lookat),
        };
        let look = lookat.as_ref().map_or(std::ptr::null(), |l| l.as_ptr());
        // SAFETY: raw is a live renderer; look is null or points at 3 doubles.
        unsafe { abq_renderer_camera(self.raw, fixed, -1, distance, azimuth, elevation, look) };
        Ok(())
    }

    /// The EGL vendor (e.g. "Mesa Project"), for the record.
    pub fn vendor(&self) -> String {
        // SAFETY: the shim keeps a NUL-terminated copy for the renderer's life.
        unsafe { CStr::from_ptr(abq_renderer_vendor(self.raw)) }
            .to_string_lossy()
            .into_owned()
    }

    /// Frame size (width, height).
    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// Draws the state `qpos`/`qvel` (after `mj_forward` on the renderer's own data) and
    /// returns the RGB frame, top row first (`width * height * 3` bytes).
    pub fn frame(&mut self, qpos: &[f64], qvel: &[f64]) -> Result<&[u8], MjError> {
        let (nq, nv) = (self.data.model().nq(), self.data.model().nv());
        if qpos.len() != nq || qvel.len() != nv {
            return Err(MjError::Render {
                message: format!(
                    "state has {} positions and {} velocities, the model {nq} and {nv}",
                    qpos.len(),
                    qvel.len()
                ),
            });
        }
        self.data.qpos_mut().copy_from_slice(qpos);
        self.data.qvel_mut().copy_from_slice(qvel);
        self.data.forward()?;
        let m = self.data.model().ptr.0;
        // SAFETY: live renderer, model and data belong together, the buffer holds
        // width * height * 3 bytes.
        let rc = unsafe { abq_renderer_frame(self.raw, m, self.data.ptr, self.gl.as_mut_ptr()) };
        if rc != 0 {
            return Err(super::last_error("mjr_render"));
        }
        let row = self.width * 3;
        for (dst, src) in self
            .frame
            .chunks_exact_mut(row)
            .zip(self.gl.chunks_exact(row).rev())
        {
            dst.copy_from_slice(src);
        }
        Ok(&self.frame)
    }
}

impl Drop for Renderer {
    fn drop(&mut self) {
        // SAFETY: made by abq_renderer_new, freed once.
        unsafe { abq_renderer_free(self.raw) }
    }
}
