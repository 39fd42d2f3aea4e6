//! The YAML form of domains and problems: serde on the AST itself, so both forms are one model.
//!
//! The top level is a mapping with `domain:` and/or `problem:` ([`Document`]). Enums are written
//! as single-key mappings (`and: [...]`, `not: {atom: lit ?s}`, `add: hot ?f`), atoms as one
//! string `"predicate arg ..."` with `?` on variables, and typed names as `{name, type}` where
//! `type` is a string or, for `either`, a list. Unknown keys are errors. Names are lower-cased
//! on reading, as in PDDL. In YAML's flow style (`{...}`, `[...]`) a `?variable` must be quoted,
//! since `?` is an indicator there; the block style `planner convert` writes needs no quotes.

use crate::ast::{
    Atom, Condition, CostExpr, Document, Effect, FunctionTerm, InitFact, Span, Term, TypedName,
};
use crate::error::{Error, Source};

/// Parses YAML text holding a domain, a problem, or both.
pub fn parse_yaml(source: &Source) -> Result<Document, Error> {
    if source.text().lines().all(|l| {
        let l = l.trim_start();
        l.is_empty() || l.starts_with('#') || l == "---"
    }) {
        return Err(Error::Empty { file: source.name().to_owned() });
    }
    let mut document: Document = located_text::from_yaml_with(source.text(), |d| {
        serde_yaml::with::singleton_map_recursive::deserialize(d)
    })
    .map_err(|error| yaml_error(source, error))?;
    if document.domain.is_none() && document.problem.is_none() {
        let (src, span) = source.at(Span::UNKNOWN, "");
        return Err(Error::Yaml {
            message: "expected a mapping with `domain:` and/or `problem:`".to_owned(),
            src,
            span,
        });
    }
    lower_case(&mut document);
    Ok(document)
}

/// A document as YAML text.
pub fn to_yaml(document: &Document) -> Result<String, Error> {
    let mut out = Vec::new();
    let mut serializer = serde_yaml::Serializer::new(&mut out);
    serde_yaml::with::singleton_map_recursive::serialize(document, &mut serializer).map_err(
        |error| Error::Definition {
            file: "<yaml output>".to_owned(),
            message: format!("cannot write YAML: {error}"),
        },
    )?;
    String::from_utf8(out).map_err(|error| Error::Definition {
        file: "<yaml output>".to_owned(),
        message: format!("YAML output is not UTF-8: {error}"),
    })
}

/// A YAML error at its place, one character long (the report underlines it).
fn yaml_error(source: &Source, error: located_text::YamlError) -> Error {
    let offset = error.place.offset.min(source.text().len());
    let len = source.text()[offset..].chars().next().map_or(0, char::len_utf8);
    let (src, span) = source.at(Span::new(offset, offset + len), "");
    Error::Yaml { message: error.message, src, span }
}

/// Lower-cases every name, so YAML and PDDL agree (PDDL is case-insensitive).
fn lower_case(document: &mut Document) {
    fn name(s: &mut String) {
        if s.chars().any(char::is_uppercase) {
            *s = s.to_lowercase();
        }
    }
    fn typed(list: &mut [TypedName]) {
        for t in list {
            name(&mut t.name);
            let names: Vec<String> = t.ty.names().iter().map(|n| n.to_lowercase()).collect();
            if let Some(ty) = crate::ast::TypeRef::either(names) {
                t.ty = ty;
            }
        }
    }
    fn term(t: &mut Term) {
        match t {
            Term::Variable(s) | Term::Constant(s) => name(s),
        }
    }
    fn atom(a: &mut Atom) {
        name(&mut a.predicate);
        a.terms.iter_mut().for_each(term);
    }
    fn function(f: &mut FunctionTerm) {
        name(&mut f.function);
        f.terms.iter_mut().for_each(term);
    }
    fn condition(c: &mut Condition) {
        match c {
            Condition::True => {}
            Condition::And(parts) | Condition::Or(parts) => parts.iter_mut().for_each(condition),
            Condition::Not(inner) => condition(inner),
            Condition::Imply(a, b) => {
                condition(a);
                condition(b);
            }
            Condition::Exists { variables, condition: inner }
            | Condition::Forall { variables, condition: inner } => {
                typed(variables);
                condition(inner);
            }
            Condition::Atom(a) => atom(a),
            Condition::Equals { left, right, .. } => {
                term(left);
                term(right);
            }
        }
    }
    fn effect(e: &mut Effect) {
        match e {
            Effect::Add(a) | Effect::Delete(a) => atom(a),
            Effect::Forall { variables, effects } => {
                typed(variables);
                effects.iter_mut().for_each(effect);
            }
            Effect::When { condition: c, effects } => {
                condition(c);
                effects.iter_mut().for_each(effect);
            }
            Effect::IncreaseTotalCost(CostExpr::Function(f)) => function(f),
            Effect::IncreaseTotalCost(CostExpr::Number(_)) => {}
        }
    }
    if let Some(domain) = &mut document.domain {
        name(&mut domain.name);
        for t in &mut domain.types {
            name(&mut t.name);
            t.parents.iter_mut().for_each(name);
        }
        typed(&mut domain.constants);
        for p in &mut domain.predicates {
            name(&mut p.name);
            typed(&mut p.parameters);
        }
        for f in &mut domain.functions {
            name(&mut f.name);
            typed(&mut f.parameters);
        }
        for a in &mut domain.actions {
            name(&mut a.name);
            typed(&mut a.parameters);
            condition(&mut a.precondition);
            a.effect.iter_mut().for_each(effect);
        }
    }
    if let Some(problem) = &mut document.problem {
        name(&mut problem.name);
        name(&mut problem.domain);
        typed(&mut problem.objects);
        for fact in &mut problem.init {
            match fact {
                InitFact::Atom(a) => atom(a),
                InitFact::Value { function: f, .. } => function(f),
            }
        }
        condition(&mut problem.goal);
    }
}
