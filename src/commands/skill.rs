//! `planner skill show SKILL [--json]` and `planner skill eval SKILL --starts N --seed S [--json]`.

use std::path::PathBuf;

use skills::{EvalConfig, RolloutConfig, RolloutExecution, Skill, SkillSummary};

use crate::exit::{CommandResult, Exit, Failure};

#[derive(Debug, clap::Subcommand)]
pub enum SkillCommand {
    /// Print a learned skill's structure, sizes, coverage and learned arcs.
    Show {
        /// The skill file.
        skill: PathBuf,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Run closed-loop rollouts from perturbed starts over a free-space point model.
    Eval(EvalArgs),
}

#[derive(Debug, clap::Args)]
pub struct EvalArgs {
    /// The skill file.
    pub skill: PathBuf,
    /// Rollouts per effect (1 to 10,000, `skills::MAX_EVAL_STARTS`).
    #[arg(long, default_value_t = 100)]
    pub starts: usize,
    /// Seed of the start perturbations.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Starts are demonstrated starts displaced within ±SPREAD metres on each axis (0 to 1).
    #[arg(long, default_value_t = 0.10, value_name = "METRES")]
    pub spread: f64,
    /// A rollout succeeds within this distance of the demonstrated end relation, metres (at
    /// most 1).
    #[arg(long, default_value_t = 0.01, value_name = "METRES")]
    pub tolerance: f64,
    /// How each rollout executes the inferred movements: as `planner run` does (one control
    /// cycle at a time) or as the paper does (each movement in full).
    #[arg(long, value_enum, default_value_t = EvalExecution::PerCycle)]
    pub execution: EvalExecution,
    /// With `--execution per-cycle`: the longest move of one cycle, metres (the robot's speed
    /// limit times its control period; 0.5 m/s × 20 ms in the shipped robots).
    #[arg(long, default_value_t = skills::RUN_MAX_STEP, value_name = "METRES")]
    pub max_step: f64,
    /// With `--execution per-cycle`: a rollout ends after this many cycles without coming 3 mm
    /// closer to its end (0: never), as a run stalls after its binding's patience (4 s).
    #[arg(long, default_value_t = skills::RUN_PATIENCE_CYCLES, value_name = "CYCLES")]
    pub patience: usize,
    /// The most moves per rollout (at most 10,000, `skills::MAX_ROLLOUT_MOVES`): control
    /// cycles with `--execution per-cycle` (default 1500, the run's 30 s time-out), whole
    /// movements with `--execution paper` (default 60).
    #[arg(long)]
    pub max_moves: Option<usize>,
    /// A replayed state switch or carry start fires within this distance of the relation
    /// where the demonstration had it, metres (0 to 1).
    #[arg(long, default_value_t = 0.02, value_name = "METRES")]
    pub switch_tolerance: f64,
    /// A replayed attachment (a grasp) takes hold within this distance of the relation where
    /// the demonstration's did, metres (0 to 1; the shipped robots' grasp tolerance).
    #[arg(long, default_value_t = skills::RUN_GRASP_TOLERANCE, value_name = "METRES")]
    pub attach_tolerance: f64,
    /// A replayed carry ends, and its effect counts as reached, within this distance of the
    /// demonstrated displacement of the reference object, metres (0 to 1).
    #[arg(long, default_value_t = 0.02, value_name = "METRES")]
    pub object_tolerance: f64,
    /// Hold the high-level states and the reference object fixed instead of replaying each
    /// demonstration's state switches and carries.
    #[arg(long)]
    pub no_replay: bool,
    /// Exit 1 when an effect's success rate is below this fraction.
    #[arg(long, value_name = "RATE")]
    pub min_success: Option<f64>,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `planner skill eval --execution`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum EvalExecution {
    /// Infer every control cycle, each movement clipped to `--max-step`, as `planner run`.
    #[default]
    PerCycle,
    /// Execute each inferred movement in full before the next inference, as the paper.
    Paper,
}

pub fn run(command: SkillCommand) -> CommandResult {
    match command {
        SkillCommand::Show { skill, json } => show(&skill, json),
        SkillCommand::Eval(args) => eval(&args),
    }
}

fn show(path: &PathBuf, json: bool) -> CommandResult {
    let skill = Skill::load(path)?;
    let summary = SkillSummary::of(&skill, path);
    if json {
        crate::output::println(format_args!("{}", crate::output::json(&summary)?))?;
    } else {
        crate::output::print(&summary)?;
    }
    Ok(Exit::Success)
}

fn eval(args: &EvalArgs) -> CommandResult {
    if let Some(rate) = args.min_success
        && !(0.0..=1.0).contains(&rate)
    {
        return Err(Failure::config(format!(
            "--min-success {rate}: expected a fraction in [0, 1]"
        )));
    }
    let skill = Skill::load(&args.skill)?;
    let execution = match args.execution {
        EvalExecution::PerCycle => {
            RolloutExecution::PerCycle { max_step: args.max_step, patience: args.patience }
        }
        EvalExecution::Paper => RolloutExecution::WholeMoves,
    };
    let config = EvalConfig {
        starts: args.starts,
        seed: args.seed,
        spread: args.spread,
        rollout: RolloutConfig {
            tolerance: args.tolerance,
            max_moves: args.max_moves.unwrap_or_else(|| execution.default_max_moves()),
            execution,
            switch_tolerance: args.switch_tolerance,
            attach_tolerance: args.attach_tolerance,
            object_tolerance: args.object_tolerance,
            ..RolloutConfig::default()
        },
        replay: !args.no_replay,
    };
    let reports = skills::evaluate(&skill, &config)?;
    if args.json {
        crate::output::println(format_args!("{}", crate::output::json(&reports)?))?;
    } else {
        for r in &reports {
            crate::output::println(format_args!(
                "{}: {}/{} succeeded ({:.1}%); final error median {:.2} cm, max {:.2} cm; path length ratio median {:.2}; path RMSE median {:.2} cm; moves median {:.0}, max {:.0}; {} ran out of moves (limit {}); {} made no progress; {} stalled; {} moves from the neighbour fallback",
                r.effect,
                r.successes,
                r.starts,
                100.0 * r.success_rate,
                100.0 * r.final_error.median,
                100.0 * r.final_error.max,
                r.path_length_ratio.median,
                100.0 * r.path_rmse.median,
                r.moves.median,
                r.moves.max,
                r.move_limit,
                config.rollout.max_moves,
                r.no_progress,
                r.stalls.values().sum::<usize>(),
                r.fallback_moves
            ))?;
            if r.object_error.max.is_finite() {
                crate::output::println(format_args!(
                    "  pushed object: displacement error median {:.2} cm, max {:.2} cm",
                    100.0 * r.object_error.median,
                    100.0 * r.object_error.max
                ))?;
            }
            if r.events_missed > 0 {
                crate::output::println(format_args!(
                    "  {} rollouts ended before their demo's state switches and pushes had all happened",
                    r.events_missed
                ))?;
            }
            for (reason, count) in &r.stalls {
                crate::output::println(format_args!("  stalled {count}×: {reason}"))?;
            }
        }
    }
    let below = args.min_success.is_some_and(|m| reports.iter().any(|r| r.success_rate < m));
    Ok(if below { Exit::Negative } else { Exit::Success })
}
