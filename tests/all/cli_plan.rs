//! `planner plan`: every exit code (0 plan, 11 unsolvable, 12 incomplete, 22 out of memory,
//! 23 out of time, 31 bad input, 34 unsupported, 36 bad flags), the IPC and JSON outputs, -o,
//! and goals with `or`, `exists` and `imply`.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use predicates::prelude::*;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

const KITCHEN_DOMAIN: &str = "domains/kitchen/domain.pddl";

/// A problem over the kitchen domain with this goal, in a temporary folder.
fn kitchen_problem(dir: &Path, goal: &str) -> PathBuf {
    let text = format!(
        "(define (problem p) (:domain kitchen)
           (:objects croissant - food dish pan - container stove1 stove4 - stove button - button)
           (:init (in croissant dish) (hand-empty) (on-stove dish stove1) (on-stove pan stove4)
                  (controls button stove4) (cookware pan))
           (:goal {goal}))"
    );
    let path = dir.join("p.pddl");
    std::fs::write(&path, text).expect("writes");
    path
}

#[test]
fn optimal_kitchen_plan_is_the_papers_seven_steps() {
    planner()
        .args(["plan", "--optimal"])
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .assert()
        .code(0)
        .stdout(predicate::eq(
            "(press-on button stove4)\n(grasp croissant dish)\n(release croissant pan stove4)\n\
             (heat croissant pan stove4)\n(grasp croissant pan)\n(release croissant dish stove1)\n\
             (press-off button stove4)\n; cost = 7 (unit cost)\n",
        ));
}

#[test]
fn json_output_has_the_documented_fields() {
    let out = planner()
        .args(["plan", "--json"])
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .assert()
        .code(0)
        .get_output()
        .stdout
        .clone();
    let json: serde_json::Value = serde_json::from_slice(&out).expect("JSON on stdout");
    assert_eq!(json["solved"], true);
    assert_eq!(json["cost"], 7);
    assert_eq!(json["plan"].as_array().map(Vec::len), Some(7));
    for key in ["expanded", "generated", "search_time_s", "total_time_s", "facts", "operators"] {
        assert!(json[key].is_number(), "{key} missing");
    }
}

#[test]
fn plan_to_a_file_validates_and_costs_are_general() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let plan = dir.path().join("plan.txt");
    let problem = repo("domains/transport/p02.pddl");
    planner()
        .args(["plan", "--stats", "-o"])
        .arg(&plan)
        .arg(&problem)
        .assert()
        .code(0)
        .stderr(predicate::str::contains("facts").and(predicate::str::contains("grounding")));
    let text = std::fs::read_to_string(&plan).expect("the plan file");
    assert!(text.contains("(general cost)"), "{text}");
    planner().arg("validate").arg(&problem).arg(&plan).assert().code(0);
}

#[test]
fn unsolvable_problem_exits_11() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    // Holding the croissant and an empty hand exclude each other: the search exhausts.
    let p = kitchen_problem(dir.path(), "(and (holding croissant) (hand-empty))");
    planner()
        .args(["plan", "--domain"])
        .arg(repo(KITCHEN_DOMAIN))
        .arg(&p)
        .assert()
        .code(11)
        .stderr(predicate::str::contains("unsolvable"));
    // A goal that is not even reachable when deletes are ignored: no button lights stove 1.
    let p = kitchen_problem(dir.path(), "(lit stove1)");
    for search in ["gbfs", "astar", "bfs"] {
        planner()
            .args(["plan", "--search", search, "--domain"])
            .arg(repo(KITCHEN_DOMAIN))
            .arg(&p)
            .assert()
            .code(11);
    }
}

#[test]
fn bound_below_the_optimal_cost_exits_12() {
    planner()
        .args(["plan", "--bound", "5"])
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .assert()
        .code(12);
}

#[test]
fn memory_bound_exits_22() {
    planner()
        .args(["plan", "--search", "bfs", "--memory-limit", "1"])
        .arg(repo("domains/logistics/p05.pddl"))
        .assert()
        .code(22)
        .stderr(predicate::str::contains("memory"));
}

#[test]
fn timeout_exits_23() {
    planner()
        .args(["plan", "--search", "bfs", "--timeout", "0.2"])
        .arg(repo("domains/logistics/p05.pddl"))
        .assert()
        .code(23)
        .stderr(predicate::str::contains("out of time"));
}

/// `n`³ ground actions (one action over three free parameters) in a temporary folder.
fn cube_problem(dir: &Path, n: usize) -> PathBuf {
    std::fs::write(
        dir.join("domain.pddl"),
        "(define (domain cube) (:requirements :typing) (:types obj)
           (:predicates (p ?x ?y ?z - obj))
           (:action a :parameters (?x ?y ?z - obj) :precondition (and) :effect (p ?x ?y ?z)))",
    )
    .expect("writes");
    let objects: Vec<String> = (0..n).map(|i| format!("o{i}")).collect();
    let path = dir.join("p.pddl");
    let problem = format!(
        "(define (problem c) (:domain cube) (:objects {} - obj) (:init) (:goal (p o0 o0 o0)))",
        objects.join(" ")
    );
    std::fs::write(&path, problem).expect("writes");
    path
}

#[test]
fn a_memory_bound_grounding_alone_passes_exits_22() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    planner()
        .args(["plan", "--memory-limit", "10"])
        .arg(cube_problem(dir.path(), 60))
        .assert()
        .code(22)
        .stderr(predicate::str::contains("grounding exceeded the memory bound of 10 MiB"));
}

#[test]
fn a_timeout_far_below_grounding_time_exits_23() {
    // A million ground actions take seconds; the bound is 10 ms.
    let dir = tempfile::tempdir().expect("a temporary folder");
    planner()
        .args(["plan", "--timeout", "0.01"])
        .arg(cube_problem(dir.path(), 100))
        .assert()
        .code(23)
        .stderr(predicate::str::contains("during grounding"));
}

#[test]
fn bad_input_exits_31() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let empty = dir.path().join("empty.pddl");
    std::fs::write(&empty, "").expect("writes");
    planner().args(["plan", "--domain"]).arg(repo(KITCHEN_DOMAIN)).arg(&empty).assert().code(31);
    let broken = dir.path().join("broken.pddl");
    std::fs::write(&broken, "(define (problem p) (:domain kitchen) (:init (hand-empty)")
        .expect("w");
    planner().args(["plan", "--domain"]).arg(repo(KITCHEN_DOMAIN)).arg(&broken).assert().code(31);
    planner().args(["plan"]).arg(dir.path().join("missing.pddl")).assert().code(31);
}

#[test]
fn an_error_far_along_a_ten_megabyte_line_exits_31_with_a_bounded_message() {
    // miette panicked on a caret past column 65,535 and echoed the whole line.
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("long.pddl");
    let pad = 10_000_000;
    std::fs::write(&path, format!("(define (domain d) (:predicates (p)){} @)", " ".repeat(pad)))
        .expect("writes");
    let out = planner().arg("plan").arg(&path).arg("--domain").arg(&path).assert().code(31);
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).into_owned();
    assert!(stderr.contains(&format!("long.pddl:1:{}", pad + 38)), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(stderr.len() < 4_000, "{} bytes on stderr", stderr.len());
}

#[test]
fn unsupported_requirement_exits_34() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let domain = dir.path().join("domain.pddl");
    std::fs::write(&domain, "(define (domain d)\n  (:requirements :strips :durative-actions))\n")
        .expect("writes");
    let problem = dir.path().join("p.pddl");
    std::fs::write(&problem, "(define (problem p) (:domain d) (:init) (:goal (and)))").expect("w");
    planner()
        .args(["plan", "--domain"])
        .arg(&domain)
        .arg(&problem)
        .assert()
        .code(34)
        .stderr(predicate::str::contains(":durative-actions"));
}

#[test]
fn disjunctive_and_existential_goals_plan_and_validate() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    // (goal, cheapest plan's length): one way to satisfy each goal is cheaper than the others.
    let goals = [
        ("(or (and (hot croissant) (in croissant dish)) (holding croissant))", 1),
        ("(exists (?c - container) (and (in croissant ?c) (not (= ?c dish))))", 3),
        ("(imply (in croissant dish) (lit stove4))", 1),
        ("(or (in croissant dish) (hot croissant))", 0),
    ];
    for (goal, steps) in goals {
        let problem = kitchen_problem(dir.path(), goal);
        for flags in [&[][..], &["--optimal"], &["--search", "bfs"]] {
            let plan = dir.path().join("plan.txt");
            planner()
                .args(["plan", "--domain"])
                .arg(repo(KITCHEN_DOMAIN))
                .arg(&problem)
                .args(flags)
                .arg("-o")
                .arg(&plan)
                .assert()
                .code(0);
            let text = std::fs::read_to_string(&plan).expect("the plan file");
            let lines = text.lines().filter(|l| l.starts_with('(')).count();
            if !flags.is_empty() {
                // Optimal and breadth-first plans are shortest (unit costs).
                assert_eq!(lines, steps, "{goal} {flags:?}:\n{text}");
            }
            assert!(!text.contains("goal"), "no artificial goal step: {text}");
            assert!(text.contains(&format!("; cost = {lines} (unit cost)")), "{text}");
            planner()
                .args(["validate", "--domain"])
                .arg(repo(KITCHEN_DOMAIN))
                .arg(&problem)
                .arg(&plan)
                .assert()
                .code(0);
        }
    }
}

#[test]
fn an_unreachable_disjunctive_goal_exits_11() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    // The dish never stands on stove4, and the button lights only stove4.
    let goal =
        "(or (on-stove dish stove4) (exists (?s - stove) (and (lit ?s) (not (= ?s stove4)))))";
    let problem = kitchen_problem(dir.path(), goal);
    planner().args(["plan", "--domain"]).arg(repo(KITCHEN_DOMAIN)).arg(&problem).assert().code(11);
}

#[test]
fn an_output_path_that_is_an_input_exits_36_and_leaves_it_intact() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let problem = kitchen_problem(dir.path(), "(hot croissant)");
    let domain = dir.path().join("domain.pddl");
    std::fs::copy(repo(KITCHEN_DOMAIN), &domain).expect("copies");
    let before = std::fs::read(&problem).expect("reads");
    // The problem itself, under another spelling of its path, and the domain found beside it.
    let same = dir.path().join(".").join("p.pddl");
    for output in [&problem, &same, &domain] {
        planner()
            .arg("plan")
            .arg(&problem)
            .arg("-o")
            .arg(output)
            .assert()
            .code(36)
            .stderr(predicate::str::contains("input file"));
    }
    assert_eq!(std::fs::read(&problem).expect("reads"), before);
    // Another path is written, and no temporary file is left beside it.
    let plan = dir.path().join("plan.txt");
    planner().arg("plan").arg(&problem).arg("-o").arg(&plan).assert().code(0);
    assert!(std::fs::read_to_string(&plan).expect("written").ends_with("(unit cost)\n"));
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .expect("lists")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.ends_with(".tmp")), "{names:?}");
}

#[test]
fn contradictory_flags_exit_36() {
    let problem = repo("domains/kitchen/heat_croissant.pddl");
    for flags in [
        &["--optimal", "--heuristic", "ff"][..],
        &["--optimal", "--search", "bfs"],
        &["--search", "bfs", "--heuristic", "hmax"],
        &["--timeout=-1"],
        &["--timeout", "nan"],
        &["--memory-limit", "0"],
    ] {
        planner().arg("plan").args(flags).arg(&problem).assert().code(36);
    }
}

/// The default search's type-based list is what gets a dead-end-heavy childsnack task planned in
/// a small memory bound; `--no-type-based` leaves it out of the alternation.
#[test]
fn no_type_based_leaves_the_exploration_list_out() {
    let problem = repo("domains/childsnack/p05.pddl");
    let with =
        planner().args(["plan", "--memory-limit", "16"]).arg(&problem).output().expect("runs");
    assert_eq!(with.status.code(), Some(0), "{}", String::from_utf8_lossy(&with.stderr));
    assert!(String::from_utf8_lossy(&with.stdout).contains("(serve"));
    planner()
        .args(["plan", "--memory-limit", "16", "--no-type-based"])
        .arg(&problem)
        .assert()
        .code(22);
}

/// `--optimal` defers LM-cut's evaluations by default; `--no-deferred-evaluation` evaluates each
/// successor when generated: the same optimal plan cost, more evaluations (`--json`'s counts).
#[test]
fn no_deferred_evaluation_evaluates_when_generated_with_the_same_cost() {
    let problem = repo("domains/logistics/p04.pddl");
    let run = |extra: &[&str]| {
        let out = planner()
            .args(["plan", "--optimal", "--json"])
            .args(extra)
            .arg(&problem)
            .output()
            .expect("runs");
        assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
        let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
        (report["cost"].as_u64(), report["evaluated"].as_u64().expect("evaluated"))
    };
    let (cost, deferred) = run(&[]);
    let (cost_eager, eager) = run(&["--no-deferred-evaluation"]);
    assert_eq!(cost, Some(38));
    assert_eq!(cost_eager, cost);
    assert!(deferred < eager, "{deferred} deferred, {eager} when generated");
}
