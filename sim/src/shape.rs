//! The shapes of objects belong to the world description (`world`), which a ROS 2 robot reads
//! without the simulator; the simulator's rules use them from there.

pub(crate) use ::world::shape::direction;
pub use ::world::shape::{CONTAINER_FLOOR, Footprint, HANDLE_REACH, Shape};
