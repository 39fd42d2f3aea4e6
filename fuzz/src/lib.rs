//! The fuzz targets' entry points (`readers`), one per reader a user's file reaches; each target
//! in `fuzz_targets/` is a line that hands libFuzzer's bytes to one of them.

pub mod readers;
