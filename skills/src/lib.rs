//! IS²L (Maestre et al. 2019): skills as Bayesian networks learned from demonstrations augmented
//! with a diffeomorphism-based vector field, inferring the next end-effector movement in a closed
//! loop.
//!
//! Data flow: [`Demonstration`]s (MCAP or CSV) -> augmented, discretised blocks (waypoints,
//! vicinities, the diffeomorphic field's directions) -> the CPDs of a coarse and a fine network
//! -> a [`Skill`] whose [`Skill::next_movement`] answers a [`skill::SkillInput`] with a [`Movement`]
//! or a [`skill::Stall`]. [`rollout::rollout`] runs a skill in a closed loop over a free-space point model.
//!
//! Learn a skill from three synthetic reaches and ask it for the first movement:
//!
//! ```
//! use skills::synthetic::{OBJECT, START, reach_demos};
//! use skills::{Skill, SkillConfig, skill::SkillInput};
//!
//! let demos = reach_demos(3, 7, "reached");
//! let config = SkillConfig::builder("croissant").states(["grasped"]).build()?;
//! let skill = Skill::learn(&demos, &config)?;
//! let observation = SkillInput {
//!     end_effector: START,
//!     reference: OBJECT,
//!     openness: 100.0,
//!     states: [("grasped".to_owned(), "false".to_owned())].into_iter().collect(),
//! };
//! let movement = skill.next_movement(&observation, "reached").expect("a demonstrated start");
//! // The first move heads towards the object.
//! assert!((START + movement.displacement - OBJECT).norm() < (START - OBJECT).norm());
//! # Ok::<(), skills::Error>(())
//! ```

#![warn(missing_docs)]

pub mod augmentation;
pub mod config;
pub mod config_from_demos;
pub mod demo_event;
pub mod demonstration;
mod demonstration_csv;
pub mod demonstration_mcap;
pub mod diffeomorphism;
pub mod discretisation;
mod error;
pub mod evaluation;
pub mod fallback;
pub mod fine_resolution;
pub mod fine_switch;
pub mod mcap_bounds;
pub mod network;
pub mod rollout;
mod shallow_pretty;
pub mod skill;
pub mod skill_file;
pub mod skill_summary;
pub mod stop;
pub mod structure;
pub mod synthetic;
pub mod tool_point;
pub mod translation;

pub use config::SkillConfig;

pub use demonstration::Demonstration;

pub use error::Error;

pub use skill::{Movement, Skill};
