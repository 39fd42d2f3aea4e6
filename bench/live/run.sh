#!/usr/bin/env bash
# The control loop's wall time with the live view (executor/benches/live.rs): one whole kitchen
# run without --live, with --live and no viewer, with the Rust test client and with the Python
# viewer the tests use (tests/support/live_viewer.py), all in one bench run. The bench prints
# how many control cycles a run is; divide the medians by it for the time per cycle.
# Usage: bench/live/run.sh   (from anywhere; dev profile, as the tests build it)
set -euo pipefail
cd "$(dirname "$0")/../.."
venv=target/live-viewer-venv
if ! "$venv/bin/python" -c 'import websockets' 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/python" -m pip install --quiet 'websockets==15.0.1'
fi
LIVE_VIEWER_PYTHON="$PWD/$venv/bin/python" \
  exec nice cargo bench -p executor --bench live --profile dev --locked
