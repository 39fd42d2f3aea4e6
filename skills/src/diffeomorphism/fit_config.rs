//! The parameters of the greedy fit of a [`Diffeomorphism`](super::Diffeomorphism).

use serde::{Deserialize, Serialize};

use crate::Error;

/// How the straight-line source points are timed when the fit is given no time stamps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum SourceTiming {
    /// τ_i = remaining arc length / total arc length (samples uniform in space).
    #[default]
    ArcLength,
    /// τ_i = 1 − i/N (samples uniform in time).
    Uniform,
}

/// Parameters of the greedy fit (Perrin & Schlehuber-Caissier 2016, §4). Distances are in
/// normalised units (the demonstration divided by its largest per-dimension standard deviation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitConfig {
    /// K: the most greedy translations (the final one sending Φ(0) to 0 comes on top).
    pub iterations: usize,
    /// β ∈ (0, 1]: each translation moves the worst-matched point this fraction of the way.
    pub beta: f64,
    /// An optional β schedule: β rises linearly from [`FitConfig::beta`] at the first
    /// translation to this value (in (0, 1]) at the K-th (the note's "1/3 up to ~0.8").
    pub beta_final: Option<f64>,
    /// μ ∈ (0, 1): the radius parameter is searched in [0, μ ρ_max(v)], keeping every
    /// translation's Jacobian determinant at least 1 − μ.
    pub mu: f64,
    /// The fit stops once the largest residual is at most this (normalised units, ≥ 0).
    pub tolerance: f64,
    /// An optional upper bound on ρ (> 0, normalised units): kernels no narrower than 1/cap.
    pub rho_cap: Option<f64>,
    /// λ ≥ 0 in the 1-D search's cost mean‖ψ(z_i) − y_i‖² + λρ² (favours wide kernels).
    pub regulariser: f64,
    /// The gain of the latent linear system ẋ = −gain·x (1/s, > 0).
    pub gain: f64,
    /// Golden-section steps of the 1-D search for ρ (each shrinks the interval by 0.618).
    pub search_steps: usize,
    /// How to time the source points when `Diffeomorphism::fit` is given no time stamps.
    pub untimed: SourceTiming,
}

/// The defaults: K = 150, β = 0.5 (no schedule), μ = 0.6, tolerance 1e-6, ρ ≤ 20, no regulariser, gain 1,
/// 20 golden-section steps, arc-length timing. Measured choices within the paper's ranges:
/// μ = 0.9 lets the greedy loop stall on LASA's GShape (largest residual 11 mm after 150
/// translations, against 0.09 mm with μ = 0.6), and without a cap late translations (whose
/// tiny v allows a huge ρ_max) become near-delta bumps on the demonstrated path that a fixed-step
/// integrator of the field steps over (RK4 at 10 ms then strays 1–2 cm from the exact flow on
/// the 3-D reach of the tests, 3e-5 m with the cap), while the fit still ends within 3e-5 of the
/// span.
impl Default for FitConfig {
    fn default() -> Self {
        Self {
            iterations: 150,
            beta: 0.5,
            beta_final: None,
            mu: 0.6,
            tolerance: 1e-6,
            rho_cap: Some(20.0),
            regulariser: 0.0,
            gain: 1.0,
            search_steps: 20,
            untimed: SourceTiming::ArcLength,
        }
    }
}

impl FitConfig {
    /// β for the translation of index `iteration` (0-based) under the optional schedule.
    pub(super) fn beta_at(&self, iteration: usize) -> f64 {
        match self.beta_final {
            Some(last) if self.iterations > 1 => {
                let fraction = iteration as f64 / (self.iterations - 1) as f64;
                self.beta + (last - self.beta) * fraction
            }
            _ => self.beta,
        }
    }

    /// Checks every parameter's range; the error names the parameter and what was expected.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |name: &'static str, value: f64, expected: &'static str| {
            Err(Error::DiffeomorphismParameter { name, value, expected })
        };
        if !(self.beta > 0.0 && self.beta <= 1.0) {
            return bad("beta", self.beta, "a number in (0, 1]");
        }
        if let Some(beta) = self.beta_final
            && !(beta > 0.0 && beta <= 1.0)
        {
            return bad("beta_final", beta, "a number in (0, 1]");
        }
        if !(self.mu > 0.0 && self.mu < 1.0) {
            return bad("mu", self.mu, "a number in (0, 1)");
        }
        if !(self.tolerance >= 0.0 && self.tolerance.is_finite()) {
            return bad("tolerance", self.tolerance, "a finite number ≥ 0");
        }
        if let Some(cap) = self.rho_cap
            && (cap.is_nan() || cap <= 0.0)
        {
            return bad("rho_cap", cap, "a number > 0");
        }
        if !(self.regulariser >= 0.0 && self.regulariser.is_finite()) {
            return bad("regulariser", self.regulariser, "a finite number ≥ 0");
        }
        if !(self.gain > 0.0 && self.gain.is_finite()) {
            return bad("gain", self.gain, "a finite number > 0");
        }
        Ok(())
    }
}
