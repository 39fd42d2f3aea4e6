//! Conditions after normalisation: arguments are action variables or objects by id, formulas
//! are in negation normal form with quantifiers resolved, and [`dnf`] turns them into the
//! conjunctions of literals that grounding works on.

use std::collections::HashSet;

use super::unsupported;
use crate::error::Error;

/// Disjunctive normal forms larger than this are refused rather than built.
pub(super) const MAX_DNF: usize = 4096;

/// An argument of a normalised atom: a variable of the action (by index into its variable
/// table) or an object (by id).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(super) enum Argument {
    Variable(u32),
    Object(u32),
}

impl Argument {
    /// The object this argument stands for under `binding` (variable index -> object id).
    #[inline]
    pub(super) fn value(self, binding: &[u32]) -> u32 {
        match self {
            Argument::Object(o) => o,
            Argument::Variable(v) => binding[v as usize],
        }
    }
}

/// A literal of a normalised condition.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub(super) enum Literal {
    /// A (possibly negated) atom.
    Atom { predicate: u32, args: Vec<Argument>, positive: bool },
    /// A (possibly negated) equality of two arguments.
    Equality { left: Argument, right: Argument, positive: bool },
    /// The variable is in play (an existential variable: it must range over its type).
    InPlay { variable: u32 },
}

impl Literal {
    /// The variables the literal mentions, in argument order.
    pub(super) fn variables(&self) -> Vec<u32> {
        match self {
            Literal::Atom { args, .. } => variables_of(args).collect(),
            Literal::Equality { left, right, .. } => variables_of(&[*left, *right]).collect(),
            Literal::InPlay { variable } => vec![*variable],
        }
    }
}

/// A condition in negation normal form, quantifiers resolved.
#[derive(Debug, Clone)]
pub(super) enum Formula {
    True,
    False,
    Literal(Literal),
    And(Vec<Formula>),
    Or(Vec<Formula>),
}

impl Formula {
    /// `True` when `holds`, else `False`.
    pub(super) fn constant(holds: bool) -> Self {
        if holds { Formula::True } else { Formula::False }
    }
}

/// The variables among `args`, in order.
pub(super) fn variables_of(args: &[Argument]) -> impl Iterator<Item = u32> + '_ {
    args.iter().filter_map(|t| match t {
        Argument::Variable(v) => Some(*v),
        Argument::Object(_) => None,
    })
}

/// The number of disjuncts of `f`'s DNF before simplification (saturating): what [`dnf`]
/// would build.
pub(super) fn dnf_size(f: &Formula) -> usize {
    match f {
        Formula::True | Formula::Literal(_) => 1,
        Formula::False => 0,
        Formula::Or(parts) => parts.iter().map(dnf_size).fold(0, usize::saturating_add),
        Formula::And(parts) => parts.iter().map(dnf_size).fold(1, usize::saturating_mul),
    }
}

/// Disjunctive normal form: a list of conjunctions (empty list: false), without contradictory
/// conjunctions (p and not p) or repeated literals.
pub(super) fn dnf(f: &Formula) -> Result<Vec<Vec<Literal>>, Error> {
    let out = match f {
        Formula::True => vec![Vec::new()],
        Formula::False => Vec::new(),
        Formula::Literal(l) => vec![vec![l.clone()]],
        Formula::Or(parts) => {
            let mut out = Vec::new();
            for p in parts {
                out.extend(dnf(p)?);
                if out.len() > MAX_DNF {
                    return Err(too_large());
                }
            }
            out
        }
        Formula::And(parts) => {
            let mut acc: Vec<Vec<Literal>> = vec![Vec::new()];
            for p in parts {
                let d = dnf(p)?;
                // One disjunct (a literal, most often): extended in place, so a goal of n
                // atoms is linear, not quadratic in copies (20,000 took 25 s).
                if let [single] = d.as_slice() {
                    for a in &mut acc {
                        a.extend(single.iter().cloned());
                    }
                    continue;
                }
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
    Ok(out
        .into_iter()
        .filter_map(|mut c| {
            let mut seen = HashSet::new();
            c.retain(|l| seen.insert(l.clone()));
            // Looked up in `seen`, not searched in `c`: linear in the conjunction's length.
            let contradictory = c.iter().any(|l| match l {
                Literal::Atom { predicate, args, positive } => seen.contains(&Literal::Atom {
                    predicate: *predicate,
                    args: args.clone(),
                    positive: !positive,
                }),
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
