//! A valid LZ4-compressed MCAP demonstration, written by an independent writer (the Python `mcap`
//! package, in a venv under `target/` made on first use: `tests/support/environment.rs`), is an
//! unsupported feature at the CLI (exit 34, naming the file), not an invalid file (31): the same
//! demonstration rewritten uncompressed by the same writer is learned.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::Path;
use std::process::Command;

const PLANNER: &str = env!("CARGO_BIN_EXE_planner");
const DEMO: &str = "domains/kitchen/demos/press/press-0.mcap";

/// Copies every schema, channel, message, metadata and attachment record of an MCAP file into a
/// new one with the given chunk compression (`lz4` or `none`).
const REWRITE: &str = r#"
import sys
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer
source, target, compression = sys.argv[1:4]
with open(source, "rb") as f, open(target, "wb") as out:
    reader = make_reader(f)
    summary = reader.get_summary()
    writer = Writer(out, compression=CompressionType[compression.upper()])
    writer.start(profile=reader.get_header().profile, library="python mcap")
    schemas = {0: 0}
    for id, s in summary.schemas.items():
        schemas[id] = writer.register_schema(s.name, s.encoding, s.data)
    channels = {}
    for id, c in summary.channels.items():
        channels[id] = writer.register_channel(c.topic, c.message_encoding, schemas[c.schema_id], c.metadata)
    count = 0
    for _, channel, m in reader.iter_messages(log_time_order=False):
        writer.add_message(channels[channel.id], m.log_time, m.data, m.publish_time, m.sequence)
        count += 1
    for m in reader.iter_metadata():
        writer.add_metadata(m.name, m.metadata)
    for a in reader.iter_attachments():
        writer.add_attachment(a.log_time, a.create_time, a.name, a.media_type, a.data)
    writer.finish()
with open(target, "rb") as f:
    reader = make_reader(f)
    assert sum(1 for _ in reader.iter_messages()) == count, "the copy reads back whole"
print(count)
"#;

#[test]
fn a_valid_lz4_compressed_demo_exits_34_and_the_same_demo_uncompressed_is_learned() {
    let test =
        "lz4_mcap::a_valid_lz4_compressed_demo_exits_34_and_the_same_demo_uncompressed_is_learned";
    let Some(python) =
        crate::environment::python_for(test, "mcap-lz4-venv", "mcap, lz4", "mcap==1.6.0")
    else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let demo = Path::new(env!("CARGO_MANIFEST_DIR")).join(DEMO);
    let rewrite = |compression: &str| {
        let path = dir.path().join(format!("press-{compression}.mcap"));
        let out = Command::new(&python)
            .args(["-c", REWRITE])
            .arg(&demo)
            .arg(&path)
            .arg(compression)
            .output()
            .unwrap();
        assert!(out.status.success(), "the writer: {}", String::from_utf8_lossy(&out.stderr));
        path
    };
    let learn = |demo: &Path| {
        let skill = dir.path().join("press.skill.json");
        Command::new(PLANNER).arg("learn").arg("--demos").arg(demo).arg("-o").arg(skill).output()
    };

    let plain = rewrite("none");
    let out = learn(&plain).unwrap();
    assert!(out.status.success(), "uncompressed: {}", String::from_utf8_lossy(&out.stderr));

    let lz4 = rewrite("lz4");
    let out = learn(&lz4).unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(34), "{stderr}");
    assert!(stderr.contains("press-lz4.mcap") && stderr.contains("lz4"), "{stderr}");
}
