"""A sweep of the kitchen on Ray: an experiment's runs as one Ray task per shard, gathered back
in run order (docs/python.md, "Sweeps on Ray").

    python python/examples/ray_sweep.py [--runs N] [--seed S] [--address ADDR] [--csv FILE]

Without --address a local cluster is started on this machine (127.0.0.1); with one, the tasks
run on that cluster (every node needs is2l installed and the repository at the same path).
Prints the success rate and writes one row per run (pandas) to --csv.
"""

import argparse
import os
import pathlib

import ray

import is2l.sweep

KITCHEN = pathlib.Path(__file__).resolve().parents[2] / "domains" / "kitchen" / "heat_croissant.pddl"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--address", help="a running cluster's address (default: start one here)")
    parser.add_argument("--csv", type=pathlib.Path)
    args = parser.parse_args()
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    if args.address:
        ray.init(address=args.address)
    else:
        ray.init(address="local", _node_ip_address="127.0.0.1", include_dashboard=False)
    records = is2l.sweep.on_ray(KITCHEN, runs=args.runs, seed=args.seed)
    ray.shutdown()
    reached = sum(r["goal_reached"] for r in records)
    print(f"{reached}/{len(records)} runs reached the goal; mean replans "
          f"{sum(r['replans'] for r in records) / len(records):.2f}")
    if args.csv:
        import pandas

        frame = pandas.DataFrame(records).drop(columns=["report"])
        frame.to_csv(args.csv, index=False)
        print(f"wrote {args.csv}")
    return 0 if reached == len(records) else 1


if __name__ == "__main__":
    raise SystemExit(main())
