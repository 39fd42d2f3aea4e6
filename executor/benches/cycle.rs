//! One control cycle of the kitchen (experiment 3) mid-action: observe the world (fresh sensor
//! noise), abstract it into facts, value the skill's high-level states, infer the movement from
//! the Bayesian networks (rim guard included) and step the world: [`executor::cycle::ActionCycle::cycle`].
//!
//! Each action is first run for 1 s (50 cycles) from the scene's start; every sample then runs
//! one cycle from a clone of that state (the clone is not timed), so all samples measure the
//! same mid-action cycle. The target (issue 5) is a median under 20 µs.
//!
//! `cargo bench -p executor --bench cycle`

use std::path::{Path, PathBuf};

use executor::{Executor, cycle::ActionCycle};

fn problem() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../domains/kitchen/heat_croissant.pddl")
}

fn main() {
    divan::main();
}

/// The cycle of `step` after 1 s of it.
fn mid_action<'a>(executor: &'a Executor, step: &str) -> ActionCycle<'a> {
    let mut cycle = executor.action_cycle(step, 1).expect("the step runs in the initial world");
    for _ in 0..50 {
        cycle.cycle().expect("the skill moves during its first second");
    }
    cycle
}

#[divan::bench(args = ["(press-on button stove4)", "(grasp croissant dish)"], sample_count = 200, sample_size = 50)]
fn cycle(bencher: divan::Bencher, step: &str) {
    let executor = Executor::load(&problem(), None).expect("the kitchen loads");
    let cycle = mid_action(&executor, step);
    bencher.with_inputs(|| cycle.clone()).bench_local_refs(|c| c.cycle());
}
