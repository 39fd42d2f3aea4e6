//! Every command stops on SIGINT (exit 130) and SIGTERM (exit 143), from inside its long library
//! work (grounding and search, skill learning and evaluation, the demonstrator), and leaves no
//! partial output. Each test sends the signal once the command is well into a long input and
//! fails, rather than hangs, if the command has not ended 20 s later (no test times the stop).

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Sends SIG`signal` (`INT`, `TERM`) to `child`.
pub(crate) fn send(child: &Child, signal: &str) {
    let sent = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(sent.success());
}

/// Waits for `child`; kills it and fails when it is still running after `seconds`.
pub(crate) fn wait_at_most(child: &mut Child, seconds: u64) -> ExitStatus {
    let deadline = Instant::now() + Duration::from_secs(seconds);
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status;
        }
        if Instant::now() >= deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("the command did not stop within {seconds} s of the signal");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The CPU time `pid` has used (user and system), from `/proc/PID/stat`.
fn cpu_time(pid: u32) -> Option<Duration> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // The fields after the parenthesised command name; utime and stime are the 12th and 13th.
    let fields: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    let ticks: u64 = fields.get(11)?.parse::<u64>().ok()? + fields.get(12)?.parse::<u64>().ok()?;
    // USER_HZ is 100 on Linux.
    Some(Duration::from_millis(ticks * 10))
}

/// Starts `planner ARGS`, sends SIG`signal` once the command has worked for `work` of CPU time
/// (at work, its handlers long installed; a quiet machine finishes sooner in wall time than a
/// loaded one, so no fixed wall-clock wait fits both), and returns its exit status and standard
/// error.
fn stop(args: &[&std::ffi::OsStr], work: Duration, signal: &str) -> (ExitStatus, String) {
    let mut child = Command::new(assert_cmd::cargo::cargo_bin("planner"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("planner starts");
    let work = work.min(Duration::from_millis(300));
    let deadline = Instant::now() + Duration::from_secs(60);
    while cpu_time(child.id()).is_some_and(|used| used < work) && Instant::now() < deadline {
        assert!(child.try_wait().unwrap().is_none(), "the command ended before the signal");
        std::thread::sleep(Duration::from_millis(10));
    }
    assert!(child.try_wait().unwrap().is_none(), "the command ended before the signal");
    send(&child, signal);
    let status = wait_at_most(&mut child, 20);
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut stderr).unwrap();
    (status, stderr)
}

fn os(s: &str) -> &std::ffi::OsStr {
    std::ffi::OsStr::new(s)
}

/// Every file under `dir` (recursively), hidden ones too.
fn files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(files(&path));
        } else {
            out.push(path);
        }
    }
    out
}

/// A blocksworld problem: `n` blocks on the table to be stacked into one tower.
fn tower(dir: &Path, n: usize) -> PathBuf {
    let blocks: Vec<String> = (1..=n).map(|i| format!("b{i}")).collect();
    let init: String = blocks.iter().map(|b| format!("(ontable {b}) (clear {b}) ")).collect();
    let goal: String = blocks.windows(2).map(|w| format!("(on {} {}) ", w[0], w[1])).collect();
    let text = format!(
        "(define (problem tower{n}) (:domain blocksworld) (:objects {})\n (:init (handempty) {init})\n (:goal (and {goal})))\n",
        blocks.join(" ")
    );
    let path = dir.join(format!("tower{n}.pddl"));
    std::fs::write(&path, text).unwrap();
    std::fs::copy(repo("domains/blocksworld/domain.pddl"), dir.join("domain.pddl")).unwrap();
    path
}

#[test]
fn plan_of_a_150_block_tower_stops_on_sigint_and_on_sigterm_and_writes_no_plan() {
    let dir = tempfile::tempdir().unwrap();
    let problem = tower(dir.path(), 150);
    let plan = dir.path().join("tower.plan");
    for (signal, code) in [("INT", 130), ("TERM", 143)] {
        let args = [os("plan"), problem.as_os_str(), os("--optimal"), os("-o"), plan.as_os_str()];
        let (status, stderr) = stop(&args, Duration::from_secs(2), signal);
        assert_eq!(status.code(), Some(code), "SIG{signal}: {stderr}");
        assert!(stderr.contains(&format!("SIG{signal}")), "{stderr}");
        assert!(!plan.exists());
    }
    let left: Vec<PathBuf> =
        files(dir.path()).into_iter().filter(|p| p.ends_with(".partial")).collect();
    assert!(left.is_empty(), "{left:?}");
}

#[test]
fn learn_domain_maze_stops_on_sigint_with_no_skill_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("skills");
    let maze = repo("domains/maze");
    let args = [os("learn"), os("--domain"), maze.as_os_str(), os("-o"), out.as_os_str()];
    let (status, stderr) = stop(&args, Duration::from_secs(2), "INT");
    assert_eq!(status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("stopped by SIGINT"), "{stderr}");
    // Skills learned before the signal are whole files; none is partial.
    if out.exists() {
        for file in files(&out) {
            let name = file.file_name().unwrap().to_string_lossy().into_owned();
            assert!(!name.ends_with(".partial"), "{name}");
            skills::Skill::load(&file).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }
}

#[test]
fn learn_demos_stops_on_sigterm_with_no_skill_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("push.skill.json");
    let demos = repo("domains/maze/demos/push-left");
    // Many waypoints: learning (the vicinities' augmentation) takes seconds.
    let mut args = vec![
        os("learn"),
        os("--fine-within"),
        os("auto"),
        os("--waypoints"),
        os("300"),
        os("--demos"),
    ];
    let demo_files: Vec<PathBuf> = std::fs::read_dir(&demos)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
        .collect();
    args.extend(demo_files.iter().map(|p| p.as_os_str()));
    args.extend([os("-o"), out.as_os_str()]);
    let (status, stderr) = stop(&args, Duration::from_secs(1), "TERM");
    assert_eq!(status.code(), Some(143), "{stderr}");
    assert!(stderr.contains("stopped by SIGTERM"), "{stderr}");
    assert!(files(dir.path()).is_empty(), "{:?}", files(dir.path()));
}

#[test]
fn demo_of_a_thousand_stops_on_sigint_with_only_complete_recordings() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("demos");
    let scene = repo("domains/kitchen/scene.yaml");
    let args = [
        os("demo"),
        os("grasp"),
        os("--scene"),
        scene.as_os_str(),
        os("-n"),
        os("1000"),
        os("-o"),
        out.as_os_str(),
    ];
    let (status, stderr) = stop(&args, Duration::from_secs(1), "INT");
    assert_eq!(status.code(), Some(130), "{stderr}");
    // Stopped while recording nothing is written; while writing, the files before the signal
    // are, each whole.
    let written = if out.exists() { files(&out) } else { Vec::new() };
    assert!(written.len() < 1000, "all 1000 were written");
    for file in written {
        skills::Demonstration::read_mcap(&file)
            .unwrap_or_else(|e| panic!("{} is not a whole recording: {e}", file.display()));
    }
}

/// A learned press skill in `dir`, for the evaluations.
fn press_skill(dir: &Path) -> PathBuf {
    let skill = dir.join("press.skill.json");
    let mut learn = assert_cmd::Command::cargo_bin("planner").unwrap();
    learn.arg("learn").arg("--demos");
    for i in 0..4 {
        learn.arg(repo(&format!("domains/kitchen/demos/press/press-{i}.mcap")));
    }
    learn.arg("-o").arg(&skill).assert().success();
    skill
}

#[test]
fn skill_eval_stops_on_sigint_and_sigterm() {
    let dir = tempfile::tempdir().unwrap();
    let skill = press_skill(dir.path());
    for (signal, code) in [("INT", 130), ("TERM", 143)] {
        let args = [os("skill"), os("eval"), skill.as_os_str(), os("--starts"), os("10000")];
        let (status, stderr) = stop(&args, Duration::from_secs(2), signal);
        assert_eq!(status.code(), Some(code), "{stderr}");
    }
}

#[test]
fn skill_eval_step_stops_on_sigint() {
    let problem = repo("domains/kitchen/heat_croissant.pddl");
    let args = [
        os("skill"),
        os("eval-step"),
        problem.as_os_str(),
        os("(press-on button stove4)"),
        os("--starts"),
        os("10000"),
    ];
    // The kitchen's skills may be learned first: the signal comes during learning or attempts.
    let (status, stderr) = stop(&args, Duration::from_secs(3), "INT");
    assert_eq!(status.code(), Some(130), "{stderr}");
}

/// A gripper problem with `balls` balls, all to be carried to room b.
pub(crate) fn gripper(dir: &Path, balls: usize) -> PathBuf {
    let names: Vec<String> = (1..=balls).map(|i| format!("ball{i}")).collect();
    let init: String = names.iter().map(|b| format!("(at {b} rooma) ")).collect();
    let goal: String = names.iter().map(|b| format!("(at {b} roomb) ")).collect();
    let text = format!(
        "(define (problem gripper{balls}) (:domain gripper)\n (:objects rooma roomb - room left right - gripper {} - ball)\n (:init (at-robby rooma) (free left) (free right) {init})\n (:goal (and {goal})))\n",
        names.join(" ")
    );
    let path = dir.join(format!("gripper{balls}.pddl"));
    std::fs::write(&path, text).unwrap();
    std::fs::copy(repo("domains/gripper/domain.pddl"), dir.join("domain.pddl")).unwrap();
    path
}

/// SIGTERM while `validate` and `convert` read 100,000 balls (seconds in the parser) ends them
/// with 143 and nothing written: their work runs on a thread the command abandons on a signal.
#[test]
fn validate_and_convert_of_a_large_problem_stop_on_sigterm() {
    let dir = tempfile::tempdir().unwrap();
    let problem = gripper(dir.path(), 100_000);
    let plan = dir.path().join("empty.plan");
    std::fs::write(&plan, "").unwrap();
    let out = dir.path().join("gripper.yaml");
    for (args, left) in [
        (vec![os("validate"), problem.as_os_str(), plan.as_os_str()], "no verdict"),
        (
            vec![os("convert"), problem.as_os_str(), os("-o"), out.as_os_str()],
            "nothing was written",
        ),
    ] {
        let (status, stderr) = stop(&args, Duration::from_millis(300), "TERM");
        assert_eq!(status.code(), Some(143), "{args:?}: {stderr}");
        assert!(stderr.contains(&format!("stopped by SIGTERM: {left}")), "{stderr}");
    }
    assert_eq!(files(dir.path()).len(), 3, "{:?}", files(dir.path()));
}

/// A goal quantified over three balls of 1,000 is a billion tuples for `validate` to check (it
/// ran past 30 s unstopped): SIGINT stops it inside plan checking, within the 20 s the test
/// allows, where a check between phases would wait for the whole billion.
#[test]
fn validate_stops_on_sigint_inside_plan_checking() {
    let dir = tempfile::tempdir().unwrap();
    let problem = gripper(dir.path(), 1000);
    let text = std::fs::read_to_string(&problem).unwrap();
    let (head, _) = text.split_once(" (:goal").unwrap();
    let forall = format!("{head} (:goal (forall (?a ?b ?c - ball) (at ?a rooma))))\n");
    std::fs::write(&problem, forall).unwrap();
    let plan = dir.path().join("empty.plan");
    std::fs::write(&plan, "").unwrap();
    let args = [os("validate"), problem.as_os_str(), plan.as_os_str()];
    let (status, stderr) = stop(&args, Duration::from_millis(300), "INT");
    assert_eq!(status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("stopped by SIGINT: no verdict"), "{stderr}");
}
