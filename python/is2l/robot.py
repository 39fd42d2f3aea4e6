"""The robot protocol: what a Python world or driver implements to be passed as ``robot=`` to
:func:`is2l.run`. The executor calls it in its closed loop, one control period at a time::

    observe() -> snapshot    move_end_effector(d)    drive_gripper(openness)    advance()

Geometry (each object's kind, size, radius, handle) comes from the domain folder's
scene.yaml, as for a ROS 2 robot: the world reports only what moves and changes.
"""

from __future__ import annotations

from typing import Any, Mapping, Optional, Protocol, Sequence, runtime_checkable


@runtime_checkable
class Robot(Protocol):
    """A world behind the executor. Subclassing is not needed: any object with these methods
    works (duck typing). ``arm()``, ``set_phase(label)`` and ``stop()`` are optional.

    An exception a method raises ends the run as a robot failure: :func:`is2l.run` raises
    :class:`is2l.RobotError` (code 40, as ``planner run`` exits) with it as ``__cause__``,
    after telling the arm to stop."""

    #: The control period, seconds: how long :meth:`advance` lets the commands act.
    period: float

    def time(self) -> float:
        """Seconds since the world was opened (the robot's clock)."""

    def observe(self) -> Mapping[str, Any]:
        """The world now::

            {"end_effector": [x, y, z],     # metres, base frame: the pinch point
             "openness": 0..100,            # the gripper as measured (open at 50 and above)
             "held": "croissant" or None,   # from the gripper's own signals; leave the key
                                            # out if the world cannot tell (geometry decides)
             "objects": {name: {"position": [x, y, z],   # the centre of its base
                                "attributes": {"lit": True, "temperature": "hot"}}}}

        Objects left out keep their last position; names must be scene.yaml's."""

    def move_end_effector(self, displacement: Sequence[float]) -> None:
        """Move the end-effector by ``displacement`` (metres, base frame) over the next period,
        a twist of ``displacement / period``; already clipped to the scene's speed limit."""

    def drive_gripper(self, openness: float) -> None:
        """Drive the gripper towards ``openness`` (0 closed ... 100 open)."""

    def advance(self) -> None:
        """Let one control period pass under the last commands."""


class OptionalRobotMethods(Protocol):
    """The methods a robot may add."""

    def arm(self) -> Mapping[str, Any]:
        """``{"position": [x, y, z], "openness": float, "held": bool}``: the arm's own state
        (``held``: its controller holds it still). Default: the last observation."""

    def set_phase(self, label: Optional[str]) -> None:
        """The running action's name (``grasp``), None between actions."""

    def stop(self) -> None:
        """Stop the arm (a zero twist; the gripper left as it is). Default: a zero move."""
