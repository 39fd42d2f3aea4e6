//! An object of a scene: its name, kind, shape, position, what it rests on, and its attributes.

use std::fmt;
use std::sync::Arc;

use nalgebra::{Vector2, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::shape::Shape;

/// The index of an object in its scene (and in every world built from it), in scene-file order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct ObjectId(pub(crate) u16);

impl ObjectId {
    /// The position of the object in [`crate::Scene::objects`] and [`crate::World::objects`].
    pub fn index(self) -> usize {
        usize::from(self.0)
    }
}

/// What an object is, which decides the rules that act on it.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// Graspable, has a temperature (the croissant). The gripper's open fingers pass around it,
    /// so the end-effector does not push it; it moves with the container it lies in.
    Food,
    /// Holds food within its rim (dish, pan). Pushed when the end-effector or a held object hits
    /// its rim; carries its contents.
    Container,
    /// A heating plate, fixed, on or off. Containers on a lit stove heat their food.
    Stove,
    /// A fixed push button that toggles the stoves it controls.
    Button,
    /// A fixed obstacle: nothing passes through it.
    Wall,
    /// A pushable object (the maze cylinder, the cake).
    Block,
}

impl Kind {
    /// Kinds that never move (except by a perturbation).
    pub fn is_fixed(self) -> bool {
        matches!(self, Kind::Stove | Kind::Button | Kind::Wall)
    }

    /// The mass a scene object of this kind has unless its entry gives `mass:`, kilograms, as a
    /// real kitchen has them: a croissant weighs 30-60 g, a small pan about half a kilogram (a
    /// dish less: the shipped kitchen gives its dish 0.3), a pushed maze block a few hundred
    /// grams. Fixed kinds (stove, button, wall) are static in physics; the figure is their
    /// moving part's (a button's cap).
    pub fn default_mass(self) -> f64 {
        match self {
            Kind::Food => 0.04,
            Kind::Container => 0.5,
            Kind::Block => 0.3,
            Kind::Button => 0.02,
            Kind::Stove | Kind::Wall => 1.0,
        }
    }

    /// The coefficient of sliding friction unless the entry gives `friction:`: pastry on a
    /// gripper's rubber pads grips (0.9), steel cookware slides on a glass hob (0.4), a wooden
    /// block on a table 0.5, anything else 0.6. A contact uses the larger of its two surfaces'.
    pub fn default_friction(self) -> f64 {
        match self {
            Kind::Food => 0.9,
            Kind::Container => 0.4,
            Kind::Block => 0.5,
            Kind::Stove | Kind::Button | Kind::Wall => 0.6,
        }
    }

    /// The lower-case name used in scene files and observations.
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::Food => "food",
            Kind::Container => "container",
            Kind::Stove => "stove",
            Kind::Button => "button",
            Kind::Wall => "wall",
            Kind::Block => "block",
        }
    }
}

/// A food's temperature level (paper experiment 3: cold, mid, hot).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Temperature {
    /// Not heated, or cooled down.
    Cold,
    /// Heated for `warm_after` seconds.
    Warm,
    /// Heated for `hot_after` seconds more.
    Hot,
}

impl Temperature {
    /// The lower-case name (`cold`, `warm`, `hot`), as recorded in demonstrations.
    pub fn as_str(self) -> &'static str {
        match self {
            Temperature::Cold => "cold",
            Temperature::Warm => "warm",
            Temperature::Hot => "hot",
        }
    }

    pub(crate) fn warmer(self) -> Self {
        match self {
            Temperature::Cold => Temperature::Warm,
            _ => Temperature::Hot,
        }
    }

    pub(crate) fn cooler(self) -> Self {
        match self {
            Temperature::Hot => Temperature::Warm,
            _ => Temperature::Cold,
        }
    }
}

impl fmt::Display for Temperature {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// What an object rests on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Support {
    /// The table top.
    Table,
    /// Another object: in a container, on a stove or on a block.
    Object(ObjectId),
    /// Held in the closed gripper.
    Gripper,
}

/// One object of a scene or world. Read it through the accessors; the world's rules change it.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    pub(crate) name: Arc<str>,
    pub(crate) kind: Kind,
    pub(crate) shape: Shape,
    /// Centre of the base, robot base frame, metres.
    pub(crate) position: Vector3<f64>,
    pub(crate) support: Support,
    pub(crate) temperature: Option<Temperature>,
    /// Seconds spent heated (or unheated) at the current temperature level.
    pub(crate) heat_clock: f64,
    /// Whether the food was heated during the last step (a change restarts the clock).
    pub(crate) heating: bool,
    pub(crate) lit: bool,
    pub(crate) pressed: bool,
    pub(crate) controls: Vec<ObjectId>,
    /// Kilograms (`mass:` in the scene, else [`Kind::default_mass`]).
    pub(crate) mass: f64,
    /// Coefficient of sliding friction (`friction:`, else [`Kind::default_friction`]).
    pub(crate) friction: f64,
    /// The 1-based line of the object's entry in its scene file (0 when built in code).
    pub(crate) line: usize,
}

impl Object {
    /// The object's unique name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The name, shared (cloning it does not allocate).
    pub fn name_arc(&self) -> &Arc<str> {
        &self.name
    }

    /// What kind of object it is.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// Its shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// The true position of the centre of the object's base, robot base frame, metres.
    pub fn position(&self) -> Vector3<f64> {
        self.position
    }

    /// The centre of the object's volume (where a gripper closes on it).
    pub fn centre(&self) -> Vector3<f64> {
        self.position + Vector3::new(0.0, 0.0, self.shape.height() / 2.0)
    }

    /// Where a gripper takes it by its handle (a container's, see [`Shape::handle`]), if it
    /// has one.
    pub fn handle(&self) -> Option<Vector3<f64>> {
        self.shape.handle().map(|offset| self.position + offset)
    }

    /// The height of the object's top.
    pub fn top(&self) -> f64 {
        self.position.z + self.shape.height()
    }

    /// The height of the top as far as a body coming down can push it: a button's top sinks by
    /// its travel.
    pub(crate) fn solid_top(&self) -> f64 {
        match self.shape {
            Shape::Button { travel, .. } => self.top() - travel,
            _ => self.top(),
        }
    }

    /// What it rests on.
    pub fn support(&self) -> Support {
        self.support
    }

    /// A food's temperature level (`None` for other kinds).
    pub fn temperature(&self) -> Option<Temperature> {
        self.temperature
    }

    /// Whether a stove is on (false for other kinds).
    pub fn is_lit(&self) -> bool {
        self.lit
    }

    /// Whether a button is held down right now (false for other kinds).
    pub fn is_pressed(&self) -> bool {
        self.pressed
    }

    /// The stoves a button toggles (empty for other kinds).
    pub fn controls(&self) -> &[ObjectId] {
        &self.controls
    }

    /// Its mass, kilograms: what a physics engine gives it (the kinematic rules ignore it).
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Its coefficient of sliding friction, for a physics engine.
    pub fn friction(&self) -> f64 {
        self.friction
    }

    /// The 1-based line of the object's entry in its scene file, 0 when the scene was built in
    /// code.
    pub fn line(&self) -> usize {
        self.line
    }

    pub(crate) fn xy(&self) -> Vector2<f64> {
        self.position.xy()
    }

    /// Whether the z-interval [bottom, top] reaches into the object's body.
    pub(crate) fn overlaps_height(&self, bottom: f64, top: f64) -> bool {
        bottom < self.top() - 1e-9 && top > self.position.z + 1e-9
    }
}
