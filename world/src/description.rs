//! The description of a world: its objects as they start and the arm's pace, as data.

use nalgebra::Vector3;

use crate::shape::Shape;

/// How an attribute's value is reported: a truth value (`lit`, `pressed`) or a text
/// (`temperature: hot`). A ROS 2 robot reads the first from `std_msgs/msg/Bool`, the second from
/// `std_msgs/msg/String`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AttributeKind {
    /// `std_msgs/msg/Bool`.
    Bool,
    /// `std_msgs/msg/String`.
    Text,
}

/// One object of a world as it starts.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectDescription {
    /// Its name, as the problem and the perception rules name it.
    pub name: String,
    /// Its kind (`food`, `stove`, `pan`, ...), as `scene.yaml` writes it.
    pub kind: String,
    /// Its shape.
    pub shape: Shape,
    /// Where it starts: the centre of its base, metres, robot base frame.
    pub position: Vector3<f64>,
    /// Its attributes, by name, in the order the world reports them.
    pub attributes: Vec<(String, AttributeKind)>,
}

/// A world as data: its objects and the arm's pace.
#[derive(Debug, Clone, PartialEq)]
pub struct WorldDescription {
    /// The world's name (a scene's `name:`).
    pub name: String,
    /// Seconds per control period.
    pub control_period: f64,
    /// The end-effector's top speed, metres per second.
    pub speed_limit: f64,
    /// Its objects, in the order the world lists them.
    pub objects: Vec<ObjectDescription>,
}

impl WorldDescription {
    /// The object of that name.
    pub fn object(&self, name: &str) -> Option<&ObjectDescription> {
        self.objects.iter().find(|o| o.name == name)
    }
}
