//! Relaxed reachability, the second stage of grounding (Fast Downward's `build_model.py`): a
//! Datalog program with one rule per schema (its positive precondition atoms imply its
//! "applicable" atom) and one per add effect (applicable and the effect's condition imply the
//! added atom), evaluated to its fixpoint atom at a time, semi-naively: each newly reached atom
//! triggers the rules it can match, joined against the atoms reached so far through argument
//! indexes. Parameters are bound by the atoms of the body, never by the cross product of the
//! objects; only variables that occur in no positive atom range over their type. Negative
//! conditions are relaxed away, except on static predicates.

use std::collections::{HashMap, HashSet, VecDeque};
use std::ops::ControlFlow;

use super::binding::{BodyAtom, UNBOUND, filters_hold, reset, split_literals, unbound_mask, unify};
use super::formula::{Argument, Literal, variables_of};
use super::normalise::Normalised;
use super::symbols::Symbols;
use crate::error::Error;
use crate::limits::{LimitChecker, LimitHit};
use crate::task::GroundAtom;

/// A Datalog rule: body atoms (joined), variables that must be bound (typed), filters (equality,
/// negative static atoms), head.
#[derive(Debug, Clone)]
struct Rule {
    body: Vec<BodyAtom>,
    variables: Vec<u32>,
    filters: Vec<Literal>,
    head_predicate: u32,
    head_args: Vec<Argument>,
    /// Per trigger position: the order in which to join the other body atoms.
    orders: Vec<Vec<usize>>,
    /// The action whose variable table this rule uses.
    action: usize,
}

/// The atoms of one predicate reached so far, packed, with an index per (argument position,
/// object).
#[derive(Debug, Default)]
pub(super) struct Relation {
    arity: usize,
    tuples: Vec<u32>,
    /// Number of atoms.
    pub(super) count: usize,
    index: HashMap<u64, Vec<u32>>,
}

impl Relation {
    /// The objects of atom `i`.
    pub(super) fn tuple(&self, i: usize) -> &[u32] {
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
            self.index.entry(index_key(pos, v)).or_default().push(id);
        }
        self.count += 1;
    }
}

fn index_key(position: usize, object: u32) -> u64 {
    ((position as u64) << 32) | object as u64
}

/// The reachability program and its evaluation state; after [`Reachability::fixpoint`], the
/// reached atoms of every predicate.
#[derive(Debug)]
pub(super) struct Reachability {
    rules: Vec<Rule>,
    /// Rules triggered by each predicate: (rule, body position).
    triggers: Vec<Vec<(usize, usize)>>,
    /// Reached atoms per predicate.
    pub(super) relations: Vec<Relation>,
    /// The same atoms as a set, to queue each atom once.
    reached: Vec<HashSet<Vec<u32>>>,
    queue: VecDeque<(u32, Vec<u32>)>,
    /// The static atoms of the initial state, for negative static conditions.
    pub(super) static_init: Vec<HashSet<Vec<u32>>>,
    /// The "applicable" predicate of each schema: its atoms are the schema's reached bindings.
    pub(super) applicable: Vec<u32>,
    /// The fluent atoms of the initial state.
    pub(super) init_fluent: HashSet<(u32, Vec<u32>)>,
    /// Estimated bytes of the reached atoms (relations, indexes, the set and the queue).
    pub(super) bytes: u64,
}

/// Estimated bytes one reached atom of `arity` costs: its entry in the reached set (a `Vec`
/// header, its heap block and the table's slot), its queue entry while queued (another header
/// and block), and its tuple and index entries in the relation with the vectors' spare capacity.
/// The estimate errs on the safe side: bounds of 100 and 50 MiB stop the 216,000-operator cube
/// of `tests/grounding_limits.rs` at 52 and 38 MB resident (the whole process).
pub(super) fn atom_bytes(arity: usize) -> u64 {
    208 + 16 * arity as u64
}

/// Estimated bytes of a head produced by a join and not fired yet.
fn head_bytes(arity: usize) -> u64 {
    // The tuple, its heap block, and the head vector's spare capacity after a doubling.
    2 * (32 + 32 + 4 * arity as u64)
}

impl Reachability {
    /// Builds the rules of `normalised` and queues the initial atoms `init` (and the heads of
    /// rules without body atoms); `Ok(Err(hit))` when the latter already pass a bound of
    /// `checker`.
    pub(super) fn new(
        symbols: &mut Symbols,
        normalised: &Normalised,
        init: &[GroundAtom],
        checker: &mut LimitChecker,
    ) -> Result<Result<Self, LimitHit>, Error> {
        let mut applicable = Vec::with_capacity(normalised.schemas.len());
        for (k, schema) in normalised.schemas.iter().enumerate() {
            let p = symbols.predicate(&format!("\u{0}app{k}"), schema.variables.len());
            symbols.fluent[p as usize] = true;
            applicable.push(p);
        }
        let mut reach = Reachability {
            rules: Vec::new(),
            triggers: Vec::new(),
            relations: Vec::new(),
            reached: Vec::new(),
            queue: VecDeque::new(),
            static_init: Vec::new(),
            applicable,
            init_fluent: HashSet::new(),
            bytes: 0,
        };
        for (k, s) in normalised.schemas.iter().enumerate() {
            let (body, filters) = split_literals(&s.precondition);
            let applicable_args: Vec<Argument> =
                s.variables.iter().map(|&v| Argument::Variable(v)).collect();
            reach.add_rule(Rule {
                body,
                variables: s.variables.clone(),
                filters,
                head_predicate: reach.applicable[k],
                head_args: applicable_args.clone(),
                orders: Vec::new(),
                action: s.action,
            });
            for e in s.effects.iter().filter(|e| e.add) {
                let (mut body, filters) = split_literals(&e.condition);
                body.insert(
                    0,
                    BodyAtom { predicate: reach.applicable[k], args: applicable_args.clone() },
                );
                let mut variables = s.variables.clone();
                variables.extend(e.variables.iter().copied().filter(|v| !s.variables.contains(v)));
                reach.add_rule(Rule {
                    body,
                    variables,
                    filters,
                    head_predicate: e.predicate,
                    head_args: e.args.clone(),
                    orders: Vec::new(),
                    action: s.action,
                });
            }
        }
        let np = symbols.predicate_names.len();
        reach.relations = (0..np)
            .map(|p| Relation { arity: symbols.predicate_arity[p], ..Relation::default() })
            .collect();
        reach.reached = vec![HashSet::new(); np];
        reach.static_init = vec![HashSet::new(); np];
        reach.triggers = vec![Vec::new(); np];
        for (ri, r) in reach.rules.iter().enumerate() {
            for (pos, b) in r.body.iter().enumerate() {
                reach.triggers[b.predicate as usize].push((ri, pos));
            }
        }
        for a in init {
            let args = a.args.iter().map(|n| symbols.object(n)).collect::<Result<Vec<_>, _>>()?;
            let Some(&p) = symbols.predicate_index.get(&a.predicate) else {
                // A predicate no action mentions: it can only matter for the goal, which is
                // checked against the initial atoms directly.
                let p = symbols.predicate(&a.predicate, a.args.len());
                reach.relations.push(Relation { arity: a.args.len(), ..Relation::default() });
                reach.reached.push(HashSet::new());
                reach.static_init.push(HashSet::new());
                reach.triggers.push(Vec::new());
                reach.static_init[p as usize].insert(args.clone());
                reach.enqueue(p, args);
                continue;
            };
            let relation = &mut reach.relations[p as usize];
            if relation.arity != args.len() && relation.count == 0 {
                relation.arity = args.len();
            }
            if symbols.fluent[p as usize] {
                reach.init_fluent.insert((p, args.clone()));
            } else {
                reach.static_init[p as usize].insert(args.clone());
            }
            reach.enqueue(p, args);
        }
        // Rules without body atoms fire once, over the types of their variables.
        for ri in 0..reach.rules.len() {
            if reach.rules[ri].body.is_empty() {
                let action = reach.rules[ri].action;
                let mut binding = vec![UNBOUND; normalised.actions[action].variables.len()];
                let mut heads = Vec::new();
                let base = reach.bytes;
                let flow = reach.join(symbols, normalised, ri, &[], 0, &mut binding, &mut |b| {
                    heads.push(b.to_vec());
                    let pending = heads.len() as u64 * head_bytes(b.len());
                    checker
                        .check(|| base + pending)
                        .map_or(ControlFlow::Continue(()), ControlFlow::Break)
                });
                if let ControlFlow::Break(hit) = flow {
                    return Ok(Err(hit));
                }
                for b in heads {
                    reach.fire(ri, &b);
                }
            }
        }
        Ok(Ok(reach))
    }

    /// Adds `rule` with its join orders: after the trigger, greedily the atom with the most
    /// bound variables (an atom sharing none last, as it would be a cross product).
    fn add_rule(&mut self, mut rule: Rule) {
        let n = rule.body.len();
        for trigger in 0..n {
            let mut bound: HashSet<u32> = variables_of(&rule.body[trigger].args).collect();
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
                                Argument::Object(_) => true,
                                Argument::Variable(v) => bound.contains(v),
                            })
                            .count();
                        let free = args.len() - nb;
                        (j, (nb == 0 && !args.is_empty(), free, usize::MAX - nb))
                    })
                    .min_by_key(|&(_, key)| key)
                    .unwrap_or((0, (false, 0, 0)));
                let i = left.remove(best);
                bound.extend(variables_of(&rule.body[i].args));
                order.push(i);
            }
            rule.orders.push(order);
        }
        self.rules.push(rule);
    }

    /// Reached atoms of the task's predicates (the grounder's own excluded).
    pub(super) fn reached_atoms(&self, symbols: &Symbols) -> usize {
        self.relations
            .iter()
            .enumerate()
            .filter(|(p, _)| !symbols.is_internal(*p))
            .map(|(_, r)| r.count)
            .sum()
    }

    fn enqueue(&mut self, p: u32, args: Vec<u32>) {
        if self.reached[p as usize].insert(args.clone()) {
            self.bytes += atom_bytes(args.len());
            self.queue.push_back((p, args));
        }
    }

    /// Queues the head of rule `ri` under `binding`.
    fn fire(&mut self, ri: usize, binding: &[u32]) {
        let r = &self.rules[ri];
        let args: Vec<u32> = r.head_args.iter().map(|t| t.value(binding)).collect();
        let p = r.head_predicate;
        self.enqueue(p, args);
    }

    /// Evaluates the program to its fixpoint: every queued atom joins with the reached ones.
    /// Stops when `checker` finds a bound passed (checked per atom and per joined head, as one
    /// atom's joins alone may produce millions of heads).
    pub(super) fn fixpoint(
        &mut self,
        symbols: &Symbols,
        normalised: &Normalised,
        checker: &mut LimitChecker,
    ) -> ControlFlow<LimitHit> {
        let mut heads: Vec<(usize, Vec<u32>)> = Vec::new();
        while let Some((p, args)) = self.queue.pop_front() {
            if let Some(hit) = checker.check(|| self.bytes) {
                return ControlFlow::Break(hit);
            }
            self.relations[p as usize].push(&args);
            let triggers = std::mem::take(&mut self.triggers[p as usize]);
            for &(ri, pos) in &triggers {
                let rule = &self.rules[ri];
                let variables = &normalised.actions[rule.action].variables;
                let mut binding = vec![UNBOUND; variables.len()];
                if !unify(
                    variables,
                    &symbols.object_sets,
                    &rule.body[pos].args,
                    &args,
                    &mut binding,
                ) {
                    continue;
                }
                let order = rule.orders[pos].clone();
                let base = self.bytes;
                let flow = self.join(symbols, normalised, ri, &order, 0, &mut binding, &mut |b| {
                    heads.push((ri, b.to_vec()));
                    let pending = heads.len() as u64 * head_bytes(b.len());
                    checker
                        .check(|| base + pending)
                        .map_or(ControlFlow::Continue(()), ControlFlow::Break)
                });
                if flow.is_break() {
                    return flow;
                }
            }
            self.triggers[p as usize] = triggers;
            for (ri, b) in heads.drain(..) {
                self.fire(ri, &b);
            }
        }
        ControlFlow::Continue(())
    }

    /// Joins the body atoms `order[step..]` of rule `ri` against the reached atoms, then binds
    /// the remaining variables over their types, checks the filters and calls `out`.
    #[allow(clippy::too_many_arguments)]
    fn join(
        &self,
        symbols: &Symbols,
        normalised: &Normalised,
        ri: usize,
        order: &[usize],
        step: usize,
        binding: &mut Vec<u32>,
        out: &mut dyn FnMut(&[u32]) -> ControlFlow<LimitHit>,
    ) -> ControlFlow<LimitHit> {
        let rule = &self.rules[ri];
        if step == order.len() {
            return self.bind_rest(symbols, normalised, ri, 0, binding, out);
        }
        let variables = &normalised.actions[rule.action].variables;
        let atom = &rule.body[order[step]];
        let relation = &self.relations[atom.predicate as usize];
        let fresh = unbound_mask(&atom.args, binding);
        let mut try_tuple = |id: usize, binding: &mut Vec<u32>| {
            let mut flow = ControlFlow::Continue(());
            if unify(variables, &symbols.object_sets, &atom.args, relation.tuple(id), binding) {
                flow = self.join(symbols, normalised, ri, order, step + 1, binding, out);
            }
            reset(&atom.args, fresh, binding);
            flow
        };
        // Use the index of the first bound argument, if any.
        let key = atom.args.iter().enumerate().find_map(|(pos, t)| match *t {
            Argument::Object(o) => Some(index_key(pos, o)),
            Argument::Variable(v) if binding[v as usize] != UNBOUND => {
                Some(index_key(pos, binding[v as usize]))
            }
            _ => None,
        });
        match key {
            Some(k) => {
                let Some(ids) = relation.index.get(&k) else { return ControlFlow::Continue(()) };
                for &id in ids {
                    try_tuple(id as usize, binding)?;
                }
            }
            None => {
                for id in 0..relation.count {
                    try_tuple(id, binding)?;
                }
            }
        }
        ControlFlow::Continue(())
    }

    /// Binds the unbound variables of rule `ri` from `rule.variables[i..]` over their types.
    fn bind_rest(
        &self,
        symbols: &Symbols,
        normalised: &Normalised,
        ri: usize,
        i: usize,
        binding: &mut Vec<u32>,
        out: &mut dyn FnMut(&[u32]) -> ControlFlow<LimitHit>,
    ) -> ControlFlow<LimitHit> {
        let rule = &self.rules[ri];
        let Some(pos) = rule.variables[i..].iter().position(|&v| binding[v as usize] == UNBOUND)
        else {
            if filters_hold(&rule.filters, binding, &symbols.fluent, &self.static_init) {
                return out(binding);
            }
            return ControlFlow::Continue(());
        };
        let v = rule.variables[i + pos];
        let set = normalised.actions[rule.action].variables[v as usize].object_set;
        for &o in &symbols.object_sets[set as usize].members {
            binding[v as usize] = o;
            let flow = self.bind_rest(symbols, normalised, ri, i + pos + 1, binding, out);
            if flow.is_break() {
                binding[v as usize] = UNBOUND;
                return flow;
            }
        }
        binding[v as usize] = UNBOUND;
        ControlFlow::Continue(())
    }
}
