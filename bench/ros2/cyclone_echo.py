"""The CycloneDDS echo floor for the independent arm's latency (bench/ros2/peer.sh): two
CycloneDDS participants in two processes, as the arm and a controller would be, with the arm's
own message types (ros2/tests/cdr_peer.py), QoS and polling (a take every 0.5 ms).

  cyclone_echo.py echo          answers each PoseStamped on /end_effector/pose with a
                                TwistStamped of the same header on /servo_node/delta_twist_cmds
  cyclone_echo.py ping ROUNDS   publishes a pose, waits for its answer, ROUNDS times back to back
                                (as the lockstep arm steps), after one answered warm-up; prints
                                each round trip in ms, one a line
"""

import sys
import time

sys.path.insert(0, __file__.rsplit("/", 3)[0] + "/ros2/tests")
from cdr_peer import TYPES  # noqa: E402

from cyclonedds.core import Policy, Qos  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402

QOS = Qos(Policy.Reliability.Reliable(duration(milliseconds=100)), Policy.History.KeepLast(10))
PoseStamped = TYPES["geometry_msgs/msg/PoseStamped"]
TwistStamped = TYPES["geometry_msgs/msg/TwistStamped"]
Header = TYPES["std_msgs/msg/Header"]
Time = TYPES["builtin_interfaces/msg/Time"]
Pose = TYPES["geometry_msgs/msg/Pose"]
Point = TYPES["geometry_msgs/msg/Point"]
Quaternion = TYPES["geometry_msgs/msg/Quaternion"]
Twist = TYPES["geometry_msgs/msg/Twist"]
Vector3 = TYPES["geometry_msgs/msg/Vector3"]


def main():
    dp = DomainParticipant(0)

    def topic(name, cls):
        return Topic(dp, "rt" + name, cls, qos=QOS)

    poses = topic("/end_effector/pose", PoseStamped)
    twists = topic("/servo_node/delta_twist_cmds", TwistStamped)
    if sys.argv[1] == "echo":
        reader, writer = DataReader(dp, poses, qos=QOS), DataWriter(dp, twists, qos=QOS)
        zero = Twist(linear=Vector3(x=0.0, y=0.0, z=0.0), angular=Vector3(x=0.0, y=0.0, z=0.0))
        while True:
            for p in filter(lambda p: isinstance(p, PoseStamped), reader.take(N=100)):
                writer.write(TwistStamped(header=p.header, twist=zero))
            time.sleep(0.0005)
    writer, reader = DataWriter(dp, poses, qos=QOS), DataReader(dp, twists, qos=QOS)

    def pose(n):
        return PoseStamped(
            header=Header(stamp=Time(sec=0, nanosec=n), frame_id="base_link"),
            pose=Pose(position=Point(x=0.0, y=0.0, z=0.0),
                      orientation=Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)))

    def round_trip(n, give_up):
        sent = time.monotonic()
        writer.write(pose(n))
        while time.monotonic() - sent < give_up:
            for t in filter(lambda t: isinstance(t, TwistStamped), reader.take(N=100)):
                if t.header.stamp.nanosec == n:
                    return (time.monotonic() - sent) * 1e3
            time.sleep(0.0005)
        return None

    # Discovery first: the rounds start once one answer has come back.
    n = 1
    while round_trip(n, 0.2) is None:
        n += 1
    for i in range(int(sys.argv[2])):
        ms = round_trip(n + 1 + i, 1.0)
        if ms is not None:
            print(f"{ms:.4f}", flush=True)


main()
