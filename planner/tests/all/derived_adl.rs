//! Derived predicates (axioms) and ADL conditions too large for disjunctive normal form: parsed,
//! checked with located errors, grounded (split into auxiliary derived predicates where the DNF
//! would blow up), searched, and every plan checked by the validator, which evaluates derived
//! predicates on its own (lifted) from the domain's rules.

use planner::{
    error::Source,
    ground::ground,
    limits::Limits,
    parse::parse_pddl,
    search::{SearchConfig, search},
    validate,
    validate::parse_plan,
};

use crate::common::{check, located};

fn parse(domain: &str, problem: &str) -> (planner::Domain, planner::Problem) {
    let d = parse_pddl(&Source::new("d.pddl", domain)).expect("parses").domain.expect("domain");
    let p = parse_pddl(&Source::new("p.pddl", problem)).expect("parses").problem.expect("problem");
    (d, p)
}

/// Plans with `config` and returns the plan's cost after the validator accepted it.
fn plan_and_validate(domain: &str, problem: &str, config: &SearchConfig) -> u64 {
    let (d, p) = parse(domain, problem);
    check(domain, problem).expect("checks");
    let (task, _) = ground(&d, &p).expect("grounds");
    let result = search(&task, config, &Limits::default());
    let plan = result.outcome.plan().expect("solved");
    let lines = parse_plan(&Source::new("plan", plan.to_ipc())).expect("plan parses");
    let verdict = validate(&d, &p, &lines).expect("validates");
    assert!(verdict.is_valid(), "{:?}\n{}", verdict.failure, plan.to_ipc());
    verdict.cost
}

/// The default (satisficing) and the optimal search both find validated plans; the optimal
/// one is no dearer.
fn both_searches(domain: &str, problem: &str) -> (u64, u64) {
    let satisficing = plan_and_validate(domain, problem, &SearchConfig::default());
    let optimal = plan_and_validate(domain, problem, &SearchConfig::optimal());
    assert!(optimal <= satisficing);
    (satisficing, optimal)
}

/// Blocks world with `clear` and `holding-nothing` derived, and a recursive `above`.
const BLOCKS: &str = "
(define (domain derived-blocks)
  (:requirements :strips :derived-predicates :negative-preconditions)
  (:predicates (on ?x ?y) (ontable ?x) (holding ?x) (clear ?x) (handempty) (above ?x ?y))
  (:derived (clear ?x) (and (not (holding ?x)) (not (exists (?y) (on ?y ?x)))))
  (:derived (handempty) (forall (?x) (not (holding ?x))))
  (:derived (above ?x ?y) (on ?x ?y))
  (:derived (above ?x ?z) (exists (?y) (and (on ?x ?y) (above ?y ?z))))
  (:action pick-up :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (holding ?x)))
  (:action put-down :parameters (?x)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (ontable ?x)))
  (:action stack :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y) (not (= ?x ?y)))
    :effect (and (not (holding ?x)) (on ?x ?y)))
  (:action unstack :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (not (on ?x ?y)))))";

const BLOCKS_PROBLEM: &str = "
(define (problem tower) (:domain derived-blocks)
  (:objects a b c d)
  (:init (on a b) (on b c) (ontable c) (ontable d))
  (:goal (and (above d a) (above a c) (not (above b d)))))";

#[test]
fn derived_predicates_are_evaluated_in_every_state_and_plans_validate() {
    let (d, p) = parse(BLOCKS, BLOCKS_PROBLEM);
    let (task, _) = ground(&d, &p).expect("grounds");
    assert!(!task.axioms().is_empty());
    // Initially: a and d are clear, the hand is empty, a is above b and c (the recursive rule).
    let init = task.initial_state();
    let holds = |pred: &str, args: &[&str]| {
        task.fact_id(pred, args).is_some_and(|f| init.contains(f) && task.is_derived(f))
    };
    assert!(holds("clear", &["a"]) && holds("clear", &["d"]) && !holds("clear", &["b"]));
    assert!(holds("handempty", &[]));
    assert!(holds("above", &["a", "c"]) && !holds("above", &["c", "a"]));
    // After picking up d the hand is no longer empty and d no longer clear.
    let pick = task.find_operator("pick-up", &["d"]).expect("pick-up d");
    assert!(task.applicable(init, pick));
    let next = task.apply(init, pick);
    let f = |pred: &str, args: &[&str]| task.fact_id(pred, args).expect("a fact");
    assert!(!next.contains(f("handempty", &[])) && !next.contains(f("clear", &["d"])));
    assert!(next.contains(f("clear", &["a"])));
    // a is above c already (through b, the recursive rule): pick-up d, stack d a.
    assert_eq!(both_searches(BLOCKS, BLOCKS_PROBLEM).1, 2);
}

#[test]
fn the_validator_rejects_a_plan_that_ignores_derived_predicates() {
    let (d, p) = parse(BLOCKS, BLOCKS_PROBLEM);
    // b is not clear (a is on it): unstacking b from c fails at step 1.
    let lines = parse_plan(&Source::new("plan", "(unstack b c)\n")).expect("parses");
    let verdict = validate(&d, &p, &lines).expect("validates");
    let failure = format!("{:?}", verdict.failure.expect("a failure"));
    assert!(failure.contains("clear b"), "{failure}");
}

#[test]
fn derived_predicates_round_trip_through_yaml_and_pddl() {
    let (d, _) = parse(BLOCKS, BLOCKS_PROBLEM);
    let yaml =
        planner::yaml::to_yaml(&planner::Document { domain: Some(d.clone()), problem: None })
            .expect("writes YAML");
    assert!(yaml.contains("derived:"), "{yaml}");
    let back =
        planner::yaml::parse_yaml(&Source::new("d.yaml", yaml.as_str())).expect("reads YAML");
    assert_eq!(back.domain.as_ref(), Some(&d));
    let pddl = planner::write::write_domain(&d);
    let again = parse_pddl(&Source::new("d.pddl", pddl.as_str())).expect("reads PDDL").domain;
    assert_eq!(again.as_ref(), Some(&d), "{pddl}");
}

#[test]
fn a_derived_predicate_in_an_effect_is_refused_at_its_location() {
    let domain = "(define (domain d) (:predicates (p) (q))
  (:derived (q) (p))
  (:action a :effect (and (p) (q))))";
    let error = check(domain, "(define (problem p) (:domain d) (:goal (q)))").expect_err("refused");
    let (message, line, column) = located(&error);
    assert_eq!((line, column), (3, 31), "{message}");
    assert!(message.contains("`q` is a derived predicate"), "{message}");
}

#[test]
fn a_derived_predicate_in_the_initial_state_is_refused_at_its_location() {
    let domain =
        "(define (domain d) (:predicates (p) (q)) (:derived (q) (p)) (:action a :effect (p)))";
    let problem = "(define (problem p) (:domain d)\n  (:init (q)) (:goal (q)))";
    let error = check(domain, problem).expect_err("refused");
    let (message, line, column) = located(&error);
    assert_eq!((line, column), (2, 10), "{message}");
}

#[test]
fn unstratifiable_rules_are_refused_at_the_rule() {
    let domain = "(define (domain d) (:predicates (p) (q) (r))
  (:derived (q) (not (r)))
  (:derived (r) (imply (q) (p)))
  (:action a :effect (p)))";
    let error = check(domain, "(define (problem p) (:domain d) (:goal (q)))").expect_err("refused");
    let (message, line, _) = located(&error);
    assert!(message.contains("depends on its own negation"), "{message}");
    assert!(line == 2 || line == 3, "{message}");
}

/// Lamps in rooms: switching needs every lamp of the building either off or in a room that is
/// lit, with a lamp that is on (nested `forall`/`imply`/`or`/`exists`): the DNF of the
/// precondition has 3^n disjuncts for n lamps; the goal and a conditional effect are as nested.
fn lamps(n: usize) -> (String, String) {
    let domain = "
(define (domain lamps)
  (:requirements :adl)
  (:types lamp room)
  (:predicates (in ?l - lamp ?r - room) (on ?l - lamp) (lit ?r - room) (broken ?l - lamp)
               (checked ?r - room) (done))
  (:action switch :parameters (?l - lamp ?r - room)
    :precondition (and (in ?l ?r) (not (on ?l))
      (forall (?m - lamp) (imply (on ?m)
        (or (broken ?m) (exists (?s - room) (and (in ?m ?s) (lit ?s))) (in ?m ?r)))))
    :effect (and (on ?l) (lit ?r)
      (when (forall (?m - lamp) (or (on ?m) (broken ?m) (exists (?s - room) (and (in ?m ?s) (checked ?s)))))
            (done))))
  (:action check :parameters (?r - room)
    :precondition (or (lit ?r) (exists (?l - lamp) (and (in ?l ?r) (broken ?l))))
    :effect (checked ?r)))";
    let mut objects = String::new();
    let mut init = String::new();
    for i in 0..n {
        objects.push_str(&format!(" l{i} - lamp r{i} - room"));
        init.push_str(&format!(" (in l{i} r{i})"));
        if i % 3 == 1 {
            init.push_str(&format!(" (broken l{i})"));
        }
    }
    let problem = format!(
        "(define (problem lamps{n}) (:domain lamps) (:objects{objects}) (:init{init})
  (:goal (and (done) (forall (?r - room) (imply (not (checked ?r)) (exists (?l - lamp) (and (in ?l ?r) (on ?l))))))))"
    );
    (domain.to_owned(), problem)
}

#[test]
fn nested_quantifiers_that_would_blow_up_dnf_are_split_into_axioms() {
    let (domain, problem) = lamps(12);
    let (d, p) = parse(&domain, &problem);
    let (task, _) = ground(&d, &p).expect("grounds without the DNF refusal");
    assert!(task.axioms().iter().any(|a| task.atom(a.head).predicate.starts_with("=aux")));
    // Operators stay small: a few `switch` operators per lamp (each in one room), not one per
    // disjunct of the 4^12-disjunct DNF.
    let switches = task.operators().iter().filter(|o| o.name == "switch").count();
    assert!(switches <= 12 * 16, "{switches} switch operators");
    plan_and_validate(&domain, &problem, &SearchConfig::default());
}

#[test]
fn small_adl_conditions_keep_their_dnf_and_plan_the_same() {
    // Two lamps: the DNF is small, so no auxiliary predicate is made.
    let (domain, problem) = lamps(2);
    let (d, p) = parse(&domain, &problem);
    let (task, _) = ground(&d, &p).expect("grounds");
    assert!(task.axioms().is_empty());
    both_searches(&domain, &problem);
}
