//! Speed of one inferred movement (`Skill::next_movement`): the coarse network, the fine one, and
//! the neighbour fallback (target median < 1 µs each). The peer figures (pyAgrum, pgmpy on the
//! same CPDs) come from `bench/skills/peer.sh`, which runs this bench in the same session.
//!
//! `cargo bench -p skills --bench inference`

use std::hint::black_box;
use std::sync::LazyLock;

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use skills::synthetic::{OBJECT, START, reach_demos};
use skills::{Skill, SkillConfig, network::NetworkKind, skill::SkillInput};

fn main() {
    divan::main();
}

struct Fixture {
    skill: Skill,
    coarse: Vec<SkillInput>,
    fine: Vec<SkillInput>,
    fallback: Vec<SkillInput>,
}

/// A skill learned from 5 synthetic reaches, and observations sorted by how they are answered.
static FIXTURE: LazyLock<Fixture> = LazyLock::new(|| {
    let demos = reach_demos(5, 7, "reached");
    let config = SkillConfig::builder("croissant").states(["grasped"]).build().expect("config");
    let skill = Skill::learn(&demos, &config).expect("learn");
    let states: std::collections::BTreeMap<String, String> =
        [("grasped".to_owned(), "false".to_owned())].into_iter().collect();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let (mut coarse, mut fine, mut fallback) = (Vec::new(), Vec::new(), Vec::new());
    while coarse.len() < 256 || fine.len() < 256 || fallback.len() < 256 {
        // Around the demonstrated path, from the start to the object.
        let s: f64 = rng.random_range(0.0..1.0);
        let jitter = Vector3::new(
            rng.random_range(-0.15..0.15),
            rng.random_range(-0.15..0.15),
            rng.random_range(-0.15..0.15),
        );
        let observation = SkillInput {
            end_effector: START + (OBJECT - START) * s + jitter,
            reference: OBJECT,
            openness: 100.0,
            states: states.clone(),
        };
        let Ok(m) = skill.next_movement(&observation, "reached") else { continue };
        let bucket = if m.fallback.is_some() || m.switched {
            &mut fallback
        } else if m.network == NetworkKind::Fine {
            &mut fine
        } else {
            &mut coarse
        };
        if bucket.len() < 256 {
            bucket.push(observation);
        }
    }
    export(&skill, &coarse, &fine, &fallback);
    Fixture { skill, coarse, fine, fallback }
});

/// For `bench/skills/peer.sh` and `bench/python/overhead.sh`: with `IS2L_BENCH_SKILL` set, the
/// benchmarked skill is saved there, and with `IS2L_BENCH_QUERIES` the benchmarked observations
/// and their parent configurations, so that the peers (and the Python package) answer the very
/// same queries on the very same CPDs.
fn export(skill: &Skill, coarse: &[SkillInput], fine: &[SkillInput], fallback: &[SkillInput]) {
    if let Ok(path) = std::env::var("IS2L_BENCH_SKILL") {
        skill.save(&path).expect("write the skill file for the peers");
    }
    let Ok(path) = std::env::var("IS2L_BENCH_QUERIES") else { return };
    let mut queries = Vec::new();
    for (bucket, observations) in [("coarse", coarse), ("fine", fine), ("fallback", fallback)] {
        for o in observations {
            let m = skill.next_movement(o, "reached").expect("answered when bucketed");
            let network = skill.network(m.network);
            let relation = network.bins().relation(&(o.end_effector - o.reference));
            queries.push(serde_json::json!({
                "bucket": bucket,
                "network": m.network,
                "evidence": {
                    "effect": 0,
                    "distance": relation[0],
                    "orientation": relation[1],
                    "inclination": relation[2],
                    "grasped": 0,
                },
                "rust_answer": [m.bins[0], m.bins[1], m.bins[2], u16::from(m.openness >= 50.0)],
                "fallback": m.fallback.is_some() || m.switched,
                // The observation itself, for callers that ask the skill as a user would
                // (`bench/python/overhead.py`, through the Python package).
                "end_effector": [o.end_effector.x, o.end_effector.y, o.end_effector.z],
                "reference": [o.reference.x, o.reference.y, o.reference.z],
                "openness": o.openness,
                "states": o.states,
            }));
        }
    }
    let text = serde_json::to_string_pretty(&queries).expect("queries serialise");
    std::fs::write(&path, text).expect("write the queries for the peers");
}

fn run(bencher: divan::Bencher, pick: fn(&Fixture) -> &[SkillInput]) {
    let fixture = &*FIXTURE;
    let observations = pick(fixture);
    let mut k = 0usize;
    bencher.bench_local(|| {
        k = (k + 1) % observations.len();
        black_box(fixture.skill.next_movement(black_box(&observations[k]), black_box("reached")))
    });
}

/// Far from the object: the coarse network, parent configuration seen.
#[divan::bench]
fn coarse(bencher: divan::Bencher) {
    run(bencher, |f| &f.coarse);
}

/// Within 10 cm of the object: the fine network, parent configuration seen.
#[divan::bench]
fn fine(bencher: divan::Bencher) {
    run(bencher, |f| &f.fine);
}

/// Unseen parent configurations answered by pooling neighbouring relation bins (or the other
/// network).
#[divan::bench]
fn fallback(bencher: divan::Bencher) {
    run(bencher, |f| &f.fallback);
}
