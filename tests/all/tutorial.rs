//! The README's tutorials run as written: "Your own skill from your own recordings" (the bash
//! block after its `<!-- tutorial: ... -->` marker) and "Teach a skill in the simulator" (after
//! `<!-- teaching tutorial: ... -->`), each in a copy of `docs/tutorial/`, with the built
//! `planner` first on the PATH.

use std::path::Path;
use std::process::Command;

fn tutorial_block(readme: &str, marker: &str) -> String {
    let after = readme.split(marker).nth(1).expect("the README has the tutorial marker");
    let block = after.split("```bash\n").nth(1).expect("a bash block follows the marker");
    block.split("```").next().expect("the block ends").to_owned()
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("create");
    for entry in std::fs::read_dir(from).expect("read_dir") {
        let path = entry.expect("entry").path();
        let target = to.join(path.file_name().expect("a name"));
        if path.is_dir() {
            copy_dir(&path, &target);
        } else {
            std::fs::copy(&path, &target).expect("copy");
        }
    }
}

/// Runs the README's bash block after `marker` in a fresh copy of `docs/tutorial/`; its stdout.
fn run_tutorial(marker: &str) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).expect("README");
    let script = tutorial_block(&readme, marker);
    let dir = tempfile::tempdir().expect("tempdir");
    copy_dir(&root.join("docs/tutorial"), dir.path());
    for generated in ["cup/demos", "cup/.cache", "place/.cache"] {
        assert!(!dir.path().join(generated).exists(), "{generated} is committed: remove it");
    }
    for skill in ["take", "place"] {
        let demos = dir.path().join("place/demos").join(skill);
        let files = std::fs::read_dir(&demos).expect("the skill's folder").count();
        assert_eq!(files, 1, "{} holds only teach.yaml: remove the rest", demos.display());
    }
    let planner = assert_cmd::cargo::cargo_bin("planner");
    let bin = planner.parent().expect("the binary's folder");
    let path = std::env::join_paths(
        std::iter::once(bin.to_path_buf())
            .chain(std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default())),
    )
    .expect("PATH");
    let out = Command::new("bash")
        .args(["-euo", "pipefail", "-c", &script])
        .current_dir(dir.path())
        .env("PATH", path)
        .output()
        .expect("bash");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "the tutorial failed:\n{script}\n--- stdout\n{stdout}\n--- stderr\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

#[test]
fn the_readme_tutorial_runs_as_written() {
    if Command::new("python3").arg("--version").output().is_err() {
        // The tutorial's recorder is a Python script; CI has python3 (its schema checks need it).
        eprintln!("skipped: no python3 on this machine");
        return;
    }
    let stdout = run_tutorial("<!-- tutorial:");
    assert!(stdout.contains("reference `cup`"), "{stdout}");
    assert!(stdout.contains("grasped: 20/20 succeeded"), "{stdout}");
    assert!(stdout.contains("goal reached: (holding mug)"), "{stdout}");
}

#[test]
fn the_readme_teaching_tutorial_runs_as_written() {
    let stdout = run_tutorial("<!-- teaching tutorial:");
    assert!(stdout.contains("place-7.mcap"), "{stdout}");
    assert!(stdout.contains("goal reached: (on-burner croissant stove)"), "{stdout}");
    assert!(stdout.contains("full task: 20/20"), "{stdout}");
}
