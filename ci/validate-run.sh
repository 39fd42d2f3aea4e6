#!/usr/bin/env bash
# Records one kitchen run with `planner run --record` (the dev build the tests use, so CI builds
# nothing more) and validates every message of it against its channel's JSON Schema with the
# Python `mcap` and `jsonschema` packages; then validates the shipped scene, skills and perception
# files against docs/schema/ (`ruamel.yaml`, YAML 1.2 as the loaders read it). The packages come from
# PyPI into a local virtual environment (ci/.venv). Run from anywhere.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=ci/.venv
if ! "$venv/bin/python" -c "import mcap, jsonschema, ruamel.yaml" 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check "mcap>=1.1" "jsonschema>=4.18" \
    "ruamel.yaml>=0.18"
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# .ci/run passes the binary its test build made (PLANNER=target/debug/planner): `cargo run`
# resolves the features of one package, not the workspace's, and would rebuild dependencies.
planner() { if [ -n "${PLANNER:-}" ]; then "$PLANNER" "$@"; else cargo run --quiet --locked -- "$@"; fi; }
planner run domains/kitchen/heat_croissant.pddl --seed 1 \
  --record "$out/run.mcap" --plot "$out/run.svg" > "$out/summary.txt"
planner run domains/kitchen/cold_to_pan.pddl --seed 2 \
  --perturb displaced-and-moved-twice --record "$out/perturbed.mcap" > /dev/null
# The YAML twin: its recording carries the problem as YAML.
planner run domains/kitchen/heat_croissant.yaml --seed 3 --record "$out/yaml.mcap" > /dev/null
"$venv/bin/python" ci/validate_run.py "$out/run.mcap" "$out/perturbed.mcap" "$out/yaml.mcap"
"$venv/bin/python" ci/validate_schemas.py
