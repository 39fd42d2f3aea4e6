#![no_main]

libfuzzer_sys::fuzz_target!(init: planner_fuzz::readers::seed_corpus("skills_yaml"), |bytes: &[u8]| {
    let _ = planner_fuzz::readers::skills_yaml(bytes);
});
