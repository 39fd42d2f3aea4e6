//! `planner skill show SKILL [--json]` and `planner skill eval SKILL --starts N --seed S [--json]`.

use std::path::PathBuf;

use serde::Serialize;
use skills::{CHILD_NAMES, EvalConfig, NetworkKind, RolloutConfig, Skill, Structure};

use crate::commands::learn::skill_failure;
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
    /// Rollouts per effect.
    #[arg(long, default_value_t = 100)]
    pub starts: usize,
    /// Seed of the start perturbations.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Starts are demonstrated starts displaced within ±SPREAD metres on each axis.
    #[arg(long, default_value_t = 0.10, value_name = "METRES")]
    pub spread: f64,
    /// A rollout succeeds within this distance of the demonstrated end relation, metres.
    #[arg(long, default_value_t = 0.01, value_name = "METRES")]
    pub tolerance: f64,
    /// The most moves per rollout.
    #[arg(long, default_value_t = 60)]
    pub max_moves: usize,
    /// A replayed state switch or carry start fires within this distance of the relation
    /// where the demonstration had it, metres.
    #[arg(long, default_value_t = 0.02, value_name = "METRES")]
    pub switch_tolerance: f64,
    /// A replayed carry ends, and its effect counts as reached, within this distance of the
    /// demonstrated displacement of the reference object, metres.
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

#[derive(Debug, Serialize)]
struct ChildShow {
    child: &'static str,
    parents: Vec<String>,
    seen_configurations: usize,
    configurations: usize,
}

#[derive(Debug, Serialize)]
struct NetworkShow {
    network: NetworkKind,
    positions: usize,
    side: f64,
    distance_bin: f64,
    distance_bins: usize,
    orientation_bins: usize,
    inclination_bins: usize,
    move_distance_bin: f64,
    move_distance_bins: usize,
    blocks: usize,
    children: Vec<ChildShow>,
    /// Arcs from high-level state nodes into children.
    state_arcs: Vec<(String, &'static str)>,
}

#[derive(Debug, Serialize)]
struct SkillShow {
    file: String,
    format_version: u32,
    reference: String,
    states: Vec<(String, Vec<String>)>,
    effects: Vec<String>,
    structure: Structure,
    demos: Vec<(String, String, String)>,
    networks: Vec<NetworkShow>,
}

fn show(path: &PathBuf, json: bool) -> CommandResult {
    let skill = Skill::load(path).map_err(skill_failure)?;
    let config = skill.config();
    let networks = [NetworkKind::Coarse, NetworkKind::Fine]
        .into_iter()
        .map(|kind| {
            let network = skill.network(kind);
            let vicinity = if kind == NetworkKind::Coarse { config.coarse } else { config.fine };
            let bins = network.bins();
            let coverage = network.coverage();
            let children: Vec<ChildShow> = (0..4)
                .map(|c| ChildShow {
                    child: CHILD_NAMES[c],
                    parents: network.parents_of(c).into_iter().map(str::to_owned).collect(),
                    seen_configurations: coverage[c].0,
                    configurations: coverage[c].1,
                })
                .collect();
            let state_arcs = children
                .iter()
                .flat_map(|c| {
                    c.parents
                        .iter()
                        .filter(|p| config.states.contains(p))
                        .map(move |p| (p.clone(), c.child))
                })
                .collect();
            NetworkShow {
                network: kind,
                positions: vicinity.positions,
                side: vicinity.side,
                distance_bin: bins.distance_bin,
                distance_bins: bins.distance_count,
                orientation_bins: bins.orientation_count,
                inclination_bins: bins.inclination_count,
                move_distance_bin: bins.move_distance_bin,
                move_distance_bins: bins.move_distance_count,
                blocks: network.block_count(),
                children,
                state_arcs,
            }
        })
        .collect();
    let report = SkillShow {
        file: path.display().to_string(),
        format_version: skills::SKILL_FORMAT_VERSION,
        reference: config.reference.clone(),
        states: skill.state_values().map(|(s, v)| (s.to_owned(), v.to_vec())).collect(),
        effects: skill.effects().to_vec(),
        structure: config.structure,
        demos: skill
            .demos()
            .iter()
            .map(|d| (d.effect.clone(), d.origin.clone(), d.sha256.clone()))
            .collect(),
        networks,
    };
    if json {
        crate::output::println(format_args!("{}", to_json(&report)?))?;
        return Ok(Exit::Success);
    }
    crate::output::println(format_args!(
        "skill {} (format version {})",
        report.file, report.format_version
    ))?;
    crate::output::println(format_args!("reference object: {}", report.reference))?;
    let states: Vec<String> =
        report.states.iter().map(|(s, v)| format!("{s} ∈ {{{}}}", v.join(", "))).collect();
    crate::output::println(format_args!(
        "high-level states: {}",
        if states.is_empty() { "none".into() } else { states.join("; ") }
    ))?;
    crate::output::println(format_args!("effects: {}", report.effects.join(", ")))?;
    crate::output::println(format_args!("structure: {:?}", report.structure))?;
    crate::output::println(format_args!("demonstrations ({}):", report.demos.len()))?;
    for (effect, origin, sha) in &report.demos {
        crate::output::println(format_args!(
            "  {effect:<16} {}  {origin}",
            &sha[..sha.len().min(16)]
        ))?;
    }
    for n in &report.networks {
        crate::output::println(format_args!(
            "{} network: P={} Q={:.2} m; distance {} bins of {:.2} cm, orientation {}, inclination {}, move length {} bins of {:.2} cm; {} blocks",
            n.network,
            n.positions,
            n.side,
            n.distance_bins,
            n.distance_bin * 100.0,
            n.orientation_bins,
            n.inclination_bins,
            n.move_distance_bins,
            n.move_distance_bin * 100.0,
            n.blocks
        ))?;
        for c in &n.children {
            let share = 100.0 * c.seen_configurations as f64 / c.configurations.max(1) as f64;
            crate::output::println(format_args!(
                "  {:<14} <- {:<60} coverage {}/{} ({share:.1}%)",
                c.child,
                c.parents.join(", "),
                c.seen_configurations,
                c.configurations
            ))?;
        }
        let arcs: Vec<String> = n.state_arcs.iter().map(|(s, c)| format!("{s} -> {c}")).collect();
        crate::output::println(format_args!(
            "  state arcs: {}",
            if arcs.is_empty() { "none".into() } else { arcs.join(", ") }
        ))?;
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
    let skill = Skill::load(&args.skill).map_err(skill_failure)?;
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
    let reports = skills::evaluate(&skill, &config).map_err(skill_failure)?;
    if args.json {
        crate::output::println(format_args!("{}", to_json(&reports)?))?;
    } else {
        for r in &reports {
            crate::output::println(format_args!(
                "{}: {}/{} succeeded ({:.1}%); final error median {:.2} cm, max {:.2} cm; path length ratio median {:.2}; path RMSE median {:.2} cm; moves median {:.0}, max {:.0}; move limit {}; stalls {}; fallback moves {}",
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

fn to_json<T: Serialize>(value: &T) -> Result<String, Failure> {
    serde_json::to_string_pretty(value)
        .map_err(|e| Failure::new(Exit::Internal, miette::miette!("cannot print JSON: {e}")))
}
