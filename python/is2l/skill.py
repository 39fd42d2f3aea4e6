"""Skills from Python: learn from demonstration files or numpy arrays, ask for the next
movement, roll out, save and load. The networks are the Rust library's (``is2l._is2l.Skill``);
this module turns arrays into numpy and back."""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from . import _is2l

Demo = Union[str, "os.PathLike[str]", Mapping[str, Any]]


def _demo_lists(demo: Demo) -> Any:
    """A demonstration as the compiled module takes it: a path as it is, arrays as lists."""
    if isinstance(demo, (str, os.PathLike)):
        return os.fspath(demo)
    if not isinstance(demo, Mapping):
        raise _is2l.ConfigError(
            "a demonstration is a file's path or a dict of arrays "
            "(t, end_effector, openness, objects, states, effect)"
        )
    out: dict[str, Any] = {}
    for key, value in demo.items():
        if key in ("t", "end_effector", "openness"):
            out[key] = np.asarray(value, dtype=float).tolist()
        elif key == "objects":
            out[key] = {k: np.asarray(v, dtype=float).tolist() for k, v in value.items()}
        elif key == "states":
            out[key] = {k: list(np.asarray(v).tolist()) for k, v in value.items()}
        else:
            out[key] = value
    return out


@dataclass(frozen=True)
class Movement:
    """One inferred movement: the end-effector displacement (metres, base frame), the gripper
    openness to command (0 closed, 100 open), the network that answered (``coarse``, ``fine``)
    and whether pooled neighbouring relation bins answered (the fallback)."""

    displacement: np.ndarray
    openness: float
    network: str
    fallback: bool


@dataclass(frozen=True)
class Rollout:
    """A closed-loop rollout over a free-space point model: the end-effector ``path`` (N x 3),
    the reference object's positions, each move's displacement, network and fallback, and how it
    ended (``reached``, ``move limit``, ``no progress`` or ``stalled: why``)."""

    path: np.ndarray
    reference: np.ndarray
    displacements: np.ndarray
    network: list
    fallback: np.ndarray
    succeeded: bool
    end: str
    final_error: float
    target: np.ndarray
    path_length: float


class Skill:
    """An IS²L skill: a coarse and a fine Bayesian network learned from demonstrations
    augmented with a diffeomorphic vector field.

    >>> skill = Skill.load("domains/kitchen/.cache/grasp.skill.json")  # doctest: +SKIP
    >>> skill.next_movement([0.5, -0.2, 0.3], [0.7, 0.1, 0.05], states={"grasped": False})  # doctest: +SKIP
    """

    def __init__(self, compiled: _is2l.Skill):
        self._skill = compiled

    @classmethod
    def learn(
        cls,
        demos: Sequence[Demo],
        *,
        reference: Optional[str] = None,
        states: Optional[Sequence[str]] = None,
        effect: Optional[str] = None,
        name: str = "skill",
        **options: Any,
    ) -> "Skill":
        """Learns a skill, as ``planner learn --demos`` does.

        ``demos``: demonstration files (MCAP as ``planner demo`` writes, CSV) or dicts of
        arrays: ``t`` (T seconds), ``end_effector`` (T x 3 metres), ``openness`` (T, 0..100),
        ``objects`` ({name: T x 3}), ``states`` ({name: T values}), ``effect`` (the label).
        ``reference``: the object the relation is measured to (default: the demonstrations'
        only object). ``states``: the high-level states to condition on (default: those the
        demonstrations record). ``effect``: the label of files that carry none (a ROS 2 bag).
        ``options``: ``planner learn``'s flags by their names (``waypoints=10``,
        ``fine_within="auto"``, ``structure="learned"``, ...)."""
        compiled = _is2l.Skill.learn(
            [_demo_lists(d) for d in demos],
            reference=reference,
            states=None if states is None else list(states),
            effect=effect,
            name=name,
            options=options or None,
        )
        return cls(compiled)

    @classmethod
    def load(cls, path: Union[str, "os.PathLike[str]"]) -> "Skill":
        """Reads a skill file (``planner learn -o``, or a domain folder's ``.cache/``)."""
        return cls(_is2l.Skill.load(os.fspath(path)))

    def save(self, path: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the skill file."""
        self._skill.save(os.fspath(path))

    @property
    def effects(self) -> list:
        """The effects it was shown."""
        return self._skill.effects

    @property
    def reference(self) -> str:
        """The object the relation is measured to."""
        return self._skill.reference

    @property
    def states(self) -> list:
        """The high-level states its networks are conditioned on."""
        return self._skill.states

    @property
    def demo_count(self) -> int:
        """How many demonstrations it learned from."""
        return self._skill.demo_count

    def demo_relations(self) -> list:
        """Each demonstration's relation path (end-effector minus reference), N x 3 arrays."""
        return [np.asarray(p, dtype=float).reshape(-1, 3) for p in self._skill.demo_relations()]

    def next_movement(
        self,
        end_effector: Any,
        reference: Any,
        *,
        states: Optional[Mapping[str, Any]] = None,
        openness: float = 100.0,
        effect: Optional[str] = None,
    ) -> Optional[Movement]:
        """The movement the skill infers with the end-effector at ``end_effector`` and the
        reference object at ``reference`` (metres, base frame), the high-level ``states``
        observed and the gripper at ``openness``; ``effect`` when it was shown several. None
        when the skill stalls; ``last_stall`` then says why."""
        out = self._skill.next_movement(
            np.asarray(end_effector, dtype=float).tolist(),
            np.asarray(reference, dtype=float).tolist(),
            states=dict(states or {}),
            openness=float(openness),
            effect=effect,
        )
        self.last_stall = out["stall_reason"]
        if out["displacement"] is None:
            return None
        return Movement(
            np.asarray(out["displacement"], dtype=float), out["openness"], out["network"], out["fallback"]
        )

    def rollout(
        self,
        start: Any,
        reference: Any,
        *,
        effect: Optional[str] = None,
        states: Optional[Mapping[str, Any]] = None,
        openness: float = 100.0,
        max_moves: Optional[int] = None,
        tolerance: float = 0.01,
    ) -> Rollout:
        """Runs the skill from ``start`` in a closed loop over a free-space point model, as
        ``planner run`` executes moves (clipped to one control cycle), until the relation is
        within ``tolerance`` of the demonstrated end, the skill stalls, or ``max_moves``."""
        out = self._skill.rollout(
            np.asarray(start, dtype=float).tolist(),
            np.asarray(reference, dtype=float).tolist(),
            effect=effect,
            states=dict(states or {}),
            openness=float(openness),
            max_moves=max_moves,
            tolerance=float(tolerance),
        )
        as3 = lambda v: np.asarray(v, dtype=float).reshape(-1, 3)  # noqa: E731
        return Rollout(
            path=as3(out["path"]),
            reference=as3(out["reference"]),
            displacements=as3(out["displacements"]),
            network=list(out["network"]),
            fallback=np.asarray(out["fallback"], dtype=bool),
            succeeded=out["succeeded"],
            end=out["end"],
            final_error=out["final_error"],
            target=np.asarray(out["target"], dtype=float),
            path_length=out["path_length"],
        )

    def __repr__(self) -> str:
        return repr(self._skill)
