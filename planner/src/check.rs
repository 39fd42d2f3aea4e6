//! Semantic checks before planning: every name declared once and defined where used, arities,
//! types, the type hierarchy acyclic, functions used as action costs only, the problem posed in
//! the domain loaded. The first error found is returned, located in its source.
//!
//! As Fast Downward, the checks do not enforce `:requirements` (requirements are inferred from
//! use) and do not type-check variables against predicate parameters (an ill-typed atom is merely
//! never true); they do type-check constants and objects, whose types are known.

use std::collections::{BTreeMap, BTreeSet};

use crate::ast::{
    Atom, Condition, CostExpr, Domain, Effect, FunctionTerm, InitFact, Problem, Span, TOTAL_COST,
    Term, TypeRef, TypedName,
};
use crate::error::{Error, NameKind, Source};

/// Checks a domain on its own.
pub fn check_domain(domain: &Domain, source: &Source) -> Result<(), Error> {
    let checker = Checker::new(domain, source, &[])?;
    checker.domain()
}

/// Checks a problem against its domain (which should have passed [`check_domain`]).
/// `source` is the problem's source.
pub fn check_problem(domain: &Domain, problem: &Problem, source: &Source) -> Result<(), Error> {
    let ctx = Locator { source };
    if problem.domain != domain.name {
        let (src, span) = source.at(problem.domain_span, &problem.domain);
        return Err(Error::DomainMismatch {
            problem_domain: problem.domain.clone(),
            domain: domain.name.clone(),
            src,
            span,
        });
    }
    // Objects: valid names, defined types, no duplicates among themselves. An object repeating
    // a domain constant with the same type is accepted (IPC files do this); with another type it
    // is a duplicate.
    let mut seen: BTreeMap<&str, &TypedName> = BTreeMap::new();
    for constant in &domain.constants {
        seen.insert(&constant.name, constant);
    }
    let constants: BTreeSet<&str> = domain.constants.iter().map(|c| c.name.as_str()).collect();
    let mut objects: Vec<TypedName> = domain.constants.clone();
    let domain_checker = Checker::new(domain, source, &[])?;
    for object in &problem.objects {
        ctx.name(&object.name, object.span, false)?;
        domain_checker.type_ref(&object.ty, object.span)?;
        if let Some(first) = seen.get(object.name.as_str()) {
            if !(constants.contains(object.name.as_str()) && first.ty == object.ty) {
                return Err(ctx.duplicate(NameKind::Object, &object.name, object.span, first.span));
            }
            continue;
        }
        seen.insert(&object.name, object);
        objects.push(object.clone());
    }
    let mut checker = Checker::new(domain, source, &objects)?;
    checker.object_kind = NameKind::Object;
    for fact in &problem.init {
        match fact {
            InitFact::Atom(atom) => {
                checker.atom(atom, &[])?;
                if domain.derived.iter().any(|r| r.predicate == atom.predicate) {
                    return Err(ctx.derived(
                        atom.span,
                        &applied_text(&atom.predicate, &atom.terms),
                        format!("`{}` is a derived predicate: its rules decide where it holds, so the initial state cannot list it", atom.predicate),
                    ));
                }
            }
            InitFact::Value { function, .. } => {
                if function.function == TOTAL_COST && !function.terms.is_empty() {
                    return Err(ctx.misuse(
                        function.span,
                        &function.function,
                        format!(
                            "`{TOTAL_COST}` takes no arguments, found {}",
                            function.terms.len()
                        ),
                    ));
                }
                checker.function_term(function, &[])?;
            }
        }
    }
    checker.condition(&problem.goal, &[])?;
    if problem.metric.is_some() && !domain.functions.iter().any(|f| f.name == TOTAL_COST) {
        return Err(ctx.misuse(
            problem.span,
            &problem.name,
            format!(
                "the metric minimizes `{TOTAL_COST}`, which the domain does not declare; expected `(:functions ({TOTAL_COST}) - number)` in the domain"
            ),
        ));
    }
    Ok(())
}

/// Builds located errors.
struct Locator<'s> {
    source: &'s Source,
}

impl Locator<'_> {
    fn first_span(&self, span: Span) -> Option<miette::SourceSpan> {
        span.is_known().then(|| (span.start, span.end - span.start).into())
    }

    fn duplicate(&self, kind: NameKind, name: &str, span: Span, first: Span) -> Error {
        // Without a location (YAML), the second declaration is the second place the name is.
        let span = if span.is_known() { span } else { self.source.find_word(name, 1) };
        let (src, here) = self.source.at(span, name);
        Error::Duplicate {
            kind,
            name: name.to_owned(),
            src,
            span: here,
            first: self.first_span(first),
        }
    }

    fn undefined(&self, kind: NameKind, name: &str, span: Span, expected: String) -> Error {
        self.undefined_in(kind, name, span, "", expected)
    }

    /// An undefined name inside `within` (the text of its atom, which locates it in YAML).
    fn undefined_in(
        &self,
        kind: NameKind,
        name: &str,
        span: Span,
        within: &str,
        expected: String,
    ) -> Error {
        let (src, span) = self.source.at_any(span, &[within, name]);
        Error::Undefined { kind, name: name.to_owned(), expected, src, span }
    }

    fn derived(&self, span: Span, hint: &str, message: String) -> Error {
        let (src, span) = self.source.at(span, hint);
        Error::Derived { message, src, span }
    }

    fn misuse(&self, span: Span, hint: &str, message: String) -> Error {
        let (src, span) = self.source.at(span, hint);
        Error::FunctionMisuse { message, src, span }
    }

    /// A PDDL name (or `?name` for a variable): what the grammar accepts, checked for YAML.
    fn name(&self, name: &str, span: Span, variable: bool) -> Result<(), Error> {
        let bare = if variable { name.strip_prefix('?') } else { Some(name) };
        let valid = bare.is_some_and(|bare| {
            let mut chars = bare.chars();
            chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                && chars.all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        });
        if valid {
            return Ok(());
        }
        let (src, span) = self.source.at(span, name);
        let expected = if variable {
            format!(
                "a variable: `?` then a letter, then letters, digits, `-` or `_`; found `{name}`"
            )
        } else {
            format!("a name: a letter, then letters, digits, `-` or `_`; found `{name}`")
        };
        Err(Error::Syntax { expected, src, span })
    }
}

/// `pred a ?b`: an atom as its YAML string, to find it in a YAML source.
fn applied_text(head: &str, terms: &[Term]) -> String {
    let mut text = head.to_owned();
    for term in terms {
        text.push(' ');
        text.push_str(term.name());
    }
    text
}

/// Lists names for an `expected ...` message, a few at most.
fn one_of<'a>(names: impl IntoIterator<Item = &'a str>, none: &str) -> String {
    let names: Vec<&str> = names.into_iter().collect();
    match names.len() {
        0 => none.to_owned(),
        1..=12 => format!("one of: {}", names.join(", ")),
        n => format!("one of: {}, ... ({n} in all)", names[..12].join(", ")),
    }
}

/// The names declared so far in one name space, to report the second declaration of one.
#[derive(Default)]
struct Names<'a> {
    first: BTreeMap<&'a str, Span>,
}

impl<'a> Names<'a> {
    /// Declares `name` (checking it is a valid name), or reports it declared twice.
    fn declare(
        &mut self,
        at: &Locator<'_>,
        kind: NameKind,
        name: &'a str,
        span: Span,
    ) -> Result<(), Error> {
        let variable = kind == NameKind::Parameter;
        at.name(name, span, variable)?;
        if let Some(&first) = self.first.get(name) {
            return Err(at.duplicate(kind, name, span, first));
        }
        self.first.insert(name, span);
        Ok(())
    }
}

struct Checker<'a> {
    domain: &'a Domain,
    at: Locator<'a>,
    types: BTreeSet<&'a str>,
    objects: BTreeMap<String, TypeRef>,
    /// `constant` in a domain, `object` in a problem, for messages.
    object_kind: NameKind,
}

impl<'a> Checker<'a> {
    fn new(domain: &'a Domain, source: &'a Source, objects: &[TypedName]) -> Result<Self, Error> {
        let mut types: BTreeSet<&str> = domain.types.iter().map(|t| t.name.as_str()).collect();
        types.insert(TypeRef::OBJECT);
        let objects = if objects.is_empty() { &domain.constants[..] } else { objects };
        Ok(Self {
            domain,
            at: Locator { source },
            types,
            objects: objects.iter().map(|o| (o.name.clone(), o.ty.clone())).collect(),
            object_kind: NameKind::Constant,
        })
    }

    fn domain(&self) -> Result<(), Error> {
        let domain = self.domain;
        self.at.name(&domain.name, domain.span, false)?;
        self.types()?;
        let mut constants = Names::default();
        for constant in &domain.constants {
            constants.declare(&self.at, NameKind::Constant, &constant.name, constant.span)?;
            self.type_ref(&constant.ty, constant.span)?;
        }
        let mut predicates = Names::default();
        for predicate in &domain.predicates {
            predicates.declare(&self.at, NameKind::Predicate, &predicate.name, predicate.span)?;
            // Repeated variables are accepted here, as in IPC files: `(in ?obj ?obj)`.
            self.parameters(&predicate.parameters, false)?;
        }
        // Functions and predicates share one name space (an atom could be either).
        let mut functions = predicates;
        for function in &domain.functions {
            functions.declare(&self.at, NameKind::Function, &function.name, function.span)?;
            if function.name == TOTAL_COST && !function.parameters.is_empty() {
                return Err(self.at.misuse(
                    function.span,
                    &function.name,
                    format!("`{TOTAL_COST}` is the plan's cost and takes no parameters; expected `({TOTAL_COST})`"),
                ));
            }
            self.parameters(&function.parameters, false)?;
        }
        let mut actions = Names::default();
        for action in &domain.actions {
            actions.declare(&self.at, NameKind::Action, &action.name, action.span)?;
            self.parameters(&action.parameters, true)?;
            let scope: Vec<&TypedName> = action.parameters.iter().collect();
            self.condition(&action.precondition, &scope)?;
            for effect in &action.effect {
                self.effect(effect, &scope)?;
            }
        }
        for rule in &domain.derived {
            self.parameters(&rule.parameters, true)?;
            let scope: Vec<&TypedName> = rule.parameters.iter().collect();
            let head = Atom {
                predicate: rule.predicate.clone(),
                terms: rule.parameters.iter().map(|p| Term::Variable(p.name.clone())).collect(),
                span: rule.span,
            };
            self.atom(&head, &scope)?;
            self.condition(&rule.condition, &scope)?;
        }
        if let Err(bad) = crate::stratify::check(domain) {
            return Err(self.at.derived(
                bad.span,
                &bad.predicate,
                format!("the derived predicate `{}` depends on its own negation (through `not`, `imply` or the rules of other derived predicates), so its rules cannot be evaluated in layers; expected rules in which no derived predicate depends negatively on itself", bad.predicate),
            ));
        }
        Ok(())
    }

    /// Types: valid unique names, defined parents, no cycle.
    fn types(&self) -> Result<(), Error> {
        let mut seen = Names::default();
        for decl in &self.domain.types {
            seen.declare(&self.at, NameKind::Type, &decl.name, decl.span)?;
            if decl.name == TypeRef::OBJECT && !decl.parents.is_empty() {
                let (src, span) = self.at.source.at(decl.span, &decl.name);
                return Err(Error::TypeCycle {
                    cycle: format!("object - {}", decl.parents.join(", ")),
                    src,
                    span,
                });
            }
            for parent in &decl.parents {
                if !self.types.contains(parent.as_str()) {
                    return Err(self.at.undefined(
                        NameKind::Type,
                        parent,
                        decl.span,
                        one_of(self.types.iter().copied(), "a declared type"),
                    ));
                }
            }
        }
        // A cycle: depth-first search over parent edges, colouring nodes.
        let parents: BTreeMap<&str, &[String]> =
            self.domain.types.iter().map(|t| (t.name.as_str(), t.parents.as_slice())).collect();
        let mut done: BTreeSet<&str> = BTreeSet::new();
        for decl in &self.domain.types {
            if let Some(cycle) = find_cycle(&decl.name, &parents, &mut done) {
                let first = self.domain.types.iter().find(|t| t.name == cycle[0]);
                let span = first.map_or(Span::UNKNOWN, |t| t.span);
                let (src, span) = self.at.source.at(span, cycle[0]);
                return Err(Error::TypeCycle { cycle: cycle.join(" - "), src, span });
            }
        }
        Ok(())
    }

    fn type_ref(&self, ty: &TypeRef, span: Span) -> Result<(), Error> {
        for name in ty.names() {
            if !self.types.contains(name.as_str()) {
                return Err(self.at.undefined(
                    NameKind::Type,
                    name,
                    span,
                    one_of(self.types.iter().copied(), "a declared type"),
                ));
            }
        }
        Ok(())
    }

    /// Parameter lists: variable names, defined types, and (for actions and quantifiers) no name
    /// twice.
    fn parameters(&self, parameters: &[TypedName], unique: bool) -> Result<(), Error> {
        let mut seen = Names::default();
        for parameter in parameters {
            if unique {
                seen.declare(&self.at, NameKind::Parameter, &parameter.name, parameter.span)?;
            } else {
                self.at.name(&parameter.name, parameter.span, true)?;
            }
            self.type_ref(&parameter.ty, parameter.span)?;
        }
        Ok(())
    }

    /// A term used in `within` (its atom's text, for locating it in YAML).
    fn term(
        &self,
        term: &Term,
        scope: &[&TypedName],
        span: Span,
        within: &str,
    ) -> Result<Option<TypeRef>, Error> {
        match term {
            Term::Variable(name) => {
                self.at.name(name, span, true)?;
                match scope.iter().rev().find(|p| p.name == *name) {
                    Some(p) => Ok(Some(p.ty.clone())),
                    None => Err(self.at.undefined_in(
                        NameKind::Variable,
                        name,
                        span,
                        within,
                        one_of(
                            scope.iter().map(|p| p.name.as_str()),
                            "no variable here (none is bound: a ground atom)",
                        ),
                    )),
                }
            }
            Term::Constant(name) => {
                self.at.name(name, span, false)?;
                match self.objects.get(name) {
                    Some(ty) => Ok(Some(ty.clone())),
                    None => Err(self.at.undefined_in(
                        self.object_kind,
                        name,
                        span,
                        within,
                        one_of(
                            self.objects.keys().map(String::as_str),
                            "a declared constant or object (none are declared)",
                        ),
                    )),
                }
            }
        }
    }

    fn atom(&self, atom: &Atom, scope: &[&TypedName]) -> Result<(), Error> {
        let within = applied_text(&atom.predicate, &atom.terms);
        let Some(predicate) = self.domain.predicate(&atom.predicate) else {
            if self.domain.functions.iter().any(|f| f.name == atom.predicate) {
                return Err(self.at.misuse(
                    atom.span,
                    &within,
                    format!("`{}` is a numeric function, used here as a predicate; expected a predicate", atom.predicate),
                ));
            }
            return Err(self.at.undefined_in(
                NameKind::Predicate,
                &atom.predicate,
                atom.span,
                &within,
                one_of(
                    self.domain.predicates.iter().map(|p| p.name.as_str()),
                    "a declared predicate (none are declared)",
                ),
            ));
        };
        self.arguments(
            NameKind::Predicate,
            &atom.predicate,
            &predicate.parameters,
            &atom.terms,
            (atom.span, &within),
            scope,
        )
    }

    /// The arguments of a predicate or function application: their number, each one defined,
    /// and constants of fitting types.
    fn arguments(
        &self,
        kind: NameKind,
        name: &str,
        parameters: &[TypedName],
        terms: &[Term],
        (span, within): (Span, &str),
        scope: &[&TypedName],
    ) -> Result<(), Error> {
        if parameters.len() != terms.len() {
            let (src, span) = self.at.source.at_any(span, &[within, name]);
            return Err(Error::Arity {
                kind,
                name: name.to_owned(),
                expected: parameters.len(),
                found: terms.len(),
                src,
                span,
            });
        }
        for (i, (term, parameter)) in terms.iter().zip(parameters).enumerate() {
            let ty = self.term(term, scope, span, within)?;
            if let (Term::Constant(constant), Some(ty)) = (term, ty) {
                self.fits(constant, &ty, &parameter.ty, span, within, || {
                    format!("argument {} of {kind} `{name}`", i + 1)
                })?;
            }
        }
        Ok(())
    }

    /// A constant of type `ty` passed where `expected` is wanted.
    fn fits(
        &self,
        name: &str,
        ty: &TypeRef,
        expected: &TypeRef,
        span: Span,
        within: &str,
        context: impl Fn() -> String,
    ) -> Result<(), Error> {
        let fits = ty
            .names()
            .iter()
            .all(|t| expected.names().iter().any(|e| self.domain.is_subtype(t, e)));
        if fits {
            return Ok(());
        }
        let (src, span) = self.at.source.at_any(span, &[within, name]);
        Err(Error::WrongType {
            name: name.to_owned(),
            found: ty.to_string(),
            expected: expected.to_string(),
            context: context(),
            src,
            span,
        })
    }

    fn function_term(&self, term: &FunctionTerm, scope: &[&TypedName]) -> Result<(), Error> {
        let within = applied_text(&term.function, &term.terms);
        let Some(function) = self.domain.functions.iter().find(|f| f.name == term.function) else {
            if self.domain.predicate(&term.function).is_some() {
                return Err(self.at.misuse(
                    term.span,
                    &within,
                    format!("`{}` is a predicate, used here as a numeric function; expected a function declared in (:functions ...)", term.function),
                ));
            }
            return Err(self.at.undefined_in(
                NameKind::Function,
                &term.function,
                term.span,
                &within,
                one_of(
                    self.domain.functions.iter().map(|f| f.name.as_str()),
                    "a function declared in (:functions ...) (none are declared)",
                ),
            ));
        };
        self.arguments(
            NameKind::Function,
            &term.function,
            &function.parameters,
            &term.terms,
            (term.span, &within),
            scope,
        )
    }

    fn condition(&self, condition: &Condition, scope: &[&TypedName]) -> Result<(), Error> {
        match condition {
            Condition::True => Ok(()),
            Condition::And(parts) | Condition::Or(parts) => {
                parts.iter().try_for_each(|c| self.condition(c, scope))
            }
            Condition::Not(inner) => self.condition(inner, scope),
            Condition::Imply(a, b) => {
                self.condition(a, scope)?;
                self.condition(b, scope)
            }
            Condition::Exists { variables, condition }
            | Condition::Forall { variables, condition } => {
                self.parameters(variables, true)?;
                let mut inner: Vec<&TypedName> = scope.to_vec();
                inner.extend(variables.iter());
                self.condition(condition, &inner)
            }
            Condition::Atom(atom) => self.atom(atom, scope),
            Condition::Equals { left, right, span } => {
                self.term(left, scope, *span, "")?;
                self.term(right, scope, *span, "")?;
                Ok(())
            }
        }
    }

    fn effect(&self, effect: &Effect, scope: &[&TypedName]) -> Result<(), Error> {
        match effect {
            Effect::Add(atom) | Effect::Delete(atom) => {
                self.atom(atom, scope)?;
                if self.domain.derived.iter().any(|r| r.predicate == atom.predicate) {
                    return Err(self.at.derived(
                        atom.span,
                        &applied_text(&atom.predicate, &atom.terms),
                        format!("`{}` is a derived predicate: its rules decide where it holds, so no effect may change it; expected a predicate without `:derived` rules", atom.predicate),
                    ));
                }
                Ok(())
            }
            Effect::Forall { variables, effects } => {
                self.parameters(variables, true)?;
                let mut inner: Vec<&TypedName> = scope.to_vec();
                inner.extend(variables.iter());
                effects.iter().try_for_each(|e| self.effect(e, &inner))
            }
            Effect::When { condition, effects } => {
                self.condition(condition, scope)?;
                effects.iter().try_for_each(|e| self.effect(e, scope))
            }
            Effect::IncreaseTotalCost(amount) => {
                if !self.domain.functions.iter().any(|f| f.name == TOTAL_COST) {
                    let span = match amount {
                        CostExpr::Function(term) => term.span,
                        CostExpr::Number(_) => Span::UNKNOWN,
                    };
                    return Err(self.at.misuse(
                        span,
                        "increase",
                        format!("`(increase ({TOTAL_COST}) ...)` in a domain that does not declare `{TOTAL_COST}`; expected `(:functions ({TOTAL_COST}) - number)`"),
                    ));
                }
                match amount {
                    CostExpr::Number(_) => Ok(()),
                    CostExpr::Function(term) if term.function == TOTAL_COST => Err(self.at.misuse(
                        term.span,
                        &term.function,
                        format!("an action cost cannot be `{TOTAL_COST}` itself; expected a number or a static function such as `(road-length ?from ?to)`"),
                    )),
                    CostExpr::Function(term) => self.function_term(term, scope),
                }
            }
        }
    }
}

/// A cycle reachable from `start` in the parent graph, as the list of its types with the first
/// repeated last. Iterative, so a long chain of types cannot exhaust the stack.
fn find_cycle<'t>(
    start: &'t str,
    parents: &BTreeMap<&'t str, &'t [String]>,
    done: &mut BTreeSet<&'t str>,
) -> Option<Vec<&'t str>> {
    // The current path, each node with the index of its next parent to visit, and each node's
    // place on it.
    let mut path: Vec<(&'t str, usize)> = vec![(start, 0)];
    let mut on_path: BTreeMap<&'t str, usize> = BTreeMap::from([(start, 0)]);
    while let Some(&mut (node, ref mut next)) = path.last_mut() {
        let node_parents = parents.get(node).copied().unwrap_or_default();
        let Some(parent) = node_parents.get(*next) else {
            done.insert(node);
            on_path.remove(node);
            path.pop();
            continue;
        };
        *next += 1;
        let parent = parent.as_str();
        if let Some(&i) = on_path.get(parent) {
            let mut cycle: Vec<&str> = path[i..].iter().map(|(p, _)| *p).collect();
            cycle.push(parent);
            return Some(cycle);
        }
        if !done.contains(parent) {
            on_path.insert(parent, path.len());
            path.push((parent, 0));
        }
    }
    None
}
