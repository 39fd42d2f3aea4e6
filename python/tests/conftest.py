"""Shared fixtures: the repository's root (the shipped domains) and the CLI binary the Python
answers are compared with (``PLANNER``, default target/debug/planner)."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
KITCHEN = ROOT / "domains" / "kitchen" / "heat_croissant.pddl"


@pytest.fixture(scope="session")
def planner_cli():
    """A function running ``planner ARGS --json`` and returning the parsed output and exit code."""
    binary = pathlib.Path(os.environ.get("PLANNER", ROOT / "target" / "debug" / "planner"))
    if not binary.is_file():
        # Under CI a test that cannot run fails; a developer is told what to build.
        pytest.fail(f"{binary} does not exist: build it with `cargo build` or set PLANNER")

    def run(*args):
        done = subprocess.run(
            [str(binary), *map(str, args)], capture_output=True, text=True, cwd=ROOT, timeout=600
        )
        try:
            out = json.loads(done.stdout) if done.stdout.strip() else None
        except json.JSONDecodeError:
            out = done.stdout
        return out, done.returncode, done.stderr

    return run
