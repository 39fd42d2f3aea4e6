//! `plan(problem, ...)` -> `Plan`, and `validate(problem, plan)` -> `Verdict`: the planner as
//! `planner plan` and `planner validate` run it, with the same defaults (LAMA's first search)
//! and the same answers (a plan's cost equals the CLI's).

use std::path::PathBuf;
use std::str::FromStr;
use std::time::Duration;

use planner::{
    error::Source,
    heuristic::HeuristicKind,
    limits::Limits,
    plan::SearchOutcome,
    search::{CostType, SearchAlgorithm, choice::SearchChoice},
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::domain::Problem;
use crate::errors;

/// A plan: its steps as `(action arg ...)` labels, its cost, and how the search found it.
#[pyclass(module = "is2l", frozen)]
#[derive(Debug)]
pub struct Plan {
    /// The steps, `(pick-up b2)`, in order.
    #[pyo3(get)]
    steps: Vec<String>,
    /// The sum of the steps' costs (the number of steps under unit costs).
    #[pyo3(get)]
    cost: u64,
    /// Whether every action costs one.
    #[pyo3(get)]
    unit_cost: bool,
    /// The plan in the IPC format, as `planner plan` prints it.
    ipc: String,
    /// Grounding and search figures, the same fields as `planner plan --json`.
    stats: Py<PyDict>,
}

#[pymethods]
impl Plan {
    /// Grounding and search figures: expanded, generated, evaluated, initial_h, facts,
    /// operators, grounding_time_s, search_time_s, total_time_s, search, heuristic.
    #[getter]
    fn stats(&self, py: Python<'_>) -> Py<PyDict> {
        self.stats.clone_ref(py)
    }

    /// The plan in the IPC format (one `(action arg ...)` per line, the cost as a comment).
    fn to_ipc(&self) -> String {
        self.ipc.clone()
    }

    /// Writes the plan in the IPC format to `path`.
    fn save(&self, path: PathBuf) -> PyResult<()> {
        std::fs::write(&path, &self.ipc).map_err(|e| {
            errors::raise(
                executor::exit::Exit::Input,
                format!("{}: cannot write the plan: {e}", path.display()),
                None,
            )
        })
    }

    fn __len__(&self) -> usize {
        self.steps.len()
    }

    fn __repr__(&self) -> String {
        format!("Plan({} steps, cost {})", self.steps.len(), self.cost)
    }
}

/// What `validate` says of a plan.
#[pyclass(module = "is2l", frozen)]
#[derive(Debug, Clone)]
pub struct Verdict {
    /// Whether the plan is valid: every step applicable in turn and the goal reached.
    #[pyo3(get)]
    valid: bool,
    /// The cost of the steps applied.
    #[pyo3(get)]
    cost: u64,
    /// How many steps applied.
    #[pyo3(get)]
    steps_applied: usize,
    /// Whether costs are unit.
    #[pyo3(get)]
    unit_cost: bool,
    /// Why the plan fails (the step, the unmet precondition or goal), None when valid.
    #[pyo3(get)]
    failure: Option<String>,
}

#[pymethods]
impl Verdict {
    fn __bool__(&self) -> bool {
        self.valid
    }

    fn __repr__(&self) -> String {
        match &self.failure {
            None => format!("Verdict(valid, cost {})", self.cost),
            Some(f) => format!("Verdict(invalid: {f})"),
        }
    }
}

/// A name the planner reads (`lama`, `astar`, `lmcut`, ...) or a config error naming `what`.
fn parse_named<T: FromStr<Err = String>>(what: &str, name: Option<&str>) -> PyResult<Option<T>> {
    name.map(|n| T::from_str(n).map_err(|e| errors::config(format!("{what}={n:?}: {e}"))))
        .transpose()
}

/// Plans for `problem` (see the stub for the keywords).
#[pyfunction]
#[pyo3(signature = (problem, *, search = None, heuristic = None, optimal = false, anytime = false,
    cost_type = "one", type_based = true, deferred_evaluation = true, bound = None,
    timeout = None, memory_limit = planner::limits::DEFAULT_MEMORY_LIMIT_MB))]
#[allow(clippy::too_many_arguments)] // the keywords of one call, as planner plan's flags
pub fn plan(
    py: Python<'_>,
    problem: &Problem,
    search: Option<&str>,
    heuristic: Option<&str>,
    optimal: bool,
    anytime: bool,
    cost_type: &str,
    type_based: bool,
    deferred_evaluation: bool,
    bound: Option<u64>,
    timeout: Option<f64>,
    memory_limit: u64,
) -> PyResult<Plan> {
    let choice = SearchChoice {
        optimal,
        algorithm: parse_named::<SearchAlgorithm>("search", search)?,
        heuristic: parse_named::<HeuristicKind>("heuristic", heuristic)?,
        anytime,
        cost_type: parse_named::<CostType>("cost_type", Some(cost_type))?.unwrap_or(CostType::One),
        type_based,
        deferred_evaluation,
        bound,
    };
    let config = choice.config().map_err(errors::config)?;
    let mut limits = Limits::new();
    if let Some(t) = timeout {
        if !(t.is_finite() && t > 0.0 && t < 1e9) {
            return Err(errors::config(format!(
                "timeout={t}: expected a positive number of seconds"
            )));
        }
        limits = limits.with_timeout(Duration::from_secs_f64(t));
    }
    if memory_limit == 0 {
        return Err(errors::config("memory_limit=0: expected a positive number of MiB"));
    }
    limits = limits.with_memory_mb(memory_limit);
    let (domain, task) = (problem.domain.domain.clone(), problem.problem.clone());
    let solution = crate::interrupt::interruptible(py, move |stop| {
        planner::solve(&domain, &task, &config, &limits.with_stop(stop))
    })?
    .map_err(|e| errors::from_planner(&e))?;
    let result = &solution.result;
    let stats = &result.stats;
    let ground = &solution.grounding;
    let figures = PyDict::new(py);
    figures.set_item("outcome", result.outcome.name())?;
    figures.set_item("expanded", stats.expanded)?;
    figures.set_item("generated", stats.generated)?;
    figures.set_item("evaluated", stats.evaluated)?;
    figures.set_item("initial_h", stats.initial_h)?;
    figures.set_item("facts", ground.facts)?;
    figures.set_item("operators", ground.operators)?;
    figures.set_item("grounding_time_s", ground.time.as_secs_f64())?;
    figures.set_item("search_time_s", stats.search_time.as_secs_f64())?;
    figures.set_item("total_time_s", solution.time.as_secs_f64())?;
    figures.set_item("search", config.algorithm.name())?;
    figures.set_item("heuristic", config.heuristic.name())?;
    match &result.outcome {
        SearchOutcome::Solved(plan) => Ok(Plan {
            steps: plan.steps.iter().map(|s| s.label()).collect(),
            cost: plan.cost,
            unit_cost: plan.unit_cost,
            ipc: plan.to_ipc(),
            stats: figures.unbind(),
        }),
        outcome => {
            let why = match outcome {
                SearchOutcome::Unsolvable => "the task is unsolvable (search space exhausted)",
                SearchOutcome::Incomplete => "the search ended without a plan (incomplete)",
                SearchOutcome::OutOfTime => "out of time",
                _ => "out of memory",
            };
            let err = errors::raise(
                executor::exit::of_outcome(outcome),
                format!("no plan for {}: {why}", problem.problem.name),
                None,
            );
            let _ = err.value(py).setattr("outcome", outcome.name());
            Err(err)
        }
    }
}

/// Checks `plan` (a `Plan`, a list of `(action arg ...)` steps, or an IPC plan file's path)
/// for `problem`, as `planner validate` does.
#[pyfunction]
pub fn validate(py: Python<'_>, problem: &Problem, plan: &Bound<'_, PyAny>) -> PyResult<Verdict> {
    let lines = if let Ok(p) = plan.cast::<Plan>() {
        planner::validate::parse_plan(&Source::new("<plan>", p.get().ipc.clone()))
    } else if let Ok(steps) = plan.extract::<Vec<String>>() {
        planner::validate::parse_plan(&Source::new("<steps>", steps.join("\n")))
    } else if let Ok(path) = plan.extract::<PathBuf>() {
        planner::validate::read_ipc_plan(&path)
    } else {
        return Err(errors::config(
            "plan must be a Plan, a list of steps such as [\"(pick-up b2)\"], or a plan file's path",
        ));
    }
    .map_err(|e| errors::from_planner(&e))?;
    let (domain, task) = (problem.domain.domain.clone(), problem.problem.clone());
    let verdict =
        crate::interrupt::interruptible(py, move |_| planner::validate(&domain, &task, &lines))?
            .map_err(|e| errors::from_planner(&e))?;
    Ok(Verdict {
        valid: verdict.is_valid(),
        cost: verdict.cost,
        steps_applied: verdict.steps_applied,
        unit_cost: verdict.unit_cost,
        failure: verdict.failure.as_ref().map(|f| f.to_string()),
    })
}
