//! The README's tutorial ("Your own skill from your own recordings") runs as written: the bash
//! block after its `<!-- tutorial: ... -->` marker, in a copy of `docs/tutorial/`, with the built
//! `planner` first on the PATH.

use std::path::Path;
use std::process::Command;

fn tutorial_block(readme: &str) -> String {
    let after = readme.split("<!-- tutorial:").nth(1).expect("the README has the tutorial marker");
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

#[test]
fn the_readme_tutorial_runs_as_written() {
    if Command::new("python3").arg("--version").output().is_err() {
        // The tutorial's recorder is a Python script; CI has python3 (its schema checks need it).
        eprintln!("skipped: no python3 on this machine");
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).expect("README");
    let script = tutorial_block(&readme);
    let dir = tempfile::tempdir().expect("tempdir");
    copy_dir(&root.join("docs/tutorial"), dir.path());
    for generated in ["cup/demos", "cup/.cache"] {
        assert!(!dir.path().join(generated).exists(), "{generated} is committed: remove it");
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
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the tutorial failed:\n{script}\n--- stdout\n{stdout}\n--- stderr\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("reference `cup`"), "{stdout}");
    assert!(stdout.contains("grasped: 20/20 succeeded"), "{stdout}");
    assert!(stdout.contains("goal reached: (holding mug)"), "{stdout}");
}
