//! `planner skill show SKILL [--json]` and `planner skill eval SKILL --starts N --seed S [--json]`.

use std::path::PathBuf;

use skills::{EvalConfig, RolloutConfig, Skill, SkillSummary};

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
    /// The most moves per rollout (at most 10,000, `skills::MAX_ROLLOUT_MOVES`).
    #[arg(long, default_value_t = 60)]
    pub max_moves: usize,
    /// A replayed state switch or carry start fires within this distance of the relation
    /// where the demonstration had it, metres (0 to 1).
    #[arg(long, default_value_t = 0.02, value_name = "METRES")]
    pub switch_tolerance: f64,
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
    let config = EvalConfig {
        starts: args.starts,
        seed: args.seed,
        spread: args.spread,
        rollout: RolloutConfig {
            tolerance: args.tolerance,
            max_moves: args.max_moves,
            switch_tolerance: args.switch_tolerance,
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
                "{}: {}/{} succeeded ({:.1}%); final error median {:.2} cm, max {:.2} cm; path length ratio median {:.2}; path RMSE median {:.2} cm; moves median {:.0}, max {:.0}; {} ran out of moves (limit {}); {} stalled; {} moves from the neighbour fallback",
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
