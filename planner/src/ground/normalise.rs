//! Normalisation, the first stage of grounding (Fast Downward's `normalize.py`): each action's
//! precondition to negation normal form with universal quantifiers expanded over their objects
//! and existential ones turned into extra variables, then to disjunctive normal form, each
//! disjunct its own [`Schema`]; effects flattened into [`EffectRule`]s with their conditions in
//! DNF too. A goal that is not a conjunction of ground literals is compiled into one more
//! action, free, adding a fact that is then the goal.

use super::formula::{Argument, Formula, Literal, MAX_DNF, dnf};
use super::symbols::Symbols;
use super::unsupported;
use crate::ast::{
    Action, Atom, Condition, CostExpr, Domain, Effect, Problem, Span, Term, TypedName,
};
use crate::error::Error;

/// The artificial action and fact a goal that is not a conjunction of ground literals (`or`,
/// `exists`, `imply`, equality) is compiled into: the action's precondition is the goal, it
/// costs nothing and adds the fact, and the fact is the task's goal. `=` cannot start a PDDL
/// name, so neither can clash with the domain's; plans never show the action.
const GOAL_ACTION: &str = "=goal";
const GOAL_FACT: &str = "=goal-reached";

/// A variable of an action (parameter, quantified or existential): the object set it ranges over.
#[derive(Debug, Clone)]
pub(super) struct Variable {
    pub(super) object_set: u32,
}

/// An action after normalisation, what its schemas share.
#[derive(Debug, Clone)]
pub(super) struct NormalisedAction {
    /// Lower case, as plans print it.
    pub(super) name: String,
    /// Parameter names as written, for cost terms.
    pub(super) parameter_names: Vec<String>,
    /// Every variable of the action; a [`Argument::Variable`] indexes this table.
    pub(super) variables: Vec<Variable>,
    /// The `increase (total-cost)` terms of its top-level effect.
    pub(super) costs: Vec<CostExpr>,
}

/// A normalised effect: for every binding of its own variables where the condition holds, the
/// atom is added (or deleted).
#[derive(Debug, Clone)]
pub(super) struct EffectRule {
    /// The effect's own variables (forall and existential ones of its condition).
    pub(super) variables: Vec<u32>,
    pub(super) condition: Vec<Literal>,
    pub(super) add: bool,
    pub(super) predicate: u32,
    pub(super) args: Vec<Argument>,
}

/// One disjunct of an action's precondition, with its effects: what becomes ground operators.
#[derive(Debug, Clone)]
pub(super) struct Schema {
    /// Index of the action in [`Normalised::actions`].
    pub(super) action: usize,
    /// The parameters, then the existential variables of this disjunct.
    pub(super) variables: Vec<u32>,
    pub(super) num_params: usize,
    pub(super) precondition: Vec<Literal>,
    pub(super) effects: Vec<EffectRule>,
}

/// The goal after normalisation.
#[derive(Debug, Clone)]
pub(super) enum Goal {
    /// A conjunction of ground literals, taken as it is.
    Literals(Vec<Literal>),
    /// Never true (its normal form has no disjunct).
    Unsatisfiable,
    /// Compiled into the goal action (the last action), which adds the 0-ary `predicate`.
    Compiled { action: usize, predicate: u32 },
}

/// The normalised domain: actions, their schemas in declaration order, and the goal.
#[derive(Debug)]
pub(super) struct Normalised {
    pub(super) actions: Vec<NormalisedAction>,
    pub(super) schemas: Vec<Schema>,
    pub(super) goal: Goal,
}

impl Normalised {
    /// Whether `action` is the compiled goal action.
    pub(super) fn is_goal_action(&self, action: usize) -> bool {
        matches!(self.goal, Goal::Compiled { action: a, .. } if a == action)
    }
}

/// A flattened effect before its condition is put in DNF.
struct FlatEffect {
    /// Variables of the enclosing `forall`s.
    variables: Vec<u32>,
    /// Conditions of the enclosing `when`s.
    conditions: Vec<Formula>,
    add: bool,
    predicate: u32,
    args: Vec<Argument>,
}

/// Normalises the actions and the goal of `problem` over `domain`, marking the fluent
/// predicates (those some effect changes) in `symbols`.
pub(super) fn normalise(
    symbols: &mut Symbols,
    domain: &Domain,
    problem: &Problem,
) -> Result<Normalised, Error> {
    let mut changed = Vec::new();
    for a in &domain.actions {
        changed_predicates(&a.effect, &mut changed);
    }
    for name in changed {
        let p = symbols.predicate(&name, 0);
        symbols.fluent[p as usize] = true;
    }
    let mut normaliser =
        Normaliser { symbols, domain, normalised: Normalised::empty(), variables: Vec::new() };
    for action in &domain.actions {
        normaliser.action(action)?;
    }
    normaliser.goal(&problem.goal)?;
    Ok(normaliser.normalised)
}

impl Normalised {
    fn empty() -> Self {
        Self { actions: Vec::new(), schemas: Vec::new(), goal: Goal::Unsatisfiable }
    }
}

/// The predicates some effect adds or deletes, with repeats.
fn changed_predicates(effects: &[Effect], out: &mut Vec<String>) {
    for e in effects {
        match e {
            Effect::Add(a) | Effect::Delete(a) => out.push(a.predicate.clone()),
            Effect::Forall { effects, .. } | Effect::When { effects, .. } => {
                changed_predicates(effects, out)
            }
            Effect::IncreaseTotalCost(_) => {}
        }
    }
}

/// A name in scope during normalisation and what it stands for.
type Scope = Vec<(String, Argument)>;

struct Normaliser<'a> {
    symbols: &'a mut Symbols,
    domain: &'a Domain,
    normalised: Normalised,
    /// The variable table of the action being normalised.
    variables: Vec<Variable>,
}

impl Normaliser<'_> {
    /// Normalises the goal: kept as literals when it is one conjunction of ground literals,
    /// else compiled into the goal action, whose precondition grounding handles like any ADL
    /// precondition.
    fn goal(&mut self, goal: &Condition) -> Result<(), Error> {
        self.variables.clear();
        let formula = self.nnf(goal, true, &mut Vec::new())?;
        let mut disjuncts = dnf(&formula)?;
        let needs_action = match disjuncts.as_slice() {
            [] => false,
            [conj] => conj.iter().any(|l| match l {
                Literal::Atom { args, .. } => {
                    args.iter().any(|t| matches!(t, Argument::Variable(_)))
                }
                Literal::Equality { .. } | Literal::InPlay { .. } => true,
            }),
            _ => true,
        };
        self.normalised.goal = if needs_action {
            let predicate = self.symbols.predicate(GOAL_FACT, 0);
            self.symbols.fluent[predicate as usize] = true;
            let action = Action {
                name: GOAL_ACTION.to_owned(),
                parameters: Vec::new(),
                precondition: goal.clone(),
                effect: vec![Effect::Add(Atom {
                    predicate: GOAL_FACT.to_owned(),
                    terms: Vec::new(),
                    span: Span::UNKNOWN,
                })],
                span: Span::UNKNOWN,
            };
            let index = self.normalised.actions.len();
            self.action(&action)?;
            Goal::Compiled { action: index, predicate }
        } else {
            match disjuncts.pop() {
                Some(conj) => Goal::Literals(conj),
                None => Goal::Unsatisfiable,
            }
        };
        Ok(())
    }

    /// Normalises `action` into one schema per disjunct of its precondition.
    fn action(&mut self, action: &Action) -> Result<(), Error> {
        let index = self.normalised.actions.len();
        self.variables.clear();
        let mut scope: Scope = Vec::new();
        for p in &action.parameters {
            let object_set = self.symbols.object_set(self.domain, &p.ty);
            scope.push((p.name.clone(), Argument::Variable(self.variables.len() as u32)));
            self.variables.push(Variable { object_set });
        }
        let num_params = action.parameters.len();
        let precondition = self.nnf(&action.precondition, true, &mut scope)?;
        let precondition_dnf = dnf(&precondition)?;

        let mut flat = Vec::new();
        let mut costs = Vec::new();
        self.flatten_effects(&action.effect, &mut scope, &[], &[], &mut flat, &mut costs, true)?;
        let mut effects = Vec::new();
        for item in flat {
            for conj in dnf(&Formula::And(item.conditions))? {
                let mut variables = item.variables.clone();
                for l in &conj {
                    for v in l.variables() {
                        if v as usize >= num_params && !variables.contains(&v) {
                            variables.push(v);
                        }
                    }
                }
                effects.push(EffectRule {
                    variables,
                    condition: conj,
                    add: item.add,
                    predicate: item.predicate,
                    args: item.args.clone(),
                });
            }
        }
        for conj in precondition_dnf {
            let mut variables: Vec<u32> = (0..num_params as u32).collect();
            for l in &conj {
                for v in l.variables() {
                    if !variables.contains(&v) {
                        variables.push(v);
                    }
                }
            }
            self.normalised.schemas.push(Schema {
                action: index,
                variables,
                num_params,
                precondition: conj,
                effects: effects.clone(),
            });
        }
        self.normalised.actions.push(NormalisedAction {
            name: action.name.to_lowercase(),
            parameter_names: action.parameters.iter().map(|p| p.name.clone()).collect(),
            variables: std::mem::take(&mut self.variables),
            costs,
        });
        Ok(())
    }

    /// Resolves a term under the current scope.
    fn term(&self, scope: &Scope, t: &Term) -> Result<Argument, Error> {
        match t {
            Term::Variable(name) => {
                scope.iter().rev().find(|(n, _)| n == name).map(|(_, t)| *t).ok_or_else(|| {
                    Error::Grounding { message: format!("unbound variable `{name}`") }
                })
            }
            Term::Constant(name) => self.symbols.object(name).map(Argument::Object),
        }
    }

    /// A new variable of the current action ranging over `ty`, in scope as `name`.
    fn bind_new(&mut self, v: &TypedName, scope: &mut Scope) -> u32 {
        let object_set = self.symbols.object_set(self.domain, &v.ty);
        let id = self.variables.len() as u32;
        self.variables.push(Variable { object_set });
        scope.push((v.name.clone(), Argument::Variable(id)));
        id
    }

    /// Negation normal form of `c` (negated when `!positive`), quantifiers resolved.
    fn nnf(&mut self, c: &Condition, positive: bool, scope: &mut Scope) -> Result<Formula, Error> {
        Ok(match c {
            Condition::True => Formula::constant(positive),
            Condition::And(cs) | Condition::Or(cs) => {
                let parts = cs
                    .iter()
                    .map(|c| self.nnf(c, positive, scope))
                    .collect::<Result<Vec<_>, _>>()?;
                if matches!(c, Condition::And(_)) == positive {
                    Formula::And(parts)
                } else {
                    Formula::Or(parts)
                }
            }
            Condition::Not(inner) => self.nnf(inner, !positive, scope)?,
            Condition::Imply(a, b) => {
                // a -> b  ==  (not a) or b
                let not_a = self.nnf(a, !positive, scope)?;
                let b = self.nnf(b, positive, scope)?;
                if positive { Formula::Or(vec![not_a, b]) } else { Formula::And(vec![not_a, b]) }
            }
            Condition::Exists { variables, condition }
            | Condition::Forall { variables, condition } => {
                let existential = matches!(c, Condition::Exists { .. }) == positive;
                if existential {
                    let mut parts = Vec::new();
                    let depth = scope.len();
                    for v in variables {
                        let variable = self.bind_new(v, scope);
                        parts.push(Formula::Literal(Literal::InPlay { variable }));
                    }
                    parts.push(self.nnf(condition, positive, scope)?);
                    scope.truncate(depth);
                    Formula::And(parts)
                } else {
                    // Universal: one conjunct per assignment of objects to the variables.
                    let mut parts = Vec::new();
                    self.expand(variables, condition, positive, scope, &mut parts)?;
                    Formula::And(parts)
                }
            }
            Condition::Atom(a) => {
                let args =
                    a.terms.iter().map(|t| self.term(scope, t)).collect::<Result<Vec<_>, _>>()?;
                let predicate = self.symbols.predicate(&a.predicate, args.len());
                Formula::Literal(Literal::Atom { predicate, args, positive })
            }
            Condition::Equals { left, right, .. } => {
                let left = self.term(scope, left)?;
                let right = self.term(scope, right)?;
                match (left, right) {
                    (Argument::Object(x), Argument::Object(y)) => {
                        Formula::constant((x == y) == positive)
                    }
                    _ if left == right => Formula::constant(positive),
                    _ => Formula::Literal(Literal::Equality { left, right, positive }),
                }
            }
        })
    }

    /// Pushes onto `out` the normal form of `condition` for every assignment of objects to
    /// `variables` (a universal quantifier expanded).
    fn expand(
        &mut self,
        variables: &[TypedName],
        condition: &Condition,
        positive: bool,
        scope: &mut Scope,
        out: &mut Vec<Formula>,
    ) -> Result<(), Error> {
        let Some((first, rest)) = variables.split_first() else {
            out.push(self.nnf(condition, positive, scope)?);
            if out.len() > MAX_DNF * 16 {
                return Err(unsupported(format!(
                    "a universal quantifier expands to more than {} conditions",
                    MAX_DNF * 16
                )));
            }
            return Ok(());
        };
        let set = self.symbols.object_set(self.domain, &first.ty);
        let objects = self.symbols.object_sets[set as usize].members.clone();
        for o in objects {
            scope.push((first.name.clone(), Argument::Object(o)));
            let r = self.expand(rest, condition, positive, scope, out);
            scope.pop();
            r?;
        }
        Ok(())
    }

    /// Flattens `effects` into (forall variables, when conditions, literal) items; cost
    /// increases (allowed only at the top, `top`) go to `costs`.
    #[allow(clippy::too_many_arguments)]
    fn flatten_effects(
        &mut self,
        effects: &[Effect],
        scope: &mut Scope,
        variables: &[u32],
        conditions: &[Formula],
        out: &mut Vec<FlatEffect>,
        costs: &mut Vec<CostExpr>,
        top: bool,
    ) -> Result<(), Error> {
        for e in effects {
            match e {
                Effect::Add(a) | Effect::Delete(a) => {
                    let args = a
                        .terms
                        .iter()
                        .map(|t| self.term(scope, t))
                        .collect::<Result<Vec<_>, _>>()?;
                    let predicate = self.symbols.predicate(&a.predicate, args.len());
                    out.push(FlatEffect {
                        variables: variables.to_vec(),
                        conditions: conditions.to_vec(),
                        add: matches!(e, Effect::Add(_)),
                        predicate,
                        args,
                    });
                }
                Effect::Forall { variables: quantified, effects } => {
                    let depth = scope.len();
                    let mut inner = variables.to_vec();
                    for v in quantified {
                        inner.push(self.bind_new(v, scope));
                    }
                    let r =
                        self.flatten_effects(effects, scope, &inner, conditions, out, costs, false);
                    scope.truncate(depth);
                    r?;
                }
                Effect::When { condition, effects } => {
                    let c = self.nnf(condition, true, scope)?;
                    let mut inner = conditions.to_vec();
                    inner.push(c);
                    self.flatten_effects(effects, scope, variables, &inner, out, costs, false)?;
                }
                Effect::IncreaseTotalCost(expr) => {
                    if !top {
                        return Err(unsupported(
                            "an `increase` of total-cost inside `forall` or `when` (conditional action costs)",
                        ));
                    }
                    // Resolve the function's arguments now: they may name only parameters.
                    if let CostExpr::Function(ft) = expr {
                        for t in &ft.terms {
                            self.term(scope, t)?;
                        }
                    }
                    costs.push(expr.clone());
                }
            }
        }
        Ok(())
    }
}
