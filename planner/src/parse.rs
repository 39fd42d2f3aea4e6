//! PDDL text -> [`Document`]: the pest grammar (`pddl.pest`) and the walk from its parse tree
//! into the AST, refusing unsupported constructs by name at their location.

use pest::Parser as _;
use pest::iterators::Pair;

use crate::ast::{
    Action, Atom, Condition, CostExpr, DerivedRule, Document, Domain, Effect, FunctionDecl,
    FunctionTerm, InitFact, Metric, PredicateDecl, Problem, Requirement, Span, TOTAL_COST, Term,
    TypeDecl, TypeRef, TypedName,
};
use crate::error::{Error, NameKind, Source};

/// The deepest parenthesis nesting accepted. Real IPC domains stay below 20; the cap keeps the
/// recursive-descent parser far from the stack's end on any input, on any thread.
pub const MAX_NESTING: usize = 64;

/// The generated parser and its `Rule` enum stay private: they are the grammar's, not the API.
mod grammar {
    #[derive(pest_derive::Parser)]
    #[grammar = "pddl.pest"]
    pub(super) struct PddlGrammar;
}
use grammar::{PddlGrammar, Rule};

/// Requirements planner knows and refuses, with what each stands for.
const UNSUPPORTED_REQUIREMENTS: &[(&str, &str)] = &[
    ("durative-actions", "durative actions"),
    ("duration-inequalities", "duration inequalities"),
    ("continuous-effects", "continuous effects"),
    ("timed-initial-literals", "timed initial literals"),
    ("preferences", "preferences"),
    ("constraints", "state-trajectory constraints"),
    ("object-fluents", "object fluents"),
    ("time", "continuous time"),
];

const SUPPORTED_HELP: &str = "planner supports classical planning: :strips :typing :negative-preconditions :equality :disjunctive-preconditions :existential-preconditions :universal-preconditions :quantified-preconditions :conditional-effects :adl :action-costs :derived-predicates";

const NUMERIC_HELP: &str = "numeric functions are supported only as action costs (:action-costs): (increase (total-cost) N) or (increase (total-cost) (f ?x)) with f a static function of the initial state";

/// Parses PDDL text holding a domain, a problem, or both.
///
/// ```
/// use planner::{error::Source, parse::parse_pddl};
///
/// let source = Source::new("d.pddl", "(define (domain d) (:predicates (on ?x)))");
/// let domain = parse_pddl(&source)?.domain.ok_or("no domain")?;
/// assert_eq!(domain.name, "d");
/// assert_eq!(domain.predicates[0].name, "on");
///
/// let error = parse_pddl(&Source::new("bad.pddl", "(define (domain d) (:predicates (on ?x))"))
///     .expect_err("unclosed");
/// assert_eq!(error.location().map(|l| (l.line, l.column)), Some((1, 1)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn parse_pddl(source: &Source) -> Result<Document, Error> {
    if is_blank(source.text()) {
        return Err(Error::Empty { file: source.name().to_owned() });
    }
    check_parentheses(source)?;
    let mut pairs = PddlGrammar::parse(Rule::file, source.text())
        .map_err(|error| syntax_error(source, &error))?;
    let file = pairs.next().ok_or_else(|| Error::Definition {
        file: source.name().to_owned(),
        message:
            "no definition found; expected `(define (domain ...))` or `(define (problem ...))`"
                .to_owned(),
    })?;
    let walker = Walker { source };
    let mut document = Document::default();
    for pair in file.into_inner() {
        match pair.as_rule() {
            Rule::domain => {
                if document.domain.is_some() {
                    return Err(walker.definition("the file holds two domains; expected one"));
                }
                document.domain = Some(walker.domain(pair)?);
            }
            Rule::problem => {
                if document.problem.is_some() {
                    return Err(walker.definition("the file holds two problems; expected one"));
                }
                document.problem = Some(walker.problem(pair)?);
            }
            _ => {}
        }
    }
    if document.domain.is_none() && document.problem.is_none() {
        return Err(walker.definition(
            "no definition found; expected `(define (domain ...))` or `(define (problem ...))`",
        ));
    }
    Ok(document)
}

/// Whether `text` holds only white space and `;` comments.
fn is_blank(text: &str) -> bool {
    text.lines().all(|line| {
        let line = line.trim_start();
        line.is_empty() || line.starts_with(';')
    })
}

/// One pass over the text: every `(` closed, every `)` matched, nesting within [`MAX_NESTING`].
/// Doing this before pest gives exact messages for the commonest mistakes and bounds recursion.
fn check_parentheses(source: &Source) -> Result<(), Error> {
    let text = source.text();
    let mut open: Vec<usize> = Vec::new();
    let mut in_comment = false;
    for (offset, byte) in text.bytes().enumerate() {
        match byte {
            b'\n' | b'\r' => in_comment = false,
            _ if in_comment => {}
            b';' => in_comment = true,
            b'(' => {
                // A section (`(:action`, `(:init` ...) only ever opens directly inside
                // `(define`: one opening deeper means the section before it is still open.
                if open.len() >= 2 && opens_section(&text[offset + 1..]) {
                    let (src, span) = source.at(Span::new(open[1], open[1] + 1), "");
                    let (line, _) = source.line_column(offset);
                    let problem = format!(
                        "this `(` is not closed before the next section starts on line {line}"
                    );
                    return Err(Error::Unbalanced { problem, src, span });
                }
                open.push(offset);
                if open.len() > MAX_NESTING {
                    let (src, span) = source.at(Span::new(offset, offset + 1), "");
                    return Err(Error::TooDeep { max: MAX_NESTING, src, span });
                }
            }
            b')' => {
                let Some(_) = open.pop() else {
                    let (src, span) = source.at(Span::new(offset, offset + 1), "");
                    let problem = "this `)` closes no `(`".to_owned();
                    return Err(Error::Unbalanced { problem, src, span });
                };
            }
            _ => {}
        }
    }
    // The innermost parenthesis left open is the likeliest culprit: it swallowed everything
    // after the place its `)` is missing from.
    if let Some(&offset) = open.last() {
        let (src, span) = source.at(Span::new(offset, offset + 1), "");
        return Err(Error::Unbalanced {
            problem: format!(
                "this `(` is never closed ({} parenthesis(es) left open at the end of the file)",
                open.len()
            ),
            src,
            span,
        });
    }
    Ok(())
}

/// Whether `rest` (the text after a `(`) starts a domain or problem section.
fn opens_section(rest: &str) -> bool {
    const SECTIONS: &[&str] = &[
        "requirements",
        "types",
        "constants",
        "predicates",
        "functions",
        "action",
        "durative-action",
        "derived",
        "domain",
        "objects",
        "init",
        "goal",
        "metric",
    ];
    let Some(keyword) = rest.trim_start().strip_prefix(':') else { return false };
    let end = keyword
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '-' || c == '_'))
        .unwrap_or(keyword.len());
    SECTIONS.iter().any(|s| s.eq_ignore_ascii_case(&keyword[..end]))
}

/// What a grammar rule stands for, in an error message.
fn describe(rule: Rule) -> &'static str {
    match rule {
        Rule::EOI => "the end of the file",
        Rule::name => "a name",
        Rule::variable => "a variable (`?x`)",
        Rule::number => "a number",
        Rule::keyword => "a `:keyword`",
        Rule::kw_and => "`and`",
        Rule::kw_or => "`or`",
        Rule::kw_not => "`not`",
        Rule::kw_imply => "`imply`",
        Rule::kw_exists => "`exists`",
        Rule::kw_forall => "`forall`",
        Rule::kw_when => "`when`",
        Rule::kw_either => "`either`",
        Rule::kw_increase => "`increase`",
        Rule::kw_at => "`at`",
        Rule::predicate_name => "a predicate name",
        Rule::term => "a variable or constant",
        Rule::either_type | Rule::type_spec => "a type",
        Rule::typed_name_group | Rule::object_decls | Rule::type_decls => "a typed list of names",
        Rule::typed_variable_group | Rule::typed_variables => "a typed list of variables",
        Rule::domain | Rule::problem | Rule::file => {
            "`(define (domain ...))` or `(define (problem ...))`"
        }
        Rule::requirements => "`(:requirements ...)`",
        Rule::types => "`(:types ...)`",
        Rule::constants => "`(:constants ...)`",
        Rule::predicates => "`(:predicates ...)`",
        Rule::predicate_decl => "a predicate declaration `(name ?x - type ...)`",
        Rule::functions => "`(:functions ...)`",
        Rule::function_group | Rule::function_decl => {
            "a function declaration `(name ?x - type ...)`"
        }
        Rule::action => "`(:action ...)`",
        Rule::derived => "`(:derived (predicate ...) condition)`",
        Rule::precondition => "a precondition",
        Rule::action_effect => "an effect",
        Rule::known_section | Rule::unsupported_section => "a section `(:keyword ...)`",
        Rule::empty => "`()`",
        Rule::and => "`(and ...)`",
        Rule::or => "`(or ...)`",
        Rule::not => "`(not ...)`",
        Rule::imply => "`(imply ...)`",
        Rule::exists => "`(exists ...)`",
        Rule::forall => "`(forall ...)`",
        Rule::equals => "`(= ...)`",
        Rule::atom => "an atom `(predicate ...)`",
        Rule::comparison_op | Rule::numeric_condition => "a comparison",
        Rule::arithmetic => "an arithmetic expression",
        Rule::function_term => "a function term `(function ...)`",
        Rule::and_effect => "`(and ...)` of effects",
        Rule::forall_effect => "`(forall ...)` effect",
        Rule::when_effect => "`(when ...)` effect",
        Rule::delete => "`(not (predicate ...))`",
        Rule::increase => "`(increase ...)`",
        Rule::numeric_op | Rule::numeric_effect => "a numeric effect",
        Rule::problem_domain => "`(:domain name)`",
        Rule::objects => "`(:objects ...)`",
        Rule::init => "`(:init ...)`",
        Rule::init_value => "`(= (function ...) number)`",
        Rule::timed_literal => "a timed literal",
        Rule::init_negation => "`(not (predicate ...))`",
        Rule::goal => "`(:goal ...)`",
        Rule::metric => "`(:metric minimize (total-cost))`",
        Rule::metric_direction => "`minimize`",
        Rule::metric_expression => "a metric expression",
        // Silent rules never appear in an error.
        _ => "valid PDDL",
    }
}

fn syntax_error(source: &Source, error: &pest::error::Error<Rule>) -> Error {
    let mut offset = match error.location {
        pest::error::InputLocation::Pos(pos) => pos,
        pest::error::InputLocation::Span((start, _)) => start,
    };
    let mut wanted: Vec<String> = Vec::new();
    if let pest::error::ErrorVariant::ParsingError { positives, .. } = &error.variant {
        for rule in positives {
            push_unique(&mut wanted, describe(*rule).to_owned());
        }
    }
    // pest reports the furthest *rule* that failed; a literal such as `)` that failed further
    // on is only seen with error detail on. Parse again with it (errors are rare) and prefer the
    // furthest position.
    pest::set_error_detail(true);
    let detailed = PddlGrammar::parse(Rule::file, source.text()).err();
    pest::set_error_detail(false);
    if let Some(attempts) = detailed.and_then(|e| e.parse_attempts()) {
        let tokens: Vec<String> = attempts
            .expected_tokens()
            .into_iter()
            .map(|token| token.to_string())
            // Ranges (`a..z`) and built-ins say nothing a reader can use.
            .filter(|token| {
                !token.contains("..")
                    && token != "BUILTIN_RULE"
                    && token != ";"
                    && !token.trim().is_empty()
            })
            .map(|token| format!("`{}`", token.to_lowercase()))
            .collect();
        // A bare `(` says less than the rules already listed at the same place.
        let tokens: Vec<String> = if wanted.is_empty() {
            tokens
        } else {
            tokens.into_iter().filter(|t| t != "`(`").collect()
        };
        if attempts.max_position > offset && !tokens.is_empty() {
            offset = attempts.max_position;
            wanted = tokens;
        } else if attempts.max_position == offset {
            for token in tokens {
                push_unique(&mut wanted, token);
            }
        }
    }
    let expected = match wanted.as_slice() {
        [] => "valid PDDL".to_owned(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    };
    // Point at the whole token found there, or at one character.
    let rest = &source.text()[offset.min(source.text().len())..];
    let token_len = rest
        .char_indices()
        .find(|&(_, c)| c.is_whitespace() || c == '(' || c == ')')
        .map_or(rest.len(), |(i, _)| i)
        .max(rest.chars().next().map_or(0, char::len_utf8));
    let (src, span) = source.at(Span::new(offset, offset + token_len.max(1)), "");
    Error::Syntax { expected, src, span }
}

fn push_unique(list: &mut Vec<String>, item: String) {
    if !list.contains(&item) {
        list.push(item);
    }
}

fn span_of(pair: &Pair<'_, Rule>) -> Span {
    let span = pair.as_span();
    Span::new(span.start(), span.end())
}

fn lower(pair: &Pair<'_, Rule>) -> String {
    pair.as_str().to_lowercase()
}

/// Walks the parse tree of one file into the AST.
struct Walker<'s> {
    source: &'s Source,
}

impl Walker<'_> {
    fn definition(&self, message: &str) -> Error {
        Error::Definition { file: self.source.name().to_owned(), message: message.to_owned() }
    }

    fn unsupported(&self, pair: &Pair<'_, Rule>, feature: String, help: &str) -> Error {
        let (src, span) = self.source.at(span_of(pair), "");
        Error::Unsupported { feature, help: help.to_owned(), src, span }
    }

    fn syntax(&self, pair: &Pair<'_, Rule>, expected: &str) -> Error {
        let (src, span) = self.source.at(span_of(pair), "");
        Error::Syntax { expected: expected.to_owned(), src, span }
    }

    fn integer(&self, pair: &Pair<'_, Rule>) -> Result<u64, Error> {
        pair.as_str().parse::<u64>().map_err(|_| {
            let (src, span) = self.source.at(span_of(pair), "");
            Error::Number { text: pair.as_str().to_owned(), src, span }
        })
    }

    fn domain(&self, pair: Pair<'_, Rule>) -> Result<Domain, Error> {
        let mut inner = pair.into_inner();
        let name = inner.next().ok_or_else(|| self.definition("a domain without a name"))?;
        let mut domain = Domain {
            name: lower(&name),
            requirements: Vec::new(),
            types: Vec::new(),
            constants: Vec::new(),
            predicates: Vec::new(),
            functions: Vec::new(),
            actions: Vec::new(),
            derived: Vec::new(),
            span: span_of(&name),
        };
        for section in inner {
            match section.as_rule() {
                Rule::requirements => self.requirements(section, &mut domain.requirements)?,
                Rule::types => self.types(section, &mut domain.types)?,
                Rule::constants => {
                    for group in section.into_inner().flat_map(Pair::into_inner) {
                        self.typed_names(group, &mut domain.constants)?;
                    }
                }
                Rule::predicates => {
                    for decl in section.into_inner() {
                        let (name, span, parameters) = self.skeleton(decl)?;
                        domain.predicates.push(PredicateDecl { name, parameters, span });
                    }
                }
                Rule::functions => self.functions(section, &mut domain.functions)?,
                Rule::action => domain.actions.push(self.action(section)?),
                Rule::derived => domain.derived.push(self.derived(section)?),
                Rule::unsupported_section => return Err(self.unsupported_section(&section)),
                _ => {}
            }
        }
        Ok(domain)
    }

    fn requirements(&self, pair: Pair<'_, Rule>, out: &mut Vec<Requirement>) -> Result<(), Error> {
        for flag in pair.into_inner() {
            let text = lower(&flag);
            let bare = text.trim_start_matches(':');
            if let Some(requirement) = Requirement::from_name(bare) {
                if !out.contains(&requirement) {
                    out.push(requirement);
                }
            } else if let Some((_, what)) =
                UNSUPPORTED_REQUIREMENTS.iter().find(|(n, _)| *n == bare)
            {
                return Err(self.unsupported(
                    &flag,
                    format!("the requirement `{text}` ({what})"),
                    SUPPORTED_HELP,
                ));
            } else {
                let (src, span) = self.source.at(span_of(&flag), "");
                return Err(Error::UnknownRequirement { name: text, src, span });
            }
        }
        Ok(())
    }

    fn unsupported_section(&self, pair: &Pair<'_, Rule>) -> Error {
        let keyword = pair.clone().into_inner().next().map(|k| lower(&k)).unwrap_or_default();
        let what = match keyword.as_str() {
            ":durative-action" => "durative actions (`:durative-action`, :durative-actions)",
            ":constraints" => "state-trajectory constraints (`:constraints`)",
            ":process" | ":event" => "processes and events (PDDL+)",
            _ => "",
        };
        if what.is_empty() {
            let (src, span) = self.source.at(span_of(pair), "");
            Error::Syntax {
                expected: format!(
                    "a known section (:requirements, :types, :constants, :predicates, :functions, :action, :domain, :objects, :init, :goal, :metric), found `{keyword}`"
                ),
                src,
                span,
            }
        } else {
            self.unsupported(pair, what.to_owned(), SUPPORTED_HELP)
        }
    }

    /// `(:types a b - c d)`: each name once, parents merged across lines (multiple inheritance);
    /// a parent never declared itself is declared under `object`, as Fast Downward does.
    fn types(&self, pair: Pair<'_, Rule>, out: &mut Vec<TypeDecl>) -> Result<(), Error> {
        let mut implicit: Vec<(String, Span)> = Vec::new();
        for group in pair.into_inner().flat_map(Pair::into_inner) {
            let mut names = Vec::new();
            let mut parents: Vec<String> = Vec::new();
            for item in group.into_inner() {
                match item.as_rule() {
                    Rule::name => names.push(item),
                    Rule::type_spec => {
                        for parent in self.type_ref(item)?.names() {
                            if parent != TypeRef::OBJECT {
                                parents.push(parent.clone());
                            }
                        }
                    }
                    _ => {}
                }
            }
            for name_pair in names {
                let name = lower(&name_pair);
                if name == TypeRef::OBJECT {
                    continue;
                }
                if let Some(existing) = out.iter_mut().find(|t| t.name == name) {
                    let same =
                        parents.is_empty() || parents.iter().all(|p| existing.parents.contains(p));
                    if same {
                        let (src, span) = self.source.at(span_of(&name_pair), "");
                        let first = existing.span.is_known().then(|| {
                            (existing.span.start, existing.span.end - existing.span.start).into()
                        });
                        return Err(Error::Duplicate {
                            kind: NameKind::Type,
                            name,
                            src,
                            span,
                            first,
                        });
                    }
                    for parent in &parents {
                        if !existing.parents.contains(parent) {
                            existing.parents.push(parent.clone());
                        }
                    }
                } else {
                    out.push(TypeDecl {
                        name,
                        parents: parents.clone(),
                        span: span_of(&name_pair),
                    });
                }
            }
            for parent in parents {
                if !implicit.iter().any(|(n, _)| *n == parent) {
                    implicit.push((parent, Span::UNKNOWN));
                }
            }
        }
        for (name, span) in implicit {
            if !out.iter().any(|t| t.name == name) {
                out.push(TypeDecl { name, parents: Vec::new(), span });
            }
        }
        Ok(())
    }

    fn type_ref(&self, pair: Pair<'_, Rule>) -> Result<TypeRef, Error> {
        let span_pair = pair.clone();
        let inner = pair.into_inner().next().ok_or_else(|| self.syntax(&span_pair, "a type"))?;
        match inner.as_rule() {
            Rule::either_type => {
                let names =
                    inner.into_inner().filter(|p| p.as_rule() == Rule::name).map(|p| lower(&p));
                TypeRef::either(names).ok_or_else(|| self.syntax(&span_pair, "a type in `either`"))
            }
            _ => Ok(TypeRef::single(lower(&inner))),
        }
    }

    /// One `names - type` group (of names or of variables) appended to `out`.
    fn typed_names(&self, group: Pair<'_, Rule>, out: &mut Vec<TypedName>) -> Result<(), Error> {
        let mut names = Vec::new();
        let mut ty = TypeRef::object();
        for item in group.into_inner() {
            match item.as_rule() {
                Rule::type_spec => ty = self.type_ref(item)?,
                _ => names.push((lower(&item), span_of(&item))),
            }
        }
        for (name, span) in names {
            out.push(TypedName { name, ty: ty.clone(), span });
        }
        Ok(())
    }

    fn typed_variables(&self, pair: Pair<'_, Rule>) -> Result<Vec<TypedName>, Error> {
        let mut out = Vec::new();
        for group in pair.into_inner() {
            self.typed_names(group, &mut out)?;
        }
        Ok(out)
    }

    /// `(name ?x - t ...)`: a predicate or function declaration.
    fn skeleton(&self, pair: Pair<'_, Rule>) -> Result<(String, Span, Vec<TypedName>), Error> {
        let span = span_of(&pair);
        let mut inner = pair.into_inner();
        let name = inner.next().map(|p| lower(&p)).unwrap_or_default();
        let parameters = match inner.next() {
            Some(vars) => self.typed_variables(vars)?,
            None => Vec::new(),
        };
        Ok((name, span, parameters))
    }

    fn functions(&self, pair: Pair<'_, Rule>, out: &mut Vec<FunctionDecl>) -> Result<(), Error> {
        for group in pair.into_inner() {
            for item in group.into_inner() {
                match item.as_rule() {
                    Rule::function_decl => {
                        let (name, span, parameters) = self.skeleton(item)?;
                        out.push(FunctionDecl { name, parameters, span });
                    }
                    Rule::name if lower(&item) != "number" => {
                        return Err(self.unsupported(
                            &item,
                            format!("a function of type `{}` (object fluents)", lower(&item)),
                            NUMERIC_HELP,
                        ));
                    }
                    _ => {}
                }
            }
        }
        Ok(())
    }

    /// `(:derived (head ?x - t) condition)`.
    fn derived(&self, pair: Pair<'_, Rule>) -> Result<DerivedRule, Error> {
        let mut inner = pair.into_inner();
        let head =
            inner.next().ok_or_else(|| self.definition("a derived predicate without a head"))?;
        let mut rule = DerivedRule {
            predicate: lower(&head),
            parameters: Vec::new(),
            condition: Condition::True,
            span: span_of(&head),
        };
        for part in inner {
            if part.as_rule() == Rule::typed_variables {
                rule.parameters = self.typed_variables(part)?;
            } else {
                rule.condition = self.condition(part)?;
            }
        }
        Ok(rule)
    }

    fn action(&self, pair: Pair<'_, Rule>) -> Result<Action, Error> {
        let mut inner = pair.into_inner();
        let name = inner.next().ok_or_else(|| self.definition("an action without a name"))?;
        let mut action = Action {
            name: lower(&name),
            parameters: Vec::new(),
            precondition: Condition::True,
            effect: Vec::new(),
            span: span_of(&name),
        };
        for part in inner {
            match part.as_rule() {
                Rule::typed_variables => action.parameters = self.typed_variables(part)?,
                Rule::precondition => {
                    if let Some(condition) = part.into_inner().next() {
                        action.precondition = self.condition(condition)?;
                    }
                }
                Rule::action_effect => {
                    for effect in part.into_inner() {
                        self.effect(effect, &mut action.effect)?;
                    }
                }
                _ => {}
            }
        }
        Ok(action)
    }

    fn term(&self, pair: &Pair<'_, Rule>) -> Term {
        Term::parse(&lower(pair))
    }

    fn atom(&self, pair: Pair<'_, Rule>) -> Atom {
        let span = span_of(&pair);
        let mut inner = pair.into_inner();
        let predicate = inner.next().map(|p| lower(&p)).unwrap_or_default();
        let terms = inner.map(|t| self.term(&t)).collect();
        Atom { predicate, terms, span }
    }

    fn function_term(&self, pair: Pair<'_, Rule>) -> FunctionTerm {
        let atom = self.atom(pair);
        FunctionTerm { function: atom.predicate, terms: atom.terms, span: atom.span }
    }

    /// The conditions inside a connective, skipping its keyword.
    fn conditions(&self, pair: Pair<'_, Rule>) -> Result<Vec<Condition>, Error> {
        pair.into_inner().filter(|p| !is_keyword(p.as_rule())).map(|p| self.condition(p)).collect()
    }

    fn quantified(&self, pair: Pair<'_, Rule>) -> Result<(Vec<TypedName>, Box<Condition>), Error> {
        let whole = pair.clone();
        let mut variables = Vec::new();
        let mut condition = None;
        for part in pair.into_inner().filter(|p| !is_keyword(p.as_rule())) {
            if part.as_rule() == Rule::typed_variables {
                variables = self.typed_variables(part)?;
            } else {
                condition = Some(self.condition(part)?);
            }
        }
        let condition = condition.ok_or_else(|| self.syntax(&whole, "a condition"))?;
        Ok((variables, Box::new(condition)))
    }

    fn condition(&self, pair: Pair<'_, Rule>) -> Result<Condition, Error> {
        let whole = pair.clone();
        Ok(match pair.as_rule() {
            Rule::empty => Condition::True,
            Rule::and => {
                let parts = self.conditions(pair)?;
                if parts.is_empty() { Condition::True } else { Condition::And(parts) }
            }
            Rule::or => Condition::Or(self.conditions(pair)?),
            Rule::not => {
                let mut parts = self.conditions(pair)?;
                let inner = parts.pop().ok_or_else(|| self.syntax(&whole, "a condition"))?;
                Condition::Not(Box::new(inner))
            }
            Rule::imply => {
                let mut parts = self.conditions(pair)?.into_iter();
                match (parts.next(), parts.next()) {
                    (Some(a), Some(b)) => Condition::Imply(Box::new(a), Box::new(b)),
                    _ => return Err(self.syntax(&whole, "two conditions")),
                }
            }
            Rule::exists => {
                let (variables, condition) = self.quantified(pair)?;
                Condition::Exists { variables, condition }
            }
            Rule::forall => {
                let (variables, condition) = self.quantified(pair)?;
                Condition::Forall { variables, condition }
            }
            Rule::equals => {
                let span = span_of(&pair);
                let mut terms = pair.into_inner();
                match (terms.next(), terms.next()) {
                    (Some(a), Some(b)) => {
                        Condition::Equals { left: self.term(&a), right: self.term(&b), span }
                    }
                    _ => return Err(self.syntax(&whole, "two terms")),
                }
            }
            Rule::atom => Condition::Atom(self.atom(pair)),
            Rule::numeric_condition => {
                return Err(self.unsupported(
                    &whole,
                    "a numeric comparison (numeric fluents)".to_owned(),
                    NUMERIC_HELP,
                ));
            }
            _ => return Err(self.syntax(&whole, "a condition")),
        })
    }

    fn effect(&self, pair: Pair<'_, Rule>, out: &mut Vec<Effect>) -> Result<(), Error> {
        let whole = pair.clone();
        match pair.as_rule() {
            Rule::empty => {}
            Rule::and_effect => {
                for part in pair.into_inner().filter(|p| !is_keyword(p.as_rule())) {
                    self.effect(part, out)?;
                }
            }
            Rule::atom => out.push(Effect::Add(self.atom(pair))),
            Rule::delete => {
                let atom = pair
                    .into_inner()
                    .find(|p| p.as_rule() == Rule::atom)
                    .ok_or_else(|| self.syntax(&whole, "an atom"))?;
                out.push(Effect::Delete(self.atom(atom)));
            }
            Rule::forall_effect => {
                let mut variables = Vec::new();
                let mut effects = Vec::new();
                for part in pair.into_inner().filter(|p| !is_keyword(p.as_rule())) {
                    if part.as_rule() == Rule::typed_variables {
                        variables = self.typed_variables(part)?;
                    } else {
                        self.effect(part, &mut effects)?;
                    }
                }
                out.push(Effect::Forall { variables, effects });
            }
            Rule::when_effect => {
                let mut parts = pair.into_inner().filter(|p| !is_keyword(p.as_rule()));
                let condition = parts.next().ok_or_else(|| self.syntax(&whole, "a condition"))?;
                let condition = self.condition(condition)?;
                let mut effects = Vec::new();
                for part in parts {
                    self.effect(part, &mut effects)?;
                }
                out.push(Effect::When { condition, effects });
            }
            Rule::increase => {
                let mut parts = pair.into_inner().filter(|p| !is_keyword(p.as_rule()));
                let (Some(target), Some(amount)) = (parts.next(), parts.next()) else {
                    return Err(self.syntax(&whole, "(increase (total-cost) amount)"));
                };
                let target_function = self.function_term(target.clone());
                if target_function.function != TOTAL_COST || !target_function.terms.is_empty() {
                    return Err(self.unsupported(
                        &target,
                        format!("increasing `{target_function}` (numeric fluents)"),
                        NUMERIC_HELP,
                    ));
                }
                let amount = match amount.as_rule() {
                    Rule::number => CostExpr::Number(self.integer(&amount)?),
                    Rule::function_term => CostExpr::Function(self.function_term(amount)),
                    _ => {
                        return Err(self.unsupported(
                            &amount,
                            "an arithmetic cost expression (numeric fluents)".to_owned(),
                            NUMERIC_HELP,
                        ));
                    }
                };
                out.push(Effect::IncreaseTotalCost(amount));
            }
            Rule::numeric_effect => {
                let op = pair.into_inner().next().map(|p| lower(&p)).unwrap_or_default();
                return Err(self.unsupported(
                    &whole,
                    format!("the numeric effect `{op}` (numeric fluents)"),
                    NUMERIC_HELP,
                ));
            }
            _ => return Err(self.syntax(&whole, "an effect")),
        }
        Ok(())
    }

    fn problem(&self, pair: Pair<'_, Rule>) -> Result<Problem, Error> {
        let whole = pair.clone();
        let mut inner = pair.into_inner();
        let name = inner.next().ok_or_else(|| self.definition("a problem without a name"))?;
        let mut domain = None;
        let mut requirements = Vec::new();
        let mut objects = Vec::new();
        let mut init = Vec::new();
        let mut goal = None;
        let mut metric = None;
        for section in inner {
            match section.as_rule() {
                Rule::problem_domain => {
                    let name = section
                        .into_inner()
                        .next()
                        .ok_or_else(|| self.syntax(&whole, "a domain name"))?;
                    domain = Some((lower(&name), span_of(&name)));
                }
                Rule::requirements => self.requirements(section, &mut requirements)?,
                Rule::objects => {
                    for group in section.into_inner().flat_map(Pair::into_inner) {
                        self.typed_names(group, &mut objects)?;
                    }
                }
                Rule::init => {
                    for element in section.into_inner() {
                        match element.as_rule() {
                            Rule::atom => init.push(InitFact::Atom(self.atom(element))),
                            Rule::init_value => {
                                let mut parts = element.into_inner();
                                if let (Some(function), Some(value)) = (parts.next(), parts.next())
                                {
                                    let value = self.integer(&value)?;
                                    init.push(InitFact::Value {
                                        function: self.function_term(function),
                                        value,
                                    });
                                }
                            }
                            Rule::timed_literal => {
                                return Err(self.unsupported(
                                    &element,
                                    "a timed initial literal (:timed-initial-literals)".to_owned(),
                                    SUPPORTED_HELP,
                                ));
                            }
                            // `(not p)` in the initial state says what the closed world says.
                            _ => {}
                        }
                    }
                }
                Rule::goal => {
                    if goal.is_some() {
                        return Err(self.syntax(&section, "one `(:goal ...)` per problem"));
                    }
                    let condition = section
                        .into_inner()
                        .next()
                        .ok_or_else(|| self.syntax(&whole, "a goal condition"))?;
                    goal = Some(self.condition(condition)?);
                }
                Rule::metric => metric = Some(self.metric(section)?),
                Rule::unsupported_section => return Err(self.unsupported_section(&section)),
                _ => {}
            }
        }
        let Some((domain, domain_span)) = domain else {
            return Err(self.syntax(&name, "`(:domain name)` after the problem's name"));
        };
        let Some(goal) = goal else {
            return Err(self.syntax(&name, "a `(:goal ...)` in the problem"));
        };
        Ok(Problem {
            name: lower(&name),
            domain,
            requirements,
            objects,
            init,
            goal,
            metric,
            domain_span,
            span: span_of(&name),
        })
    }

    fn metric(&self, pair: Pair<'_, Rule>) -> Result<Metric, Error> {
        let whole = pair.clone();
        let mut parts = pair.into_inner();
        let direction = parts.next().map(|p| lower(&p)).unwrap_or_default();
        let expression = parts.next().and_then(|e| e.into_inner().next());
        let is_total_cost = expression.is_some_and(|e| {
            e.as_rule() == Rule::function_term && {
                let term = self.function_term(e);
                term.function == TOTAL_COST && term.terms.is_empty()
            }
        });
        if direction == "minimize" && is_total_cost {
            Ok(Metric::MinimizeTotalCost)
        } else {
            Err(self.unsupported(
                &whole,
                format!(
                    "the metric `{}`",
                    whole.as_str().split_whitespace().collect::<Vec<_>>().join(" ")
                ),
                "the only metric supported is (:metric minimize (total-cost))",
            ))
        }
    }
}

fn is_keyword(rule: Rule) -> bool {
    matches!(
        rule,
        Rule::kw_and
            | Rule::kw_or
            | Rule::kw_not
            | Rule::kw_imply
            | Rule::kw_exists
            | Rule::kw_forall
            | Rule::kw_when
            | Rule::kw_either
            | Rule::kw_increase
            | Rule::kw_at
    )
}
