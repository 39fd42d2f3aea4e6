//! Skills learned from synthetic minimum-jerk demonstrations: closed-loop reproduction, robustness
//! to perturbed starts and a moved object, stalls, save/load, learned structure.

use crate::common;

use common::*;
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use skills::{
    Skill, SkillConfig,
    rollout::{RolloutConfig, rollout},
};

fn reach_skill() -> (Skill, Vec<skills::Demonstration>) {
    let demos = reach_demos(5, 7, "reached");
    let config = SkillConfig::builder("croissant").states(["grasped"]).build().expect("config");
    (Skill::learn(&demos, &config).expect("learn"), demos)
}

fn states() -> std::collections::BTreeMap<String, String> {
    [("grasped".to_owned(), "false".to_owned())].into_iter().collect()
}

/// The skill saved to a file in a fresh folder (kept while the second value lives) and read back.
fn saved_and_loaded(skill: &Skill) -> (Skill, tempfile::TempDir) {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("reach.skill.json");
    skill.save(&path).expect("save");
    (Skill::load(&path).expect("load"), dir)
}

/// The hand drawn at OBJECT plus an offset within `ranges` on each axis, not grasping, open.
fn observed_near(rng: &mut ChaCha8Rng, ranges: [(f64, f64); 3]) -> skills::skill::SkillInput {
    let offset = Vector3::from_fn(|k, _| rng.random_range(ranges[k].0..ranges[k].1));
    skills::skill::SkillInput {
        end_effector: OBJECT + offset,
        reference: OBJECT,
        openness: 100.0,
        states: states(),
    }
}

#[test]
fn closed_loop_reproduces_the_demonstration() {
    let (skill, demos) = reach_skill();
    let config = RolloutConfig { states: states(), ..RolloutConfig::default() };
    let report = rollout(&skill, START, OBJECT, "reached", &config).expect("rollout");
    let demo_path = demos[0].end_effector_path();
    let rmse = rmse_to_polyline(&report.path, &demo_path);
    assert!(report.succeeded(), "{:?}", report.end);
    assert!(report.final_error <= 0.01);
    let fine_bin = skill.network(skills::network::NetworkKind::Fine).bins().distance_bin;
    assert!(rmse <= fine_bin, "rmse {rmse} > {fine_bin}");
}

#[test]
fn succeeds_from_perturbed_starts() {
    let (skill, _) = reach_skill();
    let config = RolloutConfig { states: states(), ..RolloutConfig::default() };
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut failures = Vec::new();
    for _ in 0..100 {
        let offset = Vector3::new(
            rng.random_range(-0.1..0.1),
            rng.random_range(-0.1..0.1),
            rng.random_range(-0.1..0.1),
        );
        let report = rollout(&skill, START + offset, OBJECT, "reached", &config).expect("rollout");
        if !report.succeeded() {
            failures.push((offset, report.end.clone(), report.final_error));
        }
    }
    assert!(failures.len() <= 1, "{} failures: {:?}", failures.len(), failures);
}

#[test]
fn adapts_when_the_object_moves_mid_run() {
    let (skill, _) = reach_skill();
    let by = Vector3::new(0.06, -0.05, 0.0);
    let config = RolloutConfig {
        states: states(),
        perturbations: vec![skills::rollout::Disturbance::MoveReference { at: 4, by }],
        ..RolloutConfig::default()
    };
    let report = rollout(&skill, START, OBJECT, "reached", &config).expect("rollout");
    assert!(report.succeeded(), "{:?}", report.end);
    let end = report.path.last().copied().expect("path");
    // It ends at the object's new place, not the old one.
    assert!((end - (OBJECT + by + END)).norm() <= 0.01);
    assert!((end - (OBJECT + END)).norm() > 0.05);
}

#[test]
fn recovers_from_a_displaced_or_held_end_effector() {
    let (skill, _) = reach_skill();
    for perturbation in [
        skills::rollout::Disturbance::DisplaceEndEffector {
            at: 3,
            by: Vector3::new(0.0, 0.08, -0.05),
        },
        skills::rollout::Disturbance::Hold { at: 2, steps: 5 },
    ] {
        let config = RolloutConfig {
            states: states(),
            perturbations: vec![perturbation],
            ..RolloutConfig::default()
        };
        let report = rollout(&skill, START, OBJECT, "reached", &config).expect("rollout");
        assert!(report.succeeded(), "{perturbation:?}: {:?}", report.end);
    }
}

#[test]
fn an_unseen_high_level_state_stalls_with_its_reason() {
    let (skill, _) = reach_skill();
    let mut observation = skills::skill::SkillInput {
        end_effector: START,
        reference: OBJECT,
        openness: 100.0,
        states: [("grasped".to_owned(), "true".to_owned())].into_iter().collect(),
    };
    let stall = skill.next_movement(&observation, "reached").expect_err("grasped=true unseen");
    assert_eq!(
        stall,
        skills::skill::Stall::UnseenState { state: "grasped".to_owned(), value: "true".to_owned() }
    );
    assert!(stall.to_string().contains("`grasped` = `true`"), "{stall}");
    observation.states.clear();
    let stall = skill.next_movement(&observation, "reached").expect_err("no state");
    assert_eq!(stall, skills::skill::Stall::MissingState { state: "grasped".to_owned() });
    observation.states = states();
    let stall = skill.next_movement(&observation, "pushed").expect_err("unknown effect");
    assert!(matches!(stall, skills::skill::Stall::UnknownEffect { .. }));
    // Far beyond anything demonstrated there is nothing to pool from.
    observation.end_effector = OBJECT + Vector3::new(0.3, 0.3, -0.3);
    let stall = skill.next_movement(&observation, "reached").expect_err("far away");
    assert!(matches!(stall, skills::skill::Stall::UnseenRelation { .. }), "{stall:?}");
}

#[test]
fn no_data_for_a_combination_of_states_stalls() {
    // Two effects, each demonstrated with a different value of `grasped`.
    let mut demos = reach_demos(2, 3, "reached");
    let mut held = reach_demos(2, 4, "carried");
    for demo in &mut held {
        for s in &mut demo.samples {
            s.states.insert("grasped".to_owned(), "true".to_owned());
        }
    }
    demos.extend(held);
    let config = SkillConfig::builder("croissant").states(["grasped"]).build().expect("config");
    let skill = Skill::learn(&demos, &config).expect("learn");
    assert_eq!(skill.effects(), ["carried", "reached"]);
    let observation = skills::skill::SkillInput {
        end_effector: START,
        reference: OBJECT,
        openness: 100.0,
        states: [("grasped".to_owned(), "true".to_owned())].into_iter().collect(),
    };
    assert!(skill.next_movement(&observation, "carried").is_ok());
    let stall = skill.next_movement(&observation, "reached").expect_err("never reached grasped");
    assert!(matches!(stall, skills::skill::Stall::NoDataForStates { .. }), "{stall:?}");
    assert!(stall.to_string().contains("grasped=true"), "{stall}");
}

#[test]
fn save_load_gives_identical_inference() {
    let (skill, demos) = reach_skill();
    let (loaded, _dir) = saved_and_loaded(&skill);
    assert_eq!(
        loaded.to_json().expect("json"),
        skill.to_json().expect("json"),
        "same file after a round trip"
    );
    loaded.check_demos(&demos).expect("same demos");
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..500 {
        let observation = observed_near(&mut rng, [(-0.4, 0.1), (-0.3, 0.3), (-0.1, 0.3)]);
        assert_eq!(
            skill.next_movement(&observation, "reached"),
            loaded.next_movement(&observation, "reached")
        );
    }
    // Learning is deterministic: the same demos give the same file.
    let (again, _) = reach_skill();
    assert_eq!(again.to_json().expect("json"), skill.to_json().expect("json"));
}

#[test]
fn skill_file_errors_are_clear() {
    let (skill, demos) = reach_skill();
    let dir = tempfile::tempdir().expect("tempdir");
    let json = skill.to_json().expect("json");
    let path = dir.path().join("v1.json");
    let current = format!("\"format_version\": {}", skills::skill_file::SKILL_FORMAT_VERSION);
    std::fs::write(&path, json.replacen(&current, "\"format_version\": 1", 1)).expect("write");
    let err = Skill::load(&path).expect_err("version 1");
    assert!(
        matches!(
            err,
            skills::Error::SkillVersion {
                found: 1,
                expected: skills::skill_file::SKILL_FORMAT_VERSION,
                ..
            }
        ),
        "{err}"
    );
    assert!(err.to_string().contains("v1.json"), "{err}");

    let path = dir.path().join("cut.json");
    std::fs::write(&path, &json[..json.len() / 2]).expect("write");
    let err = Skill::load(&path).expect_err("truncated");
    let skills::Error::SkillFileJson { source, .. } = &err else { panic!("{err}") };
    assert!(source.to_string().contains("line"), "{source}");
    assert!(err.to_string().contains("cut.json"), "{err}");

    let mut other = demos.clone();
    other[0].samples[3].end_effector.x += 0.001;
    let err = skill.check_demos(&other).expect_err("hash mismatch");
    assert!(matches!(err, skills::Error::DemoHashMismatch { .. }), "{err}");
    assert!(skill.check_demos(&demos[..4]).is_err());
}

#[test]
fn learning_refuses_a_demo_without_the_reference_object() {
    let demos = reach_demos(2, 1, "reached");
    let config = SkillConfig::builder("pan").build().expect("config");
    let err = Skill::learn(&demos, &config).expect_err("no pan");
    assert!(matches!(err, skills::Error::MissingObject { .. }), "{err}");
    assert!(err.to_string().contains("`pan`"), "{err}");
    let config = SkillConfig::builder("croissant").states(["temperature"]).build().expect("config");
    let err = Skill::learn(&demos, &config).expect_err("no temperature");
    assert!(err.to_string().contains("`temperature`"), "{err}");
    assert!(SkillConfig::builder("croissant").coarse(1, 0.4).build().is_err());
    assert!(Skill::learn(&[], &SkillConfig::builder("croissant").build().expect("c")).is_err());
}

#[test]
fn the_demonstrated_move_can_be_counted_more() {
    let demos = reach_demos(3, 7, "reached");
    let base = SkillConfig::builder("croissant").states(["grasped"]);
    let plain = Skill::learn(&demos, &base.clone().build().expect("config")).expect("learn");
    let weighted =
        Skill::learn(&demos, &base.demo_move_weight(3).build().expect("config")).expect("learn");
    let fine = skills::network::NetworkKind::Fine;
    let extra = weighted.network(fine).block_count() - plain.network(fine).block_count();
    // 3 demos × 9 waypoints with a successor × 3.
    assert_eq!(extra, 3 * 9 * 3);
    let config = RolloutConfig { states: states(), ..RolloutConfig::default() };
    let report = rollout(&weighted, START, OBJECT, "reached", &config).expect("rollout");
    assert!(report.succeeded(), "{:?}", report.end);
}

/// The three neighbour rules of the ablation (issue 26) on observations all around the object:
/// the default answers a seen configuration from its own counts and marks pooled answers; `None`
/// answers only where the demonstrations were (or the other network is asked); the paper's rule
/// answers wherever a bin within one on each side has data, and a saved skill gives the same.
#[test]
fn the_three_neighbour_rules_answer_as_documented_and_visits_say_what_was_seen() {
    use skills::fallback::Fallback;
    let (skill, _) = reach_skill();
    let (loaded, _dir) = saved_and_loaded(&skill);
    let mut rng = ChaCha8Rng::seed_from_u64(26);
    let (mut seen, mut paper_only, mut differ) = (0, 0, 0);
    for _ in 0..2000 {
        let observation = observed_near(&mut rng, [(-0.45, 0.2), (-0.4, 0.4), (-0.1, 0.4)]);
        let visit = skill.visit(&observation, "reached").expect("the states have data");
        let default = skill.next_movement_with(&observation, "reached", Fallback::Default);
        let none = skill.next_movement_with(&observation, "reached", Fallback::None);
        let paper = skill.next_movement_with(&observation, "reached", Fallback::Paper);
        assert_eq!(paper, loaded.next_movement_with(&observation, "reached", Fallback::Paper));
        if let Ok(m) = &default {
            assert_eq!(m.seen, visit.seen);
            if visit.seen {
                assert!(m.fallback.is_none() && !m.switched, "a seen configuration answers itself");
                assert_eq!(none.as_ref().ok(), Some(m), "without pooling, the same answer");
            }
        }
        if let Ok(m) = &none {
            assert!(m.fallback.is_none());
            assert!(m.seen || m.switched, "only visited configurations answer");
        }
        if let Ok(m) = &paper {
            assert!(m.fallback.is_none_or(|r| r == 1), "never wider than one bin");
            assert_eq!(m.fallback.is_none() && !m.switched, visit.seen);
        }
        seen += usize::from(visit.seen);
        paper_only += usize::from(paper.is_ok() && none.is_err());
        differ += usize::from(
            visit.seen
                && paper.as_ref().ok().map(|m| m.bins) != default.as_ref().ok().map(|m| m.bins),
        );
    }
    // Not vacuous: some observations were seen, some were answered only by the ±1 mean, and
    // on some seen configurations the mean picks another move than the bin's own counts.
    assert!(seen > 50 && paper_only > 50 && differ > 0, "{seen} {paper_only} {differ}");
}

#[test]
fn a_cache_follows_from_the_same_demos_read_from_another_path() {
    let (skill, demos) = reach_skill();
    let (loaded, _dir) = saved_and_loaded(&skill);
    assert!(loaded.summaries_follow_from(&demos));
    // The same files reached by another spelling of their folder's path.
    let moved: Vec<_> = demos
        .iter()
        .map(|d| skills::Demonstration {
            origin: format!("/elsewhere/{}", d.origin()),
            ..d.clone()
        })
        .collect();
    assert!(loaded.summaries_follow_from(&moved));
    // What a demonstration holds still counts: one sample moved is another demonstration.
    let mut edited = demos.clone();
    edited[0].samples[1].end_effector.x += 1e-3;
    assert!(!loaded.summaries_follow_from(&edited));
}
