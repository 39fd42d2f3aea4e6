//! What `planner skill show` prints of a learned skill: its reference, states, effects, source
//! demonstrations and, per network, the bins, sizes, coverage of parent configurations and the
//! arcs from high-level states. [`SkillSummary`] serialises to the `--json` form and displays as
//! the text form.

use std::fmt;
use std::path::Path;

use serde::Serialize;

use crate::network::{CHILD_NAMES, NetworkKind};
use crate::skill::Skill;
use crate::skill_file::SKILL_FORMAT_VERSION;
use crate::structure::Structure;

/// A summary of a learned [`Skill`], built by [`SkillSummary::of`].
///
/// ```
/// # fn main() -> Result<(), skills::Error> {
/// let demos = skills::synthetic::grasp_demos(3, 1);
/// let config = skills::SkillConfig::builder("croissant").states(["grasped"]).build()?;
/// let skill = skills::Skill::learn(&demos, &config)?;
/// let summary = skills::skill_summary::SkillSummary::of(&skill, "grasp.skill.json");
/// assert_eq!(summary.networks.len(), 2);
/// assert!(summary.to_string().contains("reference object: croissant"));
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SkillSummary {
    /// The skill file the skill was read from, as given.
    pub file: String,
    /// The skill file format version ([`SKILL_FORMAT_VERSION`]).
    pub format_version: u32,
    /// The reference object of the relation state.
    pub reference: String,
    /// The recorded object the relation is measured from instead of the end-effector
    /// ([`crate::SkillConfig::tool`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tool: Option<String>,
    /// Each conditioning state and its demonstrated values.
    pub states: Vec<(String, Vec<String>)>,
    /// The effect labels, sorted.
    pub effects: Vec<String>,
    /// Fixed or learned structure.
    pub structure: Structure,
    /// Per source demonstration: effect, origin and SHA-256.
    pub demos: Vec<(String, String, String)>,
    /// The coarse network, then the fine one.
    pub networks: Vec<NetworkSummary>,
    /// The distance to the reference under which the fine network answers, metres.
    pub fine_within: f64,
    /// How it was chosen from the data (`None`: set by hand or by default).
    pub fine_switch: Option<crate::fine_switch::FineSwitchChoice>,
    /// How the fine network's P was chosen from the data (`None`: set by hand or by default).
    pub fine_resolution: Option<crate::fine_resolution::FineResolutionChoice>,
}

/// The summary of one network of a skill.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NetworkSummary {
    /// Coarse or fine.
    pub network: NetworkKind,
    /// P: vicinity grid values a side.
    pub positions: usize,
    /// Q: the vicinity's side, metres.
    pub side: f64,
    /// The width of a relation distance bin, metres.
    pub distance_bin: f64,
    /// Relation distance bins.
    pub distance_bins: usize,
    /// Relation orientation bins.
    pub orientation_bins: usize,
    /// Relation inclination bins.
    pub inclination_bins: usize,
    /// The width of a movement length bin, metres.
    pub move_distance_bin: f64,
    /// Movement length bins.
    pub move_distance_bins: usize,
    /// Blocks counted into the CPDs.
    pub blocks: usize,
    /// Per child node: its parents and how many parent configurations have data.
    pub children: Vec<ChildSummary>,
    /// Arcs from high-level state nodes into children, as (state, child).
    pub state_arcs: Vec<(String, &'static str)>,
}

/// The summary of one child node (movement or openness) of a network.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChildSummary {
    /// The child's name (one of [`CHILD_NAMES`]).
    pub child: &'static str,
    /// Its parent nodes, in the network's order.
    pub parents: Vec<String>,
    /// Parent configurations with data.
    pub seen_configurations: usize,
    /// All parent configurations.
    pub configurations: usize,
}

impl SkillSummary {
    /// The summary of `skill`, read from `file` (only printed).
    pub fn of(skill: &Skill, file: impl AsRef<Path>) -> Self {
        let config = skill.config();
        let networks = [NetworkKind::Coarse, NetworkKind::Fine]
            .into_iter()
            .map(|kind| {
                let network = skill.network(kind);
                let vicinity =
                    if kind == NetworkKind::Coarse { config.coarse } else { config.fine };
                let bins = network.bins();
                let coverage = network.coverage();
                let children: Vec<ChildSummary> = (0..CHILD_NAMES.len())
                    .map(|c| ChildSummary {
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
                NetworkSummary {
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
        Self {
            file: file.as_ref().display().to_string(),
            format_version: SKILL_FORMAT_VERSION,
            reference: config.reference.clone(),
            tool: config.tool.clone(),
            states: skill.state_values().map(|(s, v)| (s.to_owned(), v.to_vec())).collect(),
            effects: skill.effects().to_vec(),
            structure: config.structure,
            demos: skill
                .demos()
                .iter()
                .map(|d| (d.effect.clone(), d.origin.clone(), d.sha256.clone()))
                .collect(),
            networks,
            fine_within: config.fine_within,
            fine_switch: skill.fine_switch().cloned(),
            fine_resolution: skill.fine_resolution().cloned(),
        }
    }
}

/// The text form: one line per fact, a line per demonstration, per network a line of sizes, a
/// line per child with its coverage, and the state arcs.
impl fmt::Display for SkillSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "skill {} (format version {})", self.file, self.format_version)?;
        writeln!(f, "reference object: {}", self.reference)?;
        if let Some(tool) = &self.tool {
            writeln!(
                f,
                "relation measured from: `{tool}` (the held object's tool point), not the end-effector"
            )?;
        }
        let states: Vec<String> =
            self.states.iter().map(|(s, v)| format!("{s} ∈ {{{}}}", v.join(", "))).collect();
        writeln!(
            f,
            "high-level states: {}",
            if states.is_empty() { "none".into() } else { states.join("; ") }
        )?;
        writeln!(f, "effects: {}", self.effects.join(", "))?;
        writeln!(f, "structure: {:?}", self.structure)?;
        writeln!(f, "demonstrations ({}):", self.demos.len())?;
        for (effect, origin, sha) in &self.demos {
            writeln!(f, "  {effect:<16} {}  {origin}", &sha[..sha.len().min(16)])?;
        }
        match &self.fine_switch {
            None => writeln!(f, "fine network within: {:.3} m (set)", self.fine_within)?,
            Some(choice) => {
                let trials: Vec<String> = choice
                    .trials
                    .iter()
                    .map(|t| format!("{:.3} m {}/{}", t.fine_within, t.successes, t.rollouts))
                    .collect();
                writeln!(
                    f,
                    "fine network within: {:.3} m, chosen by evaluation ({} starts per effect, seed {}; the default 0.100 m unless one beats it significantly): {}",
                    choice.chosen,
                    choice.starts,
                    choice.seed,
                    trials.join(", ")
                )?;
            }
        }
        if let Some(choice) = &self.fine_resolution {
            let trials: Vec<String> = choice
                .trials
                .iter()
                .map(|t| {
                    format!(
                        "P={} {}/{} (within {:.3} m)",
                        t.positions, t.successes, t.rollouts, t.fine_within
                    )
                })
                .collect();
            writeln!(
                f,
                "fine network resolution: P={}, chosen by evaluation ({} starts per effect, seed {}; the first unless one beats it significantly): {}",
                choice.chosen,
                choice.starts,
                choice.seed,
                trials.join(", ")
            )?;
        }
        for n in &self.networks {
            writeln!(
                f,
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
            )?;
            for c in &n.children {
                let share = 100.0 * c.seen_configurations as f64 / c.configurations.max(1) as f64;
                writeln!(
                    f,
                    "  {:<14} <- {:<60} coverage {}/{} ({share:.1}%)",
                    c.child,
                    c.parents.join(", "),
                    c.seen_configurations,
                    c.configurations
                )?;
            }
            let arcs: Vec<String> =
                n.state_arcs.iter().map(|(s, c)| format!("{s} -> {c}")).collect();
            writeln!(
                f,
                "  state arcs: {}",
                if arcs.is_empty() { "none".into() } else { arcs.join(", ") }
            )?;
        }
        Ok(())
    }
}
