#![no_main]

libfuzzer_sys::fuzz_target!(init: planner_fuzz::readers::seed_corpus("demo"), |bytes: &[u8]| {
    let _ = planner_fuzz::readers::demo(bytes);
});
