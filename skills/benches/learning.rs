//! Speed of learning a skill from 5 demonstrations: augmentation (10 waypoints, coarse 8³ and
//! fine 7³ vicinities, a diffeomorphism per phase), counting, both networks (target < 100 ms);
//! and the same with score-based structure learning.
//!
//! `cargo bench -p skills --bench learning`

use std::hint::black_box;

use skills::synthetic::reach_demos;
use skills::{Skill, SkillConfig, structure::Structure};

fn main() {
    divan::main();
}

#[divan::bench(sample_count = 20)]
fn five_demos_fixed_structure(bencher: divan::Bencher) {
    let demos = reach_demos(5, 7, "reached");
    let config = SkillConfig::builder("croissant").states(["grasped"]).build().expect("config");
    bencher.bench(|| black_box(Skill::learn(black_box(&demos), &config)));
}

#[divan::bench(sample_count = 10)]
fn five_demos_learned_structure(bencher: divan::Bencher) {
    let demos = reach_demos(5, 7, "reached");
    let config = SkillConfig::builder("croissant")
        .states(["grasped"])
        .structure(Structure::Learned)
        .build()
        .expect("config");
    bencher.bench(|| black_box(Skill::learn(black_box(&demos), &config)));
}
