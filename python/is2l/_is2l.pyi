"""Type stubs of the compiled module ``is2l._is2l`` (PyO3). Every call that can take long
releases the GIL; Ctrl-C raises KeyboardInterrupt there as the CLI's SIGINT stops it."""

import os
from typing import Any, Callable, Mapping, Optional, Sequence, Union

_Path = Union[str, "os.PathLike[str]"]

__version__: str

class Is2lError(Exception):
    """Any failure of is2l. ``code`` is the exit code ``planner`` gives the same failure
    (docs/cli.md); ``file``, ``line``, ``column`` where the error names a place."""

    code: int
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]

class InputError(Is2lError):
    """A bad input (31): PDDL, YAML, a demonstration, a skill, scene or plan file."""

class UnsupportedError(Is2lError):
    """A feature is2l does not support (34)."""

class InternalError(Is2lError):
    """A bug in is2l (35)."""

class ConfigError(Is2lError):
    """Arguments that do not go together or name nothing (36)."""

class NoPlanError(Is2lError):
    """No plan: 11 unsolvable, 12 incomplete (a bound), 22 out of memory, 23 out of time."""

    outcome: str

class RobotError(Is2lError):
    """The robot failed during a run (40); a Python robot's exception is ``__cause__``."""

class WorldMismatchError(Is2lError):
    """The observed world contradicts the problem's ``:init`` (41)."""

class Domain:
    """A planning domain, PDDL or YAML, checked."""

    @staticmethod
    def load(path: _Path) -> Domain: ...
    @staticmethod
    def from_string(text: str, name: str = "domain.pddl") -> Domain:
        """``name`` is the file name errors give; its extension (else the text) tells PDDL
        from YAML."""
    @property
    def name(self) -> str: ...
    @property
    def path(self) -> Optional[str]: ...
    @property
    def actions(self) -> list[str]: ...
    @property
    def predicates(self) -> list[str]: ...

class Problem:
    """A planning problem with its domain. A problem read from a file has a domain folder
    (its folder: skills.yaml, perception.yaml, scene.yaml, demos/) that ``run`` executes."""

    @staticmethod
    def load(path: _Path, domain: Optional[_Path] = None) -> Problem:
        """The domain: ``domain``, else the one in the file, else found beside it as the CLI
        finds it (domain.pddl, <problem>-domain.pddl, ...)."""
    @staticmethod
    def from_string(
        text: str,
        domain: Union[Domain, str, None] = None,
        name: str = "problem.pddl",
        domain_name: str = "domain.pddl",
    ) -> Problem: ...
    @property
    def name(self) -> str: ...
    @property
    def domain(self) -> Domain: ...
    @property
    def path(self) -> Optional[str]: ...
    @property
    def objects(self) -> list[str]: ...

class Plan:
    """A plan: ``steps`` as ``(action arg ...)`` labels, ``cost``, and ``stats`` (the fields of
    ``planner plan --json``: expanded, generated, evaluated, initial_h, facts, operators,
    grounding_time_s, search_time_s, total_time_s, search, heuristic, outcome)."""

    steps: list[str]
    cost: int
    unit_cost: bool
    @property
    def stats(self) -> dict[str, Any]: ...
    def to_ipc(self) -> str: ...
    def save(self, path: _Path) -> None: ...
    def __len__(self) -> int: ...

class Verdict:
    """What ``validate`` says; true when the plan is valid."""

    valid: bool
    cost: int
    steps_applied: int
    unit_cost: bool
    failure: Optional[str]
    def __bool__(self) -> bool: ...

def plan(
    problem: Problem,
    *,
    search: Optional[str] = None,
    heuristic: Optional[str] = None,
    optimal: bool = False,
    anytime: bool = False,
    cost_type: str = "one",
    type_based: bool = True,
    deferred_evaluation: bool = True,
    bound: Optional[int] = None,
    timeout: Optional[float] = None,
    memory_limit: int = 4096,
) -> Plan:
    """Plans as ``planner plan`` does: LAMA's first search by default; ``optimal=True`` for A*
    with LM-cut; ``search`` lama, gbfs, eager-gbfs, astar, bfs; ``heuristic`` ff, add, hmax,
    lmcut, blind; ``timeout`` seconds; ``memory_limit`` MiB. Raises NoPlanError without a plan."""

def validate(problem: Problem, plan: Union[Plan, Sequence[str], _Path]) -> Verdict:
    """Checks a plan (a Plan, a list of steps, or an IPC plan file) as ``planner validate``."""

def run(
    problem: Problem,
    *,
    seed: int = 0,
    robot: Any = None,
    on_event: Optional[Callable[[dict[str, Any]], None]] = None,
    step_events: bool = False,
    perturb: Optional[str] = None,
    random_count: int = 3,
    max_replans: int = 5,
    random_starts: bool = True,
    max_time: float = 600.0,
    execution: str = "per-cycle",
    fallback: str = "default",
    repellers: bool = True,
    record: Optional[_Path] = None,
) -> dict[str, Any]:
    """Plans and executes with the domain folder's skills, replanning when a skill stalls, as
    ``planner run``; returns the report ``planner run --json`` prints. ``robot``: None or
    "sim" (the simulator of scene.yaml) or a Python object with the robot protocol
    (is2l.Robot). ``on_event``: called with each event dict (``kind``: started,
    action_started, action_ended, stalled, replanned, perturbed, facts, finished; ``step``
    each control cycle with ``step_events=True``). ``record``: an MCAP file to write."""

def experiment(
    problem: Problem,
    *,
    runs: int = 10,
    seed: int = 0,
    perturb: Optional[str] = None,
    random_count: int = 3,
    max_replans: int = 5,
    execution: str = "per-cycle",
    fallback: str = "default",
    repellers: bool = True,
    shard: Optional[tuple[int, int]] = None,
) -> list[dict[str, Any]]:
    """Runs seeds ``seed .. seed + runs`` in parallel, as ``planner experiment PROBLEM``
    (``shard=(k, n)``: only the runs whose number is k - 1 modulo n, as ``--shard K/N``); one
    record per run (run, problem, seed, goal_reached, replans, actions, stalls, movements,
    fallback_share, perturbations, sim_time, steps, end_reason, report) that
    ``pandas.DataFrame`` takes as it is."""

def mujoco_model(problem: _Path) -> str:
    """The MuJoCo model (MJCF) of the scene of a problem's domain folder."""

class Skill:
    """The compiled skill; use ``is2l.Skill``, which takes and gives numpy arrays."""

    @staticmethod
    def learn(
        demos: list[Any],
        *,
        reference: Optional[str] = None,
        states: Optional[list[str]] = None,
        effect: Optional[str] = None,
        name: str = "skill",
        options: Optional[Mapping[str, Any]] = None,
    ) -> Skill: ...
    @staticmethod
    def load(path: _Path) -> Skill: ...
    def save(self, path: _Path) -> None: ...
    @property
    def effects(self) -> list[str]: ...
    @property
    def reference(self) -> str: ...
    @property
    def states(self) -> list[str]: ...
    @property
    def demo_count(self) -> int: ...
    def demo_relations(self) -> list[list[list[float]]]: ...
    def next_movement(
        self,
        end_effector: Sequence[float],
        reference: Sequence[float],
        *,
        states: Optional[Mapping[str, Any]] = None,
        openness: float = 100.0,
        effect: Optional[str] = None,
    ) -> dict[str, Any]: ...
    def rollout(
        self,
        start: Sequence[float],
        reference: Sequence[float],
        *,
        effect: Optional[str] = None,
        states: Optional[Mapping[str, Any]] = None,
        openness: float = 100.0,
        max_moves: Optional[int] = None,
        tolerance: float = 0.01,
    ) -> dict[str, Any]: ...
