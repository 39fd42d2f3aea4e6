//! A ROS 2 robot's topics come from the world description alone: a world written by hand (no
//! simulator scene) resolves `robot.yaml`, and a scene's description resolves as the scene does.

#![allow(clippy::unwrap_used)] // tests unwrap what they set up

use nalgebra::Vector3;
use planner_ros2::{
    RobotConfig,
    robot_config::{AttributeKind, PoseTopic, RobotFile},
};
use world::{ObjectDescription, Shape, WorldDescription};

/// A world no scene file describes: a mug and a lamp on a real bench.
fn bench() -> WorldDescription {
    let object = |name: &str, attributes: Vec<(String, AttributeKind)>| ObjectDescription {
        name: name.into(),
        kind: "block".into(),
        shape: Shape::Cylinder { radius: 0.04, height: 0.1 },
        position: Vector3::new(0.5, 0.0, 0.0),
        attributes,
    };
    WorldDescription {
        name: "bench".into(),
        control_period: 0.01,
        speed_limit: 0.25,
        objects: vec![
            object("mug", vec![("temperature".into(), AttributeKind::Text)]),
            object("lamp", vec![("lit".into(), AttributeKind::Bool)]),
        ],
    }
}

#[test]
fn a_hand_written_world_resolves_its_topics() {
    let map = RobotFile::defaults().resolve(&bench()).unwrap();
    let names: Vec<&str> = map.objects.iter().map(|o| o.name.as_str()).collect();
    assert_eq!(names, ["mug", "lamp"]);
    assert_eq!(map.objects[0].source, PoseTopic::PoseStamped { topic: "/mug/pose".into() });
    let attributes: Vec<(&str, AttributeKind, &str)> =
        map.attributes.iter().map(|a| (a.object.as_str(), a.kind, a.topic.as_str())).collect();
    assert_eq!(
        attributes,
        [
            ("mug", AttributeKind::Text, "/mug/temperature"),
            ("lamp", AttributeKind::Bool, "/lamp/lit")
        ]
    );
}

#[test]
fn robot_yaml_is_checked_against_the_description() {
    let text = "attributes:\n  lamp:\n    temperature: /lamp/heat\n";
    let err = RobotConfig::from_yaml(text, "robot.yaml".as_ref()).unwrap().resolve(&bench());
    let message = err.unwrap_err().to_string();
    assert!(message.contains("robot.yaml:3:5"), "{message}");
    assert!(message.contains("`lamp` has no attribute `temperature`"), "{message}");
    assert!(message.contains("(it has: lit)"), "{message}");
}

#[test]
fn a_scene_resolves_as_its_description() {
    let scene = sim::Scene::from_yaml_file("../domains/kitchen/scene.yaml").unwrap();
    let world = scene.description();
    assert_eq!(world.control_period, scene.time_step());
    assert_eq!(world.speed_limit, scene.robot().speed_limit);
    let map = RobotFile::defaults().resolve(&world).unwrap();
    let names: Vec<&str> = scene.objects().iter().map(|o| o.name()).collect();
    let mapped: Vec<&str> = map.objects.iter().map(|o| o.name.as_str()).collect();
    assert_eq!(mapped, names);
    assert!(
        map.attributes.iter().any(|a| a.topic == "/stove4/lit" && a.kind == AttributeKind::Bool)
    );
    assert!(
        map.attributes
            .iter()
            .any(|a| a.topic == "/croissant/temperature" && a.kind == AttributeKind::Text)
    );
}
