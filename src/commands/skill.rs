//! `planner skill show SKILL [--json]`, `planner skill eval SKILL --starts N --seed S [--json]`
//! (over the free-space point model) and `planner skill eval-step PROBLEM STEP` (in the
//! problem's simulated world, with the run's action loop).

use std::path::PathBuf;

use skills::{
    Skill,
    evaluation::EvalConfig,
    rollout::{RolloutConfig, RolloutExecution},
    skill_summary::SkillSummary,
};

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
    /// Draw what a skill learned as SVG: the movement field on a plane through the reference
    /// object (arrows by network, exact or pooled), the demonstrations, rollouts from random
    /// starts, and the relation bins each network saw.
    Plot(PlotArgs),
    /// Run closed-loop rollouts from perturbed starts over a free-space point model.
    Eval(EvalArgs),
    /// Run one plan step again and again in the problem's simulated world, from perturbed
    /// starts where its preconditions hold, with the run's action loop; success is the step's
    /// effects observed.
    EvalStep(EvalStepArgs),
}

#[derive(Debug, clap::Args)]
pub struct PlotArgs {
    /// The skill file.
    pub skill: PathBuf,
    /// The SVG to write.
    #[arg(short, long, value_name = "FILE.svg")]
    pub output: PathBuf,
    /// The plane of the field, through the reference object.
    #[arg(long, value_enum, default_value_t = PlaneFlag::Xy)]
    pub plane: PlaneFlag,
    /// How far the plane is from the reference object along its normal, metres.
    #[arg(long, default_value_t = 0.0, value_name = "METRES", allow_negative_numbers = true)]
    pub offset: f64,
    /// The effect the movements aim for (default: the skill's first).
    #[arg(long)]
    pub effect: Option<String>,
    /// A high-level state the skill is asked in, NAME=VALUE (repeatable; the others as the
    /// effect's first demonstration started).
    #[arg(long, value_name = "NAME=VALUE")]
    pub state: Vec<String>,
    /// Half the side of the square drawn, metres (default: fits the demonstrations).
    #[arg(long, value_name = "METRES")]
    pub extent: Option<f64>,
    /// Rollouts from random starts (0 to 100).
    #[arg(long, default_value_t = 5)]
    pub rollouts: usize,
    /// Seed of the rollouts' starts.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Print what was drawn as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `--plane`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PlaneFlag {
    /// Seen from above.
    Xy,
    /// Seen from the side.
    Xz,
    /// Seen from the front.
    Yz,
}

#[derive(Debug, clap::Args)]
pub struct EvalStepArgs {
    /// The problem file whose folder and scene the step runs in (as `planner run` reads it).
    pub problem: PathBuf,
    /// The plan step, e.g. `(push-left cylinder c0_4 c0_3)`.
    pub step: String,
    /// The domain file (default: found beside the problem).
    #[arg(long)]
    pub domain: Option<PathBuf>,
    /// Attempts (1 to 10,000, `executor::step_eval::MAX_STEP_EVAL_STARTS`).
    #[arg(long, default_value_t = 100)]
    pub starts: usize,
    /// Seed of the start draws and of each attempt's sensor noise.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Starts are the reference point plus a demonstrated start relation, displaced within
    /// ±SPREAD metres on each axis (0 to 1); a start where the step's preconditions do not hold
    /// is drawn again.
    #[arg(long, default_value_t = 0.10, value_name = "METRES")]
    pub spread: f64,
    /// Draws per attempt before giving up on the preconditions (1 to 1,000,000).
    #[arg(long, default_value_t = 1000, value_name = "N")]
    pub max_draws: usize,
    #[command(flatten)]
    pub skill_loop: crate::commands::run::LoopArgs,
    /// Run this plan step first in each attempt (repeatable, in order), in the default
    /// execution whatever --execution, --fallback and --no-repellers say, and evaluate STEP
    /// from where it leaves the world: `--after "(grasp croissant dish)"` before a release.
    /// The end-effector is then displaced within ±SPREAD from there.
    #[arg(long, value_name = "STEP")]
    pub after: Vec<String>,
    /// Start from the drawn pose even when the binding asks for a random start pose.
    #[arg(long)]
    pub no_random_starts: bool,
    /// Exit 1 when the success rate is below this fraction.
    #[arg(long, value_name = "RATE")]
    pub min_success: Option<f64>,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Where each attempt runs: the simulator, or the scene in MuJoCo (a build with the
    /// `mujoco` feature), arranged like the simulator after the drawn start and the --after
    /// steps (which run in the simulator; a held food is put between the closed pads).
    #[arg(long, value_enum, default_value_t = crate::commands::run::SimWorld::Sim)]
    pub robot: crate::commands::run::SimWorld,
}

#[derive(Debug, clap::Args)]
pub struct EvalArgs {
    /// The skill file.
    pub skill: PathBuf,
    /// Rollouts per effect (1 to 10,000, `skills::evaluation::MAX_EVAL_STARTS`).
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
    #[arg(long, default_value_t = skills::rollout::RUN_MAX_STEP, value_name = "METRES")]
    pub max_step: f64,
    /// With `--execution per-cycle`: a rollout ends after this many cycles without coming 3 mm
    /// closer to its end (0: never), as a run stalls after its binding's patience (4 s).
    #[arg(long, default_value_t = skills::rollout::RUN_PATIENCE_CYCLES, value_name = "CYCLES")]
    pub patience: usize,
    /// The most moves per rollout (at most 10,000, `skills::rollout::MAX_ROLLOUT_MOVES`): control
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
    #[arg(long, default_value_t = skills::rollout::RUN_GRASP_TOLERANCE, value_name = "METRES")]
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
        SkillCommand::Plot(args) => plot(&args),
        SkillCommand::Eval(args) => eval(&args),
        SkillCommand::EvalStep(args) => eval_step(&args),
    }
}

fn check_min_success(min_success: Option<f64>) -> Result<(), Failure> {
    match min_success {
        Some(rate) if !(0.0..=1.0).contains(&rate) => {
            Err(Failure::config(format!("--min-success {rate}: expected a fraction in [0, 1]")))
        }
        _ => Ok(()),
    }
}

/// `eval-step --robot mujoco`: each attempt in the scene's MuJoCo world arranged like the
/// simulator's accepted start; a model MuJoCo refuses is a robot that cannot start (exit 40).
#[cfg(feature = "mujoco")]
#[allow(clippy::result_large_err)] // the executor's own error type, as evaluate_step returns
fn eval_step_in_mujoco(
    executor: &executor::Executor,
    args: &EvalStepArgs,
    config: &executor::step_eval::StepEvalConfig,
) -> Result<executor::Result<executor::step_eval::StepEvalReport>, Failure> {
    let scene = executor.scene();
    Ok(executor.evaluate_step_in(&args.step, config, &mut |sim, seed| {
        let mut robot = super::run::mujoco_robot(scene, seed, None)?;
        robot.arrange_like(sim.world());
        Ok(Box::new(robot))
    }))
}

#[cfg(not(feature = "mujoco"))]
fn eval_step_in_mujoco(
    _: &executor::Executor,
    _: &EvalStepArgs,
    _: &executor::step_eval::StepEvalConfig,
) -> Result<executor::Result<executor::step_eval::StepEvalReport>, Failure> {
    Err(super::run::without_mujoco())
}

fn eval_step(args: &EvalStepArgs) -> CommandResult {
    // Before the skills are learned or loaded: a build without the physics world says so at once.
    #[cfg(not(feature = "mujoco"))]
    if args.robot == crate::commands::run::SimWorld::Mujoco {
        return Err(super::run::without_mujoco());
    }
    check_min_success(args.min_success)?;
    if !(1..=1_000_000).contains(&args.max_draws) {
        return Err(Failure::config(format!(
            "--max-draws {}: expected 1 to 1,000,000",
            args.max_draws
        )));
    }
    if !(1..=executor::step_eval::MAX_STEP_EVAL_STARTS).contains(&args.starts) {
        return Err(Failure::config(format!(
            "--starts {}: expected 1 to {}",
            args.starts,
            executor::step_eval::MAX_STEP_EVAL_STARTS
        )));
    }
    if !(0.0..=skills::evaluation::MAX_SPREAD).contains(&args.spread) {
        return Err(Failure::config(format!(
            "--spread {}: expected a length in [0, {}] m",
            args.spread,
            skills::evaluation::MAX_SPREAD
        )));
    }
    for step in std::iter::once(&args.step).chain(&args.after) {
        if executor::monitor::Step::parse(step).is_none() {
            return Err(Failure::config(format!(
                "`{step}`: expected a plan step `(action arg …)`"
            )));
        }
    }
    let stop = skills::stop::Stop::on(crate::signals::stop_flag());
    let folder = executor::DomainFolder::of_problem(&args.problem, args.domain.as_deref());
    let reader = super::bag::folder_demo_reader(&folder);
    let executor = executor::Executor::load_with(
        &args.problem,
        args.domain.as_deref(),
        &reader,
        stop,
        &mut |_, _, _| {},
    )?;
    let config = executor::step_eval::StepEvalConfig {
        starts: args.starts,
        seed: args.seed,
        spread: args.spread,
        max_draws: args.max_draws,
        after: args.after.clone(),
        run: args.skill_loop.apply(executor::RunConfig {
            random_starts: !args.no_random_starts,
            ..executor::RunConfig::default()
        }),
        stop: skills::stop::Stop::on(crate::signals::stop_flag()),
    };
    // The steps come from the command line: one that cannot run as written is a flag's error
    // (36), as an unknown action or a step that does not apply is.
    let report = match args.robot {
        crate::commands::run::SimWorld::Sim => executor.evaluate_step(&args.step, &config),
        crate::commands::run::SimWorld::Mujoco => eval_step_in_mujoco(&executor, args, &config)?,
    };
    let report = report.map_err(|error| match error {
        error @ executor::Error::Step { file: None, .. } => {
            Failure::new(Exit::Config, miette::Report::from_err(error))
        }
        error => Failure::from(error),
    })?;
    if args.json {
        crate::output::println(format_args!("{}", crate::output::json(&report)?))?;
    } else {
        let outcomes: Vec<String> =
            report.outcomes.iter().map(|(outcome, n)| format!("{n} {outcome}")).collect();
        crate::output::println(format_args!(
            "{} ({}): {}/{} succeeded ({:.1}%): {}; {} starts drawn ({} setups failed); {:.1} s simulated per attempt",
            report.step,
            report.skill,
            report.successes,
            report.starts,
            100.0 * report.success_rate,
            outcomes.join(", "),
            report.draws,
            report.setup_failures,
            report.mean_time
        ))?;
    }
    let below = args.min_success.is_some_and(|m| report.success_rate < m);
    Ok(if below { Exit::Negative } else { Exit::Success })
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

fn plot(args: &PlotArgs) -> CommandResult {
    if args.rollouts > 100 {
        return Err(Failure::config(format!("--rollouts {}: expected 0 to 100", args.rollouts)));
    }
    if !args.offset.is_finite() || args.extent.is_some_and(|e| !(e.is_finite() && e > 0.0)) {
        return Err(Failure::config("--offset must be a number and --extent a positive one"));
    }
    let mut states = std::collections::BTreeMap::new();
    for s in &args.state {
        let Some((name, value)) = s.split_once('=') else {
            return Err(Failure::config(format!("--state {s}: expected NAME=VALUE")));
        };
        states.insert(name.trim().to_string(), value.trim().to_string());
    }
    crate::output::refuse_overwriting(&args.output, &[args.skill.as_path()])?;
    let skill = Skill::load(&args.skill)?;
    for (name, value) in &states {
        let Some((_, values)) = skill.state_values().find(|(n, _)| n == name) else {
            let known: Vec<&str> = skill.state_values().map(|(n, _)| n).collect();
            return Err(Failure::config(format!(
                "--state {name}: the skill has no such state (it has {})",
                known.join(", ")
            )));
        };
        if !values.contains(value) {
            return Err(Failure::config(format!(
                "--state {name}={value}: the skill saw {name} only as {}",
                values.join(", ")
            )));
        }
    }
    let config = executor::skill_plot::SkillPlotConfig {
        plane: match args.plane {
            PlaneFlag::Xy => executor::skill_plot::Plane::Xy,
            PlaneFlag::Xz => executor::skill_plot::Plane::Xz,
            PlaneFlag::Yz => executor::skill_plot::Plane::Yz,
        },
        offset: args.offset,
        effect: args.effect.clone(),
        states,
        extent: args.extent,
        rollouts: args.rollouts,
        seed: args.seed,
        ..executor::skill_plot::SkillPlotConfig::default()
    };
    let name = args.skill.display().to_string();
    let summary = executor::skill_plot::plot_skill(&skill, &name, &config, &args.output)?;
    if args.json {
        crate::output::println(format_args!("{}", crate::output::json(&summary)?))?;
    } else {
        let arrows: usize = summary.arrows.values().sum();
        crate::output::println(format_args!(
            "plotted {}: {} for {}, {arrows} arrows ({}), {} without an answer, {} demonstrations, {}/{} rollouts reached it",
            args.output.display(),
            name,
            summary.effect,
            summary.arrows.iter().map(|(k, v)| format!("{k} {v}")).collect::<Vec<_>>().join(", "),
            summary.no_answer,
            summary.demonstrations,
            summary.rollouts_reached,
            summary.rollouts
        ))?;
    }
    Ok(Exit::Success)
}

fn eval(args: &EvalArgs) -> CommandResult {
    check_min_success(args.min_success)?;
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
        stop: skills::stop::Stop::on(crate::signals::stop_flag()),
    };
    let reports = skills::evaluation::evaluate(&skill, &config)?;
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
