//! The demonstrations shipped in `domains/*/demos/` are exactly what `domains/regenerate-demos.sh`
//! produces: every `demo ...` line of the script is re-run through the library and compared byte
//! for byte with the files, and every shipped file is accounted for.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use sim::{DemoSkill, Scene, demo_file_name, demonstrate_from};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// One `demo SKILL --scene FILE -n K --seed S [--first-index N] -o DIR` line of the script.
#[derive(Debug)]
struct Call {
    skill: String,
    scene: PathBuf,
    count: usize,
    first: usize,
    seed: u64,
    output: PathBuf,
}

fn calls() -> Vec<Call> {
    let script = std::fs::read_to_string(root().join("domains/regenerate-demos.sh")).unwrap();
    script
        .lines()
        .filter_map(|line| line.strip_prefix("demo "))
        .map(|args| {
            let words: Vec<&str> = args.split_whitespace().collect();
            let optional = |name: &str| words.iter().position(|w| *w == name).map(|i| words[i + 1]);
            let flag = |name: &str| optional(name).unwrap();
            Call {
                skill: words[0].to_owned(),
                scene: root().join(flag("--scene")),
                count: flag("-n").parse().unwrap(),
                first: optional("--first-index").map_or(0, |n| n.parse().unwrap()),
                seed: flag("--seed").parse().unwrap(),
                output: root().join(flag("-o")),
            }
        })
        .collect()
}

#[test]
fn every_shipped_demo_regenerates_byte_for_byte() {
    let calls = calls();
    assert!(calls.len() >= 11, "the script lists the kitchen and maze skills");
    let mut expected_files = BTreeSet::new();
    for call in &calls {
        let scene = Scene::from_yaml_file(&call.scene).unwrap();
        let skill = DemoSkill::parse(&call.skill).unwrap();
        let recordings =
            demonstrate_from(&scene, skill, call.first, call.count, call.seed).unwrap();
        for (i, recording) in (call.first..).zip(&recordings) {
            let path = call.output.join(demo_file_name(skill, i));
            let shipped = std::fs::read(&path).unwrap_or_else(|e| {
                panic!("{}: {e}; run domains/regenerate-demos.sh", path.display())
            });
            let fresh = recording.demonstration.to_mcap_bytes().unwrap();
            assert!(
                shipped == fresh,
                "{} differs from what the teacher records now",
                path.display()
            );
            expected_files.insert(path.canonicalize().unwrap());
        }
    }
    // No stale files beside them (a README beside the skill folders says how they were made).
    for dir in ["domains/kitchen/demos", "domains/maze/demos"] {
        for skill_dir in std::fs::read_dir(root().join(dir)).unwrap() {
            let skill_dir = skill_dir.unwrap().path();
            if !skill_dir.is_dir() {
                continue;
            }
            for file in std::fs::read_dir(skill_dir).unwrap() {
                let path = file.unwrap().path().canonicalize().unwrap();
                assert!(
                    expected_files.contains(&path),
                    "{} is not made by the script",
                    path.display()
                );
            }
        }
    }
}
