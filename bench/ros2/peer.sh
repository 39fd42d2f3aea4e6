#!/usr/bin/env bash
# Pose -> twist latency against the independent CycloneDDS arm (ros2/benches/support/peer_latency.rs):
# fake_robot.py (Python, CycloneDDS) against a Ros2Robot (rustdds), through robot.yaml's default
# topics and through robot.tf.yaml's TF chain, beside the CycloneDDS echo floor measured before
# and after in the same run. DDS discovery multicasts, so it runs in a private network namespace
# (root: unshare -n), lo up with multicast and a 224.0.0.0/4 route. The venv of the CDR peer is
# made first if missing (pip needs the network the namespace does not have).
# Usage: bench/ros2/peer.sh   (from anywhere; builds the bench in release mode first)
set -euo pipefail
cd "$(dirname "$0")/../.."
venv=${CARGO_TARGET_DIR:-target}/cdr-peer-venv
if ! "$venv/bin/python" -c 'import cyclonedds.idl' 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/python" -m pip install --quiet cyclonedds==11.0.1
fi
cargo bench -p planner-ros2 --features dds --bench latency --no-run --locked
unshare -n sh -c 'ip link set lo up && ip link set lo multicast on &&
  ip route add 224.0.0.0/4 dev lo &&
  exec nice cargo bench -p planner-ros2 --features dds --bench latency --locked --offline -- peer'
