#!/usr/bin/env bash
# The ROS 2 loop's latency over loopback DDS (ros2/benches/latency.rs): pose published -> twist
# received (median, p99 vs the 20 ms period) and the control cycles per second a Ros2Robot
# sustains against the lockstep served simulator. DDS discovery multicasts, so the benchmark runs
# in a private network namespace (root: unshare -n), lo up with multicast and a 224.0.0.0/4 route.
# Usage: bench/ros2/run.sh   (from anywhere; builds the bench in release mode first)
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo bench -p planner-ros2 --features dds --bench latency --no-run --locked
unshare -n sh -c 'ip link set lo up && ip link set lo multicast on &&
  ip route add 224.0.0.0/4 dev lo &&
  exec nice cargo bench -p planner-ros2 --features dds --bench latency --locked --offline'
