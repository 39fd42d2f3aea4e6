//! `planner learn --demos FILE... -o SKILL [--reference NAME] [--states A,B] [--structure
//! fixed|learned] [...]`: read demonstrations (MCAP, ROS 2 bags in MCAP storage, or CSV), learn an IS²L skill (coarse and fine
//! Bayesian networks), write the skill file.
//!
//! `planner learn [ACTION] --domain DIR [-o OUT_DIR]`: learn every skill the domain
//! folder's `skills.yaml` binds (or the one of an action) from its `demos/`, with the binding's
//! reference object and high-level states, into the cache `planner run` reads
//! (`DIR/.cache/<skill>.skill.json`, or `OUT_DIR/<skill>.skill.json`).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};
use skills::{Demonstration, Score, Skill, SkillConfig, Structure};

use crate::exit::{CommandResult, Exit, Failure};

/// `--structure`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum StructureFlag {
    /// Every parent (effect, relation, each state) into every movement node (the paper's).
    Fixed,
    /// Arcs from state nodes into movement nodes by hill climbing on --score.
    Learned,
}

/// `--score`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ScoreFlag {
    Bic,
    Aic,
}

#[derive(Debug, clap::Args)]
pub struct LearnArgs {
    /// Demonstration files: MCAP (`.mcap`, as `planner demo` writes, or a rosbag2 MCAP with
    /// --effect), or CSV (`.csv`).
    #[arg(long, required_unless_present = "domain", num_args = 1.., value_name = "FILE")]
    pub demos: Vec<PathBuf>,
    /// Learn the skills a domain folder's `skills.yaml` binds, from its `demos/`, as `planner
    /// run` would (the flags below apply to --demos only).
    #[arg(long, visible_alias = "domain-dir", value_name = "DIR", conflicts_with = "demos")]
    pub domain: Option<PathBuf>,
    /// With --domain: only the skill bound to this action (`planner learn grasp --domain D`).
    #[arg(value_name = "ACTION", requires = "domain")]
    pub action: Option<String>,
    /// Where to write the skill file (JSON); with --domain, the folder for the skill files
    /// (default: the domain folder's `.cache/`, which `planner run` reads).
    #[arg(short, long, value_name = "SKILL", required_unless_present = "domain")]
    pub output: Option<PathBuf>,
    /// The reference object the relation state is measured to. Default: the demonstrations'
    /// only object.
    #[arg(long, value_name = "NAME", conflicts_with = "domain")]
    pub reference: Option<String>,
    /// The high-level states to condition on, comma separated (`gripper` is derived from the
    /// openness). Default: every state the demonstrations record.
    #[arg(long, value_delimiter = ',', value_name = "NAME,...", conflicts_with = "domain")]
    pub states: Option<Vec<String>>,
    /// Fixed or learned network structure.
    #[arg(long, value_enum, default_value = "fixed")]
    pub structure: StructureFlag,
    /// The score of structure learning.
    #[arg(long, value_enum, default_value = "bic")]
    pub score: ScoreFlag,
    /// The effect label of CSV files that carry no `# effect:` line, and of ROS 2 bags.
    #[arg(long, value_name = "LABEL")]
    pub effect: Option<String>,
    /// The topic map of ROS 2 bags among the demos (default: robot.yaml's defaults).
    #[arg(long, value_name = "FILE", conflicts_with = "domain")]
    pub robot_config: Option<std::path::PathBuf>,
    /// Waypoints per demonstration (2 to 1000, `skills::MAX_WAYPOINTS`).
    #[arg(long, default_value_t = 10)]
    pub waypoints: usize,
    /// The coarse vicinity: P grid values a side (2 to 64).
    #[arg(long, default_value_t = 8, value_name = "P")]
    pub coarse_positions: usize,
    /// The coarse vicinity's side Q, metres (at most 2).
    #[arg(long, default_value_t = 0.40, value_name = "Q")]
    pub coarse_side: f64,
    /// The fine vicinity: P grid values a side (2 to 64).
    #[arg(long, default_value_t = 7, value_name = "P")]
    pub fine_positions: usize,
    /// The fine vicinity's side Q, metres (at most 2).
    #[arg(long, default_value_t = 0.20, value_name = "Q")]
    pub fine_side: f64,
    /// Use the fine network within this distance of the reference object, metres (at most 2),
    /// or `auto`: the candidate (0.03 to 0.20 m) whose `skill eval` rollouts (100 starts, seed
    /// 0) succeed most often, kept in the skill file and shown by `planner skill show`.
    #[arg(long, default_value = "0.10", value_name = "METRES|auto", value_parser = parse_fine_within)]
    pub fine_within: FineWithin,
    /// Movement length bins over one grid spacing (1 to 64).
    #[arg(long, default_value_t = 4, value_name = "N")]
    pub move_distance_bins: usize,
    /// The largest neighbour-fallback radius, in relation bins (0 to 16,
    /// `skills::MAX_NEIGHBOURS`).
    #[arg(long, default_value_t = 2, value_name = "N")]
    pub neighbours: u16,
    /// The Dirichlet pseudo-count per CPD cell (1 = Laplace; > 0, at most 1e6).
    #[arg(long, default_value_t = 1.0, value_name = "ALPHA")]
    pub prior: f64,
    /// Let inferred moves carry the end-effector past the demonstrated end relation.
    #[arg(long)]
    pub no_clamp: bool,
    /// Count the demonstrated move at each waypoint this many extra times (an ablation; the
    /// authors tried 3; at most 100, `skills::MAX_DEMO_MOVE_WEIGHT`).
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub demo_move_weight: u32,
}

pub fn run(args: LearnArgs) -> CommandResult {
    if let Some(dir) = &args.domain {
        return run_domain(dir, args.action.as_deref(), args.output.as_deref());
    }
    let Some(output) = args.output.clone() else {
        return Err(Failure::config("--demos needs -o SKILL, the skill file to write"));
    };
    // Checked whatever the demos are, as `run` checks it: a robot.yaml one command refuses,
    // none accepts.
    if let Some(file) = &args.robot_config {
        planner_ros2::RobotConfig::from_file(file)
            .map_err(|e| Failure::input(miette::Report::from_err(e)))?;
    }
    let progress = progress_bar(2 * args.demos.len() as u64);
    let mut demos = Vec::with_capacity(args.demos.len());
    for path in &args.demos {
        progress.set_message(format!("reading {}", path.display()));
        demos.push(super::bag::read_demo(
            path,
            args.effect.as_deref(),
            args.robot_config.as_deref(),
        )?);
        progress.inc(1);
    }
    let config = config(&args, &demos)?;
    if args.reference.is_some()
        && let Some(doubt) = skills::check_reference(&demos, &config.reference)
    {
        progress.suspend(|| tracing::warn!("--reference {}: {doubt}", config.reference));
    }
    progress.set_message("augmenting and counting");
    let mut skill = Skill::learn_with_progress(&demos, &config, |_, _| progress.inc(1))?;
    if args.fine_within == FineWithin::Auto {
        progress.set_message("choosing fine_within by evaluation");
        skill.choose_fine_within(&skills::EvalConfig::default())?;
    }
    progress.finish_and_clear();
    skill.save(&output)?;
    let coarse = skill.network(skills::NetworkKind::Coarse);
    let fine = skill.network(skills::NetworkKind::Fine);
    crate::output::println(format_args!(
        "learned a skill from {} demonstration(s): effects {}; reference `{}`; states [{}]; {} coarse and {} fine blocks; wrote {}",
        demos.len(),
        skill.effects().join(", "),
        config.reference,
        config.states.join(", "),
        coarse.block_count(),
        fine.block_count(),
        output.display()
    ))?;
    Ok(Exit::Success)
}

/// `--domain`: every skill the bindings learn from demos (or the one of `action`).
fn run_domain(dir: &Path, action: Option<&str>, out_dir: Option<&Path>) -> CommandResult {
    let jobs = executor::domain_skill_jobs(dir, action).map_err(|e| match e {
        executor::Error::UnknownAction { .. } => {
            Failure::config_error("ACTION names no action of the domain", e)
        }
        other => Failure::from(other),
    })?;
    if jobs.is_empty() {
        crate::output::println(format_args!(
            "{}: no action is bound to a skill learned from demos",
            dir.display()
        ))?;
        return Ok(Exit::Success);
    }
    let progress = progress_bar(jobs.iter().map(|j| j.demos.len() as u64).sum());
    let mut lines = Vec::new();
    for job in &jobs {
        progress.set_message(format!("learning {}", job.skill));
        let skill = job.learn(|_, _| progress.inc(1))?;
        let path = match out_dir {
            Some(d) => d.join(format!("{}.skill.json", job.skill)),
            None => job.cache.clone(),
        };
        job.save(&skill, &path)?;
        lines.push(format!(
            "learned `{}` (actions {}) from {} demonstration(s) in {}: effects {}; reference `{}`; \
             states [{}]; wrote {}",
            job.skill,
            job.actions.join(", "),
            job.demos.len(),
            job.demos_dir.display(),
            skill.effects().join(", "),
            job.config.reference,
            job.config.states.join(", "),
            path.display()
        ));
    }
    progress.finish_and_clear();
    for line in lines {
        crate::output::println(format_args!("{line}"))?;
    }
    Ok(Exit::Success)
}

fn progress_bar(total: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    if let Ok(style) = ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}") {
        bar.set_style(style);
    }
    bar
}

/// A demonstration from an MCAP or CSV file (by extension; anything else is read as MCAP).
pub(crate) fn read_demo(path: &Path, effect: Option<&str>) -> Result<Demonstration, skills::Error> {
    let csv = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    if csv { Demonstration::read_csv(path, effect) } else { Demonstration::read_mcap(path) }
}

/// The flags as a validated configuration; the reference object and the states default to what
/// the demonstrations record (`SkillConfig::builder_for_demos`).
fn config(args: &LearnArgs, demos: &[Demonstration]) -> Result<SkillConfig, Failure> {
    // `--states ''` (an empty list) parses as one empty name: no state.
    let states: Option<Vec<String>> =
        args.states.as_ref().map(|s| s.iter().filter(|s| !s.is_empty()).cloned().collect());
    let builder =
        SkillConfig::builder_for_demos(demos, args.reference.as_deref(), states.as_deref())
            .map_err(|e| match e {
                skills::Error::AmbiguousReference { .. } => {
                    Failure::config_error("give the reference object with --reference", e)
                }
                other => Failure::from(other),
            })?;
    builder
        .structure(match args.structure {
            StructureFlag::Fixed => Structure::Fixed,
            StructureFlag::Learned => Structure::Learned,
        })
        .score(match args.score {
            ScoreFlag::Bic => Score::Bic,
            ScoreFlag::Aic => Score::Aic,
        })
        .waypoints(args.waypoints)
        .coarse(args.coarse_positions, args.coarse_side)
        .fine(args.fine_positions, args.fine_side)
        .fine_within(match args.fine_within {
            FineWithin::Metres(metres) => metres,
            // Learned with the default; chosen after learning.
            FineWithin::Auto => skills::SkillConfig::default().fine_within,
        })
        .move_distance_bins(args.move_distance_bins)
        .neighbours(args.neighbours)
        .prior(args.prior)
        .clamp_to_end(!args.no_clamp)
        .demo_move_weight(args.demo_move_weight)
        .build()
        .map_err(|e| Failure::config_error("a learning flag is out of range", e))
}

/// `--fine-within`: a distance, or chosen from the data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FineWithin {
    /// This many metres.
    Metres(f64),
    /// Chosen by evaluating the candidates ([`Skill::choose_fine_within`]).
    Auto,
}

fn parse_fine_within(text: &str) -> Result<FineWithin, String> {
    if text == "auto" {
        return Ok(FineWithin::Auto);
    }
    text.parse::<f64>()
        .map(FineWithin::Metres)
        .map_err(|_| format!("`{text}` is neither a distance in metres nor `auto`"))
}
