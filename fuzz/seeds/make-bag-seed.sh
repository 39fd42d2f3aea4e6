#!/usr/bin/env bash
# Makes fuzz/seeds/demo/press-0.rosbag2.mcap, the demo target's rosbag2 seed: the shipped
# demonstration domains/kitchen/demos/press/press-0.mcap (its first 20 samples) as a rosbag2 MCAP
# written by the independent `rosbags` writer of the tests (ros2/tests/bag_writer.py). Needs the
# venvs the tests make: target/mcap-lz4-venv (Python mcap) and target/bag-writer-venv (rosbags).
set -euo pipefail
cd "$(dirname "$0")/../.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
target/mcap-lz4-venv/bin/python - "$work/samples.json" <<'PY'
import json, sys
from mcap.reader import make_reader
samples, at = [], {}
with open("domains/kitchen/demos/press/press-0.mcap", "rb") as f:
    for _, channel, message in make_reader(f).iter_messages():
        data, topic = json.loads(message.data), channel.topic
        t = data["timestamp"]["sec"] + data["timestamp"]["nsec"] * 1e-9
        sample = at.setdefault(t, {"t": t, "objects": {}, "states": {}})
        position = lambda d: [d["pose"]["position"][k] for k in "xyz"]
        if topic == "/end_effector":
            sample["end_effector"] = position(data)
        elif topic == "/gripper":
            sample["openness"] = data["openness"]
        elif topic.startswith("/objects/"):
            sample["objects"][topic.split("/")[-1]] = position(data)
        elif topic == "/states":
            sample["states"] = data["states"]
samples = [at[t] for t in sorted(at)][:20]
json.dump(samples, open(sys.argv[1], "w"))
PY
target/bag-writer-venv/bin/python ros2/tests/bag_writer.py "$work/samples.json" "$work/bag"
cp "$(find "$work/bag" -name '*.mcap')" fuzz/seeds/demo/press-0.rosbag2.mcap
