//! `experiment(problem, runs=..., seed=...)`: many runs of one problem in parallel, seeds
//! `seed .. seed + runs`, as `planner experiment PROBLEM` runs them, one record per run that a
//! pandas DataFrame takes as it is (`pandas.DataFrame(is2l.experiment(...))`).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::domain::Problem;
use crate::errors;
use crate::events::to_python;
use crate::run::LoopOptions;

#[pyfunction]
#[pyo3(signature = (problem, *, runs = 10, seed = 0, perturb = None, random_count = 3,
    max_replans = 5, execution = "per-cycle", fallback = "default", repellers = true))]
#[allow(clippy::too_many_arguments)] // the keywords of one call, as planner experiment's flags
pub fn experiment(
    py: Python<'_>,
    problem: &Problem,
    runs: usize,
    seed: u64,
    perturb: Option<String>,
    random_count: usize,
    max_replans: usize,
    execution: &str,
    fallback: &str,
    repellers: bool,
) -> PyResult<Py<PyList>> {
    problem.file("experiment")?;
    if runs == 0 {
        return Err(errors::config("runs=0: expected at least one run"));
    }
    let config = LoopOptions::parse(execution, fallback)?.config(
        perturb.as_deref(),
        random_count,
        max_replans,
        repellers,
    );
    let problem = problem.clone();
    let reports = crate::interrupt::interruptible(py, move |stop| {
        let executor = crate::run::load(&problem, stop)?;
        executor::experiment::run_seeds_until(&executor, &config, seed, runs, &|| {}, stop)
    })?
    .map_err(|e| errors::from_executor(&e))?;
    let records = PyList::empty(py);
    for (index, report) in reports.iter().enumerate() {
        let record = PyDict::new(py);
        record.set_item("run", index)?;
        record.set_item("problem", &report.problem)?;
        record.set_item("seed", report.seed)?;
        record.set_item("goal_reached", report.goal_reached)?;
        record.set_item("replans", report.replans.len())?;
        record.set_item("actions", report.actions.len())?;
        let stalls = report
            .actions
            .iter()
            .filter(|a| a.outcome == executor::report::ActionOutcome::Stalled)
            .count();
        record.set_item("stalls", stalls)?;
        let movements: usize = report.actions.iter().map(|a| a.movements).sum();
        let fallback: usize = report.actions.iter().map(|a| a.fallback_movements).sum();
        record.set_item("movements", movements)?;
        record.set_item(
            "fallback_share",
            if movements == 0 { 0.0 } else { fallback as f64 / movements as f64 },
        )?;
        record.set_item("perturbations", report.perturbations.len())?;
        record.set_item("sim_time", report.sim_time)?;
        record.set_item("steps", report.steps)?;
        record.set_item("end_reason", &report.end_reason)?;
        record.set_item("report", to_python(py, report)?)?;
        records.append(record)?;
    }
    Ok(records.unbind())
}
