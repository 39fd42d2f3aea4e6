"""The kitchen through the Python robot protocol: `is2l.run(robot=MujocoKitchen(...))` over
seeds, the world written in Python on MuJoCo's own package (python/examples/mujoco_kitchen.py).

    python bench/python/kitchen_seeds.py [N] [FIRST]      # seeds FIRST .. FIRST + N - 1

Prints one line per run and the count that reached the goal, the replans and the wall time.
"""

import pathlib
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python" / "examples"))

import is2l  # noqa: E402
from mujoco_kitchen import MujocoKitchen  # noqa: E402

KITCHEN = ROOT / "domains" / "kitchen" / "heat_croissant.pddl"


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    first = int(sys.argv[2]) if len(sys.argv) > 2 else 0
    problem = is2l.Problem.load(KITCHEN)
    xml = is2l.mujoco_model(KITCHEN)
    reached = replans = 0
    start = time.perf_counter()
    for seed in range(first, first + n):
        world = MujocoKitchen(xml, KITCHEN.parent / "scene.yaml", seed=seed)
        report = is2l.run(problem, seed=seed, robot=world)
        reached += report["goal_reached"]
        replans += len(report["replans"])
        print(seed, report["goal_reached"], len(report["replans"]), report["end_reason"], flush=True)
    print(f"reached {reached} of {n}, {replans} replans, {time.perf_counter() - start:.1f} s wall")
    return 0 if reached == n else 1


if __name__ == "__main__":
    raise SystemExit(main())
