//! The skills the teacher can demonstrate, by name: [`DemoSkill`] with its [`Direction`]s and
//! [`Vessel`]s.

use nalgebra::Vector2;

use crate::error::Error;

/// The skills the teacher can demonstrate (see [`DemoSkill::parse`] for their names).
pub const DEMO_SKILLS: [&str; 14] = [
    "grasp",
    "grasp-from-dish",
    "grasp-from-pan",
    "release",
    "release-into-pan",
    "release-into-dish",
    "push-left",
    "push-right",
    "push-far",
    "push-close",
    "set-left",
    "set-right",
    "set-front",
    "set-back",
];

/// A direction on the table plane (robot base frame).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// +y
    Left,
    /// −y
    Right,
    /// +x, away from the robot
    Far,
    /// −x, towards the robot
    Close,
}

impl Direction {
    /// The unit vector on the table plane.
    pub fn unit(self) -> Vector2<f64> {
        match self {
            Direction::Left => Vector2::new(0.0, 1.0),
            Direction::Right => Vector2::new(0.0, -1.0),
            Direction::Far => Vector2::new(1.0, 0.0),
            Direction::Close => Vector2::new(-1.0, 0.0),
        }
    }

    pub(super) fn name(self) -> &'static str {
        match self {
            Direction::Left => "left",
            Direction::Right => "right",
            Direction::Far => "far",
            Direction::Close => "close",
        }
    }

    /// The side of an object named after this direction for `set-*`: left (+y), right (−y),
    /// back (+x), front (−x).
    pub(super) fn side_name(self) -> &'static str {
        match self {
            Direction::Left => "left",
            Direction::Right => "right",
            Direction::Far => "back",
            Direction::Close => "front",
        }
    }
}

/// Which container a grasp or release variant uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vessel {
    /// The dish (food cold, its stove off).
    Dish,
    /// The pan on a stove (food heated there).
    Pan,
}

impl Vessel {
    pub(super) fn name(self) -> &'static str {
        match self {
            Vessel::Dish => "dish",
            Vessel::Pan => "pan",
        }
    }
}

/// A skill to demonstrate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DemoSkill {
    /// Grasp the food from this container, or alternately from the dish and the pan.
    Grasp(Option<Vessel>),
    /// Release the held food into this container, or alternately into the pan and the dish.
    Release(Option<Vessel>),
    /// Push the block one cell in this direction, the end-effector starting at the opposite side.
    Push(Direction),
    /// Put the end-effector at this side of the block (`Far` = back, `Close` = front).
    Set(Direction),
}

impl DemoSkill {
    /// Parses one of [`DEMO_SKILLS`].
    pub fn parse(name: &str) -> Result<DemoSkill, Error> {
        let direction = |d: &str| match d {
            "left" => Some(Direction::Left),
            "right" => Some(Direction::Right),
            "far" | "back" => Some(Direction::Far),
            "close" | "front" => Some(Direction::Close),
            _ => None,
        };
        let skill = match name {
            "grasp" => Some(DemoSkill::Grasp(None)),
            "grasp-from-dish" => Some(DemoSkill::Grasp(Some(Vessel::Dish))),
            "grasp-from-pan" => Some(DemoSkill::Grasp(Some(Vessel::Pan))),
            "release" => Some(DemoSkill::Release(None)),
            "release-into-pan" => Some(DemoSkill::Release(Some(Vessel::Pan))),
            "release-into-dish" => Some(DemoSkill::Release(Some(Vessel::Dish))),
            _ => {
                if let Some(d) =
                    name.strip_prefix("push-").filter(|d| *d != "back" && *d != "front")
                {
                    direction(d).map(DemoSkill::Push)
                } else if let Some(d) =
                    name.strip_prefix("set-").filter(|d| *d != "far" && *d != "close")
                {
                    direction(d).map(DemoSkill::Set)
                } else {
                    None
                }
            }
        };
        skill.ok_or_else(|| Error::UnknownName {
            what: "demonstrable skill",
            name: name.to_owned(),
            known: DEMO_SKILLS.join(", "),
        })
    }

    /// The skill's name, as [`DemoSkill::parse`] reads it.
    pub fn name(&self) -> String {
        match self {
            DemoSkill::Grasp(None) => "grasp".to_owned(),
            DemoSkill::Grasp(Some(v)) => format!("grasp-from-{}", v.name()),
            DemoSkill::Release(None) => "release".to_owned(),
            DemoSkill::Release(Some(v)) => format!("release-into-{}", v.name()),
            DemoSkill::Push(d) => format!("push-{}", d.name()),
            DemoSkill::Set(d) => format!("set-{}", d.side_name()),
        }
    }
}
