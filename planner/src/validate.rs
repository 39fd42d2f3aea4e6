//! Plan validation as VAL does it: the plan is applied to the problem's initial state against the
//! lifted actions of the domain (not the grounded task, so a grounding bug cannot hide a wrong
//! plan), step by step, with the full ADL semantics (quantifiers, disjunctions, conditional
//! effects; conditions evaluated in the state before the step, deletes before adds).

use std::collections::{HashMap, HashSet};
use std::fmt;

use serde::Serialize;

use crate::ast::{Condition, CostExpr, Domain, Effect, InitFact, Metric, Problem, Term, TypeRef};
use crate::error::{Error, Source};
use crate::ground_action::GroundAction;
use crate::task::GroundAtom;

/// One action of a plan file.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct PlanLine {
    /// The action by name, lower case.
    #[serde(flatten)]
    pub action: GroundAction,
    /// The 1-based line it is written on.
    pub line: usize,
}

impl fmt::Display for PlanLine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.action.fmt(f)
    }
}

/// Reads a plan in IPC format: `(action arg ...)` steps, one per line by convention (several on
/// a line are accepted), `;` comments, case-insensitive, an optional `N:` step prefix and a
/// trailing `[duration]` as some planners write them.
pub fn parse_plan(source: &Source) -> Result<Vec<PlanLine>, Error> {
    let text = source.text();
    let mut out = Vec::new();
    let mut offset = 0usize;
    for (i, raw_line) in text.split_inclusive('\n').enumerate() {
        let line_start = offset;
        offset += raw_line.len();
        let line = raw_line.split(';').next().unwrap_or_default();
        let mut rest = line;
        let mut pos = 0usize; // byte offset of `rest` in the line
        loop {
            let trimmed = rest.trim_start();
            pos += rest.len() - trimmed.len();
            rest = trimmed;
            if rest.is_empty() {
                break;
            }
            // An optional "0:" / "12.000:" step time before the action.
            if let Some(colon) = rest.find(':')
                && colon > 0
                && rest[..colon].chars().all(|c| c.is_ascii_digit() || c == '.')
            {
                pos += colon + 1;
                rest = &rest[colon + 1..];
                continue;
            }
            // An optional "[duration]" after the action.
            if rest.starts_with('[') {
                let Some(close) = rest.find(']') else {
                    return Err(syntax(source, line_start + pos, "`[` without `]`"));
                };
                pos += close + 1;
                rest = &rest[close + 1..];
                continue;
            }
            if !rest.starts_with('(') {
                let word = rest.split_whitespace().next().unwrap_or(rest);
                return Err(syntax(
                    source,
                    line_start + pos,
                    &format!("expected `(` to start a step, found `{word}`"),
                ));
            }
            let Some(close) = rest.find(')') else {
                return Err(syntax(
                    source,
                    line_start + pos,
                    "this `(` is never closed on its line",
                ));
            };
            let inner = &rest[1..close];
            if inner.contains('(') {
                return Err(syntax(
                    source,
                    line_start + pos,
                    "a step cannot contain `(`: expected `(action arg ...)`",
                ));
            }
            let mut words = inner.split_whitespace().map(str::to_lowercase);
            let Some(name) = words.next() else {
                return Err(syntax(
                    source,
                    line_start + pos,
                    "an empty step `()`: expected `(action arg ...)`",
                ));
            };
            out.push(PlanLine {
                action: GroundAction { name, args: words.collect() },
                line: i + 1,
            });
            pos += close + 1;
            rest = &rest[close + 1..];
        }
    }
    Ok(out)
}

/// Reads the IPC plan file `path` ([`parse_plan`]'s format): its steps, each with its line. The
/// errors name the file: unreadable ([`Error::Io`]), not UTF-8 ([`Error::NotText`], with the
/// byte), or not a plan ([`Error::PlanSyntax`], with line and column).
pub fn read_ipc_plan(path: &std::path::Path) -> Result<Vec<PlanLine>, Error> {
    parse_plan(&crate::load::read_source(path)?)
}

fn syntax(source: &Source, offset: usize, message: &str) -> Error {
    let len = source.text().len();
    let offset = offset.min(len.saturating_sub(1));
    let (src, span) = source.at(crate::ast::Span::new(offset, (offset + 1).min(len.max(1))), "");
    Error::PlanSyntax { message: message.to_owned(), src, span }
}

/// Why a plan is not a valid solution.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PlanFailure {
    /// A step names an action the domain does not have.
    UnknownAction {
        /// 1-based step number.
        step: usize,
        /// Line in the plan file.
        line: usize,
        /// The name.
        name: String,
    },
    /// A step gives the wrong number of arguments.
    WrongArity {
        /// 1-based step number.
        step: usize,
        /// Line in the plan file.
        line: usize,
        /// The action.
        name: String,
        /// Its number of parameters.
        expected: usize,
        /// The number of arguments given.
        found: usize,
    },
    /// A step names an object the problem does not have.
    UnknownObject {
        /// 1-based step number.
        step: usize,
        /// Line in the plan file.
        line: usize,
        /// The name.
        object: String,
    },
    /// A step passes an object of the wrong type.
    WrongType {
        /// 1-based step number.
        step: usize,
        /// Line in the plan file.
        line: usize,
        /// The object.
        object: String,
        /// The parameter.
        parameter: String,
        /// The parameter's type.
        expected: String,
    },
    /// A step's precondition does not hold.
    Precondition {
        /// 1-based step number.
        step: usize,
        /// Line in the plan file.
        line: usize,
        /// The step, `(action args...)`.
        action: String,
        /// The first literal (or sub-condition) that fails, ground.
        literal: String,
    },
    /// After the last step the goal does not hold.
    Goal {
        /// The first goal literal (or sub-condition) that fails, ground.
        literal: String,
    },
}

impl fmt::Display for PlanFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlanFailure::UnknownAction { step, line, name } => {
                write!(f, "step {step} (line {line}): unknown action `{name}`")
            }
            PlanFailure::WrongArity { step, line, name, expected, found } => write!(
                f,
                "step {step} (line {line}): action `{name}` takes {expected} argument(s), found {found}"
            ),
            PlanFailure::UnknownObject { step, line, object } => {
                write!(f, "step {step} (line {line}): unknown object `{object}`")
            }
            PlanFailure::WrongType { step, line, object, parameter, expected } => write!(
                f,
                "step {step} (line {line}): `{object}` is not of type {expected}, as parameter {parameter} needs"
            ),
            PlanFailure::Precondition { step, line, action, literal } => write!(
                f,
                "step {step} (line {line}): precondition of {action} does not hold: {literal} is false"
            ),
            PlanFailure::Goal { literal } => {
                write!(f, "the goal does not hold after the plan: {literal} is false")
            }
        }
    }
}

/// The verdict on a plan.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Validation {
    /// `None` when the plan is valid.
    pub failure: Option<PlanFailure>,
    /// Steps applied successfully.
    pub steps_applied: usize,
    /// The plan's cost (of the steps applied): the action costs under `:metric minimize
    /// (total-cost)`, else the number of steps.
    pub cost: u64,
    /// Whether costs are unit (no metric).
    pub unit_cost: bool,
}

impl Validation {
    /// Whether the plan is valid.
    pub fn is_valid(&self) -> bool {
        self.failure.is_none()
    }
}

/// Validates `plan` for `problem` over `domain`.
///
/// ```
/// use std::path::Path;
/// use planner::{validate::{PlanFailure, parse_plan}, error::Source, validate};
///
/// let (domain, problem) = planner::load(Path::new("../domains/blocksworld/p01.pddl"), None)?;
/// let good = parse_plan(&Source::new("good.plan", "(pick-up b2)\n(stack b2 b1)\n"))?;
/// let verdict = validate(&domain, &problem, &good)?;
/// assert!(verdict.is_valid());
/// assert_eq!(verdict.cost, 2);
///
/// let bad = parse_plan(&Source::new("bad.plan", "(stack b2 b1)\n"))?;
/// let verdict = validate(&domain, &problem, &bad)?;
/// assert!(matches!(verdict.failure, Some(PlanFailure::Precondition { step: 1, .. })));
/// # Ok::<(), planner::Error>(())
/// ```
pub fn validate(
    domain: &Domain,
    problem: &Problem,
    plan: &[PlanLine],
) -> Result<Validation, Error> {
    let world = World::new(domain, problem);
    let mut state: HashSet<GroundAtom> = problem
        .init
        .iter()
        .filter_map(|f| match f {
            InitFact::Atom(a) => Some(GroundAtom {
                predicate: a.predicate.to_lowercase(),
                args: a.terms.iter().map(|t| t.name().to_lowercase()).collect(),
            }),
            InitFact::Value { .. } => None,
        })
        .collect();
    world.derive(&mut state);
    let use_costs = problem.metric == Some(Metric::MinimizeTotalCost);
    let mut cost = 0u64;
    let verdict = |failure, steps_applied, cost| Validation {
        failure: Some(failure),
        steps_applied,
        cost,
        unit_cost: !use_costs,
    };
    for (i, step) in plan.iter().enumerate() {
        let n = i + 1;
        let Some(action) =
            domain.actions.iter().find(|a| a.name.eq_ignore_ascii_case(&step.action.name))
        else {
            return Ok(verdict(
                PlanFailure::UnknownAction {
                    step: n,
                    line: step.line,
                    name: step.action.name.clone(),
                },
                i,
                cost,
            ));
        };
        if action.parameters.len() != step.action.args.len() {
            return Ok(verdict(
                PlanFailure::WrongArity {
                    step: n,
                    line: step.line,
                    name: step.action.name.clone(),
                    expected: action.parameters.len(),
                    found: step.action.args.len(),
                },
                i,
                cost,
            ));
        }
        let mut binding: Vec<(String, String)> = Vec::new();
        for (p, a) in action.parameters.iter().zip(&step.action.args) {
            if !world.types.contains_key(a) {
                return Ok(verdict(
                    PlanFailure::UnknownObject { step: n, line: step.line, object: a.clone() },
                    i,
                    cost,
                ));
            }
            if !world.is_of(a, &p.ty) {
                return Ok(verdict(
                    PlanFailure::WrongType {
                        step: n,
                        line: step.line,
                        object: a.clone(),
                        parameter: p.name.clone(),
                        expected: p.ty.to_string(),
                    },
                    i,
                    cost,
                ));
            }
            binding.push((p.name.clone(), a.clone()));
        }
        if let Some(literal) = world.failing(&action.precondition, &state, &mut binding) {
            return Ok(verdict(
                PlanFailure::Precondition {
                    step: n,
                    line: step.line,
                    action: step.to_string(),
                    literal,
                },
                i,
                cost,
            ));
        }
        let mut adds = Vec::new();
        let mut dels = Vec::new();
        let mut step_cost = 0u64;
        world.effects(
            &action.effect,
            &state,
            &mut binding,
            &mut adds,
            &mut dels,
            &mut step_cost,
        )?;
        for d in dels {
            state.remove(&d);
        }
        state.extend(adds);
        world.derive(&mut state);
        cost += if use_costs { step_cost } else { 1 };
    }
    let mut binding = Vec::new();
    if let Some(literal) = world.failing(&problem.goal, &state, &mut binding) {
        return Ok(verdict(PlanFailure::Goal { literal }, plan.len(), cost));
    }
    Ok(Validation { failure: None, steps_applied: plan.len(), cost, unit_cost: !use_costs })
}

/// Variables bound to objects, innermost last.
type Binding = Vec<(String, String)>;

/// Objects, types and function values of a problem.
struct World<'a> {
    domain: &'a Domain,
    /// Each object's declared types.
    types: HashMap<String, Vec<String>>,
    /// Objects in declaration order (for quantifiers).
    objects: Vec<String>,
    functions: HashMap<(String, Vec<String>), u64>,
    /// The derived rules by stratum, each with its head's variables typed (an untyped head
    /// variable takes the predicate's declared type).
    strata: Vec<Vec<(&'a crate::ast::DerivedRule, Vec<crate::ast::TypedName>)>>,
}

impl<'a> World<'a> {
    fn new(domain: &'a Domain, problem: &Problem) -> Self {
        let mut types: HashMap<String, Vec<String>> = HashMap::new();
        let mut objects = Vec::new();
        for o in domain.constants.iter().chain(&problem.objects) {
            let name = o.name.to_lowercase();
            let entry = types.entry(name.clone()).or_insert_with(|| {
                objects.push(name.clone());
                Vec::new()
            });
            entry.extend(o.ty.names().iter().cloned());
        }
        let functions = problem
            .init
            .iter()
            .filter_map(|f| match f {
                InitFact::Value { function, value } => Some((
                    (
                        function.function.clone(),
                        function.terms.iter().map(|t| t.name().to_lowercase()).collect(),
                    ),
                    *value,
                )),
                InitFact::Atom(_) => None,
            })
            .collect();
        // Strata as the planner computes them; a domain that cannot be stratified (refused by
        // the domain check) is evaluated in one stratum.
        let (names, layers) = crate::stratify::rule_layers(domain);
        let layer = layers.unwrap_or_else(|_| vec![0; names.len()]);
        let mut strata: Vec<Vec<_>> = vec![Vec::new(); layer.iter().max().map_or(0, |m| m + 1)];
        for rule in &domain.derived {
            let l = layer[names.iter().position(|n| *n == rule.predicate).unwrap_or_default()];
            let parameters = crate::stratify::head_parameters(domain, rule);
            strata[l].push((rule, parameters));
        }
        Self { domain, types, objects, functions, strata }
    }

    /// Sets the derived atoms of `state` from its other atoms: each stratum to its least
    /// fixpoint, bottom up (negation as failure), by naive iteration over every binding of
    /// each rule's head.
    fn derive(&self, state: &mut HashSet<GroundAtom>) {
        if self.strata.is_empty() {
            return;
        }
        state.retain(|a| !self.domain.derived.iter().any(|r| r.predicate == a.predicate));
        for stratum in &self.strata {
            loop {
                let mut new: Vec<GroundAtom> = Vec::new();
                for (rule, parameters) in stratum {
                    let terms: Vec<Term> =
                        parameters.iter().map(|p| Term::Variable(p.name.clone())).collect();
                    let mut binding = Vec::new();
                    self.each_binding(parameters, 0, &mut binding, &mut |w, b| {
                        let head = w.atom(&rule.predicate, &terms, b);
                        if !state.contains(&head) && w.holds(&rule.condition, state, b) {
                            new.push(head);
                        }
                    });
                }
                if new.is_empty() {
                    break;
                }
                state.extend(new);
            }
        }
    }

    fn is_of(&self, object: &str, ty: &TypeRef) -> bool {
        self.types.get(object).is_some_and(|declared| {
            declared.iter().any(|d| ty.names().iter().any(|t| self.domain.is_subtype(d, t)))
        })
    }

    fn objects_of(&self, ty: &TypeRef) -> Vec<String> {
        self.objects.iter().filter(|o| self.is_of(o, ty)).cloned().collect()
    }

    fn value(&self, t: &Term, binding: &[(String, String)]) -> String {
        match t {
            Term::Variable(v) => binding
                .iter()
                .rev()
                .find(|(n, _)| n == v)
                .map(|(_, o)| o.clone())
                .unwrap_or_else(|| v.clone()),
            Term::Constant(c) => c.to_lowercase(),
        }
    }

    fn atom(&self, predicate: &str, terms: &[Term], binding: &[(String, String)]) -> GroundAtom {
        GroundAtom {
            predicate: predicate.to_lowercase(),
            args: terms.iter().map(|t| self.value(t, binding)).collect(),
        }
    }

    fn holds(
        &self,
        c: &Condition,
        state: &HashSet<GroundAtom>,
        binding: &mut Vec<(String, String)>,
    ) -> bool {
        self.failing(c, state, binding).is_none()
    }

    /// `None` when `c` holds; else the (first) ground literal or sub-condition that fails.
    fn failing(
        &self,
        c: &Condition,
        state: &HashSet<GroundAtom>,
        binding: &mut Vec<(String, String)>,
    ) -> Option<String> {
        match c {
            Condition::True => None,
            Condition::And(cs) => cs.iter().find_map(|c| self.failing(c, state, binding)),
            Condition::Or(cs) => {
                if cs.iter().any(|c| self.holds(c, state, binding)) {
                    None
                } else {
                    Some(format!(
                        "(or {})",
                        cs.iter()
                            .filter_map(|c| self.failing(c, state, binding))
                            .collect::<Vec<_>>()
                            .join(" ")
                    ))
                }
            }
            Condition::Not(inner) => {
                if self.holds(inner, state, binding) {
                    Some(format!("(not {})", self.show(inner, binding)))
                } else {
                    None
                }
            }
            Condition::Imply(a, b) => {
                if self.holds(a, state, binding) {
                    self.failing(b, state, binding)
                } else {
                    None
                }
            }
            Condition::Exists { variables, condition } => {
                let mut found = false;
                self.each_binding(variables, 0, binding, &mut |w, b| {
                    if !found && w.holds(condition, state, b) {
                        found = true;
                    }
                });
                (!found).then(|| format!("(exists ...) {}", self.show(condition, binding)))
            }
            Condition::Forall { variables, condition } => {
                let mut failure = None;
                self.each_binding(variables, 0, binding, &mut |w, b| {
                    if failure.is_none() {
                        failure = w.failing(condition, state, b);
                    }
                });
                failure
            }
            Condition::Atom(a) => {
                let g = self.atom(&a.predicate, &a.terms, binding);
                (!state.contains(&g)).then(|| g.to_string())
            }
            Condition::Equals { left, right, .. } => {
                let (l, r) = (self.value(left, binding), self.value(right, binding));
                (l != r).then(|| format!("(= {l} {r})"))
            }
        }
    }

    /// A condition as text with its variables replaced by their objects, for messages.
    fn show(&self, c: &Condition, binding: &[(String, String)]) -> String {
        match c {
            Condition::Atom(a) => self.atom(&a.predicate, &a.terms, binding).to_string(),
            Condition::Equals { left, right, .. } => {
                format!("(= {} {})", self.value(left, binding), self.value(right, binding))
            }
            Condition::Not(inner) => format!("(not {})", self.show(inner, binding)),
            Condition::True => "(and)".to_owned(),
            Condition::And(cs) => format!(
                "(and {})",
                cs.iter().map(|c| self.show(c, binding)).collect::<Vec<_>>().join(" ")
            ),
            Condition::Or(cs) => format!(
                "(or {})",
                cs.iter().map(|c| self.show(c, binding)).collect::<Vec<_>>().join(" ")
            ),
            Condition::Imply(a, b) => {
                format!("(imply {} {})", self.show(a, binding), self.show(b, binding))
            }
            Condition::Exists { condition, .. } => {
                format!("(exists ... {})", self.show(condition, binding))
            }
            Condition::Forall { condition, .. } => {
                format!("(forall ... {})", self.show(condition, binding))
            }
        }
    }

    fn each_binding(
        &self,
        variables: &[crate::ast::TypedName],
        i: usize,
        binding: &mut Vec<(String, String)>,
        f: &mut dyn FnMut(&Self, &mut Binding),
    ) {
        if i == variables.len() {
            f(self, binding);
            return;
        }
        for o in self.objects_of(&variables[i].ty) {
            binding.push((variables[i].name.clone(), o));
            self.each_binding(variables, i + 1, binding, f);
            binding.pop();
        }
    }

    fn effects(
        &self,
        effects: &[Effect],
        state: &HashSet<GroundAtom>,
        binding: &mut Vec<(String, String)>,
        adds: &mut Vec<GroundAtom>,
        dels: &mut Vec<GroundAtom>,
        cost: &mut u64,
    ) -> Result<(), Error> {
        for e in effects {
            match e {
                Effect::Add(a) => adds.push(self.atom(&a.predicate, &a.terms, binding)),
                Effect::Delete(a) => dels.push(self.atom(&a.predicate, &a.terms, binding)),
                Effect::When { condition, effects } => {
                    if self.holds(condition, state, binding) {
                        self.effects(effects, state, binding, adds, dels, cost)?;
                    }
                }
                Effect::Forall { variables, effects } => {
                    let mut result = Ok(());
                    self.each_binding(variables, 0, binding, &mut |w, b| {
                        if result.is_ok() {
                            result = w.effects(effects, state, b, adds, dels, cost);
                        }
                    });
                    result?;
                }
                Effect::IncreaseTotalCost(expr) => {
                    *cost += match expr {
                        CostExpr::Number(n) => *n,
                        CostExpr::Function(ft) => {
                            let args: Vec<String> =
                                ft.terms.iter().map(|t| self.value(t, binding)).collect();
                            *self.functions.get(&(ft.function.clone(), args.clone())).ok_or_else(
                                || Error::Grounding {
                                    message: format!(
                                        "the cost ({} {}) has no value in the problem's :init",
                                        ft.function,
                                        args.join(" ")
                                    ),
                                },
                            )?
                        }
                    };
                }
            }
        }
        Ok(())
    }
}
