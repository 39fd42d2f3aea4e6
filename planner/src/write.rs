//! AST -> PDDL text, such that parsing the text gives back the same AST.
//!
//! The writer builds a small S-expression tree and prints it: on one line when it fits in
//! `WIDTH` columns, otherwise one child per line, indented. Every typed name is written with its
//! type, `- object` included, because a list of untyped names in PDDL would take the type of the
//! typed names after it.

use std::fmt::Write as _;

use crate::ast::{
    Action, Condition, CostExpr, DerivedRule, Document, Domain, Effect, InitFact, Metric, Problem,
    TOTAL_COST, TypeRef, TypedName,
};

/// The line width the writer aims for.
const WIDTH: usize = 100;

/// A domain, a problem, or both (domain first), as PDDL text.
pub fn write_document(document: &Document) -> String {
    let mut out = String::new();
    if let Some(domain) = &document.domain {
        out.push_str(&write_domain(domain));
    }
    if let Some(problem) = &document.problem {
        if !out.is_empty() {
            out.push('\n');
        }
        out.push_str(&write_problem(problem));
    }
    out
}

/// A domain as PDDL text.
pub fn write_domain(domain: &Domain) -> String {
    let mut sections = Vec::new();
    if !domain.requirements.is_empty() {
        sections.push(requirements(&domain.requirements));
    }
    if !domain.types.is_empty() {
        let mut list = vec![word(":types")];
        // Consecutive types under the same single parent share one `- parent`; a type under
        // several parents gets one `name - parent` per parent, which the parser merges.
        let mut group: Vec<String> = Vec::new();
        for (i, decl) in domain.types.iter().enumerate() {
            let parent = match decl.parents.as_slice() {
                [] => Some(TypeRef::OBJECT),
                [one] => Some(one.as_str()),
                _ => None,
            };
            let Some(parent) = parent else {
                for parent in &decl.parents {
                    list.push(Sx::Words(vec![decl.name.clone(), "-".into(), parent.clone()]));
                }
                continue;
            };
            group.push(decl.name.clone());
            let next_parent =
                domain.types.get(i + 1).and_then(|next| match next.parents.as_slice() {
                    [] => Some(TypeRef::OBJECT),
                    [one] => Some(one.as_str()),
                    _ => None,
                });
            if next_parent != Some(parent) {
                group.push("-".into());
                group.push(parent.to_owned());
                list.push(Sx::Words(std::mem::take(&mut group)));
            }
        }
        sections.push(Sx::List(list));
    }
    if !domain.constants.is_empty() {
        let mut list = vec![word(":constants")];
        list.extend(typed_groups(&domain.constants));
        sections.push(Sx::List(list));
    }
    if !domain.predicates.is_empty() {
        let mut list = vec![word(":predicates")];
        for predicate in &domain.predicates {
            let mut decl = vec![word(&predicate.name)];
            decl.extend(typed_groups(&predicate.parameters));
            list.push(Sx::List(decl));
        }
        sections.push(Sx::List(list));
    }
    if !domain.functions.is_empty() {
        let mut list = vec![word(":functions")];
        for function in &domain.functions {
            let mut decl = vec![word(&function.name)];
            decl.extend(typed_groups(&function.parameters));
            list.push(Sx::Words(vec![Sx::List(decl).flat(), "-".into(), "number".into()]));
        }
        sections.push(Sx::List(list));
    }
    for action in &domain.actions {
        sections.push(action_sx(action));
    }
    for rule in &domain.derived {
        sections.push(derived_sx(rule));
    }
    let mut out = format!("(define (domain {})\n", domain.name);
    write_sections(&mut out, &sections);
    out
}

/// A problem as PDDL text.
pub fn write_problem(problem: &Problem) -> String {
    let mut sections = vec![Sx::List(vec![word(":domain"), word(&problem.domain)])];
    if !problem.requirements.is_empty() {
        sections.push(requirements(&problem.requirements));
    }
    if !problem.objects.is_empty() {
        let mut list = vec![word(":objects")];
        list.extend(typed_groups(&problem.objects));
        sections.push(Sx::List(list));
    }
    let mut init = vec![word(":init")];
    for fact in &problem.init {
        init.push(match fact {
            InitFact::Atom(atom) => word(atom.to_string()),
            InitFact::Value { function, value } => {
                Sx::List(vec![word("="), word(function.to_string()), word(value.to_string())])
            }
        });
    }
    // The initial state goes one fact per line however short, as IPC files write it.
    sections.push(Sx::Block(init));
    sections.push(Sx::List(vec![word(":goal"), condition_sx(&problem.goal)]));
    if let Some(Metric::MinimizeTotalCost) = problem.metric {
        sections.push(Sx::List(vec![
            word(":metric"),
            word("minimize"),
            word(format!("({TOTAL_COST})")),
        ]));
    }
    let mut out = format!("(define (problem {})\n", problem.name);
    write_sections(&mut out, &sections);
    out
}

fn write_sections(out: &mut String, sections: &[Sx]) {
    for (i, section) in sections.iter().enumerate() {
        out.push_str("  ");
        section.print(out, 2);
        if i + 1 == sections.len() {
            out.push(')');
        }
        out.push('\n');
    }
    if sections.is_empty() {
        out.push_str(")\n");
    }
}

/// An S-expression to print: a word, words that stay on one line, or a list.
#[derive(Debug, Clone)]
enum Sx {
    /// One token.
    Word(String),
    /// Tokens kept on one line (`a - t`).
    Words(Vec<String>),
    /// `(a b c)`, broken over lines when too long.
    List(Vec<Sx>),
    /// `(a b c)`, always one child per line after the head.
    Block(Vec<Sx>),
    /// `:keyword value` on one line (the value may break after it).
    Keyed(String, Box<Sx>),
}

fn word(text: impl Into<String>) -> Sx {
    Sx::Word(text.into())
}

impl Sx {
    fn flat(&self) -> String {
        match self {
            Sx::Word(w) => w.clone(),
            Sx::Words(ws) => ws.join(" "),
            Sx::List(items) | Sx::Block(items) => {
                let inner: Vec<String> = items.iter().map(Sx::flat).collect();
                format!("({})", inner.join(" "))
            }
            Sx::Keyed(keyword, value) => format!("{keyword} {}", value.flat()),
        }
    }

    fn print(&self, out: &mut String, indent: usize) {
        if let Sx::Keyed(keyword, value) = self {
            out.push_str(keyword);
            out.push(' ');
            value.print(out, indent + keyword.len() + 1);
            return;
        }
        let flat = self.flat();
        let items = match self {
            Sx::List(items) if indent + flat.len() > WIDTH && items.len() > 1 => items,
            Sx::Block(items) if items.len() > 1 => items,
            _ => {
                out.push_str(&flat);
                return;
            }
        };
        // Keep the head and, for `(:action name` / `(forall (vars)` / `(when cond`, the first
        // argument on the first line when the head is a connective or keyword.
        out.push('(');
        items[0].print(out, indent + 1);
        let mut rest = &items[1..];
        let head = items[0].flat();
        let keeps_first = matches!(head.as_str(), "forall" | "exists" | ":action" | "not" | "=")
            || head == "when" && rest.first().is_some_and(|c| c.flat().len() < 40);
        if keeps_first && let Some(first) = rest.first() {
            out.push(' ');
            first.print(out, indent + 1 + head.len() + 1);
            rest = &rest[1..];
        }
        for item in rest {
            out.push('\n');
            let _ = write!(out, "{:width$}", "", width = indent + 2);
            item.print(out, indent + 2);
        }
        out.push(')');
    }
}

/// `(:requirements :a :b)` on one line, as IPC files write it.
fn requirements(list: &[crate::ast::Requirement]) -> Sx {
    let mut words = vec![":requirements".to_owned()];
    words.extend(list.iter().map(ToString::to_string));
    Sx::Words(vec![format!("({})", words.join(" "))])
}

/// `a b - t c - u`: consecutive names of the same type share one `- t`.
fn typed_groups(names: &[TypedName]) -> Vec<Sx> {
    let mut out: Vec<Sx> = Vec::new();
    let mut group: Vec<String> = Vec::new();
    for (i, name) in names.iter().enumerate() {
        group.push(name.name.clone());
        let next_same = names.get(i + 1).is_some_and(|next| next.ty == name.ty);
        if !next_same {
            group.push("-".into());
            group.push(name.ty.to_string());
            out.push(Sx::Words(std::mem::take(&mut group)));
        }
    }
    out
}

fn derived_sx(rule: &DerivedRule) -> Sx {
    let mut head = vec![word(&rule.predicate)];
    head.extend(typed_groups(&rule.parameters));
    Sx::Block(vec![
        Sx::Words(vec![":derived".into(), Sx::List(head).flat()]),
        condition_sx(&rule.condition),
    ])
}

fn action_sx(action: &Action) -> Sx {
    let mut list = vec![word(":action"), word(&action.name), word(":parameters")];
    let mut parameters = Vec::new();
    parameters.extend(typed_groups(&action.parameters));
    list.push(Sx::Words(vec![Sx::List(parameters).flat()]));
    if action.precondition != Condition::True {
        list.push(word(":precondition"));
        list.push(condition_sx(&action.precondition));
    }
    if !action.effect.is_empty() {
        list.push(word(":effect"));
        list.push(effects_sx(&action.effect));
    }
    Sx::Block(pair_keywords(list))
}

/// Puts each `:keyword value` of an action on one line: `:parameters (...)`.
fn pair_keywords(list: Vec<Sx>) -> Vec<Sx> {
    let mut out = Vec::new();
    let mut items = list.into_iter();
    // `:action name` stays together as the head.
    if let (Some(head), Some(name)) = (items.next(), items.next()) {
        out.push(Sx::Words(vec![head.flat(), name.flat()]));
    }
    while let Some(item) = items.next() {
        match (&item, items.next()) {
            (Sx::Word(keyword), Some(value)) => {
                out.push(Sx::Keyed(keyword.clone(), Box::new(value)))
            }
            (_, Some(value)) => {
                out.push(item);
                out.push(value);
            }
            (_, None) => out.push(item),
        }
    }
    out
}

fn quantifier(head: &str, variables: &[TypedName], body: Sx) -> Sx {
    Sx::List(vec![word(head), Sx::Words(vec![Sx::List(typed_groups(variables)).flat()]), body])
}

/// A condition in PDDL on one line, e.g. `(and (hot croissant) (not (lit stove4)))`, as a
/// report prints a goal.
///
/// ```
/// let text = "(define (problem p) (:domain d) (:objects a - object) (:init) \
///             (:goal (and (p a) (not (q a)))))";
/// let document = planner::parse::parse_pddl(&planner::error::Source::new("p.pddl", text)).expect("valid");
/// let goal = &document.problem.expect("a problem").goal;
/// assert_eq!(planner::write::write_condition(goal), "(and (p a) (not (q a)))");
/// ```
pub fn write_condition(condition: &Condition) -> String {
    condition_sx(condition).flat()
}

fn condition_sx(condition: &Condition) -> Sx {
    match condition {
        Condition::True => word("(and)"),
        Condition::And(parts) => connective("and", parts),
        Condition::Or(parts) => connective("or", parts),
        Condition::Not(inner) => Sx::List(vec![word("not"), condition_sx(inner)]),
        Condition::Imply(a, b) => Sx::List(vec![word("imply"), condition_sx(a), condition_sx(b)]),
        Condition::Exists { variables, condition } => {
            quantifier("exists", variables, condition_sx(condition))
        }
        Condition::Forall { variables, condition } => {
            quantifier("forall", variables, condition_sx(condition))
        }
        Condition::Atom(atom) => word(atom.to_string()),
        Condition::Equals { left, right, .. } => {
            Sx::List(vec![word("="), word(left.to_string()), word(right.to_string())])
        }
    }
}

fn connective(head: &str, parts: &[Condition]) -> Sx {
    let mut list = vec![word(head)];
    list.extend(parts.iter().map(condition_sx));
    Sx::List(list)
}

fn effects_sx(effects: &[Effect]) -> Sx {
    match effects {
        [one] => effect_sx(one),
        _ => {
            let mut list = vec![word("and")];
            list.extend(effects.iter().map(effect_sx));
            Sx::List(list)
        }
    }
}

fn effect_sx(effect: &Effect) -> Sx {
    match effect {
        Effect::Add(atom) => word(atom.to_string()),
        Effect::Delete(atom) => Sx::List(vec![word("not"), word(atom.to_string())]),
        Effect::Forall { variables, effects } => {
            quantifier("forall", variables, effects_sx(effects))
        }
        Effect::When { condition, effects } => {
            Sx::List(vec![word("when"), condition_sx(condition), effects_sx(effects)])
        }
        Effect::IncreaseTotalCost(amount) => Sx::List(vec![
            word("increase"),
            word(format!("({TOTAL_COST})")),
            word(match amount {
                CostExpr::Number(n) => n.to_string(),
                CostExpr::Function(term) => term.to_string(),
            }),
        ]),
    }
}
