//! Typing: the hierarchy, `object` as the root, `either`, untyped names, multiple inheritance.

use crate::common;

use common::{check, domain, located, problem};
use planner::{Error, ast::TypeRef, error::NameKind};

fn parents(d: &planner::Domain, name: &str) -> Vec<String> {
    d.types.iter().find(|t| t.name == name).map(|t| t.parents.clone()).expect(name)
}

#[test]
fn hierarchy_with_object_as_root() {
    let d = domain(
        "(define (domain d) (:types truck airplane - vehicle vehicle package - object place))",
    );
    let names: Vec<&str> = d.types.iter().map(|t| t.name.as_str()).collect();
    assert_eq!(names, ["truck", "airplane", "vehicle", "package", "place"]);
    assert_eq!(parents(&d, "truck"), ["vehicle"]);
    assert!(parents(&d, "vehicle").is_empty(), "`- object` is the implicit root");
    assert!(parents(&d, "place").is_empty());
    assert!(d.is_subtype("truck", "vehicle"));
    assert!(d.is_subtype("truck", "object"));
    assert!(!d.is_subtype("vehicle", "truck"));
    assert!(!d.is_subtype("package", "vehicle"));
}

#[test]
fn a_parent_never_declared_is_declared_under_object() {
    let d = domain("(define (domain d) (:types truck - vehicle))");
    assert_eq!(d.types.len(), 2);
    assert_eq!(d.types[1].name, "vehicle");
    assert!(d.types[1].parents.is_empty());
}

#[test]
fn multiple_inheritance_over_several_lines_and_either() {
    let d = domain(
        "(define (domain d) (:types
            amphibian - car
            amphibian - boat
            seaplane - (either boat plane)
            car boat plane))",
    );
    assert_eq!(parents(&d, "amphibian"), ["car", "boat"]);
    assert_eq!(parents(&d, "seaplane"), ["boat", "plane"]);
    assert!(d.is_subtype("amphibian", "boat"));
}

#[test]
fn the_same_declaration_twice_is_a_duplicate() {
    let error = common::parse("(define (domain d) (:types a b\n a))").expect_err("duplicate");
    assert!(matches!(&error, Error::Duplicate { kind: NameKind::Type, name, .. } if name == "a"));
    assert_eq!(located(&error).1, 2);
}

#[test]
fn either_in_parameters_and_predicate_declarations() {
    let d = domain(
        "(define (domain d) (:types a b c)
           (:predicates (p ?x - (either a b) ?y) (q ?z - (EITHER c)))
           (:action act :parameters (?x - (either a c) ?y - b) :precondition (p ?x ?y) :effect (q ?x)))",
    );
    let p = &d.predicates[0].parameters;
    assert_eq!(p[0].ty.names(), ["a", "b"]);
    assert!(p[0].ty.is_either());
    assert_eq!(p[1].ty, TypeRef::object(), "an untyped name is an object");
    assert_eq!(d.predicates[1].parameters[0].ty, TypeRef::single("c"), "(either c) is c");
    assert_eq!(d.actions[0].parameters[0].ty.to_string(), "(either a c)");
}

#[test]
fn untyped_names_before_and_after_typed_ones() {
    let p = problem("(define (problem p) (:domain d) (:objects a b - t c d) (:goal (and)))");
    let types: Vec<String> = p.objects.iter().map(|o| o.ty.to_string()).collect();
    assert_eq!(types, ["t", "t", "object", "object"]);
}

#[test]
fn constants_are_typed_and_type_checked() {
    let d = "(define (domain d) (:types food container) (:constants dish - container)
               (:predicates (in ?f - food ?c - container)))";
    check(d, "(define (problem p) (:domain d) (:objects bread - food) (:init (in bread dish)) (:goal (in bread dish)))")
        .expect("well typed");
    let error = check(
        d,
        "(define (problem p) (:domain d) (:objects bread - food)\n (:init (in dish bread)) (:goal (and)))",
    )
    .expect_err("ill typed");
    assert!(matches!(&error, Error::WrongType { name, .. } if name == "dish"), "{error}");
    assert_eq!(located(&error).1, 2);
}

#[test]
fn a_subtype_fits_a_supertype_parameter() {
    check(
        "(define (domain d) (:types truck - vehicle) (:predicates (parked ?v - vehicle)))",
        "(define (problem p) (:domain d) (:objects t1 - truck) (:init (parked t1)) (:goal (parked t1)))",
    )
    .expect("a truck is a vehicle");
}

#[test]
fn undefined_types_and_cycles_are_refused() {
    let error = check(
        "(define (domain d) (:types a) (:predicates (p ?x - b)))",
        "(define (problem p) (:domain d) (:goal (and)))",
    )
    .expect_err("undefined type");
    assert!(matches!(&error, Error::Undefined { kind: NameKind::Type, name, .. } if name == "b"));
    let error = check(
        "(define (domain d) (:types a - b b - c c - a))",
        "(define (problem p) (:domain d) (:goal (and)))",
    )
    .expect_err("cycle");
    assert!(
        matches!(&error, Error::TypeCycle { cycle, .. } if cycle == "a - b - c - a"),
        "{error}"
    );
}
