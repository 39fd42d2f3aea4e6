//! `planner experiment`: one of the paper's experiments over many seeds, in parallel, with a
//! progress bar, printing the paper's table (or `--json`). Exit 0 when every run of every
//! problem reached its goal, 1 otherwise, 130 when SIGINT or SIGTERM stopped it (the runs under
//! way stop at their next control cycle; the table covers the runs made).

use std::path::{Path, PathBuf};

use executor::{
    Executor, RunConfig,
    experiment::{
        Experiment, ExperimentProblem, ExperimentSummary, maze_final_error, run_seeds_until,
        run_seeds_watched,
    },
};

use crate::commands::run::PerturbArgs;
use crate::exit::{CommandResult, Exit, Failure};

#[derive(Debug, clap::Args)]
pub struct ExperimentArgs {
    /// heat-croissant (experiment 3), maze1 or maze2 (experiment 1), perturbation-tests
    /// (experiment 2), kitchen-layouts (experiment 3 in generated kitchens), or a problem file
    /// (PDDL or YAML) of any domain folder.
    pub input: String,
    /// kitchen-layouts: how many layouts (seeds 1 to N of sim::kitchen_layout::KitchenLayout), 1 to 1000.
    #[arg(long, default_value_t = 20, value_name = "N")]
    pub layouts: u64,
    /// Runs (seeds) per problem.
    #[arg(long, default_value_t = 10)]
    pub runs: usize,
    /// The first seed; run i uses seed + i.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    #[command(flatten)]
    pub perturb: PerturbArgs,
    /// The folder holding the built-in experiments' domain folders (kitchen/, maze/); by
    /// default `./domains` when it has the one the experiment needs, else the `domains/` of the
    /// source tree this planner was built from (so an installed planner runs them from any
    /// folder).
    #[arg(long, value_name = "DIR")]
    pub domains: Option<PathBuf>,
    #[command(flatten)]
    pub skill_loop: crate::commands::run::LoopArgs,
    /// Replans allowed per run.
    #[arg(long, default_value_t = 5, value_name = "K")]
    pub max_replans: usize,
    #[command(flatten)]
    pub live: crate::commands::run::LiveArgs,
    /// With --live: which run to show, counting from 0 over the problems in order and each
    /// problem's seeds in order (run K of a single problem has seed --seed + K).
    #[arg(long, default_value_t = 0, value_name = "K", requires = "live")]
    pub live_run: usize,
    /// Draw success, replans and the fallback share per problem (per seed for one problem) as
    /// SVG.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Print the summaries (with every run's report) as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: ExperimentArgs) -> CommandResult {
    let experiment = Experiment::parse(&args.input, args.layouts)?;
    if args.runs == 0 {
        return Err(Failure::config("--runs must be at least 1"));
    }
    if !(1..=1000).contains(&args.layouts) {
        return Err(Failure::config(format!("--layouts {}: expected 1 to 1000", args.layouts)));
    }
    // The generated layouts' problems and scenes live here until the runs are done.
    let scratch = tempfile::tempdir()
        .map_err(|source| executor::Error::Write { path: std::env::temp_dir(), source })?;
    let domains = match &experiment {
        Experiment::Problem(_) => PathBuf::new(),
        Experiment::Maze(_) => domains_folder(args.domains.as_deref(), "maze")?,
        _ => domains_folder(args.domains.as_deref(), "kitchen")?,
    };
    let problems = experiment.problems(&domains, scratch.path())?;
    if args.live.live.is_some() && args.live_run >= args.runs * problems.len() {
        return Err(Failure::config(format!(
            "--live-run {}: the experiment makes {} runs (0 to {})",
            args.live_run,
            args.runs * problems.len(),
            args.runs * problems.len() - 1
        )));
    }
    let live = args.live.serve()?;
    let bar = indicatif::ProgressBar::new((args.runs * problems.len()) as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg:24} [{bar:40}] {pos}/{len} runs ({elapsed})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    if args.json {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let mut summaries = Vec::new();
    for (p, ExperimentProblem { name, problem, domain, perturbation }) in
        problems.into_iter().enumerate()
    {
        if crate::signals::stopped() {
            break;
        }
        bar.set_message(name.clone());
        let stop = skills::stop::Stop::on(crate::signals::stop_flag());
        let folder = executor::DomainFolder::of_problem(&problem, domain.as_deref());
        let reader = super::bag::folder_demo_reader(&folder);
        // Learning a skill no cache holds shows on the experiment's bar.
        let executor = Executor::load_with(
            &problem,
            domain.as_deref(),
            &reader,
            stop,
            &mut |skill, done, total| {
                bar.set_message(format!("{name}: learning {skill} {done}/{total}"));
            },
        )?;
        bar.set_message(name.clone());
        let config = args.skill_loop.apply(RunConfig {
            perturbations: perturbation.unwrap_or_else(|| args.perturb.source()),
            max_replans: args.max_replans,
            ..RunConfig::default()
        });
        let stop = crate::signals::stop_flag();
        let done = || bar.inc(1);
        let watched = args.live_run.checked_sub(p * args.runs).filter(|&k| k < args.runs);
        let reports = match (live.as_ref(), watched) {
            (Some(server), Some(k)) => {
                let mut view = server.observer();
                let reports = run_seeds_watched(
                    &executor,
                    &config,
                    args.seed,
                    args.runs,
                    &done,
                    stop,
                    Some((k, &mut view)),
                );
                // The last path of the run shown.
                drop(view.into_sink());
                reports?
            }
            _ => run_seeds_until(&executor, &config, args.seed, args.runs, &done, stop)?,
        };
        let errors = if matches!(experiment, Experiment::Maze(_)) {
            reports.iter().filter_map(|r| maze_final_error(&executor, r)).collect()
        } else {
            Vec::new()
        };
        summaries.push(ExperimentSummary::new(name, reports, errors));
    }
    bar.finish_and_clear();
    crate::commands::run::finish_live(live, args.json);
    if let Some(plot) = &args.plot {
        executor::experiment_plot::plot_experiment(
            &format!("planner experiment {}", args.input),
            &summaries,
            plot,
        )?;
        if !args.json {
            eprintln!("plotted {}", plot.display());
        }
    }
    if args.json {
        let text = crate::output::json(&summaries)?;
        crate::output::println(format_args!("{text}"))?;
    } else {
        for s in &summaries {
            crate::output::print(format_args!("{s}"))?;
        }
        if summaries.len() > 1 {
            let runs: usize = summaries.iter().map(|s| s.runs).sum();
            let successes: usize = summaries.iter().map(|s| s.successes).sum();
            let (low, high) = executor::experiment::wilson_interval(successes, runs);
            crate::output::println(format_args!(
                "all {} problems: {successes}/{runs} runs reached the goal (95% Wilson interval {:.1}%–{:.1}%)",
                summaries.len(),
                100.0 * low,
                100.0 * high
            ))?;
        }
    }
    let all = summaries.iter().all(|s| s.successes == s.runs);
    Ok(if crate::signals::stopped() {
        crate::signals::exit_code()
    } else if all {
        Exit::Success
    } else {
        Exit::Negative
    })
}

/// Where the built-in experiments' domain folders are: `given` as it is (loading names any file
/// missing there), else the first of `./domains` and the source tree's that holds the folder
/// `needs`; refused, naming where it looked, when neither does.
fn domains_folder(given: Option<&Path>, needs: &str) -> Result<PathBuf, Failure> {
    if let Some(dir) = given {
        return Ok(dir.to_path_buf());
    }
    let candidates =
        [PathBuf::from("domains"), Path::new(env!("CARGO_MANIFEST_DIR")).join("domains")];
    candidates.iter().find(|dir| dir.join(needs).is_dir()).cloned().ok_or_else(|| {
        let looked: Vec<String> = candidates.iter().map(|d| d.display().to_string()).collect();
        Failure::config(format!(
            "the built-in experiment needs the domain folder {needs}/; looked in {} (give \
             --domains DIR)",
            looked.join(" and ")
        ))
    })
}
