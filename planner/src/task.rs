//! The grounded STRIPS task the search works on: facts as dense ids, ground operators with
//! positive and negative preconditions, add and delete effects, conditional effects and integer
//! costs, the initial state as a bitset, and the goal.
//!
//! Built by [`crate::ground::ground`] from a lifted domain and problem. Static facts (those no action
//! changes) are folded away during grounding: they appear in no precondition here, and the
//! [`Task::static_atoms`] remember them so a new initial state can be checked against them.

use std::collections::{BTreeSet, HashMap};
use std::fmt;

use serde::{Deserialize, Serialize};

/// A ground atom: a predicate applied to object names, such as `(in croissant dish)`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct GroundAtom {
    /// The predicate's name (lower case).
    pub predicate: String,
    /// The objects it holds of (lower case).
    pub args: Vec<String>,
}

impl GroundAtom {
    /// `(predicate args...)`; names are lower-cased, as PDDL is case-insensitive.
    pub fn new<S: AsRef<str>>(predicate: &str, args: &[S]) -> Self {
        Self {
            predicate: predicate.to_lowercase(),
            args: args.iter().map(|a| a.as_ref().to_lowercase()).collect(),
        }
    }

    /// Parses `(pred a b)` or `pred a b` (case-insensitive, as PDDL names are); `None` for
    /// anything else (nested parentheses, no predicate).
    ///
    /// ```
    /// use planner::task::GroundAtom;
    /// let atom = GroundAtom::parse("(In Croissant dish)").expect("an atom");
    /// assert_eq!(atom, GroundAtom::new("in", &["croissant", "dish"]));
    /// assert_eq!(atom.to_string(), "(in croissant dish)");
    /// assert!(GroundAtom::parse("(a (b))").is_none());
    /// ```
    pub fn parse(text: &str) -> Option<Self> {
        let (predicate, args) = crate::ground_action::parse_call(text)?;
        Some(Self { predicate, args })
    }
}

impl fmt::Display for GroundAtom {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::ground_action::write_call(f, &self.predicate, &self.args)
    }
}

/// The dense id of a fact (a ground atom that some action may change) in a [`Task`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FactId(pub u32);

impl FactId {
    /// The id as an index into per-fact arrays.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// The dense id of a ground operator in a [`Task`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct OpId(pub u32);

impl OpId {
    /// The id as an index into [`Task::operators`].
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// A state: the set of facts that hold, one bit per fact (closed world).
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct State {
    words: Vec<u64>,
}

impl State {
    /// The empty state over `num_facts` facts.
    pub fn empty(num_facts: usize) -> Self {
        Self { words: vec![0; words_for(num_facts)] }
    }

    /// A state from its packed words (as stored in the search's registry).
    pub fn from_words(words: &[u64]) -> Self {
        Self { words: words.to_vec() }
    }

    /// The packed words, 64 facts each.
    pub fn words(&self) -> &[u64] {
        &self.words
    }

    /// Whether `fact` holds.
    pub fn contains(&self, fact: FactId) -> bool {
        bit(&self.words, fact.index())
    }

    /// Makes `fact` hold (or not).
    pub fn set(&mut self, fact: FactId, value: bool) {
        set_bit(&mut self.words, fact.index(), value);
    }

    /// The facts that hold, in increasing id order.
    pub fn facts(&self) -> impl Iterator<Item = FactId> + '_ {
        ones(&self.words).map(|i| FactId(i as u32))
    }
}

/// Number of 64-bit words that hold `num_facts` bits.
pub(crate) fn words_for(num_facts: usize) -> usize {
    num_facts.div_ceil(64).max(1)
}

#[inline]
pub(crate) fn bit(words: &[u64], i: usize) -> bool {
    words[i >> 6] >> (i & 63) & 1 == 1
}

#[inline]
pub(crate) fn set_bit(words: &mut [u64], i: usize, value: bool) {
    if value {
        words[i >> 6] |= 1 << (i & 63);
    } else {
        words[i >> 6] &= !(1 << (i & 63));
    }
}

/// The indices of the set bits, increasing.
pub(crate) fn ones(words: &[u64]) -> impl Iterator<Item = usize> + '_ {
    words.iter().enumerate().flat_map(|(w, &word)| {
        let mut rest = word;
        std::iter::from_fn(move || {
            if rest == 0 {
                return None;
            }
            let tz = rest.trailing_zeros() as usize;
            rest &= rest - 1;
            Some(w * 64 + tz)
        })
    })
}

/// A conjunction of fact literals.
#[derive(Debug, Clone, Default, PartialEq, Eq, Hash)]
pub struct Literals {
    /// Facts that must hold.
    pub pos: Vec<FactId>,
    /// Facts that must not hold.
    pub neg: Vec<FactId>,
}

impl Literals {
    /// Whether every literal holds in the packed state `words`.
    #[inline]
    pub fn holds_in(&self, words: &[u64]) -> bool {
        self.pos.iter().all(|f| bit(words, f.index()))
            && !self.neg.iter().any(|f| bit(words, f.index()))
    }

    /// Whether there is no literal.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty() && self.neg.is_empty()
    }
}

/// An effect that applies only when its condition holds in the state the operator is applied in.
#[derive(Debug, Clone, Default, PartialEq, Eq, Hash)]
pub struct ConditionalEffect {
    /// The effect condition, over facts of the state before the operator.
    pub condition: Literals,
    /// Facts made true when the condition holds.
    pub add: Vec<FactId>,
    /// Facts made false when the condition holds.
    pub del: Vec<FactId>,
}

/// A ground rule of a derived predicate (an axiom): `head` holds in a state when `body` does
/// there (after the lower layers are evaluated). Derived facts hold only where some axiom makes
/// them hold: negation as failure.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Axiom {
    /// The derived fact.
    pub head: FactId,
    /// What must hold (negative literals only of facts of lower layers or of no axiom).
    pub body: Literals,
    /// Its stratum: every layer is evaluated to its fixpoint before the next.
    pub layer: u32,
}

/// The ground axioms of a task in layers, and what evaluating them in a state needs.
#[derive(Debug, Clone, Default)]
pub(crate) struct Axioms {
    /// Sorted by layer.
    pub(crate) rules: Vec<Axiom>,
    /// `rules[layer_start[l]..layer_start[l + 1]]` are layer `l`.
    pub(crate) layer_start: Vec<usize>,
    /// The bits of derived facts, cleared before evaluation.
    pub(crate) mask: Vec<u64>,
    /// Per fact: the rules with it among their positive body literals (CSR).
    pub(crate) trigger_start: Vec<u32>,
    pub(crate) triggers: Vec<u32>,
}

impl Axioms {
    /// Indexes `rules` (sorted by layer) over `num_facts` facts.
    pub(crate) fn new(mut rules: Vec<Axiom>, num_facts: usize) -> Self {
        rules.sort_by_key(|r| r.layer);
        let layers = rules.last().map_or(0, |r| r.layer as usize + 1);
        let mut layer_start = vec![0usize; layers + 1];
        for r in &rules {
            layer_start[r.layer as usize + 1] += 1;
        }
        for l in 0..layers {
            layer_start[l + 1] += layer_start[l];
        }
        let mut mask = vec![0u64; words_for(num_facts)];
        let mut trigger_start = vec![0u32; num_facts + 1];
        for r in &rules {
            set_bit(&mut mask, r.head.index(), true);
            for f in &r.body.pos {
                trigger_start[f.index() + 1] += 1;
            }
        }
        for f in 0..num_facts {
            trigger_start[f + 1] += trigger_start[f];
        }
        let mut fill = trigger_start.clone();
        let mut triggers = vec![0u32; trigger_start[num_facts] as usize];
        for (i, r) in rules.iter().enumerate() {
            for f in &r.body.pos {
                triggers[fill[f.index()] as usize] = i as u32;
                fill[f.index()] += 1;
            }
        }
        Self { rules, layer_start, mask, trigger_start, triggers }
    }

    /// Whether fact `f` is derived.
    #[inline]
    pub(crate) fn is_derived(&self, f: FactId) -> bool {
        !self.rules.is_empty() && bit(&self.mask, f.index())
    }

    /// Sets the derived facts of the packed state `words` to what the axioms give over its
    /// other facts: each layer to its least fixpoint, bottom up, by forward chaining from the
    /// rules whose bodies hold.
    pub(crate) fn evaluate(&self, words: &mut [u64]) {
        if self.rules.is_empty() {
            return;
        }
        for (w, m) in words.iter_mut().zip(&self.mask) {
            *w &= !m;
        }
        let mut queue: Vec<u32> = Vec::new();
        for l in 0..self.layer_start.len() - 1 {
            let layer = self.layer_start[l]..self.layer_start[l + 1];
            for r in &self.rules[layer.clone()] {
                if !bit(words, r.head.index()) && r.body.holds_in(words) {
                    set_bit(words, r.head.index(), true);
                    queue.push(r.head.0);
                }
            }
            while let Some(f) = queue.pop() {
                let f = f as usize;
                let fired = &self.triggers
                    [self.trigger_start[f] as usize..self.trigger_start[f + 1] as usize];
                for &i in fired {
                    let i = i as usize;
                    if !layer.contains(&i) {
                        continue;
                    }
                    let r = &self.rules[i];
                    if !bit(words, r.head.index()) && r.body.holds_in(words) {
                        set_bit(words, r.head.index(), true);
                        queue.push(r.head.0);
                    }
                }
            }
        }
    }
}

/// A ground operator: an action schema with its parameters bound to objects.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Operator {
    /// The action schema's name.
    pub name: String,
    /// The objects bound to the schema's parameters, in order.
    pub args: Vec<String>,
    /// The precondition over non-static facts (static ones are folded away).
    pub pre: Literals,
    /// Facts made true.
    pub add: Vec<FactId>,
    /// Facts made false (an add of the same fact wins, as in PDDL).
    pub del: Vec<FactId>,
    /// Effects that depend on the state.
    pub conditional: Vec<ConditionalEffect>,
    /// The action's cost (1 under unit costs).
    pub cost: u64,
}

impl Operator {
    /// `(name arg ...)`, the plan-step text.
    pub fn label(&self) -> String {
        crate::plan::action_label(&self.name, &self.args)
    }
}

/// The ground atoms of one plan step, for checking it against observed facts.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct StepAtoms {
    /// Atoms that must hold before the step (non-static ones).
    pub pre_pos: Vec<GroundAtom>,
    /// Atoms that must not hold before the step.
    pub pre_neg: Vec<GroundAtom>,
    /// Atoms the step makes true, given the state it is applied in (conditional effects resolved).
    pub add: Vec<GroundAtom>,
    /// Atoms the step makes false, given the state it is applied in.
    pub del: Vec<GroundAtom>,
}

/// Why a set of observed ground atoms cannot become the initial state of an existing task.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StateMismatch {
    /// The atom is not a fact of the grounded task (no action was reachable that touches it, or
    /// it names an unknown predicate or object): the task must be grounded again.
    UnknownAtom(GroundAtom),
    /// A static atom (one no action changes) differs from the original initial state.
    StaticChanged(GroundAtom),
}

/// A grounded STRIPS task with negative conditions, conditional effects and action costs.
#[derive(Debug, Clone)]
pub struct Task {
    pub(crate) facts: Vec<GroundAtom>,
    pub(crate) fact_index: HashMap<GroundAtom, FactId>,
    pub(crate) operators: Vec<Operator>,
    pub(crate) init: State,
    pub(crate) goal: Literals,
    pub(crate) static_atoms: BTreeSet<GroundAtom>,
    pub(crate) unit_cost: bool,
    /// Whether the lifted goal could be proved unreachable already while grounding.
    pub(crate) goal_unreachable: bool,
    /// The artificial goal operators (sorted), when the goal was not a conjunction of ground
    /// literals: each has one way of satisfying the goal as its precondition, costs nothing and
    /// adds the fact that is then [`Task::goal`]. Plans leave them out.
    pub(crate) goal_ops: Vec<OpId>,
    /// The derived predicates' ground rules; every state the task hands out has them evaluated.
    pub(crate) axioms: Axioms,
}

impl Task {
    /// Assembles a task. `facts` are the non-static ground atoms; `goal_unreachable` records that
    /// grounding already found the goal impossible (a positive goal atom never reachable).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        facts: Vec<GroundAtom>,
        operators: Vec<Operator>,
        init: State,
        goal: Literals,
        static_atoms: BTreeSet<GroundAtom>,
        unit_cost: bool,
        goal_unreachable: bool,
    ) -> Self {
        let fact_index =
            facts.iter().enumerate().map(|(i, a)| (a.clone(), FactId(i as u32))).collect();
        Self {
            facts,
            fact_index,
            operators,
            init,
            goal,
            static_atoms,
            unit_cost,
            goal_unreachable,
            goal_ops: Vec::new(),
            axioms: Axioms::default(),
        }
    }

    /// Installs the ground axioms and evaluates them in the initial state.
    pub(crate) fn set_axioms(&mut self, rules: Vec<Axiom>) {
        self.axioms = Axioms::new(rules, self.facts.len());
        self.axioms.evaluate(&mut self.init.words);
    }

    /// The ground rules of derived predicates (empty without `:derived` rules and without
    /// conditions that had to be split), sorted by layer.
    pub fn axioms(&self) -> &[Axiom] {
        &self.axioms.rules
    }

    /// Whether `fact` is derived (set by axioms, never by an operator).
    pub fn is_derived(&self, fact: FactId) -> bool {
        self.axioms.is_derived(fact)
    }

    /// Sets the derived facts of `state` from its other facts (a state built by hand).
    pub fn evaluate_axioms(&self, state: &mut State) {
        self.axioms.evaluate(&mut state.words);
    }

    /// Number of facts (bits of a state).
    pub fn num_facts(&self) -> usize {
        self.facts.len()
    }

    /// The ground atom of a fact.
    pub fn atom(&self, fact: FactId) -> &GroundAtom {
        &self.facts[fact.index()]
    }

    /// Every fact's atom, indexed by [`FactId`].
    pub fn atoms(&self) -> &[GroundAtom] {
        &self.facts
    }

    /// The fact `(predicate args...)`, if it is a fact of this task. Names are case-insensitive.
    pub fn fact_id<S: AsRef<str>>(&self, predicate: &str, args: &[S]) -> Option<FactId> {
        self.fact_index.get(&GroundAtom::new(predicate, args)).copied()
    }

    /// The fact of a ground atom, if it is one of this task.
    pub fn fact_of(&self, atom: &GroundAtom) -> Option<FactId> {
        self.fact_index.get(atom).copied()
    }

    /// The ground operators, indexed by [`OpId`].
    pub fn operators(&self) -> &[Operator] {
        &self.operators
    }

    /// One operator.
    pub fn operator(&self, op: OpId) -> &Operator {
        &self.operators[op.index()]
    }

    /// The first operator named `name` with these arguments (case-insensitive), if any. Several
    /// operators can share a name when a disjunctive precondition was split; this is the first.
    pub fn find_operator<S: AsRef<str>>(&self, name: &str, args: &[S]) -> Option<OpId> {
        self.find_where(name, args, |_| true)
    }

    /// The operator named `name` with these arguments that is applicable in `state`, if any (the
    /// one to apply when a disjunctive precondition was split into several operators).
    pub fn find_applicable<S: AsRef<str>>(
        &self,
        state: &State,
        name: &str,
        args: &[S],
    ) -> Option<OpId> {
        self.find_where(name, args, |o| o.pre.holds_in(state.words()))
    }

    /// The first operator named `name` with these arguments (case-insensitive) that passes `keep`.
    fn find_where<S: AsRef<str>>(
        &self,
        name: &str,
        args: &[S],
        keep: impl Fn(&Operator) -> bool,
    ) -> Option<OpId> {
        let name = name.to_lowercase();
        self.operators
            .iter()
            .position(|o| {
                o.name == name
                    && o.args.len() == args.len()
                    && o.args.iter().zip(args).all(|(a, b)| a.eq_ignore_ascii_case(b.as_ref()))
                    && keep(o)
            })
            .map(|i| OpId(i as u32))
    }

    /// The initial state.
    pub fn initial_state(&self) -> &State {
        &self.init
    }

    /// The goal over facts. For a goal with `or`, `exists`, `imply` or equality this is the one
    /// fact the artificial goal operators add ([`Task::goal_operators`]); [`Task::is_goal`]
    /// tests the goal itself.
    pub fn goal(&self) -> &Literals {
        &self.goal
    }

    /// The artificial operators a goal that is not a conjunction of ground literals was compiled
    /// into (sorted; empty otherwise). Each is applicable exactly where one way of satisfying
    /// the goal holds; they cost nothing and never appear in a [`crate::Plan`].
    pub fn goal_operators(&self) -> &[OpId] {
        &self.goal_ops
    }

    /// Whether `op` is one of the artificial goal operators.
    pub fn is_goal_operator(&self, op: OpId) -> bool {
        self.goal_ops.binary_search(&op).is_ok()
    }

    /// The static atoms of the initial state (those no operator changes), type atoms excluded.
    pub fn static_atoms(&self) -> &BTreeSet<GroundAtom> {
        &self.static_atoms
    }

    /// Whether every operator costs 1 (no `:action-costs` metric).
    pub fn is_unit_cost(&self) -> bool {
        self.unit_cost
    }

    /// Whether grounding already proved the goal unreachable.
    pub fn goal_unreachable(&self) -> bool {
        self.goal_unreachable
    }

    /// Whether `op` is applicable in `state`.
    pub fn applicable(&self, state: &State, op: OpId) -> bool {
        self.operators[op.index()].pre.holds_in(state.words())
    }

    /// The state after applying `op` in `state` (which the caller checked it is applicable in).
    pub fn apply(&self, state: &State, op: OpId) -> State {
        let mut out = state.clone();
        apply_into(self, &self.operators[op.index()], state.words(), &mut out.words);
        out
    }

    /// Whether the goal holds in `state` (for a compiled goal: some goal operator applies).
    pub fn is_goal(&self, state: &State) -> bool {
        // A goal that grounding proved unreachable may keep no literals at all; it holds nowhere.
        if self.goal_unreachable {
            return false;
        }
        let w = state.words();
        self.goal.holds_in(w)
            || self.goal_ops.iter().any(|&o| self.operators[o.index()].pre.holds_in(w))
    }

    /// The state in which exactly these atoms hold, checked against this task: every atom must be
    /// a fact or one of the static atoms, and the static atoms must all be there.
    ///
    /// Type atoms are not part of observed states; an atom of a type predicate is an unknown atom.
    pub fn state_from_atoms<'a>(
        &self,
        atoms: impl IntoIterator<Item = &'a GroundAtom>,
    ) -> Result<State, StateMismatch> {
        let mut state = State::empty(self.num_facts());
        let mut statics_seen: BTreeSet<&GroundAtom> = BTreeSet::new();
        for atom in atoms {
            if let Some(f) = self.fact_of(atom) {
                state.set(f, true);
            } else if let Some(s) = self.static_atoms.get(atom) {
                statics_seen.insert(s);
            } else {
                return Err(StateMismatch::UnknownAtom(atom.clone()));
            }
        }
        if let Some(missing) = self.static_atoms.iter().find(|a| !statics_seen.contains(a)) {
            return Err(StateMismatch::StaticChanged(missing.clone()));
        }
        Ok(state)
    }

    /// This task with another initial state given as ground atoms (replanning from observed
    /// facts). Cheap: the grounding is reused. Fails when the atoms need a new grounding (an atom
    /// the grounding never reached, or a changed static atom); then ground the problem again with
    /// the observed atoms as its initial state ([`crate::ground::ground_with_init`]).
    pub fn with_initial_atoms<'a>(
        &self,
        atoms: impl IntoIterator<Item = &'a GroundAtom>,
    ) -> Result<Task, StateMismatch> {
        let mut state = self.state_from_atoms(atoms)?;
        self.axioms.evaluate(&mut state.words);
        let mut task = self.clone();
        task.init = state;
        Ok(task)
    }

    /// The ground atoms of step `op` applied in `state`: its non-static preconditions and the
    /// effects it has there (conditional effects resolved against `state`).
    pub fn step_atoms(&self, state: &State, op: OpId) -> StepAtoms {
        let o = &self.operators[op.index()];
        let names = |fs: &[FactId]| fs.iter().map(|&f| self.atom(f).clone()).collect::<Vec<_>>();
        let mut add = o.add.clone();
        let mut del = o.del.clone();
        for ce in &o.conditional {
            if ce.condition.holds_in(state.words()) {
                add.extend(&ce.add);
                del.extend(&ce.del);
            }
        }
        add.sort_unstable();
        add.dedup();
        del.sort_unstable();
        del.dedup();
        del.retain(|f| !add.contains(f));
        StepAtoms {
            pre_pos: names(&o.pre.pos),
            pre_neg: names(&o.pre.neg),
            add: names(&add),
            del: names(&del),
        }
    }

    /// The atoms that hold in `state`, static atoms included, sorted.
    pub fn state_atoms(&self, state: &State) -> Vec<GroundAtom> {
        let mut out: Vec<GroundAtom> = state.facts().map(|f| self.atom(f).clone()).collect();
        out.extend(self.static_atoms.iter().cloned());
        out.sort();
        out
    }
}

/// Applies `op` (an operator of `task`) to the packed state `from`, writing the successor into
/// `to` (same length), its derived facts evaluated.
#[inline]
pub(crate) fn apply_into(task: &Task, op: &Operator, from: &[u64], to: &mut [u64]) {
    apply_effects(op, from, to);
    task.axioms.evaluate(to);
}

/// Applies `op`'s effects to the packed state `from`, writing the successor into `to` (same
/// length). Conditions are evaluated on `from`; deletes are applied before adds, so an add wins.
#[inline]
fn apply_effects(op: &Operator, from: &[u64], to: &mut [u64]) {
    to.copy_from_slice(from);
    if op.conditional.is_empty() {
        for f in &op.del {
            set_bit(to, f.index(), false);
        }
        for f in &op.add {
            set_bit(to, f.index(), true);
        }
        return;
    }
    let fired: Vec<&ConditionalEffect> =
        op.conditional.iter().filter(|ce| ce.condition.holds_in(from)).collect();
    for f in op.del.iter().chain(fired.iter().flat_map(|ce| ce.del.iter())) {
        set_bit(to, f.index(), false);
    }
    for f in op.add.iter().chain(fired.iter().flat_map(|ce| ce.add.iter())) {
        set_bit(to, f.index(), true);
    }
}
