//! The one abstract syntax tree for PDDL and YAML domains and problems.
//!
//! Both front ends (the pest grammar in `parse.rs` and serde in `yaml.rs`) produce these types, and
//! the PDDL writer and the YAML serializer consume them, so PDDL -> YAML -> PDDL is the identity on
//! the AST. Invariants every producer keeps (the property test checks them):
//!
//! - every name is lower case (PDDL is case-insensitive);
//! - variable names keep their leading `?` (`?f`), everywhere: parameters, quantified variables,
//!   [`Term::Variable`];
//! - a [`TypeRef`] holds at least one type name; an untyped name has type `object`;
//! - [`Condition::And`] is never empty (the parser turns `(and)` and `()` into [`Condition::True`]),
//!   and an `(and ...)` of effects is flattened into the effect list;
//! - source locations are [`Span`]s, which compare equal to each other and which serde skips, so
//!   they never make two ASTs differ.

use std::collections::BTreeSet;
use std::fmt;

use serde::{Deserialize, Serialize};

/// A byte range in the source text a node was parsed from, for error messages.
///
/// Every two spans compare equal and hash alike, and serde skips them: locations are metadata,
/// not meaning. Nodes read from YAML carry [`Span::UNKNOWN`].
#[derive(Debug, Clone, Copy, Default, Eq)]
pub struct Span {
    /// Byte offset of the first character.
    pub start: usize,
    /// Byte offset one past the last character.
    pub end: usize,
}

impl Span {
    /// A node with no known location (built in code or read from YAML).
    pub const UNKNOWN: Span = Span { start: 0, end: 0 };

    /// The span `start..end`.
    pub fn new(start: usize, end: usize) -> Self {
        Self { start, end }
    }

    /// Whether the node came from a PDDL source with a real location.
    pub fn is_known(&self) -> bool {
        self.end > self.start
    }
}

impl PartialEq for Span {
    fn eq(&self, _other: &Self) -> bool {
        true
    }
}

impl std::hash::Hash for Span {
    fn hash<H: std::hash::Hasher>(&self, _state: &mut H) {}
}

/// A PDDL requirement flag, written `:name` in PDDL and `name` in YAML.
///
/// Only the flags planner supports exist here; the parser refuses the others (`:durative-actions`,
/// `:timed-initial-literals`, ...) by name. `:fluents` and `:numeric-fluents`
/// are accepted as flags because IPC domains declare them for action costs alone; any numeric
/// construct beyond action costs is refused where it is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Requirement {
    /// `:strips`: add and delete effects, conjunctive preconditions.
    Strips,
    /// `:typing`: a type hierarchy and typed names.
    Typing,
    /// `:negative-preconditions`: `not` of an atom in preconditions and goals.
    NegativePreconditions,
    /// `:disjunctive-preconditions`: `or` and `imply`.
    DisjunctivePreconditions,
    /// `:equality`: the built-in `=` predicate.
    Equality,
    /// `:existential-preconditions`: `exists`.
    ExistentialPreconditions,
    /// `:universal-preconditions`: `forall` in conditions.
    UniversalPreconditions,
    /// `:quantified-preconditions`: existential and universal.
    QuantifiedPreconditions,
    /// `:conditional-effects`: `when` and `forall` in effects.
    ConditionalEffects,
    /// `:adl`: all of the above.
    Adl,
    /// `:action-costs`: `total-cost`, `increase`, `:metric minimize (total-cost)`.
    ActionCosts,
    /// `:fluents` (accepted as a flag; only action costs may be used).
    Fluents,
    /// `:numeric-fluents` (accepted as a flag; only action costs may be used).
    NumericFluents,
    /// `:derived-predicates`: `(:derived ...)` rules (axioms).
    DerivedPredicates,
}

impl Requirement {
    /// Every supported requirement, in declaration order.
    pub const ALL: [Requirement; 14] = [
        Requirement::Strips,
        Requirement::Typing,
        Requirement::NegativePreconditions,
        Requirement::DisjunctivePreconditions,
        Requirement::Equality,
        Requirement::ExistentialPreconditions,
        Requirement::UniversalPreconditions,
        Requirement::QuantifiedPreconditions,
        Requirement::ConditionalEffects,
        Requirement::Adl,
        Requirement::ActionCosts,
        Requirement::Fluents,
        Requirement::NumericFluents,
        Requirement::DerivedPredicates,
    ];

    /// The name without the leading colon, as in `negative-preconditions`.
    pub fn name(self) -> &'static str {
        match self {
            Requirement::Strips => "strips",
            Requirement::Typing => "typing",
            Requirement::NegativePreconditions => "negative-preconditions",
            Requirement::DisjunctivePreconditions => "disjunctive-preconditions",
            Requirement::Equality => "equality",
            Requirement::ExistentialPreconditions => "existential-preconditions",
            Requirement::UniversalPreconditions => "universal-preconditions",
            Requirement::QuantifiedPreconditions => "quantified-preconditions",
            Requirement::ConditionalEffects => "conditional-effects",
            Requirement::Adl => "adl",
            Requirement::ActionCosts => "action-costs",
            Requirement::Fluents => "fluents",
            Requirement::NumericFluents => "numeric-fluents",
            Requirement::DerivedPredicates => "derived-predicates",
        }
    }

    /// The requirement called `name` (lower case, without the colon), if supported.
    pub fn from_name(name: &str) -> Option<Requirement> {
        Requirement::ALL.into_iter().find(|r| r.name() == name)
    }
}

impl fmt::Display for Requirement {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, ":{}", self.name())
    }
}

/// The type of a typed name: one type, or `(either t1 t2 ...)` when it holds several.
///
/// Never empty; untyped names get `object`. Serialized as a string for one type and a list of
/// strings for `either`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TypeRef(Vec<String>);

impl TypeRef {
    /// The root type every type descends from.
    pub const OBJECT: &'static str = "object";

    /// The single type `name`.
    pub fn single(name: impl Into<String>) -> Self {
        Self(vec![name.into()])
    }

    /// `object`, the type of an untyped name.
    pub fn object() -> Self {
        Self::single(Self::OBJECT)
    }

    /// `(either names...)`; `None` when `names` is empty. Repeated names are kept once.
    pub fn either(names: impl IntoIterator<Item = String>) -> Option<Self> {
        let mut out: Vec<String> = Vec::new();
        for name in names {
            if !out.contains(&name) {
                out.push(name);
            }
        }
        (!out.is_empty()).then_some(Self(out))
    }

    /// The type names: a name of this type is an object of any of them.
    pub fn names(&self) -> &[String] {
        &self.0
    }

    /// Whether this is `either` of two or more types.
    pub fn is_either(&self) -> bool {
        self.0.len() > 1
    }
}

impl fmt::Display for TypeRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let [one] = self.0.as_slice() {
            f.write_str(one)
        } else {
            write!(f, "(either {})", self.0.join(" "))
        }
    }
}

impl Serialize for TypeRef {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        if let [one] = self.0.as_slice() {
            serializer.serialize_str(one)
        } else {
            self.0.serialize(serializer)
        }
    }
}

impl<'de> Deserialize<'de> for TypeRef {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Repr {
            One(String),
            Either(Vec<String>),
        }
        let names = match Repr::deserialize(deserializer)? {
            Repr::One(one) => vec![one],
            Repr::Either(names) => names,
        };
        TypeRef::either(names).ok_or_else(|| {
            serde::de::Error::custom("a type list (`either`) needs at least one type")
        })
    }
}

/// A declared type and its parent types (`truck - vehicle`).
///
/// `parents` is empty only for a type whose parent is implicitly `object`; a type declared under
/// several parents (on several lines of `:types`, or with `either`) lists each.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TypeDecl {
    /// The type's name.
    pub name: String,
    /// Its direct supertypes; empty means `object`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parents: Vec<String>,
    /// Where it is declared.
    #[serde(skip)]
    pub span: Span,
}

/// A name with its type: a parameter, a quantified variable, a constant or an object.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TypedName {
    /// The name; variables keep their leading `?`.
    pub name: String,
    /// Its type (`object` when untyped).
    #[serde(rename = "type")]
    pub ty: TypeRef,
    /// Where the name is written.
    #[serde(skip)]
    pub span: Span,
}

impl TypedName {
    /// `name - ty` with no source location.
    pub fn new(name: impl Into<String>, ty: TypeRef) -> Self {
        Self { name: name.into(), ty, span: Span::UNKNOWN }
    }
}

/// A predicate declaration: `(in ?f - food ?c - container)`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PredicateDecl {
    /// The predicate's name.
    pub name: String,
    /// Its typed parameters (names may repeat, as some IPC files do: `(in ?obj ?obj)`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parameters: Vec<TypedName>,
    /// Where it is declared.
    #[serde(skip)]
    pub span: Span,
}

/// A numeric function declaration (`:functions`), for action costs only: `(total-cost)` or a
/// static cost table such as `(road-length ?a ?b - location)`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FunctionDecl {
    /// The function's name.
    pub name: String,
    /// Its typed parameters.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parameters: Vec<TypedName>,
    /// Where it is declared.
    #[serde(skip)]
    pub span: Span,
}

/// The name of the one function planner treats as the plan's cost accumulator.
pub const TOTAL_COST: &str = "total-cost";

/// An argument of an atom: a variable (`?f`, with its `?`) or a constant/object name.
///
/// Serialized as a string: `"?f"` is a variable, anything else a constant.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Term {
    /// A variable, named with its leading `?`.
    Variable(String),
    /// A constant of the domain or an object of the problem.
    Constant(String),
}

impl Term {
    /// The term written in `text`: a variable when it starts with `?`.
    pub fn parse(text: &str) -> Self {
        if text.starts_with('?') {
            Term::Variable(text.to_owned())
        } else {
            Term::Constant(text.to_owned())
        }
    }

    /// The name as written (variables with their `?`).
    pub fn name(&self) -> &str {
        match self {
            Term::Variable(name) | Term::Constant(name) => name,
        }
    }
}

impl fmt::Display for Term {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for Term {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for Term {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let text = String::deserialize(deserializer)?;
        if text.is_empty() || text == "?" || text.chars().any(char::is_whitespace) {
            return Err(serde::de::Error::custom(format!(
                "expected a constant or a `?variable`, found {text:?}"
            )));
        }
        Ok(Term::parse(&text))
    }
}

/// A predicate applied to terms: `(in ?f ?c)`.
///
/// Serialized as one string, `"in ?f ?c"`, the PDDL atom without its parentheses.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Atom {
    /// The predicate's name.
    pub predicate: String,
    /// Its arguments.
    pub terms: Vec<Term>,
    /// Where the atom is written.
    pub span: Span,
}

impl Atom {
    /// `(predicate terms...)` with no source location.
    pub fn new(predicate: impl Into<String>, terms: Vec<Term>) -> Self {
        Self { predicate: predicate.into(), terms, span: Span::UNKNOWN }
    }

    /// Whether every argument is a constant (an atom of the initial state, say).
    pub fn is_ground(&self) -> bool {
        self.terms.iter().all(|t| matches!(t, Term::Constant(_)))
    }
}

impl fmt::Display for Atom {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({}", self.predicate)?;
        for term in &self.terms {
            write!(f, " {term}")?;
        }
        f.write_str(")")
    }
}

/// Splits `"pred a ?b"` into a predicate/function name and terms (the YAML form of atoms).
fn split_atom(text: &str) -> Result<(String, Vec<Term>), String> {
    let text = text.trim();
    let text = text.strip_prefix('(').and_then(|t| t.strip_suffix(')')).unwrap_or(text);
    let mut words = text.split_whitespace();
    let Some(head) = words.next() else {
        return Err("expected an atom such as \"in ?f ?c\", found an empty string".to_owned());
    };
    if head.starts_with('?') || head.contains(['(', ')']) {
        return Err(format!("expected a predicate name at the start of {text:?}, found {head:?}"));
    }
    let mut terms = Vec::new();
    for word in words {
        if word == "?" || word.contains(['(', ')']) {
            return Err(format!(
                "expected a constant or a `?variable` in {text:?}, found {word:?}"
            ));
        }
        terms.push(Term::parse(word));
    }
    Ok((head.to_owned(), terms))
}

impl Serialize for Atom {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut text = self.predicate.clone();
        for term in &self.terms {
            text.push(' ');
            text.push_str(term.name());
        }
        serializer.serialize_str(&text)
    }
}

impl<'de> Deserialize<'de> for Atom {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let text = String::deserialize(deserializer)?;
        let (predicate, terms) = split_atom(&text).map_err(serde::de::Error::custom)?;
        Ok(Atom { predicate, terms, span: Span::UNKNOWN })
    }
}

/// A numeric function applied to terms: `(road-length ?from ?to)`, `(total-cost)`.
///
/// Serialized like an [`Atom`], as one string `"road-length ?from ?to"`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct FunctionTerm {
    /// The function's name.
    pub function: String,
    /// Its arguments.
    pub terms: Vec<Term>,
    /// Where it is written.
    pub span: Span,
}

impl FunctionTerm {
    /// `(function terms...)` with no source location.
    pub fn new(function: impl Into<String>, terms: Vec<Term>) -> Self {
        Self { function: function.into(), terms, span: Span::UNKNOWN }
    }
}

impl fmt::Display for FunctionTerm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({}", self.function)?;
        for term in &self.terms {
            write!(f, " {term}")?;
        }
        f.write_str(")")
    }
}

impl Serialize for FunctionTerm {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        Atom { predicate: self.function.clone(), terms: self.terms.clone(), span: self.span }
            .serialize(serializer)
    }
}

impl<'de> Deserialize<'de> for FunctionTerm {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let atom = Atom::deserialize(deserializer)?;
        Ok(FunctionTerm { function: atom.predicate, terms: atom.terms, span: Span::UNKNOWN })
    }
}

/// A condition: an action's precondition, an effect's `when` condition, or a goal.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Condition {
    /// Always true: an absent precondition, `()` or `(and)`.
    True,
    /// All of these hold (never empty; see the module invariants).
    And(Vec<Condition>),
    /// At least one of these holds (`(or)` is false).
    Or(Vec<Condition>),
    /// This does not hold.
    Not(Box<Condition>),
    /// `(imply if then)`: `then` holds or `if` does not.
    Imply(Box<Condition>, Box<Condition>),
    /// Some assignment of the variables makes the condition hold.
    Exists {
        /// The quantified variables and their types.
        variables: Vec<TypedName>,
        /// The quantified condition.
        condition: Box<Condition>,
    },
    /// Every assignment of the variables makes the condition hold.
    Forall {
        /// The quantified variables and their types.
        variables: Vec<TypedName>,
        /// The quantified condition.
        condition: Box<Condition>,
    },
    /// A predicate holds of these terms.
    Atom(Atom),
    /// `(= left right)`: the two terms name the same object.
    Equals {
        /// The left term.
        left: Term,
        /// The right term.
        right: Term,
        /// Where the equality is written.
        #[serde(skip)]
        span: Span,
    },
}

/// The amount an `(increase (total-cost) ...)` adds: a non-negative integer or a function value.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CostExpr {
    /// A constant amount.
    Number(u64),
    /// The value of a static function in the initial state, such as `(road-length ?a ?b)`.
    Function(FunctionTerm),
}

/// One effect of an action. An action's effect is a list of these (an `and` flattened).
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Effect {
    /// The atom becomes true.
    Add(Atom),
    /// The atom becomes false (`(not atom)`).
    Delete(Atom),
    /// The effects apply for every assignment of the variables.
    Forall {
        /// The quantified variables and their types.
        variables: Vec<TypedName>,
        /// The effects, for each assignment.
        effects: Vec<Effect>,
    },
    /// The effects apply when the condition holds in the state the action is applied in.
    When {
        /// The effect condition.
        condition: Condition,
        /// The conditional effects.
        effects: Vec<Effect>,
    },
    /// `(increase (total-cost) amount)`.
    IncreaseTotalCost(CostExpr),
}

/// An action schema.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Action {
    /// The action's name.
    pub name: String,
    /// Its typed parameters.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parameters: Vec<TypedName>,
    /// What must hold to apply it ([`Condition::True`] when absent).
    #[serde(default = "condition_true", skip_serializing_if = "Condition::is_true")]
    pub precondition: Condition,
    /// What applying it changes.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub effect: Vec<Effect>,
    /// Where it is declared (its name).
    #[serde(skip)]
    pub span: Span,
}

fn condition_true() -> Condition {
    Condition::True
}

impl Condition {
    /// Whether this is [`Condition::True`].
    pub fn is_true(&self) -> bool {
        matches!(self, Condition::True)
    }
}

/// A derived predicate's rule, `(:derived (head ?x - t) condition)`: the head atom holds in a
/// state exactly when the condition does for some rule of its predicate (least fixpoint, with
/// negation as failure over stratified layers). A predicate with a rule is never changed by an
/// effect and never listed in `:init`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DerivedRule {
    /// The derived predicate's name.
    pub predicate: String,
    /// The head's typed variables.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub parameters: Vec<TypedName>,
    /// When the head holds.
    pub condition: Condition,
    /// Where the head is written.
    #[serde(skip)]
    pub span: Span,
}

/// A planning domain.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Domain {
    /// The domain's name.
    pub name: String,
    /// Its declared requirements (possibly fewer or more than it uses; planner infers from use).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub requirements: Vec<Requirement>,
    /// Its types, each with its parents. `object` is implicit and never listed.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub types: Vec<TypeDecl>,
    /// Its constants, usable in actions and in every problem.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub constants: Vec<TypedName>,
    /// Its predicates.
    #[serde(default)]
    pub predicates: Vec<PredicateDecl>,
    /// Its numeric functions (action costs only).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub functions: Vec<FunctionDecl>,
    /// Its action schemas.
    #[serde(default)]
    pub actions: Vec<Action>,
    /// Its derived-predicate rules (axioms), in declaration order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub derived: Vec<DerivedRule>,
    /// Where the domain's name is written.
    #[serde(skip)]
    pub span: Span,
}

/// A fact of the initial state.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitFact {
    /// A ground atom that holds initially.
    Atom(Atom),
    /// `(= (function args...) value)`: a function's value, such as a road length or the initial
    /// `total-cost`.
    Value {
        /// The ground function term.
        function: FunctionTerm,
        /// Its value.
        value: u64,
    },
}

/// The metric a problem optimizes. Only `(:metric minimize (total-cost))` is supported.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// Minimize the sum of action costs.
    MinimizeTotalCost,
}

/// A planning problem over a domain.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Problem {
    /// The problem's name.
    pub name: String,
    /// The name of the domain it is posed in.
    pub domain: String,
    /// Requirements the problem declares itself (rare).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub requirements: Vec<Requirement>,
    /// Its objects (in addition to the domain's constants).
    #[serde(default)]
    pub objects: Vec<TypedName>,
    /// The initial state: ground atoms (closed world) and function values.
    #[serde(default)]
    pub init: Vec<InitFact>,
    /// What must hold at the end.
    pub goal: Condition,
    /// What to optimize; `None` means plan length (unit costs) unless the domain has costs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub metric: Option<Metric>,
    /// Where the problem's domain name is written (`(:domain kitchen)`).
    #[serde(skip)]
    pub domain_span: Span,
    /// Where the problem's name is written.
    #[serde(skip)]
    pub span: Span,
}

impl Domain {
    /// The action called `name`.
    pub fn action(&self, name: &str) -> Option<&Action> {
        self.actions.iter().find(|a| a.name == name)
    }

    /// The predicate called `name`.
    pub fn predicate(&self, name: &str) -> Option<&PredicateDecl> {
        self.predicates.iter().find(|p| p.name == name)
    }

    /// Whether the domain declares (or implies, through `:adl` etc.) `requirement`.
    pub fn declares(&self, requirement: Requirement) -> bool {
        use Requirement::*;
        self.requirements.iter().any(|&r| {
            r == requirement
                || (r == Adl
                    && matches!(
                        requirement,
                        Strips
                            | Typing
                            | NegativePreconditions
                            | DisjunctivePreconditions
                            | Equality
                            | ExistentialPreconditions
                            | UniversalPreconditions
                            | QuantifiedPreconditions
                            | ConditionalEffects
                    ))
                || (r == QuantifiedPreconditions
                    && matches!(requirement, ExistentialPreconditions | UniversalPreconditions))
        })
    }

    /// The direct parents of type `name` (`object` for a declared type without parents; empty
    /// for `object` itself and for undeclared types).
    pub fn parents_of(&self, name: &str) -> Vec<&str> {
        match self.types.iter().find(|t| t.name == name) {
            Some(decl) if decl.parents.is_empty() => vec![TypeRef::OBJECT],
            Some(decl) => decl.parents.iter().map(String::as_str).collect(),
            None => Vec::new(),
        }
    }

    /// Every type an object declared with `types` (one name, or the names of an `either`)
    /// belongs to: those types, every declared type they descend from, and `object`.
    pub fn types_of(&self, types: &[String]) -> BTreeSet<String> {
        let mut out: BTreeSet<String> = [TypeRef::OBJECT.to_string()].into();
        for name in types {
            out.insert(name.clone());
            for t in &self.types {
                if self.is_subtype(name, &t.name) {
                    out.insert(t.name.clone());
                }
            }
        }
        out
    }

    /// The predicates some action adds or deletes (conditionally or not): the fluents. The
    /// others are static, fixed by a problem's `:init`.
    pub fn changing_predicates(&self) -> BTreeSet<String> {
        fn walk(effects: &[Effect], out: &mut BTreeSet<String>) {
            for e in effects {
                match e {
                    Effect::Add(a) | Effect::Delete(a) => {
                        out.insert(a.predicate.clone());
                    }
                    Effect::Forall { effects, .. } | Effect::When { effects, .. } => {
                        walk(effects, out)
                    }
                    Effect::IncreaseTotalCost(_) => {}
                }
            }
        }
        let mut out = BTreeSet::new();
        for a in &self.actions {
            walk(&a.effect, &mut out);
        }
        out
    }

    /// Whether type `sub` is `sup` or descends from it. Terminates on cyclic hierarchies.
    pub fn is_subtype(&self, sub: &str, sup: &str) -> bool {
        if sup == TypeRef::OBJECT || sub == sup {
            return true;
        }
        let mut seen: Vec<&str> = vec![sub];
        let mut stack: Vec<&str> = vec![sub];
        while let Some(t) = stack.pop() {
            for p in self.parents_of(t) {
                if p == sup {
                    return true;
                }
                if !seen.contains(&p) {
                    seen.push(p);
                    stack.push(p);
                }
            }
        }
        false
    }
}

/// A domain, a problem, or both, as one file may hold either or both. The top level of a YAML
/// file is this mapping: `domain:` and/or `problem:`.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Document {
    /// The `(define (domain ...))` in the file, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub domain: Option<Domain>,
    /// The `(define (problem ...))` in the file, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub problem: Option<Problem>,
}
