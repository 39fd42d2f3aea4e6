//! Grounding: from a lifted domain and problem to a [`Task`], in the stages of Fast Downward's
//! translator, one file each:
//!
//! 1. [`normalise`]: each action's precondition to negation normal form and then disjunctive
//!    normal form, one *schema* per disjunct, quantifiers resolved; effects flattened; a goal
//!    that is not a conjunction of ground literals compiled into one more, free, action.
//! 2. [`reachability`]: relaxed reachability as a Datalog fixpoint, evaluated semi-naively
//!    atom at a time with argument indexes, never over the cross product of the objects.
//! 3. [`instantiate`]: every reached schema binding becomes a ground operator; static atoms
//!    (of predicates no action changes) are checked and folded away, fluent atoms become facts.
//!
//! [`symbols`] holds the name tables all three share, [`formula`] the normalised conditions and
//! [`binding`] the variable bindings that reachability and instantiation join.

mod binding;
mod formula;
mod instantiate;
mod normalise;
mod reachability;
mod symbols;

use std::time::{Duration, Instant};

use crate::ast::{Domain, InitFact, Problem};
use crate::error::Error;
use crate::task::{GroundAtom, Task};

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
pub fn ground(domain: &Domain, problem: &Problem) -> Result<(Task, GroundStats), Error> {
    let init: Vec<GroundAtom> = problem
        .init
        .iter()
        .filter_map(|f| match f {
            InitFact::Atom(a) => Some(GroundAtom {
                predicate: a.predicate.clone(),
                args: a.terms.iter().map(|t| t.name().to_owned()).collect(),
            }),
            InitFact::Value { .. } => None,
        })
        .collect();
    ground_with_init(domain, problem, &init)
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
    let mut symbols = Symbols::new(domain, problem)?;
    let normalised = normalise::normalise(&mut symbols, domain, problem)?;
    let mut reach = Reachability::new(&mut symbols, &normalised, init)?;
    reach.fixpoint(&symbols, &normalised);
    let (task, reachable) = instantiate::build_task(&symbols, &normalised, &reach, problem)?;
    let stats = GroundStats {
        facts: task.num_facts(),
        operators: task.operators().len(),
        reachable_atoms: reachable,
        time: start.elapsed(),
    };
    Ok((task, stats))
}

fn unsupported(what: impl Into<String>) -> Error {
    Error::UnsupportedGrounding { what: what.into() }
}
