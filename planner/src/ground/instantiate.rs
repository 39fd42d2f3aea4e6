//! Instantiation, the last stage of grounding (Fast Downward's `instantiate.py`): the reached
//! fluent atoms become the task's facts, every reached binding of a schema a ground operator
//! (static atoms checked and folded away, conditions implied by the precondition dropped,
//! duplicates removed), and the goal a conjunction of facts.

use std::collections::{BTreeSet, HashMap, HashSet};
use std::ops::ControlFlow;

use super::binding::{BodyAtom, UNBOUND, filters_hold, reset, split_literals, unbound_mask, unify};
use super::formula::{Argument, Literal};
use super::normalise::{Goal, Normalised, Schema};
use super::reachability::Reachability;
use super::symbols::Symbols;
use super::unsupported;
use crate::ast::{CostExpr, Metric, Problem, Term};
use crate::error::Error;
use crate::limits::{LimitChecker, LimitHit};
use crate::task::{
    Axiom, ConditionalEffect, FactId, GroundAtom, Literals, OpId, Operator, State, Task,
};

/// The fact id of each fluent atom (predicate, object ids).
type FactIds = HashMap<(u32, Vec<u32>), FactId>;

/// Estimated bytes of an operator while grounding: the operator and its copy in the set that
/// removes duplicates, with their strings and fact lists.
fn operator_bytes(op: &Operator) -> u64 {
    const BLOCK: usize = 16; // allocator overhead per heap block
    let strings: usize = op.args.iter().map(|a| a.len() + BLOCK).sum::<usize>() + op.name.len();
    let lists = op.pre.pos.len() + op.pre.neg.len() + op.add.len() + op.del.len();
    let conditional: usize = op
        .conditional
        .iter()
        .map(|c| {
            std::mem::size_of::<ConditionalEffect>()
                + 4 * (c.condition.pos.len() + c.condition.neg.len() + c.add.len() + c.del.len())
                + 4 * BLOCK
        })
        .sum();
    let one = std::mem::size_of::<Operator>()
        + strings
        + 24 * op.args.len()
        + 4 * lists
        + 6 * BLOCK
        + conditional;
    2 * one as u64 + 8
}

/// Estimated bytes the grounded task keeps once grounding is done: each operator and fact once
/// (grounding's estimates count a second copy for its duplicate set and index).
pub(crate) fn task_bytes(task: &Task) -> u64 {
    let operators: u64 = task.operators().iter().map(operator_bytes).sum();
    let facts: u64 = task.atoms().iter().map(fact_bytes).sum();
    (operators + facts) / 2
}

/// Estimated bytes of a fact: its atom in the task's list and index, and its key in `fact_of`.
fn fact_bytes(atom: &GroundAtom) -> u64 {
    let strings: usize =
        atom.args.iter().map(|a| a.len() + 40).sum::<usize>() + atom.predicate.len();
    (2 * (std::mem::size_of::<GroundAtom>() + strings) + 96 + 4 * atom.args.len()) as u64
}

/// The task of the reached atoms and bindings, and the number of reachable atoms (static and
/// type atoms included); `Break` when `checker` finds a bound passed on the way (checked per
/// binding: the reachability tables stay alive while the operators are built).
pub(super) fn build_task(
    symbols: &Symbols,
    normalised: &Normalised,
    reach: &Reachability,
    problem: &Problem,
    checker: &mut LimitChecker,
) -> Result<ControlFlow<LimitHit, (Task, usize)>, Error> {
    let reachable = reach.reached_atoms(symbols);
    if let Some(hit) = checker.check_now(reach.bytes) {
        return Ok(ControlFlow::Break(hit));
    }
    // Facts: reached atoms of fluent predicates, sorted by predicate name then objects.
    let mut fact_keys: Vec<(u32, Vec<u32>)> = Vec::new();
    for p in 0..symbols.predicate_names.len() {
        if symbols.fluent[p] && !symbols.is_internal(p) {
            let r = &reach.relations[p];
            for i in 0..r.count {
                fact_keys.push((p as u32, r.tuple(i).to_vec()));
            }
        }
    }
    fact_keys.sort_by(|a, b| {
        symbols.predicate_names[a.0 as usize].cmp(&symbols.predicate_names[b.0 as usize]).then_with(
            || {
                let an: Vec<&str> =
                    a.1.iter().map(|&o| symbols.objects[o as usize].as_str()).collect();
                let bn: Vec<&str> =
                    b.1.iter().map(|&o| symbols.objects[o as usize].as_str()).collect();
                an.cmp(&bn)
            },
        )
    });
    let fact_of: FactIds =
        fact_keys.iter().enumerate().map(|(i, k)| (k.clone(), FactId(i as u32))).collect();
    let facts: Vec<GroundAtom> = fact_keys
        .iter()
        .map(|(p, args)| GroundAtom {
            predicate: symbols.predicate_names[*p as usize].clone(),
            args: symbols.object_names(args),
        })
        .collect();
    let mut bytes = reach.bytes + facts.iter().map(fact_bytes).sum::<u64>();
    if let Some(hit) = checker.check_now(bytes) {
        super::drop_later((fact_of, facts));
        return Ok(ControlFlow::Break(hit));
    }

    let instantiator = Instantiator {
        symbols,
        normalised,
        reach,
        fact_of: &fact_of,
        use_costs: problem.metric == Some(Metric::MinimizeTotalCost),
    };
    // Operators in a stable order: by schema (action declaration), then argument ids.
    let mut operators: Vec<Operator> = Vec::new();
    let mut goal_ops: Vec<OpId> = Vec::new();
    let mut axioms: Vec<Axiom> = Vec::new();
    let mut seen: HashSet<Operator> = HashSet::new();
    for (k, schema) in normalised.schemas.iter().enumerate() {
        let applicable = &reach.relations[reach.applicable[k] as usize];
        let is_goal = normalised.is_goal_action(schema.action);
        let is_axiom = normalised.actions[schema.action].axiom;
        let mut bindings: Vec<Vec<u32>> =
            (0..applicable.count).map(|i| applicable.tuple(i).to_vec()).collect();
        bindings.sort();
        for tuple in bindings {
            if let Some(hit) = checker.check(|| bytes) {
                super::drop_later((operators, seen, fact_of, facts));
                return Ok(ControlFlow::Break(hit));
            }
            if let Some(mut op) = instantiator.operator(schema, &tuple)? {
                if is_goal {
                    // Reaching the goal is free; the arguments were existential variables.
                    op.cost = 0;
                    op.args.clear();
                }
                if seen.insert(op.clone()) {
                    bytes += operator_bytes(&op);
                    if is_axiom {
                        // The one effect adds the head; an axiom whose body contains its head
                        // adds nothing and was dropped.
                        if let [head] = op.add[..] {
                            let layer = normalised.layer[schema.effects[0].predicate as usize];
                            axioms.push(Axiom { head, body: op.pre, layer });
                        }
                        continue;
                    }
                    if is_goal {
                        goal_ops.push(OpId(operators.len() as u32));
                    }
                    operators.push(op);
                }
            }
        }
    }
    let mut init = State::empty(facts.len());
    let mut static_atoms = BTreeSet::new();
    for p in 0..symbols.predicate_names.len() {
        if symbols.is_internal(p) {
            continue;
        }
        for args in reach.static_init[p].iter() {
            static_atoms.insert(GroundAtom {
                predicate: symbols.predicate_names[p].clone(),
                args: symbols.object_names(args),
            });
        }
    }
    for (key, &f) in &fact_of {
        if reach.init_fluent.contains(key) {
            init.set(f, true);
        }
    }

    // The goal: the artificial goal fact, or the ground conjunction itself.
    let (goal, goal_unreachable) = match &normalised.goal {
        Goal::Compiled { predicate, .. } => {
            let reached = Literal::Atom { predicate: *predicate, args: Vec::new(), positive: true };
            instantiator.goal(&[reached])?
        }
        Goal::Literals(conj) => instantiator.goal(conj)?,
        Goal::Unsatisfiable => (Literals::default(), true),
    };
    let unit_cost = operators
        .iter()
        .enumerate()
        .all(|(i, o)| o.cost == 1 || goal_ops.binary_search(&OpId(i as u32)).is_ok());
    let mut task =
        Task::new(facts, operators, init, goal, static_atoms, unit_cost, goal_unreachable);
    task.goal_ops = goal_ops;
    task.set_axioms(axioms);
    Ok(ControlFlow::Continue((task, reachable)))
}

/// Sorts and deduplicates a conjunction's positive and negative facts.
fn normalise_literals(literals: &mut Literals) {
    literals.pos.sort_unstable();
    literals.pos.dedup();
    literals.neg.sort_unstable();
    literals.neg.dedup();
}

/// What instantiating an operator reads: the symbols, the schemas, the reached atoms, the facts.
struct Instantiator<'a> {
    symbols: &'a Symbols,
    normalised: &'a Normalised,
    reach: &'a Reachability,
    fact_of: &'a FactIds,
    use_costs: bool,
}

impl Instantiator<'_> {
    /// Adds the fluent atom literals of `literals` under `binding` to `out`; false when a
    /// positive one is never reached (so the conjunction never holds).
    fn fluent_literals(&self, literals: &[Literal], binding: &[u32], out: &mut Literals) -> bool {
        let mut possible = true;
        for l in literals {
            if let Literal::Atom { predicate, args, positive } = l
                && self.symbols.fluent[*predicate as usize]
            {
                let key = (*predicate, args.iter().map(|t| t.value(binding)).collect::<Vec<_>>());
                match (self.fact_of.get(&key), positive) {
                    (Some(&f), true) => out.pos.push(f),
                    (Some(&f), false) => out.neg.push(f),
                    (None, true) => possible = false,
                    (None, false) => {}
                }
            }
        }
        possible
    }

    /// The goal conjunction over facts, and whether it is unreachable.
    fn goal(&self, conj: &[Literal]) -> Result<(Literals, bool), Error> {
        let mut goal = Literals::default();
        let mut unreachable = false;
        for l in conj {
            match l {
                Literal::Atom { predicate, args, positive } => {
                    let args: Vec<u32> = args
                        .iter()
                        .map(|t| match t {
                            Argument::Object(o) => Ok(*o),
                            // Not reached: such goals are compiled into the goal action.
                            Argument::Variable(_) => {
                                Err(unsupported("a goal literal with a variable"))
                            }
                        })
                        .collect::<Result<_, _>>()?;
                    let p = *predicate as usize;
                    if self.symbols.fluent[p] {
                        match (self.fact_of.get(&(*predicate, args)), positive) {
                            (Some(&f), true) => goal.pos.push(f),
                            (Some(&f), false) => goal.neg.push(f),
                            (None, true) => unreachable = true,
                            (None, false) => {}
                        }
                    } else if self.reach.static_init.get(p).is_some_and(|s| s.contains(&args))
                        != *positive
                    {
                        unreachable = true;
                    }
                }
                Literal::Equality { .. } | Literal::InPlay { .. } => {
                    // Not reached: such goals are compiled into the goal action.
                    return Err(unsupported("an equality or quantified variable in a goal"));
                }
            }
        }
        normalise_literals(&mut goal);
        if goal.pos.iter().any(|f| goal.neg.contains(f)) {
            unreachable = true;
        }
        Ok((goal, unreachable))
    }

    /// The ground operator of `schema` bound to `tuple` (its variables' objects); `None` when
    /// its precondition cannot hold or it changes nothing.
    fn operator(&self, schema: &Schema, tuple: &[u32]) -> Result<Option<Operator>, Error> {
        let action = &self.normalised.actions[schema.action];
        let mut binding = vec![UNBOUND; action.variables.len()];
        for (&v, &o) in schema.variables.iter().zip(tuple) {
            binding[v as usize] = o;
        }
        let mut pre = Literals::default();
        if !self.fluent_literals(&schema.precondition, &binding, &mut pre) {
            return Ok(None);
        }
        normalise_literals(&mut pre);
        if pre.pos.iter().any(|f| pre.neg.contains(f)) {
            return Ok(None);
        }
        let mut add = Vec::new();
        let mut del = Vec::new();
        let mut conditional: Vec<ConditionalEffect> = Vec::new();
        for e in &schema.effects {
            // Bind the effect's own variables: join its positive condition atoms, then types.
            let (body, filters) = split_literals(&e.condition);
            let mut results: Vec<Vec<u32>> = Vec::new();
            self.effect_bindings(
                schema.action,
                &body,
                &filters,
                &e.variables,
                &mut binding.clone(),
                &mut results,
            );
            for b in results {
                let mut cond = Literals::default();
                if !self.fluent_literals(&e.condition, &b, &mut cond) {
                    continue;
                }
                normalise_literals(&mut cond);
                // Conditions implied by the precondition are dropped; contradicted ones never fire.
                cond.pos.retain(|f| !pre.pos.contains(f));
                cond.neg.retain(|f| !pre.neg.contains(f));
                if cond.pos.iter().any(|f| pre.neg.contains(f) || cond.neg.contains(f))
                    || cond.neg.iter().any(|f| pre.pos.contains(f))
                {
                    continue;
                }
                let key = (e.predicate, e.args.iter().map(|t| t.value(&b)).collect::<Vec<_>>());
                let Some(&fact) = self.fact_of.get(&key) else {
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
        let cost = if self.use_costs { self.cost(schema, tuple)? } else { 1 };
        Ok(Some(Operator {
            name: action.name.clone(),
            args: self.symbols.object_names(&tuple[..schema.num_params]),
            pre,
            add,
            del,
            conditional,
            cost,
        }))
    }

    /// The sum of the action's cost terms under `tuple`, function values from the problem.
    fn cost(&self, schema: &Schema, tuple: &[u32]) -> Result<u64, Error> {
        let action = &self.normalised.actions[schema.action];
        let mut cost = 0;
        for c in &action.costs {
            cost += match c {
                CostExpr::Number(n) => *n,
                CostExpr::Function(ft) => {
                    let mut args = Vec::new();
                    for t in &ft.terms {
                        args.push(match t {
                            Term::Constant(n) => self.symbols.object(n)?,
                            Term::Variable(name) => {
                                match action.parameter_names.iter().position(|n| n == name) {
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
                    let key = (ft.function.clone(), args);
                    *self.symbols.function_values.get(&key).ok_or_else(|| Error::Grounding {
                        message: format!(
                            "the cost ({} {}) of action {} has no value in the problem's :init",
                            ft.function,
                            self.symbols.object_names(&key.1).join(" "),
                            action.name
                        ),
                    })?
                }
            };
        }
        Ok(cost)
    }

    /// Every binding of an effect's own `variables` (beyond `binding`) where its positive
    /// condition atoms `body` are reached and its `filters` hold, pushed onto `out`.
    fn effect_bindings(
        &self,
        action: usize,
        body: &[BodyAtom],
        filters: &[Literal],
        variables: &[u32],
        binding: &mut Vec<u32>,
        out: &mut Vec<Vec<u32>>,
    ) {
        let table = &self.normalised.actions[action].variables;
        if let Some((first, rest)) = body.split_first() {
            let relation = &self.reach.relations[first.predicate as usize];
            let fresh = unbound_mask(&first.args, binding);
            for id in 0..relation.count {
                if unify(table, &self.symbols.object_sets, &first.args, relation.tuple(id), binding)
                {
                    self.effect_bindings(action, rest, filters, variables, binding, out);
                }
                reset(&first.args, fresh, binding);
            }
            return;
        }
        match variables.iter().position(|&v| binding[v as usize] == UNBOUND) {
            Some(i) => {
                let v = variables[i];
                let set = table[v as usize].object_set;
                for &o in &self.symbols.object_sets[set as usize].members {
                    binding[v as usize] = o;
                    self.effect_bindings(action, body, filters, variables, binding, out);
                }
                binding[v as usize] = UNBOUND;
            }
            None => {
                if filters_hold(filters, binding, &self.symbols.fluent, &self.reach.static_init) {
                    out.push(binding.clone());
                }
            }
        }
    }
}
