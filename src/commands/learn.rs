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

use executor::{
    learn::SkillJob,
    learning::{FinePositions, FineWithin, LearningOverrides},
    skill_store::DataChoices,
};
use indicatif::{ProgressBar, ProgressStyle};
use skills::{
    Demonstration, SkillConfig,
    structure::{Score, Structure},
};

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
    /// Demonstration files, told by their content: MCAP (as `planner demo` writes), a rosbag2
    /// MCAP (with --effect), or CSV.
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
    /// Waypoints per demonstration (2 to 1000, `skills::config::MAX_WAYPOINTS`).
    #[arg(long, default_value_t = defaults().waypoints)]
    pub waypoints: usize,
    /// The coarse vicinity: P grid values a side (2 to 64).
    #[arg(long, default_value_t = defaults().coarse.positions, value_name = "P")]
    pub coarse_positions: usize,
    /// The coarse vicinity's side Q, metres (at most 2).
    #[arg(long, default_value_t = defaults().coarse.side, value_name = "Q")]
    pub coarse_side: f64,
    /// The fine vicinity: P grid values a side (3 to 25), or `auto`: the candidate (7 to 17)
    /// whose `skill eval` rollouts succeed most often, one learning each (`fine: auto` in
    /// skills.yaml).
    #[arg(long, default_value_t = FinePositions::Count(defaults().fine.positions), value_name = "P|auto")]
    pub fine_positions: FinePositions,
    /// The fine vicinity's side Q, metres (at most 2).
    #[arg(long, default_value_t = defaults().fine.side, value_name = "Q")]
    pub fine_side: f64,
    /// Use the fine network within this distance of the reference object, metres (at most 2),
    /// or `auto`: the candidate (0.03 to 0.20 m) whose `skill eval` rollouts (100 starts, seed
    /// 0) succeed most often, kept in the skill file and shown by `planner skill show`.
    #[arg(long, default_value_t = FineWithin::Metres(defaults().fine_within), value_name = "METRES|auto")]
    pub fine_within: FineWithin,
    /// Movement length bins over one grid spacing (1 to 64).
    #[arg(long, default_value_t = defaults().move_distance_bins, value_name = "N")]
    pub move_distance_bins: usize,
    /// The largest neighbour-fallback radius, in relation bins (0 to 16,
    /// `skills::config::MAX_NEIGHBOURS`).
    #[arg(long, default_value_t = defaults().neighbours, value_name = "N")]
    pub neighbours: u16,
    /// The Dirichlet pseudo-count per CPD cell (1 = Laplace; > 0, at most 1e6).
    #[arg(long, default_value_t = defaults().prior, value_name = "ALPHA")]
    pub prior: f64,
    /// Let inferred moves carry the end-effector past the demonstrated end relation.
    #[arg(long)]
    pub no_clamp: bool,
    /// Count the demonstrated move at each waypoint this many extra times (an ablation; the
    /// authors tried 3; at most 100, `skills::config::MAX_DEMO_MOVE_WEIGHT`).
    #[arg(long, default_value_t = defaults().demo_move_weight, value_name = "N")]
    pub demo_move_weight: u32,
}

/// The skills library's defaults, which the flags show and start from (written once, in
/// `skills::SkillConfig::default`).
fn defaults() -> SkillConfig {
    SkillConfig::default()
}

impl LearnArgs {
    /// The flags as the overrides a `skills.yaml` binding gives (the same type, parsers and
    /// defaults).
    fn overrides(&self) -> LearningOverrides {
        LearningOverrides {
            fine_within: Some(self.fine_within),
            fine_positions: Some(self.fine_positions),
            fine_side: Some(self.fine_side),
            coarse_positions: Some(self.coarse_positions),
            coarse_side: Some(self.coarse_side),
            waypoints: Some(self.waypoints),
            structure: Some(match self.structure {
                StructureFlag::Fixed => Structure::Fixed,
                StructureFlag::Learned => Structure::Learned,
            }),
            score: Some(match self.score {
                ScoreFlag::Bic => Score::Bic,
                ScoreFlag::Aic => Score::Aic,
            }),
            move_distance_bins: Some(self.move_distance_bins),
            neighbours: Some(self.neighbours),
            prior: Some(self.prior),
            clamp_to_end: Some(!self.no_clamp),
            demo_move_weight: Some(self.demo_move_weight),
        }
    }
}

pub fn run(args: LearnArgs) -> CommandResult {
    if let Some(dir) = &args.domain {
        return run_domain(dir, args.action.as_deref(), args.output.as_deref());
    }
    let Some(output) = args.output.clone() else {
        return Err(Failure::config("--demos needs -o SKILL, the skill file to write"));
    };
    let inputs: Vec<&Path> =
        args.demos.iter().chain(&args.robot_config).map(PathBuf::as_path).collect();
    crate::output::refuse_overwriting(&output, &inputs)?;
    let stop = skills::stop::Stop::on(crate::signals::stop_flag());
    let reader = super::bag::demo_reader(args.robot_config.as_deref());
    // Checked whatever the demos are, as `run` checks it: a robot.yaml one command refuses,
    // none accepts.
    if let Some(file) = &args.robot_config {
        planner_ros2::RobotConfig::from_file(file)
            .map_err(|e| Failure::input(miette::Report::from_err(e)))?;
    }
    let progress = progress_bar(2 * args.demos.len() as u64);
    let mut demos = Vec::with_capacity(args.demos.len());
    for path in &args.demos {
        crate::signals::check("no skill file was written")?;
        progress.set_message(format!("reading {}", path.display()));
        let demo = reader.read(&skill_name(&output), path, args.effect.as_deref()).map_err(
            |e| match e {
                // A bag without its label: the flag is missing.
                executor::Error::Bag { .. } => {
                    Failure::config_error("give a ROS 2 bag's effect label with --effect", e)
                }
                other => Failure::from(other),
            },
        )?;
        demos.push(demo);
        progress.inc(1);
    }
    let job = job(&args, demos, &output)?;
    let config = &job.config;
    if args.reference.is_some()
        && let Some(doubt) =
            skills::config_from_demos::check_reference(&job.demos, &config.reference)
    {
        progress.suspend(|| tracing::warn!("--reference {}: {doubt}", config.reference));
    }
    progress.set_message(match job.choose {
        DataChoices { fine_resolution: true, .. } => "learning each fine resolution and evaluating",
        DataChoices { fine_within: true, .. } => "augmenting, counting, choosing fine_within",
        _ => "augmenting and counting",
    });
    let skill = job.learn_until(|_, _| progress.inc(1), stop).map_err(|e| match e {
        executor::Error::Skill { source: skills::Error::Stopped, .. } => {
            crate::signals::stopped_failure(format!("{} was not written", output.display()))
        }
        other => Failure::from(other),
    })?;
    progress.finish_and_clear();
    job.save(&skill, &output)?;
    let coarse = skill.network(skills::network::NetworkKind::Coarse);
    let fine = skill.network(skills::network::NetworkKind::Fine);
    crate::output::println(format_args!(
        "learned a skill from {} demonstration(s): effects {}; reference `{}`; states [{}]; {} coarse and {} fine blocks; wrote {}",
        job.demos.len(),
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
    let folder = executor::DomainFolder::at(dir);
    let reader = super::bag::folder_demo_reader(&folder);
    let jobs =
        executor::learn::domain_skill_jobs(&folder, action, &reader).map_err(|e| match e {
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
    let path_of = |job: &executor::learn::SkillJob| match out_dir {
        Some(d) => executor::DomainFolder::skill_file_in(d, &job.skill),
        None => job.cache.clone(),
    };
    // No skill file may land on one of the folder's inputs (a demo, skills.yaml, the domain):
    // the jobs were made from them, so each exists.
    let mut inputs: Vec<PathBuf> =
        [folder.skills(), folder.domain()].into_iter().flatten().collect();
    for job in &jobs {
        let demos = std::fs::read_dir(&job.demos_dir).into_iter().flatten().flatten();
        inputs.extend(demos.map(|e| e.path()));
    }
    let inputs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    for job in &jobs {
        crate::output::refuse_overwriting(&path_of(job), &inputs)?;
    }
    let stop = skills::stop::Stop::on(crate::signals::stop_flag());
    let progress = progress_bar(jobs.iter().map(|j| j.demos.len() as u64).sum());
    let mut lines = Vec::new();
    for job in &jobs {
        progress.set_message(format!("learning {}", job.skill));
        let path = path_of(job);
        // The skills learned before the signal are written; the one being learned is not.
        let skill = job.learn_until(|_, _| progress.inc(1), stop).map_err(|e| match e {
            executor::Error::Skill { source: skills::Error::Stopped, .. } => {
                crate::signals::stopped_failure(format!(
                    "{} was not written ({} skill file(s) before it were, each whole)",
                    path.display(),
                    lines.len()
                ))
            }
            other => Failure::from(other),
        })?;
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

/// The skill's name for messages: the output file's, without `.skill.json`.
fn skill_name(output: &Path) -> String {
    let stem = output.file_stem().map(|s| s.to_string_lossy()).unwrap_or_default();
    stem.strip_suffix(".skill").unwrap_or(&stem).to_owned()
}

/// The job `--demos` learns, built as a `skills.yaml` binding's is (`executor::learn::SkillJob`): the
/// reference object and the states default to what the demonstrations record.
fn job(args: &LearnArgs, demos: Vec<Demonstration>, output: &Path) -> Result<SkillJob, Failure> {
    // `--states ''` (an empty list) parses as one empty name: no state.
    let states: Option<Vec<String>> =
        args.states.as_ref().map(|s| s.iter().filter(|s| !s.is_empty()).cloned().collect());
    SkillJob::from_demos(
        &skill_name(output),
        demos,
        args.reference.as_deref(),
        states.as_deref(),
        &args.overrides(),
        output,
    )
    .map_err(|e| match e {
        skills::Error::AmbiguousReference { .. } => {
            Failure::config_error("give the reference object with --reference", e)
        }
        e @ (skills::Error::Config { .. } | skills::Error::OutOfRange { .. }) => {
            Failure::config_error("a learning flag is out of range", e)
        }
        other => Failure::from(other),
    })
}
