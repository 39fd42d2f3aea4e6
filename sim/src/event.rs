//! What happened during a step: the rules that fired and the perturbations applied.

use serde::{Deserialize, Serialize};

use crate::object::{Object, ObjectId, Support, Temperature};
use crate::perturbation::Perturbation;

/// One rule firing or perturbation. Objects are named by id; [`Event::describe`] names them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Event {
    /// Rule grasp: the closing gripper took hold of this food.
    Attached {
        /// The object.
        object: ObjectId,
    },
    /// Rule grasp: the gripper closed with no food within the grasp tolerance.
    ClosedOnNothing,
    /// Rule release: the opening gripper let go of the object, which came to rest on `onto`.
    Released {
        /// The object.
        object: ObjectId,
        /// What it came to rest on.
        onto: Support,
    },
    /// Rule push: an object was knocked from one support to another (off a stove, out of place).
    Displaced {
        /// The object.
        object: ObjectId,
        /// Where it was.
        from: Support,
        /// Where it is now.
        to: Support,
    },
    /// Rule press: the end-effector pushed the button down.
    ButtonPressed {
        /// The button.
        button: ObjectId,
    },
    /// Rule press: the end-effector let the button come back up.
    ButtonReleased {
        /// The button.
        button: ObjectId,
    },
    /// Rule press (or a perturbation): a stove was switched.
    StoveSwitched {
        /// The stove.
        stove: ObjectId,
        /// Whether it is lit now.
        lit: bool,
    },
    /// Rule heat: a food's temperature level changed.
    TemperatureChanged {
        /// The object.
        object: ObjectId,
        /// Its temperature before.
        from: Temperature,
        /// Its temperature now.
        to: Temperature,
    },
    /// A perturbation was applied (from a schedule or [`crate::World::apply`]).
    Perturbed {
        /// The perturbation applied.
        perturbation: Perturbation,
    },
}

impl Event {
    /// A one-line description with object names, e.g. `released croissant onto pan`.
    pub fn describe(&self, objects: &[Object]) -> String {
        let name = |id: &ObjectId| objects.get(id.index()).map_or("?", |o| o.name());
        let support = |s: &Support| match s {
            Support::Table => "the table".to_owned(),
            Support::Gripper => "the gripper".to_owned(),
            Support::Object(id) => name(id).to_owned(),
        };
        match self {
            Event::Attached { object } => format!("grasped {}", name(object)),
            Event::ClosedOnNothing => "closed the gripper on nothing".to_owned(),
            Event::Released { object, onto } => {
                format!("released {} onto {}", name(object), support(onto))
            }
            Event::Displaced { object, from, to } => {
                format!("knocked {} from {} onto {}", name(object), support(from), support(to))
            }
            Event::ButtonPressed { button } => format!("pressed {}", name(button)),
            Event::ButtonReleased { button } => format!("let {} up", name(button)),
            Event::StoveSwitched { stove, lit } => {
                format!("switched {} {}", name(stove), if *lit { "on" } else { "off" })
            }
            Event::TemperatureChanged { object, from, to } => {
                format!("{} went from {from} to {to}", name(object))
            }
            Event::Perturbed { perturbation } => {
                format!("perturbation: {}", perturbation.describe(objects))
            }
        }
    }
}
