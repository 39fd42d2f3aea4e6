//! The DDS transport on loopback, in a private network namespace this test makes (`unshare -n`,
//! `lo` up with multicast and a `224.0.0.0/4` route): two participants discover each other and a
//! twist published by one arrives intact at the other, so no packet can leave the machine. The
//! test re-runs itself inside the namespace; where namespaces cannot be made it fails under
//! `CI=true` and elsewhere says why and skips. Needs the `dds` feature
//! (`cargo test -p planner-ros2 --features dds`).

use planner_ros2::dds::Node;
use planner_ros2::msg::geometry_msgs::TwistStamped;

use crate::samples;

#[test]
fn a_twist_crosses_loopback_dds_between_two_participants() {
    if !crate::environment::in_private_network(
        "dds_loopback::a_twist_crosses_loopback_dds_between_two_participants",
    ) {
        return;
    }
    let topic = "/servo_node/delta_twist_cmds";
    let robot = Node::new(0).expect("a participant");
    let executor = Node::new(0).expect("a second participant");
    let mut commands = robot.subscription::<TwistStamped>(topic).expect("a subscription");
    let publication = executor.publication::<TwistStamped>(topic).expect("a publication");
    let sent = samples::twist();
    // Discovery takes a moment: publish until the first sample arrives, at most 20 s.
    for _ in 0..400 {
        publication.publish(sent.clone()).expect("published");
        std::thread::sleep(std::time::Duration::from_millis(50));
        if let Some(received) = commands.take().expect("a readable sample") {
            assert_eq!(received, sent);
            return;
        }
    }
    panic!("no twist arrived over loopback DDS");
}
