//! What a run did, as data: the `--json` output of `planner run`, the rows of `planner experiment`
//! and the source of the human summary.

use std::fmt;

use serde::{Deserialize, Serialize};

/// How one executed action ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ActionOutcome {
    /// Its effects were observed.
    Done,
    /// The skill inferred no movement (no data for the high-level state) or made no progress.
    Stalled,
    /// The time-out passed before the effects were observed.
    TimedOut,
    /// A precondition did not hold on the observed facts when the action was due.
    PreconditionFailed,
    /// The observed facts left what the rest of the plan needs while the action ran.
    Interrupted,
}

impl fmt::Display for ActionOutcome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Done => "done",
            Self::Stalled => "stalled",
            Self::TimedOut => "timed out",
            Self::PreconditionFailed => "precondition failed",
            Self::Interrupted => "interrupted",
        })
    }
}

/// One executed (or attempted) plan step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActionReport {
    /// `(grasp croissant dish)`.
    pub name: String,
    /// How it ended.
    pub outcome: ActionOutcome,
    /// Control cycles spent on it.
    pub steps: usize,
    /// Simulated seconds spent on it.
    pub sim_time: f64,
    /// Simulated time it started at.
    pub start_time: f64,
    /// Why it did not end `done` (the skill's stall reason, the failing literal…).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Inferred movements, and how many came from the neighbour fallback.
    pub movements: usize,
    /// Movements the neighbour fallback answered.
    pub fallback_movements: usize,
}

/// One replan: why, and the plan the planner returned from the observed facts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Replan {
    /// Why the executor replanned.
    pub cause: String,
    /// Simulated time of the replan.
    pub time: f64,
    /// The new plan (empty when none was found).
    pub new_plan: Vec<String>,
}

/// One perturbation the world applied, for logs, plots and recordings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PerturbationReport {
    /// Simulated seconds.
    pub time: f64,
    /// What happened, in words (`croissant moved onto stove3`).
    pub description: String,
    /// The object or `end-effector` it acted on.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target: Option<String>,
    /// Where the target was and where it went, when it moved (for the plot's arrows).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub from: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    /// Where it was moved to, when it moved something.
    pub to: Option<[f64; 3]>,
}

/// An object the arm (or what it holds) pushed off what it stood on: a pan dragged off its
/// stove, a croissant knocked out of its dish.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KnockReport {
    /// Simulated seconds.
    pub time: f64,
    /// The object.
    pub object: String,
    /// Whether it is a container (the rim guard and repellers are about these).
    pub container: bool,
    /// What it stood on (an object's name, or `table`).
    pub from: String,
    /// What it stands on now.
    pub to: String,
}

/// The whole run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunReport {
    /// The problem's name.
    pub problem: String,
    /// The run's seed.
    pub seed: u64,
    /// Whether the goal holds in the observed facts at the end.
    pub goal_reached: bool,
    /// The goal as written, and why the run ended.
    pub goal: String,
    /// Why the run ended.
    pub end_reason: String,
    /// The first plan.
    pub initial_plan: Vec<String>,
    /// Every action attempt, in order.
    pub actions: Vec<ActionReport>,
    /// Every replan, in order.
    pub replans: Vec<Replan>,
    /// Every perturbation, in order.
    pub perturbations: Vec<PerturbationReport>,
    /// Every object the arm knocked off its support, in order, when the robot can tell (the
    /// simulator can: its push rule reports it).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub knocked: Vec<KnockReport>,
    /// Per skill, the share of the configurations the run visited that the networks saw in
    /// their demonstrations (`coverage.rs`).
    #[serde(default)]
    pub coverage: Vec<crate::coverage::SkillCoverage>,
    /// The observed facts at the end.
    pub final_facts: Vec<String>,
    /// Where each object ended, as observed (metres, base frame).
    pub final_positions: std::collections::BTreeMap<String, [f64; 3]>,
    /// Total control cycles and simulated seconds.
    pub steps: usize,
    /// Simulated seconds.
    pub sim_time: f64,
}

impl RunReport {
    /// The skills' inferred movements over the run, and how many of them pooled neighbouring
    /// relation bins (the fallback).
    pub fn movements(&self) -> (usize, usize) {
        self.actions
            .iter()
            .fold((0, 0), |(all, pooled), a| (all + a.movements, pooled + a.fallback_movements))
    }

    /// The number of actions whose effects were reproduced (paper Figure 11's y axis).
    pub fn effects_reproduced(&self) -> usize {
        self.actions.iter().filter(|a| a.outcome == ActionOutcome::Done).count()
    }
}

impl fmt::Display for RunReport {
    /// The human summary printed by `planner run`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "problem {} (seed {})", self.problem, self.seed)?;
        writeln!(f, "plan ({} steps):", self.initial_plan.len())?;
        for (i, step) in self.initial_plan.iter().enumerate() {
            writeln!(f, "  {:>2}. {step}", i + 1)?;
        }
        writeln!(f, "execution:")?;
        let mut replans = self.replans.iter().peekable();
        for action in &self.actions {
            while let Some(r) = replans.next_if(|r| r.time <= action.start_time) {
                write_replan(f, r)?;
            }
            write!(
                f,
                "  t={:>6.2}s  {:<34} {:<20} {:>5} steps {:>6.2}s",
                action.start_time,
                action.name,
                action.outcome.to_string(),
                action.steps,
                action.sim_time
            )?;
            if action.movements > 0 {
                write!(f, "  {} moves ({} fallback)", action.movements, action.fallback_movements)?;
            }
            writeln!(f)?;
            if let Some(reason) = &action.reason {
                writeln!(f, "             because {reason}")?;
            }
        }
        for r in replans {
            write_replan(f, r)?;
        }
        if !self.perturbations.is_empty() {
            writeln!(f, "perturbations:")?;
            for p in &self.perturbations {
                writeln!(f, "  t={:>6.2}s  {}", p.time, p.description)?;
            }
        }
        if !self.coverage.is_empty() {
            writeln!(f, "coverage of the skills' networks:")?;
            for c in &self.coverage {
                writeln!(f, "  {c}")?;
            }
        }
        writeln!(f, "end state: {}", self.final_facts.join(" "))?;
        writeln!(
            f,
            "goal {}: {} ({} of {} actions done, {} replans, {} steps, {:.2} s simulated)",
            if self.goal_reached { "reached" } else { "NOT reached" },
            self.goal,
            self.effects_reproduced(),
            self.actions.len(),
            self.replans.len(),
            self.steps,
            self.sim_time
        )?;
        if !self.goal_reached {
            writeln!(f, "run ended: {}", self.end_reason)?;
        }
        Ok(())
    }
}

fn write_replan(f: &mut fmt::Formatter<'_>, r: &Replan) -> fmt::Result {
    writeln!(f, "  t={:>6.2}s  REPLAN because {}", r.time, r.cause)?;
    if r.new_plan.is_empty() {
        writeln!(f, "             new plan: (none)")
    } else {
        writeln!(f, "             new plan: {}", r.new_plan.join(" "))
    }
}
