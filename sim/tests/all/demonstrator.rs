//! The scripted teacher: every skill demonstrates in its scene, each demonstration achieves its
//! effect when replayed open-loop in the world, and the same seed gives the same bytes.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use nalgebra::Vector3;
use sim::{
    Scene, World,
    command::Command,
    demonstrator::{DemoSkill, Recording, TARGET, Teaching, demonstrate},
};
use skills::Demonstration;

fn scene(path: &str) -> Scene {
    Scene::from_yaml_file(format!("{}/../domains/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// Replays the recorded end-effector path and openness open-loop from the recording's initial
/// world (the demonstration read back from its MCAP bytes, as a learner would see it).
fn replay(recording: &Recording) -> (World, Demonstration) {
    let bytes = recording.demonstration.to_mcap_bytes().unwrap();
    let demo = Demonstration::from_mcap_bytes(&bytes, std::path::Path::new("replay.mcap")).unwrap();
    assert!(demo.samples == recording.demonstration.samples, "MCAP round trip");
    assert_eq!(demo.effect, recording.demonstration.effect);
    let mut world = recording.initial.clone();
    for pair in demo.samples.windows(2) {
        let d = pair[1].end_effector - pair[0].end_effector;
        world.step(&Command::new(d, pair[1].openness));
    }
    (world, demo)
}

fn kitchen_ids(world: &World) -> [sim::object::ObjectId; 4] {
    ["croissant", "dish", "pan", "stove4"].map(|n| world.object_id(n).unwrap())
}

#[test]
fn kitchen_skills_replay_open_loop_to_their_effects() {
    let kitchen = scene("kitchen/scene.yaml");
    for name in ["press", "grasp", "release"] {
        let recordings = if name == "press" {
            // Press is taught by its teaching file.
            let file =
                format!("{}/../domains/kitchen/demos/press/teach.yaml", env!("CARGO_MANIFEST_DIR"));
            let teaching = Teaching::from_yaml_file(file, name, &kitchen).unwrap();
            sim::demonstrator::demonstrate_taught(&kitchen, &teaching, 0, 4, 11).unwrap()
        } else {
            demonstrate(&kitchen, DemoSkill::parse(name).unwrap(), 4, 11).unwrap()
        };
        for (i, recording) in recordings.iter().enumerate() {
            let (world, demo) = replay(recording);
            let [croissant, dish, pan, stove4] = kitchen_ids(&world);
            let first = &demo.samples[0];
            assert!(first.objects.contains_key(TARGET));
            assert!(first.states.contains_key("grasped"));
            assert!(first.states.contains_key("temperature"));
            assert!(first.states.contains_key("stove"));
            match name {
                "press" => {
                    let before = recording.initial.object(stove4).is_lit();
                    let effect = if before { "switched-off" } else { "switched-on" };
                    assert_eq!(demo.effect, effect);
                    assert_ne!(world.object(stove4).is_lit(), before, "press {i} toggles stove4");
                    let last = &demo.samples.last().unwrap().states["stove"];
                    assert_eq!(last, if before { "off" } else { "on" });
                }
                "grasp" => {
                    assert_eq!(world.end_effector().attached(), Some(croissant), "grasp {i}");
                    let from = if i % 2 == 0 { "dish" } else { "pan" };
                    assert_eq!(demo.effect, format!("from-{from}"));
                    assert_eq!(demo.samples.last().unwrap().states["grasped"], "true");
                    assert_eq!(first.states["grasped"], "false");
                    let temperature = if from == "pan" { "hot" } else { "cold" };
                    assert_eq!(first.states["temperature"], temperature);
                }
                _ => {
                    let into = if i % 2 == 0 { pan } else { dish };
                    assert!(world.rests_on(croissant, into), "release {i}: {:?}", demo.effect);
                    assert_eq!(demo.effect, format!("into-{}", world.object(into).name()));
                    assert_eq!(first.states["grasped"], "true");
                    // The reference object is the receiving container.
                    let target = first.objects[TARGET];
                    let container = first.objects[world.object(into).name()];
                    assert_eq!(target, container);
                    // It lifted the food clear of the rims on the way.
                    let highest = demo.samples.iter().map(|s| s.end_effector.z).fold(0.0, f64::max);
                    assert!(highest > 0.15, "release {i} rose to {highest}");
                }
            }
        }
    }
}

#[test]
fn maze_skills_replay_open_loop_to_their_effects() {
    for maze in ["maze/maze1.scene.yaml", "maze/maze2.scene.yaml"] {
        let scene = scene(maze);
        for d in ["left", "right", "far", "close"] {
            let push = DemoSkill::parse(&format!("push-{d}")).unwrap();
            for recording in demonstrate(&scene, push, 3, 5).unwrap() {
                let (world, demo) = replay(&recording);
                let first = demo.samples[0].objects[TARGET];
                let last = demo.samples.last().unwrap().objects[TARGET];
                let demonstrated = (last - first).xy();
                assert!(
                    (demonstrated.norm() - 0.15).abs() < 0.01,
                    "{maze} push-{d}: {demonstrated:?}"
                );
                let block = recording.reference;
                let moved = (world.object(block).position()
                    - recording.initial.object(block).position())
                .xy();
                assert!(
                    (moved - demonstrated).norm() < 0.01,
                    "{maze} push-{d}: {moved:?} vs {demonstrated:?}"
                );
                assert_eq!(demo.effect, format!("pushed-{d}"));
            }
        }
        for side in ["left", "right", "front", "back"] {
            let set = DemoSkill::parse(&format!("set-{side}")).unwrap();
            for recording in demonstrate(&scene, set, 3, 5).unwrap() {
                let (world, demo) = replay(&recording);
                let block = recording.reference;
                let moved = (world.object(block).position()
                    - recording.initial.object(block).position())
                .norm();
                assert!(moved < 0.005, "{maze} set-{side} moved the block {moved}");
                let end = demo.samples.last().unwrap().end_effector;
                assert!((world.end_effector().position() - end).norm() < 0.01);
                // At the named side of the block, low.
                let rel = world.end_effector().position() - world.object(block).position();
                let expected = match side {
                    "left" => Vector3::y(),
                    "right" => -Vector3::y(),
                    "back" => Vector3::x(),
                    _ => -Vector3::x(),
                };
                assert!(
                    rel.xy().normalize().dot(&expected.xy()) > 0.95,
                    "{maze} set-{side}: {rel:?}"
                );
                assert_eq!(demo.effect, format!("at-{side}"));
            }
        }
    }
}

#[test]
fn the_same_seed_gives_the_same_bytes_and_another_seed_other_demos() {
    let kitchen = scene("kitchen/scene.yaml");
    let skill = DemoSkill::parse("grasp").unwrap();
    let a = demonstrate(&kitchen, skill, 2, 3).unwrap();
    let b = demonstrate(&kitchen, skill, 2, 3).unwrap();
    let c = demonstrate(&kitchen, skill, 2, 4).unwrap();
    for i in 0..2 {
        let bytes = |r: &[Recording]| r[i].demonstration.to_mcap_bytes().unwrap();
        assert_eq!(bytes(&a), bytes(&b));
        assert_ne!(bytes(&a), bytes(&c));
    }
}

#[test]
fn unknown_skills_and_scenes_without_the_objects_are_errors() {
    let err = DemoSkill::parse("juggle").unwrap_err().to_string();
    assert!(err.contains("juggle") && err.contains("push-far"), "{err}");
    let maze = scene("maze/maze1.scene.yaml");
    let err = demonstrate(&maze, DemoSkill::parse("grasp").unwrap(), 1, 0).unwrap_err().to_string();
    assert!(err.contains("no food"), "{err}");
}

#[test]
fn the_demonstration_count_is_bounded() {
    // Issue 14: `planner demo -n 2000` ran unbounded; 0 gave nothing to learn from.
    let kitchen = scene("kitchen/scene.yaml");
    let grasp = DemoSkill::parse("grasp").unwrap();
    for count in [0, sim::demonstrator::MAX_DEMONSTRATIONS + 1] {
        let err = demonstrate(&kitchen, grasp, count, 0).unwrap_err();
        assert!(matches!(err, sim::Error::OutOfRange { parameter: "count", .. }), "{err}");
    }
}
