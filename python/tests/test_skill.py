"""Skills from Python: learning from numpy arrays equals learning from the same demonstrations'
files (read here with the independent `mcap` reader), movements and rollouts, errors."""

import json
import pathlib

import numpy as np
import pytest

import is2l
from conftest import ROOT

GRASP = sorted((ROOT / "domains" / "kitchen" / "demos" / "grasp").glob("grasp-[0-3].mcap"))


def read_mcap_demo(path: pathlib.Path) -> dict:
    """A demonstration MCAP as arrays, decoded with the `mcap` package (not is2l's reader)."""
    from mcap.reader import make_reader

    topics: dict[str, list] = {}
    with open(path, "rb") as f:
        reader = make_reader(f)
        meta = next(m for m in reader.iter_metadata() if m.name == "is2l.demonstration")
        for _schema, channel, message in reader.iter_messages(log_time_order=True):
            topics.setdefault(channel.topic, []).append((message.log_time, json.loads(message.data)))
    times = [t for t, _ in topics["/end_effector"]]
    xyz = lambda msgs: np.array([[m["pose"]["position"][k] for k in "xyz"] for _, m in msgs])  # noqa: E731
    states = [m["states"] for _, m in topics["/states"]]
    names = json.loads(meta.metadata["states"]) if "states" in meta.metadata else sorted(states[0])
    return {
        "effect": meta.metadata["effect"],
        "t": np.array(times) / 1e9,
        "end_effector": xyz(topics["/end_effector"]),
        "openness": np.array([m["openness"] for _, m in topics["/gripper"]]),
        "objects": {t[len("/objects/"):]: xyz(m) for t, m in topics.items() if t.startswith("/objects/")},
        "states": {n: [s[n] for s in states] for n in names},
    }


def test_learning_from_arrays_equals_learning_from_files(tmp_path):
    states = ["gripper"]
    from_files = is2l.Skill.learn(GRASP, reference="croissant", states=states)
    arrays = [read_mcap_demo(p) for p in GRASP]
    from_arrays = is2l.Skill.learn(arrays, reference="croissant", states=states)
    from_files.save(tmp_path / "files.skill.json")
    from_arrays.save(tmp_path / "arrays.skill.json")
    def without_origins(path):
        skill = json.loads(path.read_text())
        for demo in skill["demos"]:
            demo.pop("origin")
        return skill

    # The same networks, counts and demonstrations, told apart only by where each came from.
    assert without_origins(tmp_path / "files.skill.json") == without_origins(tmp_path / "arrays.skill.json")
    # And the same answers, from a start the demonstrations saw.
    start, croissant = arrays[0]["end_effector"][0], arrays[0]["objects"]["croissant"][0]
    effect = arrays[0]["effect"]
    a = from_files.next_movement(start, croissant, states={"gripper": "open"}, effect=effect)
    b = from_arrays.next_movement(start, croissant, states={"gripper": "open"}, effect=effect)
    assert a is not None and np.allclose(a.displacement, b.displacement)
    loaded = is2l.Skill.load(tmp_path / "files.skill.json")
    assert loaded.effects == from_files.effects and loaded.reference == "croissant"


def test_a_rollout_reaches_the_demonstrated_end():
    demo = read_mcap_demo(GRASP[0])
    skill = is2l.Skill.learn([read_mcap_demo(p) for p in GRASP], reference="croissant", states=["gripper"])
    start, croissant = demo["end_effector"][0], demo["objects"]["croissant"][0]
    rollout = skill.rollout(start, croissant, states={"gripper": "open"}, effect=demo["effect"])
    assert rollout.path.shape[1] == 3 and len(rollout.path) > 2
    assert rollout.succeeded, rollout.end
    assert rollout.final_error <= 0.01
    assert len(skill.demo_relations()) == len(GRASP)


def test_bad_demonstrations_name_the_record():
    demo = read_mcap_demo(GRASP[0])
    demo["openness"] = demo["openness"][:-1]
    with pytest.raises(is2l.InputError) as caught:
        is2l.Skill.learn([demo], reference="croissant")
    assert caught.value.code == 31 and "demos[0]" in str(caught.value) and "openness" in str(caught.value)
    with pytest.raises(is2l.InputError) as caught:
        is2l.Skill.learn([ROOT / "domains" / "kitchen" / "domain.pddl"])
    assert caught.value.code == 31
    with pytest.raises(is2l.ConfigError) as caught:
        is2l.Skill.learn(GRASP, reference="croissant", waypoints="many")
    assert caught.value.code == 36
    with pytest.raises(is2l.ConfigError):
        is2l.Skill.learn(GRASP, reference="croissant", colour="red")
