//! Pruning of symmetric successors by interchangeable objects.
//!
//! Two objects are *interchangeable* when swapping their names maps the task onto itself: every
//! fact and operator onto one of the task (same cost, same preconditions and effects, renamed),
//! the initial state and the goal onto themselves. Interchangeability is an equivalence relation
//! (the swaps (a b) and (b c) give (a c) = (a b)(b c)(a b)), so the objects fall into classes,
//! found once per task by testing each object against one member of each class so far.
//!
//! In a state `s`, the members of a class whose facts in `s` look alike (swapping two of them
//! maps `s` onto itself) form a sub-class, and every permutation within the sub-classes maps `s`,
//! the goal and the applicable operators onto themselves. Two operators one such permutation
//! maps onto each other lead to symmetric states, each reaching the goal as cheaply as the other,
//! so only one per orbit is kept: the one whose arguments are the lexicographically first image
//! (each argument the lowest-ranked member of its sub-class that no earlier argument took). This
//! keeps plans and optimal costs (a plan through a pruned successor maps onto one through the
//! kept successor), is deterministic, and needs no change to how plans are read off the search.
//! On childsnack, where all sandwiches, all gluten-free breads and so on are interchangeable,
//! one `make` of each kind is tried instead of hundreds.
//!
//! Only classes whose members never share a fact are used ("simple" classes): then the swap of
//! two members maps each one's facts onto the other's position by position, and a state's
//! sub-classes are found by comparing each member's row of fact bits.

use std::collections::{BTreeMap, HashMap};

use crate::task::{ConditionalEffect, FactId, Literals, OpId, Task, bit};

/// Object symmetry tests give up beyond this many fact and operator comparisons (a large task
/// with many alike but not interchangeable objects), leaving the remaining objects alone.
const WORK_BUDGET: u64 = 20_000_000;

/// No sub-class: the object is in no class, or alone in its sub-class in this state.
const NONE: u32 = u32::MAX;

/// A task's classes of interchangeable objects and the per-state pruning by them.
#[derive(Debug, Default)]
pub(crate) struct Symmetry {
    /// The simple classes (at least two members each).
    classes: Vec<Class>,
    /// Per operator, its arguments as object ids ([`NONE`] where the object is in no class).
    op_args: Vec<Vec<u32>>,
    /// Per object: its sub-class in the state last expanded, its rank within it, and the size.
    sub: Vec<u32>,
    rank: Vec<u32>,
    sub_size: Vec<u32>,
    /// Scratch: the members' rows of fact bits, and members in row order.
    rows: Vec<u64>,
    order: Vec<u32>,
}

/// Rounds of [`Symmetry::canonical`] over all classes at most: sorting one class's members moves
/// the facts another class's rows read, so the rows are sorted again until nothing moves.
const CANONICAL_ROUNDS: usize = 4;

/// A simple class of interchangeable objects.
#[derive(Debug)]
struct Class {
    /// The members (object ids, increasing).
    members: Vec<u32>,
    /// Per member, its facts, aligned: the swap of two members maps `facts[i][j]` of one onto
    /// `facts[i][j]` of the other.
    facts: Vec<Vec<FactId>>,
}

/// Interned names of the task's facts and operators.
struct Index {
    fact_pred: Vec<u32>,
    fact_args: Vec<Vec<u32>>,
    facts: HashMap<(u32, Vec<u32>), FactId>,
    op_name: Vec<u32>,
    op_args: Vec<Vec<u32>>,
    /// Per (name, arguments), the operators with them (several when a disjunction was split).
    ops: HashMap<(u32, Vec<u32>), Vec<OpId>>,
    /// Per object, the facts and the operators (by arguments or by any fact) mentioning it.
    facts_of: Vec<Vec<FactId>>,
    ops_of: Vec<Vec<OpId>>,
    init: Vec<bool>,
    goal_pos: Vec<bool>,
    goal_neg: Vec<bool>,
}

impl Index {
    fn new(task: &Task) -> Self {
        let mut names: HashMap<String, u32> = HashMap::new();
        let mut objects: HashMap<String, u32> = HashMap::new();
        let intern = |map: &mut HashMap<String, u32>, s: &str| {
            let n = map.len() as u32;
            *map.entry(s.to_owned()).or_insert(n)
        };
        let mut fact_pred = Vec::new();
        let mut fact_args = Vec::new();
        for atom in task.atoms() {
            fact_pred.push(intern(&mut names, &atom.predicate));
            fact_args.push(atom.args.iter().map(|a| intern(&mut objects, a)).collect::<Vec<_>>());
        }
        let mut op_name = Vec::new();
        let mut op_args = Vec::new();
        for o in task.operators() {
            // Operator names get their own prefix so they never meet a predicate's id.
            op_name.push(intern(&mut names, &format!("op {}", o.name)));
            op_args.push(o.args.iter().map(|a| intern(&mut objects, a)).collect::<Vec<_>>());
        }
        let n = objects.len();
        let mut facts_of = vec![Vec::new(); n];
        let mut facts = HashMap::new();
        for (i, args) in fact_args.iter().enumerate() {
            let f = FactId(i as u32);
            facts.insert((fact_pred[i], args.clone()), f);
            for &a in dedup(args).iter() {
                facts_of[a as usize].push(f);
            }
        }
        let mut ops: HashMap<(u32, Vec<u32>), Vec<OpId>> = HashMap::new();
        let mut ops_of = vec![Vec::new(); n];
        for (i, o) in task.operators().iter().enumerate() {
            let id = OpId(i as u32);
            ops.entry((op_name[i], op_args[i].clone())).or_default().push(id);
            let mut mentioned = op_args[i].clone();
            for f in op_facts(o) {
                mentioned.extend_from_slice(&fact_args[f.index()]);
            }
            for a in dedup(&mentioned) {
                ops_of[a as usize].push(id);
            }
        }
        let mut init = vec![false; task.num_facts()];
        for f in task.initial_state().facts() {
            init[f.index()] = true;
        }
        let mut goal_pos = vec![false; task.num_facts()];
        let mut goal_neg = vec![false; task.num_facts()];
        for f in &task.goal().pos {
            goal_pos[f.index()] = true;
        }
        for f in &task.goal().neg {
            goal_neg[f.index()] = true;
        }
        Self {
            fact_pred,
            fact_args,
            facts,
            op_name,
            op_args,
            ops,
            facts_of,
            ops_of,
            init,
            goal_pos,
            goal_neg,
        }
    }

    /// The image of fact `f` under the swap of objects `a` and `b`, if it is a fact.
    fn swap_fact(&self, f: FactId, a: u32, b: u32) -> Option<FactId> {
        let args = self.fact_args[f.index()].iter().map(|&x| swap(x, a, b)).collect();
        self.facts.get(&(self.fact_pred[f.index()], args)).copied()
    }

    /// Whether swapping objects `a` and `b` maps the task onto itself; `work` counts comparisons.
    fn interchangeable(&self, task: &Task, a: u32, b: u32, work: &mut u64) -> bool {
        for &f in self.facts_of[a as usize].iter().chain(&self.facts_of[b as usize]) {
            *work += 1;
            let Some(g) = self.swap_fact(f, a, b) else { return false };
            let (i, j) = (f.index(), g.index());
            if self.init[i] != self.init[j]
                || self.goal_pos[i] != self.goal_pos[j]
                || self.goal_neg[i] != self.goal_neg[j]
            {
                return false;
            }
        }
        for &o in self.ops_of[a as usize].iter().chain(&self.ops_of[b as usize]) {
            *work += 1;
            let i = o.index();
            let args: Vec<u32> = self.op_args[i].iter().map(|&x| swap(x, a, b)).collect();
            let Some(image) = self.ops.get(&(self.op_name[i], args)) else { return false };
            let Some(same) = self.ops.get(&(self.op_name[i], self.op_args[i].clone())) else {
                return false;
            };
            // Split operators are matched by their position among those of the same name.
            let Some(&p) = same.iter().position(|&x| x == o).and_then(|p| image.get(p)) else {
                return false;
            };
            let (from, to) = (task.operator(o), task.operator(p));
            if from.cost != to.cost
                || !self.same_literals(&from.pre, &to.pre, a, b)
                || !self.same_facts(&from.add, &to.add, a, b)
                || !self.same_facts(&from.del, &to.del, a, b)
                || from.conditional.len() != to.conditional.len()
                || !from
                    .conditional
                    .iter()
                    .zip(&to.conditional)
                    .all(|(x, y)| self.same_effect(x, y, a, b))
            {
                return false;
            }
        }
        true
    }

    /// Whether `from`, swapped, is `to` as a set.
    fn same_facts(&self, from: &[FactId], to: &[FactId], a: u32, b: u32) -> bool {
        if from.len() != to.len() {
            return false;
        }
        let mut mapped = Vec::with_capacity(from.len());
        for &f in from {
            let Some(g) = self.swap_fact(f, a, b) else { return false };
            mapped.push(g);
        }
        mapped.sort_unstable();
        let mut to = to.to_vec();
        to.sort_unstable();
        mapped == to
    }

    fn same_literals(&self, from: &Literals, to: &Literals, a: u32, b: u32) -> bool {
        self.same_facts(&from.pos, &to.pos, a, b) && self.same_facts(&from.neg, &to.neg, a, b)
    }

    fn same_effect(&self, x: &ConditionalEffect, y: &ConditionalEffect, a: u32, b: u32) -> bool {
        self.same_literals(&x.condition, &y.condition, a, b)
            && self.same_facts(&x.add, &y.add, a, b)
            && self.same_facts(&x.del, &y.del, a, b)
    }
}

/// Every fact an operator's preconditions and effects mention.
fn op_facts(o: &crate::task::Operator) -> impl Iterator<Item = FactId> + '_ {
    let plain = o.pre.pos.iter().chain(&o.pre.neg).chain(&o.add).chain(&o.del);
    let conditional = o
        .conditional
        .iter()
        .flat_map(|c| c.condition.pos.iter().chain(&c.condition.neg).chain(&c.add).chain(&c.del));
    plain.chain(conditional).copied()
}

fn swap(x: u32, a: u32, b: u32) -> u32 {
    if x == a {
        b
    } else if x == b {
        a
    } else {
        x
    }
}

fn dedup(v: &[u32]) -> Vec<u32> {
    let mut v = v.to_vec();
    v.sort_unstable();
    v.dedup();
    v
}

impl Symmetry {
    /// The task's simple classes of interchangeable objects (none for most tasks).
    /// The classes of `task`; past `deadline` no more objects are compared (each left in a
    /// class of its own, as past the work budget), so the search sees the deadline at once.
    pub(crate) fn new(task: &Task, deadline: crate::limits::Deadline) -> Self {
        let index = Index::new(task);
        let n = index.facts_of.len();
        // Objects that differ in these counts cannot be interchangeable: only alike ones are
        // tested against each other.
        let mut alike: BTreeMap<(usize, usize, usize, usize), Vec<u32>> = BTreeMap::new();
        for x in 0..n {
            let facts = &index.facts_of[x];
            let key = (
                facts.len(),
                index.ops_of[x].len(),
                facts.iter().filter(|f| index.init[f.index()]).count(),
                facts.iter().filter(|f| index.goal_pos[f.index()]).count(),
            );
            alike.entry(key).or_default().push(x as u32);
        }
        let mut work = 0u64;
        let mut found: Vec<Vec<u32>> = Vec::new();
        // Axioms are not part of the operator graph the classes are tested on: a task with them
        // gets no classes.
        for group in alike.values().filter(|g| g.len() > 1 && task.axioms().is_empty()) {
            let mut classes: Vec<Vec<u32>> = Vec::new();
            for &x in group {
                let class = if work > WORK_BUDGET || deadline.passed() {
                    None
                } else {
                    classes.iter().position(|c| index.interchangeable(task, c[0], x, &mut work))
                };
                match class {
                    Some(c) => classes[c].push(x),
                    None => classes.push(vec![x]),
                }
            }
            found.extend(classes.into_iter().filter(|c| c.len() > 1));
        }
        found.sort();
        let classes: Vec<Class> =
            found.into_iter().filter_map(|members| simple_class(&index, members)).collect();
        let mut in_class = vec![false; n];
        for c in &classes {
            for &m in &c.members {
                in_class[m as usize] = true;
            }
        }
        let op_args = index
            .op_args
            .iter()
            .map(|args| args.iter().map(|&x| if in_class[x as usize] { x } else { NONE }).collect())
            .collect();
        Self {
            classes,
            op_args,
            sub: vec![NONE; n],
            rank: vec![0; n],
            sub_size: vec![0; n],
            rows: Vec::new(),
            order: Vec::new(),
        }
    }

    /// Whether the task has interchangeable objects (otherwise [`Symmetry::prune`] keeps all).
    pub(crate) fn is_trivial(&self) -> bool {
        self.classes.is_empty()
    }

    /// The number of classes of interchangeable objects.
    #[cfg(test)]
    pub(crate) fn classes(&self) -> usize {
        self.classes.len()
    }

    /// Writes into `out` a state symmetric to `state` (an image under a permutation within the
    /// classes) in which each class's members are sorted by their rows of fact bits: states that
    /// differ only by interchangeable objects mostly get the same image, so a search that keeps
    /// one state per image does not search the same situation again under other names. Greedy
    /// (classes sorted in turn, a few rounds), so some symmetric states keep different images;
    /// that only leaves duplicates, never merges states that are not symmetric.
    pub(crate) fn canonical(&mut self, state: &[u64], out: &mut [u64]) {
        out.copy_from_slice(state);
        for _ in 0..CANONICAL_ROUNDS {
            let mut moved = false;
            for c in &self.classes {
                let width = sort_members(c, out, &mut self.rows, &mut self.order);
                let rows = &self.rows;
                let row = |i: u32| &rows[i as usize * width..(i as usize + 1) * width];
                if self.order.iter().enumerate().all(|(p, &i)| p as u32 == i) {
                    continue;
                }
                moved = true;
                // Member order[p]'s facts become member p's.
                for (p, &i) in self.order.iter().enumerate() {
                    let r = row(i);
                    for (j, f) in c.facts[p].iter().enumerate() {
                        crate::task::set_bit(out, f.index(), r[j / 64] >> (j % 64) & 1 == 1);
                    }
                }
            }
            if !moved {
                break;
            }
        }
    }

    /// Removes from `applicable` (the operators applicable in `state`) every operator that a
    /// permutation fixing `state` maps onto an earlier-ranked one; returns how many it removed.
    pub(crate) fn prune(&mut self, state: &[u64], applicable: &mut Vec<OpId>) -> usize {
        if self.classes.is_empty() {
            return 0;
        }
        let mut next_sub = 0u32;
        for c in &self.classes {
            let width = sort_members(c, state, &mut self.rows, &mut self.order);
            let rows = &self.rows;
            let row = |i: u32| &rows[i as usize * width..(i as usize + 1) * width];
            let mut k = 0;
            while k < self.order.len() {
                let mut end = k + 1;
                while end < self.order.len() && row(self.order[end]) == row(self.order[k]) {
                    end += 1;
                }
                for (r, &i) in self.order[k..end].iter().enumerate() {
                    let m = c.members[i as usize] as usize;
                    self.sub[m] = next_sub;
                    self.rank[m] = r as u32;
                    self.sub_size[m] = (end - k) as u32;
                }
                next_sub += 1;
                k = end;
            }
        }
        let before = applicable.len();
        let (op_args, sub, rank, sub_size) = (&self.op_args, &self.sub, &self.rank, &self.sub_size);
        applicable.retain(|op| {
            let args = &op_args[op.index()];
            args.iter().enumerate().all(|(i, &x)| {
                if x == NONE || sub_size[x as usize] < 2 || args[..i].contains(&x) {
                    return true;
                }
                // Canonical: x is the lowest-ranked member of its sub-class not taken by an
                // earlier, different argument.
                let s = sub[x as usize];
                let taken = (0..i)
                    .filter(|&j| {
                        let y = args[j];
                        y != NONE && sub[y as usize] == s && !args[..j].contains(&y)
                    })
                    .count();
                rank[x as usize] as usize == taken
            })
        });
        before - applicable.len()
    }
}

/// Fills `rows` with each member's row of fact bits in `state` and `order` with the members'
/// positions sorted by row; returns the words per row. Stable: members with equal rows stay in
/// increasing order, which gives their ranks.
fn sort_members(c: &Class, state: &[u64], rows: &mut Vec<u64>, order: &mut Vec<u32>) -> usize {
    let width = c.facts[0].len().div_ceil(64).max(1);
    fill_rows(c, state, width, rows);
    let row = |i: u32| &rows[i as usize * width..(i as usize + 1) * width];
    order.clear();
    order.extend(0..c.members.len() as u32);
    order.sort_by(|&i, &j| row(i).cmp(row(j)));
    width
}

/// Each member's row of fact bits in `state`, `width` words each.
fn fill_rows(c: &Class, state: &[u64], width: usize, rows: &mut Vec<u64>) {
    rows.clear();
    for facts in &c.facts {
        let at = rows.len();
        rows.resize(at + width, 0);
        for (j, f) in facts.iter().enumerate() {
            if bit(state, f.index()) {
                rows[at + j / 64] |= 1 << (j % 64);
            }
        }
    }
}

/// The class with its aligned fact rows, if no fact mentions two of its members.
fn simple_class(index: &Index, members: Vec<u32>) -> Option<Class> {
    let rep = members[0];
    let shared = index.facts_of[rep as usize]
        .iter()
        .any(|f| index.fact_args[f.index()].iter().any(|&x| x != rep && members.contains(&x)));
    if shared {
        return None;
    }
    let base: Vec<FactId> = index.facts_of[rep as usize].clone();
    let mut facts = Vec::with_capacity(members.len());
    for &m in &members {
        let row: Option<Vec<FactId>> = base.iter().map(|&f| index.swap_fact(f, rep, m)).collect();
        facts.push(row?);
    }
    Some(Class { members, facts })
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::Symmetry;
    use crate::limits::Limits;
    use crate::search::{SearchConfig, search};
    use crate::task::{OpId, Task};

    fn task(problem: &str) -> Task {
        let (domain, problem) = crate::load(Path::new(problem), None).expect("a stored problem");
        crate::ground::ground(&domain, &problem).expect("it grounds").0
    }

    fn applicable(task: &Task, words: &[u64]) -> Vec<OpId> {
        (0..task.operators().len() as u32)
            .map(OpId)
            .filter(|&o| task.operator(o).pre.holds_in(words))
            .collect()
    }

    fn labels(task: &Task, ops: &[OpId]) -> Vec<String> {
        ops.iter().map(|&o| task.operator(o).label()).collect()
    }

    /// Gripper's balls and grippers are interchangeable; at the start only one pick is kept,
    /// of the first ball with the first gripper, besides the two moves.
    #[test]
    fn one_pick_is_kept_of_the_symmetric_ones() {
        let task = task("../domains/gripper/p02.pddl");
        let mut symmetry = Symmetry::new(&task, crate::limits::Deadline::default());
        assert_eq!(symmetry.classes(), 2);
        let init = task.initial_state().words();
        let mut ops = applicable(&task, init);
        assert_eq!(ops.len(), 10, "{:?}", labels(&task, &ops));
        assert_eq!(symmetry.prune(init, &mut ops), 7);
        let kept = labels(&task, &ops);
        assert!(kept.iter().filter(|l| l.starts_with("(pick")).count() == 1, "{kept:?}");
        assert!(kept.iter().any(|l| l.starts_with("(move")), "{kept:?}");
    }

    /// Picking any ball with any gripper gives states with one image; carrying one ball to the
    /// other room does not.
    #[test]
    fn symmetric_states_share_their_image() {
        let task = task("../domains/gripper/p02.pddl");
        let mut symmetry = Symmetry::new(&task, crate::limits::Deadline::default());
        let init = task.initial_state();
        let after = |steps: &[(&str, &[&str])]| {
            let mut state = init.clone();
            for (name, args) in steps {
                let op = task.find_applicable(&state, name, args).expect("applicable");
                state = task.apply(&state, op);
            }
            state
        };
        let mut image = |state: &crate::task::State| {
            let mut out = vec![0; state.words().len()];
            symmetry.canonical(state.words(), &mut out);
            out
        };
        let a = image(&after(&[("pick", &["ball1", "rooma", "left"])]));
        let b = image(&after(&[("pick", &["ball3", "rooma", "right"])]));
        let moved =
            image(&after(&[("pick", &["ball3", "rooma", "right"]), ("move", &["rooma", "roomb"])]));
        assert_eq!(a, b);
        assert_ne!(a, moved);
        assert_ne!(a, image(init));
    }

    /// Blocks with different goals are not interchangeable: nothing is pruned.
    #[test]
    fn distinct_objects_form_no_class() {
        let task = task("../domains/blocksworld/p01.pddl");
        assert!(Symmetry::new(&task, crate::limits::Deadline::default()).is_trivial());
    }

    /// With the pruning, the searches keep their plan costs: A* still finds gripper's optimum
    /// (11 steps for 4 balls), and the default search solves childsnack with a valid plan.
    #[test]
    fn pruned_searches_keep_costs_and_valid_plans() {
        let gripper = task("../domains/gripper/p02.pddl");
        let optimal = search(&gripper, &SearchConfig::optimal(), &Limits::new());
        assert_eq!(optimal.outcome.plan().map(|p| p.cost), Some(11));
        assert!(optimal.stats.symmetric_pruned > 0);
        let path = Path::new("../domains/childsnack/p01.pddl");
        let snack = task("../domains/childsnack/p01.pddl");
        let result = search(&snack, &SearchConfig::satisficing(), &Limits::new());
        let plan = result.outcome.plan().expect("childsnack p01 is solvable");
        assert!(result.stats.symmetric_pruned > 0);
        let (domain, problem) = crate::load(path, None).expect("a stored problem");
        let source = crate::error::Source::new("plan", plan.to_ipc());
        let lines = crate::validate::parse_plan(&source).expect("an IPC plan");
        let validation = crate::validate(&domain, &problem, &lines).expect("it validates");
        assert!(validation.is_valid(), "{validation:?}");
    }
}
