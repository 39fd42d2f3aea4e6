//! The demonstrations shipped in `domains/*/demos/` are exactly what `domains/regenerate-demos.sh`
//! produces: every `demo ...` line of the script is re-run through the library and compared byte
//! for byte with the files, and every shipped file is accounted for. A skill with a teaching
//! file (`--domain DIR` and `DIR/demos/SKILL/teach.yaml`) is performed from that file, as
//! `planner demo` does; the press skill's file was written to replace its built-in script, and
//! this test is what shows it records the same bytes.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use sim::{
    Scene,
    demonstrator::{DemoSkill, Teaching, demo_file_name, demonstrate_from, demonstrate_taught},
};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// One `demo SKILL (--scene FILE -o DIR | --domain DIR [--scene FILE]) -n K --seed S
/// [--first-index N]` line of the script.
#[derive(Debug)]
struct Call {
    skill: String,
    scene: PathBuf,
    count: usize,
    first: usize,
    seed: u64,
    output: PathBuf,
    teaching: Option<PathBuf>,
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
            let skill = words[0].to_owned();
            let domain = optional("--domain").map(|d| root().join(d));
            // `--scene` and `-o` override what `--domain` implies, as `planner demo` takes them.
            let scene = optional("--scene").map(|s| root().join(s));
            let output = optional("-o").map(|o| root().join(o));
            let (scene, output) = match &domain {
                Some(d) => (
                    scene.unwrap_or_else(|| d.join("scene.yaml")),
                    output.unwrap_or_else(|| d.join("demos").join(&skill)),
                ),
                None => (scene.unwrap(), output.unwrap()),
            };
            let teaching =
                Some(output.join("teach.yaml")).filter(|t| domain.is_some() && t.is_file());
            Call {
                skill,
                scene,
                count: flag("-n").parse().unwrap(),
                first: optional("--first-index").map_or(0, |n| n.parse().unwrap()),
                seed: flag("--seed").parse().unwrap(),
                output,
                teaching,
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
        let recordings = match &call.teaching {
            Some(file) => {
                expected_files.insert(file.canonicalize().unwrap());
                let teaching = Teaching::from_yaml_file(file, &call.skill, &scene).unwrap();
                demonstrate_taught(&scene, &teaching, call.first, call.count, call.seed).unwrap()
            }
            None => {
                let skill = DemoSkill::parse(&call.skill).unwrap();
                demonstrate_from(&scene, skill, call.first, call.count, call.seed).unwrap()
            }
        };
        for (i, recording) in (call.first..).zip(&recordings) {
            let path = call.output.join(demo_file_name(&call.skill, i));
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
