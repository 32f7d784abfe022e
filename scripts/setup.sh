#!/usr/bin/env bash
# Installs the system packages abq-bench needs on Debian (idempotent).
#   libmujoco-dev   MuJoCo 2.2.2 headers and library (the physics)
#   libclang-dev    libclang for bindgen in build.rs
#   pkg-config, build-essential, cmake   C/C++ toolchain (Box2D is built with cmake)
#   libopenblas-dev single-threaded SGEMM for the networks
#   libxsmm-dev     libxsmm 1.17 (static), for the `xsmm` build's small-matrix kernels
#   libegl1 libegl-mesa0 libgl1-mesa-dri libegl-dev libgl-dev
#                   `play --video`: a headless OpenGL context (Mesa's EGL, llvmpipe) for
#                   MuJoCo's renderer, whose GL loader opens libEGL.so/libGL.so
#   ffmpeg          `play --video out.mp4` (H.264), and ffprobe for the tests
# With ABQ_TB_VENV=1 also (scripts/test.sh sets it): python3-venv, and target/tb-venv, a
# venv with TensorBoard (pinned below) whose own reader checks the event files.
# With ABQ_WITH_SLURM=1 also (for the local-cluster test, scripts/slurm-local.sh):
#   slurm-wlm, munge   Slurm's daemons and client tools, and its authentication
# With ABQ_BLAS=mkl also (for the `mkl` build, faster on Intel CPUs; docs/performance.md):
#   libmkl-rt          Intel MKL from Debian's non-free component, which this enables
# Uses sudo only when not root. Set ABQ_SKIP_APT=1 to skip (packages already present).
set -euo pipefail

PACKAGES=(libmujoco-dev libclang-dev pkg-config build-essential cmake libopenblas-dev libxsmm-dev
  libegl1 libegl-mesa0 libgl1-mesa-dri libegl-dev libgl-dev ffmpeg)
TENSORBOARD_PIN="tensorboard==2.21.0"
if [ "${ABQ_TB_VENV:-0}" = "1" ]; then
  PACKAGES+=(python3-venv)
fi
if [ "${ABQ_WITH_SLURM:-0}" = "1" ]; then
  PACKAGES+=(slurm-wlm munge)
fi

if [ "${ABQ_BLAS:-openblas}" = "mkl" ]; then
  PACKAGES+=(libmkl-rt)
fi

# The TensorBoard venv (after the packages: it needs python3-venv).
make_tb_venv() {
  [ "${ABQ_TB_VENV:-0}" = "1" ] || return 0
  local venv target_dir
  target_dir=${CARGO_TARGET_DIR:-target}
  venv="$target_dir/tb-venv"
  if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c "import tensorboard" 2>/dev/null; then
    return 0
  fi
  echo "setup.sh: making $venv ($TENSORBOARD_PIN)"
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check "$TENSORBOARD_PIN" "numpy<3"
}

if [ "${ABQ_SKIP_APT:-0}" = "1" ]; then
  make_tb_venv
  exit 0
fi

# The first URI the machine's apt sources use for suite $1 (deb822 .sources files, then
# one-line .list files), e.g. http://deb.debian.org/debian or a local mirror.
debian_archive_uri() {
  local suite=$1 f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk -v suite="$suite" '
      /^[ \t]*#/ { next }
      /^[ \t]*$/ { if (uri != "" && ok) { print uri; exit } uri = ""; ok = 0; next }
      tolower($1) == "uris:" { uri = $2 }
      tolower($1) == "suites:" { for (i = 2; i <= NF; i++) if ($i == suite) ok = 1 }
      END { if (uri != "" && ok) print uri }' "$f" | head -n1
  done | head -n1 | grep . && return 0
  cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
    awk -v suite="$suite" '$1 == "deb" { for (i = 2; i <= NF; i++) if ($i !~ /^\[/ && $i ~ /:\/\//) { if ($(i+1) == suite) { print $i; exit } } }' |
    head -n1
}

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup.sh: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    SUDO="sudo"
  fi
  echo "setup.sh: installing ${missing[*]}"
  nonfree=/etc/apt/sources.list.d/abq-bench-non-free.sources
  if [ "${ABQ_BLAS:-openblas}" = "mkl" ] && [ ! -e "$nonfree" ]; then
    . /etc/os-release
    # The machine's own mirror (or proxy) for the main archive, from its apt sources, so
    # that the non-free component comes from where everything else does.
    uri=$(debian_archive_uri "$VERSION_CODENAME")
    if [ -z "$uri" ]; then
      echo "setup.sh: no apt source serves suite $VERSION_CODENAME; add the non-free component by hand" >&2
      exit 1
    fi
    printf 'Types: deb\nURIs: %s\nSuites: %s %s-updates\nComponents: non-free\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
      "$uri" "$VERSION_CODENAME" "$VERSION_CODENAME" | $SUDO tee "$nonfree" >/dev/null
  fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if ! command -v cargo >/dev/null; then
  echo "setup.sh: cargo not found; install Rust (rustup) first" >&2
  exit 1
fi
make_tb_venv
echo "setup.sh: system packages ready (MuJoCo $(dpkg-query -W -f='${Version}' libmujoco-dev))"
