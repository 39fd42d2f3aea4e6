//! The diffeomorphic dynamical system of Perrin & Schlehuber-Caissier 2016 ("Fast diffeomorphic
//! matching to learn globally asymptotically stable nonlinear dynamical systems").
//!
//! A diffeomorphism Φ = ψ_K ∘ … ∘ ψ_1 of local Gaussian translations ([`LocalTranslation`]) is
//! fitted greedily so that it bends the straight line from the demonstration's start to its goal
//! onto the demonstrated path. The learned system is the linear one ẋ = A x (A = −gain·I) seen
//! through Φ:
//!
//! ```text
//! f(y) = J_Φ(Φ⁻¹(y)) · A · Φ⁻¹(y)
//! ```
//!
//! It converges globally to the goal, and V(y) = ‖Φ⁻¹(y)‖² is a Lyapunov function.
//!
//! # Coordinates
//! Φ lives in *normalised* coordinates y = (p − goal) / s, where `goal` is the last demonstrated
//! point and `s` the largest per-dimension standard deviation of the demonstration; the goal is
//! the origin there. [`Diffeomorphism::forward`], [`Diffeomorphism::inverse`],
//! [`Diffeomorphism::jacobian`] and [`Diffeomorphism::push_forward`] work in these coordinates;
//! [`Diffeomorphism::velocity`], [`Diffeomorphism::direction`], [`Diffeomorphism::lyapunov`] and
//! [`Diffeomorphism::rollout`] take and return points in the demonstration's own coordinates
//! (metres for the end-effector, millimetres for LASA).
//!
//! # Files
//! - `fit_config.rs`: the parameters of the greedy fit ([`FitConfig`], [`SourceTiming`]);
//! - `fit.rs`: [`Diffeomorphism::fit`] and its [`FitReport`];
//! - `radius_search.rs`: the golden-section search for each translation's radius;
//! - `map.rs`: Φ, Φ⁻¹ and their Jacobians;
//! - `field.rs`: the vector field f, its unit directions and the Lyapunov function;
//! - `trajectory.rs`: following the field ([`Diffeomorphism::rollout`], [`Diffeomorphism::integrate`]).

mod field;
mod fit;
mod fit_config;
mod map;
mod radius_search;
mod trajectory;

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use crate::translation::LocalTranslation;

pub use fit::FitReport;
pub use fit_config::{FitConfig, SourceTiming};
pub use trajectory::Rollout;

/// A diffeomorphism Φ fitted to one demonstration, and the stable dynamical system it induces.
///
/// Serialisable (serde) so that a skill file can embed it; deserialising checks every
/// translation's validity bound and the normalisation, so a loaded value is as sound as a fitted
/// one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "DiffeomorphismData<D>")]
pub struct Diffeomorphism<const D: usize> {
    /// ψ_1 … ψ_K, in the order they are applied by Φ.
    translations: Vec<LocalTranslation<D>>,
    /// The goal (last demonstrated point), in the demonstration's coordinates.
    goal: SVector<f64, D>,
    /// s: normalised = (original − goal) / s.
    scale: f64,
    /// The latent system is ẋ = −gain·x.
    gain: f64,
    /// y_0, the normalised start: the source line is {τ y_0 : τ ∈ [0, 1]}.
    start: SVector<f64, D>,
    report: FitReport,
}

/// The unchecked serialised form of [`Diffeomorphism`].
#[derive(Deserialize)]
struct DiffeomorphismData<const D: usize> {
    translations: Vec<LocalTranslation<D>>,
    goal: SVector<f64, D>,
    scale: f64,
    gain: f64,
    start: SVector<f64, D>,
    report: FitReport,
}

impl<const D: usize> TryFrom<DiffeomorphismData<D>> for Diffeomorphism<D> {
    type Error = String;

    fn try_from(data: DiffeomorphismData<D>) -> Result<Self, String> {
        if !(data.scale > 0.0 && data.scale.is_finite()) {
            return Err(format!("scale {} is not a finite number > 0", data.scale));
        }
        if !(data.gain > 0.0 && data.gain.is_finite()) {
            return Err(format!("gain {} is not a finite number > 0", data.gain));
        }
        if !data.goal.iter().chain(data.start.iter()).all(|x| x.is_finite()) {
            return Err("goal or start is not finite".to_owned());
        }
        Ok(Self {
            translations: data.translations,
            goal: data.goal,
            scale: data.scale,
            gain: data.gain,
            start: data.start,
            report: data.report,
        })
    }
}

impl<const D: usize> Diffeomorphism<D> {
    /// The goal: the last demonstrated point, in the demonstration's coordinates.
    pub fn goal(&self) -> &SVector<f64, D> {
        &self.goal
    }

    /// The scale s of the normalisation y = (p − goal) / s.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The gain of the latent linear system ẋ = −gain·x.
    pub fn gain(&self) -> f64 {
        self.gain
    }

    /// The normalised start y_0: the source line is {τ y_0 : τ ∈ [0, 1]}.
    pub fn start(&self) -> &SVector<f64, D> {
        &self.start
    }

    /// The translations ψ_1 … ψ_K in the order Φ applies them (`.len()` is their count).
    pub fn translations(&self) -> &[LocalTranslation<D>] {
        &self.translations
    }

    /// How well the fit matched the demonstration.
    pub fn report(&self) -> &FitReport {
        &self.report
    }

    /// Demonstration coordinates → normalised coordinates: (p − goal) / s.
    pub fn to_normalised(&self, p: &SVector<f64, D>) -> SVector<f64, D> {
        (p - self.goal) / self.scale
    }

    /// Normalised coordinates → demonstration coordinates: goal + s y.
    pub fn from_normalised(&self, y: &SVector<f64, D>) -> SVector<f64, D> {
        self.goal + y * self.scale
    }

    /// The point the fit matched to time-to-go τ, in demonstration coordinates: goal + s Φ(τ y_0).
    pub fn reproduce(&self, tau: f64) -> SVector<f64, D> {
        self.from_normalised(&self.forward(&(self.start * tau)))
    }
}
