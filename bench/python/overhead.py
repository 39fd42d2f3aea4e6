"""The cost of calling from Python, beside the same calls in Rust, in one run (see overhead.sh).

1. `is2l.plan` on blocksworld p01 (a small task: planning itself takes well under a millisecond)
   against `planner::solve` of the same call, timed inside it (`plan.stats["total_time_s"]`).
2. `Skill.next_movement` (the numpy wrapper, and the compiled method alone) on the skill and
   the observations of the Rust bench `skills --bench inference`, which this script runs first.
3. An experiment of the kitchen on a local Ray cluster (`is2l.sweep.on_ray`, one task per CPU)
   against `planner experiment` with the same runs and seeds, wall time; the cluster's start
   is reported apart.
"""

import json
import os
import pathlib
import re
import statistics
import subprocess
import sys
import time

import is2l
import is2l.sweep

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = pathlib.Path(sys.argv[1])
PLANNER = os.environ.get("PLANNER", str(ROOT / "target" / "release" / "planner"))
KITCHEN = ROOT / "domains" / "kitchen" / "heat_croissant.pddl"


def median_us(samples):
    return statistics.median(samples) * 1e6


def plan_overhead(repeats=300):
    problem = is2l.Problem.load(ROOT / "domains" / "blocksworld" / "p01.pddl")
    wall, inner = [], []
    for _ in range(repeats):
        start = time.perf_counter()
        plan = is2l.plan(problem)
        wall.append(time.perf_counter() - start)
        inner.append(plan.stats["total_time_s"])
    return median_us(wall), median_us(inner)


def rust_inference():
    """Runs the Rust bench (exporting its skill and observations); its medians in µs."""
    env = dict(os.environ, IS2L_BENCH_SKILL=str(OUT / "skill.json"), IS2L_BENCH_QUERIES=str(OUT / "queries.json"))
    done = subprocess.run(
        ["cargo", "bench", "--quiet", "-p", "skills", "--bench", "inference"],
        cwd=ROOT, env=env, capture_output=True, text=True, check=True,
    )
    (OUT / "rust.txt").write_text(done.stdout)
    medians = {}
    for line in done.stdout.splitlines():
        # divan: "├─ coarse   0.25 µs │ 3.1 µs │ 0.29 µs │ ..." (fastest, slowest, median, mean)
        m = re.match(r"\W*(coarse|fine|fallback)\s+(.*)", line)
        if m:
            cells = [c.strip() for c in m.group(2).split("│")]
            medians[m.group(1)] = to_us(cells[2])
    return medians


def to_us(cell):
    value, unit = cell.split()
    return float(value) * {"ns": 1e-3, "µs": 1.0, "ms": 1e3, "s": 1e6}[unit]


def python_inference(loops=20):
    skill = is2l.Skill.load(OUT / "skill.json")
    queries = json.loads((OUT / "queries.json").read_text())
    out = {}
    for bucket in ("coarse", "fine", "fallback"):
        qs = [q for q in queries if q["bucket"] == bucket]
        wrapped, compiled = [], []
        for _ in range(loops):
            for q in qs:
                start = time.perf_counter()
                skill.next_movement(q["end_effector"], q["reference"], states=q["states"], openness=q["openness"], effect="reached")
                wrapped.append(time.perf_counter() - start)
                start = time.perf_counter()
                skill._skill.next_movement(q["end_effector"], q["reference"], states=q["states"], openness=q["openness"], effect="reached")
                compiled.append(time.perf_counter() - start)
        out[bucket] = (median_us(wrapped), median_us(compiled))
    return out


def sweep(runs=40):
    # Both sides load the cached skills.
    subprocess.run([PLANNER, "learn", "--domain", str(KITCHEN.parent)], check=True, capture_output=True)
    start = time.perf_counter()
    done = subprocess.run([PLANNER, "experiment", str(KITCHEN), "--runs", str(runs), "--json"], capture_output=True, text=True)
    cli_wall = time.perf_counter() - start
    cli = json.loads(done.stdout)[0]["reports"]
    import ray

    start = time.perf_counter()
    ray.init(address="local", _node_ip_address="127.0.0.1", include_dashboard=False, log_to_driver=False)
    ray_start = time.perf_counter() - start
    start = time.perf_counter()
    records = is2l.sweep.on_ray(KITCHEN, runs=runs)
    ray_wall = time.perf_counter() - start
    ray.shutdown()
    same = [r["report"] for r in records] == cli
    return cli_wall, ray_start, ray_wall, same, os.cpu_count()


def main():
    load = os.getloadavg()[0]
    rust = rust_inference()
    py = python_inference()
    plan_wall, plan_inner = plan_overhead()
    cli_wall, ray_start, ray_wall, same, cpus = sweep()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    print(f"commit {commit}, {time.strftime('%Y-%m-%d')}, {cpus} CPUs, load {load:.1f} at the start, {os.getloadavg()[0]:.1f} at the end\n")
    print("| call | from Python | in Rust | overhead |")
    print("|---|---|---|---|")
    print(f"| `plan`, blocksworld p01 (median of 300) | {plan_wall:.0f} µs | {plan_inner:.0f} µs (`planner::solve`, timed inside) | {plan_wall - plan_inner:.0f} µs |")
    for bucket in ("coarse", "fine", "fallback"):
        wrapped, compiled = py[bucket]
        print(f"| `next_movement`, {bucket} (numpy wrapper; compiled method) | {wrapped:.2f} µs; {compiled:.2f} µs | {rust[bucket]:.2f} µs (divan median) | {wrapped - rust[bucket]:.2f} µs; {compiled - rust[bucket]:.2f} µs |")
    print()
    print("| sweep, kitchen, 40 runs | wall |")
    print("|---|---|")
    print(f"| `planner experiment --runs 40` | {cli_wall:.1f} s |")
    print(f"| `is2l.sweep.on_ray(runs=40)`, local cluster, {cpus} shards | {ray_wall:.1f} s (+ {ray_start:.1f} s to start the cluster) |")
    print(f"\nthe Ray sweep's reports equal the CLI's, run for run: {same}")


if __name__ == "__main__":
    main()
