//! The inputs the coverage-guided fuzzers (`fuzz/`, `cargo +nightly fuzz run TARGET`) found,
//! replayed on stable through the very entry points the fuzz targets call
//! (`fuzz/src/readers.rs`, included here): each found input, kept in
//! `fuzz/regressions/<target>/`, must give a value or an error that names its file, never a
//! panic. And each target's seeds (the repository's own files of its kind) must be read whole,
//! so a target that refused everything would fail here instead of fuzzing nothing.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use crate::fuzz_readers::{INPUT, TARGETS, repo, seeds};

#[test]
fn every_input_the_fuzzers_found_is_refused_with_its_file_named() {
    let mut replayed = 0;
    for &(target, read) in TARGETS {
        let dir = repo(&format!("fuzz/regressions/{target}"));
        for file in crate::fuzz_readers::files_under(&dir, |_| true) {
            let bytes = std::fs::read(&file).unwrap();
            if let Err(report) = read(&bytes) {
                // CDR messages arrive in no file; their errors name the message type instead.
                let names = if target == "cdr" { "msg/" } else { INPUT };
                assert!(report.contains(names), "{}: {report}", file.display());
            }
            replayed += 1;
        }
    }
    println!("replayed {replayed} inputs the fuzzers found");
}

#[test]
fn every_fuzz_target_reads_its_seeds_whole() {
    for &(target, read) in TARGETS {
        let seeds = seeds(target);
        assert!(!seeds.is_empty(), "{target} has no seeds");
        for (name, bytes) in seeds {
            if let Err(report) = read(&bytes) {
                panic!("{target}: the seed {name} is refused: {report}");
            }
        }
    }
}

/// An MCAP file: the magic, then `records` (opcode, content).
fn mcap(records: &[(u8, Vec<u8>)]) -> Vec<u8> {
    let mut bytes = b"\x89MCAP0\r\n".to_vec();
    for (opcode, content) in records {
        bytes.push(*opcode);
        bytes.extend((content.len() as u64).to_le_bytes());
        bytes.extend(content);
    }
    bytes
}

/// A header record: empty profile and library.
fn header() -> (u8, Vec<u8>) {
    (0x01, [0u32.to_le_bytes(), 0u32.to_le_bytes()].concat())
}

/// What `fuzz/regressions/demo/` found, made small: a channel's metadata key claiming 2 GB,
/// which the parser reserved before reading (an out-of-memory abort under a memory limit).
#[test]
fn an_mcap_string_longer_than_its_record_is_refused_before_allocating() {
    let mut channel = vec![1, 0, 0, 0]; // id 1, schema 0
    for s in ["/t", "json"] {
        channel.extend((s.len() as u32).to_le_bytes());
        channel.extend(s.as_bytes());
    }
    channel.extend(4u32.to_le_bytes()); // the metadata map's byte count
    channel.extend(2_000_000_000u32.to_le_bytes()); // its first key's length
    let bytes = mcap(&[header(), (0x04, channel)]);
    let err =
        skills::mcap_bounds::bounded_records(&bytes, std::path::Path::new("s.mcap")).unwrap_err();
    assert!(
        matches!(err, skills::Error::McapRecordSize { field: "string length", index: 1, .. }),
        "{err}"
    );
    assert!(err.to_string().contains("s.mcap: not a valid MCAP file: record 1"), "{err}");
}

/// What `fuzz/regressions/mcap_records/` found, made small: a record inside an uncompressed
/// chunk longer than the chunk (the reader's count underflowed: a panic with overflow checks).
#[test]
fn a_record_running_past_its_uncompressed_chunk_is_refused() {
    let inner = [vec![0x05], 1000u64.to_le_bytes().to_vec()].concat();
    let mut chunk = Vec::new();
    for word in [0u64, 0, inner.len() as u64] {
        chunk.extend(word.to_le_bytes()); // start and end times, uncompressed size
    }
    chunk.extend(0u32.to_le_bytes()); // crc: none
    chunk.extend(0u32.to_le_bytes()); // compression: "" (none)
    chunk.extend((inner.len() as u64).to_le_bytes());
    chunk.extend(&inner);
    let bytes = mcap(&[header(), (0x06, chunk)]);
    let err =
        skills::mcap_bounds::bounded_records(&bytes, std::path::Path::new("c.mcap")).unwrap_err();
    assert!(
        matches!(
            err,
            skills::Error::McapRecordSize { field: "record length inside the chunk", index: 1, .. }
        ),
        "{err}"
    );
}
