//! `on_event=`: the run's events (start, each action's start and end, stalls, replans,
//! perturbations, fact changes, the end; each control cycle on request) as dicts passed to a
//! Python callable while the run goes on, so a notebook can plot as the robot moves.
//!
//! Every event has `kind` and `time` (the robot's clock, seconds). An exception the callback
//! raises stops the run at its next control cycle and is raised by `run` when it has ended.

use std::sync::atomic::{AtomicBool, Ordering};

use executor::facts::FactSet;
use executor::observer::{MovementRecord, RunObserver, RunStart};
use executor::report::{ActionOutcome, ActionReport, PerturbationReport, Replan, RunReport};
use executor::snapshot::Snapshot;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The observer that hands each event to a Python callable.
#[derive(Debug)]
pub struct PythonEvents {
    callback: Py<PyAny>,
    /// Whether every control cycle is an event too (`step_events=True`).
    steps: bool,
    /// The run's stop flag, set when the callback raises.
    stop: &'static AtomicBool,
    /// The callback's first exception.
    pub error: Option<PyErr>,
    /// The time of the last step, for events that carry none of their own.
    time: f64,
}

impl PythonEvents {
    pub fn new(callback: Py<PyAny>, steps: bool, stop: &'static AtomicBool) -> Self {
        Self { callback, steps, stop, error: None, time: 0.0 }
    }

    /// Calls the callback with the event `kind` whose other fields `fill` sets.
    fn emit(
        &mut self,
        kind: &str,
        time: f64,
        fill: impl FnOnce(&Bound<'_, PyDict>) -> PyResult<()>,
    ) {
        if self.error.is_some() {
            return;
        }
        let result = Python::attach(|py| {
            let event = PyDict::new(py);
            event.set_item("kind", kind)?;
            event.set_item("time", time)?;
            fill(&event)?;
            self.callback.call1(py, (event,)).map(drop)
        });
        if let Err(e) = result {
            self.error = Some(e);
            self.stop.store(true, Ordering::SeqCst);
        }
    }
}

/// A serde value as Python data (dicts, lists, numbers), exactly as `--json` prints it: through
/// JSON's value, so fixed-size arrays (positions) are lists as in the JSON, not tuples.
pub fn to_python<'py, T: serde::Serialize>(
    py: Python<'py>,
    value: &T,
) -> PyResult<Bound<'py, PyAny>> {
    let json = serde_json::to_value(value)
        .map_err(|e| crate::errors::internal(format!("a report that is not JSON: {e}")))?;
    pythonize::pythonize(py, &json).map_err(PyErr::from)
}

fn facts(facts: &FactSet) -> Vec<String> {
    facts.iter().map(ToString::to_string).collect()
}

impl RunObserver for PythonEvents {
    fn started(&mut self, start: &RunStart<'_>) {
        let (plan, cost, now) = (start.plan.to_vec(), start.plan_cost, start.world.time);
        let initial = facts(start.facts);
        self.emit("started", now, |e| {
            e.set_item("plan", plan)?;
            e.set_item("plan_cost", cost)?;
            e.set_item("facts", initial)
        });
    }

    fn step(&mut self, world: &Snapshot, action: usize, movement: Option<&MovementRecord>) {
        self.time = world.time;
        if !self.steps {
            return;
        }
        let ee = world.end_effector;
        let openness = world.openness;
        let positions: Vec<(String, [f64; 3])> = world
            .objects
            .iter()
            .map(|(n, o)| (n.clone(), [o.position.x, o.position.y, o.position.z]))
            .collect();
        let moved =
            movement.map(|m| (m.action.clone(), m.network.clone(), m.fallback, m.displacement));
        self.emit("step", world.time, |e| {
            e.set_item("action_index", action)?;
            e.set_item("end_effector", [ee.x, ee.y, ee.z])?;
            e.set_item("openness", openness)?;
            let objects = PyDict::new(e.py());
            for (name, p) in positions {
                objects.set_item(name, p)?;
            }
            e.set_item("objects", objects)?;
            match moved {
                Some((action, network, fallback, displacement)) => {
                    e.set_item("action", action)?;
                    e.set_item("network", network)?;
                    e.set_item("fallback", fallback)?;
                    e.set_item("displacement", displacement)
                }
                None => e.set_item("displacement", None::<[f64; 3]>),
            }
        });
    }

    fn facts_changed(&mut self, time: f64, now: &FactSet) {
        let now = facts(now);
        self.emit("facts", time, |e| e.set_item("facts", now));
    }

    fn action_started(&mut self, time: f64, index: usize, name: &str) {
        let name = name.to_owned();
        self.emit("action_started", time, |e| {
            e.set_item("index", index)?;
            e.set_item("action", name)
        });
    }

    fn action_ended(&mut self, report: &ActionReport) {
        let end = report.start_time + report.sim_time;
        let stalled = report.outcome == ActionOutcome::Stalled;
        self.emit("action_ended", end, |e| {
            e.set_item("action", &report.name)?;
            e.set_item("report", to_python(e.py(), report)?)?;
            e.set_item("outcome", report.outcome.to_string())
        });
        if stalled {
            self.emit("stalled", end, |e| {
                e.set_item("action", &report.name)?;
                e.set_item("reason", report.reason.clone())
            });
        }
    }

    fn replanned(&mut self, replan: &Replan) {
        self.emit("replanned", replan.time, |e| {
            e.set_item("cause", &replan.cause)?;
            e.set_item("plan", replan.new_plan.clone())
        });
    }

    fn perturbed(&mut self, perturbation: &PerturbationReport) {
        let time = self.time;
        self.emit("perturbed", time, |e| {
            e.set_item("perturbation", to_python(e.py(), perturbation)?)
        });
    }

    fn finished(&mut self, report: &RunReport) {
        self.emit("finished", report.sim_time, |e| {
            e.set_item("goal_reached", report.goal_reached)?;
            e.set_item("end_reason", &report.end_reason)
        });
    }
}
