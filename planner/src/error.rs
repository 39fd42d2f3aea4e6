//! The planner crate's one error type, and the source text its messages point into.
//!
//! Every error about an input file names the file, line and column in its message, and carries
//! the source text and a span so that miette shows the line with a caret under the culprit.

use std::fmt;
use std::path::PathBuf;
use std::sync::Arc;

use miette::{MietteError, MietteSpanContents, NamedSource, SourceCode, SourceSpan, SpanContents};

use crate::ast::Span;

/// Lines longer than this many bytes are not shown whole in a diagnostic: only a window of
/// [`WINDOW_BEFORE`] bytes before the error's place to [`WINDOW_AFTER`] bytes after it. Echoing a
/// 10 MB line took seconds, and a caret past column 65,535 made miette panic.
pub(crate) const MAX_SHOWN_LINE: usize = 1024;
const WINDOW_BEFORE: usize = 120;
const WINDOW_AFTER: usize = 200;
/// How many bytes of a label on a long line are underlined.
const MAX_LABEL: usize = 80;

/// A file's name and text, for locating errors in it; as miette's source code, it shows a
/// bounded window of lines longer than 1,024 bytes.
#[derive(Debug, Clone)]
pub struct Source {
    name: String,
    text: Arc<str>,
}

impl Source {
    /// The text `text` read from the file called `name` (a path as the user wrote it).
    pub fn new(name: impl Into<String>, text: impl Into<Arc<str>>) -> Self {
        Self { name: name.into(), text: text.into() }
    }

    /// The file's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The file's text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The 1-based line and column (in characters) of byte `offset`.
    pub fn line_column(&self, offset: usize) -> (usize, usize) {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        (line, column)
    }

    /// Where byte `offset` is, as `file:line:column`.
    pub fn location(&self, offset: usize) -> Location {
        let (line, column) = self.line_column(offset);
        Location { file: self.name.clone(), line, column }
    }

    /// The source for miette's report.
    pub fn named(&self) -> NamedSource<Arc<str>> {
        NamedSource::new(&self.name, Arc::clone(&self.text))
    }

    /// The miette source and span of a node. A node without a location (read from YAML) is
    /// located at the first whole-word occurrence of `hint` in the text, or at the start of the
    /// file when `hint` does not occur.
    pub fn at(&self, span: Span, hint: &str) -> (Snippet, SourceSpan) {
        self.at_any(span, &[hint])
    }

    /// [`Source::at`] with several hints, tried in order (the enclosing atom's text, then the
    /// name, say).
    pub(crate) fn at_any(&self, span: Span, hints: &[&str]) -> (Snippet, SourceSpan) {
        // Only the empty span at 0 is "unknown"; an empty span elsewhere is a position.
        let mut span = if span.is_known() || span.start > 0 {
            span
        } else {
            hints
                .iter()
                .map(|hint| self.find_word(hint, 0))
                .find(Span::is_known)
                .unwrap_or(Span::UNKNOWN)
        };
        // An error at the end of the file points at its last character, which miette can show.
        let len = self.text.len();
        if span.start >= len && len > 0 {
            let last = self.text.chars().next_back().map_or(1, char::len_utf8);
            span = Span::new(len - last, len);
        }
        span.end = span.end.min(len).max(span.start);
        // On a long line, underline only the start of the culprit: the window shows no more.
        let at = span.start.min(len);
        let (line_start, line_end) = self.line_bounds(at, at);
        if line_end - line_start > MAX_SHOWN_LINE && span.end - span.start > MAX_LABEL {
            span.end = self.floor_boundary(span.start + MAX_LABEL).max(span.start);
        }
        (Arc::new(self.clone()), (span.start, span.end - span.start).into())
    }

    /// The byte range of the lines holding `start..end`, without their line breaks.
    fn line_bounds(&self, start: usize, end: usize) -> (usize, usize) {
        let text = self.text.as_bytes();
        let line_start = text[..start].iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        let line_end = text[end..].iter().position(|&b| b == b'\n').map_or(text.len(), |i| end + i);
        (line_start, line_end)
    }

    /// The largest char boundary at or before `offset` (clamped to the text).
    fn floor_boundary(&self, offset: usize) -> usize {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        offset
    }

    /// The smallest char boundary at or after `offset` (clamped to the text).
    fn ceil_boundary(&self, offset: usize) -> usize {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset += 1;
        }
        offset
    }

    /// The occurrence number `nth` (0-based) of `word` not inside a longer name, else the first,
    /// else an empty span at 0.
    pub(crate) fn find_word(&self, word: &str, nth: usize) -> Span {
        if word.is_empty() {
            return Span::UNKNOWN;
        }
        let is_name = |c: char| c.is_alphanumeric() || matches!(c, '-' | '_' | '?');
        let lower = self.text.to_lowercase();
        // Lower-casing can change byte lengths outside ASCII; only use it when it does not.
        let haystack: &str = if lower.len() == self.text.len() { &lower } else { &self.text };
        let mut from = 0;
        let mut found_spans: Vec<Span> = Vec::new();
        while let Some(found) = haystack[from..].find(word) {
            let start = from + found;
            let end = start + word.len();
            let before_ok = haystack[..start].chars().next_back().is_none_or(|c| !is_name(c));
            let after_ok = haystack[end..].chars().next().is_none_or(|c| !is_name(c));
            if before_ok && after_ok {
                if found_spans.len() == nth {
                    return Span::new(start, end);
                }
                found_spans.push(Span::new(start, end));
            }
            from = end;
        }
        found_spans.first().copied().unwrap_or(Span::UNKNOWN)
    }
}

impl SourceCode for Source {
    /// The lines around `span` as miette reads them, named after the file, when none of them
    /// is longer than 1,024 bytes; else only the span's own lines if they are short, or
    /// else a window of the span's line around its start. The window's line and column are
    /// the span's true ones, so miette's `file:line:column` stays right.
    fn read_span<'a>(
        &'a self,
        span: &SourceSpan,
        context_lines_before: usize,
        context_lines_after: usize,
    ) -> Result<Box<dyn SpanContents<'a> + 'a>, MietteError> {
        let text: &'a str = &self.text;
        let start = self.floor_boundary(span.offset());
        let end = self.floor_boundary(span.offset() + span.len()).max(start);
        let (line_start, line_end) = self.line_bounds(start, end);
        if line_end - line_start <= MAX_SHOWN_LINE {
            let short = |c: &dyn SpanContents<'_>| {
                c.data().split(|&b| b == b'\n').all(|l| l.len() <= MAX_SHOWN_LINE)
            };
            let mut contents = text.read_span(span, context_lines_before, context_lines_after)?;
            if !short(&*contents) {
                contents = text.read_span(span, 0, 0)?;
            }
            return Ok(Box::new(MietteSpanContents::new_named(
                self.name.clone(),
                contents.data(),
                *contents.span(),
                contents.line(),
                contents.column(),
                contents.line_count(),
            )));
        }
        let from = self.ceil_boundary(start.saturating_sub(WINDOW_BEFORE).max(line_start));
        let to = self.floor_boundary(
            (end.max(start + 1) + WINDOW_AFTER).min(line_end).min(from + MAX_SHOWN_LINE),
        );
        let to = to.max(from);
        let line = text.as_bytes()[..from].iter().filter(|&&b| b == b'\n').count();
        // As miette's own reader does: the column of the span's start (its header shows it).
        let column = text[line_start..start].chars().count();
        Ok(Box::new(MietteSpanContents::new_named(
            self.name.clone(),
            &text.as_bytes()[from..to],
            (from, to - from).into(),
            line,
            column,
            1,
        )))
    }
}

/// The source text an error points into (shared, so errors stay small).
pub type Snippet = Arc<Source>;

/// Where `span` starts in `snippet`, as `file:line:column`.
pub fn locate(snippet: &Snippet, span: &SourceSpan) -> Location {
    snippet.location(span.offset())
}

/// A place in a file: `file:line:column`, 1-based.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The file's name as the user gave it.
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.column)
    }
}

/// What kind of name an [`Error::Undefined`], [`Error::Duplicate`] or [`Error::Arity`] is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NameKind {
    /// A type.
    Type,
    /// A predicate.
    Predicate,
    /// A numeric function.
    Function,
    /// A constant of the domain.
    Constant,
    /// An object of the problem (or a constant of its domain).
    Object,
    /// A variable.
    Variable,
    /// An action.
    Action,
    /// A parameter of an action, predicate or quantifier.
    Parameter,
}

impl fmt::Display for NameKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            NameKind::Type => "type",
            NameKind::Predicate => "predicate",
            NameKind::Function => "function",
            NameKind::Constant => "constant",
            NameKind::Object => "object",
            NameKind::Variable => "variable",
            NameKind::Action => "action",
            NameKind::Parameter => "parameter",
        })
    }
}

/// Everything that can go wrong in the planner crate.
#[derive(Debug, thiserror::Error, miette::Diagnostic)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read.
    #[error("cannot read {}: {source}", path.display())]
    #[diagnostic(code(planner::io))]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },

    /// A file is not UTF-8 text (binary data, or another encoding).
    #[error(
        "{file}:{line}:{column}: not a text file (invalid UTF-8 at byte {offset}); expected a PDDL or YAML domain or problem"
    )]
    #[diagnostic(code(planner::not_text))]
    NotText {
        /// The file.
        file: String,
        /// The line of the first byte that is not valid UTF-8, from 1.
        line: usize,
        /// Its column, from 1, in characters.
        column: usize,
        /// Its byte offset.
        offset: usize,
    },

    /// A file holds nothing but white space and comments.
    #[error(
        "{file}: the file is empty; expected `(define (domain ...))` or `(define (problem ...))` (PDDL), or a mapping with `domain:` and/or `problem:` (YAML)"
    )]
    #[diagnostic(code(planner::empty))]
    Empty {
        /// The file.
        file: String,
    },

    /// The PDDL text does not follow the grammar.
    #[error("{}: syntax error: expected {expected}", locate(src, span))]
    #[diagnostic(code(planner::syntax))]
    Syntax {
        /// What the grammar expected there.
        expected: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The offending place.
        #[label("expected {expected}")]
        span: SourceSpan,
    },

    /// A parenthesis is never closed, or closes nothing.
    #[error("{}: {problem}", locate(src, span))]
    #[diagnostic(code(planner::unbalanced), help("every `(` needs a matching `)`"))]
    Unbalanced {
        /// `this ( is never closed` or `this ) closes nothing`.
        problem: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The parenthesis.
        #[label("here")]
        span: SourceSpan,
    },

    /// Parentheses are nested deeper than the parser accepts (no real domain comes close).
    #[error(
        "{}: parentheses nested deeper than {max} levels; expected at most {max}",
        locate(src, span)
    )]
    #[diagnostic(code(planner::too_deep))]
    TooDeep {
        /// The limit.
        max: usize,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The parenthesis that passes the limit.
        #[label("level {}", max + 1)]
        span: SourceSpan,
    },

    /// A requirement, section or construct planner does not support.
    #[error("{}: {feature} is not supported", locate(src, span))]
    #[diagnostic(code(planner::unsupported), help("{help}"))]
    Unsupported {
        /// What (`the requirement :durative-actions`, `numeric fluents (assign)`, ...).
        feature: String,
        /// What planner supports instead.
        help: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The construct.
        #[label("not supported")]
        span: SourceSpan,
    },

    /// A requirement flag nobody defines.
    #[error("{}: unknown requirement `{name}`", locate(src, span))]
    #[diagnostic(
        code(planner::unknown_requirement),
        help(
            "expected one of :strips :typing :negative-preconditions :disjunctive-preconditions :equality :existential-preconditions :universal-preconditions :quantified-preconditions :conditional-effects :adl :action-costs"
        )
    )]
    UnknownRequirement {
        /// The flag as written.
        name: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The flag.
        #[label("unknown requirement")]
        span: SourceSpan,
    },

    /// A number where a non-negative integer is needed (action costs, function values).
    #[error("{}: expected a non-negative integer, found `{text}`", locate(src, span))]
    #[diagnostic(code(planner::number))]
    Number {
        /// The number as written.
        text: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The number.
        #[label("expected a non-negative integer")]
        span: SourceSpan,
    },

    /// The YAML text does not parse, or does not have the shape of a domain or problem.
    #[error("{}: {message}", locate(src, span))]
    #[diagnostic(code(planner::yaml))]
    Yaml {
        /// serde_yaml's message, which says what was expected.
        message: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The place.
        #[label("here")]
        span: SourceSpan,
    },

    /// A name that is used but never declared.
    #[error("{}: undefined {kind} `{name}`; expected {expected}", locate(src, span))]
    #[diagnostic(code(planner::undefined))]
    Undefined {
        /// What kind of name.
        kind: NameKind,
        /// The name.
        name: String,
        /// What would be valid there (`one of: food, container`).
        expected: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The use.
        #[label("undefined {kind}")]
        span: SourceSpan,
    },

    /// A predicate or function applied to the wrong number of arguments.
    #[error("{}: {kind} `{name}` takes {expected} argument(s), found {found}", locate(src, span))]
    #[diagnostic(code(planner::arity))]
    Arity {
        /// Predicate or function.
        kind: NameKind,
        /// Its name.
        name: String,
        /// The declared number of parameters.
        expected: usize,
        /// The number of arguments given.
        found: usize,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The application.
        #[label("expected {expected} argument(s)")]
        span: SourceSpan,
    },

    /// A name declared twice in the same scope.
    #[error(
        "{}: {kind} `{name}` is declared twice; expected each {kind} name once",
        locate(src, span)
    )]
    #[diagnostic(code(planner::duplicate))]
    Duplicate {
        /// What kind of name.
        kind: NameKind,
        /// The name.
        name: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The second declaration.
        #[label("declared again here")]
        span: SourceSpan,
        /// The first declaration, when its location is known.
        #[label("first declared here")]
        first: Option<SourceSpan>,
    },

    /// The type hierarchy has a cycle.
    #[error(
        "{}: the type hierarchy has a cycle: {cycle}; expected every type to descend from `object`",
        locate(src, span)
    )]
    #[diagnostic(code(planner::type_cycle))]
    TypeCycle {
        /// The cycle, `a - b - a`.
        cycle: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The declaration.
        #[label("part of the cycle")]
        span: SourceSpan,
    },

    /// An argument whose type does not fit the parameter it is passed to.
    #[error("{}: `{name}` has type {found}, expected {expected} ({context})", locate(src, span))]
    #[diagnostic(code(planner::wrong_type))]
    WrongType {
        /// The argument.
        name: String,
        /// Its type.
        found: String,
        /// The parameter's type.
        expected: String,
        /// Which argument of what (`argument 2 of predicate in`).
        context: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The atom.
        #[label("expected {expected}")]
        span: SourceSpan,
    },

    /// A problem posed in another domain than the one loaded.
    #[error(
        "{}: the problem is for domain `{problem_domain}`, but the domain is `{domain}`",
        locate(src, span)
    )]
    #[diagnostic(code(planner::domain_mismatch), help("pass the right domain with --domain"))]
    DomainMismatch {
        /// The name in `(:domain ...)`.
        problem_domain: String,
        /// The loaded domain's name.
        domain: String,
        /// The problem file's text.
        #[source_code]
        src: Snippet,
        /// The domain name.
        #[label("expected `{domain}`")]
        span: SourceSpan,
    },

    /// A numeric function used other than as an action cost.
    #[error("{}: {message}", locate(src, span))]
    #[diagnostic(code(planner::function_misuse))]
    FunctionMisuse {
        /// What is wrong and what was expected.
        message: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The use.
        #[label("here")]
        span: SourceSpan,
    },

    /// A derived predicate used where its rules alone decide it (an effect, the initial state),
    /// or rules that cannot be put in stratified layers (a predicate depending on its own
    /// negation).
    #[error("{}: {message}", locate(src, span))]
    #[diagnostic(code(planner::derived))]
    Derived {
        /// What is wrong and what was expected.
        message: String,
        /// The file's text.
        #[source_code]
        src: Snippet,
        /// The use or the rule.
        #[label("here")]
        span: SourceSpan,
    },

    /// A file that should hold a domain or a problem holds none, or holds two.
    #[error("{file}: {message}")]
    #[diagnostic(code(planner::definition))]
    Definition {
        /// The file.
        file: String,
        /// What it holds and what was expected.
        message: String,
    },

    /// No domain file was given and none was found beside the problem.
    #[error(
        "no domain for problem {}: tried {}; expected one of them, or pass the domain with --domain",
        problem.display(),
        tried.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
    )]
    #[diagnostic(code(planner::domain_not_found))]
    DomainNotFound {
        /// The problem file.
        problem: PathBuf,
        /// The candidate domain files, in the order tried.
        tried: Vec<PathBuf>,
    },

    /// Grounding met a construct it cannot compile away (a disjunctive or existential goal, a
    /// conditional action cost, a condition whose normal form is too large).
    #[error("{what} is not supported")]
    #[diagnostic(
        code(planner::unsupported_grounding),
        help("rewrite it as a conjunction, or split the action")
    )]
    UnsupportedGrounding {
        /// What.
        what: String,
    },

    /// The task is ill-defined in a way only grounding sees (an action cost with no value).
    #[error("grounding: {message}")]
    #[diagnostic(code(planner::grounding))]
    Grounding {
        /// What is wrong and what was expected.
        message: String,
    },

    /// A plan file does not follow the IPC plan format.
    #[error("{}: {message}", locate(src, span))]
    #[diagnostic(
        code(planner::plan_syntax),
        help("expected one `(action arg ...)` per line; `;` starts a comment")
    )]
    PlanSyntax {
        /// What was found and what was expected.
        message: String,
        /// The plan file's text.
        #[source_code]
        src: Snippet,
        /// The place.
        #[label("here")]
        span: SourceSpan,
    },
}

impl Error {
    /// Where in which file the error is, for errors about a place in a file.
    pub fn location(&self) -> Option<Location> {
        let (src, span) = self.snippet()?;
        Some(locate(src, span))
    }

    /// The source and span of an error about a place in a file.
    fn snippet(&self) -> Option<(&Snippet, &SourceSpan)> {
        match self {
            Error::Syntax { src, span, .. }
            | Error::Unbalanced { src, span, .. }
            | Error::TooDeep { src, span, .. }
            | Error::Unsupported { src, span, .. }
            | Error::UnknownRequirement { src, span, .. }
            | Error::Number { src, span, .. }
            | Error::Yaml { src, span, .. }
            | Error::Undefined { src, span, .. }
            | Error::Arity { src, span, .. }
            | Error::Duplicate { src, span, .. }
            | Error::TypeCycle { src, span, .. }
            | Error::WrongType { src, span, .. }
            | Error::DomainMismatch { src, span, .. }
            | Error::FunctionMisuse { src, span, .. }
            | Error::Derived { src, span, .. }
            | Error::PlanSyntax { src, span, .. } => Some((src, span)),
            _ => None,
        }
    }

    /// Whether the error is about an unsupported feature (exit code 34) rather than a wrong input.
    pub fn is_unsupported(&self) -> bool {
        matches!(self, Error::Unsupported { .. } | Error::UnsupportedGrounding { .. })
    }
}
