//! Simulated table-top worlds (the paper's kitchen and mazes), their rules, perturbations and a
//! scripted demonstrator that records demonstrations for the skills.
//!
//! The robot of Maestre et al. (2019) was a Baxter with an OptiTrack motion-capture system; here
//! a [`World`] stands in for both, so that every experiment runs on one machine, repeatably.
//!
//! - A [`Scene`] (YAML, see [`scene`](Scene::from_yaml_str)) gives the table, the arm and the
//!   objects; [`World::new`] builds a world from it with a seed for the sensor noise.
//! - [`World::step`] advances one fixed time step (50 Hz by default) under a [`command::Command`] (a
//!   displacement and a gripper openness) and returns the [`event::Event`]s of the rules that fired; the
//!   rules (reach, push, press, grasp, release, heat) are documented in the `world` module.
//! - [`World::observe`] gives an [`observation::Observation`]: positions with motion-capture noise, the
//!   gripper, attributes (temperature, lit, pressed), supports.
//! - [`perturbation::Perturbation`]s apply at once ([`World::apply`]) or from a [`perturbation::Schedule`]
//!   ([`World::set_schedule`], triggered by time, by the running phase set with
//!   [`World::set_phase`], or by the end-effector nearing an object).
//!
//! Units: metres, seconds, robot base frame (x away from the robot, y left, z up); the table top
//! is at the scene's `table.top` (0 in the shipped scenes). An object's position is the centre of
//! its base.
//!
//! ```
//! use nalgebra::Vector3;
//! use sim::{command::Command, Scene, World};
//!
//! let scene = Scene::from_yaml_str(
//!     "name: demo\ntable: { top: 0.0, min: [0.2, -0.5], max: [1.0, 0.5] }\nobjects:\n  \
//!      - { name: block, kind: block, shape: { cylinder: { radius: 0.04, height: 0.08 } }, at: [0.6, 0.0] }\n",
//!     "inline",
//! )?;
//! let mut world = World::new(&scene, 7);
//! for _ in 0..10 {
//!     world.step(&Command::new(Vector3::new(0.0, 0.0, -0.01), 100.0));
//! }
//! assert!(world.end_effector().position().z < 0.30);
//! # Ok::<(), sim::Error>(())
//! ```

#![warn(missing_docs)]

pub mod command;
pub mod demonstrator;
pub mod end_effector;
mod error;
pub mod event;
pub mod kitchen_layout;
mod noise;
pub mod object;
pub mod observation;
pub mod perturbation;
pub mod reference_point;
mod rules;
pub mod scene;
pub mod shape;
mod world;

pub use error::Error;

pub use scene::Scene;

pub use world::World;
