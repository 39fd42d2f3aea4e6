//! Fuzzing every reader a user's file reaches, on stable Rust: proptest mutates a seed corpus of
//! the shipped files (byte flips, insertions, deletions, repeated and cut spans) and each reader
//! must answer with a value or an error, never a panic. An abort (a huge allocation) would end the
//! test binary, which fails the run just as loudly.
//!
//! CI runs `FUZZ_CASES` (default 200) mutants per reader. The longer run, which also prints each
//! reader's executions per second:
//!
//! ```text
//! FUZZ_CASES=20000 cargo test --release -p planner-cli --test all fuzz_inputs -- --nocapture
//! ```

use std::path::{Path, PathBuf};
use std::time::Instant;

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, TestRunner};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn read(path: &str) -> Vec<u8> {
    std::fs::read(repo(path)).expect("a shipped seed file")
}

/// One edit of a mutant.
#[derive(Debug, Clone)]
enum Edit {
    Flip {
        at: usize,
        bit: u8,
    },
    Insert {
        at: usize,
        byte: u8,
    },
    Delete {
        at: usize,
        len: usize,
    },
    Repeat {
        at: usize,
        len: usize,
        times: usize,
    },
    Truncate {
        at: usize,
    },
    /// A byte PDDL, YAML, CSV and JSON give meaning to.
    Punctuate {
        at: usize,
        which: usize,
    },
}

const PUNCTUATION: &[u8] = b"()[]{}:;,#-?\"'\n\t 0.e9";

fn edit() -> impl Strategy<Value = Edit> {
    let at = any::<usize>();
    prop_oneof![
        (at, 0u8..8).prop_map(|(at, bit)| Edit::Flip { at, bit }),
        (at, any::<u8>()).prop_map(|(at, byte)| Edit::Insert { at, byte }),
        (at, 1usize..64).prop_map(|(at, len)| Edit::Delete { at, len }),
        (at, 1usize..64, 1usize..64).prop_map(|(at, len, times)| Edit::Repeat { at, len, times }),
        at.prop_map(|at| Edit::Truncate { at }),
        (at, 0..PUNCTUATION.len()).prop_map(|(at, which)| Edit::Punctuate { at, which }),
    ]
}

fn mutate(seed: &[u8], edits: &[Edit]) -> Vec<u8> {
    let mut out = seed.to_vec();
    for e in edits {
        let n = out.len().max(1);
        match *e {
            Edit::Flip { at, bit } => {
                if let Some(b) = out.get_mut(at % n) {
                    *b ^= 1 << bit;
                }
            }
            Edit::Insert { at, byte } => out.insert((at % (n + 1)).min(out.len()), byte),
            Edit::Delete { at, len } => {
                let start = (at % n).min(out.len());
                let end = (start + len).min(out.len());
                out.drain(start..end);
            }
            Edit::Repeat { at, len, times } => {
                let start = (at % n).min(out.len());
                let end = (start + len).min(out.len());
                let span = out[start..end].to_vec();
                for _ in 0..times {
                    out.splice(end..end, span.iter().copied());
                }
            }
            Edit::Truncate { at } => out.truncate(at % n),
            Edit::Punctuate { at, which } => {
                let at = (at % (n + 1)).min(out.len());
                out.insert(at, PUNCTUATION[which]);
            }
        }
    }
    out
}

/// Runs `reader` on mutants of `seeds`; a panic fails the test with the shrunk mutant.
fn fuzz(name: &str, seeds: &[Vec<u8>], reader: impl Fn(&[u8])) {
    let cases = std::env::var("FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(200);
    let config = Config {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..Config::default()
    };
    let mut runner = TestRunner::new(config);
    let strategy = (0..seeds.len(), proptest::collection::vec(edit(), 1..8));
    let start = Instant::now();
    let result = runner.run(&strategy, |(seed, edits)| {
        reader(&mutate(&seeds[seed], &edits));
        Ok(())
    });
    let seconds = start.elapsed().as_secs_f64();
    println!("fuzz {name}: {cases} mutants, {:.0} executions/s", f64::from(cases) / seconds);
    if let Err(e) = result {
        panic!("{name}: {e}");
    }
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn the_pddl_reader_never_panics() {
    let seeds = [
        read("domains/kitchen/domain.pddl"),
        read("domains/kitchen/heat_croissant.pddl"),
        read("domains/maze/domain.pddl"),
    ];
    fuzz("pddl", &seeds, |bytes| {
        let _ = planner::parse::parse_pddl(&planner::error::Source::new("fuzz.pddl", text(bytes)));
    });
}

#[test]
fn the_yaml_domain_reader_never_panics() {
    let seeds = [read("domains/kitchen/domain.yaml"), read("domains/kitchen/heat_croissant.yaml")];
    fuzz("yaml-domain", &seeds, |bytes| {
        let _ = planner::yaml::parse_yaml(&planner::error::Source::new("fuzz.yaml", text(bytes)));
    });
}

#[test]
fn the_plan_reader_never_panics() {
    let seeds =
        [b"(press-on button stove4)\n(grasp croissant dish)\n; cost = 2 (unit cost)\n".to_vec()];
    fuzz("plan", &seeds, |bytes| {
        let _ =
            planner::validate::parse_plan(&planner::error::Source::new("fuzz.plan", text(bytes)));
    });
}

#[test]
fn the_scene_and_schedule_readers_never_panic() {
    let scene = sim::Scene::from_yaml_file(repo("domains/kitchen/scene.yaml")).expect("scene");
    fuzz("scene", &[read("domains/kitchen/scene.yaml")], |bytes| {
        let _ = sim::Scene::from_yaml_str(&text(bytes), "fuzz.scene.yaml");
    });
    let schedule = b"perturbations:\n  - when: { phase: grasp, after: 1.0 }\n    do: { move: { object: croissant, onto: stove2 } }\n  - when: { at: 3.0 }\n    do: { displace_end_effector: [0.10, 0.0, 0.05] }\n".to_vec();
    fuzz("schedule", &[schedule], |bytes| {
        let _ = sim::perturbation::Schedule::from_yaml_str(&text(bytes), "fuzz.yaml", &scene);
    });
}

#[test]
fn the_bindings_and_perception_readers_never_panic() {
    let domain = planner::load::load_domain(&repo("domains/kitchen/domain.pddl")).expect("domain");
    let signature = executor::binding::Signature::of(&domain);
    fuzz("skills.yaml", &[read("domains/kitchen/skills.yaml")], |bytes| {
        let _ = executor::binding::BindingSet::from_yaml(
            &text(bytes),
            Path::new("skills.yaml"),
            &signature,
        );
    });
    fuzz("perception.yaml", &[read("domains/kitchen/perception.yaml")], |bytes| {
        let _ = executor::perception::PerceptionConfig::from_yaml(
            &text(bytes),
            Path::new("perception.yaml"),
        );
    });
}

#[test]
fn the_demonstration_readers_never_panic() {
    let mcap = read("domains/kitchen/demos/grasp/grasp-0.mcap");
    fuzz("mcap-demo", std::slice::from_ref(&mcap), |bytes| {
        let _ = skills::Demonstration::from_mcap_bytes(bytes, Path::new("fuzz.mcap"));
    });
    let demo = skills::Demonstration::from_mcap_bytes(&mcap, Path::new("grasp-0.mcap"))
        .expect("a shipped demo");
    let mut csv =
        String::from("# effect: from-dish\nt,ee_x,ee_y,ee_z,openness,target_x,target_y,target_z\n");
    for s in demo.samples.iter().take(40) {
        let (e, o) = (s.end_effector, s.objects.values().next().copied().unwrap_or_default());
        csv.push_str(&format!(
            "{},{},{},{},{},{},{},{}\n",
            s.t, e.x, e.y, e.z, s.openness, o.x, o.y, o.z
        ));
    }
    fuzz("csv-demo", &[csv.into_bytes()], |bytes| {
        let _ = skills::Demonstration::from_csv_str(&text(bytes), Path::new("fuzz.csv"), None);
    });
}

#[test]
fn the_skill_file_reader_never_panics() {
    let demos = skills::synthetic::grasp_demos(3, 1);
    let config = skills::SkillConfig::builder("croissant").states(["grasped"]).build().expect("ok");
    let skill = skills::Skill::learn(&demos, &config).expect("learns");
    let json = skill.to_json().expect("serialises");
    fuzz("skill-file", &[json.into_bytes()], |bytes| {
        let _ = skills::Skill::from_json(&text(bytes), Path::new("fuzz.skill.json"));
    });
}
