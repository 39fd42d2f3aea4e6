//! Independent confirmation of the CDR: for one sample of every message type, our bytes equal
//! CycloneDDS's `serialize()` for the same values, CycloneDDS decodes our bytes to the same
//! values, and we decode theirs to the same message. CycloneDDS (PyPI `cyclonedds`, the DDS of
//! ROS 2's rmw_cyclonedds, its C library bundled in the wheel) runs `tests/cdr_peer.py` from a
//! virtual environment kept under `target/`, made on first use. Serialisation opens no DDS
//! participant, so nothing touches the network but pip's first download. Where Python, venv or
//! pip are missing the test fails under `CI=true`, and elsewhere says why and skips.

use std::fmt::Debug;
use std::path::{Path, PathBuf};
use std::process::Command;

use planner_ros2::cdr::{Message, decode, encode};
use serde_json::Value;

use crate::samples;

/// The peer's pinned version, so that a clone compares with the same encoder.
const CYCLONEDDS: &str = "cyclonedds==11.0.1";

/// Decodes the peer's bytes and parses the peer's decoding of ours, each compared with a sample.
type Check = Box<dyn Fn(&[u8], &Value)>;

struct Case {
    ros_type: &'static str,
    dds_type: &'static str,
    value: Value,
    ours: Vec<u8>,
    check: Check,
}

fn case<M: Message + PartialEq + Debug + 'static>(sample: M) -> Case {
    let ours = encode(&sample).unwrap_or_else(|e| panic!("{} encodes: {e}", M::ROS_TYPE));
    let value = serde_json::to_value(&sample).expect("a sample serialises to JSON");
    Case {
        ros_type: M::ROS_TYPE,
        dds_type: M::DDS_TYPE,
        value,
        ours,
        check: Box::new(move |theirs, decoded| {
            let from_theirs: M = decode(theirs).unwrap_or_else(|e| {
                panic!("{}: CycloneDDS's bytes do not decode: {e}", M::ROS_TYPE)
            });
            assert_eq!(from_theirs, sample, "{}: our decoding of CycloneDDS's bytes", M::ROS_TYPE);
            let by_them: M = serde_json::from_value(decoded.clone())
                .unwrap_or_else(|e| panic!("{}: CycloneDDS decoded {decoded}: {e}", M::ROS_TYPE));
            assert_eq!(by_them, sample, "{}: CycloneDDS's decoding of our bytes", M::ROS_TYPE);
        }),
    }
}

fn cases() -> Vec<Case> {
    vec![
        case(samples::time()),
        case(samples::header("base_link")),
        case(samples::point()),
        case(planner_ros2::msg::geometry_msgs::Quaternion::default()),
        case(samples::pose().pose),
        case(samples::pose()),
        case(samples::vector3()),
        case(samples::twist().twist),
        case(samples::twist()),
        case(samples::transform("a").transform),
        case(samples::transform("gripper")),
        case(samples::tf()),
        case(planner_ros2::msg::tf2_msgs::TFMessage::default()),
        case(samples::joint_state()),
        case(samples::bool()),
        case(samples::string()),
        case(samples::float64()),
        case(samples::gripper()),
    ]
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"))
}

fn run(command: &mut Command) -> Result<std::process::Output, String> {
    let output = command.output().map_err(|e| format!("{command:?} did not start: {e}"))?;
    if output.status.success() {
        Ok(output)
    } else {
        Err(format!("{command:?} failed: {}", String::from_utf8_lossy(&output.stderr).trim()))
    }
}

/// The venv's Python with CycloneDDS importable, made or repaired as needed; or why not.
fn peer_python() -> Result<PathBuf, String> {
    let venv = target_dir().join("cdr-peer-venv");
    let python = venv.join("bin/python");
    if !python.is_file() {
        run(Command::new("python3").args(["-m", "venv"]).arg(&venv))?;
    }
    if run(Command::new(&python).args(["-c", "import cyclonedds.idl"])).is_err() {
        run(Command::new(&python).args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            CYCLONEDDS,
        ]))?;
    }
    Ok(python)
}

#[test]
fn our_cdr_bytes_equal_cyclonedds_for_every_message_type_both_ways() {
    const TEST: &str = "cdr_peer::our_cdr_bytes_equal_cyclonedds_for_every_message_type_both_ways";
    let python = match peer_python() {
        Ok(python) => python,
        Err(why) => {
            let why = format!("no CycloneDDS peer (needs python3 with venv and pip): {why}");
            crate::environment::cannot_run(TEST, &why);
            return;
        }
    };
    crate::environment::ran(TEST);
    let cases = cases();
    let input: Vec<Value> = cases
        .iter()
        .map(|c| {
            let ours: String = c.ours.iter().map(|b| format!("{b:02x}")).collect();
            serde_json::json!({ "type": c.ros_type, "value": c.value, "ours": ours })
        })
        .collect();
    let dir = tempfile::tempdir().expect("a temporary folder");
    let file = dir.path().join("cases.json");
    std::fs::write(&file, serde_json::to_vec(&input).expect("JSON")).expect("cases written");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cdr_peer.py");
    let output = run(Command::new(&python).arg(&script).arg(&file))
        .unwrap_or_else(|e| panic!("the peer fails: {e}"));
    let results: Vec<Value> = serde_json::from_slice(&output.stdout).expect("the peer's JSON");
    assert_eq!(results.len(), cases.len());
    for (case, result) in cases.iter().zip(&results) {
        assert_eq!(result["type"], case.ros_type);
        assert_eq!(result["dds_type"], case.dds_type, "the DDS type name on the wire");
        let theirs_hex = result["theirs"].as_str().expect("hex");
        let theirs: Vec<u8> = (0..theirs_hex.len())
            .step_by(2)
            .map(|i| u8::from_str_radix(&theirs_hex[i..i + 2], 16).expect("hex digits"))
            .collect();
        assert_eq!(case.ours, theirs, "{}: our bytes, then CycloneDDS's", case.ros_type);
        (case.check)(&theirs, &result["decoded"]);
    }
}
