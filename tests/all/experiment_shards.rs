//! `planner experiment --shard K/N` and `planner experiment merge` (issue 27): the shards of an
//! experiment are its runs, each exactly once with its own seed, and their merge prints what the
//! unsharded experiment prints; shards that cannot be, or files that do not merge, are refused.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use serde_json::Value;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

/// `planner experiment ARGS`: its exit code and stdout.
fn experiment(args: &[&str]) -> (Option<i32>, String) {
    let out = planner().arg("experiment").args(args).output().expect("run");
    let stdout = String::from_utf8(out.stdout).expect("UTF-8");
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "planner experiment {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.code(), stdout)
}

/// Writes the --json of `planner experiment ARGS` to `dir/name` and returns its path.
fn shard_file(dir: &Path, name: &str, args: &[&str]) -> PathBuf {
    let (_, json) = experiment(&[args, &["--json"]].concat());
    let path = dir.join(name);
    std::fs::write(&path, json).expect("a writable temporary folder");
    path
}

fn merge(files: &[&Path], json: bool) -> (Option<i32>, String) {
    let mut args: Vec<&str> = vec!["merge"];
    args.extend(files.iter().map(|f| f.to_str().expect("a UTF-8 path")));
    if json {
        args.push("--json");
    }
    experiment(&args)
}

#[test]
fn three_shards_are_the_unsharded_experiment_run_for_run_and_merge_into_its_table() {
    // Two problems of three runs each (runs 0-2 and 3-5), each with its own perturbations:
    // shard 1/3 holds runs 0 and 3, one of each problem.
    let runs = ["perturbation-tests", "--runs", "3", "--seed", "1"];
    let (code, whole) = experiment(&[&runs[..], &["--json"]].concat());
    let whole: Value = serde_json::from_str(&whole).expect("JSON");
    let dir = tempfile::tempdir().expect("a temporary folder");
    let files: Vec<PathBuf> = (1..=3)
        .map(|k| {
            let shard = format!("{k}/3");
            shard_file(
                dir.path(),
                &format!("shard{k}.json"),
                &[&runs[..], &["--shard", &shard]].concat(),
            )
        })
        .collect();
    // Every run once, with its number, problem and seed; its report is the unsharded run's,
    // whole (a report holds no wall-clock time, only simulated time, so nothing is left out).
    let mut seen = Vec::new();
    for (k, file) in files.iter().enumerate() {
        let shard: Value =
            serde_json::from_str(&std::fs::read_to_string(file).expect("read")).expect("JSON");
        assert_eq!(shard["shard"], serde_json::json!({ "k": k + 1, "n": 3 }));
        let records = shard["runs"].as_array().expect("runs");
        assert_eq!(records.len(), 2, "shard {}/3 holds two of the six runs", k + 1);
        for record in records {
            let run = record["run"].as_u64().expect("run") as usize;
            assert_eq!(run % 3, k, "run {run} in shard {}/3", k + 1);
            let (p, i) = (run / 3, run % 3);
            let summary = &whole[p];
            assert_eq!(record["problem"], summary["name"]);
            assert_eq!(record["seed"], 1 + i as u64);
            assert_eq!(record["report"], summary["reports"][i], "run {run}");
            seen.push(run);
        }
    }
    seen.sort_unstable();
    assert_eq!(seen, [0, 1, 2, 3, 4, 5]);
    // The merge, in any order of files, prints the unsharded JSON and table, and exits alike.
    let paths: Vec<&Path> = files.iter().rev().map(PathBuf::as_path).collect();
    let (merged_code, merged) = merge(&paths, true);
    assert_eq!(serde_json::from_str::<Value>(&merged).expect("JSON"), whole);
    assert_eq!(merged_code, code);
    let (_, table) = experiment(&runs);
    assert_eq!(merge(&paths, false).1, table);
    assert!(table.contains("all 2 problems:"), "{table}");
}

/// Runs `planner ARGS`, asserts its exit code, and returns its stderr as one line (miette wraps
/// long messages and draws a frame beside them).
fn refused(args: &[&std::ffi::OsStr], code: i32) -> String {
    let out = planner().args(args).output().expect("run");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(code), "planner {args:?}: {stderr}");
    stderr
        .split_whitespace()
        .filter(|w| !["×", "│", "╰─▶"].contains(w))
        .collect::<Vec<_>>()
        .join(" ")
}

fn os<'a>(args: &[&'a str]) -> Vec<&'a std::ffi::OsStr> {
    args.iter().map(|a| std::ffi::OsStr::new(*a)).collect()
}

#[test]
fn shards_that_cannot_be_exit_36_and_files_that_do_not_merge_exit_31() {
    let maze = ["experiment", "maze1", "--runs", "2", "--seed", "1"];
    let sharded = |extra: &[&'static str]| os(&[&maze[..], extra].concat());
    for (shard, says) in [
        ("0/3", "shard 0/3: K counts from 1 to N"),
        ("3/2", "shard 3/2: K counts from 1 to N"),
        ("1/0", "N counts the shards, at least 1"),
        ("3/3", "--shard 3/3: the experiment makes 2 runs, so the shards beyond 2 hold none"),
    ] {
        let stderr = refused(&sharded(&["--shard", shard]), 36);
        assert!(stderr.contains(says), "{stderr}");
    }
    // Text that is no shard is a malformed command line, as any flag's.
    let stderr = refused(&sharded(&["--shard", "one/3"]), 2);
    assert!(stderr.contains("expected K/N"), "{stderr}");
    // The live view of a run another shard makes; refused before the server listens.
    let stderr =
        refused(&sharded(&["--shard", "1/2", "--live", "127.0.0.1:0", "--live-run", "1"]), 36);
    assert!(stderr.contains("run 1 is in shard 2/2, not in --shard 1/2"), "{stderr}");

    let dir = tempfile::tempdir().expect("a temporary folder");
    let file =
        |name: &str, extra: &[&str]| shard_file(dir.path(), name, &[&maze[1..], extra].concat());
    let first = file("first.json", &["--shard", "1/2"]);
    let second = file("second.json", &["--shard", "2/2"]);
    assert_eq!(merge(&[&first, &second], false).0, Some(0));
    // A shard's own table says which shard it is.
    let (_, table) = experiment(&[&maze[1..], &["--shard", "2/2"]].concat());
    assert!(
        table.starts_with("shard 2/2 of maze1: 1 of the experiment's 2 runs (run 1);"),
        "{table}"
    );
    let merge_refused = |files: &[&Path], says: &str| {
        let mut args = os(&["experiment", "merge"]);
        args.extend(files.iter().map(|f| f.as_os_str()));
        let stderr = refused(&args, 31);
        assert!(stderr.contains(says), "{stderr}");
    };
    merge_refused(&[&first], "1 of the experiment's 2 runs in no file: runs 1 (of shard 2/2)");
    merge_refused(&[&first, &second, &first], "run 0 is in both");
    let other_seed = shard_file(
        dir.path(),
        "other.json",
        &[&maze[1..4], &["--seed", "2", "--shard", "2/2"]].concat(),
    );
    merge_refused(&[&first, &other_seed], "shards of different experiments: seed `2` against `1`");
    let three = file("three.json", &["--shard", "2/3"]);
    merge_refused(&[&first, &three], "shard count `3` against `2`");
    // Not JSON: the file, line and column where it stops being.
    let text = std::fs::read_to_string(&second).expect("read");
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, text.replacen("\"runs\":", "\"runs\" ", 1)).expect("write");
    let line = 1 + text[..text.find("\"runs\":").expect("runs")].matches('\n').count();
    merge_refused(&[&first, &bad], &format!("bad.json:{line}:"));
    // The unsharded experiment's JSON is not a shard's.
    let whole = dir.path().join("whole.json");
    std::fs::write(&whole, experiment(&[&maze[1..], &["--json"]].concat()).1).expect("write");
    merge_refused(&[&whole], "whole.json:1:1: not the --json of `planner experiment --shard K/N`");
}
