"""A fake kitchen robot over CycloneDDS (PyPI `cyclonedds`, the DDS under ROS 2's
rmw_cyclonedds), written independently of the Rust simulator and transport: it publishes the
poses, the gripper's joint and the attributes on robot.yaml's default topics and integrates the
TwistStamped commands it receives. The kitchen's rules, as small as they go:

- the end-effector moves by the twist (clipped to the speed limit) each 20 ms step; the gripper
  follows its Float64 command at its rate;
- closing the gripper (openness crossing 50) within `grasp_tolerance` of a food's centre grasps
  it, which then follows the end-effector; opening it drops the food onto the highest stove or
  container under it (else the table);
- the button's bottom reaching half its travel under its top presses it, which toggles the stoves
  it controls; it is released once the end-effector is clear;
- a food in a container on a lit stove warms after `warm_after` seconds, then is hot after
  `hot_after` more.

No collisions, no reach limit, no cooling. It steps once per twist answering its latest state
(lockstep), republishing that state every 20 ms until one comes.

With `"interface": "tf"` in the scene it publishes as a real arm's drivers do instead
(domains/kitchen/robot.tf.yaml reads it):

- the end-effector only as TF: `base_link -> shoulder -> wrist` on /tf (dynamic, as
  robot_state_publisher does; the shoulder turns towards the end-effector, the wrist points the
  tool down) and `wrist -> tool0` on /tf_static, published once at start, reliable and
  transient-local as ROS 2's static broadcaster does, together with `world -> base_link` (the
  robot's base placed in the motion-capture frame);
- every object's pose from "motion capture": a PoseStamped in frame `world` on
  /<object>/pose, best effort and volatile (the sensor-data profile);
- no /button/pressed (the robot has no button sensor).

With `"latency_log": PATH` it appends, per step, the milliseconds from its end-effector pose
written to the twist answering it taken (bench/ros2/peer.sh).

Usage: fake_robot.py SCENE.json   (the scene as the Rust test writes it; runs until killed)
"""

import json
import math
import sys
import time

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from cdr_peer import TYPES  # noqa: E402  the message types, defined once for both peers

from cyclonedds.core import Policy, Qos  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402

QOS = Qos(Policy.Reliability.Reliable(duration(milliseconds=100)), Policy.History.KeepLast(10))
# The sensor-data profile (rmw_qos_profile_sensor_data) and tf2's static broadcaster's.
SENSOR_QOS = Qos(Policy.Reliability.BestEffort, Policy.Durability.Volatile, Policy.History.KeepLast(5))
STATIC_QOS = Qos(Policy.Reliability.Reliable(duration(milliseconds=100)),
                 Policy.Durability.TransientLocal, Policy.History.KeepLast(1))
PoseStamped = TYPES["geometry_msgs/msg/PoseStamped"]
TwistStamped = TYPES["geometry_msgs/msg/TwistStamped"]
JointState = TYPES["sensor_msgs/msg/JointState"]
Bool = TYPES["std_msgs/msg/Bool"]
String = TYPES["std_msgs/msg/String"]
Float64 = TYPES["std_msgs/msg/Float64"]
Header = TYPES["std_msgs/msg/Header"]
Time = TYPES["builtin_interfaces/msg/Time"]
Pose = TYPES["geometry_msgs/msg/Pose"]
Point = TYPES["geometry_msgs/msg/Point"]
Quaternion = TYPES["geometry_msgs/msg/Quaternion"]
TFMessage = TYPES["tf2_msgs/msg/TFMessage"]
TransformStamped = TYPES["geometry_msgs/msg/TransformStamped"]
Transform = TYPES["geometry_msgs/msg/Transform"]
Vector3 = TYPES["geometry_msgs/msg/Vector3"]
# The TF interface's frames: the base in the motion-capture frame `world` (a quarter turn about
# z), the shoulder above the base, the tool 0.1 m along the wrist's z.
BASE_IN_WORLD = ([0.4, -0.1, 0.0], [0.0, 0.0, math.sqrt(0.5), math.sqrt(0.5)])
SHOULDER = [0.0, 0.0, 0.2]
TOOL = [0.0, 0.0, 0.1]
TOOL_DOWN = [1.0, 0.0, 0.0, 0.0]  # a half turn about x: the tool's z points down


def qmul(a, b):
    """The quaternion product a b, each (x, y, z, w)."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return [aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz]


def qinv(q):
    return [-q[0], -q[1], -q[2], q[3]]


def rotate(q, v):
    return qmul(qmul(q, list(v) + [0.0]), qinv(q))[:3]


def yaw(angle):
    return [0.0, 0.0, math.sin(angle / 2), math.cos(angle / 2)]
OPEN_JOINT = 0.04  # robot.yaml's default `open`; `closed` is 0
LEVELS = ["cold", "warm", "hot"]


class Kitchen:
    def __init__(self, scene):
        self.dt = scene["time_step"]
        self.robot = scene["robot"]
        self.ee = list(self.robot["start"])
        self.openness = self.robot["openness"]
        self.objects = {o["name"]: dict(o) for o in scene["objects"]}
        self.time = 0.0
        self.attached = None  # (name, offset)
        self.heat_clock = 0.0

    def support_under(self, name, x, y):
        best = None
        for o in self.objects.values():
            if o["name"] == name or o["kind"] not in ("stove", "container"):
                continue
            if math.hypot(x - o["position"][0], y - o["position"][1]) <= o["radius"]:
                z = o["position"][2] + o["support_height"]
                if best is None or z > best[1]:
                    best = (o["name"], z)
        return best

    def step(self, velocity, target_openness):
        speed = math.sqrt(sum(v * v for v in velocity))
        limit = self.robot["speed_limit"]
        scale = limit / speed if speed > limit else 1.0
        self.ee = [p + v * scale * self.dt for p, v in zip(self.ee, velocity)]
        self.press()
        was_open = self.openness >= 50
        rate = self.robot["gripper_rate"] * self.dt
        self.openness += max(-rate, min(rate, target_openness - self.openness))
        self.openness = max(0.0, min(100.0, self.openness))
        if was_open and self.openness < 50:
            self.grasp()
        elif not was_open and self.openness >= 50:
            self.release()
        if self.attached:
            name, offset = self.attached
            self.objects[name]["position"] = [e + d for e, d in zip(self.ee, offset)]
        self.heat()
        self.time += self.dt

    def press(self):
        bottom = self.ee[2] - self.robot["radius"]
        for b in self.objects.values():
            if b["kind"] != "button":
                continue
            within = math.hypot(self.ee[0] - b["position"][0], self.ee[1] - b["position"][1]) <= b["radius"]
            top = b["position"][2] + b["height"]
            if not b["pressed"] and within and bottom <= top - b["travel"] / 2:
                b["pressed"] = True
                for stove in b["controls"]:
                    self.objects[stove]["lit"] = not self.objects[stove]["lit"]
            elif b["pressed"] and (not within or bottom > top + 0.005):
                b["pressed"] = False

    def grasp(self):
        if self.attached:
            return
        for o in self.objects.values():
            if o["kind"] != "food":
                continue
            centre = [o["position"][0], o["position"][1], o["position"][2] + o["height"] / 2]
            if math.dist(centre, self.ee) <= self.robot["grasp_tolerance"]:
                self.attached = (o["name"], [p - e for p, e in zip(o["position"], self.ee)])
                o["on"] = None
                return

    def release(self):
        if not self.attached:
            return
        name, _ = self.attached
        self.attached = None
        o = self.objects[name]
        below = self.support_under(name, o["position"][0], o["position"][1])
        o["on"], z = below if below else (None, 0.0)
        o["position"][2] = z

    def heat(self):
        for o in self.objects.values():
            if o.get("temperature") is None:
                continue
            holder = self.objects.get(o.get("on") or "")
            stove = self.objects.get((holder or {}).get("on") or "")
            heated = bool(holder and holder["kind"] == "container" and stove and stove.get("lit"))
            level = LEVELS.index(o["temperature"])
            if not heated or level == 2:
                self.heat_clock = 0.0
                continue
            self.heat_clock += self.dt
            after = self.robot["warm_after"] if level == 0 else self.robot["hot_after"]
            if self.heat_clock >= after - self.dt / 2:
                o["temperature"] = LEVELS[level + 1]
                self.heat_clock = 0.0


def main():
    with open(sys.argv[1]) as f:
        scene = json.load(f)
    kitchen = Kitchen(scene)
    tf = scene.get("interface") == "tf"
    dp = DomainParticipant(0)

    def writer(topic, cls, qos=QOS):
        return DataWriter(dp, Topic(dp, "rt" + topic, cls, qos=qos), qos=qos)

    def reader(topic, cls):
        return DataReader(dp, Topic(dp, "rt" + topic, cls, qos=QOS), qos=QOS)

    if tf:
        poses = {name: writer(f"/{name}/pose", PoseStamped, SENSOR_QOS)
                 for name in kitchen.objects}
        tf_writer = writer("/tf", TFMessage)
        statics = writer("/tf_static", TFMessage, STATIC_QOS)
    else:
        poses = {name: writer(f"/{name}/pose", PoseStamped) for name in kitchen.objects}
        ee_pose = writer("/end_effector/pose", PoseStamped)
    joints = writer("/joint_states", JointState)
    attributes = []
    published = ("temperature", String), ("lit", Bool)
    if not tf:
        published += (("pressed", Bool),)
    for o in kitchen.objects.values():
        for key, cls in published:
            if o.get(key) is not None:
                attributes.append((o["name"], key, writer(f"/{o['name']}/{key}", cls), cls))
    twists = reader("/servo_node/delta_twist_cmds", TwistStamped)
    gripper = reader("/gripper/command", Float64)

    def header():
        sec = math.floor(kitchen.time + 1e-9)
        nanosec = min(int(round((kitchen.time - sec) * 1e9)), 999_999_999)
        return Header(stamp=Time(sec=sec, nanosec=max(nanosec, 0)), frame_id="base_link")

    def pose(p, frame="base_link", q=(0.0, 0.0, 0.0, 1.0)):
        h = header()
        h.frame_id = frame
        return PoseStamped(header=h, pose=Pose(
            position=Point(x=float(p[0]), y=float(p[1]), z=float(p[2])),
            orientation=Quaternion(x=q[0], y=q[1], z=q[2], w=q[3])))

    def transform(parent, child, t, q):
        h = header()
        h.frame_id = parent
        return TransformStamped(header=h, child_frame_id=child, transform=Transform(
            translation=Vector3(x=float(t[0]), y=float(t[1]), z=float(t[2])),
            rotation=Quaternion(x=q[0], y=q[1], z=q[2], w=q[3])))

    def arm_tf():
        """base_link -> shoulder -> wrist, so that wrist -> tool0 ends at the end-effector."""
        ee = kitchen.ee
        turn = yaw(math.atan2(ee[1], ee[0]))
        wrist = [e - d for e, d in zip(ee, rotate(TOOL_DOWN, TOOL))]
        in_shoulder = rotate(qinv(turn), [w - s for w, s in zip(wrist, SHOULDER)])
        return TFMessage(transforms=[
            transform("base_link", "shoulder", SHOULDER, turn),
            transform("shoulder", "wrist", in_shoulder, qmul(qinv(turn), TOOL_DOWN)),
        ])

    def in_world(p):
        at, q = BASE_IN_WORLD
        return [a + r for a, r in zip(at, rotate(q, p))]

    if tf:
        # Once, as a static broadcaster does: late joiners get it from the writer's history.
        statics.write(TFMessage(transforms=[
            transform("world", "base_link", *BASE_IN_WORLD),
            transform("wrist", "tool0", TOOL, [0.0, 0.0, 0.0, 1.0]),
        ]))

    def publish():
        for name, key, w, cls in attributes:
            value = kitchen.objects[name][key]
            w.write(cls(data=value) if cls is Bool else cls(data=str(value)))
        joints.write(JointState(header=header(), name=["gripper_joint"],
                                position=[kitchen.openness / 100 * OPEN_JOINT], velocity=[], effort=[]))
        for name, w in poses.items():
            p = kitchen.objects[name]["position"]
            w.write(pose(in_world(p), "world", BASE_IN_WORLD[1]) if tf else pose(p))
        if tf:
            tf_writer.write(arm_tf())
        else:
            ee_pose.write(pose(kitchen.ee))

    # With "latency_log": each step's time from its end-effector pose (the last message of the
    # state) first written to the twist answering it taken, ms, one a line.
    log = open(scene["latency_log"], "a", buffering=1) if scene.get("latency_log") else None
    velocity, target = [0.0, 0.0, 0.0], kitchen.openness
    answered = -1.0
    while True:
        publish()
        published = first = time.monotonic()
        while answered < kitchen.time - kitchen.dt / 2:
            # A writer that leaves (a run's end) is an invalid sample: no data, skipped.
            for t in filter(lambda t: isinstance(t, TwistStamped), twists.take(N=100)):
                lin = t.twist.linear
                velocity = [lin.x, lin.y, lin.z] if t.header.frame_id == "base_link" else [0.0] * 3
                answered = t.header.stamp.sec + t.header.stamp.nanosec * 1e-9
                if log and answered >= kitchen.time - kitchen.dt / 2:
                    log.write(f"{(time.monotonic() - first) * 1e3:.4f}\n")
            for g in filter(lambda g: isinstance(g, Float64), gripper.take(N=100)):
                target = g.data / OPEN_JOINT * 100
            if time.monotonic() - published >= kitchen.dt:
                publish()
                published = time.monotonic()
            time.sleep(0.0005)
        for g in filter(lambda g: isinstance(g, Float64), gripper.take(N=100)):
            target = g.data / OPEN_JOINT * 100
        kitchen.step(velocity, target)


main()
