#!/usr/bin/env bash
# The venv of the Python package's tests (python/tests) and examples: maturin, numpy, pytest,
# pandas, matplotlib, Ray, MuJoCo's Python package and the mcap reader from PyPI (pinned), then the
# package itself built into it with `maturin develop` (the dev profile).
#
#   bash ci/python-venv.sh            # makes or refreshes target/python-venv, prints its python
#   target/python-venv/bin/python -m pytest python/tests
#
# A user installs the package with `pip install ./python` (a release build); see docs/python.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
venv=${IS2L_VENV:-$root/target/python-venv}
python=${PYTHON:-python3}
# The versions the tests were written against; the package itself needs only numpy.
packages=(maturin==1.16.0 numpy==2.4.6 pytest==9.2.0 pandas==2.3.3 matplotlib==3.10.7
  ray==2.61.0 mujoco==3.17.0 pyyaml==6.0.3 mcap==1.6.0 zstandard==0.26.0)
if [ ! -x "$venv/bin/python" ]; then
  echo "making the venv $venv" >&2
  "$python" -m venv "$venv" >&2
fi
stamp="$venv/.is2l-packages"
if [ "$(cat "$stamp" 2>/dev/null || true)" != "${packages[*]}" ]; then
  echo "installing ${packages[*]} into $venv" >&2
  # uv (from PyPI) installs them in a fifth of pip's time: CI makes this venv on every run.
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check uv==0.9.18 >&2
  "$venv/bin/uv" pip install --quiet --python "$venv/bin/python" "${packages[@]}" >&2
  echo "${packages[*]}" >"$stamp"
fi
echo "building is2l into $venv (maturin develop)" >&2
(cd "$root/python" && VIRTUAL_ENV=$venv PATH="$venv/bin:$PATH" maturin develop --uv --quiet >&2)
echo "$venv/bin/python"
