//! `planner skill eval-step PROBLEM STEP`: a skill evaluated in the problem's simulated world
//! with the run's action loop, from starts where the step's preconditions hold, and its errors.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use assert_cmd::Command;
use serde_json::Value;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

/// `planner skill eval-step PROBLEM STEP ARGS… --json`, which must exit 0.
fn eval_step(problem: &str, step: &str, args: &[&str]) -> Value {
    let output = planner()
        .args(["skill", "eval-step", problem, step, "--json"])
        .args(args)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "exit {:?}\n{}",
        output.status.code(),
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).unwrap()
}

#[test]
fn a_push_is_evaluated_from_starts_where_its_precondition_holds() {
    let args = ["--starts", "4", "--seed", "3"];
    let report = eval_step("domains/maze/maze1.pddl", "(push-far cylinder c0_4 c1_4)", &args);
    assert_eq!(report["starts"], 4);
    assert_eq!(report["skill"], "push-far");
    // ±10 cm around the demonstrated starts mostly leaves `ee-at-front` (5 cm clear, 1.5 cm
    // across): those draws are drawn again, not run.
    assert!(report["draws"].as_u64().unwrap() > 4 * 10, "{report}");
    // The world pushes the cylinder a whole cell and perception sees it centred there.
    assert_eq!(report["successes"], 4, "{report}");
    assert_eq!(report["outcomes"]["done"], 4, "{report}");
    // The same seed draws the same starts and gives the same figures.
    let again = eval_step("domains/maze/maze1.pddl", "(push-far cylinder c0_4 c1_4)", &args);
    assert_eq!(report, again);
}

#[test]
fn setup_steps_run_first_and_failures_are_counted() {
    let problem = "domains/kitchen/heat_croissant.pddl";
    // The release needs the stove lit and the croissant held.
    let setup = ["--after", "(press-on button stove4)", "--after", "(grasp croissant dish)"];
    let report = eval_step(
        problem,
        "(release croissant pan stove4)",
        &[&setup[..], &["--starts", "2"]].concat(),
    );
    assert_eq!(report["successes"], 2, "{report}");
    // Without the neighbour fallback the grasp stalls where the demonstrations have no data:
    // the evaluation reports it, it does not count it done.
    let report = eval_step(problem, "(grasp croissant dish)", &["--starts", "6", "--no-fallback"]);
    let outcomes = report["outcomes"].as_object().unwrap();
    let total: u64 = outcomes.values().map(|n| n.as_u64().unwrap()).sum();
    assert_eq!(total, 6, "{report}");
    assert!(report["successes"].as_u64().unwrap() < 6, "{report}");
    assert!(outcomes.get("stalled").is_some_and(|n| n.as_u64().unwrap() > 0), "{report}");
    // The ablation is of the evaluated step: its setup grasp runs with the fallback, so the
    // release after it is attempted rather than every draw's setup failing.
    let report = eval_step(
        problem,
        "(release croissant pan stove4)",
        &[&setup[..], &["--starts", "2", "--no-fallback"]].concat(),
    );
    // Without the fallback a grasp succeeds in about 1 of 20 attempts (above).
    assert!(report["setup_failures"].as_u64().unwrap() <= 2, "{report}");
    assert_eq!(report["starts"], 2, "{report}");
}

#[test]
fn steps_that_cannot_start_exit_36_naming_why() {
    let maze = "domains/maze/maze1.pddl";
    let cases: [(&[&str], &str); 9] = [
        // A wall between the cells: no start changes that.
        (&[maze, "(push-right cylinder c0_4 c0_3)"], "static preconditions do not hold"),
        // The croissant is not held in the scene: every draw fails, the bound ends it.
        (
            &["domains/kitchen/heat_croissant.pddl", "(release croissant pan stove4)"],
            "no start within 1000 draws",
        ),
        (&[maze, "(push-far (cylinder))"], "expected a plan step"),
        (
            &[maze, "(set-front cylinder)", "--after", "(fly cylinder)"],
            "the domain has no action `fly`",
        ),
        // Bound, but no operator of the task: what is wrong is named, not static preconditions.
        (
            &[maze, "(set-front cylinder)", "--after", "(set-back cylinder c0_4)"],
            "`set-back` takes 1 argument, not 2",
        ),
        (
            &[maze, "(set-front cylinder)", "--after", "(set-back sphere)"],
            "`sphere` is no object of the problem",
        ),
        (&[maze, "(push-far)"], "lacks its reference argument"),
        (&[maze, "(set-front cylinder)", "--starts", "0"], "--starts 0"),
        (&[maze, "(set-front cylinder)", "--spread", "2"], "--spread 2"),
    ];
    for (args, expected) in cases {
        let output = planner().args(["skill", "eval-step"]).args(args).output().unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(36), "{args:?}: {stderr}");
        // miette wraps long messages behind a `│` gutter.
        let flat: Vec<&str> = stderr.split_whitespace().filter(|w| *w != "│").collect();
        let flat = flat.join(" ");
        assert!(flat.contains(expected), "{args:?}: {stderr}");
    }
}
