"""Sweeps beyond one machine: an experiment's runs fanned out as Ray tasks, one per shard, and
gathered back in run order. Shard ``k`` of ``n`` holds the runs whose number is ``k - 1``
modulo ``n`` (the split ``planner experiment --shard K/N`` makes), and a run's report depends
only on its seed, so the merged records equal ``is2l.experiment`` (and ``planner
experiment --json``) with the same seeds, run for run, on any number of machines.

>>> import ray, is2l.sweep                                   # doctest: +SKIP
>>> ray.init()                                               # doctest: +SKIP
>>> records = is2l.sweep.on_ray("domains/kitchen/heat_croissant.pddl", runs=1000)  # doctest: +SKIP

Every node needs ``is2l`` installed and the domain folder at the same path (a shared file
system, or Ray's ``runtime_env={"working_dir": ...}``); docs/python.md has the recipe.
"""

from __future__ import annotations

import os
from typing import Any, Optional, Union

from . import _is2l


def _shard(problem: str, domain: Optional[str], shard: tuple, options: dict) -> list:
    """One shard's records, computed where Ray placed the task."""
    loaded = _is2l.Problem.load(problem, domain)
    return _is2l.experiment(loaded, shard=shard, **options)


def on_ray(
    problem: Union[str, "os.PathLike[str]", "_is2l.Problem"],
    *,
    runs: int = 10,
    seed: int = 0,
    shards: Optional[int] = None,
    domain: Optional[Union[str, "os.PathLike[str]"]] = None,
    num_cpus: float = 1,
    **options: Any,
) -> list:
    """Runs ``experiment(problem, runs=runs, seed=seed, **options)`` as ``shards`` Ray tasks
    (default: one per CPU of the cluster) on the cluster ``ray.init()`` connected to, each
    task asking for ``num_cpus``; returns the records of every run in run order."""
    import ray

    if isinstance(problem, _is2l.Problem):
        if problem.path is None:
            raise _is2l.ConfigError("a sweep needs a problem read from a file (Problem.load)")
        domain = domain if domain is not None else problem.domain.path
        problem = problem.path
    path = os.path.abspath(os.fspath(problem))
    domain = None if domain is None else os.path.abspath(os.fspath(domain))
    if not ray.is_initialized():
        raise _is2l.ConfigError("on_ray needs a Ray cluster: call ray.init() first")
    n = shards if shards is not None else max(1, int(ray.cluster_resources().get("CPU", 1)))
    n = max(1, min(n, runs))
    task = ray.remote(num_cpus=num_cpus)(_shard)
    options = dict(options, runs=runs, seed=seed)
    parts = ray.get([task.remote(path, domain, (k, n), options) for k in range(1, n + 1)])
    return sorted((r for part in parts for r in part), key=lambda r: r["run"])
