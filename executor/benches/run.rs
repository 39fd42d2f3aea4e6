//! Benchmarks of `planner run` on the kitchen (experiment 3), in process:
//!
//! - `load`: the domain folder (PDDL, bindings, perception, scene, skills from the cache);
//! - `run`: one whole run (plan, 7 actions with random start poses, ~1200 control cycles);
//!   divided by its cycle count (printed once) this is the cost of one control cycle
//!   (observe, abstract, infer, step) with planning and monitoring included.
//!
//! `cargo bench -p executor --bench run`

use std::path::{Path, PathBuf};

use executor::{Executor, RunConfig, observer::RunObserver};

struct Quiet;
impl RunObserver for Quiet {}

fn problem() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../domains/kitchen/heat_croissant.pddl")
}

fn main() {
    if let Ok(executor) = Executor::load(&problem(), None)
        && let Ok(report) = executor.run(&RunConfig::default(), &mut Quiet)
    {
        eprintln!(
            "kitchen run: {} control cycles, {} actions, goal reached: {}",
            report.steps,
            report.actions.len(),
            report.goal_reached
        );
    }
    divan::main();
}

#[divan::bench(sample_count = 20)]
fn load() -> Executor {
    Executor::load(&problem(), None).expect("the kitchen loads")
}

#[divan::bench(sample_count = 30)]
fn run(bencher: divan::Bencher) {
    let executor = Executor::load(&problem(), None).expect("the kitchen loads");
    let config = RunConfig::default();
    bencher.bench_local(|| executor.run(&config, &mut Quiet).expect("the run completes"));
}
