//! The same seed gives the same trace, byte for byte; another seed another trace.

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sim::{
    Scene, World,
    command::Command,
    perturbation::{RandomPerturbations, Schedule},
};

/// Runs 600 steps of seeded random commands under a random perturbation schedule and returns the
/// observations and events as JSON lines.
fn trace(scene: &Scene, seed: u64) -> String {
    let mut world = World::new(scene, seed);
    let spec = RandomPerturbations { count: 5, start: 1.0, end: 10.0, ..Default::default() };
    world.set_schedule(Schedule::random(scene, seed, &spec));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = String::new();
    for step in 0..600 {
        if step == 100 {
            world.set_phase(Some("grasp"));
        }
        let d = Vector3::new(
            rng.random_range(-0.01..0.01),
            rng.random_range(-0.01..0.01),
            rng.random_range(-0.012..0.008),
        );
        let openness = if rng.random_bool(0.1) { rng.random_range(0.0..100.0) } else { 100.0 };
        let events = world.step(&Command::new(d, openness)).to_vec();
        out += &serde_json::to_string(&events).expect("events serialise");
        out += &serde_json::to_string(&world.observe()).expect("observations serialise");
        out.push('\n');
    }
    out
}

#[test]
fn the_same_seed_gives_the_same_trace_byte_for_byte() {
    for file in ["kitchen/scene.yaml", "maze/maze1.scene.yaml"] {
        let path = format!("{}/../domains/{file}", env!("CARGO_MANIFEST_DIR"));
        let scene = Scene::from_yaml_file(path).expect("shipped scene");
        let a = trace(&scene, 42);
        assert_eq!(a, trace(&scene, 42), "{file}");
        assert_ne!(a, trace(&scene, 43), "{file}");
        assert!(a.contains("perturbed"), "{file}: the schedule fired");
    }
}
