//! The evaluation's point model replays what the demonstrations did to the world: a release's
//! state switch and a push's carried object (synthetic demonstrations).

use crate::common;

use common::*;
use nalgebra::Vector3;
use skills::{
    Skill, SkillConfig,
    demo_event::DemoEvent,
    evaluation::{EvalConfig, evaluate},
    rollout::{Disturbance, RolloutConfig, RolloutEnd, RolloutExecution, rollout},
};

fn release_skill() -> Skill {
    let demos = release_demos(4, 21);
    let config = SkillConfig::builder("pan").states(["grasped"]).build().expect("config");
    Skill::learn(&demos, &config).expect("learn")
}

/// The synthetic pushes, each ending with a 3 cm back-off from the object (as the simulator's
/// teacher does): a push that ends in contact has its end relation at the contact, where the
/// skill's clamp to the end relation shortens every push to nothing.
fn push_skill() -> Skill {
    let mut demos = push_demos(5, 4);
    for demo in &mut demos {
        let last = demo.samples.last().cloned().expect("samples");
        for i in 1..=10 {
            let mut s = last.clone();
            s.t = last.t + 0.05 * i as f64;
            s.end_effector.x -= 0.03 * f64::from(i) / 10.0;
            demo.samples.push(s);
        }
    }
    let config = SkillConfig::builder("croissant").states(["grasped"]).build().expect("config");
    Skill::learn(&demos, &config).expect("learn")
}

/// A rollout from the demonstration's start states and openness, replaying its events.
fn replaying(demo: &skills::skill::DemoSummary) -> RolloutConfig {
    RolloutConfig {
        states: demo.start_states.clone(),
        openness: demo.start_openness,
        events: demo.events.clone(),
        ..RolloutConfig::default()
    }
}

fn rate(skill: &Skill, replay: bool) -> (f64, skills::evaluation::EvalReport) {
    let config = EvalConfig { starts: 60, seed: 5, replay, ..EvalConfig::default() };
    let report = evaluate(skill, &config).expect("evaluate").remove(0);
    (report.success_rate, report)
}

#[test]
fn a_release_records_where_its_state_switched() {
    let skill = release_skill();
    for demo in skill.demos() {
        let [DemoEvent::States { relation, states, .. }] = demo.events.as_slice() else {
            panic!("{}: {:?}", demo.origin, demo.events);
        };
        assert!((relation - RELEASE).norm() < 1e-9, "{relation:?}");
        assert_eq!(states.get("grasped").map(String::as_str), Some("false"));
        // The croissant is not the reference: nothing is carried.
        assert_eq!(demo.start_states.get("grasped").map(String::as_str), Some("true"));
    }
}

#[test]
fn a_release_succeeds_once_its_state_switch_is_replayed() {
    let skill = release_skill();
    let (replayed, report) = rate(&skill, true);
    assert!(replayed >= 0.95, "{report:?}");
    assert_eq!(report.events_missed, 0, "{report:?}");
    // Held at grasped = true, the skill only knows the way down: it never backs off.
    let (fixed, report) = rate(&skill, false);
    assert!(fixed <= 0.5, "{report:?}");
}

#[test]
fn a_release_rollout_switches_the_state_at_the_demonstrated_relation() {
    let skill = release_skill();
    let demo = &skill.demos()[0];
    let config = replaying(demo);
    let start = demo.relation_path[0] + PAN;
    let report = rollout(&skill, start, PAN, "released", &config).expect("rollout");
    assert!(report.succeeded(), "{:?}", report.end);
    assert_eq!(report.events_fired, 1);
    // The switch is the effect: the rollout ends where it fired, at the release point, as an
    // executor stops once it observes the release (the demonstration's lift is not required).
    let last = *report.relation_path().last().expect("path");
    assert!((last - RELEASE).norm() <= config.switch_tolerance, "{last:?}");
    assert!(report.final_error > config.tolerance, "{}", report.final_error);
    assert_eq!(report.carried, Vector3::zeros());
}

#[test]
fn a_push_records_its_carried_object() {
    let skill = push_skill();
    for demo in skill.demos() {
        let [DemoEvent::CarryStart { relation, pushed }, DemoEvent::CarryEnd { displacement }] =
            demo.events.as_slice()
        else {
            panic!("{}: {:?}", demo.origin, demo.events);
        };
        assert!(*pushed, "the object lay ahead of the end-effector");
        assert!((relation - Vector3::new(-0.05, 0.0, -0.04)).norm() < 0.01, "{relation:?}");
        assert!((displacement - Vector3::new(0.15, 0.0, 0.0)).norm() < 1e-9, "{displacement:?}");
    }
}

#[test]
fn a_push_moves_the_object_as_demonstrated() {
    let skill = push_skill();
    // Starts within ±10 cm of a contact 6 cm from the object's centre: some pass beside or
    // through the object and never touch it (51 of these 60 succeed; 73% at seed 0).
    let (replayed, report) = rate(&skill, true);
    assert!(replayed >= 0.75, "{report:?}");
    assert!(report.object_error.median <= 0.015, "{report:?}");
    // Held fixed, the object is never pushed: success would only mean touching it (the
    // demonstration ends in contact), and nothing is measured of the push.
    let (_, report) = rate(&skill, false);
    assert!(report.object_error.median.is_nan(), "{report:?}");

    // From each demonstrated start, whether or not the push gets there: the object moves only
    // forwards along the demonstrated push, only while the end-effector is at the contact, and
    // as far as demonstrated in the rollouts that succeed; and most succeed (4 of the 5: a
    // push that slips off the object's face and comes back in from the side moves it no
    // further than the end-effector moves, instead of throwing it past the demonstrated end).
    let mut succeeded = 0;
    for demo in skill.demos() {
        let config = RolloutConfig {
            states: demo.start_states.clone(),
            events: demo.events.clone(),
            ..RolloutConfig::default()
        };
        let start = demo.relation_path[0] + OBJECT;
        let report = rollout(&skill, start, OBJECT, "pushed_far", &config).expect("rollout");
        let moved = report.reference.last().copied().expect("path") - OBJECT;
        assert!((moved - report.carried).norm() < 1e-12, "{moved:?} {:?}", report.carried);
        if report.succeeded() {
            assert!((moved - Vector3::new(0.15, 0.0, 0.0)).norm() <= 0.02, "{moved:?}");
            succeeded += 1;
        }
        for (pair, path) in report.reference.windows(2).zip(report.path.windows(2)) {
            let step = pair[1] - pair[0];
            assert!(step.x >= 0.0 && step.y == 0.0 && step.z == 0.0, "{step:?}");
            if step.x > 0.0 {
                // At the face's contact across the push (within the switch tolerance), on the
                // object's near half before the move (at most one move past its centre after).
                let relation = path[1] - pair[1];
                let across = Vector3::new(0.0, relation.y, relation.z + 0.04);
                assert!(across.norm() <= 0.02 && relation.x <= 0.03, "{relation:?}");
            }
        }
    }
    assert!(succeeded >= 4, "{succeeded} of 5 demonstrated starts");
}

#[test]
fn a_grasped_object_is_carried_not_pushed() {
    let demos = grasp_demos(3, 3);
    let config = SkillConfig::builder("croissant").states(["grasped"]).build().expect("config");
    let skill = Skill::learn(&demos, &config).expect("learn");
    for demo in skill.demos() {
        let kinds: Vec<&str> = demo
            .events
            .iter()
            .map(|e| match e {
                DemoEvent::States { .. } => "states",
                DemoEvent::CarryStart { pushed: true, .. } => "push",
                DemoEvent::CarryStart { pushed: false, .. } => "carry",
                DemoEvent::CarryEnd { .. } => "end",
                _ => "other",
            })
            .collect();
        assert_eq!(kinds, ["states", "carry", "end"], "{}", demo.origin);
    }
}

/// A grasp's `grasped` switch and the attachment that follows it are one event: they take
/// hold only where the rollout reaches the demonstrated grasp (within the attach tolerance, a
/// gripper's grasp tolerance), never further above it.
#[test]
fn a_grasp_attaches_only_at_the_demonstrated_grasp() {
    let demos = grasp_demos(3, 3);
    let config = SkillConfig::builder("croissant").states(["grasped"]).build().expect("config");
    let skill = Skill::learn(&demos, &config).expect("learn");
    let (replayed, report) = rate(&skill, true);
    assert!(replayed >= 0.95, "{report:?}");
    let mut offsets = (0..40).map(|k| {
        let s = 0.02 * f64::from(k % 5) - 0.04;
        Vector3::new(s, -s, 0.5 * s)
    });
    for demo in skill.demos().iter().cycle().take(40) {
        let config = replaying(demo);
        let start = demo.relation_path[0] + OBJECT + offsets.next().expect("offset");
        let report = rollout(&skill, start, OBJECT, "grasped", &config).expect("rollout");
        // The switch comes with the attachment (never `grasped` with nothing held), and an
        // attachment is where the demonstrated grasp is: the effect is reached at once.
        assert_eq!(report.events_fired >= 1, report.events_fired >= 2, "{report:?}");
        if report.events_fired >= 2 {
            assert!(report.succeeded(), "{:?} {}", report.end, report.final_error);
            let [DemoEvent::States { .. }, DemoEvent::CarryStart { relation: at, .. }, ..] =
                demo.events.as_slice()
            else {
                panic!("{:?}", demo.events);
            };
            let relation =
                report.path.last().expect("path") - report.reference.last().expect("path");
            assert!((relation - at).norm() <= config.attach_tolerance, "{relation:?} vs {at:?}");
        }
    }
}

#[test]
fn bad_tolerances_are_refused() {
    let skill = push_skill();
    for config in [
        RolloutConfig { switch_tolerance: -0.01, ..RolloutConfig::default() },
        RolloutConfig { object_tolerance: f64::NAN, ..RolloutConfig::default() },
    ] {
        let err = rollout(&skill, START, OBJECT, "pushed_far", &config).expect_err("refused");
        assert!(err.to_string().contains("tolerance"), "{err}");
    }
}

/// A hand closed on the reference point itself (a fetch by its handle) has the relation within
/// noise of zero when the lift starts: the lift is a carry, whatever the sign of that noise.
#[test]
fn a_lift_with_the_hand_on_the_reference_point_is_carried_not_pushed() {
    let mut demos = grasp_demos(3, 3);
    // The object 1.1 cm higher throughout: the hand ends 1 mm below its reference point, so
    // −Δ points along the lift.
    for demo in &mut demos {
        for sample in &mut demo.samples {
            for position in sample.objects.values_mut() {
                position.z += 0.011;
            }
        }
    }
    let config = SkillConfig::builder("croissant").states(["grasped"]).build().expect("config");
    let skill = Skill::learn(&demos, &config).expect("learn");
    for demo in skill.demos() {
        let carries: Vec<bool> = demo
            .events
            .iter()
            .filter_map(|e| match e {
                DemoEvent::CarryStart { pushed, .. } => Some(*pushed),
                _ => None,
            })
            .collect();
        assert_eq!(carries, [false], "{}: {:?}", demo.origin, demo.events);
    }
}

/// Executed as the run executes, a rollout moves at most one cycle's step per inference; as the
/// paper executes, each inferred movement in full.
#[test]
fn per_cycle_rollouts_move_one_cycle_at_a_time() {
    let skill = release_skill();
    let demo = &skill.demos()[0];
    let base = replaying(demo);
    assert_eq!(base.execution, RolloutExecution::RUN);
    let start = demo.relation_path[0] + PAN;
    let per_cycle = rollout(&skill, start, PAN, "released", &base).expect("rollout");
    assert!(per_cycle.succeeded(), "{:?}", per_cycle.end);
    let steps: Vec<f64> = per_cycle.path.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
    assert!(steps.iter().all(|s| *s <= skills::rollout::RUN_MAX_STEP + 1e-12), "{steps:?}");
    let whole = RolloutConfig { execution: RolloutExecution::WholeMoves, max_moves: 60, ..base };
    let paper = rollout(&skill, start, PAN, "released", &whole).expect("rollout");
    assert!(paper.succeeded(), "{:?}", paper.end);
    for (w, m) in paper.path.windows(2).zip(&paper.moves) {
        assert!(((w[1] - w[0]) - m.displacement).norm() < 1e-12);
    }
    // The same distance in more, shorter inferences.
    assert!(per_cycle.moves.len() > paper.moves.len());
}

/// A per-cycle rollout that stops coming closer ends after its patience, as a run stalls.
#[test]
fn a_held_per_cycle_rollout_ends_without_progress() {
    let skill = release_skill();
    let demo = &skill.demos()[0];
    let config = RolloutConfig {
        execution: RolloutExecution::PerCycle {
            max_step: skills::rollout::RUN_MAX_STEP,
            patience: 25,
        },
        perturbations: vec![Disturbance::Hold { at: 3, steps: 1000 }],
        ..replaying(demo)
    };
    let start = demo.relation_path[0] + PAN;
    let report = rollout(&skill, start, PAN, "released", &config).expect("rollout");
    assert_eq!(report.end, RolloutEnd::NoProgress);
    // Three cycles of progress, then 25 held.
    assert!(report.moves.len() <= 3 + 25 + 1, "{}", report.moves.len());
}

/// A release switches `grasped` only where the skill opens the gripper, as the world does: a
/// skill learned from releases whose gripper never opened (it always commands closed) never
/// switches it when the demonstration's switch was made opening; recorded without the
/// openness (older skill files), the switch fires by proximity alone.
#[test]
fn a_state_switch_waits_for_the_gripper_as_the_demonstration_had_it() {
    let mut demos = release_demos(4, 21);
    for demo in &mut demos {
        for sample in &mut demo.samples {
            sample.openness = 0.0;
        }
    }
    let config = SkillConfig::builder("pan").states(["grasped"]).build().expect("config");
    let closed_skill = Skill::learn(&demos, &config).expect("learn");
    let opening = release_skill();
    let demo = &opening.demos()[0];
    let [DemoEvent::States { openness, .. }] = demo.events.as_slice() else {
        panic!("{:?}", demo.events);
    };
    assert!(openness.is_some_and(|o| o >= 50.0), "the demo opened: {openness:?}");
    let start = demo.relation_path[0] + PAN;
    let report = rollout(&closed_skill, start, PAN, "released", &replaying(demo)).expect("rollout");
    assert!(!report.succeeded(), "{:?}", report.end);
    assert_eq!(report.events_fired, 0);
    let mut events = demo.events.clone();
    if let [DemoEvent::States { openness, .. }] = events.as_mut_slice() {
        *openness = None;
    }
    let unknown = RolloutConfig { events, ..replaying(demo) };
    let report = rollout(&closed_skill, start, PAN, "released", &unknown).expect("rollout");
    assert_eq!(report.events_fired, 1, "{:?}", report.end);
}

/// Each augmented block takes the gripper command of the nearest waypoint within one grid
/// spacing: the release skill opens where the demonstrations opened, and not on the way there
/// (labelled by their own waypoint only, the approach's overlapping grids outvoted the release
/// point's and the skill never opened).
#[test]
fn a_release_skill_opens_where_the_demonstrations_opened_and_not_before() {
    let skill = release_skill();
    let observe = |relation: Vector3<f64>| skills::skill::SkillInput {
        end_effector: PAN + relation,
        reference: PAN,
        openness: 0.0,
        states: [("grasped".to_owned(), "true".to_owned())].into(),
    };
    let at_release = skill.next_movement(&observe(RELEASE), "released").expect("movement");
    assert!(at_release.openness >= 50.0, "{at_release:?}");
    let on_the_way = skill
        .next_movement(&observe(RELEASE + Vector3::new(-0.12, 0.0, 0.10)), "released")
        .expect("movement");
    assert!(on_the_way.openness < 50.0, "{on_the_way:?}");
}
