//! `planner run --live`: a viewer written independently of the server, from Foxglove's
//! published WebSocket protocol (`tests/support/live_viewer.py`, Python `websockets` from PyPI in
//! a venv under `target/` made on first use), sees the channels, schemas and every message of
//! the run's MCAP recording. Loopback only. Where Python's venv or pip are missing it fails
//! under `CI=true`, and elsewhere skips, saying why.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use serde_json::Value;

const PLANNER: &str = env!("CARGO_BIN_EXE_planner");
const WEBSOCKETS: &str = "websockets==15.0.1";
const VIEWER: &str = "tests/support/live_viewer.py";

fn viewer_for(test: &str) -> Option<PathBuf> {
    crate::environment::python_for(test, "live-viewer-venv", "websockets", WEBSOCKETS)
}

/// A recording's channels (topic → schema name and schema) and its messages in order.
type Channels = BTreeMap<String, (String, Value)>;

fn recording(path: &Path) -> (Channels, Vec<(String, u64, Value)>) {
    let bytes = std::fs::read(path).unwrap();
    // Every channel declared, those without a message too (no perturbation in this run).
    let summary = mcap::Summary::read(&bytes).unwrap().expect("a summary section");
    let channels = summary
        .channels
        .values()
        .map(|c| {
            let schema = c.schema.as_ref().unwrap();
            let text: Value = serde_json::from_slice(&schema.data).unwrap();
            (c.topic.clone(), (schema.name.clone(), text))
        })
        .collect();
    let messages = mcap::MessageStream::new(&bytes)
        .unwrap()
        .map(|m| {
            let m = m.unwrap();
            (m.channel.topic.clone(), m.log_time, serde_json::from_slice(&m.data).unwrap())
        })
        .collect();
    (channels, messages)
}

/// Starts `planner run ARGS --live 127.0.0.1:0 --live-wait`; returns the child and the address
/// it said it listens on.
#[allow(clippy::zombie_processes)] // the caller waits for the child it is handed
fn start_live_run(
    args: &[&str],
) -> (std::process::Child, String, BufReader<std::process::ChildStderr>) {
    start_live("run", args)
}

/// `planner COMMAND ARGS --live 127.0.0.1:0 --live-wait`, as [`start_live_run`].
#[allow(clippy::zombie_processes)] // the caller waits for the child it is handed
fn start_live(
    command: &str,
    args: &[&str],
) -> (std::process::Child, String, BufReader<std::process::ChildStderr>) {
    let mut child = Command::new(PLANNER)
        .arg(command)
        .args(args)
        .args(["--live", "127.0.0.1:0", "--live-wait"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stderr = BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    loop {
        line.clear();
        if stderr.read_line(&mut line).unwrap() == 0 {
            let status = child.wait().unwrap();
            panic!("planner run ended ({status}) before it served");
        }
        if let Some(rest) = line.strip_prefix("live view on ws://") {
            let addr = rest.split_whitespace().next().unwrap().to_string();
            assert!(addr.starts_with("127.0.0.1:"), "{addr}");
            return (child, addr, stderr);
        }
    }
}

#[test]
fn a_foxglove_viewer_sees_the_channels_and_every_message_of_the_runs_recording() {
    const TEST: &str =
        "live_view::a_foxglove_viewer_sees_the_channels_and_every_message_of_the_runs_recording";
    let Some(python) = viewer_for(TEST) else { return };
    let dir = tempfile::tempdir().unwrap();
    let record = dir.path().join("run.mcap");
    let seen = dir.path().join("seen.json");
    let record_arg = record.to_str().unwrap();
    let (mut run, addr, mut stderr) = start_live_run(&[
        "domains/kitchen/heat_croissant.pddl",
        "--seed",
        "3",
        "--record",
        record_arg,
    ]);
    let viewer =
        Command::new(&python).arg(VIEWER).arg(format!("ws://{addr}")).arg(&seen).output().unwrap();
    let status = run.wait().unwrap();
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut stderr, &mut rest).unwrap();
    assert!(viewer.status.success(), "viewer: {}", String::from_utf8_lossy(&viewer.stderr));
    assert_eq!(status.code(), Some(0), "planner run: {rest}");
    assert!(!rest.contains("dropped"), "a viewer keeping up misses nothing: {rest}");

    let seen: Value = serde_json::from_slice(&std::fs::read(&seen).unwrap()).unwrap();
    assert_eq!(seen["subprotocol"], "foxglove.sdk.v1");
    assert_eq!(seen["server_info"]["capabilities"], serde_json::json!([]));
    let (channels, recorded) = recording(&record);
    let advertised: Channels = seen["channels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            assert_eq!(c["encoding"], "json");
            assert_eq!(c["schemaEncoding"], "jsonschema");
            let schema: Value = serde_json::from_str(c["schema"].as_str().unwrap()).unwrap();
            (
                c["topic"].as_str().unwrap().to_string(),
                (c["schemaName"].as_str().unwrap().to_string(), schema),
            )
        })
        .collect();
    let names =
        |c: &Channels| c.iter().map(|(t, (n, _))| (t.clone(), n.clone())).collect::<Vec<_>>();
    assert_eq!(
        names(&advertised),
        names(&channels),
        "the viewer is offered the recording's channels"
    );
    assert!(advertised == channels, "each advertised schema is the recording's");
    for topic in ["/tf", "/scene", "/log", "/is2l/facts", "/is2l/plan", "/is2l/movement"] {
        assert!(recorded.iter().any(|(t, ..)| t == topic), "{topic} recorded");
    }
    let live: Vec<(String, u64, Value)> = seen["messages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| (m[0].as_str().unwrap().to_string(), m[1].as_u64().unwrap(), m[2].clone()))
        .collect();
    let per_topic = |list: &[(String, u64, Value)]| {
        let mut by: BTreeMap<String, Vec<(u64, Value)>> = BTreeMap::new();
        for (t, time, v) in list {
            by.entry(t.clone()).or_default().push((*time, v.clone()));
        }
        by
    };
    let (live, recorded) = (per_topic(&live), per_topic(&recorded));
    let counts = |by: &BTreeMap<String, Vec<(u64, Value)>>| {
        by.iter().map(|(t, m)| (t.clone(), m.len())).collect::<BTreeMap<_, _>>()
    };
    assert_eq!(counts(&live), counts(&recorded), "messages per topic");
    for (topic, messages) in &recorded {
        assert!(live[topic] == *messages, "{topic}: the viewer's messages are the recording's");
    }
}

#[test]
fn a_viewer_without_foxglove_subprotocol_is_refused_and_a_bad_address_exits_36() {
    let out = Command::new(PLANNER)
        .args(["run", "domains/kitchen/heat_croissant.pddl", "--live", "256.0.0.1:1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(36));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("--live 256.0.0.1:1: cannot listen there"), "{stderr}");

    // A plain WebSocket handshake offering no Foxglove subprotocol gets HTTP 400.
    let (mut run, addr, _stderr) = start_live_run(&["domains/kitchen/heat_croissant.pddl"]);
    let mut stream = std::net::TcpStream::connect(&addr).unwrap();
    let request = format!(
        "GET / HTTP/1.1\r\nHost: {addr}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n\
         Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\
         Sec-WebSocket-Protocol: chat\r\n\r\n"
    );
    std::io::Write::write_all(&mut stream, request.as_bytes()).unwrap();
    let mut status = String::new();
    BufReader::new(&stream).read_line(&mut status).unwrap();
    assert!(status.starts_with("HTTP/1.1 400"), "{status}");
    run.kill().unwrap();
    run.wait().unwrap();
}

/// Every panel id a layout tree names (`first`/`second` splits down to panel ids).
fn layout_panels(node: &Value, out: &mut Vec<String>) {
    match node {
        Value::String(id) => out.push(id.clone()),
        Value::Object(split) => {
            for side in ["first", "second"] {
                layout_panels(&split[side], out);
            }
        }
        other => panic!("not a layout node: {other}"),
    }
}

#[test]
fn the_foxglove_layout_shows_the_runs_channels_in_its_panels() {
    let text = std::fs::read_to_string("docs/foxglove/layout.json").unwrap();
    let layout: Value = serde_json::from_str(&text).unwrap();
    let config = layout["configById"].as_object().unwrap();
    let mut panels = Vec::new();
    layout_panels(&layout["layout"], &mut panels);
    panels.sort();
    let mut configured: Vec<String> = config.keys().cloned().collect();
    configured.sort();
    assert_eq!(panels, configured, "every panel laid out is configured, and only those");
    let topics: Vec<&str> = executor::record::run_channels().iter().map(|c| c.topic).collect();
    // The topics the panels read, each one of the run's channels.
    let three_d = &config["3D!is2lscene"];
    assert_eq!(three_d["followTf"], skills::demonstration_mcap::BASE_FRAME);
    let mut read: Vec<String> = three_d["topics"].as_object().unwrap().keys().cloned().collect();
    read.push(config["RosOut!is2llog"]["topicToRender"].as_str().unwrap().to_string());
    for id in ["RawMessages!is2lfacts", "RawMessages!is2lplan"] {
        read.push(config[id]["topicPath"].as_str().unwrap().to_string());
    }
    for path in config["Plot!is2lmovement"]["paths"].as_array().unwrap() {
        let path = path["value"].as_str().unwrap();
        let (topic, field) = path.split_once('.').unwrap();
        assert!(field.starts_with("displacement."), "{path}");
        read.push(topic.to_string());
    }
    read.sort();
    read.dedup();
    assert_eq!(read, ["/is2l/facts", "/is2l/movement", "/is2l/plan", "/log", "/scene", "/tf"]);
    for topic in &read {
        assert!(topics.contains(&topic.as_str()), "{topic} is no channel of a run: {topics:?}");
    }
}

#[test]
fn an_experiment_shows_the_run_it_is_told_to_and_only_that_one() {
    const TEST: &str = "live_view::an_experiment_shows_the_run_it_is_told_to_and_only_that_one";
    let Some(python) = viewer_for(TEST) else { return };
    let dir = tempfile::tempdir().unwrap();
    let seen = dir.path().join("seen.json");
    let (mut run, addr, _stderr) = start_live(
        "experiment",
        &["heat-croissant", "--runs", "3", "--seed", "5", "--live-run", "2"],
    );
    let viewer =
        Command::new(&python).arg(VIEWER).arg(format!("ws://{addr}")).arg(&seen).output().unwrap();
    let status = run.wait().unwrap();
    assert!(viewer.status.success(), "viewer: {}", String::from_utf8_lossy(&viewer.stderr));
    assert!(status.code().is_some_and(|c| c <= 1), "{status}");
    let seen: Value = serde_json::from_slice(&std::fs::read(&seen).unwrap()).unwrap();
    let reports: Vec<&Value> = seen["messages"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m[0] == "/is2l/report")
        .map(|m| &m[2])
        .collect();
    assert_eq!(reports.len(), 1, "one run shown");
    assert_eq!(reports[0]["seed"], 7, "run 2 of seeds 5, 6, 7");
    let plans = seen["messages"].as_array().unwrap().iter().filter(|m| m[0] == "/is2l/plan");
    assert_eq!(plans.filter(|m| m[2]["cause"] == "initial").count(), 1);
}

/// `planner sim serve --live`: the served kitchen, driven over DDS by this test as a controller
/// would drive it (a constant upward twist, stamped far ahead so lockstep steps on each), is seen
/// by the independent viewer: the run's channels, the kitchen on `/scene`, and on `/tf` the hand
/// exactly where the twist has taken it at every stamp. In a private network namespace, as every
/// DDS test; the viewer's venv is made outside it first (pip needs the network).
#[cfg(feature = "ros2")]
#[test]
fn a_served_kitchen_is_seen_live_as_the_twists_move_its_hand() {
    use planner_ros2::dds::{Node, Publication};
    use planner_ros2::msg::builtin_interfaces::Time;
    use planner_ros2::msg::geometry_msgs::{Twist, TwistStamped, Vector3};
    use planner_ros2::msg::std_msgs::Header;
    use std::time::{Duration, Instant};

    const NAME: &str = "a_served_kitchen_is_seen_live_as_the_twists_move_its_hand";
    const TEST: &str = "live_view::a_served_kitchen_is_seen_live_as_the_twists_move_its_hand";
    const UP: f64 = 0.05; // m/s, well under the kitchen's speed limit
    let Some(python) = viewer_for(TEST) else { return };
    if !crate::environment::in_private_network(TEST) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let seen = dir.path().join("seen.json");
    let node = Node::new(0).unwrap();
    let twists: Publication<TwistStamped> =
        node.publication("/servo_node/delta_twist_cmds").unwrap();
    let twist = TwistStamped {
        header: Header { stamp: Time::from_seconds(1e6), frame_id: "base_link".into() },
        twist: Twist { linear: Vector3 { x: 0.0, y: 0.0, z: UP }, ..Twist::default() },
    };
    let serve = ["serve", "domains/kitchen/scene.yaml", "--lockstep", "--max-time", "2"];
    let (mut server, addr, mut stderr) = start_live("sim", &serve);
    let mut viewer =
        Command::new(&python).arg(VIEWER).arg(format!("ws://{addr}")).arg(&seen).spawn().unwrap();
    let started = Instant::now();
    let status = loop {
        if let Some(status) = server.try_wait().unwrap() {
            break status;
        }
        if started.elapsed() > Duration::from_secs(120) {
            server.kill().unwrap();
            let _ = viewer.kill();
            panic!("{NAME}: sim serve still serving after 120 s");
        }
        twists.publish(twist.clone()).unwrap();
        std::thread::sleep(Duration::from_millis(10));
    };
    let viewed = viewer.wait().unwrap();
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut stderr, &mut rest).unwrap();
    assert!(viewed.success(), "the viewer failed");
    assert_eq!(status.code(), Some(0), "planner sim serve: {rest}");
    assert!(rest.contains("served 100 steps"), "{rest}");
    assert!(!rest.contains("dropped"), "a viewer keeping up misses nothing: {rest}");

    let seen: Value = serde_json::from_slice(&std::fs::read(&seen).unwrap()).unwrap();
    let topics: Vec<&str> =
        seen["channels"].as_array().unwrap().iter().map(|c| c["topic"].as_str().unwrap()).collect();
    let run_topics: Vec<&str> = executor::record::run_channels().iter().map(|c| c.topic).collect();
    assert_eq!(topics, run_topics, "the run's channels");
    let messages = seen["messages"].as_array().unwrap();
    let on = |topic: &'static str| messages.iter().filter(move |m| m[0] == topic).map(|m| &m[2]);
    // On /tf, the hand rises from its start at the twist's speed, stamp by stamp.
    let mut frames = BTreeMap::<String, usize>::new();
    let mut hands = 0;
    for tf in on("/tf") {
        for t in tf["transforms"].as_array().unwrap() {
            let child = t["child_frame_id"].as_str().unwrap();
            *frames.entry(child.to_string()).or_default() += 1;
            if child == "gripper" {
                let time = t["timestamp"]["sec"].as_f64().unwrap()
                    + t["timestamp"]["nsec"].as_f64().unwrap() * 1e-9;
                let p = &t["translation"];
                let at =
                    [p["x"].as_f64().unwrap(), p["y"].as_f64().unwrap(), p["z"].as_f64().unwrap()];
                let expected = [0.45, -0.15, 0.30 + UP * time];
                let off = (0..3).map(|k| (at[k] - expected[k]).abs()).fold(0.0, f64::max);
                assert!(off < 1e-6, "the hand at {at:?} at {time} s, not {expected:?}");
                hands += 1;
            }
        }
    }
    // Poses at least 0.05 s apart: every third period of 0.02 s, from 0 to 1.98 s.
    assert_eq!(hands, 34, "hand poses on /tf");
    // On /scene, the table, the hand and every object /tf places, and the hand's trail.
    let ids: Vec<&str> = on("/scene")
        .flat_map(|s| s["entities"].as_array().unwrap().iter())
        .map(|e| e["id"].as_str().unwrap())
        .collect();
    for frame in frames.keys().filter(|f| *f != "gripper") {
        assert!(ids.contains(&format!("object/{frame}").as_str()), "object/{frame}: {ids:?}");
    }
    for id in ["table", "gripper", "object/croissant", "object/pan", "path/0"] {
        assert!(ids.contains(&id), "{id}: {ids:?}");
    }
    assert!(on("/log").any(|l| l["message"] == "watching kitchen"), "the log says what it shows");
    assert!(on("/is2l/plan").next().is_none(), "no plan: the controller has it");
}
