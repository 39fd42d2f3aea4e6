//! Perturbation schedules fire when and where they say, and every perturbation is reported.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use nalgebra::{Vector2, Vector3};
use sim::{
    Scene, World,
    command::Command,
    event::Event,
    object::{ObjectId, Support},
    perturbation::{
        Perturbation, Placement, RandomPerturbations, SCHEDULE_NAMES, Schedule, Trigger,
    },
};

fn kitchen() -> Scene {
    Scene::from_yaml_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../domains/kitchen/scene.yaml"))
        .unwrap()
}

fn id(scene: &Scene, name: &str) -> ObjectId {
    scene.object_id(name).unwrap()
}

fn perturbations(events: &[Event]) -> Vec<Perturbation> {
    events
        .iter()
        .filter_map(|e| match e {
            Event::Perturbed { perturbation } => Some(*perturbation),
            _ => None,
        })
        .collect()
}

/// A closed-loop "skill": heads for the live position of `target`'s centre (plus `offset`),
/// closing the gripper on arrival when `grasp`; returns the step at which each perturbation fired.
fn head_for(
    world: &mut World,
    target: ObjectId,
    offset: Vector3<f64>,
    grasp: bool,
    max_steps: usize,
) -> Vec<(u64, Perturbation)> {
    let mut fired = Vec::new();
    for _ in 0..max_steps {
        let goal = world.object(target).centre() + offset;
        let d = goal - world.end_effector().position();
        let openness = if grasp && d.norm() < 0.003 {
            0.0
        } else {
            world.end_effector().openness().max(if grasp { 100.0 } else { 0.0 })
        };
        let events = world.step(&Command::new(d, openness)).to_vec();
        for p in perturbations(&events) {
            fired.push((world.steps(), p));
        }
        if grasp && world.end_effector().attached() == Some(target) {
            break;
        }
    }
    fired
}

#[test]
fn a_time_trigger_fires_on_its_step_once() {
    let scene = kitchen();
    let mut world = World::new(&scene, 1);
    let stove4 = id(&scene, "stove4");
    let mut s = Schedule::new();
    s.push(Trigger::At { time: 0.5 }, Perturbation::SwitchStove { stove: stove4, lit: true });
    world.set_schedule(s);
    let mut fired_at = Vec::new();
    for _ in 0..100 {
        let t = world.time();
        let events = world.step(&Command::hold(100.0)).to_vec();
        if !perturbations(&events).is_empty() {
            fired_at.push(t);
            assert!(events.contains(&Event::StoveSwitched { stove: stove4, lit: true }));
        }
    }
    assert_eq!(fired_at.len(), 1);
    assert!((fired_at[0] - 0.5).abs() < 1e-9, "fired at {}", fired_at[0]);
    assert!(world.object(stove4).is_lit());
    assert_eq!(world.perturbations_fired(), 1);
}

#[test]
fn a_phase_trigger_waits_for_its_phase_and_duration_and_entries_fire_in_order() {
    let scene = kitchen();
    let mut world = World::new(&scene, 2);
    let (croissant, stove3) = (id(&scene, "croissant"), id(&scene, "stove3"));
    let mut s = Schedule::new();
    s.push(
        Trigger::PhaseFor { phase: "grasp".into(), seconds: 1.0 },
        Perturbation::MoveObject { object: croissant, to: Placement::Onto(stove3) },
    );
    s.push(Trigger::At { time: 0.1 }, Perturbation::SetNoise { sigma: 0.0 });
    world.set_schedule(s);
    // Without the phase nothing fires, and the second entry waits for the first.
    for _ in 0..100 {
        assert!(world.step(&Command::hold(100.0)).is_empty());
    }
    world.set_phase(Some("release"));
    for _ in 0..100 {
        assert!(world.step(&Command::hold(100.0)).is_empty());
    }
    world.set_phase(Some("grasp"));
    let start = world.time();
    let mut fired = Vec::new();
    for _ in 0..100 {
        let t = world.time();
        let events = world.step(&Command::hold(100.0)).to_vec();
        fired.extend(perturbations(&events).into_iter().map(|p| (t - start, p)));
    }
    assert_eq!(fired.len(), 2);
    assert!((fired[0].0 - 1.0).abs() < 1e-9, "after 1 s of grasp: {}", fired[0].0);
    assert_eq!(fired[1].0, fired[0].0, "the overdue time trigger fires right after");
    assert_eq!(world.object(croissant).support(), Support::Object(stove3));
    let s3 = world.object(stove3);
    assert!(
        (world.object(croissant).position() - (s3.position() + Vector3::new(0.0, 0.0, 0.01)))
            .norm()
            < 1e-9
    );
    assert_eq!(world.position_noise(), 0.0);
}

#[test]
fn croissant_and_pan_moved_fires_during_the_grasp_and_the_release() {
    let scene = kitchen();
    let mut world = World::new(&scene, 3);
    let [croissant, pan, stove2, stove4] =
        ["croissant", "pan", "stove2", "stove4"].map(|n| id(&scene, n));
    let pan_start = scene.objects()[pan.index()].position();
    world.set_schedule(Schedule::named("croissant-and-pan-moved", &scene).unwrap());
    world.set_phase(Some("grasp"));
    let fired = head_for(&mut world, croissant, Vector3::zeros(), true, 2000);
    assert_eq!(fired.len(), 1, "{fired:?}");
    assert_eq!(
        fired[0].1,
        Perturbation::MoveObject { object: croissant, to: Placement::Onto(stove2) }
    );
    assert_eq!(world.end_effector().attached(), Some(croissant), "the grasp adapted and held it");
    // Lift, then release into the pan: the pan is moved away on the way.
    for _ in 0..30 {
        world.step(&Command::new(Vector3::new(0.0, 0.0, 0.01), 0.0));
    }
    world.set_phase(Some("release"));
    let fired = head_for(&mut world, pan, Vector3::new(0.0, 0.0, 0.06), false, 2000);
    assert_eq!(fired.len(), 1, "{fired:?}");
    assert_eq!(
        fired[0].1,
        Perturbation::MoveObject { object: pan, to: Placement::Shift(Vector2::new(-0.05, 0.03)) }
    );
    assert_eq!(world.object(pan).support(), Support::Object(stove4), "still on its lit stove");
    let slid = world.object(pan).position() - pan_start;
    assert!((slid - Vector3::new(-0.05, 0.03, 0.0)).norm() < 1e-9, "{slid:?}");
    let events = world.step(&Command::hold(100.0)).to_vec();
    let more: Vec<Event> =
        (0..10).flat_map(|_| world.step(&Command::hold(100.0)).to_vec()).collect();
    assert!(
        events
            .iter()
            .chain(&more)
            .any(|e| *e == Event::Released { object: croissant, onto: Support::Object(pan) })
    );
}

#[test]
fn displaced_and_moved_twice_moves_the_croissant_twice_and_the_arm_three_times() {
    let scene = kitchen();
    let mut world = World::new(&scene, 4);
    let [croissant, stove2, stove3] = ["croissant", "stove2", "stove3"].map(|n| id(&scene, n));
    world.set_schedule(Schedule::named("displaced-and-moved-twice", &scene).unwrap());
    world.set_phase(Some("grasp"));
    let fired = head_for(&mut world, croissant, Vector3::zeros(), true, 5000);
    let moves: Vec<_> =
        fired.iter().filter(|(_, p)| matches!(p, Perturbation::MoveObject { .. })).collect();
    let pushes =
        fired.iter().filter(|(_, p)| matches!(p, Perturbation::DisplaceEndEffector { .. })).count();
    assert_eq!(moves.len(), 2);
    assert_eq!(
        moves[0].1,
        Perturbation::MoveObject { object: croissant, to: Placement::Onto(stove3) }
    );
    assert_eq!(
        moves[1].1,
        Perturbation::MoveObject { object: croissant, to: Placement::Onto(stove2) }
    );
    assert_eq!(pushes, 3);
    assert_eq!(world.end_effector().attached(), Some(croissant), "grasped in the end (on stove 2)");
    // In order; the second move and the push that follows may fire in one step, since the
    // croissant lands within the push's 15 cm of the hand.
    assert!(fired.windows(2).all(|w| w[0].0 <= w[1].0), "in order");
}

#[test]
fn near_triggers_fire_within_their_distance_only() {
    let scene = kitchen();
    let mut world = World::new(&scene, 5);
    let button = id(&scene, "button");
    let mut s = Schedule::new();
    s.push(
        Trigger::Near { object: button, within: 0.08, phase: None },
        Perturbation::DisplaceEndEffector { by: Vector3::new(0.0, 0.1, 0.1) },
    );
    world.set_schedule(s);
    let mut fired = Vec::new();
    for _ in 0..400 {
        let before = world.end_effector().position();
        let distance = (world.object(button).centre() - before).norm();
        let goal = world.object(button).centre() + Vector3::new(0.0, 0.0, 0.05);
        let events = world.step(&Command::new(goal - before, 100.0)).to_vec();
        if !perturbations(&events).is_empty() {
            fired.push(distance);
        }
    }
    assert_eq!(fired.len(), 1, "once");
    let step = world.robot().speed_limit * world.time_step();
    assert!(fired[0] <= 0.08 && fired[0] > 0.08 - step, "fired at {} m", fired[0]);
    assert_eq!(world.perturbations_fired(), 1);
}

#[test]
fn hold_keeps_the_end_effector_still_for_its_duration() {
    let scene = kitchen();
    let mut world = World::new(&scene, 6);
    world.apply(&Perturbation::HoldEndEffector { seconds: 1.0 });
    let p = world.end_effector().position();
    for _ in 0..50 {
        world.step(&Command::new(Vector3::new(0.01, 0.0, 0.0), 0.0));
        assert_eq!(world.end_effector().position(), p);
        assert_eq!(world.end_effector().openness(), 100.0);
    }
    world.step(&Command::new(Vector3::new(0.01, 0.0, 0.0), 0.0));
    assert!(world.end_effector().position().x > p.x);
}

#[test]
fn set_noise_changes_what_is_observed() {
    let scene = kitchen();
    let mut world = World::new(&scene, 7);
    let events = world.apply(&Perturbation::SetNoise { sigma: 0.0 }).to_vec();
    assert_eq!(perturbations(&events).len(), 1);
    let o = world.observe();
    assert_eq!(o.end_effector, world.end_effector().position());
    world.apply(&Perturbation::SetNoise { sigma: 0.01 });
    let spread: f64 = (0..200)
        .map(|_| (world.observe().end_effector - world.end_effector().position()).norm_squared())
        .sum::<f64>()
        / 200.0;
    assert!((spread.sqrt() - 0.01 * 3f64.sqrt()).abs() < 0.003, "rms {}", spread.sqrt());
}

#[test]
fn moving_a_held_object_takes_it_from_the_gripper_and_moving_a_container_carries_its_contents() {
    let scene = kitchen();
    let mut world = World::new(&scene, 8);
    let [croissant, dish, stove2] = ["croissant", "dish", "stove2"].map(|n| id(&scene, n));
    world.apply(&Perturbation::MoveObject { object: dish, to: Placement::Onto(stove2) });
    assert_eq!(world.object(dish).support(), Support::Object(stove2));
    assert!(world.rests_on(croissant, dish));
    assert_eq!(world.object(croissant).position().xy(), world.object(stove2).position().xy());
    world.apply(&Perturbation::MoveObject {
        object: croissant,
        to: Placement::At(Vector2::new(0.45, 0.1)),
    });
    assert_eq!(world.object(croissant).support(), Support::Table);
}

#[test]
fn schedules_read_from_yaml_with_errors_that_name_the_entry() {
    let scene = kitchen();
    let text = "perturbations:\n  - when: { phase: grasp, after: 1.0 }\n    do: { move: { object: croissant, onto: stove2 } }\n  - when: { near: pan, within: 0.1 }\n    do: { displace_end_effector: [0.1, 0.0, 0.05] }\n  - when: { at: 3 }\n    do: { hold_end_effector: 1.5 }\n  - when: { at: 4 }\n    do: { switch_stove: { stove: stove4, lit: true } }\n  - when: { at: 5 }\n    do: { set_noise: 0.004 }\n";
    let s = Schedule::from_yaml_str(text, "p.yaml", &scene).unwrap();
    assert_eq!(s.entries().len(), 5);
    assert_eq!(s.entries()[0].trigger, Trigger::PhaseFor { phase: "grasp".into(), seconds: 1.0 });
    assert_eq!(s.entries()[4].perturbation, Perturbation::SetNoise { sigma: 0.004 });
    let slid = Schedule::from_yaml_str(
        &text.replace("onto: stove2", "by: [0.02, -0.01]"),
        "p.yaml",
        &scene,
    )
    .unwrap();
    assert_eq!(
        slid.entries()[0].perturbation,
        Perturbation::MoveObject {
            object: id(&scene, "croissant"),
            to: Placement::Shift(Vector2::new(0.02, -0.01))
        }
    );
    let err =
        Schedule::from_yaml_str(&text.replace("onto: stove2", "onto: stove9"), "p.yaml", &scene)
            .unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.starts_with("p.yaml:2:") && msg.contains("stove9") && msg.contains("perturbation 1"),
        "{msg}"
    );
    let err = Schedule::from_yaml_str(
        &text.replace("{ at: 3 }", "{ at: 3, within: 1 }"),
        "p.yaml",
        &scene,
    )
    .unwrap_err();
    assert!(err.to_string().starts_with("p.yaml:6:"), "{err}");
    let err = Schedule::from_yaml_str(&text.replace("set_noise", "set_nose"), "p.yaml", &scene)
        .unwrap_err();
    assert!(err.to_string().starts_with("p.yaml:11:"), "{err}");
    let err =
        Schedule::from_yaml_str(&text.replace("stove: stove4", "stove: pan"), "p.yaml", &scene)
            .unwrap_err();
    assert!(err.to_string().contains("not a stove"), "{err}");
}

#[test]
fn named_and_random_schedules() {
    let scene = kitchen();
    for name in SCHEDULE_NAMES {
        assert!(!Schedule::named(name, &scene).unwrap().is_empty());
    }
    let err = Schedule::named("earthquake", &scene).unwrap_err().to_string();
    assert!(err.contains("croissant-and-pan-moved"), "{err}");
    let spec = RandomPerturbations { count: 6, ..RandomPerturbations::default() };
    let a = Schedule::random(&scene, 9, &spec);
    assert_eq!(a, Schedule::random(&scene, 9, &spec));
    assert_ne!(a, Schedule::random(&scene, 10, &spec));
    assert_eq!(a.entries().len(), 6);
    let times: Vec<f64> = a
        .entries()
        .iter()
        .map(|e| match e.trigger {
            Trigger::At { time } => time,
            _ => panic!("time triggers without a phase"),
        })
        .collect();
    assert!(
        times.windows(2).all(|w| w[0] <= w[1]) && times.iter().all(|t| (0.5..=5.0).contains(t))
    );
    // All of them fire, each reported.
    let mut world = World::new(&scene, 9);
    world.set_schedule(a);
    let reported: usize =
        (0..300).map(|_| perturbations(world.step(&Command::hold(100.0))).len()).sum();
    assert_eq!(reported, 6);
}
