//! The generated models in MuJoCo itself: every shipped scene loads, bodies weigh what the scene
//! says, objects rest where the scene puts them, and the gripper really holds, lifts and presses.

#![allow(clippy::unwrap_used)]

use executor::{Robot, snapshot::Snapshot};
use nalgebra::Vector3;
use physics::MujocoRobot;
use sim::Scene;

#[path = "support/scenes.rs"]
mod scenes;

fn scene(file: &str) -> Scene {
    Scene::from_yaml_file(format!("{}/../domains/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn index(scene: &Scene, name: &str) -> usize {
    scene.object_id(name).unwrap().index()
}

/// Drives the hand towards `target` at up to 0.2 m/s for `steps` periods, gripper at `openness`.
fn drive_to(robot: &mut MujocoRobot, target: Vector3<f64>, openness: f64, steps: usize) {
    for _ in 0..steps {
        let d = target - robot.arm().position;
        let max = 0.2 * robot.period();
        let d = if d.norm() > max { d * (max / d.norm()) } else { d };
        robot.move_end_effector(d).unwrap();
        robot.drive_gripper(openness).unwrap();
        robot.advance(&mut Vec::new()).unwrap();
    }
}

#[test]
fn every_shipped_scene_and_generated_layout_loads_and_its_objects_stay_where_they_rest() {
    for scene in scenes::shipped_and_generated() {
        // The hand 30 cm up: maze2 starts it 2 cm from the cake, where the kinematic gripper's
        // 1.5 cm sphere fits but the open fingers (11 cm apart) straddle the cake's edge.
        let [x, y, _] = scene.robot().start;
        let scene = &scene.with_end_effector_start([x, y, 0.3]);
        let mut robot = MujocoRobot::new(scene, 1, None).unwrap();
        for (i, o) in scene.objects().iter().enumerate() {
            if let Some(mass) = robot.body_mass(i) {
                assert!((mass - o.mass()).abs() < 1e-9, "{}: {mass} kg", o.name());
            }
        }
        // One second with the hand still: nothing falls, slides or sinks (contacts hold what
        // the scene stacks: the croissant in the dish, the dish and pan on their stoves).
        drive_to(&mut robot, Vector3::from(scene.robot().start), 100.0, 50);
        for (i, o) in scene.objects().iter().enumerate() {
            let moved = (robot.position(i) - o.position()).norm();
            assert!(moved < 0.004, "{}: {} moved {moved} m", scene.name(), o.name());
        }
    }
}

#[test]
fn the_gripper_holds_the_croissant_by_friction_and_lifts_it_out_of_the_dish() {
    let scene = scene("kitchen/scene.yaml");
    let mut robot = MujocoRobot::new(&scene, 1, None).unwrap();
    let croissant = index(&scene, "croissant");
    let centre = robot.position(croissant) + Vector3::new(0.0, 0.0, 0.02);
    drive_to(&mut robot, centre + Vector3::new(0.0, 0.0, 0.1), 100.0, 150);
    drive_to(&mut robot, centre, 100.0, 100);
    assert_eq!(robot.holding(), None);
    drive_to(&mut robot, centre, 0.0, 30);
    assert_eq!(robot.holding(), Some(croissant), "closed on it");
    // Closed on a 5 cm croissant the fingers stall at its width: openness about 45, below the
    // skills' open threshold, and the sensor says what it holds.
    let mut snapshot = Snapshot::empty();
    robot.observe(&mut snapshot).unwrap();
    assert!((40.0..50.0).contains(&snapshot.openness), "{}", snapshot.openness);
    assert_eq!(snapshot.held.as_deref(), Some("croissant"));
    let start = robot.position(croissant);
    drive_to(&mut robot, centre + Vector3::new(0.0, -0.2, 0.15), 0.0, 150);
    let lifted = robot.position(croissant) - start;
    assert!(lifted.z > 0.12 && lifted.y < -0.15, "the croissant moved by {lifted}");
    assert_eq!(robot.holding(), Some(croissant));
    // Opened, it falls.
    drive_to(&mut robot, centre + Vector3::new(0.0, -0.2, 0.15), 100.0, 50);
    assert_eq!(robot.holding(), None);
    assert!(robot.position(croissant).z < start.z + 0.01);
}

#[test]
fn pressing_the_button_past_half_its_travel_toggles_its_stove_once() {
    let scene = scene("kitchen/scene.yaml");
    let mut robot = MujocoRobot::new(&scene, 1, None).unwrap();
    let (button, stove) = (index(&scene, "button"), index(&scene, "stove4"));
    let top = robot.position(button) + Vector3::new(0.0, 0.0, 0.04);
    drive_to(&mut robot, top + Vector3::new(0.0, 0.0, 0.08), 0.0, 150);
    assert!(!robot.is_lit(stove));
    // Closed fingers come down on the cap and push it to its stop.
    drive_to(&mut robot, top + Vector3::new(0.0, 0.0, -0.01), 0.0, 60);
    assert!(robot.is_lit(stove), "cap at {}", robot.position(button));
    drive_to(&mut robot, top + Vector3::new(0.0, 0.0, -0.01), 0.0, 30);
    assert!(robot.is_lit(stove), "held down, it toggles once");
    drive_to(&mut robot, top + Vector3::new(0.0, 0.0, 0.08), 0.0, 60);
    drive_to(&mut robot, top + Vector3::new(0.0, 0.0, -0.01), 0.0, 60);
    assert!(!robot.is_lit(stove), "a second press switches it off");
}

/// Teaching in physics: the kinematic teacher's release (food in the hand after the setup)
/// performed by MuJoCo's hand. The physics world starts with the croissant between the closed
/// pads, `grasped` read from the fingers' own signals, and ends with it in the pan, the hand
/// open; the recording is MuJoCo's (the croissant's path is its own, not the hand's).
#[test]
fn a_release_taught_in_physics_starts_with_the_food_held_by_the_pads_and_ends_in_the_pan() {
    let scene = scene("kitchen/scene.yaml");
    let skill = sim::demonstrator::DemoSkill::parse("release-into-pan").unwrap();
    let recording = sim::demonstrator::demonstrate(&scene, skill, 1, 3).unwrap().remove(0);
    let demo = physics::teach::perform_in_physics(&scene, &recording, 3).unwrap();
    assert_eq!(demo.effect, recording.demonstration.effect);
    assert_eq!(demo.samples.len(), recording.demonstration.samples.len());
    let (first, last) = (&demo.samples[0], demo.samples.last().unwrap());
    assert_eq!(first.states["grasped"], "true", "held by the pads after the setup");
    assert_eq!(last.states["grasped"], "false");
    let (food, pan) = (last.objects["croissant"], last.objects["pan"]);
    assert!((food - pan).xy().norm() < 0.05 && food.z < pan.z + 0.03, "in the pan: {food:?}");
    // Not a copy of the kinematic recording: the physical food's own positions.
    let kinematic = recording.demonstration.samples.last().unwrap().objects["croissant"];
    assert_ne!(food, kinematic);
}
