//! Bindings (`skills.yaml` in a domain folder): which IS²L skill carries out each action schema,
//! which parameter is the skill's reference object, which high-level states condition its
//! network, and when to give up.
//!
//! ```yaml
//! defaults: { timeout: 30, patience: 4 }
//! actions:
//!   grasp:
//!     skill: grasp                # demos in demos/grasp/, learned on first use
//!     reference: ?f               # δ is measured to the food
//!     demo_reference: croissant   # its name in the demonstrations (if not obvious)
//!     effect: "from-{?c}"         # the demonstrated effect label, with arguments substituted
//!     states:
//!       grasped: "(holding ?f)"   # "true"/"false" from a perceived fact
//!       temperature: { attribute: temperature, of: f }   # `?` optional (quote it in {…})
//!     start: random               # from a random pose 20–40 cm above the table (paper 4.2.3)
//!     fine_within: 0.2            # fine network within 20 cm of the reference (default 0.10)
//!     fine: { positions: 11, side: 0.36 }   # its vicinity: P positions over Q m (default 7, 0.20;
//!                                           # `fine: auto` or `positions: auto`: chosen by evaluation)
//!     waypoints: 20               # waypoints per demonstration (default 10)
//!   fetch:
//!     skill: fetch
//!     reference: c
//!     reference_point: handle     # δ to the container's handle, where the hand closes
//!   set-on:
//!     skill: set-on
//!     reference: s
//!     tool: c                     # δ from the carried container, not the hand (tool_point.rs)
//!   heat:
//!     wait: true                  # no movement: hands off until the effects are observed
//!     timeout: 60
//! ```

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{Error, Result};
use crate::facts::{Fact, FactSet};
use crate::learning::{FinePositions, FineWithin, LearningOverrides};
use crate::snapshot::{AttrValue, Snapshot};
use skills::structure::{Score, Structure};

/// A domain folder's `skills.yaml`: which skill carries out each action of the domain, or that
/// the action only waits.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(title = "skills.yaml")]
struct RawFile {
    /// Values for every action that does not give its own.
    #[serde(default)]
    defaults: RawDefaults,
    /// One entry per action schema of the domain, by name; every action needs one.
    actions: BTreeMap<String, RawBinding>,
}

/// Defaults of every binding.
#[derive(Debug, Clone, Default, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawDefaults {
    /// Simulated seconds after which an action counts as stalled (default 30).
    timeout: Option<f64>,
    /// Simulated seconds without progress after which an action counts as stalled (default 4).
    patience: Option<f64>,
}

/// How one action is carried out: `skill: NAME` with its `reference`, or `wait: true`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawBinding {
    /// The skill's name: learned from `demos/<skill>/` on first use and cached in
    /// `.cache/<skill>.skill.json`.
    skill: Option<String>,
    /// A learned skill file to use instead (`planner learn -o`), relative to the domain folder.
    file: Option<PathBuf>,
    /// The demonstrations folder, relative to the domain folder (default `demos/<skill>`).
    demos: Option<PathBuf>,
    /// The action parameter (`?f`) naming the skill's reference object: the relation state is
    /// the end-effector's position minus this object's.
    reference: Option<String>,
    /// The reference object's name in the demonstrations, when they record several objects and
    /// none as `target` (the simulator's demonstrator records it as `target`).
    demo_reference: Option<String>,
    /// The point of the reference object the relation is measured to: `base` (its position,
    /// the default) or `handle` (a container's handle). Where the hand ends is where the
    /// networks resolve the relation finest; the demonstrations must record `target` at the
    /// same point (a teaching file's `reference_point`).
    #[serde(default)]
    reference_point: sim::reference_point::ReferencePoint,
    /// The action parameter (`?c`) naming an object the end-effector holds when the action
    /// starts: the relation state is then measured from that object (the tool point: where it
    /// is at the start, moved with the end-effector) instead of from the end-effector, so a
    /// skill that carries something brings the object, not the hand, to its place. The
    /// demonstrations record the held object as `held`.
    tool: Option<String>,
    /// The demonstrated effect label that ends the skill, with arguments substituted
    /// (`from-{?c}`; default the skill's name).
    effect: Option<String>,
    /// The high-level states the skill's network is conditioned on, by the name the
    /// demonstrations record them under.
    #[serde(default)]
    states: BTreeMap<String, StateSource>,
    /// `true`: the action moves nothing; the executor waits until its effects are observed (a
    /// croissant heating). Give no `skill` then.
    #[serde(default)]
    wait: bool,
    /// Simulated seconds after which the action counts as stalled (default: `defaults.timeout`).
    timeout: Option<f64>,
    /// Simulated seconds without progress after which the action counts as stalled (default:
    /// `defaults.patience`).
    patience: Option<f64>,
    /// Where the end-effector starts the action from.
    #[serde(default)]
    start: Option<RawStart>,
    /// Distance to the reference object, metres, within which the fine network answers (default
    /// 0.10), or `auto`: chosen when the skill is learned, by evaluating 0.03 to 0.20 m in
    /// `skill eval`'s rollouts (100 starts, seed 0) and keeping the best (`planner skill show`
    /// lists every candidate's result).
    fine_within: Option<RawFineWithin>,
    /// The fine network's vicinity: `positions` relation positions per axis over a cube of
    /// `side` metres around the reference (default 7 over 0.20 m). A skill that ends farther
    /// than `side / 2` from its reference (a container taken by its handle) needs a larger one.
    /// `fine: auto` (or `positions: auto`) chooses the positions when the skill is learned, by
    /// learning and evaluating it with each of 7 to 17 (`skills::fine_resolution::FINE_POSITIONS_CANDIDATES`).
    fine: Option<RawFine>,
    /// Waypoints per demonstration, shared among its phases (default 10, 2 to 1000): long
    /// demonstrations (a container carried across the table) need more.
    waypoints: Option<usize>,
    /// The coarse network's vicinity: `positions` relation positions per axis (2 to 64) over a
    /// cube of `side` metres (default 8 over 0.40 m).
    coarse: Option<RawCoarse>,
    /// `fixed` (every state into every child, the paper's default) or `learned` (hill climbing).
    structure: Option<RawStructure>,
    /// The score of structure learning: `bic` (default) or `aic`.
    score: Option<RawScore>,
    /// Movement length bins over one grid spacing (1 to 64).
    move_distance_bins: Option<usize>,
    /// The largest neighbour-fallback radius, in relation bins (0 to 16).
    neighbours: Option<u16>,
    /// The Dirichlet pseudo-count per CPD cell (1 = Laplace; > 0, at most 1e6).
    prior: Option<f64>,
    /// `false`: inferred moves may carry the end-effector past the demonstrated end relation.
    clamp_to_end: Option<bool>,
    /// Count the demonstrated move at each waypoint this many extra times (at most 100).
    demo_move_weight: Option<u32>,
}

/// `coarse: { positions: P, side: Q }`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawCoarse {
    /// Relation positions per axis (2 to 64).
    positions: Option<usize>,
    /// The cube's side, metres.
    side: Option<f64>,
}

/// `structure: fixed | learned`.
#[derive(Debug, Clone, Copy, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
enum RawStructure {
    /// Every parent into every child.
    Fixed,
    /// Chosen by hill climbing on the score.
    Learned,
}

/// `score: bic | aic`.
#[derive(Debug, Clone, Copy, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
enum RawScore {
    /// Bayesian information criterion.
    Bic,
    /// Akaike information criterion.
    Aic,
}

/// `fine_within: METRES | auto`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
enum RawFineWithin {
    /// Metres.
    Metres(f64),
    /// `auto`.
    Name(String),
}

/// `fine: auto | { positions: P | auto, side: Q }`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
enum RawFine {
    /// `auto`: the positions chosen from the data over the default side.
    Name(String),
    /// The vicinity.
    Vicinity(RawVicinity),
}

/// `{ positions: P | auto, side: Q }`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawVicinity {
    /// Relation positions per axis (3 to 25), or `auto`.
    positions: RawPositions,
    /// The cube's side, metres (default 0.20).
    side: Option<f64>,
}

/// `positions: P | auto`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
enum RawPositions {
    /// A count.
    Count(usize),
    /// `auto`.
    Name(String),
}

/// `start: current | random | { lift: H }`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
enum RawStart {
    /// `current` (wherever the previous action left it) or `random` (a random pose 20-40 cm
    /// above the table, as in the paper's experiment 3).
    Name(String),
    /// Straight up by `lift` metres first, in (0, 1).
    Lift {
        /// Metres.
        lift: f64,
    },
}

/// Where the value of a high-level state comes from.
#[derive(Debug, Clone, PartialEq, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum StateSource {
    /// `"(holding ?f)"`: `true` when the fact (arguments substituted) is observed, else `false`.
    Fact(String),
    /// `{ attribute: temperature, of: ?f }`: the object's attribute value as text, renamed by
    /// `values` when given (`values: { "true": on, "false": off }` to match the demonstrations'
    /// vocabulary).
    Attribute {
        /// The attribute's name.
        attribute: String,
        /// The action parameter naming the object.
        of: String,
        #[serde(default)]
        /// Renames of the attribute's values to the demonstrations' vocabulary.
        values: BTreeMap<String, String>,
    },
}

/// The JSON Schema of `skills.yaml`, generated from the types the loader reads.
/// `planner schema skills` prints it.
pub fn skills_schema() -> serde_json::Value {
    schemars::schema_for!(RawFile).to_value()
}

/// Where the end-effector starts an action from.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub enum StartPose {
    /// Wherever the previous action left it.
    #[default]
    Current,
    /// A random pose in the scene's start region, drawn from the run's seed (paper 4.2.3: "the
    /// end-effector was randomly located over the setup, in a range of 20–40 cm of height").
    Random,
    /// `{ lift: 0.10 }`: straight up by this many metres first, as the demonstrations of a
    /// release do before carrying the food (so a held object clears the rim it was taken from).
    Lift(f64),
}

/// How an action is carried out.
#[derive(Debug, Clone, PartialEq)]
pub enum BindingKind {
    /// An IS²L skill moves the end-effector.
    Skill {
        /// The skill's name (its demos folder and cache file are named after it).
        skill: String,
        /// A learned skill file given explicitly, relative to the domain folder.
        file: Option<PathBuf>,
        /// The demonstrations folder (default `demos/<skill>/`).
        demos: PathBuf,
        /// Index of the reference parameter among the action's parameters.
        reference: usize,
        /// The reference object's name in the demonstrations (`None`: `target`, as the
        /// demonstrator records it, or the demonstrations' only object).
        demo_reference: Option<String>,
        /// The point of the reference object the relation is measured to.
        reference_point: sim::reference_point::ReferencePoint,
        /// Index of the parameter naming the held object the relation is measured from
        /// (`None`: from the end-effector).
        tool: Option<usize>,
        /// The effect label, `{?x}` standing for the action's arguments.
        effect: String,
        /// High-level state name -> its source, parameters by index.
        states: BTreeMap<String, StateSource>,
        /// What the binding changes of the skill's default learning settings (boxed: most
        /// bindings change nothing).
        learning: Box<LearningOverrides>,
    },
    /// No movement: keep still, hands off, until the action's effects are observed.
    Wait,
}

/// One action schema's binding, resolved against the domain.
#[derive(Debug, Clone, PartialEq)]
pub struct Binding {
    /// The action schema's name.
    pub action: String,
    /// The action's parameter names (with `?`), in order.
    pub params: Vec<String>,
    /// What executes it: a skill, or waiting.
    pub kind: BindingKind,
    /// Simulated seconds after which the action counts as stalled.
    pub timeout: f64,
    /// Simulated seconds without progress after which the action counts as stalled.
    pub patience: f64,
    /// Where the end-effector goes before the skill starts.
    pub start: StartPose,
}

/// Every binding of a domain folder.
#[derive(Debug, Clone)]
pub struct BindingSet {
    /// The `skills.yaml` the bindings were read from.
    pub path: PathBuf,
    /// The bindings by action name.
    pub bindings: BTreeMap<String, Binding>,
    /// The 1-based line of each action's entry, for messages (YAML values carry no spans).
    lines: BTreeMap<String, usize>,
}

/// What of the domain a `skills.yaml` is checked against: each action schema's parameter names
/// and each predicate's arity, by (lower-case) name.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Signature {
    /// Action name -> its parameters' names (`?f`, …).
    pub actions: BTreeMap<String, Vec<String>>,
    /// Predicate name -> its number of arguments.
    pub predicates: BTreeMap<String, usize>,
}

impl Signature {
    /// The signature of `domain`.
    pub fn of(domain: &planner::Domain) -> Self {
        let actions = domain
            .actions
            .iter()
            .map(|a| (a.name.clone(), a.parameters.iter().map(|p| p.name.to_lowercase()).collect()))
            .collect();
        let predicates =
            domain.predicates.iter().map(|p| (p.name.to_lowercase(), p.parameters.len())).collect();
        Self { actions, predicates }
    }
}

impl BindingSet {
    /// Reads `skills.yaml` and resolves it against the domain's signature: every action schema
    /// must be bound; every binding must name a schema and its parameters, every state fact a
    /// predicate of the domain with its arity.
    pub fn from_file(path: &Path, signature: &Signature) -> Result<Self> {
        let text = crate::text_file::read_text(path)?;
        Self::from_yaml(&text, path, signature)
    }

    /// As [`BindingSet::from_file`], from text.
    pub fn from_yaml(text: &str, path: &Path, signature: &Signature) -> Result<Self> {
        let actions = &signature.actions;
        let raw: RawFile = located_text::from_yaml(text).map_err(|e| Error::yaml(path, e))?;
        use located_text::Step::{Key, KeyName};
        // Each entry's place, as the parser has it (an action's binding starts there).
        let places: BTreeMap<String, located_text::Place> = raw
            .actions
            .keys()
            .filter_map(|k| {
                let place = located_text::locate(text, &[Key("actions"), KeyName(k)])?;
                Some((k.to_lowercase(), place))
            })
            .collect();
        let lines = places.iter().map(|(k, p)| (k.clone(), p.line)).collect();
        let written: BTreeMap<String, String> =
            raw.actions.keys().map(|k| (k.to_lowercase(), k.clone())).collect();
        let raw_key = |action: &str| written.get(action).map_or("", String::as_str);
        let raw_actions: BTreeMap<String, RawBinding> =
            raw.actions.into_iter().map(|(k, v)| (k.to_lowercase(), v)).collect();
        let place = |action: &str| places.get(action).copied();
        if let Some(unknown) = raw_actions.keys().find(|a| !actions.contains_key(*a)) {
            return Err(Error::config_at_place(
                path,
                place(unknown),
                format!("`{unknown}` is bound but the domain has no such action"),
            ));
        }
        let mut bindings = BTreeMap::new();
        for (action, params) in actions {
            let Some(rawb) = raw_actions.get(action) else {
                return Err(Error::MissingBinding {
                    path: path.to_path_buf(),
                    action: action.clone(),
                });
            };
            check_state_facts(rawb, &signature.predicates).map_err(|(state, m)| {
                let at = [Key("actions"), Key(raw_key(action)), Key("states"), Key(state)];
                let place = located_text::locate(text, &at).or(place(action));
                Error::config_at_place(
                    path,
                    place,
                    format!("action `{action}`: state `{state}`: {m}"),
                )
            })?;
            let binding = resolve(action, params, rawb, &raw.defaults).map_err(|m| {
                Error::config_at_place(path, place(action), format!("action `{action}`: {m}"))
            })?;
            bindings.insert(action.clone(), binding);
        }
        Ok(Self { path: path.to_path_buf(), bindings, lines })
    }

    /// The binding of an action schema.
    pub fn get(&self, action: &str) -> Option<&Binding> {
        self.bindings.get(action)
    }

    /// The 1-based line of an action's entry in `skills.yaml` (0 when not found).
    pub fn line_of(&self, action: &str) -> usize {
        self.lines.get(action).copied().unwrap_or(0)
    }
}

/// Every state read from a fact names a predicate of the domain, with its arity: a misspelt one
/// would never be observed, so the state would read `false` and the action time out. Facts that
/// do not parse are left to [`resolve`], which says so. The error: (state, what is wrong).
fn check_state_facts<'r>(
    raw: &'r RawBinding,
    predicates: &BTreeMap<String, usize>,
) -> std::result::Result<(), (&'r str, String)> {
    for (name, source) in &raw.states {
        let StateSource::Fact(text) = source else { continue };
        let Some(fact) = Fact::parse(text) else { continue };
        let predicate = fact.predicate.to_lowercase();
        match predicates.get(&predicate) {
            None => {
                let known: Vec<&str> = predicates.keys().map(String::as_str).collect();
                return Err((
                    name,
                    format!(
                        "`{text}` names no predicate of the domain (it has: {})",
                        known.join(", ")
                    ),
                ));
            }
            Some(&arity) if arity != fact.args.len() => {
                return Err((
                    name,
                    format!(
                        "`{text}` gives {} argument(s); `{predicate}` takes {arity}",
                        fact.args.len()
                    ),
                ));
            }
            Some(_) => {}
        }
    }
    Ok(())
}

/// Finds a parameter by name, written with or without its `?` (YAML flow mappings need `?f` quoted).
fn param_index(params: &[String], name: &str) -> std::result::Result<usize, String> {
    let name = name.trim().to_lowercase();
    let name = if name.starts_with('?') { name } else { format!("?{name}") };
    params.iter().position(|p| *p == name).ok_or_else(|| {
        format!("`{name}` is not one of the action's parameters ({})", params.join(" "))
    })
}

fn resolve(
    action: &str,
    params: &[String],
    raw: &RawBinding,
    defaults: &RawDefaults,
) -> std::result::Result<Binding, String> {
    let timeout = raw.timeout.or(defaults.timeout).unwrap_or(30.0);
    let patience = raw.patience.or(defaults.patience).unwrap_or(4.0);
    for (what, v) in [("timeout", timeout), ("patience", patience)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(format!("`{what}` must be a positive number of seconds, got {v}"));
        }
    }
    let start = match &raw.start {
        None => StartPose::Current,
        Some(RawStart::Name(n)) if n == "current" => StartPose::Current,
        Some(RawStart::Name(n)) if n == "random" => StartPose::Random,
        Some(RawStart::Name(n)) => {
            return Err(format!("`start: {n}` is not one of current, random, {{ lift: METRES }}"));
        }
        Some(RawStart::Lift { lift }) if lift.is_finite() && *lift > 0.0 && *lift < 1.0 => {
            StartPose::Lift(*lift)
        }
        Some(RawStart::Lift { lift }) => {
            return Err(format!(
                "`start: {{ lift: {lift} }}` must lift by more than 0 and less than 1 m"
            ));
        }
    };
    let kind = match (&raw.skill, raw.wait) {
        (Some(_), true) => return Err("give either `skill:` or `wait: true`, not both".into()),
        (None, false) => return Err("needs `skill: NAME` or `wait: true`".into()),
        (None, true) => {
            if raw.reference.is_some()
                || !raw.states.is_empty()
                || raw.effect.is_some()
                || raw.demo_reference.is_some()
                || raw.tool.is_some()
                || raw.reference_point != sim::reference_point::ReferencePoint::Base
            {
                return Err("a `wait` binding moves nothing: drop `reference`, \
                            `reference_point`, `effect`, `states`, `tool`"
                    .into());
            }
            BindingKind::Wait
        }
        (Some(skill), false) => {
            let reference = raw.reference.as_deref().ok_or(
                "needs `reference: ?param` (the object the skill's relation is measured to)",
            )?;
            let reference = param_index(params, reference)?;
            let tool = raw
                .tool
                .as_deref()
                .map(|t| param_index(params, t).map_err(|m| format!("`tool`: {m}")))
                .transpose()?;
            if tool == Some(reference) {
                return Err("`tool` names the reference: the relation would always be zero".into());
            }
            let effect = raw.effect.clone().unwrap_or_else(|| skill.clone());
            check_template(&effect, params)?;
            for (name, source) in &raw.states {
                match source {
                    StateSource::Fact(text) => {
                        let fact = Fact::parse(text)
                            .ok_or_else(|| format!("state `{name}`: `{text}` is not a fact"))?;
                        for arg in fact.args.iter().filter(|a| a.starts_with('?')) {
                            param_index(params, arg).map_err(|m| format!("state `{name}`: {m}"))?;
                        }
                    }
                    StateSource::Attribute { of, .. } => {
                        param_index(params, of).map_err(|m| format!("state `{name}`: {m}"))?;
                    }
                }
            }
            BindingKind::Skill {
                skill: skill.clone(),
                file: raw.file.clone(),
                demos: raw
                    .demos
                    .clone()
                    .unwrap_or_else(|| crate::domain_folder::DomainFolder::default_demos(skill)),
                reference,
                demo_reference: raw.demo_reference.clone(),
                reference_point: raw.reference_point,
                tool,
                effect,
                states: raw
                    .states
                    .iter()
                    .map(|(name, source)| {
                        let source = match source {
                            StateSource::Attribute { attribute, of, values } => {
                                StateSource::Attribute {
                                    attribute: attribute.clone(),
                                    of: params[param_index(params, of).unwrap_or(0)].clone(),
                                    values: values.clone(),
                                }
                            }
                            other => other.clone(),
                        };
                        (name.clone(), source)
                    })
                    .collect(),
                learning: Box::new(learning_settings(raw)?),
            }
        }
    };
    Ok(Binding {
        action: action.to_string(),
        params: params.to_vec(),
        kind,
        timeout,
        patience,
        start,
    })
}

/// The learning overrides `raw` gives, checked by the parsers `planner learn --demos` uses
/// (`FineWithin`, `FinePositions`).
fn learning_settings(raw: &RawBinding) -> std::result::Result<LearningOverrides, String> {
    let fine_within = match &raw.fine_within {
        None => None,
        Some(RawFineWithin::Metres(f)) => Some(FineWithin::metres(*f)),
        Some(RawFineWithin::Name(n)) => Some(n.parse()),
    }
    .transpose()
    .map_err(|e| format!("`fine_within` {e}"))?;
    let (fine_positions, fine_side) = match &raw.fine {
        None => (None, None),
        Some(RawFine::Name(n)) if n == "auto" => (Some(FinePositions::Auto), None),
        Some(RawFine::Name(n)) => {
            return Err(format!("`fine` must be `auto` or {{ positions, side }}, got `{n}`"));
        }
        Some(RawFine::Vicinity(RawVicinity { positions, side })) => {
            if let Some(side) = side
                && !(side.is_finite() && *side > 0.0)
            {
                return Err(format!("`fine` needs a side > 0 m, got {side}"));
            }
            let positions = match positions {
                RawPositions::Count(p) => FinePositions::count(*p),
                RawPositions::Name(n) => n.parse(),
            };
            (Some(positions.map_err(|e| format!("`fine` {e}"))?), *side)
        }
    };
    let overrides = LearningOverrides {
        fine_within,
        fine_positions,
        fine_side,
        coarse_positions: raw.coarse.as_ref().and_then(|c| c.positions),
        coarse_side: raw.coarse.as_ref().and_then(|c| c.side),
        waypoints: raw.waypoints,
        structure: raw.structure.map(|s| match s {
            RawStructure::Fixed => Structure::Fixed,
            RawStructure::Learned => Structure::Learned,
        }),
        score: raw.score.map(|s| match s {
            RawScore::Bic => Score::Bic,
            RawScore::Aic => Score::Aic,
        }),
        move_distance_bins: raw.move_distance_bins,
        neighbours: raw.neighbours,
        prior: raw.prior,
        clamp_to_end: raw.clamp_to_end,
        demo_move_weight: raw.demo_move_weight,
    };
    overrides.check().map_err(|e| e.to_string())?;
    Ok(overrides)
}

/// Every `{?x}` in a template must name a parameter.
fn check_template(template: &str, params: &[String]) -> std::result::Result<(), String> {
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        let close =
            rest[open..].find('}').ok_or_else(|| format!("unclosed `{{` in `{template}`"))?;
        param_index(params, &rest[open + 1..open + close])?;
        rest = &rest[open + close + 1..];
    }
    Ok(())
}

/// Substitutes `{?x}` by the argument bound to `?x`.
pub fn fill_template(template: &str, params: &[String], args: &[String]) -> String {
    let mut out = template.to_string();
    for (p, a) in params.iter().zip(args) {
        out = out.replace(&format!("{{{p}}}"), a);
    }
    out
}

impl Binding {
    /// The reference object of this action instance, for skill bindings.
    pub fn reference<'a>(&self, args: &'a [String]) -> Option<&'a str> {
        match &self.kind {
            BindingKind::Skill { reference, .. } => args.get(*reference).map(String::as_str),
            BindingKind::Wait => None,
        }
    }

    /// The position of this action instance's reference point in `snapshot`: the reference
    /// object's position, or its handle's with `reference_point: handle`. `Err` says why there
    /// is none (the object is not observed, or has no handle).
    pub fn reference_position(
        &self,
        args: &[String],
        snapshot: &Snapshot,
    ) -> std::result::Result<nalgebra::Vector3<f64>, String> {
        let BindingKind::Skill { reference, reference_point, .. } = &self.kind else {
            return Err(format!("action `{}` waits: it has no reference object", self.action));
        };
        let Some(name) = args.get(*reference) else {
            return Err(format!("action `{}` lacks its reference argument", self.action));
        };
        let Some(object) = snapshot.object(name) else {
            return Err(format!("the reference object `{name}` is not observed"));
        };
        match reference_point {
            sim::reference_point::ReferencePoint::Base => Ok(object.position),
            sim::reference_point::ReferencePoint::Handle => {
                object.handle.map(|h| object.position + h).ok_or_else(|| {
                    format!("the reference object `{name}` has no handle (reference_point: handle)")
                })
            }
        }
    }

    /// The held object this action instance measures its relation from, for skill bindings
    /// with a `tool`.
    pub fn tool<'a>(&self, args: &'a [String]) -> Option<&'a str> {
        match &self.kind {
            BindingKind::Skill { tool: Some(tool), .. } => args.get(*tool).map(String::as_str),
            _ => None,
        }
    }

    /// The effect label for this action instance.
    pub fn effect(&self, args: &[String]) -> Option<String> {
        match &self.kind {
            BindingKind::Skill { effect, .. } => Some(fill_template(effect, &self.params, args)),
            BindingKind::Wait => None,
        }
    }

    /// The high-level states the skill is conditioned on, valued from observed facts and the
    /// world's attributes.
    pub fn states(
        &self,
        args: &[String],
        facts: &FactSet,
        world: &Snapshot,
    ) -> BTreeMap<String, String> {
        let mut out = BTreeMap::new();
        self.states_into(args, facts, world, &mut out);
        out
    }

    /// [`Binding::states`] into an existing map, reusing its strings (the control loop calls this
    /// every cycle).
    pub fn states_into(
        &self,
        args: &[String],
        facts: &FactSet,
        world: &Snapshot,
        out: &mut BTreeMap<String, String>,
    ) {
        let BindingKind::Skill { states, .. } = &self.kind else {
            out.clear();
            return;
        };
        if out.len() != states.len() || !states.keys().all(|k| out.contains_key(k)) {
            out.clear();
            for name in states.keys() {
                out.insert(name.clone(), String::new());
            }
        }
        fn bind<'a>(params: &[String], args: &'a [String], name: &'a str) -> &'a str {
            params
                .iter()
                .position(|p| p == name)
                .and_then(|i| args.get(i))
                .map_or(name, String::as_str)
        }
        for (name, source) in states {
            let Some(slot) = out.get_mut(name) else { continue };
            slot.clear();
            match source {
                StateSource::Fact(text) => {
                    let holds = Fact::parse(text).is_some_and(|f| {
                        facts.iter().any(|g| {
                            g.predicate == f.predicate
                                && g.args.len() == f.args.len()
                                && g.args
                                    .iter()
                                    .zip(&f.args)
                                    .all(|(a, p)| a == bind(&self.params, args, p))
                        })
                    });
                    slot.push_str(if holds { "true" } else { "false" });
                }
                StateSource::Attribute { attribute, of, values } => {
                    let value = world
                        .object(bind(&self.params, args, of))
                        .and_then(|o| o.attributes.get(attribute));
                    match value {
                        Some(AttrValue::Text(t)) => slot.push_str(t),
                        Some(v) => {
                            use std::fmt::Write as _;
                            let _ = write!(slot, "{v}");
                        }
                        None => slot.push_str("unknown"),
                    }
                    if let Some(renamed) = values.get(slot.as_str()) {
                        slot.clone_from(renamed);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn actions() -> Signature {
        Signature {
            actions: [
                ("grasp".to_string(), vec!["?f".to_string(), "?c".to_string()]),
                ("heat".to_string(), vec!["?f".to_string(), "?c".to_string(), "?s".to_string()]),
            ]
            .into(),
            predicates: [("holding".to_string(), 1), ("hand-beside".to_string(), 1)].into(),
        }
    }

    const GOOD: &str = "
actions:
  grasp:
    skill: grasp
    reference: ?f
    effect: 'from-{?c}'
    states:
      grasped: '(holding ?f)'
      temperature: { attribute: temperature, of: f }
    start: random
  heat: { wait: true, timeout: 60 }
";

    #[test]
    fn resolves_parameters_and_templates() {
        let set = BindingSet::from_yaml(GOOD, Path::new("skills.yaml"), &actions()).unwrap();
        let grasp = set.get("grasp").unwrap();
        let args = vec!["croissant".to_string(), "pan".to_string()];
        assert_eq!(grasp.reference(&args), Some("croissant"));
        assert_eq!(grasp.effect(&args).as_deref(), Some("from-pan"));
        assert_eq!(grasp.start, StartPose::Random);
        assert_eq!(set.get("heat").unwrap().kind, BindingKind::Wait);
        assert_eq!(set.get("heat").unwrap().timeout, 60.0);
    }

    #[test]
    fn missing_binding_names_the_action_and_file() {
        let text = "actions:\n  grasp: { skill: grasp, reference: f }\n";
        let err = BindingSet::from_yaml(text, Path::new("d/skills.yaml"), &actions()).unwrap_err();
        assert_eq!(
            err.to_string(),
            "d/skills.yaml: action `heat` has no skill binding (add an entry `heat:` under `actions:`)"
        );
    }

    #[test]
    fn bad_reference_and_unknown_keys_are_refused() {
        let text = "actions:\n  grasp: { skill: grasp, reference: '?x' }\n  heat: { wait: true }\n";
        let err = BindingSet::from_yaml(text, Path::new("s.yaml"), &actions()).unwrap_err();
        assert!(err.to_string().contains("`?x` is not one of the action's parameters"), "{err}");
        let text = "actions:\n  grasp: { skill: grasp, reference: f, colour: red }\n";
        let err = BindingSet::from_yaml(text, Path::new("s.yaml"), &actions()).unwrap_err();
        assert!(matches!(&err, Error::Yaml { error, .. } if error.place.line == 2), "{err:?}");
    }

    /// A state read from a fact of no predicate (a typo) would never be observed: it is refused
    /// at the state's own line and column, as an unknown parameter is; a wrong arity too.
    #[test]
    fn a_state_fact_of_an_unknown_predicate_is_refused_at_its_place() {
        let text = "actions:\n  grasp:\n    skill: grasp\n    reference: f\n    states:\n      \
                    grasped: '(holding ?f)'\n      contact: \"(hand-besid ?c)\"\n  heat: { wait: true }\n";
        let err = BindingSet::from_yaml(text, Path::new("s.yaml"), &actions()).unwrap_err();
        let message = err.to_string();
        assert!(message.starts_with("s.yaml:7:16: action `grasp`: state `contact`"), "{message}");
        assert!(message.contains("`(hand-besid ?c)` names no predicate"), "{message}");
        assert!(message.contains("hand-beside, holding"), "{message}");
        let text = text.replace("(hand-besid ?c)", "(holding ?f ?c)");
        let err = BindingSet::from_yaml(&text, Path::new("s.yaml"), &actions()).unwrap_err();
        assert!(err.to_string().contains("gives 2 argument(s); `holding` takes 1"), "{err}");
        let text = text.replace("(holding ?f ?c)", "(hand-beside ?c)");
        assert!(BindingSet::from_yaml(&text, Path::new("s.yaml"), &actions()).is_ok());
    }

    /// `tool` names a parameter other than the reference; `reference_point` is `base` or
    /// `handle`; a `wait` binding takes neither.
    #[test]
    fn tool_and_reference_point_are_checked() {
        let binding = |extra: &str| {
            format!(
                "actions:\n  grasp: {{ skill: grasp, reference: f, {extra} }}\n  heat: {{ wait: true }}\n"
            )
        };
        let set = BindingSet::from_yaml(
            &binding("tool: c, reference_point: handle"),
            Path::new("s.yaml"),
            &actions(),
        )
        .unwrap();
        let grasp = set.get("grasp").unwrap();
        let args = vec!["croissant".to_string(), "pan".to_string()];
        assert_eq!(grasp.tool(&args), Some("pan"));
        let BindingKind::Skill { reference_point, .. } = &grasp.kind else { panic!("a skill") };
        assert_eq!(*reference_point, sim::reference_point::ReferencePoint::Handle);
        for (extra, expected) in [
            ("tool: f", "`tool` names the reference"),
            ("tool: x", "`tool`: `?x` is not one of the action's parameters"),
        ] {
            let err = BindingSet::from_yaml(&binding(extra), Path::new("s.yaml"), &actions())
                .unwrap_err()
                .to_string();
            assert!(err.contains(expected), "{extra}: {err}");
        }
        let err = BindingSet::from_yaml(
            &binding("reference_point: rim"),
            Path::new("s.yaml"),
            &actions(),
        )
        .unwrap_err();
        assert!(matches!(&err, Error::Yaml { error, .. } if error.place.line == 2), "{err:?}");
        let text =
            "actions:\n  grasp: { skill: grasp, reference: f }\n  heat: { wait: true, tool: c }\n";
        let err = BindingSet::from_yaml(text, Path::new("s.yaml"), &actions()).unwrap_err();
        assert!(err.to_string().contains("drop `reference`, `reference_point`"), "{err}");
    }

    /// With `reference_point: handle` the relation is measured to the reference's handle; an
    /// object without one says so.
    #[test]
    fn the_reference_point_is_the_handle_when_bound_so() {
        let text = "actions:\n  grasp: { skill: grasp, reference: c, reference_point: handle }\n  heat: { wait: true }\n";
        let set = BindingSet::from_yaml(text, Path::new("s.yaml"), &actions()).unwrap();
        let grasp = set.get("grasp").unwrap();
        let mut snapshot = Snapshot::empty();
        let pan = sim::shape::Shape::Container { radius: 0.095, height: 0.05, wall: 0.008 };
        let at = nalgebra::Vector3::new(0.6, -0.3, 0.01);
        snapshot.objects.insert("pan".into(), crate::robot::object_view(&pan, at));
        let food = sim::shape::Shape::Cylinder { radius: 0.03, height: 0.04 };
        snapshot.objects.insert("croissant".into(), crate::robot::object_view(&food, at));
        let handle = grasp
            .reference_position(&["croissant".to_string(), "pan".to_string()], &snapshot)
            .unwrap();
        assert!((handle - (at + pan.handle().unwrap())).norm() < 1e-12);
        let err = grasp
            .reference_position(&["pan".to_string(), "croissant".to_string()], &snapshot)
            .unwrap_err();
        assert!(err.contains("`croissant` has no handle"), "{err}");
    }
}
