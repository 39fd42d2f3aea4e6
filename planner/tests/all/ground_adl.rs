//! Grounding of the ADL fragment: existential and universal preconditions, disjunctions and
//! implications split into operators, conditional and universal effects, equality, constants,
//! static facts folded away, and replanning from observed atoms.

use planner::{
    error::Source,
    ground::{ground, ground_with_init},
    limits::Limits,
    parse::parse_pddl,
    search::{SearchConfig, search},
    task::{GroundAtom, StateMismatch},
    validate,
    validate::parse_plan,
};

fn parse(domain: &str, problem: &str) -> (planner::Domain, planner::Problem) {
    let d = parse_pddl(&Source::new("d.pddl", domain)).expect("parses").domain.expect("domain");
    let p = parse_pddl(&Source::new("p.pddl", problem)).expect("parses").problem.expect("problem");
    (d, p)
}

const DOMAIN: &str = "
(define (domain lights)
  (:requirements :adl)
  (:types room lamp)
  (:constants hall - room)
  (:predicates (connected ?a ?b - room) (at ?r - room) (in ?l - lamp ?r - room) (on ?l - lamp)
               (bright ?r - room) (visited ?r - room))
  ; Walk to a connected room, or anywhere from the hall.
  (:action walk
    :parameters (?from ?to - room)
    :precondition (and (at ?from) (not (= ?from ?to))
                       (or (connected ?from ?to) (= ?from hall)))
    :effect (and (not (at ?from)) (at ?to) (visited ?to)))
  ; Switch on every lamp of the room you are in.
  (:action switch-all
    :parameters (?r - room)
    :precondition (and (at ?r) (exists (?l - lamp) (in ?l ?r)))
    :effect (forall (?l - lamp) (when (in ?l ?r) (on ?l))))
  ; A room is bright when all its lamps are on.
  (:action declare-bright
    :parameters (?r - room)
    :precondition (forall (?l - lamp) (imply (in ?l ?r) (on ?l)))
    :effect (bright ?r)))";

const PROBLEM: &str = "
(define (problem p) (:domain lights)
  (:objects a b c - room l1 l2 l3 - lamp)
  (:init (at hall) (connected a b) (connected b a) (connected b c) (connected c b) (in l1 b) (in l2 b) (in l3 c))
  (:goal (and (bright b) (bright c) (at a))))";

#[test]
fn adl_constructs_ground_and_plan_validates() {
    let (d, p) = parse(DOMAIN, PROBLEM);
    let (task, stats) = ground(&d, &p).expect("grounds");
    // Static `connected` and `in` are folded away: no fact of theirs.
    assert!(task.atoms().iter().all(|a| a.predicate != "connected" && a.predicate != "in"));
    assert!(task.fact_id("at", &["hall"]).is_some());
    assert_eq!(stats.facts, task.num_facts());
    // `walk` is split: from the hall to anywhere (3 rooms), and along the four connections.
    let walks: Vec<_> = task.operators().iter().filter(|o| o.name == "walk").collect();
    assert_eq!(walks.len(), 7, "{:?}", walks.iter().map(|o| o.label()).collect::<Vec<_>>());
    // `switch-all` exists only for rooms with a lamp (the existential), with conditional
    // effects compiled to plain adds because `in` is static.
    let switches: Vec<_> = task.operators().iter().filter(|o| o.name == "switch-all").collect();
    assert_eq!(switches.len(), 2);
    assert!(switches.iter().all(|o| o.conditional.is_empty() && !o.add.is_empty()));
    let result = search(&task, &SearchConfig::optimal(), &Limits::default());
    let plan = result.outcome.plan().expect("solved");
    let lines = parse_plan(&Source::new("plan", plan.to_ipc())).expect("parses");
    assert!(validate(&d, &p, &lines).expect("validates").is_valid());
    // hall -> c, switch, declare c, c -> b, switch, declare b, b -> a: 7 steps.
    assert_eq!(plan.len(), 7, "{}", plan.to_ipc());
}

#[test]
fn replanning_from_observed_atoms() {
    let (d, p) = parse(DOMAIN, PROBLEM);
    let (task, _) = ground(&d, &p).expect("grounds");
    let mut observed: Vec<GroundAtom> = task.static_atoms().iter().cloned().collect();
    observed.push(GroundAtom::new("at", &["b"]));
    observed.push(GroundAtom::new("on", &["l1"]));
    observed.push(GroundAtom::new("on", &["l2"]));
    let replanned = task.with_initial_atoms(&observed).expect("all atoms are facts of the task");
    let plan = search(&replanned, &SearchConfig::optimal(), &Limits::default());
    let plan = plan.outcome.plan().expect("solved");
    // bright b, walk c, switch c, bright c, walk b, walk a.
    assert_eq!(plan.len(), 6, "{}", plan.to_ipc());
    let first = plan.steps[0].op;
    let atoms = replanned.step_atoms(replanned.initial_state(), first);
    assert!(!atoms.add.is_empty());

    // A static atom that changed needs a new grounding, which works from the observed atoms.
    let mut moved = observed.clone();
    moved.retain(|a| a.predicate != "connected" || a.args != ["b", "c"]);
    assert!(matches!(task.with_initial_atoms(&moved), Err(StateMismatch::StaticChanged(_))));
    let (reground, _) = ground_with_init(&d, &p, &moved).expect("grounds");
    let r = search(&reground, &SearchConfig::optimal(), &Limits::default());
    // Without the b-c connection, c can only be reached from the hall, which nothing leads to.
    assert!(r.outcome.plan().is_none());
    assert_eq!(r.outcome.name(), "unsolvable");
    // An atom the grounding never reached.
    let mut odd = observed.clone();
    odd.push(GroundAtom::new("visited", &["nowhere"]));
    assert!(matches!(task.with_initial_atoms(&odd), Err(StateMismatch::UnknownAtom(_))));
}

/// The lights problem with another goal.
fn with_goal(goal: &str) -> (planner::Domain, planner::Problem) {
    let problem = format!(
        "(define (problem p) (:domain lights)
           (:objects a b c - room l1 l2 l3 - lamp)
           (:init (at hall) (connected a b) (connected b a) (connected b c) (connected c b)
                  (in l1 b) (in l2 b) (in l3 c))
           (:goal {goal}))"
    );
    parse(DOMAIN, &problem)
}

fn optimal_plan(d: &planner::Domain, p: &planner::Problem) -> planner::Plan {
    let (task, _) = ground(d, p).expect("grounds");
    let result = search(&task, &SearchConfig::optimal(), &Limits::default());
    let plan = result.outcome.plan().expect("solved").clone();
    let lines = parse_plan(&Source::new("plan", plan.to_ipc())).expect("parses");
    assert!(validate(d, p, &lines).expect("validates").is_valid(), "{}", plan.to_ipc());
    plan
}

#[test]
fn a_disjunctive_goal_becomes_goal_operators_left_out_of_plans() {
    let (d, p) = with_goal("(or (bright c) (and (at a) (visited b)))");
    let (task, _) = ground(&d, &p).expect("grounds");
    // One free goal operator per disjunct; the goal is the fact they add.
    assert_eq!(task.goal_operators().len(), 2);
    for &op in task.goal_operators() {
        assert_eq!(task.operator(op).cost, 0);
        assert!(task.operator(op).args.is_empty());
    }
    assert_eq!(task.goal().pos.len(), 1);
    assert!(!task.is_goal(task.initial_state()));
    // `is_goal` tests the goal itself, not the artificial fact.
    let mut state = task.initial_state().clone();
    state.set(task.fact_id("at", &["a"]).expect("a fact"), true);
    assert!(!task.is_goal(&state));
    state.set(task.fact_id("visited", &["b"]).expect("a fact"), true);
    assert!(task.is_goal(&state));
    // walk a (from the hall), walk b: 2 steps; bright c needs 4. No goal step in the plan.
    let plan = optimal_plan(&d, &p);
    assert_eq!(plan.len(), 2, "{}", plan.to_ipc());
    assert_eq!(plan.cost, 2);
    assert!(plan.unit_cost);
    assert!(plan.steps.iter().all(|s| !task.is_goal_operator(s.op)));
    // The satisficing and breadth-first searches agree that the plan is valid and stripped.
    for config in [SearchConfig::satisficing(), SearchConfig::breadth_first()] {
        let result = search(&task, &config, &Limits::default());
        let plan = result.outcome.plan().expect("solved");
        let lines = parse_plan(&Source::new("plan", plan.to_ipc())).expect("parses");
        assert!(validate(&d, &p, &lines).expect("validates").is_valid(), "{}", plan.to_ipc());
        assert!(!plan.to_ipc().contains("goal"));
    }
}

#[test]
fn an_existential_goal_binds_its_variables_by_reachability() {
    // Some lamp other than l1 on: l2 (in b, with l1) or l3 (in c).
    let (d, p) = with_goal("(exists (?l - lamp) (and (on ?l) (not (= ?l l1))))");
    let (task, _) = ground(&d, &p).expect("grounds");
    assert_eq!(task.goal_operators().len(), 2, "one per lamp other than l1");
    // walk b, switch-all b.
    let plan = optimal_plan(&d, &p);
    assert_eq!(plan.len(), 2, "{}", plan.to_ipc());
    // Nested: a room that is bright and visited, or the hall left behind.
    let (d, p) =
        with_goal("(or (exists (?r - room) (and (bright ?r) (visited ?r))) (not (at hall)))");
    assert_eq!(optimal_plan(&d, &p).len(), 1);
}

#[test]
fn compiled_goals_that_hold_initially_or_never_are_decided() {
    let (d, p) = with_goal("(or (at hall) (bright a))");
    assert!(optimal_plan(&d, &p).is_empty());
    // No lamp is in a; nothing ever lights it, and the hall has no lamp either.
    let (d, p) = with_goal("(exists (?l - lamp) (or (in ?l a) (in ?l hall)))");
    let (task, _) = ground(&d, &p).expect("grounds");
    assert!(task.goal_unreachable());
    let r = search(&task, &SearchConfig::satisficing(), &Limits::default());
    assert_eq!(r.outcome.name(), "unsolvable");
}
