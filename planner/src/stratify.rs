//! Stratification of derived predicates: each gets a layer such that a rule's head is in a
//! layer no lower than every derived predicate its body uses positively and strictly higher
//! than every one it uses negatively. Evaluating the layers bottom up, each to its least
//! fixpoint, gives negation as failure its meaning (as Fast Downward's axiom evaluator does).
//! No such layers exist when a predicate depends on its own negation through a cycle.

use crate::ast::{Condition, DerivedRule, Domain, Span, TypeRef, TypedName};

/// The layer of each of `n` derived predicates given the dependencies `(body, head, negative)`
/// among them; `Err(p)` names a predicate on a cycle through a negative dependency.
pub(crate) fn layers(n: usize, edges: &[(usize, usize, bool)]) -> Result<Vec<usize>, usize> {
    let mut layer = vec![0usize; n];
    // A longest-path relaxation: a stratifiable program settles within n rounds, and a cycle
    // through a negative edge raises a layer past n - 1.
    for _ in 0..=n {
        let mut changed = false;
        for &(body, head, negative) in edges {
            let need = layer[body] + usize::from(negative);
            if layer[head] < need {
                layer[head] = need;
                if need >= n {
                    return Err(head);
                }
                changed = true;
            }
        }
        if !changed {
            return Ok(layer);
        }
    }
    // Not reached: a layer above n - 1 returns early.
    Err(0)
}

/// The derived predicates `condition` uses, with whether each use is negative (under an odd
/// number of `not`s and `imply` antecedents), pushed onto `out` as indexes into `derived`.
pub(crate) fn uses(
    condition: &Condition,
    derived: &[&str],
    negative: bool,
    out: &mut Vec<(usize, bool)>,
) {
    match condition {
        Condition::True | Condition::Equals { .. } => {}
        Condition::And(parts) | Condition::Or(parts) => {
            parts.iter().for_each(|c| uses(c, derived, negative, out))
        }
        Condition::Not(inner) => uses(inner, derived, !negative, out),
        Condition::Imply(a, b) => {
            uses(a, derived, !negative, out);
            uses(b, derived, negative, out);
        }
        Condition::Exists { condition, .. } | Condition::Forall { condition, .. } => {
            uses(condition, derived, negative, out)
        }
        Condition::Atom(a) => {
            if let Some(i) = derived.iter().position(|d| *d == a.predicate) {
                out.push((i, negative));
            }
        }
    }
}

/// The domain's derived rules cannot be stratified: the predicate on a negative cycle and the
/// first rule for it.
pub(crate) struct Unstratifiable {
    pub(crate) predicate: String,
    pub(crate) span: Span,
}

/// The domain's derived predicates, sorted, and the layer of each ([`layers`]' answer: `Err`
/// names the predicate on a negative cycle). The domain check and the validator stratify with
/// it.
pub(crate) fn rule_layers(domain: &Domain) -> (Vec<&str>, Result<Vec<usize>, usize>) {
    let mut names: Vec<&str> = domain.derived.iter().map(|r| r.predicate.as_str()).collect();
    names.sort_unstable();
    names.dedup();
    let mut edges = Vec::new();
    let mut found = Vec::new();
    for rule in &domain.derived {
        let head = names.iter().position(|n| *n == rule.predicate).unwrap_or_default();
        found.clear();
        uses(&rule.condition, &names, false, &mut found);
        edges.extend(found.iter().map(|&(body, negative)| (body, head, negative)));
    }
    let layer = layers(names.len(), &edges);
    (names, layer)
}

/// A rule's head variables, typed as the predicate's declaration where the head leaves them
/// untyped (`object`): the grounder and the validator read a rule's parameters through it.
pub(crate) fn head_parameters(domain: &Domain, rule: &DerivedRule) -> Vec<TypedName> {
    let declared = domain.predicate(&rule.predicate).map(|p| &p.parameters);
    rule.parameters
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let mut p = p.clone();
            if p.ty.names() == [TypeRef::OBJECT]
                && let Some(d) = declared.and_then(|d| d.get(i))
            {
                p.ty = d.ty.clone();
            }
            p
        })
        .collect()
}

/// Checks that the domain's derived predicates can be stratified.
pub(crate) fn check(domain: &Domain) -> Result<(), Unstratifiable> {
    let (names, layers) = rule_layers(domain);
    layers.map(|_| ()).map_err(|p| {
        let predicate = names[p].to_owned();
        let span = domain
            .derived
            .iter()
            .find(|r| r.predicate == predicate)
            .map(|r| r.span)
            .unwrap_or_default();
        Unstratifiable { predicate, span }
    })
}
