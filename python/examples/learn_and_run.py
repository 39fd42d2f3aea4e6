"""Learn a skill, look at what it learned, run the kitchen: the tour of docs/python.md.

    python python/examples/learn_and_run.py [--out DIR] [--seed N]

1. Learns the kitchen's grasp from its demonstrations (the MCAP files `planner demo` wrote).
2. Draws the learned movement field on the vertical plane through the croissant (arrows: which
   network answered, and where pooled neighbours answered instead of the demonstrations' own
   counts), the demonstrations over it, and rollouts from random starts: DIR/grasp-field.png.
3. Runs the kitchen (plan, execute with the learned skills, replan on a stall) with a callback
   that prints each action as it ends and draws the hand's path: DIR/kitchen-run.png.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import is2l  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
KITCHEN = ROOT / "domains" / "kitchen"


def plot_field(skill, effect, reference, out, seed):
    """The learned field on the x-z plane through `reference`, the demos and three rollouts."""
    xs = np.linspace(reference[0] - 0.25, reference[0] + 0.25, 21)
    zs = np.linspace(reference[2], reference[2] + 0.4, 17)
    fig, ax = plt.subplots(figsize=(7, 5.5))
    styles = {("coarse", False): "tab:blue", ("fine", False): "tab:green"}
    for x in xs:
        for z in zs:
            m = skill.next_movement([x, reference[1], z], reference, states={"gripper": "open"}, effect=effect)
            if m is None:
                continue
            colour = "tab:orange" if m.fallback else styles.get((m.network, False), "tab:gray")
            d = m.displacement / max(np.linalg.norm(m.displacement), 1e-9) * 0.018
            ax.arrow(x, z, d[0], d[2], color=colour, width=0.0012, head_width=0.006, length_includes_head=True)
    for relation in skill.demo_relations():
        path = relation + reference
        ax.plot(path[:, 0], path[:, 2], color="black", lw=1.2)
    rng = np.random.default_rng(seed)
    for _ in range(3):
        start = reference + [rng.uniform(-0.2, 0.2), 0.0, rng.uniform(0.15, 0.35)]
        r = skill.rollout(start, reference, effect=effect, states={"gripper": "open"})
        ax.plot(r.path[:, 0], r.path[:, 2], color="tab:red", lw=1.5, ls="--")
    ax.plot(reference[0], reference[2], "k*", ms=12)
    ax.set(xlabel="x (m)", ylabel="z (m)", title=f"grasp ({effect}): learned field, demos (black), rollouts (red)")
    ax.set_aspect("equal")
    handles = [plt.Line2D([], [], color=c, lw=3) for c in ("tab:blue", "tab:green", "tab:orange")]
    ax.legend(handles, ["coarse network", "fine network", "pooled neighbours"], loc="upper right")
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."))
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    demos = sorted((KITCHEN / "demos" / "grasp").glob("grasp-*.mcap"))
    skill = is2l.Skill.learn(demos, reference="croissant", states=["gripper"])
    print(f"learned {skill}")
    # The croissant on the dish; the field is learned over the relation (hand minus croissant),
    # so any place draws the same picture.
    reference = np.array([0.65, 0.30, 0.016])
    effect = skill.effects[0]
    plot_field(skill, effect, reference, args.out / "grasp-field.png", args.seed)
    print(f"drew {args.out / 'grasp-field.png'}")

    path = []

    def on_event(event):
        if event["kind"] == "step":
            path.append(event["end_effector"])
        elif event["kind"] == "action_ended":
            print(f"{event['time']:6.2f} s  {event['action']}: {event['outcome']}")
        elif event["kind"] == "replanned":
            print(f"{event['time']:6.2f} s  replanned: {event['cause']}")

    problem = is2l.Problem.load(KITCHEN / "heat_croissant.pddl")
    report = is2l.run(problem, seed=args.seed, on_event=on_event, step_events=True)
    print(f"goal reached: {report['goal_reached']} ({report['end_reason']})")
    path = np.array(path)
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.plot(path[:, 1], path[:, 0], lw=1)
    for name, p in report["final_positions"].items():
        ax.plot(p[1], p[0], "o")
        ax.annotate(name, (p[1], p[0]))
    ax.set(xlabel="y (m)", ylabel="x (m)", title="the hand's path, seen from above")
    ax.invert_xaxis()
    fig.savefig(args.out / "kitchen-run.png", dpi=110, bbox_inches="tight")
    print(f"drew {args.out / 'kitchen-run.png'}")
    return 0 if report["goal_reached"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
