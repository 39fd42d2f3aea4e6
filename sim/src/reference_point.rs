//! Which point of a skill's reference object its relation state is measured to.
//!
//! A skill's networks resolve the relation finest near zero (its spherical bins are centred on
//! the reference), so the point to measure to is where the hand ends: a container's centre for
//! releasing food into it, its handle for taking it by the handle. Measured to the centre, a
//! hand that must close on a handle 11-13 cm away hovers there, the orientation bins 5 cm wide
//! at that distance. Teaching files (`reference_point:`) record `target` at this point and
//! `skills.yaml` (`reference_point:`) measures to it at run time, so both agree.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::shape::Shape;

/// A point of the reference object.
#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "kebab-case")]
pub enum ReferencePoint {
    /// The object's position: the centre of its base (the default).
    #[default]
    Base,
    /// Its handle ([`Shape::handle`]): containers only.
    Handle,
}

impl ReferencePoint {
    /// The point's offset from the object's position for `shape`; `None` when the shape has no
    /// such point (a handle of anything but a container).
    ///
    /// ```
    /// use sim::{reference_point::ReferencePoint, shape::Shape};
    /// let pan = Shape::Container { radius: 0.095, height: 0.05, wall: 0.008 };
    /// assert_eq!(ReferencePoint::Base.offset(&pan), Some(nalgebra::Vector3::zeros()));
    /// assert_eq!(ReferencePoint::Handle.offset(&pan), pan.handle());
    /// let food = Shape::Cylinder { radius: 0.03, height: 0.04 };
    /// assert_eq!(ReferencePoint::Handle.offset(&food), None);
    /// ```
    pub fn offset(self, shape: &Shape) -> Option<Vector3<f64>> {
        match self {
            Self::Base => Some(Vector3::zeros()),
            Self::Handle => shape.handle(),
        }
    }

    /// The name as files spell it.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Base => "base",
            Self::Handle => "handle",
        }
    }
}
