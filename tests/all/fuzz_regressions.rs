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
