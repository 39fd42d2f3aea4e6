#!/usr/bin/env bash
# Installs MuJoCo's C library for the `mujoco` feature (`planner run --robot mujoco`): the pinned
# PyPI wheel `mujoco==3.17.0`, which ships `mujoco/libmujoco.so.3.17.0`, into a venv under
# target/, with the `libmujoco.so` link the linker looks for beside it. The wheel's Python
# dependencies are not installed (--no-deps): only the shared library is used.
#
#   eval "$(bash ci/install-mujoco.sh)"        # sets MUJOCO_DYNAMIC_LINK_DIR and LD_LIBRARY_PATH
#   cargo build --release --features mujoco
#
# It prints the two `export` lines on stdout (progress goes to stderr) and is quick to run again:
# an installed wheel of the pinned version is kept. The build bakes the directory into the
# binary's run path (build.rs), so `planner` finds the library without LD_LIBRARY_PATH as long as
# the venv stays where it is; LD_LIBRARY_PATH is for anything else that loads it.
set -euo pipefail
version=3.17.0
root=$(cd "$(dirname "$0")/.." && pwd)
venv=${MUJOCO_VENV:-$root/target/mujoco-venv}
python=${PYTHON:-python3}

if [ ! -x "$venv/bin/python" ]; then
  echo "making the venv $venv" >&2
  "$python" -m venv "$venv" >&2
fi
installed=$({ "$venv/bin/python" -m pip show mujoco 2>/dev/null || true; } | sed -n 's/^Version: //p')
if [ "$installed" != "$version" ]; then
  echo "installing mujoco==$version (its shared library) into $venv" >&2
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-deps \
    "mujoco==$version" >&2
fi
lib=$(find "$venv" -path "*/site-packages/mujoco/libmujoco.so.$version" -print -quit)
if [ -z "$lib" ]; then
  echo "the mujoco==$version wheel in $venv has no libmujoco.so.$version" >&2
  exit 1
fi
dir=$(dirname "$lib")
# mujoco-rs's build script links against `libmujoco.so`; the library's soname stays
# libmujoco.so.3.17.0, which is the file the loader then looks for.
ln -sf "libmujoco.so.$version" "$dir/libmujoco.so"
echo "export MUJOCO_DYNAMIC_LINK_DIR=$dir"
echo "export LD_LIBRARY_PATH=$dir\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}"
