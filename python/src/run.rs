//! `run(problem, ...)`: plan, then execute the plan with the domain folder's skills in the
//! simulator or on a Python robot, replanning when a skill stalls, as `planner run` does; the
//! report is the dict `planner run --json` prints.

use std::path::PathBuf;

use executor::{
    Executor, RunConfig, observer::Observers, record::RunRecorder, run::PerturbationSource,
};
use pyo3::prelude::*;

use crate::domain::Problem;
use crate::errors;
use crate::events::{PythonEvents, to_python};
use crate::robot::PythonRobot;

/// The loop's options as `planner run`'s flags name them.
#[derive(Debug, Clone)]
pub struct LoopOptions {
    pub execution: executor::run::Execution,
    pub fallback: skills::fallback::Fallback,
}

impl LoopOptions {
    /// `execution=` (per-cycle, unguarded, paper) and `fallback=` (default, paper, none).
    pub fn parse(execution: &str, fallback: &str) -> PyResult<Self> {
        use executor::run::Execution;
        use skills::fallback::Fallback;
        let execution = match execution {
            "per-cycle" => Execution::PerCycle,
            "unguarded" => Execution::PerCycleUnguarded,
            "paper" => Execution::Paper,
            other => {
                return Err(errors::config(format!(
                    "execution={other:?}: expected per-cycle, unguarded or paper"
                )));
            }
        };
        let fallback = match fallback {
            "default" => Fallback::Default,
            "paper" => Fallback::Paper,
            "none" => Fallback::None,
            other => {
                return Err(errors::config(format!(
                    "fallback={other:?}: expected default, paper or none"
                )));
            }
        };
        Ok(Self { execution, fallback })
    }

    /// A run's configuration with these options, the perturbations `perturb` names (`random`,
    /// a schedule file or a built-in schedule), and the replans allowed.
    pub fn config(
        &self,
        perturb: Option<&str>,
        random_count: usize,
        max_replans: usize,
        repellers: bool,
    ) -> RunConfig {
        RunConfig {
            perturbations: perturb
                .map_or(PerturbationSource::None, |p| PerturbationSource::parse(p, random_count)),
            max_replans,
            execution: self.execution,
            fallback: self.fallback,
            repellers,
            ..RunConfig::default()
        }
    }
}

/// Loads the domain folder of `problem` (learning the skills whose cache is stale), as `planner
/// run` does, on the worker thread that `stop` stops.
pub fn load(
    problem: &Problem,
    stop: &'static std::sync::atomic::AtomicBool,
) -> executor::Result<Executor> {
    let path = problem.path.clone().unwrap_or_default();
    Executor::load_with(
        &path,
        problem.domain.path.as_deref(),
        &executor::demo_reader::DemoReader::default(),
        skills::stop::Stop::on(stop),
        &mut |_, _, _| {},
    )
}

/// What a run failed with, as the exception to raise: a Python robot's or callback's own
/// exception is the cause (or, from a callback, the exception itself).
fn failure(py: Python<'_>, error: &executor::Error, robot_error: Option<PyErr>) -> PyErr {
    let err = errors::from_executor(error);
    if let Some(cause) = robot_error {
        err.set_cause(py, Some(cause));
    }
    err
}

#[pyfunction]
#[pyo3(signature = (problem, *, seed = 0, robot = None, on_event = None, step_events = false,
    perturb = None, random_count = 3, max_replans = 5, random_starts = true, max_time = 600.0,
    execution = "per-cycle", fallback = "default", repellers = true, record = None))]
#[allow(clippy::too_many_arguments)] // the keywords of one call, as planner run's flags
pub fn run(
    py: Python<'_>,
    problem: &Problem,
    seed: u64,
    robot: Option<Py<PyAny>>,
    on_event: Option<Py<PyAny>>,
    step_events: bool,
    perturb: Option<String>,
    random_count: usize,
    max_replans: usize,
    random_starts: bool,
    max_time: f64,
    execution: &str,
    fallback: &str,
    repellers: bool,
    record: Option<PathBuf>,
) -> PyResult<Py<PyAny>> {
    problem.file("run")?;
    if !(max_time.is_finite() && max_time > 0.0) {
        return Err(errors::config(format!(
            "max_time={max_time}: expected a positive number of seconds"
        )));
    }
    let robot = match robot {
        Some(r) => match r.bind(py).extract::<String>() {
            Ok(name) if name == "sim" => None,
            Ok(name) => {
                return Err(errors::config(format!(
                    "robot={name:?}: expected \"sim\" or a Python robot object (is2l.Robot); MuJoCo runs through a Python world (examples/mujoco_kitchen.py) or the CLI's --robot mujoco"
                )));
            }
            Err(_) => Some(r),
        },
        None => None,
    };
    if robot.is_some() && perturb.is_some() {
        return Err(errors::config(
            "perturb= schedules are the simulator's; a Python robot's world perturbs itself",
        ));
    }
    let options = LoopOptions::parse(execution, fallback)?;
    let config = RunConfig {
        seed,
        perturbations: perturb
            .as_deref()
            .map_or(PerturbationSource::None, |p| PerturbationSource::parse(p, random_count)),
        max_replans,
        random_starts,
        max_time,
        execution: options.execution,
        fallback: options.fallback,
        repellers,
        ..RunConfig::default()
    };
    let problem = problem.clone();
    let outcome = crate::interrupt::interruptible(py, move |stop| {
        let executor = match load(&problem, stop) {
            Ok(e) => e,
            Err(e) => {
                return Outcome::failed(Failure::Executor(e));
            }
        };
        if let Some(path) = &record
            && executor.files().all().iter().any(|input| same_file(input, path))
        {
            return Outcome::failed(Failure::Python(errors::config(format!(
                "record={}: that is an input of the run; it is not overwritten",
                path.display()
            ))));
        }
        let mut recorder = match record.as_deref().map(RunRecorder::create).transpose() {
            Ok(r) => r,
            Err(e) => {
                return Outcome::failed(Failure::Executor(e));
            }
        };
        let mut events = on_event.map(|callback| PythonEvents::new(callback, step_events, stop));
        let mut python_robot =
            match robot.map(|r| PythonRobot::new(r, &executor.world())).transpose() {
                Ok(r) => r,
                Err(e) => {
                    return Outcome::failed(Failure::Python(e));
                }
            };
        let report = {
            let mut observers = Observers::default();
            if let Some(r) = recorder.as_mut() {
                observers.list.push(r);
            }
            if let Some(e) = events.as_mut() {
                observers.list.push(e);
            }
            match python_robot.as_mut() {
                Some(r) => executor.run_on(r, &config, &mut observers, stop),
                None => executor.run_until(&config, &mut observers, stop),
            }
        };
        // A run the robot ended still leaves its recording; any other failure leaves none.
        let report = match (report, recorder) {
            (Ok(report), Some(r)) => r.finish().map(|_| report),
            (Err(e @ executor::Error::Robot(_)), Some(r)) => Err(r.finish().err().unwrap_or(e)),
            (report, _) => report,
        };
        Outcome {
            report: report.map_err(Failure::Executor),
            robot_error: python_robot.and_then(|r| r.error),
            callback_error: events.and_then(|e| e.error),
        }
    })?;
    if let Some(e) = outcome.callback_error {
        return Err(e);
    }
    match outcome.report {
        Ok(report) => Ok(to_python(py, &report)?.unbind()),
        Err(Failure::Executor(e)) => Err(failure(py, &e, outcome.robot_error)),
        Err(Failure::Python(e)) => Err(e),
    }
}

/// What one run's worker thread hands back.
struct Outcome {
    report: Result<executor::RunReport, Failure>,
    /// The first exception of the Python robot's methods.
    robot_error: Option<PyErr>,
    /// The first exception of the `on_event` callback.
    callback_error: Option<PyErr>,
}

impl Outcome {
    /// A run that failed before it started.
    fn failed(why: Failure) -> Self {
        Self { report: Err(why), robot_error: None, callback_error: None }
    }
}

/// Why a run has no report.
enum Failure {
    Executor(executor::Error),
    Python(PyErr),
}

/// Whether two paths name the same file (the second need not exist).
fn same_file(a: &std::path::Path, b: &std::path::Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}
