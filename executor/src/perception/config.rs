//! The perception file (`perception.yaml` in a domain folder): one built-in rule per perceived
//! predicate, with its tolerances. Predicates that no action changes (`controls`, `cookware`) need
//! no rule: they are static and come from the problem's `:init`.

use std::collections::BTreeMap;
use std::path::Path;

use serde::Deserialize;

use crate::error::{Error, Result};
use crate::snapshot::AttrValue;

/// The whole file: `predicates: { NAME: RULE, … }`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(title = "perception.yaml")]
pub struct PerceptionConfig {
    /// The rule of each perceived predicate.
    pub predicates: BTreeMap<String, RuleConfig>,
    /// Control cycles a perceived fact must read the same before it changes (default
    /// [`DEFAULT_SETTLE_CYCLES`], 1 to [`MAX_SETTLE_CYCLES`]): a measurement at a rule's
    /// threshold then does not flicker the fact with the sensor noise. 1 changes facts at once.
    #[serde(default = "default_settle_cycles")]
    pub settle_cycles: u32,
}

/// Cycles a fact must read the same before it changes, unless `settle_cycles` says otherwise:
/// 1, at once. Measured with 3 (60 ms at 50 Hz): the mazes fail every run, because a push stops
/// when its cell facts are observed and two more cycles push the object past the cell's centre;
/// the kitchen's random-perturbation runs lose one of 1,000. So settling is for a domain whose
/// rules sit at the noise level, set in its perception.yaml.
pub const DEFAULT_SETTLE_CYCLES: u32 = 1;
/// The most `settle_cycles` may be (2 s at 50 Hz).
pub const MAX_SETTLE_CYCLES: u32 = 100;

fn default_settle_cycles() -> u32 {
    DEFAULT_SETTLE_CYCLES
}

/// A built-in rule, chosen by its `rule:` key. Argument order follows the predicate's parameters.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(tag = "rule", rename_all = "kebab-case", deny_unknown_fields)]
pub enum RuleConfig {
    /// `(P ?inner ?container)`: the inner object's base lies within the container's rim
    /// (horizontal distance ≤ radius − margin) and its base is between the container's base − `below`
    /// and top + `above` (with `floor`, at most that far above the container's floor); never
    /// while held.
    Inside {
        #[serde(default)]
        /// Metres the inner object must lie within the rim (default 0).
        margin: f64,
        #[serde(default = "default_below")]
        /// Metres below the container's base its base may be (default 0.02).
        below: f64,
        #[serde(default = "default_above")]
        /// Metres above the container's top its base may be (default 0.04).
        above: f64,
        #[serde(default)]
        /// Metres above the container's floor its base may be at most: the object rests in the
        /// container rather than hangs inside its rim (wedged between open fingers, leaning on
        /// the wall). Default: no bound but `above`.
        floor: Option<f64>,
    },
    /// `(P ?upper ?lower)`: the upper object rests on the lower: horizontal distance ≤ the lower's
    /// radius + `margin`, and the upper's base within `tolerance` of the lower's top.
    On {
        #[serde(default)]
        /// Metres beyond the lower object's radius the upper may lie (default 0).
        margin: f64,
        #[serde(default = "default_on_tolerance")]
        /// Metres between the upper's base and the lower's top.
        tolerance: f64,
    },
    /// `(P ?a ?b)`: the two objects' base centres are within `distance` metres.
    Near {
        /// Metres between the two base centres.
        distance: f64,
    },
    /// `(P ?a ?b)`: a's base is higher than b's top and a is horizontally within b's radius +
    /// `margin`.
    Above {
        #[serde(default)]
        /// Metres beyond the lower object's radius (default 0).
        margin: f64,
    },
    /// `(P ?o)`: the gripper holds the object: the gripper's sensor says so, or (without one) the
    /// gripper is closed within `max_distance` of the object.
    Holding {
        #[serde(default = "default_hold_distance")]
        /// Metres between the closed gripper and the object without a grip sensor.
        max_distance: f64,
    },
    /// `(P)`: the gripper holds none of the problem's objects (same test as `holding`).
    HandEmpty {
        #[serde(default = "default_hold_distance")]
        /// Metres between the closed gripper and an object without a grip sensor.
        max_distance: f64,
    },
    /// `(P ?o)`: the object's attribute equals the value (`lit: true`, `temperature: hot`).
    Attribute {
        /// The attribute's name.
        attribute: String,
        /// The value it must have.
        equals: AttrValue,
    },
    /// `(P ?o ?cell)`: the object's base lies in the grid cell named by `?cell`. Cells are named by
    /// `pattern` with `{col}` (along y, from `origin`) and `{row}` (along x) placeholders, each
    /// `size` metres wide; cell (0, 0)'s corner is `origin` = [x, y] (plus `first` for 1-based).
    CellOf {
        /// The corner [x, y] of cell (0, 0), metres.
        origin: [f64; 2],
        /// A cell's side, metres.
        size: f64,
        /// The cell names, with `{row}` and `{col}` placeholders.
        pattern: String,
        #[serde(default)]
        /// The index of the first row and column (0 or 1).
        first: i64,
    },
    /// `(P ?o)`: the object's base is centred in the grid cell it lies in, as a push can place
    /// it: within `within` metres of the cell's centre along the grid axis from the end-effector
    /// to the object (the axis a push moves it along), and within `across` (default `within`)
    /// along the other axis. A push whose effect includes it ends with the object at the next
    /// cell's centre (the distance the paper's designer chose to push), not just over the
    /// cell's edge; what the push cannot correct, the offset across, is tolerated up to `across`.
    CellCentred {
        /// The corner [x, y] of cell (0, 0), metres.
        origin: [f64; 2],
        /// A cell's side, metres.
        size: f64,
        /// Metres from the cell's centre along the push axis.
        within: f64,
        #[serde(default)]
        /// Metres from the cell's centre across it (default `within`).
        across: Option<f64>,
    },
    /// `(P ?cell)`: no object of the problem lies in the grid cell (same grid keys as
    /// `cell-of`).
    CellFree {
        /// The corner [x, y] of cell (0, 0), metres.
        origin: [f64; 2],
        /// A cell's side, metres.
        size: f64,
        /// The cell names, with `{row}` and `{col}` placeholders.
        pattern: String,
        #[serde(default)]
        /// The index of the first row and column (0 or 1).
        first: i64,
    },
    /// `(P ?o)`: the end-effector stands at one side of the object (`left` +y, `right` −y,
    /// `front` −x towards the robot, `back` +x): between its rim and `max_distance` beyond,
    /// within `across` of its axis (and nearer to it than to the rim's normal, so sides never
    /// overlap), at most `max_height` above its base.
    EndEffectorAt {
        /// Which side of the object.
        side: Side,
        #[serde(default = "default_side_distance")]
        /// Metres beyond the object's rim.
        max_distance: f64,
        #[serde(default = "default_across")]
        /// Metres off the object's axis.
        across: f64,
        #[serde(default = "default_side_height")]
        /// Metres above the object's base.
        max_height: f64,
    },
    /// `(P ?a …)`: a test written in the file, over the arguments named by `args` (positions,
    /// sizes, distances, attributes, the gripper; see the `expression` module for the language),
    /// e.g. `horizontal(f, s) <= radius(s) and z(f) - top(s) < 0.02 and not held(f)`.
    Expression {
        /// The predicate's parameters, in order, as the test names them.
        args: Vec<String>,
        /// The test, true when the fact holds.
        test: String,
    },
}

/// A side of an object, in the robot base frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum Side {
    /// +y.
    Left,
    /// −y.
    Right,
    /// −x, towards the robot.
    Front,
    /// +x, away from the robot.
    Back,
}

fn default_side_distance() -> f64 {
    0.08
}
fn default_across() -> f64 {
    0.06
}
fn default_side_height() -> f64 {
    0.10
}

fn default_below() -> f64 {
    0.02
}
fn default_above() -> f64 {
    0.04
}
fn default_on_tolerance() -> f64 {
    0.03
}
fn default_hold_distance() -> f64 {
    0.05
}

impl PerceptionConfig {
    /// The JSON Schema of `perception.yaml`, generated from these types.
    /// `planner schema perception` prints it.
    pub fn schema() -> serde_json::Value {
        schemars::schema_for!(PerceptionConfig).to_value()
    }

    /// Reads and checks the file; errors carry its line and column.
    pub fn from_file(path: &Path) -> Result<Self> {
        let text = crate::text_file::read_text(path)?;
        Self::from_yaml(&text, path)
    }

    /// Parses YAML text; `path` is only used in messages.
    pub fn from_yaml(text: &str, path: &Path) -> Result<Self> {
        use located_text::Step::{Key, KeyName};
        let config: Self = located_text::from_yaml(text).map_err(|e| Error::yaml(path, e))?;
        if !(1..=MAX_SETTLE_CYCLES).contains(&config.settle_cycles) {
            return Err(Error::config_at_place(
                path,
                located_text::locate(text, &[KeyName("settle_cycles")]),
                format!(
                    "settle_cycles: {}, expected 1 to {MAX_SETTLE_CYCLES} control cycles",
                    config.settle_cycles
                ),
            ));
        }
        for (name, rule) in &config.predicates {
            rule.check().map_err(|m| {
                let place = located_text::locate(text, &[Key("predicates"), KeyName(name)]);
                Error::config_at_place(path, place, format!("predicate `{name}`: {m}"))
            })?;
        }
        Ok(config)
    }
}

impl RuleConfig {
    /// The number of arguments the rule reads, to be checked against the predicate's arity.
    pub fn arity(&self) -> usize {
        match self {
            Self::HandEmpty { .. } => 0,
            Self::Expression { args, .. } => args.len(),
            Self::Holding { .. }
            | Self::Attribute { .. }
            | Self::CellFree { .. }
            | Self::CellCentred { .. }
            | Self::EndEffectorAt { .. } => 1,
            Self::Inside { .. }
            | Self::On { .. }
            | Self::Near { .. }
            | Self::Above { .. }
            | Self::CellOf { .. } => 2,
        }
    }

    /// The rule's name as `perception.yaml` writes it.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Inside { .. } => "inside",
            Self::On { .. } => "on",
            Self::Near { .. } => "near",
            Self::Above { .. } => "above",
            Self::Holding { .. } => "holding",
            Self::HandEmpty { .. } => "hand-empty",
            Self::Attribute { .. } => "attribute",
            Self::CellOf { .. } => "cell-of",
            Self::CellFree { .. } => "cell-free",
            Self::CellCentred { .. } => "cell-centred",
            Self::EndEffectorAt { .. } => "end-effector-at",
            Self::Expression { .. } => "expression",
        }
    }

    fn check(&self) -> std::result::Result<(), String> {
        let finite_nonneg = |what: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(format!("`{what}` must be a finite non-negative number of metres, got {v}"))
            }
        };
        match self {
            Self::Inside { margin, below, above, floor } => {
                finite_nonneg("below", *below)?;
                finite_nonneg("above", *above)?;
                if let Some(floor) = floor {
                    finite_nonneg("floor", *floor)?;
                }
                if margin.is_finite() { Ok(()) } else { Err("`margin` must be finite".into()) }
            }
            Self::On { margin, tolerance } => {
                finite_nonneg("tolerance", *tolerance)?;
                if margin.is_finite() { Ok(()) } else { Err("`margin` must be finite".into()) }
            }
            Self::Near { distance } => finite_nonneg("distance", *distance),
            Self::Expression { args, test } => {
                crate::perception::expression::Expression::compile(args, test)
                    .map(|_| ())
                    .map_err(|e| format!("test, {e}"))
            }
            Self::Above { margin } => {
                if margin.is_finite() {
                    Ok(())
                } else {
                    Err("`margin` must be finite".into())
                }
            }
            Self::Holding { max_distance } | Self::HandEmpty { max_distance } => {
                finite_nonneg("max_distance", *max_distance)
            }
            Self::Attribute { attribute, .. } => {
                if attribute.is_empty() {
                    Err("`attribute` is empty".into())
                } else {
                    Ok(())
                }
            }
            Self::EndEffectorAt { max_distance, across, max_height, .. } => {
                finite_nonneg("max_distance", *max_distance)?;
                finite_nonneg("across", *across)?;
                finite_nonneg("max_height", *max_height)
            }
            Self::CellCentred { origin, size, within, across } => {
                if !(size.is_finite() && *size > 0.0) {
                    return Err(format!("`size` must be positive, got {size}"));
                }
                if !origin.iter().all(|v| v.is_finite()) {
                    return Err("`origin` must be finite".into());
                }
                if !(within.is_finite() && *within > 0.0 && *within <= size / 2.0) {
                    return Err(format!(
                        "`within` must be a distance > 0 and at most half the cell size ({}), \
                         got {within}",
                        size / 2.0
                    ));
                }
                match across {
                    Some(a) if !(a.is_finite() && *a > 0.0 && *a <= size / 2.0) => Err(format!(
                        "`across` must be a distance > 0 and at most half the cell size ({}), \
                         got {a}",
                        size / 2.0
                    )),
                    _ => Ok(()),
                }
            }
            Self::CellOf { origin, size, pattern, .. }
            | Self::CellFree { origin, size, pattern, .. } => {
                if !(size.is_finite() && *size > 0.0) {
                    return Err(format!("`size` must be positive, got {size}"));
                }
                if !origin.iter().all(|v| v.is_finite()) {
                    return Err("`origin` must be finite".into());
                }
                if !(pattern.contains("{row}") && pattern.contains("{col}")) {
                    return Err(format!(
                        "`pattern` must contain both {{row}} and {{col}}, got `{pattern}`"
                    ));
                }
                Ok(())
            }
        }
    }
}
