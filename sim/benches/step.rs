//! One world step (target: under 2 µs with the kitchen scene, so that experiments of hundreds of
//! runs take seconds). divan's allocation profiler shows that a step allocates nothing.
//!
//! `cargo bench -p sim --bench step`

use divan::{AllocProfiler, Bencher, black_box};
use nalgebra::Vector3;
use sim::{Scene, World, command::Command};

#[global_allocator]
static ALLOC: AllocProfiler = AllocProfiler::system();

fn main() {
    divan::main();
}

fn scene(file: &str) -> Scene {
    let path = format!("{}/../domains/{file}", env!("CARGO_MANIFEST_DIR"));
    Scene::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// A world that has taken some steps, and a command that keeps it moving.
fn moving_world(file: &str) -> (World, Command) {
    let scene = scene(file);
    let mut world = World::new(&scene, 1);
    let command = Command::new(Vector3::new(0.004, 0.002, -0.003), 100.0);
    for _ in 0..20 {
        world.step(&command);
    }
    (world, command)
}

/// The end-effector moving through the kitchen, gripper open.
#[divan::bench]
fn kitchen_step(bencher: Bencher) {
    let (mut world, command) = moving_world("kitchen/scene.yaml");
    let mut flip = 1.0;
    bencher.bench_local(|| {
        // Back and forth so the arm stays within its reach over millions of steps.
        if world.steps().is_multiple_of(100) {
            flip = -flip;
        }
        let c = Command::new(command.displacement * flip, command.openness);
        black_box(world.step(black_box(&c)).len())
    });
}

/// The kitchen with the croissant held over the pan and the stove lit (the held object pushes,
/// the heat rule runs).
#[divan::bench]
fn kitchen_step_holding(bencher: Bencher) {
    let scene = scene("kitchen/scene.yaml");
    let mut world = World::new(&scene, 1);
    let croissant = world.object_id("croissant").unwrap_or_else(|| panic!("croissant"));
    let c = world.object(croissant).centre();
    for _ in 0..300 {
        let d = c - world.end_effector().position();
        world.step(&Command::new(d, 100.0));
    }
    for _ in 0..20 {
        world.step(&Command::hold(0.0));
    }
    assert_eq!(world.end_effector().attached(), Some(croissant));
    let mut flip = 1.0;
    bencher.bench_local(|| {
        if world.steps().is_multiple_of(50) {
            flip = -flip;
        }
        let c = Command::new(Vector3::new(0.0, 0.004 * flip, 0.002 * flip), 0.0);
        black_box(world.step(black_box(&c)).len())
    });
}

/// Maze 1: the end-effector pushing the cylinder among 9 walls.
#[divan::bench]
fn maze_step_pushing(bencher: Bencher) {
    let scene = scene("maze/maze1.scene.yaml");
    let mut world = World::new(&scene, 1);
    let cylinder = world.object_id("cylinder").unwrap_or_else(|| panic!("cylinder"));
    let p = world.object(cylinder).position();
    let behind = Vector3::new(p.x - 0.07, p.y, 0.03);
    for _ in 0..300 {
        let d = behind - world.end_effector().position();
        world.step(&Command::new(d, 100.0));
    }
    let mut flip = 1.0;
    bencher.bench_local(|| {
        if world.steps().is_multiple_of(40) {
            flip = -flip;
        }
        let c = Command::new(Vector3::new(0.003 * flip, 0.0, 0.0), 100.0);
        black_box(world.step(black_box(&c)).len())
    });
}

/// Observing the kitchen into a reused observation (noise on 9 positions).
#[divan::bench]
fn kitchen_observe_into(bencher: Bencher) {
    let (mut world, _) = moving_world("kitchen/scene.yaml");
    let mut observation = world.observe();
    bencher.bench_local(|| {
        world.observe_into(&mut observation);
        black_box(observation.objects.len())
    });
}
