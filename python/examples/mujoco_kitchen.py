"""The IS²L kitchen in MuJoCo, written in Python: a world for the executor's Python robot protocol.

``MujocoKitchen`` steps the MuJoCo model (MJCF) that ``planner sim model`` writes for a scene,
through the ``mujoco`` Python package (pinned ``mujoco==3.17.0``, the library the Rust physics
crate links), and offers the methods the executor drives a robot with::

    kitchen = MujocoKitchen.from_scene("domains/kitchen/scene.yaml", seed=1)
    observation = kitchen.observe()         # end_effector, openness, held, objects
    kitchen.move_end_effector([0.0, 0.0, -0.002])   # metres over the next period
    kitchen.drive_gripper(0.0)              # 0 closed .. 100 open
    kitchen.advance()                       # one control period (scene.yaml's time_step)

It mirrors ``physics/src/robot.rs`` (``MujocoRobot``, what ``planner run --robot mujoco``
steps), written independently against the Python API:

- The hand follows the end-effector velocity command as a servoed arm does: each of the three
  slide joints ``gripper/x|y|z`` has a velocity actuator with a force limit, whose control is
  the commanded twist (``displacement / period``), so a hand stopped by a rim pushes with at most
  that force and does not lunge when freed.
- The fingers are force-limited position servos; their target moves towards the commanded
  openness at the scene's ``robot.gripper_rate``. Nothing attaches: food stays in the hand by
  friction, or slips. Openness is measured from the finger joints (a hand closed on the 5 cm
  croissant reads about 45).
- ``held`` comes from the gripper's own signals: the fingers commanded closed further than they
  are (stalled on something) and both pads squeezing the same body (a contact on the pad's inner
  face, as a tactile pad senses it); once held, an object stays held while the fingers stay
  stalled and no pad squeezes anything else. Here it differs from the Rust world, which counts
  any pad contact: pads pressed down on the dish's floor stall the fingers and touch the dish
  with both pads, which is not holding the dish.
- A button toggles its stoves when its cap sinks past half its travel, and may toggle again once
  its spring has brought it back above a quarter of it. Food whose base rests on the floor of a
  container that rests on a lit stove warms one level after ``heat.warm_after`` seconds (then
  ``hot_after``); food not so placed cools one level after ``cool_after``.
- Positions are the centres of the objects' bases (where they rest), in the robot base frame,
  with the scene's ``sensing.position_noise`` (Gaussian, from a seeded numpy ``Generator``: the
  same statistics as the Rust worlds' noise, not the same stream).

What it does not do: the simulator's perturbation schedules (``set_phase`` is recorded, nothing
triggers on it) and knock reports. Run this file for a scripted heat-the-croissant demo that needs
no bindings, only ``planner`` (``PLANNER`` names the binary) or a model file::

    python python/examples/mujoco_kitchen.py domains/kitchen/scene.yaml [--xml kitchen.xml]
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import time
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np
import yaml

# Names the generated model gives the hand's parts (physics/src/model.rs).
ARM_JOINTS = ("gripper/x", "gripper/y", "gripper/z")
FINGER_JOINTS = ("gripper/left", "gripper/right")
PAD_GEOMS = ("gripper/left_pad", "gripper/right_pad")
HAND_BODY = "gripper/hand"
# How thick a container's floor is: contents rest this far above its base (world::shape).
CONTAINER_FLOOR = 0.004
# How far above its support an object's base may be and still rest on it, metres
# (physics::heat::REST_TOLERANCE: contact penetration, a tilt of a few degrees).
REST_TOLERANCE = 0.01
# How much wider than the commanded gap the pads must stand to count as stalled on something.
STALL_MARGIN = 0.002

# A pad's contact is a squeeze when its normal is within 45 degrees of the closing axis.
SQUEEZE_COSINE = math.cos(math.radians(45.0))

# scene.yaml's defaults (sim/src/scene.rs).
DEFAULT_TIME_STEP = 0.02
DEFAULT_ROBOT = {"openness": 100.0, "gripper_rate": 500.0}
DEFAULT_FINGERS = {"max_gap": 0.11}
DEFAULT_HEAT = {"warm_after": 4.0, "hot_after": 4.0, "cool_after": 120.0}
DEFAULT_POSITION_NOISE = 0.001
KINDS = ("food", "container", "stove", "button", "wall", "block")
LEVELS = ("cold", "warm", "hot")


@dataclass
class Shape:
    """An object's shape as scene.yaml gives it: ``kind`` is the one key of its mapping."""

    kind: str  # cylinder | box | container | button
    radius: float = 0.0
    height: float = 0.0
    wall: float = 0.0
    travel: float = 0.0
    size: tuple = (0.0, 0.0, 0.0)

    @staticmethod
    def of(entry, where: str) -> Shape:
        if not isinstance(entry, dict) or len(entry) != 1:
            raise ValueError(f"{where}: expected a one-key shape mapping, got {entry!r}")
        ((kind, values),) = entry.items()
        keys = {
            "box": ("size",),
            "cylinder": ("radius", "height"),
            "container": ("radius", "height", "wall"),
            "button": ("radius", "height", "travel"),
        }
        if kind not in keys:
            raise ValueError(
                f"{where}: unknown shape `{kind}`, expected cylinder, box, container or button"
            )
        try:
            if kind == "box":
                size = tuple(float(v) for v in values["size"])
                if len(size) != 3:
                    raise ValueError
                return Shape("box", size=size)
            return Shape(kind, **{k: float(values[k]) for k in keys[kind]})
        except (KeyError, TypeError, ValueError):
            raise ValueError(
                f"{where}: shape `{kind}` needs {', '.join(keys[kind])} (metres), got {values!r}"
            ) from None

    def full_height(self) -> float:
        return self.size[2] if self.kind == "box" else self.height

    def half_extent_z(self, xmat: np.ndarray) -> float:
        """How far the shape, rotated by ``xmat`` (row-major 3x3), reaches below its centre."""
        up = np.abs(xmat[6:9])  # the world's z in the body's frame: the third row
        if self.kind == "box":
            return float(up @ np.asarray(self.size)) / 2.0
        return up[2] * self.height / 2.0 + self.radius * math.sqrt(max(0.0, 1.0 - up[2] * up[2]))


def resting_in(base: np.ndarray, support: np.ndarray, shape: Shape) -> bool:
    """Whether an object whose base centre is ``base`` rests on (a container: in) the object of
    ``shape`` whose base centre is ``support``: within its footprint (a container's rim less its
    wall), at its supporting surface's height within ``REST_TOLERANCE``."""
    if shape.kind == "container":
        reach, surface = shape.radius - shape.wall, CONTAINER_FLOOR
    elif shape.kind == "cylinder":
        reach, surface = shape.radius, shape.height
    elif shape.kind == "box":
        reach, surface = min(shape.size[0], shape.size[1]) / 2.0, shape.size[2]
    else:
        return False
    dz = base[2] - (support[2] + surface)
    return (
        math.hypot(base[0] - support[0], base[1] - support[1]) <= reach
        and abs(dz) <= REST_TOLERANCE
    )


@dataclass
class Heating:
    """One food's temperature and its clock (the rule of physics/src/heat.rs)."""

    level: str
    clock: float = 0.0
    heated: bool = False

    def advance(self, dt: float, heated: bool, heat: dict) -> None:
        if self.heated != heated:
            self.heated, self.clock = heated, 0.0
        index = LEVELS.index(self.level)
        if heated and index < 2:
            after, step = heat["hot_after" if index == 1 else "warm_after"], 1
        elif not heated and index > 0:
            after, step = heat["cool_after"], -1
        else:
            self.clock = 0.0
            return
        self.clock += dt
        # Half a period of slack, so that `after` is reached on the period it is due.
        if self.clock >= after - dt / 2.0:
            self.level, self.clock = LEVELS[index + step], 0.0


@dataclass
class Body:
    """One scene object in the model."""

    name: str
    kind: str
    shape: Shape
    motion: str  # static | free | button
    body: int = 0  # its body id (the world body, 0, for a static object)
    qpos: int = 0  # its joint's first qpos address (free bodies, buttons)
    fixed: np.ndarray = field(default_factory=lambda: np.zeros(3))  # a static object's base
    lit: bool = False
    pressed: bool = False
    heating: Heating | None = None
    controls: list = field(default_factory=list)  # indices of the stoves a button switches


class MujocoKitchen:
    """A scene in MuJoCo as a robot of the executor's Python protocol.

    ``xml`` is the scene's MJCF (``planner sim model``), ``scene`` the path of the scene.yaml it
    was generated from (for names, kinds, shapes, temperatures, stoves, button links, the hand's
    rates and the heat clocks), ``seed`` the sensing noise's. Raises ``ValueError`` naming the
    file and the object when the two do not belong together, and MuJoCo's ``ValueError`` when
    it rejects the XML.
    """

    def __init__(self, xml: str, scene: str | os.PathLike, seed: int = 0):
        self.scene_path = Path(scene)
        with open(self.scene_path, encoding="utf-8") as f:
            try:
                description = yaml.safe_load(f)
            except yaml.YAMLError as e:
                raise ValueError(f"{self.scene_path}: {e}") from None
        if not isinstance(description, dict) or not isinstance(description.get("objects"), list):
            raise ValueError(f"{self.scene_path}: expected a scene mapping with an `objects` list")
        self.model = mujoco.MjModel.from_xml_string(xml)
        self.data = mujoco.MjData(self.model)
        m = self.model

        def id_of(kind, name: str) -> int:
            i = mujoco.mj_name2id(m, kind, name)
            if i < 0:
                raise ValueError(
                    f"{self.scene_path}: the model has no {kind.name[6:].lower()} `{name}`: "
                    "expected the MJCF `planner sim model` writes for this scene"
                )
            return i

        def joint(name: str) -> int:
            return int(m.jnt_qposadr[id_of(mujoco.mjtObj.mjOBJ_JOINT, name)])

        self.period = float(description.get("time_step", DEFAULT_TIME_STEP))
        robot = {**DEFAULT_ROBOT, **(description.get("robot") or {})}
        self._max_gap = float({**DEFAULT_FINGERS, **(robot.get("fingers") or {})}["max_gap"])
        self._gripper_rate = float(robot["gripper_rate"])
        self._heat = {
            k: float(v) for k, v in {**DEFAULT_HEAT, **(description.get("heat") or {})}.items()
        }
        sigma = (description.get("sensing") or {}).get("position_noise", DEFAULT_POSITION_NOISE)
        self._sigma = float(sigma)
        self._rng = np.random.default_rng(seed)

        entries = description["objects"]
        for i, e in enumerate(entries):
            if not isinstance(e, dict):
                raise ValueError(f"{self.scene_path}: object {i + 1} is not a mapping: {e!r}")
        index = {e.get("name"): i for i, e in enumerate(entries)}
        self.bodies: list[Body] = []
        for i, e in enumerate(entries):
            where = f"{self.scene_path}: object {i + 1} (`{e.get('name')}`)"
            kind = e.get("kind")
            if kind not in KINDS:
                raise ValueError(f"{where}: kind `{kind}`, expected one of {', '.join(KINDS)}")
            shape = Shape.of(e.get("shape"), where)
            if not isinstance(e.get("name"), str):
                raise ValueError(f"{where}: expected a `name`")
            name = e["name"]
            b = Body(
                name,
                kind,
                shape,
                {"stove": "static", "wall": "static", "button": "button"}.get(kind, "free"),
            )
            if b.motion == "static":
                geom = id_of(mujoco.mjtObj.mjOBJ_GEOM, name)
                b.fixed = m.geom_pos[geom] - np.array([0.0, 0.0, shape.full_height() / 2.0])
            else:
                b.body, b.qpos = id_of(mujoco.mjtObj.mjOBJ_BODY, name), joint(name)
            b.lit = bool(e.get("lit", False))
            if kind == "food":
                level = e.get("temperature", "cold")
                if level not in LEVELS:
                    raise ValueError(f"{where}: temperature `{level}`, expected cold, warm or hot")
                b.heating = Heating(level)
            for stove in e.get("controls") or []:
                if stove not in index:
                    raise ValueError(f"{where}: controls `{stove}`, which the scene does not have")
                b.controls.append(index[stove])
            self.bodies.append(b)

        self._hand = id_of(mujoco.mjtObj.mjOBJ_BODY, HAND_BODY)
        self._fingers = [joint(j) for j in FINGER_JOINTS]
        self._arm_actuators = [id_of(mujoco.mjtObj.mjOBJ_ACTUATOR, j) for j in ARM_JOINTS]
        self._finger_actuators = [id_of(mujoco.mjtObj.mjOBJ_ACTUATOR, j) for j in FINGER_JOINTS]
        self._pads = [id_of(mujoco.mjtObj.mjOBJ_GEOM, g) for g in PAD_GEOMS]
        for a in ARM_JOINTS:
            joint(a)
        self._substeps = max(1, round(self.period / m.opt.timestep))

        openness = float(robot["openness"])
        self._velocity = np.zeros(3)
        self._openness_command = openness
        self._openness_target = openness
        self.data.ctrl[self._finger_actuators] = self._gap_of(openness) / 2.0
        mujoco.mj_forward(m, self.data)
        self._steps = 0
        self._held: int | None = None
        self.phase: str | None = None

    @classmethod
    def from_scene(cls, scene: str | os.PathLike, seed: int = 0, planner: str | None = None):
        """The world of ``scene`` (a scene file, or a domain folder holding scene.yaml), its
        model generated by ``planner sim model`` (the binary: ``planner``, else ``$PLANNER``,
        else ``planner`` on the PATH)."""
        path = Path(scene)
        if path.is_dir():
            path = path / "scene.yaml"
        planner = planner or os.environ.get("PLANNER", "planner")
        xml = subprocess.run(
            [planner, "sim", "model", str(path)], check=True, capture_output=True, text=True
        ).stdout
        return cls(xml, path, seed)

    # The protocol.

    def time(self) -> float:
        """Seconds since the world was opened."""
        return self._steps * self.period

    def observe(self) -> dict:
        """The end-effector (the pinch point), the measured openness, what the gripper holds,
        and every object's base centre and attributes, with fresh sensing noise."""
        hand = self.hand_position()
        if not np.all(np.isfinite(hand)):
            raise RuntimeError(f"MuJoCo: the simulation diverged at {self.time():.3f} s")
        # The hand first, then each object, one noise draw for all.
        positions = np.empty((len(self.bodies) + 1, 3))
        positions[0] = hand
        for i in range(len(self.bodies)):
            positions[i + 1] = self._base_of(i)
        if self._sigma > 0.0:
            positions += self._rng.normal(0.0, self._sigma, positions.shape)
        positions = positions.tolist()
        objects = {}
        for b, position in zip(self.bodies, positions[1:]):
            attributes = {}
            if b.heating is not None:
                attributes["temperature"] = b.heating.level
            if b.kind == "stove":
                attributes["lit"] = b.lit
            if b.kind == "button":
                attributes["pressed"] = b.pressed
            objects[b.name] = {"position": position, "attributes": attributes}
        return {
            "end_effector": positions[0],
            "openness": self._openness_of(self._gap()),
            "held": None if self._held is None else self.bodies[self._held].name,
            "objects": objects,
        }

    def move_end_effector(self, displacement: Iterable[float]) -> None:
        """Moves the hand by ``displacement`` (metres, base frame) over the next period: a twist
        of ``displacement / period`` held until replaced."""
        d = np.asarray(displacement, dtype=float)
        if d.shape != (3,):
            raise ValueError(f"expected a displacement of 3 numbers (metres), got {displacement!r}")
        self._velocity = d / self.period

    def drive_gripper(self, openness: float) -> None:
        """Drives the gripper towards ``openness`` (0 closed .. 100 open)."""
        self._openness_command = min(100.0, max(0.0, float(openness)))

    def advance(self) -> None:
        """Lets one period pass under the last commands: the finger target moves towards the
        commanded openness at the gripper rate, MuJoCo steps, then the gripper's held signal,
        the buttons and the heat follow."""
        step = self._gripper_rate * self.period
        self._openness_target += min(
            step, max(-step, self._openness_command - self._openness_target)
        )
        d = self.data
        d.ctrl[self._arm_actuators] = self._velocity
        d.ctrl[self._finger_actuators] = self._gap_of(self._openness_target) / 2.0
        mujoco.mj_step(self.model, d, nstep=self._substeps)
        self._steps += 1
        self._held = self._gripped()
        self._update_rules()

    def arm(self) -> dict:
        """The arm's own sensors: the true hand position and openness; nothing holds it still."""
        return {
            "position": self.hand_position().tolist(),
            "openness": self._openness_of(self._gap()),
            "held": False,
        }

    def set_phase(self, label: str | None) -> None:
        """The running action's name (``grasp``), or None between actions."""
        self.phase = label

    def stop(self) -> None:
        """A zero twist; the gripper stays as it is (opening it could drop what it holds)."""
        self._velocity = np.zeros(3)

    # The truth, for tests and demos.

    def hand_position(self) -> np.ndarray:
        """The hand's true position (the pinch point)."""
        return self.data.xpos[self._hand].copy()

    def index(self, name: str) -> int:
        for i, b in enumerate(self.bodies):
            if b.name == name:
                return i
        raise KeyError(f"{self.scene_path} has no object `{name}`")

    def position(self, name: str) -> np.ndarray:
        """The true centre of ``name``'s base."""
        return self._base_of(self.index(name))

    def holding(self) -> str | None:
        """What the gripper holds, as of the last period."""
        return None if self._held is None else self.bodies[self._held].name

    def is_lit(self, name: str) -> bool:
        return self.bodies[self.index(name)].lit

    def temperature(self, name: str) -> str | None:
        h = self.bodies[self.index(name)].heating
        return None if h is None else h.level

    # Internals.

    def _gap_of(self, openness: float) -> float:
        return min(100.0, max(0.0, openness)) / 100.0 * self._max_gap

    def _openness_of(self, gap: float) -> float:
        return min(100.0, max(0.0, 100.0 * gap / self._max_gap))

    def _gap(self) -> float:
        q = self.data.qpos
        return float(q[self._fingers[0]] + q[self._fingers[1]])

    def _base_of(self, i: int) -> np.ndarray:
        """The true centre of object ``i``'s base: a static object's place, a button's frame, a
        free body's point under its centre at its lowest extent, however it has rotated."""
        b = self.bodies[i]
        if b.motion == "static":
            return b.fixed.copy()
        frame = self.data.xpos[b.body].copy()
        if b.motion == "button":
            return frame
        xmat = self.data.xmat[b.body]
        centre = frame + xmat[[2, 5, 8]] * (b.shape.full_height() / 2.0)  # the body's z axis
        centre[2] -= b.shape.half_extent_z(xmat)
        return centre

    def _gripped(self) -> int | None:
        """The object both pads touch while the fingers are stalled on it (commanded closed
        further than they are); once held, it stays held while they stay stalled and no pad
        touches anything else (pads skidding on it for a step have not let it go)."""
        if self._gap_of(self._openness_target) > self._gap() - STALL_MARGIN:
            return None
        d, m = self.data, self.model
        touched = [None, None]
        g1, g2 = d.contact.geom1, d.contact.geom2
        # Only a squeeze counts: a contact on a pad's inner face, its normal along the closing
        # axis (y), as a tactile pad senses it; a pad's lower edge pressed on a container's
        # floor (the hand down among the food) stalls the fingers too but holds nothing.
        squeezes = np.abs(d.contact.frame[:, 1]) >= SQUEEZE_COSINE
        for k, pad in enumerate(self._pads):
            # The last squeeze of each pad decides, in MuJoCo's order.
            hits = np.flatnonzero(((g1 == pad) | (g2 == pad)) & squeezes)
            if len(hits):
                c = hits[-1]
                other = g2[c] if g1[c] == pad else g1[c]
                touched[k] = int(m.geom_bodyid[other])
        a, b = touched
        if a is not None and a == b and a != 0:
            for i, body in enumerate(self.bodies):
                if body.motion != "static" and body.body == a:
                    return i
            return None
        held = self._held
        if held is not None and all(t is None or t == self.bodies[held].body for t in touched):
            return held
        return None

    def _update_rules(self) -> None:
        q = self.data.qpos
        toggles = []
        for b in self.bodies:
            if b.motion != "button":
                continue
            sunk = -q[b.qpos]
            if not b.pressed and sunk >= b.shape.travel / 2.0:
                b.pressed = True
                toggles.extend(b.controls)
            elif b.pressed and sunk <= b.shape.travel / 4.0:
                b.pressed = False
        for s in toggles:
            self.bodies[s].lit = not self.bodies[s].lit
        for i, b in enumerate(self.bodies):
            if b.heating is not None:
                b.heating.advance(self.period, self._held != i and self._heated(i), self._heat)

    def _heated(self, i: int) -> bool:
        """Whether food ``i`` rests in a container that rests on a lit stove."""
        food = self._base_of(i)
        for c, container in enumerate(self.bodies):
            if container.kind != "container" or not resting_in(
                food, self._base_of(c), container.shape
            ):
                continue
            pan = self._base_of(c)
            for stove in self.bodies:
                if (
                    stove.kind == "stove"
                    and stove.lit
                    and resting_in(pan, stove.fixed, stove.shape)
                ):
                    return True
        return False


# A scripted controller: no learned skills, no bindings.


def drive_to(
    world: MujocoKitchen, target, openness: float, periods: int, speed: float = 0.2
) -> None:
    """Drives the hand towards ``target`` at up to ``speed`` m/s for ``periods`` periods, the
    gripper commanded to ``openness``, through the protocol's methods only; it observes every
    period, as the executor's loop does, and steers by the arm's own (exact) position."""
    target = np.asarray(target, dtype=float)
    for _ in range(periods):
        world.observe()
        d = target - np.asarray(world.arm()["position"])
        limit = speed * world.period
        norm = float(np.linalg.norm(d))
        world.move_end_effector(d * (limit / norm) if norm > limit else d)
        world.drive_gripper(openness)
        world.advance()
    world.stop()


def heat_croissant(world: MujocoKitchen, log=print) -> bool:
    """The kitchen's heat-croissant task by script: press the button (stove 4 lights), take the
    croissant from the dish, put it in the pan, and wait until it is hot. Whether it got hot."""
    lift = np.array([0.0, 0.0, 0.1])

    def report(what: str) -> None:
        o = world.observe()
        state = {n: v["attributes"] for n, v in o["objects"].items() if v["attributes"]}
        log(
            f"{world.time():6.2f} s  {what:<28} held={o['held']!s:<10} openness={o['openness']:5.1f}  {state}"
        )

    top = world.position("button") + np.array(
        [0.0, 0.0, world.bodies[world.index("button")].shape.height]
    )
    drive_to(world, top + np.array([0.0, 0.0, 0.08]), 0.0, 100)
    drive_to(world, top - np.array([0.0, 0.0, 0.01]), 0.0, 60)
    drive_to(world, top + np.array([0.0, 0.0, 0.08]), 0.0, 40)
    report("pressed the button")
    croissant = world.position("croissant") + np.array([0.0, 0.0, 0.02])
    drive_to(world, croissant + lift, 100.0, 150)
    drive_to(world, croissant, 100.0, 100)
    drive_to(world, croissant, 0.0, 30)
    report("closed on the croissant")
    pan = world.position("pan")
    above = pan + np.array([0.0, 0.0, 0.02 + CONTAINER_FLOOR + 0.01])
    drive_to(world, croissant + lift, 0.0, 60)
    drive_to(world, above + lift, 0.0, 150)
    drive_to(world, above, 0.0, 80)
    drive_to(world, above, 100.0, 30)
    drive_to(world, above + lift, 100.0, 60)
    report("released it in the pan")
    for _ in range(int(10.0 / world.period)):
        world.observe()
        world.advance()
        if world.temperature("croissant") == "hot":
            break
    report("waited")
    return world.temperature("croissant") == "hot"


class Timed:
    """A world whose ``advance`` and ``observe`` calls are timed (wall clock, seconds)."""

    def __init__(self, world: MujocoKitchen):
        self.world, self.seconds, self.periods = world, {"advance": 0.0, "observe": 0.0}, 0
        # Each period's advance and the observations before it, for the median.
        self.per_period, self._observed = [], 0.0

    def __getattr__(self, name):
        return getattr(self.world, name)

    def advance(self) -> None:
        start = time.perf_counter()
        self.world.advance()
        took = time.perf_counter() - start
        self.seconds["advance"] += took
        self.per_period.append(took + self._observed)
        self._observed = 0.0
        self.periods += 1

    def observe(self) -> dict:
        start = time.perf_counter()
        seen = self.world.observe()
        took = time.perf_counter() - start
        self.seconds["observe"] += took
        self._observed += took
        return seen


def main(argv: list[str]) -> int:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene", help="scene.yaml, or a domain folder holding one")
    parser.add_argument("--xml", help="the scene's MJCF (default: from `planner sim model`)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument(
        "--time", action="store_true", help="print the wall time of advance and observe per period"
    )
    args = parser.parse_args(argv)
    if args.xml:
        world = MujocoKitchen(Path(args.xml).read_text(encoding="utf-8"), args.scene, args.seed)
    else:
        world = MujocoKitchen.from_scene(args.scene, args.seed)
    timed = Timed(world)
    hot = heat_croissant(timed)
    # Where the script ended, to compare with the Rust world's (physics/examples/period_cost.rs).
    p, hand = world.position("croissant"), world.hand_position()
    print(
        f"the croissant is {'' if hot else 'not '}hot at {world.time():.2f} s, at "
        f"({p[0]:.6f}, {p[1]:.6f}, {p[2]:.6f}), the hand at ({hand[0]:.6f}, {hand[1]:.6f}, {hand[2]:.6f})"
    )
    if args.time:
        n = timed.periods
        a, o = (timed.seconds[k] / n * 1e6 for k in ("advance", "observe"))
        median = float(np.median(timed.per_period)) * 1e6
        print(
            f"{n} periods: advance {a:.0f} us, observe {o:.0f} us, together {a + o:.0f} us a period"
            f" (median {median:.0f} us)"
        )
    return 0 if hot else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
