"""Runs from Python: the kitchen reaches its goal with a callback seeing every event, the report
is the CLI's `--json` report for the same seed, Ctrl-C and exceptions end a run as they should."""

import _thread
import threading

import pytest

import is2l
from conftest import KITCHEN


@pytest.fixture(scope="module")
def kitchen():
    return is2l.Problem.load(KITCHEN)


def test_the_kitchen_with_a_callback_equals_the_cli(kitchen, planner_cli):
    events = []
    report = is2l.run(kitchen, seed=1, on_event=events.append)
    assert report["goal_reached"], report["end_reason"]
    kinds = [e["kind"] for e in events]
    assert kinds[0] == "started" and kinds[-1] == "finished"
    assert kinds.count("action_started") == kinds.count("action_ended") == len(report["actions"])
    assert events[0]["plan"] == report["initial_plan"]
    times = [e["time"] for e in events]
    assert times == sorted(times)
    cli, code, err = planner_cli("run", KITCHEN, "--seed", "1", "--json")
    assert code == 0, err
    assert report == cli


def test_step_events_follow_the_hand(kitchen):
    steps = []
    report = is2l.run(kitchen, seed=2, on_event=lambda e: e["kind"] == "step" and steps.append(e), step_events=True)
    assert len(steps) == report["steps"]
    assert {"end_effector", "openness", "objects", "displacement"} <= set(steps[0])
    assert set(steps[-1]["objects"]) >= {"croissant", "pan", "dish"}


def test_an_exception_in_the_callback_stops_the_run(kitchen):
    class Enough(Exception):
        pass

    def callback(event):
        if event["kind"] == "action_ended":
            raise Enough("seen one action")

    with pytest.raises(Enough):
        is2l.run(kitchen, seed=1, on_event=callback)


def test_ctrl_c_raises_keyboard_interrupt(kitchen):
    # Python's SIGINT handler trips as Ctrl-C would; the runs under way stop at their next cycle.
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            is2l.experiment(kitchen, runs=200, seed=0)
    finally:
        timer.cancel()


def test_a_failing_python_robot_is_a_robot_error(kitchen):
    class Broken:
        period = 0.02

        def time(self):
            return 0.0

        def observe(self):
            raise ConnectionError("the arm's driver went away")

        def move_end_effector(self, d):
            pass

        def drive_gripper(self, openness):
            pass

        def advance(self):
            pass

    with pytest.raises(is2l.RobotError) as caught:
        is2l.run(kitchen, robot=Broken())
    assert caught.value.code == 40
    assert isinstance(caught.value.__cause__, ConnectionError)
    with pytest.raises(is2l.ConfigError) as caught:
        is2l.run(kitchen, robot=object())
    assert "observe" in str(caught.value)


def test_experiment_records_take_a_dataframe(kitchen, planner_cli):
    import pandas
    records = is2l.experiment(kitchen, runs=3, seed=5)
    frame = pandas.DataFrame(records)
    assert list(frame["seed"]) == [5, 6, 7]
    assert frame["goal_reached"].all()
    cli, code, _ = planner_cli("experiment", KITCHEN, "--runs", "3", "--seed", "5", "--json")
    assert code == 0
    reports = [r for summary in cli for r in summary["reports"]]
    assert [r["report"] for r in records] == reports
