//! Grounding: from a lifted domain and problem to a [`Task`].
//!
//! 1. Each action is normalised: its precondition to negation normal form, universal
//!    quantifiers expanded over the (typed) objects, existential ones turned into extra
//!    parameters, then to disjunctive normal form; each disjunct becomes its own *schema*
//!    (an operator variant). A goal that is not a conjunction of ground literals becomes one
//!    more such action, free, adding the fact that is then the goal. Effects are flattened into (forall variables, condition, literal)
//!    items, conditions likewise in DNF.
//! 2. Reachability as a Datalog fixpoint (as Fast Downward's translator does): an atom-at-a-time
//!    semi-naive evaluation where each newly reached atom triggers the rules it can match, joined
//!    against the atoms reached so far through argument indexes. Never the cross product of the
//!    objects: parameters are bound by the atoms of the precondition, and only parameters that
//!    occur in no positive atom range over their type. Negative conditions are relaxed away.
//! 3. Every reached schema binding becomes a ground operator. Static atoms (of predicates no
//!    action changes) are checked during the join and folded away; fluent atoms become facts.

use std::collections::{BTreeSet, HashMap, HashSet, VecDeque};
use std::time::{Duration, Instant};

use crate::ast::{
    Action, Atom, Condition, CostExpr, Domain, Effect, InitFact, Metric, Problem, Span, Term,
    TypeRef, TypedName,
};
use crate::error::Error;
use crate::task::{ConditionalEffect, FactId, GroundAtom, Literals, OpId, Operator, State, Task};

/// Disjunctive normal forms larger than this are refused rather than built.
const MAX_DNF: usize = 4096;

/// The artificial action and fact a goal that is not a conjunction of ground literals (`or`,
/// `exists`, `imply`, equality) is compiled into: the action's precondition is the goal, it
/// costs nothing and adds the fact, and the fact is the task's goal. `=` cannot start a PDDL
/// name, so neither can clash with the domain's; plans never show the action.
const GOAL_ACTION: &str = "=goal";
const GOAL_FACT: &str = "=goal-reached";

/// Figures of one grounding.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct GroundStats {
    /// Facts of the task (reachable atoms of predicates some action changes).
    pub facts: usize,
    /// Ground operators.
    pub operators: usize,
    /// Reachable atoms of all predicates, static and type atoms included.
    pub reachable_atoms: usize,
    /// Wall-clock time of grounding.
    pub time: Duration,
}

/// Grounds `problem` over `domain` into a STRIPS task.
pub fn ground(domain: &Domain, problem: &Problem) -> Result<(Task, GroundStats), Error> {
    let init: Vec<GroundAtom> = problem
        .init
        .iter()
        .filter_map(|f| match f {
            InitFact::Atom(a) => Some(GroundAtom {
                predicate: a.predicate.clone(),
                args: a.terms.iter().map(|t| t.name().to_owned()).collect(),
            }),
            InitFact::Value { .. } => None,
        })
        .collect();
    ground_with_init(domain, problem, &init)
}

/// Grounds `problem` over `domain` with `init` as its initial atoms instead of the problem's
/// `:init` (function values still come from the problem): replanning from observed facts when
/// the grounding of the original task does not cover them.
pub fn ground_with_init(
    domain: &Domain,
    problem: &Problem,
    init: &[GroundAtom],
) -> Result<(Task, GroundStats), Error> {
    let start = Instant::now();
    let mut g = Grounder::new(domain, problem)?;
    g.normalise_actions(domain, problem)?;
    g.load_init(init)?;
    g.fixpoint();
    let (task, reachable) = g.build_task(domain, problem)?;
    let stats = GroundStats {
        facts: task.num_facts(),
        operators: task.operators().len(),
        reachable_atoms: reachable,
        time: start.elapsed(),
    };
    Ok((task, stats))
}

fn unsupported(what: impl Into<String>) -> Error {
    Error::UnsupportedGrounding { what: what.into() }
}

/// A term after normalisation: a variable of the action or an object.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum T {
    Var(u32),
    Obj(u32),
}

/// A literal of a normalised condition.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum Lit {
    Atom {
        pred: u32,
        args: Vec<T>,
        positive: bool,
    },
    Eq {
        a: T,
        b: T,
        positive: bool,
    },
    /// The variable is in play (an existential variable: it must range over its type).
    Type {
        var: u32,
    },
}

/// A condition in negation normal form, quantifiers resolved.
#[derive(Debug, Clone)]
enum F {
    True,
    False,
    Lit(Lit),
    And(Vec<F>),
    Or(Vec<F>),
}

/// A flattened effect before its condition is put in DNF: (forall variables, conditions, add?,
/// predicate, arguments).
type EffectItem = (Vec<u32>, Vec<F>, bool, u32, Vec<T>);

/// A variable of an action: its name and type.
#[derive(Debug, Clone)]
struct VarInfo {
    ty: u32,
}

/// A set of objects: the objects of a type (or of an `either`).
#[derive(Debug, Clone)]
struct TypeSet {
    mask: Vec<bool>,
    list: Vec<u32>,
}

/// A normalised effect: for every binding of its own variables where the condition holds, the
/// literal.
#[derive(Debug, Clone)]
struct EffectRule {
    /// The effect's own variables (forall and existential ones of its condition).
    vars: Vec<u32>,
    condition: Vec<Lit>,
    add: bool,
    pred: u32,
    args: Vec<T>,
}

/// One disjunct of an action's precondition, with its effects.
#[derive(Debug, Clone)]
struct Schema {
    action: usize,
    /// The parameters, then the existential variables of this disjunct.
    vars: Vec<u32>,
    num_params: usize,
    pre: Vec<Lit>,
    effects: Vec<EffectRule>,
}

/// Per-action normalisation state.
#[derive(Debug, Default)]
struct ActionVars {
    vars: Vec<VarInfo>,
}

/// A positive atom of a rule body.
#[derive(Debug, Clone)]
struct BodyAtom {
    pred: u32,
    args: Vec<T>,
}

/// A Datalog rule: body atoms (joined), variables that must be bound (typed), filters (equality,
/// negative static atoms), head.
#[derive(Debug, Clone)]
struct Rule {
    body: Vec<BodyAtom>,
    vars: Vec<u32>,
    filters: Vec<Lit>,
    head_pred: u32,
    head_args: Vec<T>,
    /// Per trigger position: the order in which to join the other body atoms.
    orders: Vec<Vec<usize>>,
    /// The action whose variable table this rule uses.
    action: usize,
}

/// The atoms of one predicate reached so far, with argument indexes.
#[derive(Debug, Default)]
struct Relation {
    arity: usize,
    tuples: Vec<u32>,
    count: usize,
    index: HashMap<u64, Vec<u32>>,
}

impl Relation {
    fn tuple(&self, i: usize) -> &[u32] {
        &self.tuples[i * self.arity..(i + 1) * self.arity]
    }

    fn push(&mut self, args: &[u32]) {
        if self.count == 0 {
            self.arity = args.len();
        } else if args.len() != self.arity {
            return; // an atom of the wrong arity (refused by the semantic checks before)
        }
        let id = self.count as u32;
        self.tuples.extend_from_slice(args);
        for (pos, &v) in args.iter().enumerate() {
            self.index.entry(((pos as u64) << 32) | v as u64).or_default().push(id);
        }
        self.count += 1;
    }
}

#[derive(Debug)]
struct Grounder {
    objects: Vec<String>,
    object_index: HashMap<String, u32>,
    object_types: Vec<Vec<String>>,
    type_sets: Vec<TypeSet>,
    type_index: HashMap<Vec<String>, u32>,
    pred_names: Vec<String>,
    pred_index: HashMap<String, u32>,
    pred_arity: Vec<usize>,
    fluent: Vec<bool>,
    actions: Vec<ActionVars>,
    schemas: Vec<Schema>,
    costs: Vec<Vec<CostExpr>>,
    functions: HashMap<(String, Vec<u32>), u64>,
    rules: Vec<Rule>,
    /// Rules triggered by each predicate: (rule, body position).
    triggers: Vec<Vec<(usize, usize)>>,
    rels: Vec<Relation>,
    reached: Vec<HashSet<Vec<u32>>>,
    queue: VecDeque<(u32, Vec<u32>)>,
    /// The static atoms of the initial state, for negative static conditions.
    static_init: Vec<HashSet<Vec<u32>>>,
    /// Predicate id of each schema's "applicable" virtual atom.
    app_pred: Vec<u32>,
    action_names: Vec<String>,
    param_names: Vec<Vec<String>>,
    /// The fluent atoms of the initial state.
    init_fluent: HashSet<(u32, Vec<u32>)>,
    /// The artificial goal action's index and its fact's predicate, when the goal was compiled.
    goal_action: Option<(usize, u32)>,
}

impl Grounder {
    fn new(domain: &Domain, problem: &Problem) -> Result<Self, Error> {
        let mut g = Grounder {
            objects: Vec::new(),
            object_index: HashMap::new(),
            object_types: Vec::new(),
            type_sets: Vec::new(),
            type_index: HashMap::new(),
            pred_names: Vec::new(),
            pred_index: HashMap::new(),
            pred_arity: Vec::new(),
            fluent: Vec::new(),
            actions: Vec::new(),
            schemas: Vec::new(),
            costs: Vec::new(),
            functions: HashMap::new(),
            rules: Vec::new(),
            triggers: Vec::new(),
            rels: Vec::new(),
            reached: Vec::new(),
            queue: VecDeque::new(),
            static_init: Vec::new(),
            app_pred: Vec::new(),
            action_names: Vec::new(),
            param_names: Vec::new(),
            goal_action: None,
            init_fluent: HashSet::new(),
        };
        for o in domain.constants.iter().chain(&problem.objects) {
            let name = o.name.to_lowercase();
            match g.object_index.get(&name) {
                Some(&i) => {
                    // Declared twice (a constant repeated as an object): merge its types.
                    for t in o.ty.names() {
                        if !g.object_types[i as usize].contains(t) {
                            g.object_types[i as usize].push(t.clone());
                        }
                    }
                }
                None => {
                    g.object_index.insert(name.clone(), g.objects.len() as u32);
                    g.objects.push(name);
                    g.object_types.push(o.ty.names().to_vec());
                }
            }
        }
        for p in &domain.predicates {
            g.pred(&p.name, p.parameters.len());
        }
        for f in &problem.init {
            if let InitFact::Value { function, value } = f {
                let args = function
                    .terms
                    .iter()
                    .map(|t| g.object(t.name()))
                    .collect::<Result<Vec<_>, _>>()?;
                g.functions.insert((function.function.clone(), args), *value);
            }
        }
        Ok(g)
    }

    fn pred(&mut self, name: &str, arity: usize) -> u32 {
        if let Some(&p) = self.pred_index.get(name) {
            return p;
        }
        let id = self.pred_names.len() as u32;
        self.pred_index.insert(name.to_owned(), id);
        self.pred_names.push(name.to_owned());
        self.pred_arity.push(arity);
        self.fluent.push(false);
        id
    }

    fn object(&self, name: &str) -> Result<u32, Error> {
        self.object_index
            .get(&name.to_lowercase())
            .copied()
            .ok_or_else(|| Error::Grounding { message: format!("unknown object `{name}`") })
    }

    /// The id of the object set of `ty`.
    fn type_set(&mut self, domain: &Domain, ty: &TypeRef) -> u32 {
        let key: Vec<String> = ty.names().to_vec();
        if let Some(&t) = self.type_index.get(&key) {
            return t;
        }
        let mut mask = vec![false; self.objects.len()];
        let mut list = Vec::new();
        for (o, declared) in self.object_types.iter().enumerate() {
            let member = declared.iter().any(|d| key.iter().any(|sup| domain.is_subtype(d, sup)));
            if member {
                mask[o] = true;
                list.push(o as u32);
            }
        }
        let id = self.type_sets.len() as u32;
        self.type_sets.push(TypeSet { mask, list });
        self.type_index.insert(key, id);
        id
    }

    fn normalise_actions(&mut self, domain: &Domain, problem: &Problem) -> Result<(), Error> {
        // Fluent predicates: those some effect changes.
        fn mark(effects: &[Effect], out: &mut Vec<String>) {
            for e in effects {
                match e {
                    Effect::Add(a) | Effect::Delete(a) => out.push(a.predicate.clone()),
                    Effect::Forall { effects, .. } | Effect::When { effects, .. } => {
                        mark(effects, out)
                    }
                    Effect::IncreaseTotalCost(_) => {}
                }
            }
        }
        let mut changed = Vec::new();
        for a in &domain.actions {
            mark(&a.effect, &mut changed);
        }
        for name in changed {
            let p = self.pred(&name, 0);
            self.fluent[p as usize] = true;
        }
        for (ai, action) in domain.actions.iter().enumerate() {
            self.normalise_action(domain, ai, action)?;
        }
        if self.goal_needs_action(domain, &problem.goal)? {
            let pred = self.pred(GOAL_FACT, 0);
            self.fluent[pred as usize] = true;
            let action = Action {
                name: GOAL_ACTION.to_owned(),
                parameters: Vec::new(),
                precondition: problem.goal.clone(),
                effect: vec![Effect::Add(Atom {
                    predicate: GOAL_FACT.to_owned(),
                    terms: Vec::new(),
                    span: Span::UNKNOWN,
                })],
                span: Span::UNKNOWN,
            };
            let ai = domain.actions.len();
            self.normalise_action(domain, ai, &action)?;
            self.goal_action = Some((ai, pred));
        }
        Ok(())
    }

    /// Whether the goal is more than a conjunction of ground atoms and negated atoms (one
    /// disjunct without variables or equalities), so it goes through an artificial action whose
    /// precondition grounding handles like any ADL precondition.
    fn goal_needs_action(&mut self, domain: &Domain, goal: &Condition) -> Result<bool, Error> {
        let mut av = ActionVars::default();
        let f = self.nnf(domain, goal, true, &mut Vec::new(), &mut av)?;
        let disjuncts = dnf(&f)?;
        Ok(match disjuncts.as_slice() {
            [] => false, // false: unreachable
            [conj] => conj.iter().any(|l| match l {
                Lit::Atom { args, .. } => args.iter().any(|t| matches!(t, T::Var(_))),
                Lit::Eq { .. } | Lit::Type { .. } => true,
            }),
            _ => true,
        })
    }

    fn normalise_action(
        &mut self,
        domain: &Domain,
        ai: usize,
        action: &Action,
    ) -> Result<(), Error> {
        let mut av = ActionVars::default();
        let mut scope: Vec<(String, T)> = Vec::new();
        for p in &action.parameters {
            let ty = self.type_set(domain, &p.ty);
            scope.push((p.name.clone(), T::Var(av.vars.len() as u32)));
            av.vars.push(VarInfo { ty });
        }
        let num_params = action.parameters.len();
        let pre = self.nnf(domain, &action.precondition, true, &mut scope, &mut av)?;
        let pre_dnf = dnf(&pre)?;

        let mut items: Vec<EffectItem> = Vec::new();
        let mut costs = Vec::new();
        self.flatten_effects(
            domain,
            &action.effect,
            &mut scope,
            &mut av,
            &[],
            &[],
            &mut items,
            &mut costs,
            true,
        )?;
        let mut effects = Vec::new();
        for (vars, conds, add, pred, args) in items {
            let cond = F::And(conds);
            for conj in dnf(&cond)? {
                let mut evars = vars.clone();
                for l in &conj {
                    for v in lit_vars(l) {
                        if v as usize >= num_params && !evars.contains(&v) {
                            evars.push(v);
                        }
                    }
                }
                effects.push(EffectRule {
                    vars: evars,
                    condition: conj,
                    add,
                    pred,
                    args: args.clone(),
                });
            }
        }
        for conj in pre_dnf {
            let mut vars: Vec<u32> = (0..num_params as u32).collect();
            for l in &conj {
                for v in lit_vars(l) {
                    if !vars.contains(&v) {
                        vars.push(v);
                    }
                }
            }
            self.schemas.push(Schema {
                action: ai,
                vars,
                num_params,
                pre: conj,
                effects: effects.clone(),
            });
        }
        self.actions.push(av);
        self.costs.push(costs);
        self.action_names.push(action.name.to_lowercase());
        self.param_names.push(action.parameters.iter().map(|p| p.name.clone()).collect());
        Ok(())
    }

    /// Resolves a term under the current scope.
    fn term(&self, scope: &[(String, T)], t: &Term) -> Result<T, Error> {
        match t {
            Term::Variable(name) => {
                scope.iter().rev().find(|(n, _)| n == name).map(|(_, t)| *t).ok_or_else(|| {
                    Error::Grounding { message: format!("unbound variable `{name}`") }
                })
            }
            Term::Constant(name) => self.object(name).map(T::Obj),
        }
    }

    /// Negation normal form of `c` (negated when `!positive`), quantifiers resolved.
    fn nnf(
        &mut self,
        domain: &Domain,
        c: &Condition,
        positive: bool,
        scope: &mut Vec<(String, T)>,
        av: &mut ActionVars,
    ) -> Result<F, Error> {
        Ok(match c {
            Condition::True => {
                if positive {
                    F::True
                } else {
                    F::False
                }
            }
            Condition::And(cs) | Condition::Or(cs) => {
                let parts = cs
                    .iter()
                    .map(|c| self.nnf(domain, c, positive, scope, av))
                    .collect::<Result<Vec<_>, _>>()?;
                if matches!(c, Condition::And(_)) == positive {
                    F::And(parts)
                } else {
                    F::Or(parts)
                }
            }
            Condition::Not(inner) => self.nnf(domain, inner, !positive, scope, av)?,
            Condition::Imply(a, b) => {
                // a -> b  ==  (not a) or b
                let na = self.nnf(domain, a, !positive, scope, av)?;
                let b = self.nnf(domain, b, positive, scope, av)?;
                if positive { F::Or(vec![na, b]) } else { F::And(vec![na, b]) }
            }
            Condition::Exists { variables, condition }
            | Condition::Forall { variables, condition } => {
                let existential = matches!(c, Condition::Exists { .. }) == positive;
                if existential {
                    let mut parts = Vec::new();
                    let depth = scope.len();
                    for v in variables {
                        let ty = self.type_set(domain, &v.ty);
                        let id = av.vars.len() as u32;
                        av.vars.push(VarInfo { ty });
                        scope.push((v.name.clone(), T::Var(id)));
                        parts.push(F::Lit(Lit::Type { var: id }));
                    }
                    parts.push(self.nnf(domain, condition, positive, scope, av)?);
                    scope.truncate(depth);
                    F::And(parts)
                } else {
                    // Universal: one conjunct per assignment of objects to the variables.
                    let mut parts = Vec::new();
                    self.expand(domain, variables, 0, condition, positive, scope, av, &mut parts)?;
                    F::And(parts)
                }
            }
            Condition::Atom(a) => {
                let args =
                    a.terms.iter().map(|t| self.term(scope, t)).collect::<Result<Vec<_>, _>>()?;
                let pred = self.pred(&a.predicate, args.len());
                F::Lit(Lit::Atom { pred, args, positive })
            }
            Condition::Equals { left, right, .. } => {
                let a = self.term(scope, left)?;
                let b = self.term(scope, right)?;
                match (a, b) {
                    (T::Obj(x), T::Obj(y)) => {
                        if (x == y) == positive {
                            F::True
                        } else {
                            F::False
                        }
                    }
                    _ if a == b => {
                        if positive {
                            F::True
                        } else {
                            F::False
                        }
                    }
                    _ => F::Lit(Lit::Eq { a, b, positive }),
                }
            }
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn expand(
        &mut self,
        domain: &Domain,
        variables: &[TypedName],
        i: usize,
        condition: &Condition,
        positive: bool,
        scope: &mut Vec<(String, T)>,
        av: &mut ActionVars,
        out: &mut Vec<F>,
    ) -> Result<(), Error> {
        if i == variables.len() {
            out.push(self.nnf(domain, condition, positive, scope, av)?);
            if out.len() > MAX_DNF * 16 {
                return Err(unsupported(format!(
                    "a universal quantifier expands to more than {} conditions",
                    MAX_DNF * 16
                )));
            }
            return Ok(());
        }
        let ty = self.type_set(domain, &variables[i].ty);
        let objects = self.type_sets[ty as usize].list.clone();
        for o in objects {
            scope.push((variables[i].name.clone(), T::Obj(o)));
            let r = self.expand(domain, variables, i + 1, condition, positive, scope, av, out);
            scope.pop();
            r?;
        }
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn flatten_effects(
        &mut self,
        domain: &Domain,
        effects: &[Effect],
        scope: &mut Vec<(String, T)>,
        av: &mut ActionVars,
        vars: &[u32],
        conds: &[F],
        out: &mut Vec<EffectItem>,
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
                    let pred = self.pred(&a.predicate, args.len());
                    out.push((
                        vars.to_vec(),
                        conds.to_vec(),
                        matches!(e, Effect::Add(_)),
                        pred,
                        args,
                    ));
                }
                Effect::Forall { variables, effects } => {
                    let depth = scope.len();
                    let mut vs = vars.to_vec();
                    for v in variables {
                        let ty = self.type_set(domain, &v.ty);
                        let id = av.vars.len() as u32;
                        av.vars.push(VarInfo { ty });
                        scope.push((v.name.clone(), T::Var(id)));
                        vs.push(id);
                    }
                    let r = self
                        .flatten_effects(domain, effects, scope, av, &vs, conds, out, costs, false);
                    scope.truncate(depth);
                    r?;
                }
                Effect::When { condition, effects } => {
                    let c = self.nnf(domain, condition, true, scope, av)?;
                    let mut cs = conds.to_vec();
                    cs.push(c);
                    self.flatten_effects(domain, effects, scope, av, vars, &cs, out, costs, false)?;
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

    /// Builds the Datalog rules and queues the initial atoms.
    fn load_init(&mut self, init: &[GroundAtom]) -> Result<(), Error> {
        // Virtual "applicable" predicates, one per schema.
        for k in 0..self.schemas.len() {
            let name = format!("\u{0}app{k}");
            let arity = self.schemas[k].vars.len();
            let p = self.pred(&name, arity);
            self.fluent[p as usize] = true;
            self.app_pred.push(p);
        }
        for k in 0..self.schemas.len() {
            let s = self.schemas[k].clone();
            let (body, filters) = split_lits(&s.pre);
            let app_args: Vec<T> = s.vars.iter().map(|&v| T::Var(v)).collect();
            self.add_rule(Rule {
                body,
                vars: s.vars.clone(),
                filters,
                head_pred: self.app_pred[k],
                head_args: app_args.clone(),
                orders: Vec::new(),
                action: s.action,
            });
            for e in &s.effects {
                if !e.add {
                    continue;
                }
                let (mut body, filters) = split_lits(&e.condition);
                body.insert(0, BodyAtom { pred: self.app_pred[k], args: app_args.clone() });
                let mut vars = s.vars.clone();
                vars.extend(e.vars.iter().copied().filter(|v| !s.vars.contains(v)));
                self.add_rule(Rule {
                    body,
                    vars,
                    filters,
                    head_pred: e.pred,
                    head_args: e.args.clone(),
                    orders: Vec::new(),
                    action: s.action,
                });
            }
        }
        let np = self.pred_names.len();
        self.rels = (0..np)
            .map(|p| Relation { arity: self.pred_arity[p], ..Relation::default() })
            .collect();
        self.reached = vec![HashSet::new(); np];
        self.static_init = vec![HashSet::new(); np];
        self.triggers = vec![Vec::new(); np];
        for (ri, r) in self.rules.iter().enumerate() {
            for (pos, b) in r.body.iter().enumerate() {
                self.triggers[b.pred as usize].push((ri, pos));
            }
        }
        for a in init {
            let Some(&p) = self.pred_index.get(&a.predicate) else {
                // A predicate no action mentions: it can only matter for the goal, which is
                // checked against the initial atoms directly.
                let p = self.pred(&a.predicate, a.args.len());
                self.rels.push(Relation { arity: a.args.len(), ..Relation::default() });
                self.reached.push(HashSet::new());
                self.static_init.push(HashSet::new());
                self.triggers.push(Vec::new());
                let args = a.args.iter().map(|n| self.object(n)).collect::<Result<Vec<_>, _>>()?;
                self.static_init[p as usize].insert(args.clone());
                self.enqueue(p, args);
                continue;
            };
            let args = a.args.iter().map(|n| self.object(n)).collect::<Result<Vec<_>, _>>()?;
            if self.rels[p as usize].arity != args.len() && self.rels[p as usize].count == 0 {
                self.rels[p as usize].arity = args.len();
            }
            if self.fluent[p as usize] {
                self.init_fluent.insert((p, args.clone()));
            } else {
                self.static_init[p as usize].insert(args.clone());
            }
            self.enqueue(p, args);
        }
        // Rules without body atoms fire once, over the types of their variables.
        for ri in 0..self.rules.len() {
            if self.rules[ri].body.is_empty() {
                let mut binding = vec![u32::MAX; self.actions[self.rules[ri].action].vars.len()];
                let mut heads = Vec::new();
                self.join(ri, &[], 0, &mut binding, &mut |b| heads.push(b.to_vec()));
                for b in heads {
                    self.fire(ri, &b);
                }
            }
        }
        Ok(())
    }

    fn add_rule(&mut self, mut rule: Rule) {
        // Join orders: after the trigger, greedily the atom with the most bound variables.
        let n = rule.body.len();
        for trigger in 0..n {
            let mut bound: HashSet<u32> = vars_of(&rule.body[trigger].args).collect();
            let mut left: Vec<usize> = (0..n).filter(|&i| i != trigger).collect();
            let mut order = Vec::new();
            while !left.is_empty() {
                let (best, _) = left
                    .iter()
                    .enumerate()
                    .map(|(j, &i)| {
                        let args = &rule.body[i].args;
                        let nb = args
                            .iter()
                            .filter(|t| match t {
                                T::Obj(_) => true,
                                T::Var(v) => bound.contains(v),
                            })
                            .count();
                        let free = args.len() - nb;
                        (j, (nb == 0 && !args.is_empty(), free, usize::MAX - nb))
                    })
                    .min_by_key(|&(_, key)| key)
                    .unwrap_or((0, (false, 0, 0)));
                let i = left.remove(best);
                bound.extend(vars_of(&rule.body[i].args));
                order.push(i);
            }
            rule.orders.push(order);
        }
        self.rules.push(rule);
    }

    fn enqueue(&mut self, p: u32, args: Vec<u32>) {
        if self.reached[p as usize].insert(args.clone()) {
            self.queue.push_back((p, args));
        }
    }

    fn fire(&mut self, ri: usize, binding: &[u32]) {
        let r = &self.rules[ri];
        let args: Vec<u32> = r
            .head_args
            .iter()
            .map(|t| match *t {
                T::Obj(o) => o,
                T::Var(v) => binding[v as usize],
            })
            .collect();
        let p = r.head_pred;
        self.enqueue(p, args);
    }

    fn fixpoint(&mut self) {
        let mut heads: Vec<(usize, Vec<u32>)> = Vec::new();
        while let Some((p, args)) = self.queue.pop_front() {
            self.rels[p as usize].push(&args);
            let triggers = std::mem::take(&mut self.triggers[p as usize]);
            for &(ri, pos) in &triggers {
                let nvars = self.actions[self.rules[ri].action].vars.len();
                let mut binding = vec![u32::MAX; nvars];
                if !self.unify(ri, &self.rules[ri].body[pos].args, &args, &mut binding) {
                    continue;
                }
                let order = self.rules[ri].orders[pos].clone();
                self.join(ri, &order, 0, &mut binding, &mut |b| heads.push((ri, b.to_vec())));
            }
            self.triggers[p as usize] = triggers;
            for (ri, b) in heads.drain(..) {
                self.fire(ri, &b);
            }
        }
    }

    /// Binds the atom pattern `pattern` of a body atom of rule `ri` to the tuple `args`.
    fn unify(&self, ri: usize, pattern: &[T], args: &[u32], binding: &mut [u32]) -> bool {
        self.unify_action(self.rules[ri].action, pattern, args, binding)
    }

    /// Joins the body atoms `order[step..]` of rule `ri` against the reached atoms, then binds
    /// the remaining variables over their types, checks the filters and calls `out`.
    fn join(
        &self,
        ri: usize,
        order: &[usize],
        step: usize,
        binding: &mut Vec<u32>,
        out: &mut dyn FnMut(&[u32]),
    ) {
        let rule = &self.rules[ri];
        if step == order.len() {
            self.bind_rest(ri, 0, binding, out);
            return;
        }
        let atom = &rule.body[order[step]];
        let rel = &self.rels[atom.pred as usize];
        let fresh = unbound_mask(&atom.args, binding);
        // Use the index of the first bound argument, if any.
        let key = atom.args.iter().enumerate().find_map(|(pos, t)| match *t {
            T::Obj(o) => Some(((pos as u64) << 32) | o as u64),
            T::Var(v) if binding[v as usize] != u32::MAX => {
                Some(((pos as u64) << 32) | binding[v as usize] as u64)
            }
            _ => None,
        });
        match key {
            Some(k) => {
                let Some(ids) = rel.index.get(&k) else { return };
                for &id in ids {
                    if self.unify(ri, &atom.args, rel.tuple(id as usize), binding) {
                        self.join(ri, order, step + 1, binding, out);
                    }
                    reset(&atom.args, fresh, binding);
                }
            }
            None => {
                for id in 0..rel.count {
                    if self.unify(ri, &atom.args, rel.tuple(id), binding) {
                        self.join(ri, order, step + 1, binding, out);
                    }
                    reset(&atom.args, fresh, binding);
                }
            }
        }
    }

    fn bind_rest(&self, ri: usize, i: usize, binding: &mut Vec<u32>, out: &mut dyn FnMut(&[u32])) {
        let rule = &self.rules[ri];
        let Some(pos) = rule.vars[i..].iter().position(|&v| binding[v as usize] == u32::MAX) else {
            if self.filters_hold(&rule.filters, binding) {
                out(binding);
            }
            return;
        };
        let v = rule.vars[i + pos];
        let ty = self.actions[rule.action].vars[v as usize].ty;
        for &o in &self.type_sets[ty as usize].list {
            binding[v as usize] = o;
            self.bind_rest(ri, i + pos + 1, binding, out);
        }
        binding[v as usize] = u32::MAX;
    }

    fn filters_hold(&self, filters: &[Lit], binding: &[u32]) -> bool {
        let val = |t: &T| match *t {
            T::Obj(o) => o,
            T::Var(v) => binding[v as usize],
        };
        filters.iter().all(|f| match f {
            Lit::Eq { a, b, positive } => (val(a) == val(b)) == *positive,
            Lit::Atom { pred, args, positive: false } if !self.fluent[*pred as usize] => {
                let args: Vec<u32> = args.iter().map(val).collect();
                !self.static_init[*pred as usize].contains(&args)
            }
            _ => true,
        })
    }

    fn build_task(&mut self, domain: &Domain, problem: &Problem) -> Result<(Task, usize), Error> {
        let reachable: usize = self
            .rels
            .iter()
            .enumerate()
            .filter(|(p, _)| !self.pred_names[*p].starts_with('\u{0}'))
            .map(|(_, r)| r.count)
            .sum();
        // Facts: reached atoms of fluent predicates, sorted by predicate name then objects.
        let mut fact_keys: Vec<(u32, Vec<u32>)> = Vec::new();
        for p in 0..self.pred_names.len() {
            if self.fluent[p] && !self.pred_names[p].starts_with('\u{0}') {
                let r = &self.rels[p];
                for i in 0..r.count {
                    fact_keys.push((p as u32, r.tuple(i).to_vec()));
                }
            }
        }
        fact_keys.sort_by(|a, b| {
            self.pred_names[a.0 as usize].cmp(&self.pred_names[b.0 as usize]).then_with(|| {
                let an: Vec<&str> =
                    a.1.iter().map(|&o| self.objects[o as usize].as_str()).collect();
                let bn: Vec<&str> =
                    b.1.iter().map(|&o| self.objects[o as usize].as_str()).collect();
                an.cmp(&bn)
            })
        });
        let fact_of: HashMap<(u32, Vec<u32>), FactId> =
            fact_keys.iter().enumerate().map(|(i, k)| (k.clone(), FactId(i as u32))).collect();
        let facts: Vec<GroundAtom> = fact_keys
            .iter()
            .map(|(p, args)| GroundAtom {
                predicate: self.pred_names[*p as usize].clone(),
                args: args.iter().map(|&o| self.objects[o as usize].clone()).collect(),
            })
            .collect();

        let use_costs = problem.metric == Some(Metric::MinimizeTotalCost);
        let mut operators: Vec<Operator> = Vec::new();
        let mut goal_ops: Vec<OpId> = Vec::new();
        let mut seen: HashSet<Operator> = HashSet::new();
        for k in 0..self.schemas.len() {
            let p = self.app_pred[k] as usize;
            let is_goal = self.goal_action.is_some_and(|(a, _)| a == self.schemas[k].action);
            let mut bindings: Vec<Vec<u32>> =
                (0..self.rels[p].count).map(|i| self.rels[p].tuple(i).to_vec()).collect();
            bindings.sort();
            for tuple in bindings {
                if let Some(mut op) = self.instantiate(domain, k, &tuple, &fact_of, use_costs)? {
                    if is_goal {
                        // Reaching the goal is free; the arguments were existential variables.
                        op.cost = 0;
                        op.args.clear();
                    }
                    if seen.insert(op.clone()) {
                        if is_goal {
                            goal_ops.push(OpId(operators.len() as u32));
                        }
                        operators.push(op);
                    }
                }
            }
        }
        // Stable order: by action declaration, then arguments (the schema loop already is).
        let mut init = State::empty(facts.len());
        let mut static_atoms = BTreeSet::new();
        for p in 0..self.pred_names.len() {
            if self.pred_names[p].starts_with('\u{0}') {
                continue;
            }
            for args in self.static_init[p].iter() {
                static_atoms.insert(GroundAtom {
                    predicate: self.pred_names[p].clone(),
                    args: args.iter().map(|&o| self.objects[o as usize].clone()).collect(),
                });
            }
        }
        // Initial fluent facts: every reached fluent atom that was queued from the init is in the
        // relation; take them from the init list of the problem as given to `load_init`.
        for (key, &f) in &fact_of {
            if self.init_fluent_contains(key) {
                init.set(f, true);
            }
        }

        // The goal: the artificial goal fact, or the ground conjunction itself.
        let (goal, goal_unreachable) = if let Some((_, pred)) = self.goal_action {
            let reached = Lit::Atom { pred, args: Vec::new(), positive: true };
            self.ground_goal(&[reached], &fact_of)?
        } else {
            let mut av = ActionVars::default();
            let mut scope = Vec::new();
            let goal_f = self.nnf(domain, &problem.goal, true, &mut scope, &mut av)?;
            match dnf(&goal_f)?.as_slice() {
                [] => (Literals::default(), true),
                [conj] => self.ground_goal(conj, &fact_of)?,
                _ => return Err(unsupported("a goal that is not one conjunction")),
            }
        };
        let unit_cost = operators
            .iter()
            .enumerate()
            .all(|(i, o)| o.cost == 1 || goal_ops.binary_search(&OpId(i as u32)).is_ok());
        let mut task =
            Task::new(facts, operators, init, goal, static_atoms, unit_cost, goal_unreachable);
        task.goal_ops = goal_ops;
        Ok((task, reachable))
    }

    fn init_fluent_contains(&self, key: &(u32, Vec<u32>)) -> bool {
        self.init_fluent.contains(key)
    }

    fn ground_goal(
        &self,
        conj: &[Lit],
        fact_of: &HashMap<(u32, Vec<u32>), FactId>,
    ) -> Result<(Literals, bool), Error> {
        let mut goal = Literals::default();
        let mut unreachable = false;
        for l in conj {
            match l {
                Lit::Atom { pred, args, positive } => {
                    let args: Vec<u32> = args
                        .iter()
                        .map(|t| match t {
                            T::Obj(o) => Ok(*o),
                            // Not reached: such goals are compiled into the goal action.
                            T::Var(_) => Err(unsupported("a goal literal with a variable")),
                        })
                        .collect::<Result<_, _>>()?;
                    let p = *pred as usize;
                    if self.fluent[p] {
                        match (fact_of.get(&(*pred, args)), positive) {
                            (Some(&f), true) => goal.pos.push(f),
                            (Some(&f), false) => goal.neg.push(f),
                            (None, true) => unreachable = true,
                            (None, false) => {}
                        }
                    } else if self.static_init.get(p).is_some_and(|s| s.contains(&args))
                        != *positive
                    {
                        unreachable = true;
                    }
                }
                Lit::Eq { .. } | Lit::Type { .. } => {
                    // Not reached: such goals are compiled into the goal action.
                    return Err(unsupported("an equality or quantified variable in a goal"));
                }
            }
        }
        goal.pos.sort_unstable();
        goal.pos.dedup();
        goal.neg.sort_unstable();
        goal.neg.dedup();
        if goal.pos.iter().any(|f| goal.neg.contains(f)) {
            unreachable = true;
        }
        Ok((goal, unreachable))
    }

    /// The ground operator of schema `k` bound to `tuple` (its variables' objects).
    fn instantiate(
        &self,
        _domain: &Domain,
        k: usize,
        tuple: &[u32],
        fact_of: &HashMap<(u32, Vec<u32>), FactId>,
        use_costs: bool,
    ) -> Result<Option<Operator>, Error> {
        let s = &self.schemas[k];
        let nvars = self.actions[s.action].vars.len();
        let mut binding = vec![u32::MAX; nvars];
        for (&v, &o) in s.vars.iter().zip(tuple) {
            binding[v as usize] = o;
        }
        let val = |t: &T, b: &[u32]| match *t {
            T::Obj(o) => o,
            T::Var(v) => b[v as usize],
        };
        let mut pre = Literals::default();
        for l in &s.pre {
            if let Lit::Atom { pred, args, positive } = l
                && self.fluent[*pred as usize]
            {
                let key = (*pred, args.iter().map(|t| val(t, &binding)).collect::<Vec<_>>());
                match (fact_of.get(&key), positive) {
                    (Some(&f), true) => pre.pos.push(f),
                    (Some(&f), false) => pre.neg.push(f),
                    (None, true) => return Ok(None),
                    (None, false) => {}
                }
            }
        }
        pre.pos.sort_unstable();
        pre.pos.dedup();
        pre.neg.sort_unstable();
        pre.neg.dedup();
        if pre.pos.iter().any(|f| pre.neg.contains(f)) {
            return Ok(None);
        }
        let mut add = Vec::new();
        let mut del = Vec::new();
        let mut conditional: Vec<ConditionalEffect> = Vec::new();
        for e in &s.effects {
            // Bind the effect's own variables: join its positive condition atoms, then types.
            let (body, filters) = split_lits(&e.condition);
            let mut results: Vec<Vec<u32>> = Vec::new();
            self.effect_bindings(
                s.action,
                &body,
                &filters,
                &e.vars,
                &mut binding.clone(),
                &mut results,
            );
            for b in results {
                let mut cond = Literals::default();
                let mut possible = true;
                for l in &e.condition {
                    if let Lit::Atom { pred, args, positive } = l
                        && self.fluent[*pred as usize]
                    {
                        let key = (*pred, args.iter().map(|t| val(t, &b)).collect::<Vec<_>>());
                        match (fact_of.get(&key), positive) {
                            (Some(&f), true) => cond.pos.push(f),
                            (Some(&f), false) => cond.neg.push(f),
                            (None, true) => possible = false,
                            (None, false) => {}
                        }
                    }
                }
                if !possible {
                    continue;
                }
                cond.pos.sort_unstable();
                cond.pos.dedup();
                cond.neg.sort_unstable();
                cond.neg.dedup();
                // Conditions implied by the precondition are dropped; contradicted ones never fire.
                cond.pos.retain(|f| !pre.pos.contains(f));
                cond.neg.retain(|f| !pre.neg.contains(f));
                if cond.pos.iter().any(|f| pre.neg.contains(f) || cond.neg.contains(f))
                    || cond.neg.iter().any(|f| pre.pos.contains(f))
                {
                    continue;
                }
                let key = (e.pred, e.args.iter().map(|t| val(t, &b)).collect::<Vec<_>>());
                let Some(&fact) = fact_of.get(&key) else {
                    continue; // deleting an atom that is never true
                };
                let (a, d) = if cond.is_empty() {
                    (&mut add, &mut del)
                } else {
                    let i = match conditional.iter().position(|c| c.condition == cond) {
                        Some(i) => i,
                        None => {
                            conditional
                                .push(ConditionalEffect { condition: cond, ..Default::default() });
                            conditional.len() - 1
                        }
                    };
                    let c = &mut conditional[i];
                    (&mut c.add, &mut c.del)
                };
                if e.add {
                    a.push(fact);
                } else {
                    d.push(fact);
                }
            }
        }
        add.sort_unstable();
        add.dedup();
        del.sort_unstable();
        del.dedup();
        del.retain(|f| !add.contains(f));
        for c in &mut conditional {
            c.add.sort_unstable();
            c.add.dedup();
            c.del.sort_unstable();
            c.del.dedup();
        }
        conditional.retain(|c| !(c.add.is_empty() && c.del.is_empty()));
        if add.is_empty() && del.is_empty() && conditional.is_empty() {
            return Ok(None);
        }
        let mut cost = 1;
        if use_costs {
            cost = 0;
            for c in &self.costs[s.action] {
                cost += match c {
                    CostExpr::Number(n) => *n,
                    CostExpr::Function(ft) => {
                        let mut args = Vec::new();
                        for t in &ft.terms {
                            args.push(match t {
                                Term::Constant(n) => self.object(n)?,
                                Term::Variable(name) => {
                                    let i = self.schema_param(s, name);
                                    match i {
                                        Some(i) => tuple[i],
                                        None => {
                                            return Err(Error::Grounding {
                                                message: format!(
                                                    "cost term {ft} uses `{name}`, which is not a parameter"
                                                ),
                                            });
                                        }
                                    }
                                }
                            });
                        }
                        let names: Vec<&str> =
                            args.iter().map(|&o| self.objects[o as usize].as_str()).collect();
                        *self.functions.get(&(ft.function.clone(), args.clone())).ok_or_else(|| {
                            Error::Grounding {
                                message: format!(
                                    "the cost ({} {}) of action {} has no value in the problem's :init",
                                    ft.function,
                                    names.join(" "),
                                    self.action_name(s.action)
                                ),
                            }
                        })?
                    }
                };
            }
        }
        Ok(Some(Operator {
            name: self.action_name(s.action).to_owned(),
            args: tuple[..s.num_params].iter().map(|&o| self.objects[o as usize].clone()).collect(),
            pre,
            add,
            del,
            conditional,
            cost,
        }))
    }

    fn schema_param(&self, s: &Schema, name: &str) -> Option<usize> {
        self.param_names[s.action].iter().position(|n| n == name)
    }

    fn action_name(&self, a: usize) -> &str {
        &self.action_names[a]
    }

    fn effect_bindings(
        &self,
        action: usize,
        body: &[BodyAtom],
        filters: &[Lit],
        vars: &[u32],
        binding: &mut Vec<u32>,
        out: &mut Vec<Vec<u32>>,
    ) {
        if let Some((first, rest)) = body.split_first() {
            let rel = &self.rels[first.pred as usize];
            let fresh = unbound_mask(&first.args, binding);
            for id in 0..rel.count {
                if self.unify_action(action, &first.args, rel.tuple(id), binding) {
                    self.effect_bindings(action, rest, filters, vars, binding, out);
                }
                reset(&first.args, fresh, binding);
            }
            return;
        }
        match vars.iter().position(|&v| binding[v as usize] == u32::MAX) {
            Some(i) => {
                let v = vars[i];
                let ty = self.actions[action].vars[v as usize].ty;
                for &o in &self.type_sets[ty as usize].list {
                    binding[v as usize] = o;
                    self.effect_bindings(action, body, filters, vars, binding, out);
                }
                binding[v as usize] = u32::MAX;
            }
            None => {
                if self.filters_hold(filters, binding) {
                    out.push(binding.clone());
                }
            }
        }
    }

    /// Binds the atom pattern `pattern` (over the variables of `action`) to the tuple `args`;
    /// false when they do not match (or a variable's type excludes the object).
    fn unify_action(
        &self,
        action: usize,
        pattern: &[T],
        args: &[u32],
        binding: &mut [u32],
    ) -> bool {
        if pattern.len() != args.len() {
            return false;
        }
        let vars = &self.actions[action].vars;
        for (t, &o) in pattern.iter().zip(args) {
            match *t {
                T::Obj(c) if c != o => return false,
                T::Obj(_) => {}
                T::Var(v) => {
                    let b = &mut binding[v as usize];
                    if *b == u32::MAX {
                        if !self.type_sets[vars[v as usize].ty as usize].mask[o as usize] {
                            return false;
                        }
                        *b = o;
                    } else if *b != o {
                        return false;
                    }
                }
            }
        }
        true
    }
}

/// Bit i set when argument i is a variable unbound in `binding` (arities stay far below 64).
fn unbound_mask(args: &[T], binding: &[u32]) -> u64 {
    let mut mask = 0u64;
    for (i, t) in args.iter().enumerate().take(64) {
        if let T::Var(v) = t
            && binding[*v as usize] == u32::MAX
        {
            mask |= 1 << i;
        }
    }
    mask
}

/// Unbinds the variables of `mask` (undoing a failed or finished unification).
fn reset(args: &[T], mask: u64, binding: &mut [u32]) {
    for (i, t) in args.iter().enumerate().take(64) {
        if mask >> i & 1 == 1
            && let T::Var(v) = t
        {
            binding[*v as usize] = u32::MAX;
        }
    }
}

fn vars_of(args: &[T]) -> impl Iterator<Item = u32> + '_ {
    args.iter().filter_map(|t| match t {
        T::Var(v) => Some(*v),
        T::Obj(_) => None,
    })
}

fn lit_vars(l: &Lit) -> Vec<u32> {
    match l {
        Lit::Atom { args, .. } => vars_of(args).collect(),
        Lit::Eq { a, b, .. } => vars_of(&[*a, *b]).collect(),
        Lit::Type { var } => vec![*var],
    }
}

/// Positive atoms (joined) and the rest (filters) of a conjunction.
fn split_lits(lits: &[Lit]) -> (Vec<BodyAtom>, Vec<Lit>) {
    let mut body = Vec::new();
    let mut filters = Vec::new();
    for l in lits {
        match l {
            Lit::Atom { pred, args, positive: true } => {
                body.push(BodyAtom { pred: *pred, args: args.clone() })
            }
            Lit::Type { .. } => {}
            other => filters.push(other.clone()),
        }
    }
    (body, filters)
}

/// Disjunctive normal form: a list of conjunctions (empty list: false).
fn dnf(f: &F) -> Result<Vec<Vec<Lit>>, Error> {
    let out = match f {
        F::True => vec![Vec::new()],
        F::False => Vec::new(),
        F::Lit(l) => vec![vec![l.clone()]],
        F::Or(parts) => {
            let mut out = Vec::new();
            for p in parts {
                out.extend(dnf(p)?);
                if out.len() > MAX_DNF {
                    return Err(too_large());
                }
            }
            out
        }
        F::And(parts) => {
            let mut acc: Vec<Vec<Lit>> = vec![Vec::new()];
            for p in parts {
                let d = dnf(p)?;
                let mut next = Vec::with_capacity(acc.len() * d.len());
                for a in &acc {
                    for b in &d {
                        let mut c = a.clone();
                        c.extend(b.iter().cloned());
                        next.push(c);
                    }
                }
                if next.len() > MAX_DNF {
                    return Err(too_large());
                }
                acc = next;
                if acc.is_empty() {
                    break;
                }
            }
            acc
        }
    };
    // Drop contradictory conjunctions (p and not p) and repeated literals.
    Ok(out
        .into_iter()
        .filter_map(|mut c| {
            let mut seen = HashSet::new();
            c.retain(|l| seen.insert(l.clone()));
            let contradictory = c.iter().any(|l| match l {
                Lit::Atom { pred, args, positive } => {
                    c.contains(&Lit::Atom { pred: *pred, args: args.clone(), positive: !positive })
                }
                _ => false,
            });
            (!contradictory).then_some(c)
        })
        .collect())
}

fn too_large() -> Error {
    unsupported(format!(
        "a condition whose disjunctive normal form has more than {MAX_DNF} disjuncts"
    ))
}
