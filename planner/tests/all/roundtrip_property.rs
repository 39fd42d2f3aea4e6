//! Property: for random ASTs, PDDL -> AST and YAML -> AST invert the writers, so that
//! PDDL -> YAML -> PDDL gives back the same AST.

use planner::{
    Document, Domain, Problem,
    ast::{
        Action, Atom, Condition, CostExpr, DerivedRule, Effect, FunctionDecl, FunctionTerm,
        InitFact, Metric, PredicateDecl, Requirement, Span, Term, TypeDecl, TypeRef, TypedName,
    },
    error::Source,
};
use proptest::prelude::*;
use proptest::sample::subsequence;
use proptest::test_runner::FileFailurePersistence;

/// Names that are connectives or keywords somewhere in PDDL; never valid as generated names.
const RESERVED: &[&str] = &[
    "and",
    "or",
    "not",
    "imply",
    "exists",
    "forall",
    "when",
    "either",
    "increase",
    "assign",
    "decrease",
    "scale-up",
    "scale-down",
    "object",
    "at",
    "minimize",
    "maximize",
    "number",
];

fn name() -> impl Strategy<Value = String> {
    "[a-z][a-z0-9_-]{0,5}".prop_filter("not reserved", |n| !RESERVED.contains(&n.as_str()))
}

fn variable() -> impl Strategy<Value = String> {
    name().prop_map(|n| format!("?{n}"))
}

fn type_ref() -> impl Strategy<Value = TypeRef> {
    prop::collection::vec(prop_oneof![Just("object".to_owned()), name()], 1..=3)
        .prop_map(|names| TypeRef::either(names).expect("non-empty"))
}

fn typed(
    names: impl Strategy<Value = String>,
    max: usize,
) -> impl Strategy<Value = Vec<TypedName>> {
    prop::collection::vec((names, type_ref()), 0..=max)
        .prop_map(|list| list.into_iter().map(|(n, t)| TypedName::new(n, t)).collect())
}

fn term() -> impl Strategy<Value = Term> {
    prop_oneof![variable().prop_map(Term::Variable), name().prop_map(Term::Constant)]
}

fn atom() -> impl Strategy<Value = Atom> {
    (name(), prop::collection::vec(term(), 0..=3)).prop_map(|(p, t)| Atom::new(p, t))
}

fn function_term() -> impl Strategy<Value = FunctionTerm> {
    (name(), prop::collection::vec(term(), 0..=2)).prop_map(|(f, t)| FunctionTerm::new(f, t))
}

fn condition() -> impl Strategy<Value = Condition> {
    let leaf = prop_oneof![
        Just(Condition::True),
        atom().prop_map(Condition::Atom),
        (term(), term()).prop_map(|(left, right)| Condition::Equals {
            left,
            right,
            span: Span::UNKNOWN
        }),
    ];
    leaf.prop_recursive(3, 24, 3, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 1..=3).prop_map(Condition::And),
            prop::collection::vec(inner.clone(), 0..=3).prop_map(Condition::Or),
            inner.clone().prop_map(|c| Condition::Not(Box::new(c))),
            (inner.clone(), inner.clone())
                .prop_map(|(a, b)| Condition::Imply(Box::new(a), Box::new(b))),
            (typed(variable(), 2), inner.clone())
                .prop_map(|(variables, c)| Condition::Exists { variables, condition: Box::new(c) }),
            (typed(variable(), 2), inner)
                .prop_map(|(variables, c)| Condition::Forall { variables, condition: Box::new(c) }),
        ]
    })
}

fn effect() -> impl Strategy<Value = Effect> {
    let leaf = prop_oneof![
        atom().prop_map(Effect::Add),
        atom().prop_map(Effect::Delete),
        any::<u32>().prop_map(|n| Effect::IncreaseTotalCost(CostExpr::Number(u64::from(n)))),
        function_term().prop_map(|f| Effect::IncreaseTotalCost(CostExpr::Function(f))),
    ];
    leaf.prop_recursive(2, 12, 3, |inner| {
        prop_oneof![
            (typed(variable(), 2), prop::collection::vec(inner.clone(), 0..=3))
                .prop_map(|(variables, effects)| Effect::Forall { variables, effects }),
            (condition(), prop::collection::vec(inner, 0..=3))
                .prop_map(|(condition, effects)| Effect::When { condition, effects }),
        ]
    })
}

/// Types with unique names whose parents are declared before them (the parser declares an
/// undeclared parent itself, which a random AST would not have).
fn types() -> impl Strategy<Value = Vec<TypeDecl>> {
    prop::collection::btree_set(name(), 0..=5).prop_flat_map(|names| {
        let names: Vec<String> = names.into_iter().collect();
        let n = names.len();
        prop::collection::vec(prop::collection::btree_set(0..n.max(1), 0..=2), n).prop_map(
            move |parent_sets| {
                names
                    .iter()
                    .enumerate()
                    .map(|(i, name)| TypeDecl {
                        name: name.clone(),
                        parents: parent_sets[i]
                            .iter()
                            .filter(|&&p| p < i)
                            .map(|&p| names[p].clone())
                            .collect(),
                        span: Span::UNKNOWN,
                    })
                    .collect()
            },
        )
    })
}

fn domain() -> impl Strategy<Value = Domain> {
    let predicates =
        prop::collection::vec((name(), typed(variable(), 3)), 0..=4).prop_map(|list| {
            list.into_iter()
                .map(|(name, parameters)| PredicateDecl { name, parameters, span: Span::UNKNOWN })
                .collect::<Vec<_>>()
        });
    let functions = prop::collection::vec((name(), typed(variable(), 2)), 0..=2).prop_map(|list| {
        list.into_iter()
            .map(|(name, parameters)| FunctionDecl { name, parameters, span: Span::UNKNOWN })
            .collect::<Vec<_>>()
    });
    let actions = prop::collection::vec(
        (name(), typed(variable(), 3), condition(), prop::collection::vec(effect(), 0..=4)),
        0..=3,
    )
    .prop_map(|list| {
        list.into_iter()
            .map(|(name, parameters, precondition, effect)| Action {
                name,
                parameters,
                precondition,
                effect,
                span: Span::UNKNOWN,
            })
            .collect::<Vec<_>>()
    });
    let derived = prop::collection::vec((name(), typed(variable(), 3), condition()), 0..=2)
        .prop_map(|list| {
            list.into_iter()
                .map(|(predicate, parameters, condition)| DerivedRule {
                    predicate,
                    parameters,
                    condition,
                    span: Span::UNKNOWN,
                })
                .collect::<Vec<_>>()
        });
    (
        name(),
        subsequence(Requirement::ALL.to_vec(), 0..=5),
        types(),
        typed(name(), 3),
        predicates,
        functions,
        (actions, derived),
    )
        .prop_map(
            |(name, requirements, types, constants, predicates, functions, (actions, derived))| {
                Domain {
                    name,
                    requirements,
                    types,
                    constants,
                    predicates,
                    functions,
                    actions,
                    derived,
                    span: Span::UNKNOWN,
                }
            },
        )
}

fn init_fact() -> impl Strategy<Value = InitFact> {
    let ground = |n: usize| prop::collection::vec(name().prop_map(Term::Constant), 0..=n);
    prop_oneof![
        (name(), ground(3)).prop_map(|(p, t)| InitFact::Atom(Atom::new(p, t))),
        (name(), ground(2), any::<u32>()).prop_map(|(f, t, v)| InitFact::Value {
            function: FunctionTerm::new(f, t),
            value: u64::from(v)
        }),
    ]
}

fn problem() -> impl Strategy<Value = Problem> {
    (
        name(),
        name(),
        subsequence(Requirement::ALL.to_vec(), 0..=2),
        typed(name(), 4),
        prop::collection::vec(init_fact(), 0..=5),
        condition(),
        prop::option::of(Just(Metric::MinimizeTotalCost)),
    )
        .prop_map(|(name, domain, requirements, objects, init, goal, metric)| Problem {
            name,
            domain,
            requirements,
            objects,
            init,
            goal,
            metric,
            domain_span: Span::UNKNOWN,
            span: Span::UNKNOWN,
        })
}

fn document() -> impl Strategy<Value = Document> {
    prop_oneof![
        domain().prop_map(|d| Document { domain: Some(d), problem: None }),
        problem().prop_map(|p| Document { domain: None, problem: Some(p) }),
        (domain(), problem()).prop_map(|(d, p)| Document { domain: Some(d), problem: Some(p) }),
    ]
}

fn reparse_pddl(document: &Document) -> Document {
    let text = planner::write::write_document(document);
    planner::parse::parse_pddl(&Source::new("written.pddl", text.clone()))
        .unwrap_or_else(|error| panic!("{error}\n{text}"))
}

fn reparse_yaml(document: &Document) -> Document {
    let text = planner::yaml::to_yaml(document).expect("YAML serializes");
    planner::yaml::parse_yaml(&Source::new("written.yaml", text.clone()))
        .unwrap_or_else(|error| panic!("{error}\n{text}"))
}

proptest! {
    // Failures are kept beside this file and replayed first.
    #![proptest_config(ProptestConfig {
        cases: 256,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn pddl_writer_and_parser_invert(document in document()) {
        prop_assert_eq!(reparse_pddl(&document), document);
    }

    #[test]
    fn yaml_writer_and_reader_invert(document in document()) {
        prop_assert_eq!(reparse_yaml(&document), document);
    }

    #[test]
    fn pddl_to_yaml_to_pddl_is_the_identity(document in document()) {
        let from_pddl = reparse_pddl(&document);
        let through_yaml = reparse_yaml(&from_pddl);
        prop_assert_eq!(&reparse_pddl(&through_yaml), &document);
        prop_assert_eq!(through_yaml, from_pddl);
    }
}
