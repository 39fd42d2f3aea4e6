//! A goal that grounding proves unreachable holds in no state (a run that ended on such a
//! replan once reported its goal reached).

use planner::{error::Source, ground::ground, parse::parse_pddl};

#[test]
fn an_unreachable_goal_holds_in_no_state() {
    let text = "(define (domain d) (:predicates (p) (q)) (:action a :parameters () :precondition (p) :effect (q)))
                (define (problem x) (:domain d) (:init) (:goal (q)))";
    let document = parse_pddl(&Source::new("unreachable.pddl", text)).expect("valid PDDL");
    let (domain, problem) =
        (document.domain.expect("a domain"), document.problem.expect("a problem"));
    let (task, _) = ground(&domain, &problem).expect("grounds");
    assert!(task.goal_unreachable());
    assert!(!task.is_goal(task.initial_state()));
}
