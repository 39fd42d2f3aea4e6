#![no_main]

libfuzzer_sys::fuzz_target!(init: planner_fuzz::readers::seed_corpus("mcap_records"), |bytes: &[u8]| {
    let _ = planner_fuzz::readers::mcap_records(bytes);
});
