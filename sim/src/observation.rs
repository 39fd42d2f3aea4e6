//! What the robot perceives: positions as a motion-capture system gives them (with noise), the
//! gripper's openness, and every object's attributes.

use std::sync::Arc;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::object::{Kind, ObjectId, Support, Temperature};

/// One snapshot of the world as sensed.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Observation {
    /// Seconds since the world started.
    pub time: f64,
    /// End-effector position with sensor noise, robot base frame, metres.
    pub end_effector: Vector3<f64>,
    /// Gripper openness, 0 (closed) to 100 (open).
    pub openness: f64,
    /// The object held in the gripper.
    pub attached: Option<ObjectId>,
    /// Every object, in scene order (`objects[id.index()]`).
    pub objects: Vec<ObjectObservation>,
}

/// One object as sensed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectObservation {
    /// The object's id.
    pub id: ObjectId,
    /// Its name.
    pub name: Arc<str>,
    /// Its kind.
    pub kind: Kind,
    /// Centre of the object's base with sensor noise, robot base frame, metres.
    pub position: Vector3<f64>,
    /// What it rests on (or [`Support::Gripper`] when held).
    pub support: Support,
    /// Its attributes (temperature, lit, pressed).
    pub attributes: Attributes,
}

/// An object's attributes; each is `Some` only for the kinds that have it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Attributes {
    /// Food: its temperature level.
    pub temperature: Option<Temperature>,
    /// Stove: on or off.
    pub lit: Option<bool>,
    /// Button: held down right now.
    pub pressed: Option<bool>,
}

/// The value of one attribute, for code that handles attributes generically.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum AttributeValue {
    /// A yes/no attribute (lit, pressed).
    Bool(bool),
    /// A temperature.
    Level(Temperature),
}

impl AttributeValue {
    /// The value as a demonstration records it: `true`/`false`, `cold`/`warm`/`hot`.
    pub fn as_str(&self) -> &'static str {
        match self {
            AttributeValue::Bool(true) => "true",
            AttributeValue::Bool(false) => "false",
            AttributeValue::Level(t) => t.as_str(),
        }
    }
}

impl Attributes {
    /// The attributes that are set, by name (`temperature`, `lit`, `pressed`), in that order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, AttributeValue)> {
        [
            ("temperature", self.temperature.map(AttributeValue::Level)),
            ("lit", self.lit.map(AttributeValue::Bool)),
            ("pressed", self.pressed.map(AttributeValue::Bool)),
        ]
        .into_iter()
        .filter_map(|(name, value)| value.map(|v| (name, v)))
    }

    /// One attribute by name.
    pub fn get(&self, name: &str) -> Option<AttributeValue> {
        self.iter().find(|(n, _)| *n == name).map(|(_, v)| v)
    }
}

impl Observation {
    /// The object of that name.
    pub fn object(&self, name: &str) -> Option<&ObjectObservation> {
        self.objects.iter().find(|o| &*o.name == name)
    }
}
