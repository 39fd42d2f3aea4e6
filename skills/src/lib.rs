//! IS²L (Maestre et al. 2019): skills as Bayesian networks learned from demonstrations augmented
//! with a diffeomorphism-based vector field, inferring the next end-effector movement in a closed
//! loop.
//!
//! Data flow: [`Demonstration`]s (MCAP or CSV) -> augmented, discretised blocks (waypoints,
//! vicinities, the diffeomorphic field's directions) -> the CPDs of a coarse and a fine network
//! -> a [`Skill`] whose [`Skill::next_movement`] answers an [`Observation`] with a [`Movement`]
//! or a [`Stall`]. [`rollout`] runs a skill in a closed loop over a free-space point model.
//!
//! Learn a skill from three synthetic reaches and ask it for the first movement:
//!
//! ```
//! use skills::synthetic::{OBJECT, START, reach_demos};
//! use skills::{Observation, Skill, SkillConfig};
//!
//! let demos = reach_demos(3, 7, "reached");
//! let config = SkillConfig::builder("croissant").states(["grasped"]).build()?;
//! let skill = Skill::learn(&demos, &config)?;
//! let observation = Observation {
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

mod augmentation;
mod config;
mod config_from_demos;
mod demo_event;
mod demonstration;
mod demonstration_csv;
mod demonstration_mcap;
mod diffeomorphism;
mod discretisation;
mod error;
mod evaluation;
mod fallback;
mod fine_resolution;
mod fine_switch;
mod mcap_bounds;
mod network;
mod rollout;
mod shallow_pretty;
mod skill;
mod skill_file;
mod skill_summary;
mod stop;
mod structure;
pub mod synthetic;
mod tool_point;
mod translation;

pub use augmentation::{GRIPPER_STATE, OPEN_THRESHOLD};
pub use config::{
    MAX_DEMO_MOVE_WEIGHT, MAX_LENGTH, MAX_NEIGHBOURS, MAX_PRIOR, MAX_WAYPOINTS, SkillConfig,
    SkillConfigBuilder, VicinityConfig,
};
pub use config_from_demos::{
    REFERENCE_OBJECT, ReferenceDoubt, check_reference, recorded_states, reference_object,
};
pub use demo_event::{ALONG, DemoEvent, MOVED};
pub use demonstration::{Demonstration, Sample};
pub use demonstration_mcap::{
    BASE_FRAME, DEMO_FORMAT_VERSION, END_EFFECTOR_TOPIC, GRIPPER_TOPIC, METADATA_NAME,
    OBJECT_TOPIC_PREFIX, STATES_TOPIC,
};
pub use diffeomorphism::{Diffeomorphism, FitConfig, FitReport, Rollout, SourceTiming};
pub use discretisation::{Bins, Spherical};
pub use error::Error;
pub use evaluation::{
    EvalConfig, EvalReport, MAX_EVAL_STARTS, MAX_SPREAD, Summary, evaluate, rmse_to_polyline,
    start_offset,
};
pub use fallback::Fallback;
pub use fine_resolution::{FINE_POSITIONS_CANDIDATES, FineResolutionChoice, FineResolutionTrial};
pub use fine_switch::{FINE_WITHIN_CANDIDATES, FineSwitchChoice, FineSwitchTrial};
pub use mcap_bounds::bounded_records;
pub use network::{CHILD_NAMES, Network, NetworkKind, Variable};
pub use rollout::{
    MAX_ROLLOUT_MOVES, MAX_TOLERANCE, PROGRESS, Perturbation, RUN_GRASP_TOLERANCE, RUN_MAX_CYCLES,
    RUN_MAX_STEP, RUN_PATIENCE_CYCLES, RolloutConfig, RolloutEnd, RolloutExecution, RolloutReport,
    rollout,
};
pub use skill::{DemoSummary, Movement, Observation, Skill, Stall, Visit};
pub use skill_file::{SKILL_FORMAT, SKILL_FORMAT_VERSION};
pub use skill_summary::{ChildSummary, NetworkSummary, SkillSummary};
pub use stop::Stop;
pub use structure::{Score, Structure};
pub use tool_point::{TOOL_OBJECT, from_tool_point, tool_offset};
pub use translation::{LocalTranslation, VALIDITY_BOUND, rho_max};
