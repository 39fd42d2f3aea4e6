"""The robot protocol: the kitchen in MuJoCo, written in Python against MuJoCo's own Python
package (python/examples/mujoco_kitchen.py), reaches its goal through `is2l.run(robot=...)`
with the shipped skills: the executor drives a world it never saw, in-process, with no ROS."""

import sys

import pytest

import is2l
from conftest import KITCHEN, ROOT

sys.path.insert(0, str(ROOT / "python" / "examples"))
from mujoco_kitchen import MujocoKitchen  # noqa: E402


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_kitchen_reaches_its_goal_in_a_python_mujoco_world(seed):
    problem = is2l.Problem.load(KITCHEN)
    world = MujocoKitchen(is2l.mujoco_model(KITCHEN), KITCHEN.parent / "scene.yaml", seed=seed)
    ended = []
    report = is2l.run(problem, seed=seed, robot=world, on_event=lambda e: e["kind"] == "action_ended" and ended.append(e))
    assert report["goal_reached"], report["end_reason"]
    assert [e["action"] for e in ended if e["outcome"] == "done"][-1] == "(press-off button stove4)"
    # What the run saw is the Python world's own state, not the simulator's.
    assert world.temperature("croissant") == "hot"
    assert not world.is_lit("stove4")


def test_the_model_is_the_cli_s(planner_cli):
    xml = is2l.mujoco_model(KITCHEN)
    out, code, _ = planner_cli("sim", "model", KITCHEN)
    assert code == 0
    assert out == xml
