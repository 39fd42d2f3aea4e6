//! The `expression` perception rule: a predicate users define in `perception.yaml` as a test over
//! object positions, sizes, distances, attributes and the gripper, without Rust.
//!
//! ```yaml
//! predicates:
//!   # (on-burner ?f ?s): the food lies on the bare stove, over its burner and less than 2 cm
//!   # above its top, and nobody holds it.
//!   on-burner:
//!     rule: expression
//!     args: [f, s]
//!     test: "horizontal(f, s) <= radius(s) and z(f) - top(s) < 0.02 and not held(f)"
//! ```
//!
//! `args` names the predicate's parameters in order; the test reads them by those names. The
//! language:
//!
//! | form | meaning |
//! |---|---|
//! | `x(o)`, `y(o)`, `z(o)` | the centre of the object's base, metres (robot base frame) |
//! | `top(o)`, `height(o)`, `radius(o)`, `inner_radius(o)` | its top's height, height, footprint radius, the radius within its rim (containers) |
//! | `distance(a, b)`, `horizontal(a, b)` | between the base centres, in space and on the table plane |
//! | `hand_x()`, `hand_y()`, `hand_z()`, `openness()` | the end-effector's position, the gripper's openness (0 closed … 100 open) |
//! | `hand_distance(o)` | from the end-effector to the object's centre |
//! | `held(o)` | the gripper holds the object (its sensor, or closed within 5 cm) |
//! | `attribute(o, "lit")` | an attribute, compared with `==` or `!=` to `true`, a number or a `"text"` |
//! | `abs(v)`, `min(a, b)`, `max(a, b)` | |
//! | `+ - * /`, `< <= > >= == !=`, `and or not`, `( )` | the usual precedence: `not`, then `* /`, `+ -`, comparisons, `and`, `or` |
//!
//! The test is parsed and type-checked when the file is read, so a typo is an error at load
//! time with its column, not a fact that is silently false. An object the snapshot lacks makes
//! the atom false, as for every rule.

use std::fmt;

use crate::perception::perceive::Perceive;
use crate::perception::rules::held;
use crate::snapshot::{AttrValue, ObjectView, Snapshot};

/// Metres between a closed gripper and an object it holds, for robots without a grip sensor
/// (the `holding` rule's default).
const HOLD_DISTANCE: f64 = 0.05;

/// A mistake in a test: where (column from 1, in characters) and what.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExpressionError {
    /// The column in the test text, from 1.
    pub column: usize,
    /// What was expected or is wrong.
    pub message: String,
}

impl fmt::Display for ExpressionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "column {}: {}", self.column, self.message)
    }
}

/// The compiled rule: a boolean test over the arguments.
#[derive(Debug, Clone)]
pub(crate) struct Expression {
    test: Expr,
}

impl Expression {
    /// Parses and type-checks `test` over the parameters `args`.
    pub(crate) fn compile(args: &[String], test: &str) -> Result<Self, ExpressionError> {
        for (i, a) in args.iter().enumerate() {
            let valid = a.chars().next().is_some_and(|c| c.is_alphabetic() || c == '_')
                && a.chars().all(|c| c.is_alphanumeric() || c == '_');
            if !valid || KEYWORDS.contains(&a.as_str()) || function(a).is_some() {
                return Err(ExpressionError {
                    column: 0,
                    message: format!(
                        "argument `{a}` must be a name (letters, digits, `_`) that is not a \
                         keyword or function"
                    ),
                });
            }
            if args[..i].contains(a) {
                return Err(ExpressionError {
                    column: 0,
                    message: format!("argument `{a}` is named twice"),
                });
            }
        }
        let tokens = tokenize(test)?;
        let mut parser = Parser { tokens: &tokens, at: 0, args, end: test.chars().count() + 1 };
        let (expr, ty) = parser.or()?;
        if let Some(token) = parser.tokens.get(parser.at) {
            return Err(ExpressionError {
                column: token.column,
                message: format!("expected `and`, `or` or the end, found {}", token.kind),
            });
        }
        if ty != Type::Bool {
            return Err(ExpressionError {
                column: 1,
                message: format!("the test must be true or false, this is {ty}"),
            });
        }
        Ok(Self { test: expr })
    }
}

impl Perceive for Expression {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        if !args.iter().all(|name| world.object(name).is_some()) {
            return false;
        }
        let context = Context { args, world };
        matches!(context.eval(&self.test), Value::Bool(true))
    }
}

const KEYWORDS: [&str; 5] = ["and", "or", "not", "true", "false"];

/// The functions, by name: parameter types and result.
fn function(name: &str) -> Option<(Func, &'static [Type], Type)> {
    use Type::{Num, Object, Text};
    const O: &[Type] = &[Object];
    const OO: &[Type] = &[Object, Object];
    Some(match name {
        "x" => (Func::X, O, Num),
        "y" => (Func::Y, O, Num),
        "z" => (Func::Z, O, Num),
        "top" => (Func::Top, O, Num),
        "height" => (Func::Height, O, Num),
        "radius" => (Func::Radius, O, Num),
        "inner_radius" => (Func::InnerRadius, O, Num),
        "distance" => (Func::Distance, OO, Num),
        "horizontal" => (Func::Horizontal, OO, Num),
        "hand_x" => (Func::HandX, &[], Num),
        "hand_y" => (Func::HandY, &[], Num),
        "hand_z" => (Func::HandZ, &[], Num),
        "openness" => (Func::Openness, &[], Num),
        "hand_distance" => (Func::HandDistance, O, Num),
        "held" => (Func::Held, O, Type::Bool),
        "attribute" => (Func::Attribute, &[Object, Text], Type::Attribute),
        "abs" => (Func::Abs, &[Num], Num),
        "min" => (Func::Min, &[Num, Num], Num),
        "max" => (Func::Max, &[Num, Num], Num),
        _ => return None,
    })
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Func {
    X,
    Y,
    Z,
    Top,
    Height,
    Radius,
    InnerRadius,
    Distance,
    Horizontal,
    HandX,
    HandY,
    HandZ,
    Openness,
    HandDistance,
    Held,
    Attribute,
    Abs,
    Min,
    Max,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Type {
    Num,
    Bool,
    Text,
    Object,
    /// An attribute's value: its type is known only when the rule runs.
    Attribute,
}

impl fmt::Display for Type {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Type::Num => "a number",
            Type::Bool => "a truth value",
            Type::Text => "a text",
            Type::Object => "an object",
            Type::Attribute => "an attribute",
        })
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
}

#[derive(Debug, Clone, PartialEq)]
enum Expr {
    Num(f64),
    Bool(bool),
    /// Always [`AttrValue::Text`]: built once, so comparing it with an attribute allocates
    /// nothing in the control loop.
    Text(AttrValue),
    Arg(usize),
    Call(Func, Vec<Expr>),
    Neg(Box<Expr>),
    Not(Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
}

#[derive(Debug, Clone, PartialEq)]
enum TokenKind {
    Number(f64),
    Text(String),
    Name(String),
    Symbol(&'static str),
}

impl fmt::Display for TokenKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TokenKind::Number(n) => write!(f, "the number {n}"),
            TokenKind::Text(t) => write!(f, "the text \"{t}\""),
            TokenKind::Name(n) => write!(f, "`{n}`"),
            TokenKind::Symbol(s) => write!(f, "`{s}`"),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
struct Token {
    kind: TokenKind,
    column: usize,
}

const SYMBOLS: [&str; 13] = ["<=", ">=", "==", "!=", "<", ">", "+", "-", "*", "/", "(", ")", ","];

fn tokenize(text: &str) -> Result<Vec<Token>, ExpressionError> {
    let chars: Vec<char> = text.chars().collect();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let column = i + 1;
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit()
            || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit))
        {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                i += 1;
            }
            // An exponent: 1e-3.
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '-' || chars[j] == '+') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    i = j;
                    while i < chars.len() && chars[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            let literal: String = chars[start..i].iter().collect();
            let value = literal.parse::<f64>().map_err(|_| ExpressionError {
                column,
                message: format!("`{literal}` is not a number"),
            })?;
            tokens.push(Token { kind: TokenKind::Number(value), column });
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            tokens.push(Token { kind: TokenKind::Name(chars[start..i].iter().collect()), column });
        } else if c == '"' || c == '\'' {
            let start = i + 1;
            i += 1;
            while i < chars.len() && chars[i] != c {
                i += 1;
            }
            if i == chars.len() {
                return Err(ExpressionError { column, message: "the text is not closed".into() });
            }
            tokens.push(Token { kind: TokenKind::Text(chars[start..i].iter().collect()), column });
            i += 1;
        } else {
            let rest: String = chars[i..chars.len().min(i + 2)].iter().collect();
            let Some(symbol) = SYMBOLS.iter().find(|s| rest.starts_with(**s)) else {
                return Err(ExpressionError { column, message: format!("unexpected `{c}`") });
            };
            i += symbol.chars().count();
            tokens.push(Token { kind: TokenKind::Symbol(symbol), column });
        }
    }
    Ok(tokens)
}

/// Recursive descent, one method per precedence level, each returning the expression with its
/// type.
struct Parser<'a> {
    tokens: &'a [Token],
    at: usize,
    args: &'a [String],
    /// The column just past the text, for "found the end".
    end: usize,
}

type Parsed = Result<(Expr, Type), ExpressionError>;

impl Parser<'_> {
    fn peek(&self) -> Option<&TokenKind> {
        self.tokens.get(self.at).map(|t| &t.kind)
    }

    fn column(&self) -> usize {
        self.tokens.get(self.at).map_or(self.end, |t| t.column)
    }

    fn error(&self, message: String) -> ExpressionError {
        ExpressionError { column: self.column(), message }
    }

    fn found(&self) -> String {
        self.peek().map_or_else(|| "the end".to_owned(), ToString::to_string)
    }

    fn eat_symbol(&mut self, symbol: &str) -> bool {
        if matches!(self.peek(), Some(TokenKind::Symbol(s)) if *s == symbol) {
            self.at += 1;
            true
        } else {
            false
        }
    }

    fn eat_name(&mut self, name: &str) -> bool {
        if matches!(self.peek(), Some(TokenKind::Name(n)) if n == name) {
            self.at += 1;
            true
        } else {
            false
        }
    }

    fn expect(
        &self,
        ty: Type,
        want: Type,
        column: usize,
        what: &str,
    ) -> Result<(), ExpressionError> {
        if ty == want {
            Ok(())
        } else {
            Err(ExpressionError { column, message: format!("{what} needs {want}, this is {ty}") })
        }
    }

    fn or(&mut self) -> Parsed {
        self.logical("or", BinOp::Or, Self::and)
    }

    fn and(&mut self) -> Parsed {
        self.logical("and", BinOp::And, Self::not)
    }

    /// `operand (word operand)*`, every operand a truth value when there is more than one.
    fn logical(&mut self, word: &str, op: BinOp, operand: fn(&mut Self) -> Parsed) -> Parsed {
        let what = format!("`{word}`");
        let column = self.column();
        let (mut left, ty) = operand(self)?;
        let mut checked = false;
        while self.eat_name(word) {
            if !checked {
                self.expect(ty, Type::Bool, column, &what)?;
                checked = true;
            }
            let column = self.column();
            let (right, rt) = operand(self)?;
            self.expect(rt, Type::Bool, column, &what)?;
            left = Expr::Binary(op, Box::new(left), Box::new(right));
        }
        Ok((left, if checked { Type::Bool } else { ty }))
    }

    fn not(&mut self) -> Parsed {
        if self.eat_name("not") {
            let column = self.column();
            let (inner, ty) = self.not()?;
            self.expect(ty, Type::Bool, column, "`not`")?;
            return Ok((Expr::Not(Box::new(inner)), Type::Bool));
        }
        self.comparison()
    }

    fn comparison(&mut self) -> Parsed {
        let column = self.column();
        let (left, lt) = self.sum()?;
        let op = match self.peek() {
            Some(TokenKind::Symbol("<")) => BinOp::Lt,
            Some(TokenKind::Symbol("<=")) => BinOp::Le,
            Some(TokenKind::Symbol(">")) => BinOp::Gt,
            Some(TokenKind::Symbol(">=")) => BinOp::Ge,
            Some(TokenKind::Symbol("==")) => BinOp::Eq,
            Some(TokenKind::Symbol("!=")) => BinOp::Ne,
            _ => return Ok((left, lt)),
        };
        self.at += 1;
        let right_column = self.column();
        let (right, rt) = self.sum()?;
        if matches!(op, BinOp::Eq | BinOp::Ne) {
            let comparable = lt == rt && lt != Type::Object
                || (lt == Type::Attribute && matches!(rt, Type::Num | Type::Bool | Type::Text))
                || (rt == Type::Attribute && matches!(lt, Type::Num | Type::Bool | Type::Text));
            if !comparable {
                return Err(ExpressionError {
                    column,
                    message: format!("cannot compare {lt} with {rt}"),
                });
            }
        } else {
            self.expect(lt, Type::Num, column, "a comparison")?;
            self.expect(rt, Type::Num, right_column, "a comparison")?;
        }
        if matches!(self.peek(), Some(TokenKind::Symbol("<" | "<=" | ">" | ">=" | "==" | "!="))) {
            return Err(self.error("comparisons do not chain: join them with `and`".into()));
        }
        Ok((Expr::Binary(op, Box::new(left), Box::new(right)), Type::Bool))
    }

    fn sum(&mut self) -> Parsed {
        self.arithmetic([("+", BinOp::Add), ("-", BinOp::Sub)], "`+` and `-`", Self::product)
    }

    fn product(&mut self) -> Parsed {
        self.arithmetic([("*", BinOp::Mul), ("/", BinOp::Div)], "`*` and `/`", Self::unary)
    }

    /// `operand (symbol operand)*` over numbers, left-associative.
    fn arithmetic(
        &mut self,
        symbols: [(&str, BinOp); 2],
        what: &str,
        operand: fn(&mut Self) -> Parsed,
    ) -> Parsed {
        let column = self.column();
        let (mut left, mut ty) = operand(self)?;
        while let Some(op) = symbols.iter().find(|(s, _)| self.eat_symbol(s)).map(|(_, op)| *op) {
            self.expect(ty, Type::Num, column, what)?;
            let right_column = self.column();
            let (right, rt) = operand(self)?;
            self.expect(rt, Type::Num, right_column, what)?;
            left = Expr::Binary(op, Box::new(left), Box::new(right));
            ty = Type::Num;
        }
        Ok((left, ty))
    }

    fn unary(&mut self) -> Parsed {
        if self.eat_symbol("-") {
            let column = self.column();
            let (inner, ty) = self.unary()?;
            self.expect(ty, Type::Num, column, "`-`")?;
            return Ok((Expr::Neg(Box::new(inner)), Type::Num));
        }
        self.atom()
    }

    fn atom(&mut self) -> Parsed {
        let column = self.column();
        let Some(token) = self.peek().cloned() else {
            return Err(self.error("expected a value, found the end".into()));
        };
        self.at += 1;
        match token {
            TokenKind::Number(n) => Ok((Expr::Num(n), Type::Num)),
            TokenKind::Text(t) => Ok((Expr::Text(AttrValue::Text(t)), Type::Text)),
            TokenKind::Symbol("(") => {
                let inner = self.or()?;
                if !self.eat_symbol(")") {
                    return Err(self.error(format!("expected `)`, found {}", self.found())));
                }
                Ok(inner)
            }
            TokenKind::Name(name) if name == "true" => Ok((Expr::Bool(true), Type::Bool)),
            TokenKind::Name(name) if name == "false" => Ok((Expr::Bool(false), Type::Bool)),
            TokenKind::Name(name) => {
                if let Some(i) = self.args.iter().position(|a| *a == name) {
                    return Ok((Expr::Arg(i), Type::Object));
                }
                let Some((func, params, result)) = function(&name) else {
                    return Err(ExpressionError {
                        column,
                        message: format!(
                            "`{name}` is neither an argument ({}) nor a function",
                            self.args.join(", ")
                        ),
                    });
                };
                self.call(&name, func, params, result)
            }
            other => {
                self.at -= 1;
                Err(self.error(format!("expected a value, found {other}")))
            }
        }
    }

    fn call(&mut self, name: &str, func: Func, params: &[Type], result: Type) -> Parsed {
        if !self.eat_symbol("(") {
            return Err(self.error(format!("expected `(` after `{name}`, found {}", self.found())));
        }
        let mut arguments = Vec::with_capacity(params.len());
        for (k, param) in params.iter().enumerate() {
            if k > 0 && !self.eat_symbol(",") {
                return Err(self.error(format!(
                    "`{name}` takes {} arguments: expected `,`, found {}",
                    params.len(),
                    self.found()
                )));
            }
            let column = self.column();
            // No function takes a truth value, so an argument stops before `and`, `or` and
            // comparisons: `radius(s and …` then says the `)` is missing.
            let (argument, ty) = self.sum()?;
            if ty != *param {
                return Err(ExpressionError {
                    column,
                    message: format!(
                        "argument {} of `{name}` must be {param}, this is {ty}",
                        k + 1
                    ),
                });
            }
            arguments.push(argument);
        }
        if !self.eat_symbol(")") {
            return Err(self.error(format!(
                "`{name}` takes {} argument(s): expected `)`, found {}",
                params.len(),
                self.found()
            )));
        }
        Ok((Expr::Call(func, arguments), result))
    }
}

/// A value while a test runs.
#[derive(Debug, Clone, PartialEq)]
enum Value<'a> {
    Num(f64),
    Bool(bool),
    Text(&'a AttrValue),
    Object(usize),
    /// An attribute the object may lack.
    Attribute(Option<&'a AttrValue>),
}

/// The atom's arguments, every one present in the snapshot (checked before evaluating).
struct Context<'a> {
    args: &'a [String],
    world: &'a Snapshot,
}

impl<'a> Context<'a> {
    fn num(&self, e: &'a Expr) -> f64 {
        match self.eval(e) {
            Value::Num(v) => v,
            _ => f64::NAN,
        }
    }

    fn object(&self, e: &'a Expr) -> Option<&'a ObjectView> {
        match self.eval(e) {
            Value::Object(i) => self.args.get(i).and_then(|name| self.world.object(name)),
            _ => None,
        }
    }

    fn eval(&self, e: &'a Expr) -> Value<'a> {
        match e {
            Expr::Num(v) => Value::Num(*v),
            Expr::Bool(b) => Value::Bool(*b),
            Expr::Text(t) => Value::Text(t),
            Expr::Arg(i) => Value::Object(*i),
            Expr::Neg(inner) => Value::Num(-self.num(inner)),
            Expr::Not(inner) => Value::Bool(!matches!(self.eval(inner), Value::Bool(true))),
            Expr::Binary(op, a, b) => self.binary(*op, a, b),
            Expr::Call(func, args) => self.call(*func, args),
        }
    }

    fn binary(&self, op: BinOp, a: &'a Expr, b: &'a Expr) -> Value<'a> {
        let truth = |v: Value<'_>| matches!(v, Value::Bool(true));
        match op {
            BinOp::And => Value::Bool(truth(self.eval(a)) && truth(self.eval(b))),
            BinOp::Or => Value::Bool(truth(self.eval(a)) || truth(self.eval(b))),
            BinOp::Add => Value::Num(self.num(a) + self.num(b)),
            BinOp::Sub => Value::Num(self.num(a) - self.num(b)),
            BinOp::Mul => Value::Num(self.num(a) * self.num(b)),
            BinOp::Div => Value::Num(self.num(a) / self.num(b)),
            // NaN (a division by zero, a missing value) compares false, so the fact does not hold.
            BinOp::Lt => Value::Bool(self.num(a) < self.num(b)),
            BinOp::Le => Value::Bool(self.num(a) <= self.num(b)),
            BinOp::Gt => Value::Bool(self.num(a) > self.num(b)),
            BinOp::Ge => Value::Bool(self.num(a) >= self.num(b)),
            BinOp::Eq => Value::Bool(equal(&self.eval(a), &self.eval(b))),
            BinOp::Ne => Value::Bool(!equal(&self.eval(a), &self.eval(b))),
        }
    }

    fn call(&self, func: Func, args: &'a [Expr]) -> Value<'a> {
        let first = || args.first().and_then(|a| self.object(a));
        let second = || args.get(1).and_then(|a| self.object(a));
        let of = |f: fn(&ObjectView) -> f64| Value::Num(first().map_or(f64::NAN, f));
        let between = |f: fn(&ObjectView, &ObjectView) -> f64| {
            Value::Num(match (first(), second()) {
                (Some(a), Some(b)) => f(a, b),
                _ => f64::NAN,
            })
        };
        let hand = self.world.end_effector;
        match func {
            Func::X => of(|o| o.position.x),
            Func::Y => of(|o| o.position.y),
            Func::Z => of(|o| o.position.z),
            Func::Top => of(|o| o.position.z + o.height),
            Func::Height => of(|o| o.height),
            Func::Radius => of(|o| o.radius),
            Func::InnerRadius => of(|o| o.inner_radius),
            Func::Distance => between(|a, b| (a.position - b.position).norm()),
            Func::Horizontal => between(|a, b| (a.position.xy() - b.position.xy()).norm()),
            Func::HandX => Value::Num(hand.x),
            Func::HandY => Value::Num(hand.y),
            Func::HandZ => Value::Num(hand.z),
            Func::Openness => Value::Num(self.world.openness),
            Func::HandDistance => Value::Num(first().map_or(f64::NAN, |o| {
                let centre = o.position + nalgebra::Vector3::new(0.0, 0.0, o.height / 2.0);
                (centre - hand).norm()
            })),
            Func::Held => {
                let name = args.first().and_then(|a| match self.eval(a) {
                    Value::Object(i) => self.args.get(i).map(String::as_str),
                    _ => None,
                });
                Value::Bool(name.is_some_and(|n| held(self.world, n, HOLD_DISTANCE)))
            }
            Func::Attribute => {
                let key = match args.get(1).map(|a| self.eval(a)) {
                    Some(Value::Text(AttrValue::Text(t))) => Some(t.as_str()),
                    _ => None,
                };
                Value::Attribute(first().zip(key).and_then(|(o, k)| o.attributes.get(k)))
            }
            Func::Abs => Value::Num(args.first().map_or(f64::NAN, |a| self.num(a).abs())),
            Func::Min => Value::Num(match args {
                [a, b] => self.num(a).min(self.num(b)),
                _ => f64::NAN,
            }),
            Func::Max => Value::Num(match args {
                [a, b] => self.num(a).max(self.num(b)),
                _ => f64::NAN,
            }),
        }
    }
}

/// `==` as the `attribute` rule compares ([`AttrValue::matches`]); numbers exactly.
fn equal(a: &Value<'_>, b: &Value<'_>) -> bool {
    match (a, b) {
        (Value::Attribute(attr), other) | (other, Value::Attribute(attr)) => {
            attr.is_some_and(|attr| match other {
                Value::Num(n) => attr.matches(&AttrValue::Number(*n)),
                Value::Bool(x) => attr.matches(&AttrValue::Bool(*x)),
                Value::Text(t) => attr.matches(t),
                _ => false,
            })
        }
        (Value::Num(x), Value::Num(y)) => x == y,
        (Value::Bool(x), Value::Bool(y)) => x == y,
        (Value::Text(x), Value::Text(y)) => x.matches(y),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Vector3;

    use super::*;
    use crate::snapshot::ShapeKind;

    fn object(position: [f64; 3], radius: f64, height: f64) -> ObjectView {
        crate::perception::rules::tests::object(ShapeKind::Cylinder, position, radius, height)
    }

    fn world() -> Snapshot {
        let mut world = Snapshot::empty();
        world.end_effector = Vector3::new(0.65, 0.1, 0.3);
        world.openness = 100.0;
        let mut stove = object([0.65, 0.1, 0.0], 0.085, 0.01);
        stove.attributes.insert("lit".into(), AttrValue::Bool(true));
        world.objects.insert("stove2".into(), stove);
        let mut food = object([0.67, 0.1, 0.012], 0.04, 0.04);
        food.attributes.insert("temperature".into(), AttrValue::Text("warm".into()));
        world.objects.insert("croissant".into(), food);
        world
    }

    fn holds(test: &str) -> bool {
        let args = ["f".to_owned(), "s".to_owned()];
        let rule = Expression::compile(&args, test).unwrap_or_else(|e| panic!("{test}: {e}"));
        rule.holds(&["croissant".into(), "stove2".into()], &world())
    }

    fn error(test: &str) -> String {
        let args = ["f".to_owned(), "s".to_owned()];
        Expression::compile(&args, test).map(|_| ()).unwrap_err().to_string()
    }

    #[test]
    fn tests_read_positions_sizes_and_attributes() {
        assert!(holds("horizontal(f, s) <= radius(s) and z(f) - top(s) < 0.02 and not held(f)"));
        assert!(!holds("z(f) - top(s) < 0.001"));
        assert!(holds("attribute(s, \"lit\") == true and attribute(f, 'temperature') != \"hot\""));
        assert!(holds("abs(x(f) - x(s)) < 3e-2 or false"));
        assert!(holds("hand_z() > 0.25 and openness() >= 50 and hand_distance(s) > 0.2"));
        assert!(holds("-(1 + 2) * 2 == -6 and max(1, min(2, 3)) == 2"));
        // A missing attribute is not equal to anything; a division by zero compares false.
        assert!(!holds("attribute(s, \"colour\") == \"red\""));
        assert!(!holds("1 / 0 - 1 / 0 < 1"));
        // Precedence: `not` binds tighter than `and`, `and` than `or`.
        assert!(holds("not false and false or true"));
    }

    #[test]
    fn a_missing_object_makes_the_atom_false() {
        let rule = Expression::compile(&["f".to_owned()], "true").expect("compiles");
        assert!(!rule.holds(&["bagel".into()], &world()));
    }

    #[test]
    fn mistakes_are_reported_at_their_column() {
        assert_eq!(error("z(f) <"), "column 7: expected a value, found the end");
        assert_eq!(error("z(g) < 1"), "column 3: `g` is neither an argument (f, s) nor a function");
        assert_eq!(
            error("z(f, s) < 1"),
            "column 4: `z` takes 1 argument(s): expected `)`, found `,`"
        );
        assert_eq!(error("z(f) + 1"), "column 1: the test must be true or false, this is a number");
        assert_eq!(
            error("held(f) < 1"),
            "column 1: a comparison needs a number, this is a truth value"
        );
        assert_eq!(
            error("0 < z(f) < 1"),
            "column 10: comparisons do not chain: join them with `and`"
        );
        assert_eq!(error("z(s) == s"), "column 1: cannot compare a number with an object");
        assert_eq!(error("x(f) < 1 $"), "column 10: unexpected `$`");
        assert_eq!(
            error("top(\"s\") > 0"),
            "column 5: argument 1 of `top` must be an object, this is a text"
        );
        assert!(error("held(f) and (true").starts_with("column 18: expected `)`"));
        let twice = Expression::compile(&["f".into(), "f".into()], "true").unwrap_err();
        assert!(twice.message.contains("named twice"), "{twice}");
    }
}
