#!/usr/bin/env bash
# The cost of calling from Python (issue 27): a plan on a small task and one skill inference
# from Python against the same calls in Rust, and a Ray sweep on this machine against `planner
# experiment`, all release builds, in one run.
#
#   bash bench/python/overhead.sh [OUT_DIR]      # prints a Markdown table; OUT_DIR keeps the data
#
# Builds the release CLI and the package (`maturin develop --release`) into
# target/python-bench-venv (numpy, ray), then runs bench/python/overhead.py, which also runs the
# Rust side: the divan bench `skills --bench inference skill_file` on the same skill and inputs.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$(mktemp -d)}
mkdir -p "$out"
venv=$root/target/python-bench-venv
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check maturin==1.16.0 \
  numpy==2.4.6 ray==2.61.0
(cd "$root" && cargo build --release --quiet --bin planner)
(cd "$root/python" && VIRTUAL_ENV=$venv PATH="$venv/bin:$PATH" maturin develop --release --quiet >&2)
cd "$root"
RAY_USAGE_STATS_ENABLED=0 PLANNER=$root/target/release/planner "$venv/bin/python" \
  bench/python/overhead.py "$out"
