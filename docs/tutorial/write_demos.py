#!/usr/bin/env python3
"""Writes demonstrations in planner's CSV format (skills/README.md, "CSV import").

It stands in for your recorder: each demonstration here is a reach-and-grasp of a cup, made up
of a smooth (minimum-jerk) path from a start pose to the cup, the gripper closing there, a high-level
state `grasped` that turns true once it has closed, and a 10 cm lift with the cup in hand (the
skill learns what to do once grasped from it; without it, a learned grasp stalls after closing). Replace
`demonstration()` with rows from your own recordings (motion capture, a robot's joint-state log
turned into end-effector positions, kinesthetic teaching): one row per sample, the end-effector
and every object in the robot's base frame, metres, the gripper's openness 0..100.

Usage: write_demos.py OUT_DIR [--seed S]
"""

import argparse
import pathlib
import random

CUP_HEIGHT = 0.08  # the grasp closes at half its height, where a simulated grasp holds
RATE = 50  # samples per second, as planner's simulator records


def min_jerk(s):
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def demonstration(start, cup, seconds):
    """Rows (t, end-effector, openness, cup, grasped) of one reach-and-grasp."""
    goal = (cup[0], cup[1], cup[2] + CUP_HEIGHT / 2)
    rows = []
    steps = int(seconds * RATE)
    for i in range(steps + 1):
        s = min_jerk(i / steps)
        ee = tuple(a + (b - a) * s for a, b in zip(start, goal))
        rows.append((i / RATE, ee, 100.0, cup, False))
    # Close the gripper in 0.3 s: the cup is held.
    t = rows[-1][0]
    for i in range(1, 16):
        openness = max(0.0, 100.0 * (1 - i / 15))
        rows.append((t + i / RATE, goal, openness, cup, openness == 0.0))
    # Lift it by 10 cm in 0.6 s; it moves with the hand.
    t = rows[-1][0]
    for i in range(1, 31):
        up = 0.10 * min_jerk(i / 30)
        ee = (goal[0], goal[1], goal[2] + up)
        rows.append((t + i / RATE, ee, 0.0, (cup[0], cup[1], cup[2] + up), True))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    args.out.mkdir(parents=True, exist_ok=True)
    # Three places of the cup, two "persons" each: one reaches from the left, one from the right.
    places = [(0.60, 0.10, 0.0), (0.70, -0.15, 0.0), (0.55, -0.05, 0.0)]
    index = 0
    for cup in places:
        for side in (1.0, -1.0):
            start = (0.40 + rng.uniform(-0.03, 0.03), cup[1] + side * 0.20, 0.35 + rng.uniform(-0.03, 0.03))
            rows = demonstration(start, cup, seconds=rng.uniform(1.6, 2.2))
            path = args.out / f"grasp-cup-{index}.csv"
            with path.open("w", encoding="utf-8") as f:
                f.write("# effect: grasped\n")
                f.write("t,ee_x,ee_y,ee_z,openness,cup_x,cup_y,cup_z,state:grasped\n")
                for t, ee, openness, c, grasped in rows:
                    values = [t, *ee, openness, *c]
                    f.write(",".join(f"{v:.4f}" for v in values) + f",{str(grasped).lower()}\n")
            print(path)
            index += 1


if __name__ == "__main__":
    main()
