//! One test per rule of the world, on the shipped kitchen scene (and small inline scenes).

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use nalgebra::Vector3;
use sim::{
    Scene, World,
    command::Command,
    event::Event,
    object::{Support, Temperature},
    perturbation::{Perturbation, Placement},
};

fn kitchen() -> Scene {
    Scene::from_yaml_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../domains/kitchen/scene.yaml"))
        .unwrap()
}

fn id(world: &World, name: &str) -> sim::object::ObjectId {
    world.object_id(name).unwrap()
}

/// Drives the end-effector in straight steps to `target` with the gripper at `openness`;
/// returns every event on the way.
fn go_to(world: &mut World, target: Vector3<f64>, openness: f64) -> Vec<Event> {
    let mut events = Vec::new();
    for _ in 0..2000 {
        let d = target - world.end_effector().position();
        if d.norm() < 1e-4 {
            break;
        }
        events.extend_from_slice(world.step(&Command::new(d, openness)));
    }
    events
}

fn hold(world: &mut World, steps: usize, openness: f64) -> Vec<Event> {
    let mut events = Vec::new();
    for _ in 0..steps {
        events.extend_from_slice(world.step(&Command::hold(openness)));
    }
    events
}

fn grasp_croissant(world: &mut World) {
    let croissant = id(world, "croissant");
    let c = world.object(croissant).centre();
    go_to(world, c + Vector3::new(0.0, 0.0, 0.10), 100.0);
    go_to(world, c, 100.0);
    let events = hold(world, 15, 0.0);
    assert!(events.contains(&Event::Attached { object: croissant }), "{events:?}");
}

#[test]
fn grasp_attaches_within_tolerance_and_grips_nothing_elsewhere() {
    let scene = kitchen();
    let mut world = World::new(&scene, 1);
    let croissant = id(&world, "croissant");
    // Closing 5 cm above the croissant grips nothing.
    let c = world.object(croissant).centre();
    go_to(&mut world, c + Vector3::new(0.0, 0.0, 0.05), 100.0);
    let events = hold(&mut world, 15, 0.0);
    assert!(events.contains(&Event::ClosedOnNothing));
    assert_eq!(world.end_effector().attached(), None);
    hold(&mut world, 15, 100.0);
    // Closing at its centre grips it; lifting carries it.
    grasp_croissant(&mut world);
    assert_eq!(world.object(croissant).support(), Support::Gripper);
    let before = world.object(croissant).position();
    let up = world.end_effector().position() + Vector3::new(0.0, 0.0, 0.1);
    go_to(&mut world, up, 0.0);
    let after = world.object(croissant).position();
    assert!((after - before - Vector3::new(0.0, 0.0, 0.1)).norm() < 1e-9);
}

#[test]
fn release_rests_in_the_container_within_its_rim_else_on_the_table() {
    let scene = kitchen();
    let mut world = World::new(&scene, 2);
    let (croissant, pan) = (id(&world, "croissant"), id(&world, "pan"));
    grasp_croissant(&mut world);
    let up = world.end_effector().position() + Vector3::new(0.0, 0.0, 0.15);
    go_to(&mut world, up, 0.0);
    let p = world.object(pan).position();
    go_to(&mut world, Vector3::new(p.x, p.y, 0.15), 0.0);
    let events = hold(&mut world, 15, 100.0);
    assert!(events.contains(&Event::Released { object: croissant, onto: Support::Object(pan) }));
    assert!(world.rests_on(croissant, pan));
    let z = world.object(croissant).position().z;
    assert!(
        (z - (p.z + sim::shape::CONTAINER_FLOOR)).abs() < 1e-9,
        "rests on the pan's floor, z = {z}"
    );

    // Released over bare table: on the table.
    let c = world.object(croissant).centre();
    go_to(&mut world, c + Vector3::new(0.0, 0.0, 0.1), 100.0);
    go_to(&mut world, c, 100.0);
    hold(&mut world, 15, 0.0);
    go_to(&mut world, Vector3::new(0.45, 0.0, 0.2), 0.0);
    let events = hold(&mut world, 15, 100.0);
    assert!(events.contains(&Event::Released { object: croissant, onto: Support::Table }));
    assert_eq!(world.object(croissant).position().z, world.table().top);
}

#[test]
fn push_moves_blocks_without_penetration_and_walls_stop_them() {
    let scene = Scene::from_yaml_str(
        "name: push\ntable: { top: 0.0, min: [0.2, -0.5], max: [1.0, 0.5] }\nsensing: { position_noise: 0.0 }\n\
         robot: { start: [0.45, 0.0, 0.04] }\nobjects:\n\
         - { name: block, kind: block, shape: { cylinder: { radius: 0.04, height: 0.08 } }, at: [0.55, 0.0] }\n\
         - { name: wall, kind: wall, shape: { box: { size: [0.02, 0.6, 0.1] } }, at: [0.70, 0.0] }\n",
        "inline",
    )
    .unwrap();
    let mut world = World::new(&scene, 3);
    let block = id(&world, "block");
    let r = world.robot().radius;
    // Push 5 cm along +x: the block moves by what the end-effector advanced past contact.
    go_to(&mut world, Vector3::new(0.55, 0.0, 0.04), 100.0);
    let b = world.object(block).position();
    let ee = world.end_effector().position();
    assert!((b.x - (ee.x + r + 0.04)).abs() < 1e-9, "touching, not penetrating");
    assert!((b.x - (0.55 + r + 0.04)).abs() < 1e-9);
    assert!(b.y.abs() < 1e-9);
    // Further on, the wall (its face at x = 0.69) stops the block and the block stops the arm.
    go_to(&mut world, Vector3::new(0.70, 0.0, 0.04), 100.0);
    let b = world.object(block).position();
    assert!((b.x - (0.69 - 0.04)).abs() < 1e-6, "block at {}", b.x);
    let ee = world.end_effector().position();
    assert!(ee.x <= b.x - 0.04 - r + 1e-6, "the end-effector does not enter the block: {}", ee.x);
    // Coming down onto the block from above rests on its top instead of pushing it.
    go_to(&mut world, Vector3::new(ee.x - 0.1, 0.0, 0.2), 100.0);
    go_to(&mut world, Vector3::new(b.x, 0.0, 0.2), 100.0);
    go_to(&mut world, Vector3::new(b.x, 0.0, 0.0), 100.0);
    assert!((world.end_effector().position().z - (0.08 + r)).abs() < 1e-9);
    assert!((world.object(block).position() - b).norm() < 1e-9);
}

#[test]
fn push_knocks_a_container_off_its_stove() {
    let scene = kitchen();
    let mut world = World::new(&scene, 4);
    let (dish, croissant, stove1) =
        (id(&world, "dish"), id(&world, "croissant"), id(&world, "stove1"));
    let d = world.object(dish).position();
    // Low, from the robot's side, straight through the dish's rim.
    go_to(&mut world, Vector3::new(d.x - 0.15, d.y, 0.03), 100.0);
    let events = go_to(&mut world, Vector3::new(d.x + 0.12, d.y, 0.03), 100.0);
    let moved = world.object(dish).position() - d;
    assert!(moved.x > 0.1, "dish pushed along: {moved:?}");
    assert!(events.contains(&Event::Displaced {
        object: dish,
        from: Support::Object(stove1),
        to: Support::Table
    }));
    assert_eq!(world.object(dish).position().z, 0.0);
    assert!(world.rests_on(croissant, dish), "the croissant rides along in the dish");
}

#[test]
fn press_toggles_the_controlled_stove_once_per_press() {
    let scene = kitchen();
    let mut world = World::new(&scene, 5);
    let (button, stove4) = (id(&world, "button"), id(&world, "stove4"));
    let b = world.object(button).position();
    let top = world.object(button).top();
    go_to(&mut world, Vector3::new(b.x, b.y, top + 0.05), 100.0);
    let events = go_to(&mut world, Vector3::new(b.x, b.y, top - 0.05), 100.0);
    let switched: Vec<_> =
        events.iter().filter(|e| matches!(e, Event::StoveSwitched { .. })).collect();
    assert_eq!(switched, [&Event::StoveSwitched { stove: stove4, lit: true }]);
    assert!(world.object(stove4).is_lit());
    // Staying down does not toggle again; the end-effector rests on the pressed button.
    hold(&mut world, 20, 100.0);
    assert!(world.object(stove4).is_lit());
    let r = world.robot().radius;
    assert!((world.end_effector().position().z - (top - 0.01 + r)).abs() < 1e-9);
    // Up, and down again: off.
    go_to(&mut world, Vector3::new(b.x, b.y, top + 0.05), 100.0);
    assert!(!world.object(button).is_pressed());
    go_to(&mut world, Vector3::new(b.x, b.y, top - 0.05), 100.0);
    assert!(!world.object(stove4).is_lit());
    // Coming down beside the button presses nothing.
    go_to(&mut world, Vector3::new(b.x, b.y, top + 0.05), 100.0);
    go_to(&mut world, Vector3::new(b.x + 0.1, b.y, top + 0.05), 100.0);
    go_to(&mut world, Vector3::new(b.x + 0.1, b.y, 0.0), 100.0);
    assert!(!world.object(stove4).is_lit());
}

#[test]
fn heat_warms_food_in_a_container_on_a_lit_stove_and_cools_it_off() {
    let scene = kitchen();
    let mut world = World::new(&scene, 6);
    let (croissant, pan, stove4) =
        (id(&world, "croissant"), id(&world, "pan"), id(&world, "stove4"));
    world.apply(&Perturbation::MoveObject { object: croissant, to: Placement::Onto(pan) });
    assert!(world.rests_on(croissant, pan));
    // Unlit: stays cold.
    hold(&mut world, 500, 100.0);
    assert_eq!(world.object(croissant).temperature(), Some(Temperature::Cold));
    world.apply(&Perturbation::SwitchStove { stove: stove4, lit: true });
    let dt = world.time_step();
    let steps = |s: f64| (s / dt).round() as usize;
    let warm = steps(scene.heat().warm_after);
    let events = hold(&mut world, warm - 1, 100.0);
    assert!(events.is_empty());
    let events = hold(&mut world, 1, 100.0);
    assert_eq!(
        events,
        [Event::TemperatureChanged {
            object: croissant,
            from: Temperature::Cold,
            to: Temperature::Warm
        }]
    );
    hold(&mut world, steps(scene.heat().hot_after), 100.0);
    assert_eq!(world.object(croissant).temperature(), Some(Temperature::Hot));
    // Off the heat it cools one level per `cool_after`.
    world.apply(&Perturbation::SwitchStove { stove: stove4, lit: false });
    hold(&mut world, steps(scene.heat().cool_after) - 1, 100.0);
    assert_eq!(world.object(croissant).temperature(), Some(Temperature::Hot));
    hold(&mut world, 1, 100.0);
    assert_eq!(world.object(croissant).temperature(), Some(Temperature::Warm));
}

#[test]
fn reach_and_speed_clip_the_movement() {
    let scene = kitchen();
    let mut world = World::new(&scene, 7);
    let robot = *world.robot();
    let start = world.end_effector().position();
    world.step(&Command::new(Vector3::new(1.0, 0.0, 0.0), 100.0));
    let moved = world.end_effector().position() - start;
    assert!((moved.norm() - robot.speed_limit * world.time_step()).abs() < 1e-12);
    // Far beyond the reach: stops on the reach sphere.
    go_to(&mut world, Vector3::new(2.0, 1.0, 0.3), 100.0);
    let shoulder = Vector3::from(robot.shoulder);
    let p = world.end_effector().position();
    assert!(((p - shoulder).norm() - robot.reach).abs() < 1e-9);
    // Not through the table.
    go_to(&mut world, Vector3::new(0.5, 0.0, -1.0), 100.0);
    assert!((world.end_effector().position().z - robot.radius).abs() < 1e-9);
    // Non-finite commands are ignored.
    let p = world.end_effector().position();
    world.step(&Command::new(Vector3::new(f64::NAN, 0.0, 0.0), f64::INFINITY));
    assert_eq!(world.end_effector().position(), p);
}

#[test]
fn a_container_taken_by_its_handle_carries_its_contents_and_is_set_down_on_a_stove() {
    let scene = kitchen();
    let mut world = World::new(&scene, 3);
    let (dish, croissant, stove1, stove2) =
        (id(&world, "dish"), id(&world, "croissant"), id(&world, "stove1"), id(&world, "stove2"));
    // Knocked off its stove, the dish stands on the table, its croissant in it.
    world.apply(&Perturbation::MoveObject {
        object: dish,
        to: Placement::At(nalgebra::Vector2::new(0.42, 0.20)),
    });
    assert_eq!(world.object(dish).support(), Support::Table);
    let handle = world.object(dish).handle().expect("a container has a handle");
    assert!(
        (handle - Vector3::new(0.42 - 0.085 - sim::shape::HANDLE_REACH, 0.20, 0.025)).norm() < 1e-9
    );
    // Closing 1 cm off the handle takes the dish, not the croissant.
    go_to(&mut world, handle + Vector3::new(0.0, 0.0, 0.08), 100.0);
    go_to(&mut world, handle + Vector3::new(0.005, 0.005, 0.008), 100.0);
    let events = hold(&mut world, 20, 0.0);
    assert!(events.contains(&Event::Attached { object: dish }), "{events:?}");
    // Lifted and carried over stove 2, the croissant comes along.
    let offset = world.end_effector().position() - world.object(dish).position();
    let lifted = world.end_effector().position() + Vector3::new(0.0, 0.0, 0.12);
    go_to(&mut world, lifted, 0.0);
    let over = world.object(stove2).position() + offset + Vector3::new(0.0, 0.0, 0.06);
    go_to(&mut world, over, 0.0);
    let inside = world.object(croissant).position() - world.object(dish).position();
    assert!(inside.xy().norm() < 0.01 && (inside.z - sim::shape::CONTAINER_FLOOR).abs() < 1e-9);
    assert_eq!(world.object(croissant).support(), Support::Object(dish));
    // Lowered until its base is 1 cm above the stove and let go, it rests on stove 2.
    go_to(&mut world, over - Vector3::new(0.0, 0.0, 0.045), 0.0);
    let base = world.object(dish).position().z;
    assert!((base - 0.015).abs() < 0.002, "the dish's base is lowered to {base}");
    let events = hold(&mut world, 20, 100.0);
    assert!(events.iter().any(|e| matches!(e, Event::Released { object, .. } if *object == dish)));
    assert_eq!(world.object(dish).support(), Support::Object(stove2));
    assert!(world.rests_on(croissant, dish));
    assert_ne!(world.object(dish).support(), Support::Object(stove1));
}
