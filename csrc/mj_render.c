/* Offscreen rendering of a MuJoCo model with MuJoCo's own renderer (mjv_updateScene,
 * mjr_render, mjr_readPixels), on a headless OpenGL context from EGL.
 *
 * libEGL is opened at run time (dlopen), so the abq-bench binary has no link-time
 * dependency on any GL library: training never needs one, and `play --video` says
 * what to install when it is missing. The EGL display is Mesa's surfaceless platform
 * (software rendering through llvmpipe needs no GPU, no X server), else the default.
 * MuJoCo loads the GL functions itself (its glad loader finds libEGL.so).
 *
 * The few EGL names needed are declared here, so building needs no EGL headers.
 * Every MuJoCo call that can raise mju_error runs under the guard of mj_guard.c.
 */
#include <dlfcn.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <mujoco/mujoco.h>

typedef void *EGLDisplay;
typedef void *EGLConfig;
typedef void *EGLContext;
typedef void *EGLSurface;
typedef int EGLint;
typedef unsigned int EGLBoolean;
typedef unsigned int EGLenum;

#define EGL_NONE 0x3038
#define EGL_RED_SIZE 0x3024
#define EGL_GREEN_SIZE 0x3023
#define EGL_BLUE_SIZE 0x3022
#define EGL_ALPHA_SIZE 0x3021
#define EGL_DEPTH_SIZE 0x3025
#define EGL_STENCIL_SIZE 0x3026
#define EGL_SURFACE_TYPE 0x3033
#define EGL_PBUFFER_BIT 0x0001
#define EGL_RENDERABLE_TYPE 0x3040
#define EGL_OPENGL_BIT 0x0008
#define EGL_OPENGL_API 0x30A2
#define EGL_VENDOR 0x3053
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD

struct egl_fns {
  void *lib;
  EGLDisplay (*GetDisplay)(void *);
  EGLDisplay (*GetPlatformDisplayEXT)(EGLenum, void *, const EGLint *);
  EGLBoolean (*Initialize)(EGLDisplay, EGLint *, EGLint *);
  EGLBoolean (*ChooseConfig)(EGLDisplay, const EGLint *, EGLConfig *, EGLint, EGLint *);
  EGLBoolean (*BindAPI)(EGLenum);
  EGLContext (*CreateContext)(EGLDisplay, EGLConfig, EGLContext, const EGLint *);
  EGLBoolean (*MakeCurrent)(EGLDisplay, EGLSurface, EGLSurface, EGLContext);
  EGLBoolean (*DestroyContext)(EGLDisplay, EGLContext);
  EGLBoolean (*Terminate)(EGLDisplay);
  EGLint (*GetError)(void);
  void *(*GetProcAddress)(const char *);
  const char *(*QueryString)(EGLDisplay, EGLint);
};

struct abq_renderer {
  struct egl_fns egl;
  EGLDisplay display;
  EGLContext context;
  int width, height;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext con;
  int con_made, scene_made;
  char vendor[128];
};

static void set_err(char *err, int len, const char *msg) {
  if (err && len > 0) snprintf(err, (size_t)len, "%s", msg);
}

static int load_egl(struct egl_fns *f, char *err, int len) {
  memset(f, 0, sizeof *f);
  f->lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL);
  if (!f->lib) {
    char msg[512];
    snprintf(msg, sizeof msg,
             "cannot open libEGL.so.1 (%s): install Debian's libegl1 libegl-mesa0 "
             "libgl1-mesa-dri libegl-dev (scripts/setup.sh does)",
             dlerror());
    set_err(err, len, msg);
    return 1;
  }
#define SYM(field, name)                                          \
  *(void **)(&f->field) = dlsym(f->lib, name);                    \
  if (!f->field) {                                                \
    set_err(err, len, "libEGL.so.1 lacks " name);                 \
    return 1;                                                     \
  }
  SYM(GetDisplay, "eglGetDisplay")
  SYM(Initialize, "eglInitialize")
  SYM(ChooseConfig, "eglChooseConfig")
  SYM(BindAPI, "eglBindAPI")
  SYM(CreateContext, "eglCreateContext")
  SYM(MakeCurrent, "eglMakeCurrent")
  SYM(DestroyContext, "eglDestroyContext")
  SYM(Terminate, "eglTerminate")
  SYM(GetError, "eglGetError")
  SYM(GetProcAddress, "eglGetProcAddress")
  SYM(QueryString, "eglQueryString")
#undef SYM
  *(void **)(&f->GetPlatformDisplayEXT) = f->GetProcAddress("eglGetPlatformDisplayEXT");
  return 0;
}

/* Mesa's surfaceless display (no window system needed), else the default display. */
static int open_display(struct abq_renderer *r, char *err, int len) {
  struct egl_fns *f = &r->egl;
  EGLint major = 0, minor = 0;
  if (f->GetPlatformDisplayEXT) {
    r->display = f->GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, NULL, NULL);
    if (r->display && f->Initialize(r->display, &major, &minor)) return 0;
  }
  r->display = f->GetDisplay(NULL);
  if (r->display && f->Initialize(r->display, &major, &minor)) return 0;
  char msg[256];
  snprintf(msg, sizeof msg,
           "no EGL display (eglInitialize error 0x%x): Mesa's EGL (libegl-mesa0) with "
           "its surfaceless platform is needed for headless rendering",
           f->GetError());
  set_err(err, len, msg);
  return 1;
}

static int make_context(struct abq_renderer *r, char *err, int len) {
  struct egl_fns *f = &r->egl;
  const EGLint attribs[] = {EGL_RED_SIZE,     8, EGL_GREEN_SIZE,      8,
                            EGL_BLUE_SIZE,    8, EGL_ALPHA_SIZE,      8,
                            EGL_DEPTH_SIZE,   24, EGL_STENCIL_SIZE,   8,
                            EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                            EGL_OPENGL_BIT,   EGL_NONE};
  EGLConfig config = NULL;
  EGLint n = 0;
  char msg[256];
  if (!f->ChooseConfig(r->display, attribs, &config, 1, &n) || n < 1) {
    snprintf(msg, sizeof msg, "no EGL config with RGBA8, depth 24 and OpenGL (0x%x)",
             f->GetError());
    set_err(err, len, msg);
    return 1;
  }
  if (!f->BindAPI(EGL_OPENGL_API)) {
    set_err(err, len, "eglBindAPI(EGL_OPENGL_API) failed: desktop OpenGL is needed");
    return 1;
  }
  r->context = f->CreateContext(r->display, config, NULL, NULL);
  if (!r->context) {
    snprintf(msg, sizeof msg, "eglCreateContext failed (0x%x)", f->GetError());
    set_err(err, len, msg);
    return 1;
  }
  if (!f->MakeCurrent(r->display, NULL, NULL, r->context)) {
    snprintf(msg, sizeof msg, "eglMakeCurrent failed (0x%x)", f->GetError());
    set_err(err, len, msg);
    return 1;
  }
  const char *vendor = f->QueryString(r->display, EGL_VENDOR);
  snprintf(r->vendor, sizeof r->vendor, "%s", vendor ? vendor : "?");
  return 0;
}

extern int abq_guarded_call(void (*fn)(void *), void *arg);
extern const char *abq_last_error(void);

struct make_args {
  const mjModel *m;
  struct abq_renderer *r;
};

static void make_scene(void *p) {
  struct make_args *a = p;
  struct abq_renderer *r = a->r;
  mjv_makeScene(a->m, &r->scene, 2000);
  r->scene_made = 1;
  mjr_makeContext(a->m, &r->con, mjFONTSCALE_150);
  r->con_made = 1;
  mjr_setBuffer(mjFB_OFFSCREEN, &r->con);
}

void abq_renderer_free(struct abq_renderer *r) {
  if (!r) return;
  if (r->con_made) mjr_freeContext(&r->con);
  if (r->scene_made) mjv_freeScene(&r->scene);
  if (r->context) {
    r->egl.MakeCurrent(r->display, NULL, NULL, NULL);
    r->egl.DestroyContext(r->display, r->context);
  }
  if (r->display) r->egl.Terminate(r->display);
  free(r);
}

/* A renderer of `m` at width x height (the model's offscreen buffer is resized to fit:
 * `m` must not be shared with a thread that renders). 0 on success, else 1 with the
 * reason in err. The GL context is current on the calling thread only. */
int abq_renderer_new(mjModel *m, int width, int height, struct abq_renderer **out, char *err,
                     int len) {
  *out = NULL;
  struct abq_renderer *r = calloc(1, sizeof *r);
  if (!r) {
    set_err(err, len, "out of memory");
    return 1;
  }
  if (load_egl(&r->egl, err, len) || open_display(r, err, len) || make_context(r, err, len)) {
    abq_renderer_free(r);
    return 1;
  }
  r->width = width;
  r->height = height;
  m->vis.global.offwidth = width;
  m->vis.global.offheight = height;
  mjv_defaultScene(&r->scene);
  mjv_defaultCamera(&r->camera);
  mjv_defaultOption(&r->option);
  mjr_defaultContext(&r->con);
  struct make_args a = {m, r};
  if (abq_guarded_call(make_scene, &a) != 0) {
    char msg[1100];
    snprintf(msg, sizeof msg, "MuJoCo could not make its render context: %s", abq_last_error());
    set_err(err, len, msg);
    abq_renderer_free(r);
    return 1;
  }
  if (r->con.currentBuffer != mjFB_OFFSCREEN || r->con.offWidth < width ||
      r->con.offHeight < height) {
    char msg[200];
    snprintf(msg, sizeof msg, "MuJoCo's offscreen buffer is %dx%d, %dx%d was asked for",
             r->con.offWidth, r->con.offHeight, width, height);
    set_err(err, len, msg);
    abq_renderer_free(r);
    return 1;
  }
  *out = r;
  return 0;
}

const char *abq_renderer_vendor(const struct abq_renderer *r) { return r->vendor; }

/* Points the camera: a fixed model camera (id >= 0), else the free camera looking at
 * `lookat` from `distance`, `azimuth` and `elevation` (negative distance: MuJoCo's
 * default), tracking body `track_body` when >= 0. */
void abq_renderer_camera(struct abq_renderer *r, int fixed_id, int track_body,
                         double distance, double azimuth, double elevation,
                         const double *lookat) {
  mjv_defaultCamera(&r->camera);
  if (fixed_id >= 0) {
    r->camera.type = mjCAMERA_FIXED;
    r->camera.fixedcamid = fixed_id;
    return;
  }
  r->camera.type = track_body >= 0 ? mjCAMERA_TRACKING : mjCAMERA_FREE;
  r->camera.trackbodyid = track_body;
  if (distance > 0) r->camera.distance = distance;
  r->camera.azimuth = azimuth;
  r->camera.elevation = elevation;
  if (lookat) {
    for (int i = 0; i < 3; i++) r->camera.lookat[i] = lookat[i];
  }
}

struct frame_args {
  const mjModel *m;
  mjData *d;
  struct abq_renderer *r;
  unsigned char *rgb;
};

static void render_frame(void *p) {
  struct frame_args *a = p;
  struct abq_renderer *r = a->r;
  mjrRect viewport = {0, 0, r->width, r->height};
  mjv_updateScene(a->m, a->d, &r->option, NULL, &r->camera, mjCAT_ALL, &r->scene);
  mjr_render(viewport, &r->scene, &r->con);
  mjr_readPixels(a->rgb, NULL, viewport, &r->con);
}

/* Draws `d` into rgb (width x height x 3, bottom row first, as OpenGL reads). */
int abq_renderer_frame(struct abq_renderer *r, const mjModel *m, mjData *d,
                       unsigned char *rgb) {
  struct frame_args a = {m, d, r, rgb};
  return abq_guarded_call(render_frame, &a);
}
