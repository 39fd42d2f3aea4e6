"""is2l: task planning with learned skills (IS²L, Maestre et al. 2019), in-process.

The planner (PDDL and YAML, LAMA's first search by default), skills learned from
demonstrations as Bayesian networks over a diffeomorphic vector field, and the executor that
runs a plan with them, watches the high-level states and replans when a skill stalls: the
concepts of the ``planner`` command, without its flags. See docs/python.md.

>>> import is2l
>>> problem = is2l.Problem.load("domains/blocksworld/p01.pddl")
>>> plan = is2l.plan(problem)
>>> plan.steps
['(pick-up b2)', '(stack b2 b1)']
>>> bool(is2l.validate(problem, plan))
True
"""

from ._is2l import (
    ConfigError,
    Domain,
    InputError,
    InternalError,
    Is2lError,
    NoPlanError,
    Plan,
    Problem,
    RobotError,
    UnsupportedError,
    Verdict,
    WorldMismatchError,
    __version__,
    experiment,
    mujoco_model,
    plan,
    run,
    validate,
)
from .robot import Robot
from .skill import Movement, Rollout, Skill

__all__ = [
    "ConfigError",
    "Domain",
    "InputError",
    "InternalError",
    "Is2lError",
    "Movement",
    "NoPlanError",
    "Plan",
    "Problem",
    "Robot",
    "RobotError",
    "Rollout",
    "Skill",
    "UnsupportedError",
    "Verdict",
    "WorldMismatchError",
    "__version__",
    "experiment",
    "mujoco_model",
    "plan",
    "run",
    "validate",
]
