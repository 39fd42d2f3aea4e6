//! Landmarks: facts (or disjunctions of facts) that every plan makes true at some point, found
//! from the delete relaxation by back-chaining from the goals (`extraction`), and the graph of
//! their greedy-necessary orderings (`graph`). The landmark-count heuristic
//! (`crate::heuristic::landmark_count`) counts the ones a search path has not reached yet.

mod extraction;
mod graph;

pub(crate) use extraction::extract;
pub(crate) use graph::LandmarkGraph;
pub use graph::{Landmark, LandmarkFact, Landmarks};

use crate::heuristic::relaxed::RelaxedTask;
use crate::task::Task;

/// The landmarks of `task` from its initial state, with their greedy-necessary orderings: what
/// the default search's landmark heuristic counts.
///
/// ```
/// use planner::{error::Source, parse::parse_pddl};
///
/// let domain = parse_pddl(&Source::new("d.pddl", "(define (domain d) (:predicates (a) (b))
///     (:action first :parameters () :precondition (and) :effect (a))
///     (:action second :parameters () :precondition (a) :effect (b)))"))?.domain.unwrap();
/// let problem = parse_pddl(&Source::new("p.pddl",
///     "(define (problem p) (:domain d) (:init) (:goal (b)))"))?.problem.unwrap();
/// let (task, _) = planner::ground::ground(&domain, &problem)?;
/// let found = planner::landmarks::landmarks(&task);
/// let names: Vec<String> = found.landmarks.iter().map(|l| l.to_string()).collect();
/// assert_eq!(names, ["(b)", "(a)"]);
/// assert_eq!(found.orderings, [(1, 0)]); // (a) before (b)
/// # Ok::<(), planner::Error>(())
/// ```
pub fn landmarks(task: &Task) -> Landmarks {
    let rt = RelaxedTask::new(task);
    let graph = extract(task, &rt, task.initial_state().words(), &mut || false);
    graph.to_public(&rt, task)
}
