//! Hooks into a running plan: the MCAP recorder and the plot's trace collector implement
//! [`RunObserver`]; the loop calls it at every event. Every method has an empty default so an
//! observer implements only what it needs.

use crate::facts::FactSet;
use crate::report::{ActionReport, PerturbationReport, Replan, RunReport};
use crate::snapshot::Snapshot;

/// What the run knows when it starts.
#[derive(Debug, Clone, Copy)]
pub struct RunStart<'a> {
    pub problem_name: &'a str,
    /// The problem and domain files' text (they ride along in recordings).
    pub problem_text: &'a str,
    pub domain_text: &'a str,
    pub plan: &'a [String],
    pub facts: &'a FactSet,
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
    pub displacement: [f64; 3],
    pub openness: f64,
}

/// Receives the events of a run, in order.
#[allow(unused_variables)]
pub trait RunObserver {
    fn started(&mut self, start: &RunStart<'_>) {}
    /// After every world step: the world after it, the index of the action running (into
    /// the run's action list) and the movement commanded, if a skill inferred one.
    fn step(&mut self, world: &Snapshot, action: usize, movement: Option<&MovementRecord>) {}
    fn facts_changed(&mut self, time: f64, facts: &FactSet) {}
    fn action_started(&mut self, time: f64, index: usize, name: &str) {}
    fn action_ended(&mut self, report: &ActionReport) {}
    fn replanned(&mut self, replan: &Replan) {}
    fn perturbed(&mut self, perturbation: &PerturbationReport) {}
    fn finished(&mut self, report: &RunReport) {}
}

/// Forwards every event to several observers.
#[derive(Default)]
pub struct Observers<'a> {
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
