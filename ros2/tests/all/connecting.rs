//! What a run is told while the robot connects: the topics never heard by name (not as
//! "stopped answering 0 s into the run"), a stop request as "interrupted", attributes robot.yaml
//! says nothing publishes not waited for. No publisher at all: nothing here depends on timing
//! but `connect_timeout` running out. In a private network namespace, as every DDS test.

use std::sync::atomic::AtomicBool;

use executor::{Robot, robot::RobotError, snapshot::Snapshot};
use planner_ros2::{RobotConfig, Ros2Robot};

fn kitchen() -> world::WorldDescription {
    sim::Scene::from_yaml_file("../domains/kitchen/scene.yaml").expect("the kitchen").description()
}

/// The first observation of a robot of `robot_yaml` that nothing publishes to.
fn first_observation(robot_yaml: &str, interrupt: Option<&'static AtomicBool>) -> RobotError {
    let world = kitchen();
    let file = RobotConfig::from_yaml(robot_yaml, "robot.yaml".as_ref()).expect("valid");
    let robot =
        Ros2Robot::connect(file.resolve(&world).expect("resolves"), &world).expect("joins DDS");
    let mut robot = match interrupt {
        Some(flag) => robot.with_interrupt(flag),
        None => robot,
    };
    robot.observe(&mut Snapshot::empty()).expect_err("nothing publishes")
}

#[test]
fn topics_never_heard_are_named_so_and_unpublished_attributes_are_not_among_them() {
    if !crate::environment::in_private_network(
        "connecting::topics_never_heard_are_named_so_and_unpublished_attributes_are_not_among_them",
    ) {
        return;
    }
    let yaml = "connect_timeout: 0.3\nattributes:\n  button: {pressed: none}\n";
    let error = first_observation(yaml, None);
    let message = error.to_string();
    assert!(matches!(error, RobotError::NeverHeard { .. }), "{error:?}");
    assert!(
        message.starts_with("never heard from the end-effector pose /end_effector/pose, "),
        "{message}"
    );
    assert!(message.ends_with(" within 0.3 s"), "{message}");
    assert!(message.contains("/stove4/lit"), "{message}");
    assert!(!message.contains("/button/pressed"), "{message}");
}

#[test]
fn a_stop_request_while_connecting_is_an_interruption() {
    if !crate::environment::in_private_network(
        "connecting::a_stop_request_while_connecting_is_an_interruption",
    ) {
        return;
    }
    static STOP: AtomicBool = AtomicBool::new(true);
    let error = first_observation("connect_timeout: 600\n", Some(&STOP));
    let message = error.to_string();
    assert!(matches!(error, RobotError::Interrupted { .. }), "{error:?}");
    assert!(
        message.starts_with("interrupted while waiting for the robot's first messages: the end"),
        "{message}"
    );
}

/// Ages and times print to the millisecond, not as the float's every digit.
#[test]
fn ages_are_rounded_to_the_millisecond() {
    let stale = RobotError::Stale {
        source_name: "`pan`'s pose /pan/pose".into(),
        age: 0.119_999_999_999_999_22,
        max_age: 0.1,
    };
    assert_eq!(stale.to_string(), "`pan`'s pose /pan/pose is 0.120 s old (at most 0.1 s accepted)");
    let lost = RobotError::Lost { source_name: "/end_effector/pose".into(), after: 2.000_000_4 };
    assert_eq!(lost.to_string(), "/end_effector/pose stopped answering 2.000 s into the run");
}
