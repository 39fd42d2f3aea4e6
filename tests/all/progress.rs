//! Learning the skills of a first run shows progress on a terminal, and nothing when stderr is
//! not a terminal or under `--json`.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::Path;
use std::process::Command;

const PLANNER: &str = env!("CARGO_BIN_EXE_planner");

/// The kitchen folder without its skill cache, so that a run learns every skill.
fn uncached_kitchen(dir: &Path) -> std::path::PathBuf {
    let kitchen = dir.join("kitchen");
    let copied =
        Command::new("cp").arg("-r").arg("domains/kitchen").arg(&kitchen).status().unwrap();
    assert!(copied.success());
    let _ = std::fs::remove_dir_all(kitchen.join(".cache"));
    kitchen.join("heat_croissant.pddl")
}

#[test]
fn learning_on_a_first_run_is_quiet_off_a_terminal_and_under_json_and_shown_on_one() {
    const TEST: &str =
        "progress::learning_on_a_first_run_is_quiet_off_a_terminal_and_under_json_and_shown_on_one";
    let dir = tempfile::tempdir().unwrap();
    let problem = uncached_kitchen(dir.path());
    let cache = problem.parent().unwrap().join(".cache");
    for json in [true, false] {
        let _ = std::fs::remove_dir_all(&cache);
        let mut run = Command::new(PLANNER);
        run.arg("run").arg(&problem).args(["--max-time", "1"]);
        if json {
            run.arg("--json");
        }
        let out = run.output().unwrap();
        assert!(cache.join("grasp.skill.json").is_file(), "the run learned its skills");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("learning"), "--json {json}, stderr a pipe: {stderr}");
        assert!(!stderr.contains('\u{1b}'), "no terminal escapes into a pipe: {stderr}");
    }
    // On a terminal (script(1) gives the run one) the bar is drawn while skills are learned.
    let _ = std::fs::remove_dir_all(&cache);
    let command = format!("{PLANNER} run {} --max-time 1", problem.display());
    let Ok(out) = Command::new("script").args(["-qec", &command, "/dev/null"]).output() else {
        // The quiet half above ran; the terminal half needs script(1) (util-linux).
        crate::environment::cannot_run(TEST, "no script(1) to give the run a terminal");
        return;
    };
    crate::environment::ran(TEST);
    let screen = String::from_utf8_lossy(&out.stdout);
    assert!(screen.contains("learning"), "a bar on the terminal: {screen}");
}
