#!/usr/bin/env bash
# Benchmark `planner` against pyperplan (GBFS with h_FF) and Fast Downward (`--alias lama-first`)
# on generated classic instances of growing size, with the same time limit, validating every plan
# with `planner validate`. Installs its peers itself into a local virtual environment.
#
#   bench/planners/run.sh                       # defaults below
#   TIME_LIMIT=60 INSTANCES="logistics:40:8" bench/planners/run.sh
#
# INSTANCES is a list of domain:largest-size:count (see planner/examples/generate.rs).
#
#   OPTIMAL="domains/logistics/p04.pddl domains/transport/p02.pddl" bench/planners/run.sh
#
# compares A* with LM-cut (`planner plan --optimal` and Fast Downward's `astar(lmcut())`) on
# those problems instead: expansions per second of search, side by side. ANYTIME=1 compares
# `planner plan --anytime` with Fast Downward's `lama` alias on the generated INSTANCES (the
# cheapest plan each has at TIME_LIMIT).
#
#   ADL=/path/to/downward-benchmarks ADL_DOMAINS="airport-adl miconic-fulladl" PROBLEMS=5 \
#     bench/planners/run.sh
#
# compares planner with lama-first on the first PROBLEMS problems of IPC ADL domains from a
# checkout of aibasel/downward-benchmarks (not copied into this repository: the collection
# states no licence), with coverage, time, cost and peak memory per domain (results-adl.md).
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
WORK=${BENCH_WORK:-$TARGET/bench-planners}
TIME_LIMIT=${TIME_LIMIT:-60}
SEED=${SEED:-2026}
INSTANCES=${INSTANCES:-"blocksworld:30:5 gripper:30:5 logistics:50:5 transport:25:4 briefcase:16:4 visitall:20:4 elevators:24:4 childsnack:20:4"}
VENV=$WORK/venv

mkdir -p "$WORK"
# Fast Downward's driver script is what bench.py runs (importing up_fast_downward would need
# unified_planning, which the benchmark does not use).
if ! compgen -G "$VENV/lib/python*/site-packages/up_fast_downward/downward/fast-downward.py" >/dev/null \
  || [ ! -x "$VENV/bin/pyperplan" ]; then
  echo "installing pyperplan and up-fast-downward into $VENV" >&2
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet pyperplan==2.1 up-fast-downward==1.0.0
fi

echo "building planner (release)" >&2
(cd "$ROOT" && cargo build --release --quiet -p planner-cli && cargo build --release --quiet -p planner --example generate)
# The run uses copies, so a rebuild while it runs (it can take an hour) does not change what it
# measures half-way.
mkdir -p "$WORK/bin"
cp "$TARGET/release/planner" "$TARGET/release/examples/generate" "$WORK/bin/"
echo "commit $(cd "$ROOT" && git rev-parse --short HEAD), $(date -u '+%F %T UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2

if [ -n "${ADL:-}" ]; then
  ADL_DOMAINS=${ADL_DOMAINS:-"airport-adl assembly miconic-fulladl optical-telegraphs philosophers psr-large psr-middle psr-small schedule openstacks-sat08-adl caldera-sat18-adl cavediving-14-adl citycar-sat14-adl maintenance-sat14-adl nurikabe-sat18-adl settlers-sat18-adl flashfill-sat18-adl"}
  rm -rf "$WORK/adl"
  mkdir -p "$WORK/adl"
  for d in $ADL_DOMAINS; do ln -s "$ADL/$d" "$WORK/adl/$d"; done
  "$VENV/bin/python" "$ROOT/bench/planners/bench.py" \
    --planner "$WORK/bin/planner" --venv "$VENV" --instances "$WORK/adl" \
    --time-limit "$TIME_LIMIT" --results "$WORK/results-adl.json" --adl --problems "${PROBLEMS:-5}"
  echo "finished $(date -u '+%F %T UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  exit 0
fi

if [ -n "${OPTIMAL:-}" ]; then
  # shellcheck disable=SC2086 # a list of paths
  (cd "$ROOT" && "$VENV/bin/python" "$ROOT/bench/planners/bench.py" \
    --planner "$WORK/bin/planner" --venv "$VENV" --instances "$WORK/instances" \
    --time-limit "$TIME_LIMIT" --results "$WORK/results-optimal.json" --optimal $OPTIMAL)
  echo "finished $(date -u '+%F %T UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  exit 0
fi

rm -rf "$WORK/instances"
for spec in $INSTANCES; do
  IFS=: read -r domain size count <<<"$spec"
  "$WORK/bin/generate" "$domain" "$size" --count "$count" --seed "$SEED" -o "$WORK/instances/$domain"
done

"$VENV/bin/python" "$ROOT/bench/planners/bench.py" \
  --planner "$WORK/bin/planner" --venv "$VENV" --instances "$WORK/instances" \
  --time-limit "$TIME_LIMIT" --results "$WORK/results${ANYTIME:+-anytime}.json" ${ANYTIME:+--anytime}
echo "finished $(date -u '+%F %T UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2
