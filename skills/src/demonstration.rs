//! A demonstration: the time series of one interaction (paper eq. 1) and the effect it produces.
//!
//! Positions are in the robot base frame, in metres (x away from the robot, y left, z up). Times
//! are seconds from the start of the recording (≥ 0, non-decreasing). Openness runs from 0
//! (closed) to 100 (open); open means ≥ 50.

use std::collections::BTreeMap;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::Error;

/// One instant of a demonstration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Seconds from the start of the recording.
    pub t: f64,
    /// End-effector position, robot base frame, metres.
    pub end_effector: Vector3<f64>,
    /// Gripper openness, 0 (closed) to 100 (open).
    pub openness: f64,
    /// Positions of the named objects, robot base frame, metres.
    pub objects: BTreeMap<String, Vector3<f64>>,
    /// Named high-level states and their discrete values, e.g. `grasped` -> `true`,
    /// `temperature` -> `hot`.
    pub states: BTreeMap<String, String>,
}

impl Sample {
    /// The checks every demonstration reader makes of each sample (CSV, project MCAP and
    /// rosbag2 alike, so that a file one of them refuses no other accepts): a finite time ≥ 0,
    /// not before the previous sample's `previous_t`; finite positions; openness in [0, 100].
    ///
    /// # Errors
    /// What is wrong, for the reader to place (its sample number, line or message).
    pub fn check(&self, previous_t: Option<f64>) -> Result<(), String> {
        if !self.t.is_finite() {
            return Err(format!("time is {}", self.t));
        }
        if self.t < 0.0 {
            return Err(format!("time {} s is negative", self.t));
        }
        if let Some(previous) = previous_t
            && self.t < previous
        {
            return Err(format!("time goes backwards: {} s after {previous} s", self.t));
        }
        if let Some(axis) = non_finite_axis(&self.end_effector) {
            return Err(format!("end-effector {axis} is not finite"));
        }
        if !(0.0..=100.0).contains(&self.openness) {
            return Err(format!("openness {} is not in [0, 100]", self.openness));
        }
        for (name, position) in &self.objects {
            if let Some(axis) = non_finite_axis(position) {
                return Err(format!("object `{name}` {axis} is not finite"));
            }
        }
        Ok(())
    }
}

/// One recorded interaction and the effect label it demonstrates (paper eq. 2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Demonstration {
    /// The effect this interaction produces, e.g. `grasped` or `pushed_far`.
    pub effect: String,
    /// The samples, in time order.
    pub samples: Vec<Sample>,
    /// Where the demonstration came from (a file path, or a label), used in error messages only:
    /// it is neither stored in files nor part of [`Demonstration::sha256`].
    #[serde(skip)]
    pub origin: String,
}

impl Demonstration {
    /// A demonstration from samples, validated (see [`Demonstration::validate`]).
    pub fn new(
        effect: impl Into<String>,
        samples: Vec<Sample>,
        origin: impl Into<String>,
    ) -> Result<Self, Error> {
        let demo = Self { effect: effect.into(), samples, origin: origin.into() };
        demo.validate()?;
        Ok(demo)
    }

    /// The name used in error messages.
    pub fn origin(&self) -> &str {
        if self.origin.is_empty() { "<in memory>" } else { &self.origin }
    }

    /// Checks what every demonstration must satisfy: at least two samples; finite values; times
    /// ≥ 0 and non-decreasing; openness in [0, 100]; every sample names the same objects and the
    /// same high-level states as the first one.
    pub fn validate(&self) -> Result<(), Error> {
        let origin = self.origin().to_owned();
        if self.samples.len() < 2 {
            return Err(Error::TooFewSamples { origin, count: self.samples.len() });
        }
        let invalid = |index: usize, reason: String| Error::InvalidSample {
            origin: origin.clone(),
            index,
            reason,
        };
        let first = &self.samples[0];
        for (index, sample) in self.samples.iter().enumerate() {
            let previous_t = index.checked_sub(1).map(|i| self.samples[i].t);
            sample.check(previous_t).map_err(|reason| invalid(index, reason))?;
            for name in sample.objects.keys() {
                if !first.objects.contains_key(name) {
                    return Err(invalid(
                        index,
                        format!("object `{name}` does not appear in the first sample"),
                    ));
                }
            }
            for name in first.objects.keys() {
                if !sample.objects.contains_key(name) {
                    return Err(Error::MissingObject {
                        origin: origin.clone(),
                        index,
                        object: name.clone(),
                    });
                }
            }
            for name in first.states.keys() {
                if !sample.states.contains_key(name) {
                    return Err(Error::MissingState {
                        origin: origin.clone(),
                        index,
                        state: name.clone(),
                    });
                }
            }
        }
        Ok(())
    }

    /// Checks that every sample holds the position of `object` (a skill's reference object).
    pub fn require_object(&self, object: &str) -> Result<(), Error> {
        for (index, sample) in self.samples.iter().enumerate() {
            if !sample.objects.contains_key(object) {
                return Err(Error::MissingObject {
                    origin: self.origin().to_owned(),
                    index,
                    object: object.to_owned(),
                });
            }
        }
        Ok(())
    }

    /// Checks that every sample holds a value for the high-level state `state`.
    pub fn require_state(&self, state: &str) -> Result<(), Error> {
        for (index, sample) in self.samples.iter().enumerate() {
            if !sample.states.contains_key(state) {
                return Err(Error::MissingState {
                    origin: self.origin().to_owned(),
                    index,
                    state: state.to_owned(),
                });
            }
        }
        Ok(())
    }

    /// The names of the objects recorded in the first sample, sorted.
    pub fn object_names(&self) -> Vec<String> {
        self.samples.first().map(|s| s.objects.keys().cloned().collect()).unwrap_or_default()
    }

    /// The names of the high-level states recorded in the first sample, sorted.
    pub fn state_names(&self) -> Vec<String> {
        self.samples.first().map(|s| s.states.keys().cloned().collect()).unwrap_or_default()
    }

    /// The SHA-256 of the demonstration's content (effect and samples as canonical JSON), in
    /// lower-case hex. The same demonstration read from MCAP or CSV hashes the same; the origin
    /// does not count.
    pub fn sha256(&self) -> String {
        // Serialising plain structs and BTreeMaps cannot fail; an empty buffer would only make
        // the hash useless, never wrong silently, because the effect is hashed as well.
        let json = serde_json::to_vec(self).unwrap_or_default();
        let mut hasher = Sha256::new();
        hasher.update(self.effect.as_bytes());
        hasher.update([0]);
        hasher.update(&json);
        hasher.finalize().iter().map(|b| format!("{b:02x}")).collect()
    }

    /// The end-effector path, one point a sample.
    pub fn end_effector_path(&self) -> Vec<Vector3<f64>> {
        self.samples.iter().map(|s| s.end_effector).collect()
    }
}

fn non_finite_axis(v: &Vector3<f64>) -> Option<&'static str> {
    ["x", "y", "z"].into_iter().zip(v.iter()).find(|(_, c)| !c.is_finite()).map(|(axis, _)| axis)
}
