//! What the executor sees of the world at one instant: the end-effector, the gripper and each
//! object's pose, size and attributes, as a motion-capture system and the robot's own sensors
//! report them. Perception rules and the recorder read only this, never the simulator's internals.

use std::collections::BTreeMap;
use std::fmt;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// An attribute value as the world reports it (a stove's `lit`, a food's `temperature`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum AttrValue {
    /// A truth value (`lit`).
    Bool(bool),
    /// A number.
    Number(f64),
    /// A text (`temperature: hot`).
    Text(String),
}

impl AttrValue {
    /// Loose equality for perception rules: text compares case-insensitively, numbers to 1e-9,
    /// and `true`/`false`/`on`/`off` text matches booleans.
    pub fn matches(&self, other: &AttrValue) -> bool {
        match (self, other) {
            (Self::Bool(a), Self::Bool(b)) => a == b,
            (Self::Number(a), Self::Number(b)) => (a - b).abs() <= 1e-9,
            (Self::Text(a), Self::Text(b)) => a.eq_ignore_ascii_case(b),
            (Self::Bool(b), Self::Text(t)) | (Self::Text(t), Self::Bool(b)) => {
                text_bool(t) == Some(*b)
            }
            _ => false,
        }
    }
}

/// The truth value a text names, case-insensitively, without allocating (perception compares
/// attributes every control cycle).
fn text_bool(text: &str) -> Option<bool> {
    let is = |words: [&str; 3]| words.iter().any(|w| text.eq_ignore_ascii_case(w));
    if is(["true", "on", "yes"]) {
        Some(true)
    } else if is(["false", "off", "no"]) {
        Some(false)
    } else {
        None
    }
}

impl fmt::Display for AttrValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Bool(b) => write!(f, "{b}"),
            Self::Number(n) => write!(f, "{n}"),
            Self::Text(t) => write!(f, "{t}"),
        }
    }
}

/// The shape class of an object, which decides how containment and support are measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShapeKind {
    /// A cylinder (food, blocks).
    Cylinder,
    /// A box.
    Box,
    /// A flat round container (dish, pan): food lies within its rim.
    Container,
    /// A push button.
    Button,
    /// Anything else.
    Other,
}

/// One object as observed: `position` is the centre of its base (where it rests), `radius` the
/// radius of the smallest circle around its footprint, `inner_radius` how far from its axis
/// something counts as within it (a container's rim minus its wall; else `radius`), `size` its
/// full extents [x, y, z] (a cylinder's x and y are its diameter).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectView {
    /// The shape class.
    pub kind: ShapeKind,
    /// The centre of its base, metres.
    pub position: Vector3<f64>,
    /// The radius of the smallest circle around its footprint.
    pub radius: f64,
    /// How far from its axis something is within it.
    pub inner_radius: f64,
    /// Its height.
    pub height: f64,
    /// Its extents [x, y, z].
    pub size: [f64; 3],
    /// Its attributes (`lit`, `temperature`).
    pub attributes: BTreeMap<String, AttrValue>,
    /// Where a gripper takes it by its handle, relative to `position` (a container's handle,
    /// `sim::shape::Shape::handle`); `None` when it has none. Skills bound with `reference_point:
    /// handle` measure their relation to it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub handle: Option<Vector3<f64>>,
}

/// The world at one instant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// The robot's clock, seconds since it was opened.
    pub time: f64,
    /// `world_from_gripper` translation: where the end-effector is.
    pub end_effector: Vector3<f64>,
    /// Gripper openness, 0 closed to 100 open; open when at least 50 (paper 4.1).
    pub openness: f64,
    /// What the gripper reports holding, when the robot has such a sensor; perception falls back
    /// to geometry (closed gripper near the object) when this is `None` and `held_known` is false.
    pub held: Option<String>,
    /// Whether `held` comes from a sensor (then `None` means "holds nothing").
    pub held_known: bool,
    /// The objects by name.
    pub objects: BTreeMap<String, ObjectView>,
}

impl Snapshot {
    /// Sets object `name` to `view`'s position and attributes, adding it when first seen; the
    /// steady state (same attributes) allocates nothing. Robots that keep their own views of the
    /// objects (a ROS 2 robot, a Python one) observe through it.
    pub fn refresh(&mut self, name: &str, view: &ObjectView) {
        match self.objects.get_mut(name) {
            Some(seen) => {
                seen.position = view.position;
                if seen.attributes != view.attributes {
                    seen.attributes.clone_from(&view.attributes);
                }
            }
            None => {
                self.objects.insert(name.to_owned(), view.clone());
            }
        }
    }

    /// A snapshot with nothing observed yet, for [`crate::Robot::observe`] to fill.
    pub fn empty() -> Self {
        Self {
            time: 0.0,
            end_effector: Vector3::zeros(),
            openness: 0.0,
            held: None,
            held_known: true,
            objects: BTreeMap::new(),
        }
    }

    /// Whether the gripper counts as open (openness ≥ `skills::augmentation::OPEN_THRESHOLD`).
    pub fn gripper_open(&self) -> bool {
        self.openness >= skills::augmentation::OPEN_THRESHOLD
    }

    /// The object of that name, if observed.
    pub fn object(&self, name: &str) -> Option<&ObjectView> {
        self.objects.get(name)
    }
}
