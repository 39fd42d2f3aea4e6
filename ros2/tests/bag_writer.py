"""An independent rosbag2 writer: the Python `rosbags` package (its own CDR serialiser and
rosbag2 MCAP storage, no ROS install) writes a demonstration as `ros2 bag record -s mcap` would
record it on robot.yaml's default topics: the end-effector's PoseStamped on /end_effector/pose,
the gripper's JointState (joint `gripper_joint`, 0 closed to 0.04 open) on /joint_states, each
object's PoseStamped on /<object>/pose, each high-level state as std_msgs/String on
/demo/<state>, and, as a bag has them, command topics the reader must ignore.

Usage: bag_writer.py SAMPLES.json BAG_DIR   (samples as the Rust test writes them: a list of
{t, end_effector: [x,y,z], openness, objects: {name: [x,y,z]}, states: {name: value}})
"""

import json
import sys

from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore

TS = get_typestore(Stores.ROS2_HUMBLE)
T = TS.types
OPEN = 0.04


def header(t):
    sec = int(t)
    nanosec = int(round((t - sec) * 1e9))
    if nanosec >= 1_000_000_000:
        sec, nanosec = sec + 1, nanosec - 1_000_000_000
    return T["std_msgs/msg/Header"](
        stamp=T["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanosec), frame_id="base_link")


def pose(t, p):
    return T["geometry_msgs/msg/PoseStamped"](header=header(t), pose=T["geometry_msgs/msg/Pose"](
        position=T["geometry_msgs/msg/Point"](x=p[0], y=p[1], z=p[2]),
        orientation=T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0)))


def main():
    import numpy as np

    with open(sys.argv[1]) as f:
        samples = json.load(f)
    with Writer(sys.argv[2], version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        conns = {}

        def write(topic, msgtype, t, msg):
            if topic not in conns:
                conns[topic] = writer.add_connection(topic, msgtype, typestore=TS)
            stamp_ns = int(round(t * 1e9)) + 1_000_000_000
            writer.write(conns[topic], stamp_ns, TS.serialize_cdr(msg, msgtype))

        for s in samples:
            # A time origin of 1 s, as a robot's clock is never at zero.
            t = s["t"] + 1.0
            for name, p in s["objects"].items():
                write(f"/{name}/pose", "geometry_msgs/msg/PoseStamped", t, pose(t, p))
            for name, value in s["states"].items():
                write(f"/demo/{name}", "std_msgs/msg/String", t, T["std_msgs/msg/String"](data=value))
            joint = T["sensor_msgs/msg/JointState"](
                header=header(t), name=["gripper_joint"],
                position=np.array([s["openness"] / 100 * OPEN]),
                velocity=np.array([], dtype=np.float64), effort=np.array([], dtype=np.float64))
            write("/joint_states", "sensor_msgs/msg/JointState", t, joint)
            write("/gripper/command", "std_msgs/msg/Float64", t, T["std_msgs/msg/Float64"](data=0.0))
            write("/end_effector/pose", "geometry_msgs/msg/PoseStamped", t, pose(t, s["end_effector"]))


main()
