"""Planning and validation from Python give the CLI's answers: the same plans' costs on the
shipped domains, the same exit codes as exceptions' ``code``, the same file:line:column."""

import pytest

import is2l
from conftest import ROOT

SHIPPED = sorted(
    p
    for d in (ROOT / "domains").iterdir()
    if d.is_dir() and d.name not in ("maze",)
    for p in sorted(d.glob("*.pddl"))
    if not p.name.startswith("domain") and "domain" not in p.stem
)[:12]


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_costs_equal_the_cli(planner_cli, path):
    problem = is2l.Problem.load(path)
    plan = is2l.plan(problem)
    cli, code, err = planner_cli("plan", path, "--json")
    assert code == 0, err
    assert plan.cost == cli["cost"]
    assert plan.steps == cli["plan"]
    assert plan.stats["operators"] == cli["operators"]
    verdict = is2l.validate(problem, plan)
    assert verdict and verdict.cost == plan.cost


def test_optimal_cost_equals_the_cli(planner_cli):
    path = ROOT / "domains" / "kitchen" / "heat_croissant.pddl"
    plan = is2l.plan(is2l.Problem.load(path), optimal=True)
    cli, code, _ = planner_cli("plan", path, "--optimal", "--json")
    assert code == 0
    assert (plan.cost, plan.stats["search"], plan.stats["heuristic"]) == (cli["cost"], "astar", "lmcut")


DOMAIN = """(define (domain switch) (:predicates (on) (off))
  (:action flip :parameters () :precondition (off) :effect (and (on) (not (off)))))"""


def test_from_strings_and_an_invalid_plan():
    problem = is2l.Problem.from_string(
        "(define (problem p) (:domain switch) (:init (off)) (:goal (on)))", domain=DOMAIN
    )
    assert is2l.plan(problem).steps == ["(flip)"]
    verdict = is2l.validate(problem, ["(flip)", "(flip)"])
    assert not verdict and verdict.steps_applied == 1 and "precondition" in verdict.failure
    assert is2l.Problem.from_string(
        "(define (problem p) (:domain switch) (:init (off)) (:goal (on)))",
        domain=is2l.Domain.from_string(DOMAIN),
    ).domain.actions == ["flip"]


def test_a_parse_error_carries_the_cli_code_and_place(tmp_path, planner_cli):
    bad = tmp_path / "p.pddl"
    bad.write_text("(define (problem p) (:domain switch)\n  (:init (off)\n  (:goal (on)))\n")
    (tmp_path / "domain.pddl").write_text(DOMAIN)
    with pytest.raises(is2l.InputError) as caught:
        is2l.Problem.load(bad)
    _, code, stderr = planner_cli("plan", bad)
    error = caught.value
    assert error.code == code == 31
    assert error.file == str(bad) and error.line is not None and error.column is not None
    assert f"{bad}:{error.line}:{error.column}" in stderr or f"[{bad}:{error.line}:{error.column}]" in stderr


def test_unsolvable_is_a_no_plan_error_with_code_11(planner_cli, tmp_path):
    text = "(define (problem p) (:domain switch) (:init) (:goal (on)))"
    with pytest.raises(is2l.NoPlanError) as caught:
        is2l.plan(is2l.Problem.from_string(text, domain=DOMAIN))
    (tmp_path / "domain.pddl").write_text(DOMAIN)
    (tmp_path / "p.pddl").write_text(text)
    _, code, _ = planner_cli("plan", tmp_path / "p.pddl")
    assert caught.value.code == code == 11 and caught.value.outcome == "unsolvable"


def test_unsupported_and_config_errors():
    durative = """(define (domain d) (:requirements :durative-actions) (:predicates (on))
      (:durative-action a :parameters () :duration (= ?duration 1)
        :condition (at start (on)) :effect (at end (on))))"""
    with pytest.raises(is2l.UnsupportedError) as caught:
        is2l.Domain.from_string(durative)
    assert caught.value.code == 34 and caught.value.line is not None
    problem = is2l.Problem.load(ROOT / "domains" / "blocksworld" / "p01.pddl")
    with pytest.raises(is2l.ConfigError) as caught:
        is2l.plan(problem, optimal=True, heuristic="ff")
    assert caught.value.code == 36 and "admissible" in str(caught.value)
    with pytest.raises(is2l.ConfigError):
        is2l.plan(problem, search="nonsense")


def test_a_missing_file_is_named(tmp_path):
    with pytest.raises(is2l.InputError) as caught:
        is2l.Problem.load(tmp_path / "nowhere.pddl")
    assert caught.value.code == 31 and caught.value.file == str(tmp_path / "nowhere.pddl")
    assert caught.value.line is None
