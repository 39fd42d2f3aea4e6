//! The kitchen and the mazes on rigid-body contact physics: MuJoCo behind the executor's
//! [`executor::Robot`] interface, so that `planner run`, `experiment`, `demo` and `skill
//! eval-step` run unchanged on a world where a grasp holds only by friction.
//!
//! - [`Model::of`] generates the MJCF of any scene (always built, no MuJoCo needed): the table,
//!   stoves, containers with rims and handles, food, blocks, walls, spring-loaded buttons, and a
//!   parallel two-finger gripper ([`gripper`]).
//! - With the `mujoco` feature, `MujocoRobot` steps that model in-process (MuJoCo 3.17.0
//!   through `mujoco-rs`, linked against the library the pinned PyPI wheel ships:
//!   `ci/install-mujoco.sh`) and observes it as the kinematic simulator is observed: the same
//!   sensing noise, the same attributes, `held` from the gripper's own signals.

#![warn(missing_docs)]

pub mod gripper;
mod heat;
mod model;
#[cfg(feature = "mujoco")]
mod robot;
#[cfg(feature = "mujoco")]
mod schedule;
#[cfg(feature = "mujoco")]
pub mod teach;
#[cfg(test)]
#[path = "../tests/support/scenes.rs"]
mod test_scenes;

pub use heat::{Heating, resting_in};
pub use model::{
    ARM_JOINTS, BUTTON_PRELOAD, BUTTON_STIFFNESS, FINGER_JOINTS, FLOOR_BELOW, HAND_BODY,
    HANDLE_HALF_THICKNESS, HANDLE_HALF_WIDTH, HANDLE_OVERHANG, Model, Motion, PAD_GEOMS,
    PHYSICS_STEP, RIM_SEGMENTS, TABLE_FRICTION,
};
#[cfg(feature = "mujoco")]
pub use robot::{MujocoError, MujocoRobot};
