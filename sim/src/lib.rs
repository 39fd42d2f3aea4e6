//! Simulated table-top worlds (the paper's kitchen and mazes), their rules, perturbations and a
//! scripted demonstrator that records demonstrations for the skills.
//!
//! The robot of Maestre et al. (2019) was a Baxter with an OptiTrack motion-capture system; here
//! a [`World`] stands in for both, so that every experiment runs on one machine, repeatably.
//!
//! - A [`Scene`] (YAML, see [`scene`](Scene::from_yaml_str)) gives the table, the arm and the
//!   objects; [`World::new`] builds a world from it with a seed for the sensor noise.
//! - [`World::step`] advances one fixed time step (50 Hz by default) under a [`Command`] (a
//!   displacement and a gripper openness) and returns the [`Event`]s of the rules that fired; the
//!   rules (reach, push, press, grasp, release, heat) are documented in the `world` module.
//! - [`World::observe`] gives an [`Observation`]: positions with motion-capture noise, the
//!   gripper, attributes (temperature, lit, pressed), supports.
//! - [`Perturbation`]s apply at once ([`World::apply`]) or from a [`Schedule`]
//!   ([`World::set_schedule`], triggered by time, by the running phase set with
//!   [`World::set_phase`], or by the end-effector nearing an object).
//!
//! Units: metres, seconds, robot base frame (x away from the robot, y left, z up); the table top
//! is at the scene's `table.top` (0 in the shipped scenes). An object's position is the centre of
//! its base.
//!
//! ```
//! use nalgebra::Vector3;
//! use sim::{Command, Scene, World};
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

mod command;
mod demonstrator;
mod end_effector;
mod error;
mod event;
mod kitchen_layout;
mod noise;
mod object;
mod observation;
mod perturbation;
mod reference_point;
mod rules;
mod scene;
mod shape;
mod world;

pub use command::Command;
pub use demonstrator::{
    Amount, DEMO_SKILLS, DemoSkill, Direction, Expect, GripperName, GripperSpec, HELD, HoldSpec,
    MAX_DEMONSTRATIONS, Person, PointFrame, Put, Recording, RestsOn, SetupStep, StartName,
    StartSpec, Switch, TARGET, TaughtMove, TeachFile, Teaching, Variant, Vessel, demo_file_name,
    demonstrate, demonstrate_from, demonstrate_from_until, demonstrate_taught,
    demonstrate_taught_until, teach_schema,
};
pub use end_effector::{EndEffector, OPEN_THRESHOLD};
pub use error::Error;
pub use event::Event;
pub use kitchen_layout::KitchenLayout;
pub use object::{Kind, Object, ObjectId, Support, Temperature};
pub use observation::{AttributeValue, Attributes, ObjectObservation, Observation};
pub use perturbation::{
    Perturbation, Placement, RandomPerturbations, SCHEDULE_NAMES, Schedule, Scheduled, Trigger,
    perturbation_schema,
};
pub use reference_point::ReferencePoint;
pub use scene::{
    Grid, Heat, MAX_TIME_STEP, MIN_TIME_STEP, Robot, Scene, Sensing, StartRegion, Table,
    scene_schema,
};
pub use shape::{CONTAINER_FLOOR, Footprint, HANDLE_REACH, Shape};
pub use world::World;
