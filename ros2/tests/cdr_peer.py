"""The CDR peer: CycloneDDS (PyPI `cyclonedds`, the DDS under ROS 2's rmw_cyclonedds) encodes
and decodes the same ROS 2 message types, defined here independently of the Rust code with
cyclonedds.idl under their ROS 2 wire names.

Reads cases from the JSON file argv[1]: [{"type": "geometry_msgs/msg/Twist", "value": {...},
"ours": "<hex>"}]. Prints one JSON result per case: CycloneDDS's DDS type name, its bytes for the
value ("theirs", hex), and our bytes decoded by CycloneDDS ("decoded"), as JSON values.
"""

import json
import sys
import types
from dataclasses import dataclass, fields, is_dataclass

import cyclonedds.idl.types as t
from cyclonedds.idl import IdlStruct


def ros(name):
    package, _, type_ = name.split("/")
    return f"{package}::msg::dds_::{type_}_"


def msg(ros_name, **fields):
    """The IdlStruct of ROS 2 type `ros_name` with `fields` in their .msg order."""
    name = ros_name.split("/")[-1]
    body = lambda ns: ns.update({"__annotations__": fields})
    return dataclass(types.new_class(name, (IdlStruct,), {"typename": ros(ros_name)}, body))


f64 = t.float64
Time = msg("builtin_interfaces/msg/Time", sec=t.int32, nanosec=t.uint32)
Header = msg("std_msgs/msg/Header", stamp=Time, frame_id=str)
Point = msg("geometry_msgs/msg/Point", x=f64, y=f64, z=f64)
Vector3 = msg("geometry_msgs/msg/Vector3", x=f64, y=f64, z=f64)
Quaternion = msg("geometry_msgs/msg/Quaternion", x=f64, y=f64, z=f64, w=f64)
Pose = msg("geometry_msgs/msg/Pose", position=Point, orientation=Quaternion)
Transform = msg("geometry_msgs/msg/Transform", translation=Vector3, rotation=Quaternion)
Twist = msg("geometry_msgs/msg/Twist", linear=Vector3, angular=Vector3)
TransformStamped = msg(
    "geometry_msgs/msg/TransformStamped", header=Header, child_frame_id=str, transform=Transform
)
ALL = [
    Time, Header, Point, Vector3, Quaternion, Pose, Transform, Twist, TransformStamped,
    msg("geometry_msgs/msg/PoseStamped", header=Header, pose=Pose),
    msg("geometry_msgs/msg/TwistStamped", header=Header, twist=Twist),
    msg("tf2_msgs/msg/TFMessage", transforms=t.sequence[TransformStamped]),
    msg(
        "sensor_msgs/msg/JointState", header=Header, name=t.sequence[str],
        position=t.sequence[f64], velocity=t.sequence[f64], effort=t.sequence[f64],
    ),
    msg("std_msgs/msg/Bool", data=bool),
    msg("std_msgs/msg/String", data=str),
    msg("std_msgs/msg/Float64", data=f64),
    msg("control_msgs/msg/GripperCommand", position=f64, max_effort=f64),
]
TYPES = {cls.__idl_typename__.replace("::dds_::", "::").rstrip("_").replace("::", "/"): cls
         for cls in ALL}
# The element type of the one sequence of messages.
ELEMENTS = {"transforms": TransformStamped}


def build(cls, value):
    args = {}
    for f in fields(cls):
        v = value[f.name]
        if f.name in ELEMENTS:
            args[f.name] = [build(ELEMENTS[f.name], item) for item in v]
        elif is_dataclass(f.type):
            args[f.name] = build(f.type, v)
        else:
            args[f.name] = float(v) if f.type is f64 else v
    return cls(**args)


def to_json(obj):
    if is_dataclass(obj):
        return {f.name: to_json(getattr(obj, f.name)) for f in fields(obj)}
    if isinstance(obj, (list, tuple)):
        return [to_json(item) for item in obj]
    return obj


def main():
    with open(sys.argv[1]) as f:
        cases = json.load(f)
    results = []
    for case in cases:
        cls = TYPES[case["type"]]
        theirs = build(cls, case["value"]).serialize(use_version_2=False)
        decoded = cls.deserialize(bytes.fromhex(case["ours"]))
        results.append({
            "type": case["type"],
            "dds_type": cls.__idl_typename__,
            "theirs": theirs.hex(),
            "decoded": to_json(decoded),
        })
    json.dump(results, sys.stdout)


if __name__ == "__main__":
    main()
