//! The paper's experiments over many seeds, in parallel: experiment 3 (heat the croissant: the
//! effects reproduced per run, as in Figure 11, and the full-task success rate with a 95% Wilson
//! interval), experiment 1 (the mazes: solved, and the object's final distance to the goal
//! cell's centre), experiment 2 (each perturbation test's success).

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;
use serde::Serialize;

use crate::domain_folder::DomainFolder;
use crate::error::{Error, Result};
use crate::executor::Executor;
use crate::observer::RunObserver;
use crate::report::RunReport;
use crate::robot::Robot;
use crate::run::{PerturbationSource, RunConfig};

/// The 95% Wilson score interval of `successes` out of `n`.
pub fn wilson_interval(successes: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let z = 1.959_963_984_540_054_f64;
    let (n, p) = (n as f64, successes as f64 / n as f64);
    let denom = 1.0 + z * z / n;
    let centre = (p + z * z / (2.0 * n)) / denom;
    let half = z * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt() / denom;
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// Runs `config` once per seed `seed..seed + runs` in parallel; `done` is called after each run
/// (from any thread). Reports come back in seed order.
pub fn run_seeds(
    executor: &Executor,
    config: &RunConfig,
    seed: u64,
    runs: usize,
    done: &(dyn Fn() + Sync),
) -> Result<Vec<RunReport>> {
    run_seeds_until(executor, config, seed, runs, done, &AtomicBool::new(false))
}

/// [`run_seeds`] that ends early once `stop` is set (by a SIGINT handler): the runs under way
/// stop at their next control cycle ([`Executor::run_until`]) and report it, the runs not yet
/// started are left out. Reports come back in seed order.
pub fn run_seeds_until(
    executor: &Executor,
    config: &RunConfig,
    seed: u64,
    runs: usize,
    done: &(dyn Fn() + Sync),
    stop: &AtomicBool,
) -> Result<Vec<RunReport>> {
    run_seeds_on(executor, config, seed, runs, done, stop, None, &open_simulated)
}

/// Opens the world of one run of an experiment (its config carries the run's seed): the
/// simulator ([`open_simulated`]) or another robot.
pub type OpenRobot<'a> = dyn Fn(&Executor, &RunConfig) -> Result<Box<dyn Robot>> + Sync + 'a;

/// The simulator of the executor's scene for a run of `config` (its seed, its perturbations).
pub fn open_simulated(executor: &Executor, config: &RunConfig) -> Result<Box<dyn Robot>> {
    Ok(Box::new(executor.simulated_robot(config)?))
}

/// [`run_seeds_until`] on the robots `open` makes, one per run in the run's own thread (the
/// physics world of `planner experiment --robot mujoco`), with one run, the `watched.0`th, also
/// told to `watched.1` (the live view of `planner experiment --live-run K`); the other runs go
/// on in parallel beside it.
#[allow(clippy::too_many_arguments)]
pub fn run_seeds_on(
    executor: &Executor,
    config: &RunConfig,
    seed: u64,
    runs: usize,
    done: &(dyn Fn() + Sync),
    stop: &AtomicBool,
    watched: Option<(usize, &mut (dyn RunObserver + Send))>,
    open: &OpenRobot<'_>,
) -> Result<Vec<RunReport>> {
    let all: Vec<usize> = (0..runs).collect();
    run_indices_on(executor, config, seed, &all, done, stop, watched, open)
}

/// [`run_seeds_on`] for some of a problem's runs: run `i` of `indices` has seed `seed + i`, as
/// in the whole experiment, so a shard's runs ([`crate::shard::Shard::problem_runs`]) report
/// what the same runs of the unsharded experiment report. `watched.0` is one of `indices`.
/// Reports come back in the order of `indices`.
#[allow(clippy::too_many_arguments)]
pub fn run_indices_on(
    executor: &Executor,
    config: &RunConfig,
    seed: u64,
    indices: &[usize],
    done: &(dyn Fn() + Sync),
    stop: &AtomicBool,
    watched: Option<(usize, &mut (dyn RunObserver + Send))>,
    open: &OpenRobot<'_>,
) -> Result<Vec<RunReport>> {
    let (index, observer) = match watched {
        Some((i, o)) => (Some(i), Some(o)),
        None => (None, None),
    };
    let observer = std::sync::Mutex::new(observer);
    let reports: Vec<Option<RunReport>> = indices
        .par_iter()
        .map(|&i| {
            if stop.load(Ordering::Relaxed) {
                return Ok(None);
            }
            let config = RunConfig { seed: seed + i as u64, ..config.clone() };
            let watching = if Some(i) == index {
                observer.lock().ok().and_then(|mut o| o.take())
            } else {
                None
            };
            let mut robot = open(executor, &config)?;
            let report = match watching {
                Some(o) => executor.run_on(&mut *robot, &config, o, stop),
                None => executor.run_on(&mut *robot, &config, &mut (), stop),
            };
            done();
            report.map(Some)
        })
        .collect::<Result<_>>()?;
    Ok(reports.into_iter().flatten().collect())
}

/// The summary of many runs of one problem.
#[derive(Debug, Clone, Serialize)]
pub struct ExperimentSummary {
    /// The problem's name.
    pub name: String,
    /// Runs made.
    pub runs: usize,
    /// Runs that reached the goal.
    pub successes: usize,
    /// `successes / runs`.
    pub success_rate: f64,
    /// 95% Wilson interval of the success rate.
    pub interval: (f64, f64),
    /// The length of the initial plan (the number of effects a complete run reproduces).
    pub plan_length: usize,
    /// How many runs reproduced k effects, k = 0..=plan_length (paper Figure 11).
    pub effects_histogram: Vec<usize>,
    /// Mean replans per run.
    pub mean_replans: f64,
    /// Runs that replanned at least once.
    pub runs_with_replans: usize,
    /// The most replans of one run.
    pub max_replans: usize,
    /// Per action (the plan step's action name), how often its first attempt in a run was
    /// done: a step replanning recovered still counts as failed at its first try.
    pub first_tries: Vec<FirstTries>,
    /// Per skill, the share of the configurations the runs visited that the networks saw
    /// (summed over the runs).
    pub coverage: Vec<crate::coverage::SkillCoverage>,
    /// Mean simulated seconds per run.
    pub mean_sim_time: f64,
    /// Containers the arm knocked off their support, over all runs (issue 11's measure of what
    /// the rim guard or repellers prevent).
    pub containers_knocked: usize,
    /// Runs in which the arm knocked at least one container off its support.
    pub runs_with_containers_knocked: usize,
    /// The object's final distance to the goal cell's centre (maze experiments), per run.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub final_errors: Vec<f64>,
    /// Every run's report, in seed order.
    pub reports: Vec<RunReport>,
}

impl ExperimentSummary {
    /// Summarises reports; "effects reproduced" counts the initial plan's effects, each once,
    /// whether by the first attempt or after a replan.
    pub fn new(name: impl Into<String>, reports: Vec<RunReport>, final_errors: Vec<f64>) -> Self {
        let runs = reports.len();
        let successes = reports.iter().filter(|r| r.goal_reached).count();
        let plan_length = reports.iter().map(|r| r.initial_plan.len()).max().unwrap_or(0);
        let mut effects_histogram = vec![0; plan_length + 1];
        for r in &reports {
            let k = if r.goal_reached { plan_length } else { effects_of_plan(r).min(plan_length) };
            effects_histogram[k] += 1;
        }
        let mean = |f: &dyn Fn(&RunReport) -> f64| {
            if runs == 0 { 0.0 } else { reports.iter().map(f).sum::<f64>() / runs as f64 }
        };
        Self {
            name: name.into(),
            runs,
            successes,
            success_rate: if runs == 0 { 0.0 } else { successes as f64 / runs as f64 },
            interval: wilson_interval(successes, runs),
            plan_length,
            effects_histogram,
            mean_replans: mean(&|r| r.replans.len() as f64),
            runs_with_replans: reports.iter().filter(|r| !r.replans.is_empty()).count(),
            max_replans: reports.iter().map(|r| r.replans.len()).max().unwrap_or(0),
            first_tries: FirstTries::of(&reports),
            coverage: crate::coverage::SkillCoverage::summed(
                reports.iter().map(|r| &r.coverage[..]),
            ),
            mean_sim_time: mean(&|r| r.sim_time),
            containers_knocked: reports
                .iter()
                .map(|r| r.knocked.iter().filter(|k| k.container).count())
                .sum(),
            runs_with_containers_knocked: reports
                .iter()
                .filter(|r| r.knocked.iter().any(|k| k.container))
                .count(),
            final_errors,
            reports,
        }
    }
}

/// How often an action's first attempt at a plan step was done.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct FirstTries {
    /// The action's name (`grasp`).
    pub action: String,
    /// Plan steps of this action attempted, each counted once per run (its first attempt).
    pub tries: usize,
    /// Of those, first attempts that were done.
    pub done: usize,
}

impl FirstTries {
    /// Per action name, over every run: the first attempt of each distinct step
    /// (`(grasp croissant dish)`) in a run, and whether it was done. Preconditions that failed
    /// are not tries: the skill never ran.
    fn of(reports: &[RunReport]) -> Vec<Self> {
        let mut by_action: std::collections::BTreeMap<String, (usize, usize)> =
            std::collections::BTreeMap::new();
        for report in reports {
            let mut tried = std::collections::HashSet::new();
            for a in &report.actions {
                if a.outcome == crate::report::ActionOutcome::PreconditionFailed
                    || !tried.insert(&a.name)
                {
                    continue;
                }
                let action = a.name.trim_start_matches('(').split([' ', ')']).next().unwrap_or("");
                let entry = by_action.entry(action.to_owned()).or_default();
                entry.0 += 1;
                entry.1 += usize::from(a.outcome == crate::report::ActionOutcome::Done);
            }
        }
        by_action.into_iter().map(|(action, (tries, done))| Self { action, tries, done }).collect()
    }
}

/// The initial plan's steps whose action was carried out `done` at some point, in order.
fn effects_of_plan(report: &RunReport) -> usize {
    let mut done =
        report.actions.iter().filter(|a| a.outcome == crate::report::ActionOutcome::Done);
    report.initial_plan.iter().take_while(|step| done.any(|a| &a.name == *step)).count()
}

impl fmt::Display for ExperimentSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{}: {} runs", self.name, self.runs)?;
        writeln!(f, "  effects reproduced per run (of {}):", self.plan_length)?;
        for (k, count) in self.effects_histogram.iter().enumerate() {
            if *count > 0 {
                writeln!(
                    f,
                    "    {k:>2} effects: {count:>4} runs {}",
                    "#".repeat((*count).min(60))
                )?;
            }
        }
        writeln!(
            f,
            "  full task: {}/{} = {:.1}% (95% Wilson interval {:.1}%–{:.1}%)",
            self.successes,
            self.runs,
            100.0 * self.success_rate,
            100.0 * self.interval.0,
            100.0 * self.interval.1
        )?;
        writeln!(
            f,
            "  replans: mean {:.2} per run, {} runs replanned, at most {} in a run; mean \
             simulated time {:.1} s",
            self.mean_replans, self.runs_with_replans, self.max_replans, self.mean_sim_time
        )?;
        if !self.first_tries.is_empty() {
            let tries: Vec<String> = self
                .first_tries
                .iter()
                .map(|t| format!("{} {}/{}", t.action, t.done, t.tries))
                .collect();
            writeln!(f, "  first try done: {}", tries.join(", "))?;
        }
        for c in &self.coverage {
            writeln!(f, "  coverage {c}")?;
        }
        writeln!(
            f,
            "  containers knocked off their support by the arm: {} in {} runs",
            self.containers_knocked, self.runs_with_containers_knocked
        )?;
        if !self.final_errors.is_empty() {
            let mut e = self.final_errors.clone();
            e.sort_by(f64::total_cmp);
            let median = e[e.len() / 2];
            let max = e.last().copied().unwrap_or(0.0);
            writeln!(
                f,
                "  final distance to the goal cell's centre: median {:.1} mm, max {:.1} mm",
                1000.0 * median,
                1000.0 * max
            )?;
        }
        Ok(())
    }
}

/// One of the paper's experiments, the kitchen in generated layouts, or any problem file.
#[derive(Debug, Clone, PartialEq)]
pub enum Experiment {
    /// Experiment 3: `domains/kitchen/heat_croissant.pddl`.
    HeatCroissant,
    /// Experiment 1, maze 1 or 2.
    Maze(u8),
    /// Experiment 2: the two perturbation tests, on `domains/kitchen/cold_to_pan.pddl` and
    /// `grasp_croissant.pddl`.
    PerturbationTests,
    /// Experiment 3 in `count` kitchens laid out differently ([`sim::kitchen_layout::KitchenLayout`], seeds 1 to
    /// `count`), with the skills of `domains/kitchen` (issue 11).
    KitchenLayouts {
        /// How many layouts.
        count: u64,
    },
    /// Any problem file, with its domain folder's skills, scene and perception.
    Problem(PathBuf),
}

/// One problem an experiment runs.
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentProblem {
    /// Its name in the table.
    pub name: String,
    /// The problem file.
    pub problem: PathBuf,
    /// The domain file, when it is not found beside the problem (a generated layout's problem
    /// lies in a scratch folder, its domain in `domains/kitchen`).
    pub domain: Option<PathBuf>,
    /// The perturbations it gets (`None`: the caller's).
    pub perturbation: Option<PerturbationSource>,
}

impl Experiment {
    /// The experiment named on the command line: `heat-croissant`, `maze1`, `maze2`,
    /// `perturbation-tests`, `kitchen-layouts` (with `layouts` layouts), or a problem file
    /// (`.pddl`, `.yaml`, `.yml`).
    pub fn parse(name: &str, layouts: u64) -> Result<Self> {
        match name {
            "heat-croissant" => Ok(Self::HeatCroissant),
            "maze1" => Ok(Self::Maze(1)),
            "maze2" => Ok(Self::Maze(2)),
            "perturbation-tests" => Ok(Self::PerturbationTests),
            "kitchen-layouts" => Ok(Self::KitchenLayouts { count: layouts }),
            other if planner::load::Format::from_extension(Path::new(other)).is_some() => {
                Ok(Self::Problem(PathBuf::from(other)))
            }
            other => Err(Error::UnknownExperiment(other.to_string())),
        }
    }

    /// The problems it runs. `scratch` is a folder the caller keeps until the runs are done:
    /// the kitchen layouts write their problems and scenes there.
    ///
    /// # Errors
    /// [`Error::Write`] when a layout cannot be written to `scratch`.
    pub fn problems(&self, domains: &Path, scratch: &Path) -> Result<Vec<ExperimentProblem>> {
        let plain = |name: String, problem: PathBuf| ExperimentProblem {
            name,
            problem,
            domain: None,
            perturbation: None,
        };
        Ok(match self {
            Self::HeatCroissant => {
                vec![plain("heat-croissant".into(), domains.join("kitchen/heat_croissant.pddl"))]
            }
            Self::Maze(n) => {
                vec![plain(format!("maze{n}"), domains.join(format!("maze/maze{n}.pddl")))]
            }
            // Test 1 takes the croissant to the pan; test 2 is the grasp alone (Figure 9b), so
            // that only a completed grasp reaches its goal.
            Self::PerturbationTests => [
                ("croissant-and-pan-moved", "kitchen/cold_to_pan.pddl"),
                ("displaced-and-moved-twice", "kitchen/grasp_croissant.pddl"),
            ]
            .into_iter()
            .map(|(name, problem)| ExperimentProblem {
                perturbation: Some(PerturbationSource::Named(name.to_string())),
                ..plain(format!("test {name}"), domains.join(problem))
            })
            .collect(),
            Self::KitchenLayouts { count } => (1..=*count)
                .map(|seed| {
                    let layout = sim::kitchen_layout::KitchenLayout::random(seed);
                    // Each problem with its own scene beside it, as the domain folder pairs them.
                    let problem = scratch.join(format!("{}.pddl", layout.name()));
                    let scene = DomainFolder::problem_scene(&problem);
                    for (path, text) in
                        [(&problem, layout.problem_pddl()), (&scene, layout.scene_yaml())]
                    {
                        std::fs::write(path, text)
                            .map_err(|source| Error::Write { path: path.clone(), source })?;
                    }
                    Ok(ExperimentProblem {
                        domain: Some(DomainFolder::at(&domains.join("kitchen")).domain()?),
                        ..plain(layout.name(), problem)
                    })
                })
                .collect::<Result<_>>()?,
            Self::Problem(path) => {
                let name = path.file_stem().map_or_else(
                    || path.display().to_string(),
                    |s| s.to_string_lossy().into_owned(),
                );
                vec![plain(name, path.clone())]
            }
        })
    }
}

/// The object's final distance to the centre of the goal cell, for maze runs: the goal's
/// `(at ?o ?cell)` atoms read against the scene's grid.
pub fn maze_final_error(executor: &Executor, report: &RunReport) -> Option<f64> {
    let grid = executor.scene().grid()?;
    // The first goal atom `(P ?o ?cell)` whose second argument names a cell of the grid.
    let inner = report.goal.trim().trim_start_matches("(and");
    let (object, (r, c)) = inner.split_inclusive(')').find_map(|atom| {
        let goal = crate::facts::Fact::parse(atom.trim())?;
        Some((goal.args.first()?.clone(), grid.parse_cell(goal.args.get(1)?)?))
    })?;
    let object = &object;
    let centre = grid.centre(r, c);
    let p = report.final_positions.get(object)?;
    Some(((p[0] - centre.x).powi(2) + (p[1] - centre.y).powi(2)).sqrt())
}
