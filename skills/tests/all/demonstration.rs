//! Demonstration types: validation, the MCAP round trip and every bad-input error, CSV import.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::Vector3;
use skills::{Demonstration, Error, demonstration::Sample};

fn sample(t: f64, x: f64) -> Sample {
    let mut objects = BTreeMap::new();
    objects.insert("croissant".to_owned(), Vector3::new(0.6, 0.1, 0.02));
    objects.insert("pan".to_owned(), Vector3::new(0.5, -0.2, 0.01));
    let mut states = BTreeMap::new();
    states.insert("grasped".to_owned(), if t > 0.5 { "true" } else { "false" }.to_owned());
    Sample {
        t,
        end_effector: Vector3::new(x, 0.05 * x, 0.3 - 0.1 * x),
        openness: 100.0 - 50.0 * t,
        objects,
        states,
    }
}

fn demo() -> Demonstration {
    let samples = (0..11).map(|k| sample(k as f64 * 0.1, 0.3 + 0.03 * k as f64)).collect();
    Demonstration::new("grasped", samples, "test").expect("valid demo")
}

#[test]
fn mcap_round_trip_is_exact_and_deterministic() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("demo.mcap");
    let original = demo();
    original.write_mcap(&path).expect("write");
    let back = Demonstration::read_mcap(&path).expect("read");
    assert_eq!(back.effect, original.effect);
    assert_eq!(back.samples.len(), original.samples.len());
    for (a, b) in back.samples.iter().zip(&original.samples) {
        assert!((a.t - b.t).abs() < 1e-9, "{} vs {}", a.t, b.t);
        assert_eq!(a.end_effector, b.end_effector);
        assert_eq!(a.openness, b.openness);
        assert_eq!(a.objects, b.objects);
        assert_eq!(a.states, b.states);
    }
    assert_eq!(back.origin, path.display().to_string());
    let again = original.to_mcap_bytes().expect("bytes");
    assert_eq!(again, std::fs::read(&path).expect("read bytes"), "same demo, same bytes");
    assert_eq!(back.sha256(), Demonstration::read_mcap(&path).expect("read").sha256());
}

#[test]
fn mcap_channels_follow_the_documented_layout() {
    let bytes = demo().to_mcap_bytes().expect("bytes");
    let summary = mcap::Summary::read(&bytes).expect("summary").expect("has summary");
    let mut topics: Vec<(String, String)> = summary
        .channels
        .values()
        .map(|c| (c.topic.clone(), c.schema.as_ref().map(|s| s.name.clone()).unwrap_or_default()))
        .collect();
    topics.sort();
    assert_eq!(
        topics,
        vec![
            ("/end_effector".to_owned(), "foxglove.PoseInFrame".to_owned()),
            ("/gripper".to_owned(), "is2l.GripperOpenness".to_owned()),
            ("/objects/croissant".to_owned(), "foxglove.PoseInFrame".to_owned()),
            ("/objects/pan".to_owned(), "foxglove.PoseInFrame".to_owned()),
            ("/states".to_owned(), "is2l.HighLevelStates".to_owned()),
        ]
    );
    for schema in summary.schemas.values() {
        assert_eq!(schema.encoding, "jsonschema");
        let parsed: serde_json::Value = serde_json::from_slice(&schema.data).expect("schema JSON");
        assert_eq!(parsed["title"], schema.name.as_str());
    }
}

#[test]
fn corrupt_and_truncated_mcap_are_refused_with_the_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    let bytes = demo().to_mcap_bytes().expect("bytes");
    let truncated = dir.path().join("truncated.mcap");
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).expect("write");
    let err = Demonstration::read_mcap(&truncated).expect_err("truncated");
    // The cut record runs past the end: refused by the size scan before the reader.
    assert!(matches!(err, Error::McapRecordSize { field: "record length", .. }), "{err}");
    assert!(err.to_string().contains("truncated.mcap"), "{err}");

    let garbage = dir.path().join("garbage.mcap");
    std::fs::write(&garbage, b"this is not an mcap file at all").expect("write");
    let err = Demonstration::read_mcap(&garbage).expect_err("garbage");
    assert!(matches!(err, Error::McapFormat { .. }), "{err}");

    // Flip bytes near the end of the compressed chunk (its CRC no longer matches).
    let summary = mcap::Summary::read(&bytes).expect("summary").expect("has summary");
    let chunk = &summary.chunk_indexes[0];
    let end = usize::try_from(chunk.chunk_start_offset + chunk.chunk_length).expect("offset");
    let mut flipped = bytes.clone();
    for b in &mut flipped[end - 24..end - 8] {
        *b ^= 0xa5;
    }
    let path = dir.path().join("flipped.mcap");
    std::fs::write(&path, &flipped).expect("write");
    let err = Demonstration::read_mcap(&path).expect_err("flipped");
    assert!(err.to_string().contains("flipped.mcap"), "{err}");
    // The record is named: the chunk, by its index, opcode and byte offset.
    assert!(
        matches!(&err, Error::McapRecord { opcode: 0x06, offset, .. } if *offset == chunk.chunk_start_offset),
        "{err:?}"
    );
    let at = format!("(opcode 0x06) at byte {}", chunk.chunk_start_offset);
    assert!(err.to_string().contains(&at), "{err}");

    let err = Demonstration::read_mcap(dir.path().join("absent.mcap")).expect_err("absent");
    assert!(matches!(err, Error::Io { .. }), "{err}");
}

/// An MCAP file with the given channels (topic, schema name, the JSON of all three messages).
fn handmade_mcap(with_metadata: bool, channels: &[(&str, &str, &str)]) -> Vec<u8> {
    let mut writer = mcap::Writer::new(std::io::Cursor::new(Vec::new())).expect("writer");
    let mut ids = Vec::new();
    for (topic, schema_name, _) in channels {
        let schema = writer.add_schema(schema_name, "jsonschema", b"{}").expect("schema");
        ids.push(writer.add_channel(schema, topic, "json", &BTreeMap::new()).expect("channel"));
    }
    if with_metadata {
        let mut metadata = BTreeMap::new();
        metadata.insert("effect".to_owned(), "pushed".to_owned());
        metadata.insert("format_version".to_owned(), "1".to_owned());
        metadata.insert("objects".to_owned(), "[]".to_owned());
        metadata.insert("states".to_owned(), "[]".to_owned());
        writer
            .write_metadata(&mcap::records::Metadata {
                name: "is2l.demonstration".to_owned(),
                metadata,
            })
            .expect("metadata");
    }
    for k in 0..3u32 {
        for (&channel_id, (_, _, json)) in ids.iter().zip(channels) {
            let header = mcap::records::MessageHeader {
                channel_id,
                sequence: k,
                log_time: u64::from(k) * 1000,
                publish_time: u64::from(k) * 1000,
            };
            // The third message of each channel carries the `BAD` variant when there is one.
            let json =
                if k == 2 { json.replace("BAD", "null") } else { json.replace("BAD", "0.5") };
            writer.write_to_known_channel(&header, json.as_bytes()).expect("message");
        }
    }
    writer.finish().expect("finish");
    writer.into_inner().into_inner()
}

const POSE: &str = r#"{"timestamp":{"sec":0,"nsec":0},"frame_id":"base","pose":{"position":{"x":0.1,"y":0.2,"z":0.3},"orientation":{"x":0,"y":0,"z":0,"w":1}}}"#;
const GRIPPER: &str = r#"{"timestamp":{"sec":0,"nsec":0},"openness":50}"#;
const STATES: &str = r#"{"timestamp":{"sec":0,"nsec":0},"states":{}}"#;

#[test]
fn missing_channel_and_metadata_are_named() {
    let path = Path::new("partial.mcap");
    let ee_only = [("/end_effector", "foxglove.PoseInFrame", POSE)];
    let err = Demonstration::from_mcap_bytes(&handmade_mcap(true, &ee_only), path)
        .expect_err("no gripper");
    assert!(matches!(err, Error::McapMissing { .. }), "{err}");
    assert!(err.to_string().contains("channel `/gripper`"), "{err}");
    assert!(err.to_string().contains("partial.mcap"), "{err}");

    let err =
        Demonstration::from_mcap_bytes(&handmade_mcap(false, &ee_only), path).expect_err("no meta");
    assert!(err.to_string().contains("metadata record `is2l.demonstration`"), "{err}");
}

#[test]
fn bad_message_is_named_by_channel_and_index() {
    let complete = [
        ("/end_effector", "foxglove.PoseInFrame", POSE),
        ("/gripper", "is2l.GripperOpenness", GRIPPER),
        ("/states", "is2l.HighLevelStates", STATES),
    ];
    let ok = Demonstration::from_mcap_bytes(&handmade_mcap(true, &complete), Path::new("ok.mcap"))
        .expect("a complete hand-made file reads");
    assert_eq!(ok.samples.len(), 3);
    assert_eq!(ok.samples[1].t, 1e-6);

    // A NaN written by a careless recorder comes out of a JSON encoder as null.
    let nan_pose = POSE.replace("\"x\":0.1", "\"x\":BAD");
    let bad = [
        ("/end_effector", "foxglove.PoseInFrame", nan_pose.as_str()),
        ("/gripper", "is2l.GripperOpenness", GRIPPER),
        ("/states", "is2l.HighLevelStates", STATES),
    ];
    let err = Demonstration::from_mcap_bytes(&handmade_mcap(true, &bad), Path::new("nan.mcap"))
        .expect_err("null x");
    assert!(matches!(err, Error::McapJson { .. }), "{err}");
    assert!(err.to_string().contains("message 2 on channel `/end_effector`"), "{err}");
    assert!(err.to_string().contains("nan.mcap"), "{err}");

    let wrong_schema = [
        ("/end_effector", "foxglove.PoseInFrame", POSE),
        ("/gripper", "foxglove.PoseInFrame", GRIPPER),
        ("/states", "is2l.HighLevelStates", STATES),
    ];
    let err = Demonstration::from_mcap_bytes(&handmade_mcap(true, &wrong_schema), Path::new("w"))
        .expect_err("wrong schema");
    assert!(err.to_string().contains("expected `is2l.GripperOpenness`"), "{err}");
}

#[test]
fn validation_refuses_each_bad_input() {
    let mut samples: Vec<Sample> = demo().samples;
    let err = Demonstration::new("e", samples[..1].to_vec(), "one").expect_err("one sample");
    assert!(matches!(err, Error::TooFewSamples { count: 1, .. }), "{err}");

    let mut nan = samples.clone();
    nan[3].end_effector.y = f64::NAN;
    let err = Demonstration::new("e", nan, "nan").expect_err("nan");
    assert!(matches!(err, Error::InvalidSample { index: 3, .. }), "{err}");
    assert!(err.to_string().contains("end-effector y"), "{err}");

    let mut inf = samples.clone();
    inf[2].objects.insert("pan".to_owned(), Vector3::new(0.0, f64::INFINITY, 0.0));
    let err = Demonstration::new("e", inf, "inf").expect_err("inf");
    assert!(err.to_string().contains("object `pan` y"), "{err}");

    let mut backwards = samples.clone();
    backwards[5].t = 0.1;
    let err = Demonstration::new("e", backwards, "back").expect_err("backwards");
    assert!(err.to_string().contains("time goes backwards"), "{err}");
    assert!(matches!(err, Error::InvalidSample { index: 5, .. }), "{err}");

    samples[4].objects.remove("croissant");
    let err = Demonstration::new("e", samples, "missing").expect_err("missing");
    assert!(
        matches!(err, Error::MissingObject { index: 4, ref object, .. } if object == "croissant")
    );

    let err = demo().require_object("dish").expect_err("dish");
    assert!(err.to_string().contains("`dish`"), "{err}");
    let err = demo().require_state("temperature").expect_err("temperature");
    assert!(err.to_string().contains("`temperature`"), "{err}");
}

const CSV: &str = "\
# a croissant grasp recorded elsewhere
# effect: grasped
t,ee_x,ee_y,ee_z,openness,croissant_x,croissant_y,croissant_z,state:grasped
0.0,0.30,0.00,0.30,100,0.6,0.1,0.02,false

0.5,0.45,0.05,0.15,100,0.6,0.1,0.02,false
1.0,0.60,0.10,0.05,0,0.6,0.1,0.02,true
";

#[test]
fn csv_import_reads_objects_states_and_effect() {
    let demo = Demonstration::from_csv_str(CSV, Path::new("g.csv"), None).expect("csv");
    assert_eq!(demo.effect, "grasped");
    assert_eq!(demo.samples.len(), 3);
    assert_eq!(demo.samples[2].end_effector, Vector3::new(0.6, 0.1, 0.05));
    assert_eq!(demo.samples[2].openness, 0.0);
    assert_eq!(demo.samples[1].objects["croissant"], Vector3::new(0.6, 0.1, 0.02));
    assert_eq!(demo.samples[2].states["grasped"], "true");
    let explicit =
        Demonstration::from_csv_str(CSV, Path::new("g.csv"), Some("other")).expect("csv");
    assert_eq!(explicit.effect, "other");
    // CSV and MCAP of the same content hash the same.
    let bytes = demo.to_mcap_bytes().expect("bytes");
    let back = Demonstration::from_mcap_bytes(&bytes, Path::new("g.mcap")).expect("back");
    assert_eq!(back.sha256(), demo.sha256());
}

#[test]
fn csv_errors_name_the_line() {
    let p = Path::new("bad.csv");
    let cases = [
        (CSV.replace("0.45,0.05", "0.45,abc"), "bad.csv:6", "not a number"),
        (CSV.replace("0.45,0.05", "0.45,NaN"), "bad.csv:6", "finite"),
        (CSV.replace(",false\n\n", ",false,7\n\n"), "bad.csv:4", "cells"),
        (CSV.replace("croissant_y", "croissant_q"), "bad.csv:3", "croissant_y"),
        (CSV.replace("t,ee_x", "time,ee_x"), "bad.csv:3", "header must start"),
        (CSV.replace("1.0,0.60", "0.2,0.60"), "bad.csv", "time goes backwards"),
        (CSV.replace("# effect: grasped\n", ""), "bad.csv:1", "no effect label"),
    ];
    for (text, place, what) in cases {
        let err = Demonstration::from_csv_str(&text, p, None).expect_err(what);
        let message = err.to_string();
        assert!(message.contains(place) && message.contains(what), "{message}");
    }
    let err = Demonstration::read_csv("does/not/exist.csv", Some("e")).expect_err("absent");
    assert!(matches!(err, Error::Io { .. }), "{err}");
}

/// An MCAP file with one message whose record, inside a zstd-compressed chunk, claims `length`
/// bytes: written with uncompressed chunks, the length patched, and the chunk's records
/// compressed again (the summary offsets go stale, which a linear read does not consult).
fn mcap_with_inner_record_length(length: u64) -> Vec<u8> {
    let mut writer = mcap::WriteOptions::new()
        .compression(None)
        .create(std::io::Cursor::new(Vec::new()))
        .expect("writer");
    let schema = writer.add_schema("foxglove.PoseInFrame", "jsonschema", b"{}").expect("schema");
    let id =
        writer.add_channel(schema, "/end_effector", "json", &BTreeMap::new()).expect("channel");
    let header =
        mcap::records::MessageHeader { channel_id: id, sequence: 0, log_time: 0, publish_time: 0 };
    writer.write_to_known_channel(&header, POSE.as_bytes()).expect("message");
    writer.finish().expect("finish");
    let bytes = writer.into_inner().into_inner();
    let u64_at = |at: usize| u64::from_le_bytes(bytes[at..at + 8].try_into().expect("8 bytes"));
    // The chunk: opcode 0x06, length, start and end time, uncompressed size and CRC, the
    // compression name (empty here), then the length of its records and the records.
    let mut at = 8;
    while bytes[at] != 0x06 {
        at += 9 + usize::try_from(u64_at(at + 1)).expect("length");
    }
    let chunk_end = at + 9 + usize::try_from(u64_at(at + 1)).expect("length");
    let records_at = at + 9 + 8 + 8 + 8 + 4 + 4;
    let mut records = bytes[records_at + 8..chunk_end].to_vec();
    // The message record inside: opcode 0x05, its length, channel id, sequence, times, data.
    let data_at = records.windows(POSE.len()).position(|w| w == POSE.as_bytes()).expect("data");
    let record_at = data_at - (1 + 8 + 2 + 4 + 8 + 8);
    assert_eq!(records[record_at], 0x05, "a message record");
    records[record_at + 1..record_at + 9].copy_from_slice(&length.to_le_bytes());
    let compressed = zstd::encode_all(records.as_slice(), 3).expect("zstd");
    let mut content = bytes[at + 9..at + 9 + 16].to_vec(); // start and end time
    content.extend((records.len() as u64).to_le_bytes()); // uncompressed size
    content.extend(0u32.to_le_bytes()); // CRC 0: not checked
    content.extend(4u32.to_le_bytes());
    content.extend(b"zstd");
    content.extend((compressed.len() as u64).to_le_bytes());
    content.extend(compressed);
    let mut out = bytes[..at].to_vec();
    out.push(0x06);
    out.extend((content.len() as u64).to_le_bytes());
    out.extend(content);
    out.extend(&bytes[chunk_end..]);
    out
}

#[test]
fn a_huge_record_length_inside_a_chunk_is_refused_without_allocating_it() {
    // Found by fuzzing: 5.6e14 bytes requested for one record inside a compressed chunk
    // aborted the process (the mcap crate's chunk flattener reserved them).
    let bytes = mcap_with_inner_record_length(0x0002_0000_0000_0003);
    let err = Demonstration::from_mcap_bytes(&bytes, Path::new("huge.mcap")).expect_err("huge");
    assert!(matches!(err, Error::McapRecord { opcode: 0x06, .. }), "{err}");
    assert!(err.to_string().contains("huge.mcap"), "{err}");
    // The same file with a sane length reads: the construction itself is sound.
    let sane =
        mcap_with_inner_record_length(u64::try_from(2 + 4 + 8 + 8 + POSE.len()).expect("len"));
    for record in mcap::read::ChunkFlattener::new(&sane).expect("reader") {
        if let Err(e) = record {
            panic!("{e:?}");
        }
    }
}

/// `bytes` (an MCAP file with zstd chunks) with every chunk's records recompressed as an LZ4
/// frame (uncompressed blocks, which any LZ4 reader decodes): a valid LZ4-compressed MCAP file.
fn as_lz4(bytes: &[u8]) -> Vec<u8> {
    let u64_at = |at: usize| u64::from_le_bytes(bytes[at..at + 8].try_into().expect("8 bytes"));
    let mut out = bytes[..8].to_vec();
    let mut at = 8;
    while at + 9 <= bytes.len() {
        let length = usize::try_from(u64_at(at + 1)).expect("length");
        let end = at + 9 + length;
        if bytes[at] != 0x06 {
            out.extend(&bytes[at..end]);
            if bytes[at] == 0x02 {
                out.extend(&bytes[end..]);
                break;
            }
            at = end;
            continue;
        }
        // start and end time, uncompressed size and CRC, then the compression's name.
        let head = &bytes[at + 9..at + 9 + 28];
        let name_len = u32::from_le_bytes(bytes[at + 37..at + 41].try_into().expect("4 bytes"));
        let records_at = at + 41 + name_len as usize + 8;
        let records = zstd::decode_all(&bytes[records_at..end]).expect("zstd");
        // An LZ4 frame: magic, FLG (version 1, independent blocks), BD (64 KiB blocks), the
        // header checksum of those two bytes, blocks stored uncompressed (high bit), an end mark.
        let mut frame = vec![0x04, 0x22, 0x4d, 0x18, 0x60, 0x40, 0x82];
        for block in records.chunks(64 * 1024) {
            let size = u32::try_from(block.len()).expect("block") | 0x8000_0000;
            frame.extend(size.to_le_bytes());
            frame.extend(block);
        }
        frame.extend(0u32.to_le_bytes());
        let mut content = head.to_vec();
        content.extend(3u32.to_le_bytes());
        content.extend(b"lz4");
        content.extend((frame.len() as u64).to_le_bytes());
        content.extend(frame);
        out.push(0x06);
        out.extend((content.len() as u64).to_le_bytes());
        out.extend(content);
        at = end;
    }
    out
}

/// A valid MCAP file compressed with LZ4 is an unsupported feature (exit 34), not a bad file:
/// this build reads zstd and uncompressed chunks only.
#[test]
fn an_lz4_compressed_mcap_is_unsupported_not_invalid() {
    let bytes = as_lz4(&demo().to_mcap_bytes().expect("bytes"));
    let err = Demonstration::from_mcap_bytes(&bytes, Path::new("lz4.mcap")).expect_err("lz4");
    assert!(
        matches!(&err, Error::McapUnsupported { compression, .. } if compression == "lz4"),
        "{err:?}"
    );
    let message = err.to_string();
    assert!(message.starts_with("lz4.mcap: the chunk at byte "), "{message}");
    assert!(message.contains("`lz4`, which this build does not read"), "{message}");
}

/// A CSV demonstration that is not UTF-8 is refused at the first bad byte's line and column.
#[test]
fn a_csv_demo_that_is_not_utf8_is_refused_at_its_place() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("bad.csv");
    std::fs::write(&path, b"# effect: e\nt,ee_x,ee_y,ee_z,openness\n0,0.1,0\xff,0,100\n")
        .expect("write");
    let err = Demonstration::read_csv(&path, None).expect_err("not UTF-8");
    let message = err.to_string();
    assert!(matches!(err, Error::NotUtf8 { .. }), "{err:?}");
    assert!(message.ends_with("bad.csv:3:8: not UTF-8 text (byte 45)"), "{message}");
}
