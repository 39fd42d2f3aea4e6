//! `planner experiment`: one of the paper's experiments over many seeds, in parallel, with a
//! progress bar, printing the paper's table (or `--json`). Exit 0 when every run of every
//! problem reached its goal, 1 otherwise, 130 when SIGINT or SIGTERM stopped it (the runs under
//! way stop at their next control cycle; the table covers the runs made). `--shard K/N` makes
//! only shard K's runs (`executor::shard`) and `--json` then prints them as
//! `executor::shard_results::ShardResults`; `planner experiment merge` prints the unsharded
//! table (or JSON) from every shard's.

use std::path::{Path, PathBuf};

use executor::{
    Executor, RunConfig,
    experiment::{
        Experiment, ExperimentProblem, ExperimentSummary, OpenRobot, maze_final_error,
        run_indices_on,
    },
    shard::Shard,
    shard_results::ShardResults,
};

use crate::commands::run::{PerturbArgs, RobotFlag};
use crate::exit::{CommandResult, Exit, Failure};

#[derive(Debug, clap::Args)]
#[command(
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true,
    disable_help_subcommand = true
)]
pub struct ExperimentArgs {
    #[command(subcommand)]
    pub command: Option<ExperimentCommand>,
    /// heat-croissant (experiment 3), maze1 or maze2 (experiment 1), perturbation-tests
    /// (experiment 2), kitchen-layouts (experiment 3 in generated kitchens), or a problem file
    /// (PDDL or YAML) of any domain folder.
    #[arg(required = true)]
    pub input: Option<String>,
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
    /// Print the summaries (with every run's report) as JSON; with --shard, the shard's runs,
    /// each with its run number, problem and seed, for `planner experiment merge`.
    #[arg(long)]
    pub json: bool,
    /// Make only shard K of N of the runs (K from 1 to N, as `#SBATCH --array=1-N` numbers
    /// them): the runs numbered K-1 modulo N, counting as --live-run does. Each run keeps its
    /// seed, so the shards' --json merged by `planner experiment merge` equal the unsharded
    /// experiment's.
    #[arg(long, value_name = "K/N", value_parser = executor::shard::parse_numbers)]
    pub shard: Option<(usize, usize)>,
    /// The world of every run: the simulator of the scene, or the scene in the MuJoCo physics
    /// engine (a build with the `mujoco` feature); a ROS 2 robot runs one run at a time, with
    /// `planner run --robot ros2`.
    #[arg(long, value_enum, default_value_t = RobotFlag::Sim)]
    pub robot: RobotFlag,
}

#[derive(Debug, clap::Subcommand)]
pub enum ExperimentCommand {
    /// Merge the --json of every shard of an experiment (`--shard K/N`) into the table (or
    /// --json) the unsharded experiment prints.
    Merge(MergeArgs),
}

#[derive(Debug, clap::Args)]
pub struct MergeArgs {
    /// The shards' --json files, in any order; together they hold every run once.
    #[arg(required = true, value_name = "SHARD.json")]
    pub files: Vec<PathBuf>,
    /// Print the summaries (with every run's report) as JSON, as the unsharded experiment's
    /// --json.
    #[arg(long)]
    pub json: bool,
    /// Draw success, replans and the fallback share per problem as SVG, as the unsharded
    /// experiment's --plot.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// The world each run of `--robot` opens.
// The openers return the executor's own error type, as its run functions do.
#[allow(clippy::result_large_err)]
fn opener(robot: RobotFlag) -> Result<Box<OpenRobot<'static>>, Failure> {
    match robot {
        RobotFlag::Sim => Ok(Box::new(executor::experiment::open_simulated)),
        RobotFlag::Ros2 => Err(Failure::config(
            "--robot ros2 drives one arm: run the problem with `planner run --robot ros2`",
        )),
        #[cfg(feature = "mujoco")]
        RobotFlag::Mujoco => Ok(Box::new(|executor: &Executor, config: &RunConfig| {
            Ok(Box::new(crate::commands::run::mujoco_world(executor, config)?)
                as Box<dyn executor::Robot>)
        })),
        #[cfg(not(feature = "mujoco"))]
        RobotFlag::Mujoco => Err(crate::commands::run::without_mujoco()),
    }
}

pub fn run(args: ExperimentArgs) -> CommandResult {
    if let Some(ExperimentCommand::Merge(merge_args)) = args.command {
        return merge(merge_args);
    }
    // clap requires INPUT without a subcommand.
    let input = args.input.clone().unwrap_or_default();
    let experiment = Experiment::parse(&input, args.layouts)?;
    let open = opener(args.robot)?;
    if args.runs == 0 {
        return Err(Failure::config("--runs must be at least 1"));
    }
    if !(1..=1000).contains(&args.layouts) {
        return Err(Failure::config(format!("--layouts {}: expected 1 to 1000", args.layouts)));
    }
    let shard = match args.shard {
        Some((k, n)) => Some(Shard::new(k, n).map_err(executor::Error::from)?),
        None => None,
    };
    // The generated layouts' problems and scenes live here until the runs are done.
    let scratch = tempfile::tempdir()
        .map_err(|source| executor::Error::Write { path: std::env::temp_dir(), source })?;
    let domains = match &experiment {
        Experiment::Problem(_) => PathBuf::new(),
        Experiment::Maze(_) => domains_folder(args.domains.as_deref(), "maze")?,
        _ => domains_folder(args.domains.as_deref(), "kitchen")?,
    };
    let problems = experiment.problems(&domains, scratch.path())?;
    let total = args.runs * problems.len();
    check_shard(shard, total, args.live.live.is_some().then_some(args.live_run))?;
    let runs = shard.unwrap_or_default();
    let mut results = ShardResults::new(
        &input,
        settings(&args, &experiment),
        runs,
        args.seed,
        args.runs,
        problems.iter().map(|p| p.name.clone()).collect(),
    );
    let live = args.live.serve()?;
    let bar = indicatif::ProgressBar::new(runs.len(total) as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg:24} [{bar:40}] {pos}/{len} runs ({elapsed})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    if args.json {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    for (p, ExperimentProblem { name, problem, domain, perturbation }) in
        problems.into_iter().enumerate()
    {
        if crate::signals::stopped() {
            break;
        }
        let indices = runs.problem_runs(p, args.runs);
        // A shard that holds none of this problem's runs does not load it.
        if indices.is_empty() {
            continue;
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
                let reports = run_indices_on(
                    &executor,
                    &config,
                    args.seed,
                    &indices,
                    &done,
                    stop,
                    Some((k, &mut view)),
                    &*open,
                );
                // The last path of the run shown.
                drop(view.into_sink());
                reports?
            }
            _ => {
                run_indices_on(&executor, &config, args.seed, &indices, &done, stop, None, &*open)?
            }
        };
        for report in reports {
            let error = if matches!(experiment, Experiment::Maze(_)) {
                maze_final_error(&executor, &report)
            } else {
                None
            };
            results.push(p, report, error);
        }
    }
    bar.finish_and_clear();
    crate::commands::run::finish_live(live, args.json);
    let summaries = results.summaries();
    if let Some(plot) = &args.plot {
        executor::experiment_plot::plot_experiment(
            &format!("planner experiment {input}"),
            &summaries,
            plot,
        )?;
        if !args.json {
            eprintln!("plotted {}", plot.display());
        }
    }
    match shard {
        Some(_) if args.json => {
            let text = crate::output::json(&results)?;
            crate::output::println(format_args!("{text}"))?;
        }
        Some(shard) => {
            let made: Vec<usize> = results.runs.iter().map(|r| r.run).collect();
            crate::output::println(format_args!(
                "shard {shard} of {input}: {} of the experiment's {total} runs ({} {}); \
                 `planner experiment merge` merges the shards' --json",
                made.len(),
                if made.len() == 1 { "run" } else { "runs" },
                listed(&made)
            ))?;
            print_summaries(&summaries, false)?;
        }
        None => print_summaries(&summaries, args.json)?,
    }
    Ok(outcome(&summaries))
}

/// Refuses a shard that holds none of the experiment's `total` runs, and a `--live-run` outside
/// it (or outside the experiment).
fn check_shard(shard: Option<Shard>, total: usize, live_run: Option<usize>) -> Result<(), Failure> {
    if let Some(shard) = shard.filter(|s| s.is_empty(total)) {
        return Err(Failure::config(format!(
            "--shard {shard}: the experiment makes {total} runs, so the shards beyond {total} \
             hold none (split it into at most {total} shards)"
        )));
    }
    let Some(k) = live_run else { return Ok(()) };
    if k >= total {
        return Err(Failure::config(format!(
            "--live-run {k}: the experiment makes {total} runs (0 to {})",
            total - 1
        )));
    }
    match shard {
        Some(shard) if !shard.contains(k) => {
            let runs: Vec<usize> = shard.runs(total).collect();
            Err(Failure::config(format!(
                "--live-run {k}: run {k} is in shard {}, not in --shard {shard} (its runs: {})",
                shard.holding(k),
                listed(&runs)
            )))
        }
        _ => Ok(()),
    }
}

/// The flags that decide an experiment's runs besides its name, `--runs` and `--seed`, as a
/// shard's results name them: shards merge only when these are the same.
fn settings(args: &ExperimentArgs, experiment: &Experiment) -> String {
    use clap::ValueEnum;
    let name = |value: &dyn Fn() -> Option<clap::builder::PossibleValue>| {
        value().map(|v| v.get_name().to_string()).unwrap_or_default()
    };
    let mut flags = Vec::new();
    if matches!(experiment, Experiment::KitchenLayouts { .. }) {
        flags.push(format!("--layouts {}", args.layouts));
    }
    if let Some(perturb) = &args.perturb.perturb {
        flags.push(format!("--perturb {perturb}"));
        if perturb == "random" {
            flags.push(format!("--random-count {}", args.perturb.random_count));
        }
    }
    if let Some(domains) = &args.domains {
        flags.push(format!("--domains {}", domains.display()));
    }
    let skill_loop = &args.skill_loop;
    let fallback = if skill_loop.no_fallback {
        "none".to_string()
    } else {
        name(&|| skill_loop.fallback.to_possible_value())
    };
    flags.push(format!("--execution {}", name(&|| skill_loop.execution.to_possible_value())));
    flags.push(format!("--fallback {fallback}"));
    if skill_loop.no_repellers {
        flags.push("--no-repellers".into());
    }
    flags.push(format!("--max-replans {}", args.max_replans));
    flags.push(format!("--robot {}", name(&|| args.robot.to_possible_value())));
    flags.join(" ")
}

/// `planner experiment merge`: the unsharded experiment's table or JSON from its shards'.
fn merge(args: MergeArgs) -> CommandResult {
    if let Some(plot) = &args.plot {
        let inputs: Vec<&Path> = args.files.iter().map(PathBuf::as_path).collect();
        crate::output::refuse_overwriting(plot, &inputs)?;
    }
    let mut files = Vec::new();
    for path in &args.files {
        files.push((path.clone(), ShardResults::read(path)?));
    }
    let merged = ShardResults::merge(files).map_err(executor::Error::from)?;
    let summaries = merged.summaries();
    if let Some(plot) = &args.plot {
        executor::experiment_plot::plot_experiment(
            &format!("planner experiment {}", merged.experiment),
            &summaries,
            plot,
        )?;
        if !args.json {
            eprintln!("plotted {}", plot.display());
        }
    }
    print_summaries(&summaries, args.json)?;
    Ok(outcome(&summaries))
}

/// The experiment's table, or its JSON: each problem's summary, and the total over several.
fn print_summaries(summaries: &[ExperimentSummary], json: bool) -> Result<(), Failure> {
    if json {
        let text = crate::output::json(&summaries)?;
        return crate::output::println(format_args!("{text}"));
    }
    for s in summaries {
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
    Ok(())
}

/// 0 when every run reached its goal, 1 otherwise, the signal's code when one stopped it.
fn outcome(summaries: &[ExperimentSummary]) -> Exit {
    if crate::signals::stopped() {
        crate::signals::exit_code()
    } else if summaries.iter().all(|s| s.successes == s.runs) {
        Exit::Success
    } else {
        Exit::Negative
    }
}

/// Run numbers, the first few then `…` and the last: `0, 3, 6, 9, …, 27`.
fn listed(runs: &[usize]) -> String {
    const MOST: usize = 8;
    let mut text: Vec<String> = runs.iter().take(MOST).map(ToString::to_string).collect();
    if runs.len() > MOST + 1 {
        text.push("…".into());
    }
    if let Some(last) = runs.last().filter(|_| runs.len() > MOST) {
        text.push(last.to_string());
    }
    text.join(", ")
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
