//! The scene as `fake_robot.py` reads it (JSON): the kitchen's initial state and the rule
//! parameters of the independent CycloneDDS arm, from the shipped scene. Shared by the CLI test
//! against the arm (`tests/all/ros2_peer.rs`) and its latency benchmark
//! (`ros2/benches/support/peer_latency.rs`).

#![allow(clippy::unwrap_used)] // test and bench helpers unwrap like their callers

use std::path::Path;

/// The kitchen's initial state and rule parameters for the fake robot, which publishes through
/// `interface` (`default`: robot.yaml's default topics; `tf`: as domains/kitchen/robot.tf.yaml
/// reads them).
pub fn scene_json(scene: &Path, interface: &str) -> serde_json::Value {
    let scene = sim::Scene::from_yaml_file(scene).unwrap();
    let world = sim::World::new(&scene, 0);
    let name = |id: sim::object::ObjectId| world.object(id).name().to_string();
    let objects: Vec<serde_json::Value> = world
        .objects()
        .iter()
        .map(|o| {
            let travel = match o.shape() {
                sim::shape::Shape::Button { travel, .. } => *travel,
                _ => 0.0,
            };
            let on = match o.support() {
                sim::object::Support::Object(id) => Some(name(id)),
                _ => None,
            };
            let kind = o.kind();
            serde_json::json!({
                "name": o.name(),
                "kind": kind.as_str(),
                "position": [o.position().x, o.position().y, o.position().z],
                "height": o.shape().height(),
                "radius": o.shape().bounding_radius(),
                "support_height": o.shape().support_height(),
                "travel": travel,
                "on": on,
                "temperature": o.temperature().map(|t| t.as_str()),
                "lit": (kind == sim::object::Kind::Stove).then_some(o.is_lit()),
                "pressed": (kind == sim::object::Kind::Button).then_some(o.is_pressed()),
                "controls": o.controls().iter().map(|&id| name(id)).collect::<Vec<_>>(),
            })
        })
        .collect();
    let r = scene.robot();
    serde_json::json!({
        "time_step": scene.time_step(),
        "robot": {
            "start": r.start, "openness": r.openness, "speed_limit": r.speed_limit,
            "gripper_rate": r.gripper_rate, "radius": r.radius,
            "grasp_tolerance": r.grasp_tolerance,
            "warm_after": scene.heat().warm_after, "hot_after": scene.heat().hot_after,
        },
        "objects": objects,
        "interface": interface,
    })
}
