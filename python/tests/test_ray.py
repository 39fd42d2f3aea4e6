"""A sweep on a local Ray cluster (started here, on 127.0.0.1) gathers the same records as the
experiment on one machine and as `planner experiment --json`, run for run."""

import os

import pytest

import is2l
import is2l.sweep
from conftest import KITCHEN


@pytest.fixture(scope="module")
def ray_cluster():
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    import ray

    ray.init(
        address="local",
        _node_ip_address="127.0.0.1",
        num_cpus=2,
        include_dashboard=False,
        log_to_driver=False,
        configure_logging=False,
    )
    yield ray
    ray.shutdown()


def test_shards_cover_every_run_once():
    problem = is2l.Problem.load(KITCHEN)
    parts = [is2l.experiment(problem, runs=5, seed=3, shard=(k, 3)) for k in (1, 2, 3)]
    runs = sorted(r["run"] for part in parts for r in part)
    assert runs == [0, 1, 2, 3, 4]
    assert [r["run"] for r in parts[0]] == [0, 3] and [r["seed"] for r in parts[1]] == [4, 7]
    with pytest.raises(is2l.ConfigError):
        is2l.experiment(problem, runs=5, shard=(4, 3))


def test_a_ray_sweep_equals_the_experiment(ray_cluster, planner_cli):
    records = is2l.sweep.on_ray(KITCHEN, runs=4, seed=11, shards=3)
    assert [r["run"] for r in records] == [0, 1, 2, 3]
    assert [r["seed"] for r in records] == [11, 12, 13, 14]
    cli, code, err = planner_cli("experiment", KITCHEN, "--runs", "4", "--seed", "11", "--json")
    assert code == 0, err
    assert [r["report"] for r in records] == cli[0]["reports"]
