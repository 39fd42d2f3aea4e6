//! One call from a domain and problem to a plan: grounding and search under one deadline and
//! one memory bound, as `planner plan` runs them.

use std::path::Path;
use std::time::{Duration, Instant};

use crate::ast::{Domain, Problem};
use crate::error::Error;
use crate::ground::{GroundStats, Grounded, ground_bounded, problem_init};
use crate::limits::{LimitChecker, LimitHit, Limits};
use crate::plan::{Plan, SearchOutcome, SearchResult, SearchStats};
use crate::search::{SearchConfig, search_reporting};
use crate::task::Task;

/// What [`solve`] found.
#[derive(Debug)]
pub struct Solution {
    /// The grounded task; `None` when grounding passed a bound (then the outcome says which).
    pub task: Option<Task>,
    /// Grounding's figures (facts and operators are 0 when it stopped early).
    pub grounding: GroundStats,
    /// The search's outcome and counters (default counters when grounding stopped early or
    /// left no time).
    pub result: SearchResult,
    /// Wall-clock time from the start of the call (of loading, for [`solve_files`]).
    pub time: Duration,
    /// The memory bound the search ran under, bytes: the caller's bound less the grounded
    /// task's estimated size, which stays in memory while the search runs (0 when grounding
    /// stopped early).
    pub search_memory_bytes: u64,
}

impl Solution {
    /// Whether grounding itself ran out of time or memory, before any search.
    pub fn stopped_in_grounding(&self) -> bool {
        self.task.is_none()
    }
}

/// Grounds `problem` over `domain` and searches it with `config`. `limits.timeout` covers both
/// (the search gets what grounding leaves); `limits.memory_bytes` bounds grounding's tables and
/// then the grounded task and the search's states and open lists together. Running out of either is an outcome
/// ([`SearchOutcome::OutOfTime`], [`SearchOutcome::OutOfMemory`]), not an error; errors are ill-defined
/// tasks only.
///
/// ```
/// use planner::{limits::Limits, plan::SearchOutcome, search::SearchConfig, error::Source, parse::parse_pddl, solve};
///
/// let domain = parse_pddl(&Source::new("d.pddl", "(define (domain d) (:predicates (on))
///     (:action switch :parameters () :precondition (and) :effect (on)))"))?.domain.unwrap();
/// let problem = parse_pddl(&Source::new("p.pddl",
///     "(define (problem p) (:domain d) (:init) (:goal (on)))"))?.problem.unwrap();
/// let solution = solve(&domain, &problem, &SearchConfig::optimal(), &Limits::new())?;
/// let SearchOutcome::Solved(plan) = &solution.result.outcome else { panic!("unsolved") };
/// assert_eq!(plan.to_ipc(), "(switch)\n; cost = 1 (unit cost)\n");
/// # Ok::<(), planner::Error>(())
/// ```
pub fn solve(
    domain: &Domain,
    problem: &Problem,
    config: &SearchConfig,
    limits: &Limits,
) -> Result<Solution, Error> {
    solve_since(domain, problem, config, limits, Instant::now(), &mut |_| {})
}

/// [`load`](fn@crate::load)s `problem` (with `domain`, or the domain found beside it) and [`solve`]s it;
/// the timeout counts from before loading.
pub fn solve_files(
    problem: &Path,
    domain: Option<&Path>,
    config: &SearchConfig,
    limits: &Limits,
) -> Result<Solution, Error> {
    solve_files_reporting(problem, domain, config, limits, &mut |_| {})
}

/// [`solve_files`], calling `report` with each plan as the search finds it (the first one, and
/// with [`SearchConfig::anytime`] each cheaper one; see [`crate::search::search_reporting`]).
pub fn solve_files_reporting(
    problem: &Path,
    domain: Option<&Path>,
    config: &SearchConfig,
    limits: &Limits,
    report: &mut dyn FnMut(&Plan),
) -> Result<Solution, Error> {
    let start = Instant::now();
    let (domain, problem) = crate::load(problem, domain)?;
    // Parsing a large file may take the whole time bound: checked before grounding starts.
    if let Some(hit) = LimitChecker::new(limits, start).check_now(0) {
        return Ok(Solution {
            task: None,
            grounding: GroundStats::default(),
            result: stopped(hit),
            time: start.elapsed(),
            search_memory_bytes: 0,
        });
    }
    solve_since(&domain, &problem, config, limits, start, report)
}

fn solve_since(
    domain: &Domain,
    problem: &Problem,
    config: &SearchConfig,
    limits: &Limits,
    start: Instant,
    report: &mut dyn FnMut(&Plan),
) -> Result<Solution, Error> {
    let mut checker = LimitChecker::new(limits, start);
    let (task, grounding) =
        match ground_bounded(domain, problem, &problem_init(problem), &mut checker)? {
            Grounded::Task(task, stats) => (*task, stats),
            Grounded::Stopped(hit, grounding) => {
                return Ok(Solution {
                    task: None,
                    grounding,
                    result: stopped(hit),
                    time: start.elapsed(),
                    search_memory_bytes: 0,
                });
            }
        };
    // The task stays in memory while the search runs: the search gets what it leaves of the
    // bound (without this, task and search together overshot --memory-limit by up to 18%).
    let left_for_search = limits.memory_bytes.saturating_sub(crate::ground::task_bytes(&task));
    let search_limits = Limits { memory_bytes: left_for_search, ..*limits };
    let result = match limits.timeout.map(|t| t.checked_sub(start.elapsed())) {
        _ if left_for_search == 0 => stopped(LimitHit::Memory),
        _ if checker.deadline_passed() => stopped(LimitHit::Time),
        None => search_reporting(&task, config, &search_limits, report),
        Some(Some(left)) if !left.is_zero() => {
            search_reporting(&task, config, &search_limits.with_timeout(left), report)
        }
        Some(_) => stopped(LimitHit::Time),
    };
    Ok(Solution {
        task: Some(task),
        grounding,
        result,
        time: start.elapsed(),
        search_memory_bytes: left_for_search,
    })
}

/// The result of a search that never ran because a bound was passed before it.
fn stopped(hit: LimitHit) -> SearchResult {
    let outcome = match hit {
        LimitHit::Time => SearchOutcome::OutOfTime,
        LimitHit::Memory => SearchOutcome::OutOfMemory,
    };
    SearchResult { outcome, stats: SearchStats::default() }
}
