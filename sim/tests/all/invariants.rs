//! Properties that hold after any sequence of commands: the end-effector stays within reach and
//! above the table, pushed objects never sink into walls, and the held object follows the gripper.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use nalgebra::Vector3;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use sim::{
    Scene, World,
    command::Command,
    object::{Kind, Support},
};

fn scene(file: &str) -> Scene {
    Scene::from_yaml_file(format!("{}/../domains/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn command() -> impl Strategy<Value = Command> {
    (-0.03..0.03f64, -0.03..0.03f64, -0.03..0.02f64, prop_oneof![Just(0.0), Just(100.0)])
        .prop_map(|(x, y, z, o)| Command::new(Vector3::new(x, y, z), o))
}

fn penetration(world: &World) -> f64 {
    let mut worst: f64 = 0.0;
    for a in world.objects().iter().filter(|o| o.kind() == Kind::Block) {
        for w in world.objects().iter().filter(|o| o.kind() == Kind::Wall) {
            if let Some(v) = a.shape().footprint().separation(
                a.position().xy(),
                &w.shape().footprint(),
                w.position().xy(),
            ) {
                worst = worst.max(v.norm());
            }
        }
    }
    worst
}

proptest! {
    // Failures are kept beside this file (invariants.proptest-regressions) and replayed first.
    #![proptest_config(ProptestConfig {
        cases: 24,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn the_arm_and_the_objects_stay_consistent(
        commands in proptest::collection::vec((command(), 1usize..40), 1..30),
        maze in any::<bool>(),
    ) {
        let scene = scene(if maze { "maze/maze1.scene.yaml" } else { "kitchen/scene.yaml" });
        let mut world = World::new(&scene, 1);
        let robot = *world.robot();
        let shoulder = Vector3::from(robot.shoulder);
        for (command, repeat) in commands {
            for _ in 0..repeat {
                world.step(&command);
                let p = world.end_effector().position();
                prop_assert!((p - shoulder).norm() <= robot.reach + 1e-9);
                prop_assert!(p.z >= world.table().top + robot.radius - 1e-9);
                // A little slack: a block squeezed between the gripper and a wall may be left
                // touching both.
                prop_assert!(penetration(&world) < 2e-3, "penetration {}", penetration(&world));
                if let Some(h) = world.end_effector().attached() {
                    prop_assert_eq!(world.object(h).support(), Support::Gripper);
                }
                for o in world.objects() {
                    prop_assert!(o.position().iter().all(|v| v.is_finite()));
                    if o.support() == Support::Table {
                        prop_assert_eq!(o.position().z, world.table().top);
                    }
                }
            }
        }
    }
}
