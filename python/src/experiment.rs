//! `experiment(problem, runs=..., seed=..., shard=...)`: many runs of one problem in parallel,
//! seeds `seed .. seed + runs` (or shard k of n of them), as `planner experiment PROBLEM [--shard
//! K/N]` runs them, one record per run that a pandas DataFrame takes as it is
//! (`pandas.DataFrame(is2l.experiment(...))`).

use executor::shard::Shard;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::domain::Problem;
use crate::errors;
use crate::events::to_python;
use crate::run::LoopOptions;

#[pyfunction]
#[pyo3(signature = (problem, *, runs = 10, seed = 0, perturb = None, random_count = 3,
    max_replans = 5, execution = "per-cycle", fallback = "default", repellers = true,
    shard = None))]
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
    shard: Option<(usize, usize)>,
) -> PyResult<Py<PyList>> {
    problem.file("experiment")?;
    if runs == 0 {
        return Err(errors::config("runs=0: expected at least one run"));
    }
    // Shard k of n: the runs whose number is k - 1 modulo n, as `planner experiment --shard`.
    let shard = match shard {
        None => Shard::WHOLE,
        Some((k, n)) => {
            Shard::new(k, n).map_err(|e| errors::config(format!("shard=({k}, {n}): {e}")))?
        }
    };
    let indices = shard.problem_runs(0, runs);
    let config = LoopOptions::parse(execution, fallback)?.config(
        perturb.as_deref(),
        random_count,
        max_replans,
        repellers,
    );
    let problem = problem.clone();
    let reports = crate::interrupt::interruptible(py, move |stop| {
        let executor = crate::run::load(&problem, stop)?;
        let open = executor::experiment::open_simulated;
        executor::experiment::run_indices_on(
            &executor,
            &config,
            seed,
            &indices,
            &|| {},
            stop,
            None,
            &open,
        )
    })?
    .map_err(|e| errors::from_executor(&e))?;
    let records = PyList::empty(py);
    for report in &reports {
        let record = PyDict::new(py);
        // The run's number in the whole experiment, whatever the shard.
        record.set_item("run", report.seed - seed)?;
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
        let (movements, fallback) = report.movements();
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
