//! The control loop's cost with the live view (`planner run --live`): one whole kitchen run
//! (~1200 control cycles) with no live view, with the server and no viewer, and with a
//! viewer connected and subscribed to every channel (a WebSocket client on loopback reading
//! everything, as Foxglove would). The three should differ by the messages' serialisation
//! only: the loop never waits for a viewer.
//!
//! `bash bench/live/run.sh` (makes the Python viewer's venv, then `cargo bench -p executor
//! --bench live`); `LIVE_VIEWER_PYTHON` names a Python with `websockets` for the viewer
//! written from the published protocol (`tests/support/live_viewer.py`).

use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use executor::{Executor, RunConfig, live::LiveServer};
use tungstenite::client::IntoClientRequest;
use tungstenite::http::HeaderValue;
use tungstenite::{Message, WebSocket};

fn problem() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../domains/kitchen/heat_croissant.pddl")
}

fn main() {
    let executor = Executor::load(&problem(), None).expect("the kitchen loads");
    let report = executor.run(&RunConfig::default(), &mut ()).expect("the run completes");
    // Each figure below is one whole run: divide by this for the time per control cycle.
    eprintln!("one run is {} control cycles", report.steps);
    divan::main();
}

#[divan::bench(sample_count = 15)]
fn without_live_view(bencher: divan::Bencher) {
    let executor = Executor::load(&problem(), None).expect("the kitchen loads");
    let config = RunConfig::default();
    bencher.bench_local(|| executor.run(&config, &mut ()).expect("the run completes"));
}

/// The same messages into an MCAP file (`--record`): what building the run's messages costs
/// whatever the sink.
#[divan::bench(sample_count = 15)]
fn recorded(bencher: divan::Bencher) {
    let executor = Executor::load(&problem(), None).expect("the kitchen loads");
    let config = RunConfig::default();
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("run.mcap");
    bencher.bench_local(|| {
        let mut recorder =
            executor::record::RunRecorder::create(&path).expect("the file is created");
        let report = executor.run(&config, &mut recorder).expect("the run completes");
        recorder.finish().expect("the file is written");
        report
    });
}

#[divan::bench(sample_count = 15)]
fn live_view_no_viewer(bencher: divan::Bencher) {
    let executor = Executor::load(&problem(), None).expect("the kitchen loads");
    let config = RunConfig::default();
    let server = LiveServer::bind("127.0.0.1:0").expect("loopback listens");
    bencher.bench_local(|| {
        let mut observer = server.observer();
        executor.run(&config, &mut observer).expect("the run completes")
    });
    server.finish();
}

/// A viewer on its own thread: subscribes to every channel and reads until told to stop.
fn viewer(addr: std::net::SocketAddr, stop: Arc<AtomicBool>, read: Arc<AtomicU64>) {
    let mut request = format!("ws://{addr}").into_client_request().expect("a request");
    request
        .headers_mut()
        .insert("Sec-WebSocket-Protocol", HeaderValue::from_static("foxglove.sdk.v1"));
    let stream = TcpStream::connect(addr).expect("the server accepts");
    let (mut ws, _): (WebSocket<TcpStream>, _) =
        tungstenite::client(request, stream).expect("the handshake succeeds");
    let mut subscribed = false;
    while !stop.load(Ordering::Relaxed) {
        match ws.read() {
            Ok(Message::Text(text)) if !subscribed && text.contains("\"advertise\"") => {
                let v: serde_json::Value = serde_json::from_str(&text).expect("JSON");
                let subs: Vec<_> = v["channels"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .map(|c| serde_json::json!({ "id": c["id"], "channelId": c["id"] }))
                    .collect();
                let msg = serde_json::json!({ "op": "subscribe", "subscriptions": subs });
                ws.send(Message::text(msg.to_string())).expect("subscribes");
                subscribed = true;
            }
            Ok(Message::Binary(_)) => {
                read.fetch_add(1, Ordering::Relaxed);
            }
            Ok(_) => {}
            Err(_) => break,
        }
    }
}

#[divan::bench(sample_count = 15)]
fn live_view_one_viewer(bencher: divan::Bencher) {
    let executor = Executor::load(&problem(), None).expect("the kitchen loads");
    let config = RunConfig::default();
    let server = LiveServer::bind("127.0.0.1:0").expect("loopback listens");
    let (stop, read) = (Arc::new(AtomicBool::new(false)), Arc::new(AtomicU64::new(0)));
    let client = {
        let (addr, stop, read) = (server.local_addr(), Arc::clone(&stop), Arc::clone(&read));
        std::thread::spawn(move || viewer(addr, stop, read))
    };
    assert!(server.wait_for_viewer(&AtomicBool::new(false)));
    bencher.bench_local(|| {
        let mut observer = server.observer();
        executor.run(&config, &mut observer).expect("the run completes")
    });
    stop.store(true, Ordering::Relaxed);
    let stats = server.finish();
    let _ = client.join();
    eprintln!(
        "viewer read {} messages of {} published, {} dropped",
        read.load(Ordering::Relaxed),
        stats.published,
        stats.dropped
    );
}

/// The viewer the tests use, Python `websockets` written from the published protocol: the
/// cost of a real client subscribed to every channel, decoding every message.
#[divan::bench(sample_count = 15)]
fn live_view_python_viewer(bencher: divan::Bencher) {
    let python = std::env::var("LIVE_VIEWER_PYTHON")
        .expect("LIVE_VIEWER_PYTHON names a Python with websockets (bench/live/run.sh sets it)");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/support/live_viewer.py");
    let executor = Executor::load(&problem(), None).expect("the kitchen loads");
    let config = RunConfig::default();
    let server = LiveServer::bind("127.0.0.1:0").expect("loopback listens");
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out = dir.path().join("seen.json");
    let mut client = std::process::Command::new(python)
        .arg(script)
        .arg(format!("ws://{}", server.local_addr()))
        .arg(&out)
        .spawn()
        .expect("the Python viewer starts");
    assert!(server.wait_for_viewer(&AtomicBool::new(false)));
    bencher.bench_local(|| {
        let mut observer = server.observer();
        executor.run(&config, &mut observer).expect("the run completes")
    });
    let stats = server.finish();
    assert!(client.wait().expect("the viewer ends").success(), "the Python viewer failed");
    let seen: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&out).expect("the viewer wrote what it saw"))
            .expect("JSON");
    eprintln!(
        "Python viewer read {} messages of {} published, {} dropped",
        seen["messages"].as_array().map_or(0, Vec::len),
        stats.published,
        stats.dropped
    );
}
