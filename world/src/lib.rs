//! The world description: what a robot's world holds (each object's name, kind, shape, start
//! position and the kinds of its attributes) and the arm's pace (control period, speed limit),
//! apart from any one world's rules. The simulator (`sim`) builds its worlds from it and makes
//! one from a `scene.yaml`; a ROS 2 robot (`planner-ros2`) learns from it which objects and
//! attributes to subscribe to, without depending on the simulator.
//!
//! ```
//! use nalgebra::Vector3;
//! use world::{AttributeKind, ObjectDescription, Shape, WorldDescription};
//!
//! let stove = ObjectDescription {
//!     name: "stove".into(),
//!     kind: "stove".into(),
//!     shape: Shape::Cylinder { radius: 0.08, height: 0.01 },
//!     position: Vector3::new(0.6, 0.1, 0.0),
//!     attributes: vec![("lit".into(), AttributeKind::Bool)],
//! };
//! let world = WorldDescription {
//!     name: "kitchen".into(),
//!     control_period: 0.02,
//!     speed_limit: 0.5,
//!     objects: vec![stove],
//! };
//! assert_eq!(world.object("stove").map(|o| o.shape.height()), Some(0.01));
//! assert!(world.object("bagel").is_none());
//! ```

#![warn(missing_docs)]

mod description;
pub mod shape;

pub use description::{AttributeKind, ObjectDescription, WorldDescription};
pub use shape::{CONTAINER_FLOOR, Footprint, HANDLE_REACH, Shape};
