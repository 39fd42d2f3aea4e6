//! Hooks into a running plan: the MCAP recorder and the plot's trace collector implement
//! [`RunObserver`]; the loop calls it at every event. Every method has an empty default so an
//! observer implements only what it needs.

use std::path::Path;

use crate::facts::FactSet;
use crate::report::{ActionReport, PerturbationReport, Replan, RunReport};
use crate::snapshot::Snapshot;

/// What the run knows when it starts.
#[derive(Debug, Clone, Copy)]
pub struct RunStart<'a> {
    /// The problem's name.
    pub problem_name: &'a str,
    /// The problem file (PDDL or YAML); its text rides along in recordings.
    pub problem_file: &'a Path,
    /// The problem file's text.
    pub problem_text: &'a str,
    /// The domain file: the problem file itself when that holds both.
    pub domain_file: &'a Path,
    /// The domain file's text.
    pub domain_text: &'a str,
    /// The initial plan, one `(action arg …)` per step.
    pub plan: &'a [String],
    /// The initial plan's cost in the problem's task; `None` for a forced plan that names a
    /// step the task does not have.
    pub plan_cost: Option<u64>,
    /// Whether every action of the task costs one.
    pub unit_cost: bool,
    /// The facts observed at the start.
    pub facts: &'a FactSet,
    /// The world at the start.
    pub world: &'a Snapshot,
}

/// One inferred movement of a skill.
#[derive(Debug, Clone, PartialEq)]
pub struct MovementRecord {
    /// The action it serves, `(grasp croissant dish)`.
    pub action: String,
    /// Which network answered (`coarse`, `fine`), `rim-guard` when the rim guard replaced its
    /// movement (see the executor's guard module), or `wait` / `start-pose` for moves the
    /// executor makes itself.
    pub network: String,
    /// Whether the answer came from pooled neighbouring relation bins.
    pub fallback: bool,
    /// The commanded end-effector displacement, metres.
    pub displacement: [f64; 3],
    /// The commanded gripper openness, 0 to 100.
    pub openness: f64,
}

/// Receives the events of a run, in order.
#[allow(unused_variables)]
pub trait RunObserver {
    /// The run starts, after its first plan.
    fn started(&mut self, start: &RunStart<'_>) {}
    /// A world is watched without a run of its own (`planner sim serve --live`, a world that
    /// another process's run drives): its name and first state. No plan, facts or actions
    /// follow; [`RunObserver::step`] brings each later state, with action 0 and no movement.
    fn watching(&mut self, name: &str, world: &Snapshot) {}
    /// After every world step: the world after it, the index of the action running (into
    /// the run's action list) and the movement commanded, if a skill inferred one.
    fn step(&mut self, world: &Snapshot, action: usize, movement: Option<&MovementRecord>) {}
    /// The observed facts changed.
    fn facts_changed(&mut self, time: f64, facts: &FactSet) {}
    /// Action `index` (`name`) starts at `time`.
    fn action_started(&mut self, time: f64, index: usize, name: &str) {}
    /// An action ended (done, stalled, timed out or interrupted).
    fn action_ended(&mut self, report: &ActionReport) {}
    /// The executor replanned.
    fn replanned(&mut self, replan: &Replan) {}
    /// The world was perturbed.
    fn perturbed(&mut self, perturbation: &PerturbationReport) {}
    /// The run ended.
    fn finished(&mut self, report: &RunReport) {}
}

/// The observer that discards every event (a run whose report is all that counts).
impl RunObserver for () {}

/// Forwards every event to several observers.
#[derive(Default)]
pub struct Observers<'a> {
    /// The observers, called in order.
    pub list: Vec<&'a mut dyn RunObserver>,
}

impl std::fmt::Debug for Observers<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Observers({})", self.list.len())
    }
}

impl RunObserver for Observers<'_> {
    fn started(&mut self, start: &RunStart<'_>) {
        self.list.iter_mut().for_each(|o| o.started(start));
    }
    fn watching(&mut self, name: &str, world: &Snapshot) {
        self.list.iter_mut().for_each(|o| o.watching(name, world));
    }
    fn step(&mut self, world: &Snapshot, action: usize, movement: Option<&MovementRecord>) {
        self.list.iter_mut().for_each(|o| o.step(world, action, movement));
    }
    fn facts_changed(&mut self, time: f64, facts: &FactSet) {
        self.list.iter_mut().for_each(|o| o.facts_changed(time, facts));
    }
    fn action_started(&mut self, time: f64, index: usize, name: &str) {
        self.list.iter_mut().for_each(|o| o.action_started(time, index, name));
    }
    fn action_ended(&mut self, report: &ActionReport) {
        self.list.iter_mut().for_each(|o| o.action_ended(report));
    }
    fn replanned(&mut self, replan: &Replan) {
        self.list.iter_mut().for_each(|o| o.replanned(replan));
    }
    fn perturbed(&mut self, perturbation: &PerturbationReport) {
        self.list.iter_mut().for_each(|o| o.perturbed(perturbation));
    }
    fn finished(&mut self, report: &RunReport) {
        self.list.iter_mut().for_each(|o| o.finished(report));
    }
}
