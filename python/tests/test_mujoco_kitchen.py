"""The MuJoCo kitchen of python/examples/mujoco_kitchen.py, driven by a scripted controller
through the robot protocol's methods (no learned skills, no bindings): the model of
`planner sim model` loads and rests (every shipped scene's), a closed grasp holds and lifts the croissant, the button
lights its stove, food in the pan on a lit stove heats on the scene's clocks, a hand pressed
among the food does not hold the dish, and the whole heat-croissant task ends hot.

The model comes from `planner sim model` (the binary: $PLANNER, default target/debug/planner).
Without that binary the tests skip, and fail under CI=true.
"""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python" / "examples"))

from mujoco_kitchen import MujocoKitchen, drive_to, heat_croissant

KITCHEN = ROOT / "domains" / "kitchen" / "scene.yaml"


def planner() -> str:
    path = os.environ.get("PLANNER", str(ROOT / "target" / "debug" / "planner"))
    if not os.access(path, os.X_OK):
        message = f"no planner binary at {path} (build it, or set PLANNER)"
        if os.environ.get("CI") == "true":
            pytest.fail(message)
        pytest.skip(message)
    return path


def model_of(scene: Path) -> str:
    return subprocess.run(
        [planner(), "sim", "model", str(scene)], check=True, capture_output=True, text=True
    ).stdout


@pytest.fixture(scope="module")
def kitchen_xml() -> str:
    return model_of(KITCHEN)


def kitchen(xml: str, seed: int = 1) -> MujocoKitchen:
    return MujocoKitchen(xml, KITCHEN, seed)


def fix_on(scene: dict) -> dict:
    """`scene` with its objects' `on:` keys back: PyYAML reads YAML 1.1, where `on` is true."""
    for o in scene["objects"]:
        if True in o:
            o["on"] = o.pop(True)
    return scene


def variant(tmp_path: Path, change) -> Path:
    """The kitchen's scene changed by `change` (a function of its mapping), as a file."""
    scene = fix_on(yaml.safe_load(KITCHEN.read_text(encoding="utf-8")))
    change(scene)
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(scene), encoding="utf-8")
    return path


def entry(scene: dict, name: str) -> dict:
    return next(o for o in scene["objects"] if o["name"] == name)


def test_the_model_loads_and_every_object_rests_where_the_scene_puts_it(kitchen_xml):
    world = kitchen(kitchen_xml)
    assert world.period == 0.02
    scene = yaml.safe_load(KITCHEN.read_text(encoding="utf-8"))
    names = [o["name"] for o in scene["objects"]]
    seen = world.observe()
    assert set(seen) == {"end_effector", "openness", "held", "objects"}
    assert list(seen["objects"]) == names
    assert seen["held"] is None and seen["openness"] == pytest.approx(100.0)
    assert np.allclose(seen["end_effector"], scene["robot"]["start"], atol=0.005)
    # The attributes the Rust worlds report, by kind.
    assert seen["objects"]["stove4"]["attributes"] == {"lit": False}
    assert seen["objects"]["croissant"]["attributes"] == {"temperature": "cold"}
    assert seen["objects"]["button"]["attributes"] == {"pressed": False}
    assert seen["objects"]["pan"]["attributes"] == {}
    # Bases where the scene says: stoves on the table, the dish on stove 1, the croissant on
    # the dish's floor (0.01 + 0.004).
    start = {n: world.position(n) for n in names}
    assert np.allclose(start["stove1"], [0.65, 0.30, 0.0])
    assert np.allclose(start["dish"], [0.65, 0.30, 0.01], atol=1e-3)
    assert np.allclose(start["croissant"], [0.65, 0.30, 0.014], atol=1e-3)
    assert np.allclose(start["button"], [0.45, -0.30, 0.0], atol=1e-3)
    # A second with the hand still: nothing falls, slides or sinks.
    drive_to(world, scene["robot"]["start"], 100.0, 50)
    for n in names:
        moved = np.linalg.norm(world.position(n) - start[n])
        assert moved < 0.004, f"{n} moved {moved} m"
    assert world.time() == pytest.approx(1.0)


@pytest.mark.parametrize(
    "shipped", sorted(str(p.relative_to(ROOT)) for p in ROOT.glob("domains/*/*scene.yaml"))
)
def test_every_shipped_scene_loads_and_rests_in_the_python_world(tmp_path, shipped):
    scene = yaml.safe_load((ROOT / shipped).read_text(encoding="utf-8"))
    # The hand 30 cm up: maze 2 starts it 2 cm from the cake, where the open fingers straddle
    # the cake's edge.
    robot = scene.setdefault("robot", {})
    robot["start"] = [*robot.get("start", [0.45, -0.10, 0.30])[:2], 0.3]
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(fix_on(scene)), encoding="utf-8")
    world = MujocoKitchen(model_of(path), path, seed=1)
    names = [o["name"] for o in scene["objects"]]
    assert list(world.observe()["objects"]) == names
    start = {n: world.position(n) for n in names}
    drive_to(world, robot["start"], 100.0, 50)
    for n in names:
        moved = np.linalg.norm(world.position(n) - start[n])
        assert moved < 0.004, f"{shipped}: {n} moved {moved} m"


def test_sensing_noise_is_the_scenes_and_seeded(kitchen_xml):
    a, b, c = kitchen(kitchen_xml, 7), kitchen(kitchen_xml, 7), kitchen(kitchen_xml, 8)
    first = [a.observe() for _ in range(200)]
    assert first == [b.observe() for _ in range(200)], "the same seed, the same observations"
    assert first[0] != c.observe()
    errors = np.array([o["objects"]["pan"]["position"] for o in first]) - a.position("pan")
    assert 0.0007 < errors.std() < 0.0013, "sensing.position_noise is 1 mm"


def test_a_closed_grasp_holds_the_croissant_and_it_lifts_with_the_hand(kitchen_xml):
    world = kitchen(kitchen_xml)
    centre = world.position("croissant") + [0.0, 0.0, 0.02]
    drive_to(world, centre + [0.0, 0.0, 0.1], 100.0, 150)
    drive_to(world, centre, 100.0, 100)
    assert world.observe()["held"] is None, "open fingers around it hold nothing"
    drive_to(world, centre, 0.0, 30)
    seen = world.observe()
    assert seen["held"] == "croissant"
    # Stopped at its 5 cm width: openness about 45.
    assert 40.0 < seen["openness"] < 50.0
    start = world.position("croissant")
    drive_to(world, centre + [0.0, -0.2, 0.15], 0.0, 150)
    lifted = world.position("croissant") - start
    assert lifted[2] > 0.12 and lifted[1] < -0.15, f"the croissant moved by {lifted}"
    assert world.observe()["held"] == "croissant"
    # Opened, it falls.
    drive_to(world, centre + [0.0, -0.2, 0.15], 100.0, 50)
    assert world.observe()["held"] is None
    assert world.position("croissant")[2] < start[2] + 0.01


def test_pressing_the_button_lights_its_stove_once_per_press(kitchen_xml):
    world = kitchen(kitchen_xml)
    top = world.position("button") + [0.0, 0.0, 0.04]
    lit = lambda: world.observe()["objects"]["stove4"]["attributes"]["lit"]
    drive_to(world, top + [0.0, 0.0, 0.08], 0.0, 150)
    assert not lit()
    drive_to(world, top - [0.0, 0.0, 0.01], 0.0, 60)
    assert lit(), f"cap at {world.position('button')}"
    assert world.observe()["objects"]["button"]["attributes"]["pressed"]
    drive_to(world, top - [0.0, 0.0, 0.01], 0.0, 30)
    assert lit(), "held down, it toggles once"
    drive_to(world, top + [0.0, 0.0, 0.08], 0.0, 60)
    assert not world.observe()["objects"]["button"]["attributes"]["pressed"]
    drive_to(world, top - [0.0, 0.0, 0.01], 0.0, 60)
    assert not lit(), "a second press switches it off"
    assert not world.is_lit("stove1")


def heat_times(world: MujocoKitchen, seconds: float) -> dict:
    """When the croissant was first observed at each temperature, over `seconds`."""
    first = {}
    while world.time() < seconds:
        world.advance()
        level = world.observe()["objects"]["croissant"]["attributes"]["temperature"]
        first.setdefault(level, world.time())
    return first


def test_food_in_the_pan_on_a_lit_stove_turns_warm_then_hot_on_the_scenes_clocks(tmp_path):
    def in_the_pan(scene, lit):
        entry(scene, "croissant")["on"] = "pan"
        entry(scene, "stove4")["lit"] = lit
        scene["heat"] = {"warm_after": 1.0, "hot_after": 2.0, "cool_after": 120.0}

    path = variant(tmp_path, lambda s: in_the_pan(s, True))
    world = MujocoKitchen(model_of(path), path, seed=1)
    first = heat_times(world, 3.5)
    assert first["warm"] == pytest.approx(1.0) and first["hot"] == pytest.approx(3.0), first

    path = variant(tmp_path, lambda s: in_the_pan(s, False))
    world = MujocoKitchen(model_of(path), path, seed=1)
    assert heat_times(world, 3.5) == {"cold": pytest.approx(0.02)}, "an unlit stove heats nothing"


def test_closing_on_food_in_the_dish_never_holds_the_dish(kitchen_xml):
    # At the croissant's centre, and with the hand pressed down on the dish's floor, where the
    # pads' lower edges stall the fingers while both touch the dish.
    for height in (0.02, 0.005, -0.005):
        world = kitchen(kitchen_xml)
        grasp = world.position("croissant") + [0.0, 0.0, height]
        drive_to(world, grasp + [0.0, 0.0, 0.1], 100.0, 150)
        drive_to(world, grasp, 100.0, 100)
        held = set()
        for _ in range(40):
            drive_to(world, grasp, 0.0, 1)
            held.add(world.observe()["held"])
        for _ in range(100):
            drive_to(world, grasp + [0.0, 0.0, 0.15], 0.0, 1)
            held.add(world.observe()["held"])
        assert "dish" not in held, f"at {height} m: {held}"
        assert world.observe()["held"] == "croissant", f"lifted from {height} m"


def test_the_pan_taken_by_its_handle_is_held(kitchen_xml):
    world = kitchen(kitchen_xml)
    handle = world.position("pan") + [-(0.095 + 0.03), 0.0, 0.05]
    drive_to(world, handle + [0.0, 0.0, 0.1], 100.0, 150)
    drive_to(world, handle, 100.0, 100)
    drive_to(world, handle, 0.0, 30)
    assert world.observe()["held"] == "pan"


def test_the_scripted_heat_croissant_ends_with_the_croissant_hot_in_the_pan(kitchen_xml):
    world = kitchen(kitchen_xml)
    lines = []
    assert heat_croissant(world, log=lines.append), "\n".join(lines)
    seen = world.observe()
    assert seen["objects"]["stove4"]["attributes"]["lit"]
    assert seen["held"] is None
    food, pan = world.position("croissant"), world.position("pan")
    assert np.linalg.norm(food[:2] - pan[:2]) < 0.087 and abs(food[2] - pan[2] - 0.004) < 0.01


def test_a_model_of_another_scene_is_refused_naming_the_file_and_the_object(tmp_path, kitchen_xml):
    path = variant(tmp_path, lambda s: entry(s, "croissant").update(name="bagel"))
    with pytest.raises(ValueError, match=r"scene\.yaml.*`bagel`"):
        MujocoKitchen(kitchen_xml, path)
    path = variant(tmp_path, lambda s: entry(s, "pan")["shape"]["container"].pop("wall"))
    with pytest.raises(ValueError, match=r"object 6 \(`pan`\): shape `container` needs .*wall"):
        MujocoKitchen(kitchen_xml, path)
    with pytest.raises(ValueError, match="displacement of 3 numbers"):
        kitchen(kitchen_xml).move_end_effector([0.0, 0.0])
