/* A guard around MuJoCo calls that can raise mju_error.
 *
 * MuJoCo's default error handler prints and calls exit(). We install a handler that
 * longjmps back to the innermost guarded call on the same thread, so a fatal error in
 * one simulation comes back to Rust as an error code and message instead of ending the
 * process. Warnings are copied into a thread-local buffer for Rust to collect.
 * The mjData involved is left in an unspecified state: the Rust side marks it poisoned
 * and resets it before any further use.
 */
#include <setjmp.h>
#include <stdio.h>
#include <string.h>
#include <mujoco/mujoco.h>

#define ABQ_MSG_LEN 1024

static _Thread_local jmp_buf *abq_jmp = NULL;
static _Thread_local char abq_err[ABQ_MSG_LEN];
static _Thread_local char abq_warn[ABQ_MSG_LEN];
static _Thread_local int abq_nwarn = 0;

static void abq_error_handler(const char *msg) {
  snprintf(abq_err, ABQ_MSG_LEN, "%s", msg);
  if (abq_jmp) {
    longjmp(*abq_jmp, 1);
  }
  /* Outside a guarded call there is nowhere safe to go: MuJoCo would continue after a
   * fatal error. All fallible calls go through the guards below, so this is a bug. */
  fprintf(stderr, "abq-bench: unguarded MuJoCo error: %s\n", msg);
  abort();
}

static void abq_warning_handler(const char *msg) {
  if (abq_nwarn == 0) {
    snprintf(abq_warn, ABQ_MSG_LEN, "%s", msg);
  }
  abq_nwarn++;
}

void abq_install_handlers(void) {
  mju_user_error = abq_error_handler;
  mju_user_warning = abq_warning_handler;
}

const char *abq_last_error(void) { return abq_err; }

/* Returns the number of warnings since the last call and copies the first one. */
int abq_take_warnings(char *buf, int len) {
  int n = abq_nwarn;
  if (n > 0 && buf && len > 0) {
    snprintf(buf, (size_t)len, "%s", abq_warn);
  }
  abq_nwarn = 0;
  abq_warn[0] = 0;
  return n;
}

#define ABQ_GUARD(body)                 \
  jmp_buf env;                          \
  jmp_buf *prev = abq_jmp;              \
  abq_err[0] = 0;                       \
  if (setjmp(env) != 0) {               \
    abq_jmp = prev;                     \
    return 1;                           \
  }                                     \
  abq_jmp = &env;                       \
  body;                                 \
  abq_jmp = prev;                       \
  return 0;

/* n calls of mj_step; 0 on success, 1 after mju_error (message in abq_last_error). */
int abq_step(const mjModel *m, mjData *d, int n) {
  ABQ_GUARD(for (int i = 0; i < n; i++) mj_step(m, d))
}

int abq_forward(const mjModel *m, mjData *d) { ABQ_GUARD(mj_forward(m, d)) }

int abq_rne_post_constraint(const mjModel *m, mjData *d) {
  ABQ_GUARD(mj_rnePostConstraint(m, d))
}

int abq_reset_data(const mjModel *m, mjData *d) { ABQ_GUARD(mj_resetData(m, d)) }

int abq_make_data(const mjModel *m, mjData **out) {
  *out = NULL;
  ABQ_GUARD(*out = mj_makeData(m))
}

int abq_load_xml(const char *filename, const mjVFS *vfs, char *error, int error_sz,
                 mjModel **out) {
  *out = NULL;
  ABQ_GUARD(*out = mj_loadXML(filename, vfs, error, error_sz))
}

/* Any other call that can raise mju_error (the renderer's, in mj_render.c). */
int abq_guarded_call(void (*fn)(void *), void *arg) { ABQ_GUARD(fn(arg)) }
