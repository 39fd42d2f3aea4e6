//! The ADL fragment: disjunction, implication, quantifiers, equality, conditional effects.

use crate::common;

use common::{check, domain, located};
use planner::{
    Error,
    ast::{Atom, Condition, Effect, Term, TypeRef, TypedName},
    error::NameKind,
};

fn var(name: &str) -> Term {
    Term::Variable(name.to_owned())
}

#[test]
fn connectives_and_quantifiers_in_preconditions() {
    let d = domain(
        "(define (domain d) (:requirements :adl) (:types t)
           (:predicates (p ?x - t) (q ?x ?y - t))
           (:action a :parameters (?x - t)
             :precondition (and (or (p ?x) (not (p ?x)))
                                (imply (p ?x) (exists (?y - t) (q ?x ?y)))
                                (forall (?y - t) (not (= ?x ?y))))
             :effect (p ?x)))",
    );
    let Condition::And(parts) = &d.actions[0].precondition else { panic!("and") };
    assert!(matches!(&parts[0], Condition::Or(options) if options.len() == 2));
    let Condition::Imply(_, then) = &parts[1] else { panic!("imply") };
    let Condition::Exists { variables, condition } = then.as_ref() else { panic!("exists") };
    assert_eq!(variables, &[TypedName::new("?y", TypeRef::single("t"))]);
    assert_eq!(**condition, Condition::Atom(Atom::new("q", vec![var("?x"), var("?y")])));
    let Condition::Forall { condition, .. } = &parts[2] else { panic!("forall") };
    let Condition::Not(inner) = condition.as_ref() else { panic!("not") };
    assert!(
        matches!(inner.as_ref(), Condition::Equals { left, right, .. } if *left == var("?x") && *right == var("?y"))
    );
}

#[test]
fn empty_conditions_are_true() {
    let d = domain(
        "(define (domain d) (:predicates (p))
           (:action a :parameters () :precondition () :effect (p))
           (:action b :parameters () :precondition (and) :effect (p))
           (:action c :parameters () :effect (p)))",
    );
    for action in &d.actions {
        assert_eq!(action.precondition, Condition::True, "{}", action.name);
    }
}

#[test]
fn conditional_and_universal_effects_nest_and_flatten() {
    let d = domain(
        "(define (domain d) (:types t) (:predicates (p ?x - t) (q ?x - t) (r))
           (:action a :parameters ()
             :effect (and (r) (and (not (r)))
                          (forall (?x - t) (when (p ?x) (and (q ?x) (not (p ?x))))))))",
    );
    let effects = &d.actions[0].effect;
    assert_eq!(effects.len(), 3, "nested ands flatten: {effects:?}");
    assert_eq!(effects[0], Effect::Add(Atom::new("r", vec![])));
    assert_eq!(effects[1], Effect::Delete(Atom::new("r", vec![])));
    let Effect::Forall { variables, effects } = &effects[2] else { panic!("forall") };
    assert_eq!(variables.len(), 1);
    let Effect::When { condition, effects } = &effects[0] else { panic!("when") };
    assert_eq!(*condition, Condition::Atom(Atom::new("p", vec![var("?x")])));
    assert_eq!(effects.len(), 2);
}

#[test]
fn quantified_variables_are_scoped() {
    let d = "(define (domain d) (:types t) (:predicates (p ?x - t))
               (:action a :parameters () :precondition (exists (?x - t) (p ?x))
                 :effect (forall (?y - t) (p ?y))))";
    check(d, "(define (problem p) (:domain d) (:goal (and)))").expect("bound variables");
    // ?x is bound in the precondition only, not in the effect.
    let error = check(
        "(define (domain d) (:types t) (:predicates (p ?x - t))
           (:action a :parameters () :precondition (exists (?x - t) (p ?x))
             :effect (p ?x)))",
        "(define (problem p) (:domain d) (:goal (and)))",
    )
    .expect_err("unbound");
    assert!(
        matches!(&error, Error::Undefined { kind: NameKind::Variable, name, .. } if name == "?x")
    );
    assert_eq!(located(&error).1, 3);
}

#[test]
fn goals_may_use_the_whole_fragment() {
    let p = common::problem(
        "(define (problem p) (:domain d) (:objects a b)
           (:goal (and (forall (?x) (imply (p ?x) (q ?x))) (or (p a) (not (= a b))))))",
    );
    assert!(matches!(p.goal, Condition::And(ref parts) if parts.len() == 2));
    let p = common::problem(
        "(define (problem p) (:domain d) (:objects a b)
           (:goal (or (exists (?x) (and (p ?x) (not (= ?x a)))) (q b))))",
    );
    let Condition::Or(options) = &p.goal else { panic!("or") };
    assert!(matches!(&options[0], Condition::Exists { variables, .. } if variables.len() == 1));
}

#[test]
fn a_when_with_a_missing_effect_is_a_syntax_error() {
    let error = common::parse(
        "(define (domain d) (:predicates (p))\n (:action a :parameters () :effect (when (p))))",
    )
    .expect_err("when without effect");
    assert!(matches!(error, Error::Syntax { .. }), "{error}");
    assert_eq!(located(&error).1, 2);
}
