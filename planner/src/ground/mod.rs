//! Grounding: from a lifted domain and problem to a [`Task`], in the stages of Fast Downward's
//! translator, one file each:
//!
//! 1. `normalise`: each action's precondition to negation normal form and then disjunctive
//!    normal form, one *schema* per disjunct, quantifiers resolved; effects flattened; a goal
//!    that is not a conjunction of ground literals compiled into one more, free, action.
//! 2. `reachability`: relaxed reachability as a Datalog fixpoint, evaluated semi-naively
//!    atom at a time with argument indexes, never over the cross product of the objects.
//! 3. `instantiate`: every reached schema binding becomes a ground operator; static atoms
//!    (of predicates no action changes) are checked and folded away, fluent atoms become facts.
//!
//! `symbols` holds the name tables all three share, `formula` the normalised conditions and
//! `binding` the variable bindings that reachability and instantiation join.

mod binding;
mod formula;
mod instantiate;
mod normalise;
mod reachability;
mod symbols;

use std::ops::ControlFlow;
use std::time::{Duration, Instant};

use crate::ast::{Domain, InitFact, Problem};
use crate::error::Error;
use crate::limits::{LimitChecker, LimitHit, Limits};
use crate::task::{GroundAtom, Task};

pub(crate) use instantiate::task_bytes;
use reachability::Reachability;
use symbols::Symbols;

/// Figures of one grounding.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct GroundStats {
    /// Facts of the task (reachable atoms of predicates some action changes).
    pub facts: usize,
    /// Ground operators.
    pub operators: usize,
    /// Reachable atoms of all predicates, static and type atoms included.
    pub reachable_atoms: usize,
    /// Wall-clock time of grounding.
    pub time: Duration,
}

/// Grounds `problem` over `domain` into a STRIPS task.
///
/// ```
/// use std::path::Path;
///
/// let (domain, problem) = planner::load(Path::new("../domains/blocksworld/p01.pddl"), None)?;
/// let (task, stats) = planner::ground::ground(&domain, &problem)?;
/// assert_eq!(stats.operators, task.operators().len());
/// // Two blocks: pick-up and put-down of each, stack and unstack of each ordered pair (the
/// // untyped domain does not forbid a block on itself, and relaxed reachability keeps it).
/// assert_eq!(task.operators().len(), 12);
/// assert!(task.fact_id("on", &["b2", "b1"]).is_some());
/// # Ok::<(), planner::Error>(())
/// ```
pub fn ground(domain: &Domain, problem: &Problem) -> Result<(Task, GroundStats), Error> {
    ground_with_init(domain, problem, &problem_init(problem))
}

/// The atoms of the problem's `:init`.
pub(crate) fn problem_init(problem: &Problem) -> Vec<GroundAtom> {
    problem
        .init
        .iter()
        .filter_map(|f| match f {
            InitFact::Atom(a) => Some(GroundAtom {
                predicate: a.predicate.clone(),
                args: a.terms.iter().map(|t| t.name().to_owned()).collect(),
            }),
            InitFact::Value { .. } => None,
        })
        .collect()
}

/// Grounds `problem` over `domain` with `init` as its initial atoms instead of the problem's
/// `:init` (function values still come from the problem): replanning from observed facts when
/// the grounding of the original task does not cover them.
pub fn ground_with_init(
    domain: &Domain,
    problem: &Problem,
    init: &[GroundAtom],
) -> Result<(Task, GroundStats), Error> {
    let start = Instant::now();
    let unbounded = Limits { timeout: None, memory_bytes: u64::MAX, stop: None };
    match ground_bounded(domain, problem, init, &mut LimitChecker::new(&unbounded, start))? {
        Grounded::Task(task, stats) => Ok((*task, stats)),
        // Not reached: neither bound can be passed.
        Grounded::Stopped(..) => Err(Error::Grounding {
            message: "grounding stopped at a bound it was not given".to_owned(),
        }),
    }
}

/// What a bounded grounding ended with.
#[derive(Debug)]
pub(crate) enum Grounded {
    /// The task.
    Task(Box<Task>, GroundStats),
    /// A bound was passed; the figures so far (reachable atoms, time).
    Stopped(LimitHit, GroundStats),
}

/// [`ground_with_init`] under the time and memory bounds of `checker`, checked inside the
/// reachability fixpoint and the instantiation loops against an estimate of grounding's tables.
pub(crate) fn ground_bounded(
    domain: &Domain,
    problem: &Problem,
    init: &[GroundAtom],
    checker: &mut LimitChecker,
) -> Result<Grounded, Error> {
    let start = Instant::now();
    let stopped = |hit, reachable_atoms| {
        let stats =
            GroundStats { reachable_atoms, time: start.elapsed(), ..GroundStats::default() };
        Ok(Grounded::Stopped(hit, stats))
    };
    // The name tables and normalisation are linear in the task's size: checked after each.
    let mut symbols = Symbols::new(domain, problem)?;
    if let Some(hit) = checker.check_now(0) {
        return stopped(hit, 0);
    }
    let normalised = normalise::normalise(&mut symbols, domain, problem)?;
    if let Some(hit) = checker.check_now(0) {
        return stopped(hit, 0);
    }
    let mut reach = match Reachability::new(&mut symbols, &normalised, init, checker)? {
        Ok(reach) => reach,
        Err(hit) => return stopped(hit, 0),
    };
    if let ControlFlow::Break(hit) = reach.fixpoint(&symbols, &normalised, checker) {
        let atoms = reach.reached_atoms(&symbols);
        drop_later(reach);
        return stopped(hit, atoms);
    }
    let (task, reachable) =
        match instantiate::build_task(&symbols, &normalised, &reach, problem, checker)? {
            ControlFlow::Continue(built) => built,
            ControlFlow::Break(hit) => {
                let atoms = reach.reached_atoms(&symbols);
                drop_later(reach);
                return stopped(hit, atoms);
            }
        };
    let stats = GroundStats {
        facts: task.num_facts(),
        operators: task.operators().len(),
        reachable_atoms: reachable,
        time: start.elapsed(),
    };
    Ok(Grounded::Task(Box::new(task), stats))
}

/// Frees `tables` on another thread: grounding stopped at a bound returns at once rather than
/// after the seconds that freeing millions of reached atoms takes (a process that stops on
/// `--timeout` exits meanwhile; a longer-lived one gets the memory back shortly after).
pub(crate) fn drop_later<T: Send + 'static>(tables: T) {
    // A thread that cannot be started hands the tables back with the closure: freed here.
    let _ = std::thread::Builder::new().name("drop".into()).spawn(move || drop(tables));
}

fn unsupported(what: impl Into<String>) -> Error {
    Error::UnsupportedGrounding { what: what.into() }
}
