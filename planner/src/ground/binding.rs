//! Binding the variables of a schema to objects, shared by the reachability join and by
//! instantiation: a binding is one object id per variable of the action, `UNBOUND` where free.

use std::collections::HashSet;

use super::formula::{Argument, Literal};
use super::normalise::Variable;
use super::symbols::ObjectSet;

/// The object id of a variable not bound yet.
pub(super) const UNBOUND: u32 = u32::MAX;

/// A positive atom of a rule body or of an effect condition: what a join matches against the
/// reached atoms.
#[derive(Debug, Clone)]
pub(super) struct BodyAtom {
    pub(super) predicate: u32,
    pub(super) args: Vec<Argument>,
}

/// Binds the atom pattern `pattern` (over `variables`) to the tuple `args`; false when they do
/// not match or a variable's type excludes the object. Leaves partial bindings on failure:
/// callers undo them with [`reset`].
pub(super) fn unify(
    variables: &[Variable],
    object_sets: &[ObjectSet],
    pattern: &[Argument],
    args: &[u32],
    binding: &mut [u32],
) -> bool {
    if pattern.len() != args.len() {
        return false;
    }
    for (t, &o) in pattern.iter().zip(args) {
        match *t {
            Argument::Object(c) if c != o => return false,
            Argument::Object(_) => {}
            Argument::Variable(v) => {
                let b = &mut binding[v as usize];
                if *b == UNBOUND {
                    if !object_sets[variables[v as usize].object_set as usize].mask[o as usize] {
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

/// Bit i set when argument i is a variable unbound in `binding` (arities stay far below 64).
pub(super) fn unbound_mask(args: &[Argument], binding: &[u32]) -> u64 {
    let mut mask = 0u64;
    for (i, t) in args.iter().enumerate().take(64) {
        if let Argument::Variable(v) = t
            && binding[*v as usize] == UNBOUND
        {
            mask |= 1 << i;
        }
    }
    mask
}

/// Unbinds the variables of `mask` (undoing a failed or finished unification).
pub(super) fn reset(args: &[Argument], mask: u64, binding: &mut [u32]) {
    for (i, t) in args.iter().enumerate().take(64) {
        if mask >> i & 1 == 1
            && let Argument::Variable(v) = t
        {
            binding[*v as usize] = UNBOUND;
        }
    }
}

/// Positive atoms (joined) and the rest (filters) of a conjunction; `InPlay` literals are
/// dropped, their variables being bound over their types anyway.
pub(super) fn split_literals(literals: &[Literal]) -> (Vec<BodyAtom>, Vec<Literal>) {
    let mut body = Vec::new();
    let mut filters = Vec::new();
    for l in literals {
        match l {
            Literal::Atom { predicate, args, positive: true } => {
                body.push(BodyAtom { predicate: *predicate, args: args.clone() })
            }
            Literal::InPlay { .. } => {}
            other => filters.push(other.clone()),
        }
    }
    (body, filters)
}

/// Whether the filters hold under a complete `binding`: equalities, and negative atoms of
/// static predicates (against the initial atoms `static_init`). Negative fluent atoms are
/// relaxed away here and checked in the operator's precondition.
pub(super) fn filters_hold(
    filters: &[Literal],
    binding: &[u32],
    fluent: &[bool],
    static_init: &[HashSet<Vec<u32>>],
) -> bool {
    filters.iter().all(|f| match f {
        Literal::Equality { left, right, positive } => {
            (left.value(binding) == right.value(binding)) == *positive
        }
        Literal::Atom { predicate, args, positive: false } if !fluent[*predicate as usize] => {
            let args: Vec<u32> = args.iter().map(|a| a.value(binding)).collect();
            !static_init[*predicate as usize].contains(&args)
        }
        _ => true,
    })
}
