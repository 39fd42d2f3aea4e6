//! `planner experiment`: one of the paper's experiments over many seeds, in parallel, with a
//! progress bar, printing the paper's table (or `--json`). Exit 0 when every run of every
//! problem reached its goal, 1 otherwise, 130 when SIGINT or SIGTERM stopped it (the runs under
//! way stop at their next control cycle; the table covers the runs made).

use std::path::PathBuf;

use executor::{Executor, Experiment, RunConfig, Summary, maze_final_error, run_seeds_until};

use crate::commands::run::PerturbArgs;
use crate::exit::{CommandResult, Exit, Failure};

#[derive(Debug, clap::Args)]
pub struct ExperimentArgs {
    /// heat-croissant (experiment 3), maze1 or maze2 (experiment 1), perturbation-tests
    /// (experiment 2).
    pub input: String,
    /// Runs (seeds) per problem.
    #[arg(long, default_value_t = 10)]
    pub runs: usize,
    /// The first seed; run i uses seed + i.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    #[command(flatten)]
    pub perturb: PerturbArgs,
    /// The folder holding the domain folders (kitchen/, maze/).
    #[arg(long, default_value = "domains")]
    pub domains: PathBuf,
    /// Replans allowed per run.
    #[arg(long, default_value_t = 5, value_name = "K")]
    pub max_replans: usize,
    /// Print the summaries (with every run's report) as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: ExperimentArgs) -> CommandResult {
    let experiment = Experiment::parse(&args.input)?;
    if args.runs == 0 {
        return Err(Failure::config("--runs must be at least 1"));
    }
    let problems = experiment.problems(&args.domains);
    let bar = indicatif::ProgressBar::new((args.runs * problems.len()) as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg:24} [{bar:40}] {pos}/{len} runs ({elapsed})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    if args.json {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let mut summaries = Vec::new();
    for (name, problem, perturbation) in problems {
        if crate::signals::stopped() {
            break;
        }
        bar.set_message(name.clone());
        let executor = Executor::load(&problem, None)?;
        let config = RunConfig {
            perturbations: perturbation.unwrap_or_else(|| args.perturb.source()),
            max_replans: args.max_replans,
            ..RunConfig::default()
        };
        let stop = crate::signals::stop_flag();
        let reports =
            run_seeds_until(&executor, &config, args.seed, args.runs, &|| bar.inc(1), stop)?;
        let errors = if matches!(experiment, Experiment::Maze(_)) {
            reports.iter().filter_map(|r| maze_final_error(&executor, r)).collect()
        } else {
            Vec::new()
        };
        summaries.push(Summary::new(name, reports, errors));
    }
    bar.finish_and_clear();
    if args.json {
        let text = crate::output::json(&summaries)?;
        crate::output::println(format_args!("{text}"))?;
    } else {
        for s in &summaries {
            crate::output::print(format_args!("{s}"))?;
        }
    }
    let all = summaries.iter().all(|s| s.successes == s.runs);
    Ok(if crate::signals::stopped() {
        Exit::Interrupted
    } else if all {
        Exit::Success
    } else {
        Exit::Negative
    })
}
