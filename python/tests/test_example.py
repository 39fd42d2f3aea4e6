"""The example of docs/python.md runs as the guide says: it learns, draws and reaches the goal."""

import subprocess
import sys

from conftest import ROOT


def test_learn_and_run(tmp_path):
    done = subprocess.run(
        [sys.executable, str(ROOT / "python" / "examples" / "learn_and_run.py"), "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=600,
    )
    assert done.returncode == 0, done.stderr
    assert "goal reached: True" in done.stdout
    for picture in ("grasp-field.png", "kitchen-run.png"):
        assert (tmp_path / picture).stat().st_size > 10_000
