//! Normalisation, the first stage of grounding (Fast Downward's `normalize.py`): each action's
//! precondition to negation normal form with universal quantifiers expanded over their objects
//! and existential ones turned into extra variables, then to disjunctive normal form, each
//! disjunct its own [`Schema`]; effects flattened into [`EffectRule`]s with their conditions in
//! DNF too. A goal that is not a conjunction of ground literals is compiled into one more
//! action, free, adding a fact that is then the goal.
//!
//! Derived-predicate rules become *axiom* actions (their head the one add effect), kept apart
//! from the operators when instantiated. Where a condition's DNF would have more than
//! [`MAX_DNF`] disjuncts, sub-formulas become auxiliary derived predicates instead (as Fast
//! Downward's translator makes new axioms), so that the DNF stays within [`SPLIT_AT`] disjuncts
//! and the axioms grow with the formula, not with its DNF.

use super::formula::{Argument, Formula, Literal, MAX_DNF, dnf, dnf_size};
use super::symbols::Symbols;
use super::unsupported;
use crate::ast::{
    Action, Atom, Condition, CostExpr, DerivedRule, Domain, Effect, Problem, Span, Term, TypedName,
};
use crate::error::Error;

/// The artificial action and fact a goal that is not a conjunction of ground literals (`or`,
/// `exists`, `imply`, equality) is compiled into: the action's precondition is the goal, it
/// costs nothing and adds the fact, and the fact is the task's goal. `=` cannot start a PDDL
/// name, so neither can clash with the domain's; plans never show the action.
const GOAL_ACTION: &str = "=goal";
const GOAL_FACT: &str = "=goal-reached";

/// The prefix of auxiliary derived predicates (`=aux0`, `=aux1`, ...) for split sub-formulas;
/// `=` keeps them apart from the domain's names.
const AUX_PREFIX: &str = "=aux";

/// A condition whose DNF would pass [`MAX_DNF`] is split until each DNF (of the condition and
/// of every auxiliary predicate's rules) has at most this many disjuncts.
const SPLIT_AT: usize = 16;

/// In a precondition too large for its DNF, a universal quantifier over more assignments than
/// this becomes a negated auxiliary predicate; smaller ones are still expanded, so the
/// relaxation heuristics, which drop negated derived facts, keep seeing what they require.
const EXPAND_AT_MOST: usize = 16;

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
    /// Whether this is a derived predicate's rule (its one effect adds the head), evaluated in
    /// states rather than applied.
    pub(super) axiom: bool,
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
    /// Per predicate id: its stratum (0 for predicates without rules).
    pub(super) layer: Vec<u32>,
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
    for rule in &domain.derived {
        let p = symbols.predicate(&rule.predicate, rule.parameters.len());
        symbols.fluent[p as usize] = true;
    }
    let mut normaliser = Normaliser {
        symbols,
        domain,
        normalised: Normalised::empty(),
        variables: Vec::new(),
        pending: Vec::new(),
        aux_count: 0,
        universal_axioms: false,
    };
    for action in &domain.actions {
        normaliser.action(action, false)?;
    }
    for rule in &domain.derived {
        normaliser.derived(rule)?;
    }
    normaliser.goal(&problem.goal)?;
    let mut normalised = normaliser.normalised;
    normalised.layer = layers(&normalised, normaliser.symbols)?;
    Ok(normalised)
}

/// The stratum of every derived predicate (auxiliary ones included) from the polarity of its
/// rules' body literals; refused when a predicate depends on its own negation (the domain check
/// reports that for the domain's rules with their location first).
fn layers(normalised: &Normalised, symbols: &Symbols) -> Result<Vec<u32>, Error> {
    let n = symbols.predicate_names.len();
    let mut derived_id = vec![usize::MAX; n];
    let mut heads = Vec::new();
    for s in &normalised.schemas {
        if normalised.actions[s.action].axiom {
            let h = s.effects[0].predicate as usize;
            if derived_id[h] == usize::MAX {
                derived_id[h] = heads.len();
                heads.push(h);
            }
        }
    }
    let mut edges = Vec::new();
    for s in normalised.schemas.iter().filter(|s| normalised.actions[s.action].axiom) {
        let head = derived_id[s.effects[0].predicate as usize];
        for l in &s.precondition {
            if let Literal::Atom { predicate, positive, .. } = l
                && derived_id[*predicate as usize] != usize::MAX
            {
                edges.push((derived_id[*predicate as usize], head, !positive));
            }
        }
    }
    let stratum = crate::stratify::layers(heads.len(), &edges).map_err(|p| {
        Error::Grounding {
            message: format!(
                "the derived predicate `{}` depends on its own negation, so its rules cannot be evaluated in layers",
                symbols.predicate_names[heads[p]]
            ),
        }
    })?;
    let mut layer = vec![0u32; n];
    for (i, &h) in heads.iter().enumerate() {
        layer[h] = stratum[i] as u32;
    }
    Ok(layer)
}

impl Normalised {
    fn empty() -> Self {
        Self {
            actions: Vec::new(),
            schemas: Vec::new(),
            goal: Goal::Unsatisfiable,
            layer: Vec::new(),
        }
    }
}

/// The variables `f` mentions, and those it quantifies existentially (its in-play literals).
fn formula_variables(f: &Formula, mentioned: &mut Vec<u32>, bound: &mut Vec<u32>) {
    match f {
        Formula::True | Formula::False => {}
        Formula::Literal(l) => {
            if let Literal::InPlay { variable } = l {
                bound.push(*variable);
            }
            mentioned.extend(l.variables());
        }
        Formula::And(parts) | Formula::Or(parts) => {
            parts.iter().for_each(|p| formula_variables(p, mentioned, bound))
        }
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
    /// Auxiliary axiom actions made while normalising the current action, with their schemas
    /// (action index still to set): added after it.
    pending: Vec<(NormalisedAction, Vec<Schema>)>,
    /// Auxiliary predicates made so far, for fresh names.
    aux_count: usize,
    /// Whether universal quantifiers become negated auxiliary predicates rather than being
    /// expanded over their objects (set for a precondition whose expansion's DNF is too large).
    universal_axioms: bool,
}

impl Normaliser<'_> {
    /// Normalises the goal: kept as literals when it is one conjunction of ground literals,
    /// else compiled into the goal action, whose precondition grounding handles like any ADL
    /// precondition.
    fn goal(&mut self, goal: &Condition) -> Result<(), Error> {
        self.variables.clear();
        let formula = self.nnf(goal, true, &mut Vec::new())?;
        // A goal too large to put in DNF goes to the goal action, whose precondition is split.
        let mut disjuncts = if dnf_size(&formula) <= MAX_DNF { dnf(&formula)? } else { vec![] };
        let needs_action = match disjuncts.as_slice() {
            [] => dnf_size(&formula) > MAX_DNF,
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
            self.action(&action, false)?;
            Goal::Compiled { action: index, predicate }
        } else {
            match disjuncts.pop() {
                Some(conj) => Goal::Literals(conj),
                None => Goal::Unsatisfiable,
            }
        };
        Ok(())
    }

    /// Normalises a derived predicate's rule as an axiom action: the head's variables are its
    /// parameters (typed as the predicate's declaration when the head leaves them untyped), the
    /// rule's condition its precondition, the head its one add effect.
    fn derived(&mut self, rule: &DerivedRule) -> Result<(), Error> {
        let parameters = crate::stratify::head_parameters(self.domain, rule);
        let head = Atom {
            predicate: rule.predicate.clone(),
            terms: parameters.iter().map(|p| Term::Variable(p.name.clone())).collect(),
            span: rule.span,
        };
        let action = Action {
            name: format!("=derived {}", rule.predicate),
            parameters,
            precondition: rule.condition.clone(),
            effect: vec![Effect::Add(head)],
            span: rule.span,
        };
        self.action(&action, true)
    }

    /// Normalises `action` into one schema per disjunct of its precondition; `axiom` for a
    /// derived predicate's rule.
    fn action(&mut self, action: &Action, axiom: bool) -> Result<(), Error> {
        let index = self.normalised.actions.len();
        self.variables.clear();
        let mut scope: Scope = Vec::new();
        for p in &action.parameters {
            let object_set = self.symbols.object_set(self.domain, &p.ty);
            scope.push((p.name.clone(), Argument::Variable(self.variables.len() as u32)));
            self.variables.push(Variable { object_set });
        }
        let num_params = action.parameters.len();
        let mut precondition = self.nnf(&action.precondition, true, &mut scope)?;
        if dnf_size(&precondition) > MAX_DNF {
            // As Fast Downward's translator: `forall x: c` becomes `not aux`, with the new
            // derived `aux <- exists x: not c` over the quantifier's free variables, instead of
            // one conjunct per object (whose disjunctions multiply).
            self.universal_axioms = true;
            let r = self.nnf(&action.precondition, true, &mut scope);
            self.universal_axioms = false;
            precondition = r?;
        }
        let precondition_dnf = self.small_dnf(precondition)?;

        let mut flat = Vec::new();
        let mut costs = Vec::new();
        self.flatten_effects(&action.effect, &mut scope, &[], &[], &mut flat, &mut costs, true)?;
        let mut effects = Vec::new();
        for item in flat {
            for conj in self.small_dnf(Formula::And(item.conditions))? {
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
            axiom,
        });
        for (aux, mut schemas) in std::mem::take(&mut self.pending) {
            let index = self.normalised.actions.len();
            for s in &mut schemas {
                s.action = index;
            }
            self.normalised.schemas.extend(schemas);
            self.normalised.actions.push(aux);
        }
        Ok(())
    }

    /// The DNF of `f`; when it would have more than [`MAX_DNF`] disjuncts, the DNF after
    /// splitting sub-formulas into auxiliary derived predicates ([`Normaliser::compact`]).
    fn small_dnf(&mut self, f: Formula) -> Result<Vec<Vec<Literal>>, Error> {
        if dnf_size(&f) <= MAX_DNF {
            return dnf(&f);
        }
        let f = self.compact(f)?;
        dnf(&f)
    }

    /// `f` with sub-formulas replaced by auxiliary derived atoms until its DNF has at most
    /// [`SPLIT_AT`] disjuncts: the largest conjuncts of a conjunction whose DNF would be too
    /// large, and a disjunction of too many disjuncts as a whole.
    fn compact(&mut self, f: Formula) -> Result<Formula, Error> {
        Ok(match f {
            Formula::And(parts) => {
                let mut parts =
                    parts.into_iter().map(|p| self.compact(p)).collect::<Result<Vec<_>, _>>()?;
                loop {
                    let product = parts.iter().map(dnf_size).fold(1usize, usize::saturating_mul);
                    if product <= SPLIT_AT {
                        break;
                    }
                    // The product passes SPLIT_AT, so the largest part has two or more disjuncts.
                    let Some(i) = (0..parts.len()).max_by_key(|&i| dnf_size(&parts[i])) else {
                        break;
                    };
                    let part = std::mem::replace(&mut parts[i], Formula::True);
                    parts[i] = self.auxiliary(part)?;
                }
                Formula::And(parts)
            }
            Formula::Or(parts) => {
                let parts =
                    parts.into_iter().map(|p| self.compact(p)).collect::<Result<Vec<_>, _>>()?;
                let sum = parts.iter().map(dnf_size).fold(0usize, usize::saturating_add);
                if sum > SPLIT_AT {
                    self.auxiliary(Formula::Or(parts))?
                } else {
                    Formula::Or(parts)
                }
            }
            other => other,
        })
    }

    /// A new auxiliary derived predicate defined by `body` (compacted), over the body's free
    /// variables (those it mentions but does not quantify), and its atom. Its rules are the
    /// disjuncts of the body's DNF, made an axiom action over the current action's variables.
    fn auxiliary(&mut self, body: Formula) -> Result<Formula, Error> {
        let mut mentioned = Vec::new();
        let mut bound = Vec::new();
        formula_variables(&body, &mut mentioned, &mut bound);
        mentioned.sort_unstable();
        mentioned.dedup();
        let free: Vec<u32> = mentioned.into_iter().filter(|v| !bound.contains(v)).collect();
        let name = format!("{AUX_PREFIX}{}", self.aux_count);
        self.aux_count += 1;
        let predicate = self.symbols.predicate(&name, free.len());
        self.symbols.fluent[predicate as usize] = true;
        let args: Vec<Argument> = free.iter().map(|&v| Argument::Variable(v)).collect();
        // A body too large for its DNF is compacted first (a disjunction's parts already are).
        let body = match body {
            Formula::Or(_) => body,
            f if dnf_size(&f) > SPLIT_AT => self.compact(f)?,
            f => f,
        };
        // A disjunction's rules are its disjuncts' (each small), so no DNF of the whole is built.
        let disjuncts = match body {
            Formula::Or(parts) => {
                let mut out = Vec::new();
                for p in &parts {
                    out.extend(dnf(p)?);
                }
                out
            }
            f => dnf(&f)?,
        };
        let effect = EffectRule {
            variables: Vec::new(),
            condition: Vec::new(),
            add: true,
            predicate,
            args: args.clone(),
        };
        let schemas = disjuncts
            .into_iter()
            .map(|conj| {
                let mut variables = free.clone();
                for l in &conj {
                    for v in l.variables() {
                        if !variables.contains(&v) {
                            variables.push(v);
                        }
                    }
                }
                Schema {
                    action: usize::MAX, // set when the action is added
                    variables,
                    num_params: free.len(),
                    precondition: conj,
                    effects: vec![effect.clone()],
                }
            })
            .collect();
        let aux = NormalisedAction {
            name: name.clone(),
            parameter_names: Vec::new(),
            variables: self.variables.clone(),
            costs: Vec::new(),
            axiom: true,
        };
        self.pending.push((aux, schemas));
        Ok(Formula::Literal(Literal::Atom { predicate, args, positive: true }))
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
                } else if self.universal_axioms && self.assignments(variables) > EXPAND_AT_MOST {
                    let mut parts = Vec::new();
                    let depth = scope.len();
                    for v in variables {
                        let variable = self.bind_new(v, scope);
                        parts.push(Formula::Literal(Literal::InPlay { variable }));
                    }
                    let r = self.nnf(condition, !positive, scope);
                    scope.truncate(depth);
                    parts.push(r?);
                    match self.auxiliary(Formula::And(parts))? {
                        Formula::Literal(Literal::Atom { predicate, args, .. }) => {
                            Formula::Literal(Literal::Atom { predicate, args, positive: false })
                        }
                        other => other,
                    }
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

    /// The number of assignments of objects to `variables` (saturating).
    fn assignments(&mut self, variables: &[TypedName]) -> usize {
        let mut n = 1usize;
        for v in variables {
            let set = self.symbols.object_set(self.domain, &v.ty);
            n = n.saturating_mul(self.symbols.object_sets[set as usize].members.len());
        }
        n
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
                    let mut c = self.nnf(condition, true, scope)?;
                    if dnf_size(&c) > SPLIT_AT {
                        // As for preconditions: large universals become negated axioms.
                        self.universal_axioms = true;
                        let r = self.nnf(condition, true, scope);
                        self.universal_axioms = false;
                        c = r?;
                    }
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
