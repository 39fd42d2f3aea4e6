//! IS²L (Maestre et al. 2019): skills as Bayesian networks learned from demonstrations augmented
//! with a diffeomorphism-based vector field, inferring the next end-effector movement in a closed
//! loop.
//!
//! Data flow: [`Demonstration`]s (MCAP or CSV) -> augmented, discretised blocks -> the CPDs of a
//! coarse and a fine network -> a [`Skill`] that answers `next_movement` for an observation.

mod demonstration;
mod demonstration_csv;
mod demonstration_mcap;
mod diffeomorphism;
mod error;
mod translation;

pub use demonstration::{Demonstration, Sample};
pub use demonstration_mcap::{
    BASE_FRAME, DEMO_FORMAT_VERSION, END_EFFECTOR_TOPIC, GRIPPER_TOPIC, METADATA_NAME,
    OBJECT_TOPIC_PREFIX, STATES_TOPIC,
};
pub use diffeomorphism::{Diffeomorphism, FitConfig, FitReport, Rollout, SourceTiming};
pub use error::Error;
pub use translation::{LocalTranslation, VALIDITY_BOUND, rho_max};
