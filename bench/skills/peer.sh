#!/usr/bin/env bash
# Inference speed of a learned skill against pyAgrum (LazyPropagation) and pgmpy
# (VariableElimination) on the same CPDs, in the same run.
#
#   bench/skills/peer.sh            # from the repository root
#
# 1. creates a virtual environment in bench/.venv/skills (once; git-ignored) with pyAgrum, pgmpy and numpy;
# 2. runs the Rust bench `cargo bench -p skills --bench inference`, which also exports the
#    benchmarked skill file and the parent configurations of its queries;
# 3. answers the same queries with every parent observed in each peer and prints the medians and
#    the ratios to Rust's.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
venv="${IS2L_PEER_VENV:-$root/bench/.venv/skills}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet --upgrade pip
    "$venv/bin/pip" install --quiet numpy "pyagrum==3.3.1"
    # pgmpy's own dependency list pulls in torch, which VariableElimination does not need.
    "$venv/bin/pip" install --quiet --no-deps "pgmpy==1.1.2"
    "$venv/bin/pip" install --quiet networkx scipy pandas pyparsing tqdm joblib opt_einsum statsmodels scikit-learn "scikit-base>=0.12.4"
fi

cd "$root"
IS2L_BENCH_SKILL="$out/skill.json" IS2L_BENCH_QUERIES="$out/queries.json" \
    cargo bench -p skills --bench inference 2>/dev/null | tee "$out/rust.txt"
"$venv/bin/python" "$here/peer.py" --skill "$out/skill.json" --queries "$out/queries.json" \
    --rust "$out/rust.txt" "$@"
