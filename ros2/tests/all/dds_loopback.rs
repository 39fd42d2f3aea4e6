//! The DDS transport on loopback, in a private network namespace this test makes (`unshare -n`,
//! `lo` up with multicast and a `224.0.0.0/4` route): two participants discover each other and a
//! twist published by one arrives intact at the other, so no packet can leave the machine. The
//! test re-runs itself inside the namespace; where namespaces cannot be made it says why and
//! skips. Needs the `dds` feature (`cargo test -p planner-ros2 --features dds`).

use std::process::Command;

use planner_ros2::dds::Node;
use planner_ros2::msg::geometry_msgs::TwistStamped;

use crate::samples;

/// Set inside the namespace, so that the re-run test does the work instead of re-running.
const INSIDE: &str = "PLANNER_ROS2_NETNS";
const SETUP: &str = "ip link set lo up && ip link set lo multicast on && \
                     ip route add 224.0.0.0/4 dev lo && exec \"$0\" \"$@\"";

#[test]
fn a_twist_crosses_loopback_dds_between_two_participants() {
    if std::env::var_os(INSIDE).is_none() {
        let probe = Command::new("unshare").args(["-n", "true"]).output();
        if !probe.as_ref().is_ok_and(|o| o.status.success()) {
            eprintln!("SKIPPED: no private network namespace (unshare -n needs root): {probe:?}");
            return;
        }
        let test = std::env::current_exe().expect("the test binary");
        let status = Command::new("unshare")
            .args(["-n", "sh", "-c", SETUP])
            .arg(test)
            .args([
                "--exact",
                "dds_loopback::a_twist_crosses_loopback_dds_between_two_participants",
            ])
            .env(INSIDE, "1")
            .status()
            .expect("unshare starts");
        assert!(status.success(), "the test inside the namespace failed: {status}");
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
