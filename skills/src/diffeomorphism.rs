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

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::Error;
use crate::translation::{LocalTranslation, kernel_of_exponent, rho_max};

/// Points evaluated together by [`Diffeomorphism::directions_into`]: enough independent Newton
/// chains to hide the latency of `exp` and of the Newton division.
const LANES: usize = 4;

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
    /// How to time the source points when [`Diffeomorphism::fit`] is given no time stamps.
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
    fn beta_at(&self, iteration: usize) -> f64 {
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

/// How well a fit matched the demonstration (in the demonstration's own units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitReport {
    /// Translations in Φ, including the final one sending Φ(0) to 0.
    pub translations: usize,
    /// Whether the largest residual ended within [`FitConfig::tolerance`] (normalised units);
    /// false when K translations were not enough.
    pub reached_tolerance: bool,
    /// The largest ‖Φ(x_i) − ξ_i‖ over the demonstration.
    pub max_residual: f64,
    /// The root mean square of ‖Φ(x_i) − ξ_i‖.
    pub rms_residual: f64,
}

/// A trajectory of the learned system ([`Diffeomorphism::rollout`], [`Diffeomorphism::integrate`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Rollout<const D: usize> {
    /// The visited points, from the start; the last is the end.
    pub points: Vec<SVector<f64, D>>,
    /// Whether the rollout came within the tolerance of the goal.
    pub converged: bool,
}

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
    /// Fits Φ to a demonstration `points` (ξ_0 … ξ_N, ending at the goal), with optional time
    /// stamps `times` (one per point, non-decreasing) that time the straight-line source.
    ///
    /// Preprocessing: y_i = (ξ_i − ξ_N)/s with s the largest per-dimension standard deviation;
    /// source points x_i = τ_i y_0 with τ_i the normalised time-to-go (from `times` when given,
    /// else per [`FitConfig::untimed`]). Then at most K greedy translations, each centred on the
    /// currently worst-matched point z_m with v = β(y_m − z_m) and ρ minimising the mean squared
    /// residual over [0, μ ρ_max(v)] (golden section), and a last translation sending Φ(0) to 0
    /// exactly.
    ///
    /// # Errors
    /// Fewer than two distinct points (this includes zero spread), a NaN or infinite point or
    /// time, times of the wrong count, going backwards or all equal, a demonstration whose start
    /// is its goal, or a [`FitConfig`] parameter out of range.
    pub fn fit(
        points: &[SVector<f64, D>],
        times: Option<&[f64]>,
        config: &FitConfig,
    ) -> Result<Self, Error> {
        config.validate()?;
        let (goal, scale) = normalisation(points)?;
        let targets: Vec<SVector<f64, D>> = points.iter().map(|p| (p - goal) / scale).collect();
        let start = targets[0];
        if start.norm() == 0.0 {
            return Err(Error::DiffeomorphismStartAtGoal { points: points.len() });
        }
        let taus = time_to_go(&targets, times, config.untimed)?;
        let mut images: Vec<SVector<f64, D>> = taus.iter().map(|&tau| start * tau).collect();

        let mut fitter = Fitter::new(targets.len(), config);
        let mut translations = Vec::with_capacity(config.iterations + 1);
        for iteration in 0..config.iterations {
            let (worst, residual) = largest_residual(&images, &targets);
            if residual <= config.tolerance {
                break;
            }
            let centre = images[worst];
            let vector = (targets[worst] - centre) * config.beta_at(iteration);
            let Some(translation) = fitter.best_translation(centre, vector, &images, &targets)
            else {
                break;
            };
            images.iter_mut().for_each(|z| *z = translation.apply(z));
            translations.push(translation);
        }

        // The last translation: centred on Φ(0), moving it by −Φ(0), so that k = exp(0) = 1
        // there and Φ(0) = Φ(0) − Φ(0) = 0 exactly; its radius is searched like the others.
        let origin_image = translations.iter().fold(SVector::<f64, D>::zeros(), |x, t| t.apply(&x));
        if origin_image != SVector::<f64, D>::zeros()
            && let Some(translation) =
                fitter.best_translation(origin_image, -origin_image, &images, &targets)
        {
            images.iter_mut().for_each(|z| *z = translation.apply(z));
            translations.push(translation);
        }

        let squared: Vec<f64> =
            images.iter().zip(&targets).map(|(z, y)| (z - y).norm_squared()).collect();
        let max_squared = squared.iter().copied().fold(0.0, f64::max);
        let report = FitReport {
            translations: translations.len(),
            reached_tolerance: max_squared.sqrt() <= config.tolerance,
            max_residual: max_squared.sqrt() * scale,
            rms_residual: (squared.iter().sum::<f64>() / squared.len() as f64).sqrt() * scale,
        };
        Ok(Self { translations, goal, scale, gain: config.gain, start, report })
    }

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

    /// Φ(x), normalised coordinates.
    pub fn forward(&self, x: &SVector<f64, D>) -> SVector<f64, D> {
        self.translations.iter().fold(*x, |x, t| t.apply(&x))
    }

    /// Φ⁻¹(y), normalised coordinates: the translations' exact inverses, last to first.
    pub fn inverse(&self, y: &SVector<f64, D>) -> SVector<f64, D> {
        if *y == SVector::<f64, D>::zeros() {
            // Φ(0) = 0 exactly by construction; Newton would only approach it to round-off.
            return *y;
        }
        self.translations.iter().rev().fold(*y, |y, t| t.inverse(&y))
    }

    /// Φ(x) and J_Φ(x) w, pushing `w` through the factors J_ψK(x_{K−1}) ⋯ J_ψ1(x_0) along the
    /// forward pass without forming a matrix.
    pub fn push_forward(
        &self,
        x: &SVector<f64, D>,
        w: &SVector<f64, D>,
    ) -> (SVector<f64, D>, SVector<f64, D>) {
        self.translations.iter().fold((*x, *w), |(x, w), t| t.push_forward(&x, &w))
    }

    /// The Jacobian J_Φ(x), normalised coordinates (it is the same matrix in demonstration
    /// coordinates: the normalisation is a uniform scaling).
    pub fn jacobian(&self, x: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        let mut point = *x;
        let mut jacobian = SMatrix::<f64, D, D>::identity();
        for t in &self.translations {
            // J_ψ J = J − 2ρ² k v ((x − c)ᵀ J): a rank-one update.
            let d = point - t.centre();
            let k = t.kernel(&point);
            let row = d.transpose() * jacobian;
            jacobian -= t.vector() * row * (2.0 * t.rho() * t.rho() * k);
            point += t.vector() * k;
        }
        jacobian
    }

    /// det J_Φ(x) = Π_j det J_ψj(x_{j−1}), along the forward pass (positive everywhere: every
    /// factor is, under the validity bound).
    pub fn jacobian_determinant(&self, x: &SVector<f64, D>) -> f64 {
        let mut point = *x;
        let mut determinant = 1.0;
        for t in &self.translations {
            determinant *= t.jacobian_determinant(&point);
            point = t.apply(&point);
        }
        determinant
    }

    /// Φ⁻¹(y) and J_Φ(Φ⁻¹(y)) in one backward pass: inverting ψ_j yields λ = k(x_{j−1}), so the
    /// factor J_ψj(x_{j−1}) costs no further `exp`; the product is accumulated from the left.
    fn pull_back(&self, y: &SVector<f64, D>) -> (SVector<f64, D>, SMatrix<f64, D, D>) {
        if *y == SVector::<f64, D>::zeros() {
            return (*y, self.jacobian(y));
        }
        let mut point = *y;
        let mut jacobian = SMatrix::<f64, D, D>::identity();
        for t in self.translations.iter().rev() {
            let (preimage, k) = t.inverse_with_kernel(&point);
            if k != 0.0 {
                // M J_ψ = M − 2ρ² k (M v)(x − c)ᵀ.
                let column = jacobian * t.vector();
                let d = preimage - t.centre();
                jacobian -= column * d.transpose() * (2.0 * t.rho() * t.rho() * k);
            }
            point = preimage;
        }
        (point, jacobian)
    }

    /// The field in normalised coordinates: f(y) = J_Φ(Φ⁻¹(y)) (−gain) Φ⁻¹(y).
    pub fn normalised_velocity(&self, y: &SVector<f64, D>) -> SVector<f64, D> {
        let (x, jacobian) = self.pull_back(y);
        jacobian * (x * -self.gain)
    }

    /// The velocity the learned system gives at `p` (demonstration coordinates, units per
    /// second): s f((p − goal)/s).
    pub fn velocity(&self, p: &SVector<f64, D>) -> SVector<f64, D> {
        self.normalised_velocity(&self.to_normalised(p)) * self.scale
    }

    /// The unit direction of the field at `p` (IS²L keeps only the direction); `None` at the
    /// goal, where the field vanishes, or where it is not finite.
    pub fn direction(&self, p: &SVector<f64, D>) -> Option<SVector<f64, D>> {
        let velocity = self.normalised_velocity(&self.to_normalised(p));
        let norm = velocity.norm();
        (norm > 0.0 && norm.is_finite()).then(|| velocity / norm)
    }

    /// [`Diffeomorphism::direction`] at each of `points`, written to `directions` (cleared
    /// first; one entry per point, in order), with the same arithmetic per point, so the same
    /// bits. For the many grid points of the augmentation: points go through the translations
    /// eight at a time, translation by translation, so that the lanes' independent Newton
    /// chains overlap in the pipeline and each translation's constants are loaded once per
    /// batch; nothing is allocated beyond `directions`' growth.
    pub fn directions_into(
        &self,
        points: &[SVector<f64, D>],
        directions: &mut Vec<Option<SVector<f64, D>>>,
    ) {
        directions.clear();
        directions.reserve(points.len());
        for chunk in points.chunks(LANES) {
            let n = chunk.len();
            let mut ys = [SVector::<f64, D>::zeros(); LANES];
            let mut jacobians = [SMatrix::<f64, D, D>::identity(); LANES];
            for (y, p) in ys.iter_mut().zip(chunk) {
                *y = self.to_normalised(p);
            }
            // Φ(0) = 0 exactly: the field vanishes at the goal (pull_back's special case).
            let at_goal: [bool; LANES] =
                std::array::from_fn(|k| k < n && ys[k] == SVector::<f64, D>::zeros());
            for t in self.translations.iter().rev() {
                let factor = 2.0 * t.rho() * t.rho();
                let (preimages, kernels) = t.inverse_with_kernel_lanes(&ys, n);
                for k in 0..n {
                    if kernels[k] != 0.0 {
                        let column = jacobians[k] * t.vector();
                        let d = preimages[k] - t.centre();
                        jacobians[k] -= column * d.transpose() * (factor * kernels[k]);
                    }
                }
                ys = preimages;
            }
            for k in 0..n {
                if at_goal[k] {
                    directions.push(None);
                    continue;
                }
                let velocity = jacobians[k] * (ys[k] * -self.gain);
                let norm = velocity.norm();
                directions.push((norm > 0.0 && norm.is_finite()).then(|| velocity / norm));
            }
        }
    }

    /// The Lyapunov function V = ‖Φ⁻¹((p − goal)/s)‖² at `p` (dimensionless; 0 only at the
    /// goal, strictly decreasing along the field's trajectories).
    pub fn lyapunov(&self, p: &SVector<f64, D>) -> f64 {
        self.inverse(&self.to_normalised(p)).norm_squared()
    }

    /// The exact trajectory of the learned system from `start`, sampled every `dt` seconds:
    /// p(t) = goal + s Φ(e^{−gain t} Φ⁻¹((start − goal)/s)), since ẏ = f(y) is the latent
    /// ẋ = −gain·x seen through Φ. Stops within `tolerance` of the goal (demonstration units)
    /// or after `max_steps` samples. Exact however stiff the field is; see
    /// [`Diffeomorphism::integrate`] for following the field numerically.
    ///
    /// # Errors
    /// `dt` or `tolerance` not a finite number > 0, or a non-finite start.
    pub fn rollout(
        &self,
        start: &SVector<f64, D>,
        dt: f64,
        max_steps: usize,
        tolerance: f64,
    ) -> Result<Rollout<D>, Error> {
        check_rollout_arguments(start, dt, tolerance)?;
        let latent = self.inverse(&self.to_normalised(start));
        let decay = (-self.gain * dt).exp();
        let normalised_tolerance = tolerance / self.scale;
        let mut points = Vec::with_capacity(max_steps.min(4096) + 1);
        points.push(*start);
        let mut converged = self.to_normalised(start).norm() < normalised_tolerance;
        let mut factor = 1.0;
        for _ in 0..max_steps {
            if converged {
                break;
            }
            factor *= decay;
            let y = self.forward(&(latent * factor));
            points.push(self.from_normalised(&y));
            converged = y.norm() < normalised_tolerance;
        }
        Ok(Rollout { points, converged })
    }

    /// Follows the field numerically: classic Runge–Kutta steps of `dt` seconds on
    /// ṗ = velocity(p) from `start`, until within `tolerance` of the goal (demonstration units),
    /// after `max_steps` steps, or if the state stops being finite. This is what a controller
    /// stepping along f sees; a fixed step can overshoot where Φ compresses space strongly
    /// (large J_Φ), which [`Diffeomorphism::rollout`] cannot.
    ///
    /// # Errors
    /// `dt` or `tolerance` not a finite number > 0, or a non-finite start.
    pub fn integrate(
        &self,
        start: &SVector<f64, D>,
        dt: f64,
        max_steps: usize,
        tolerance: f64,
    ) -> Result<Rollout<D>, Error> {
        check_rollout_arguments(start, dt, tolerance)?;
        // Integrate in normalised coordinates, where the field needs no rescaling.
        let mut y = self.to_normalised(start);
        let normalised_tolerance = tolerance / self.scale;
        let mut points = Vec::with_capacity(max_steps.min(4096) + 1);
        points.push(*start);
        let mut converged = y.norm() < normalised_tolerance;
        for _ in 0..max_steps {
            if converged {
                break;
            }
            let k1 = self.normalised_velocity(&y);
            let k2 = self.normalised_velocity(&(y + k1 * (0.5 * dt)));
            let k3 = self.normalised_velocity(&(y + k2 * (0.5 * dt)));
            let k4 = self.normalised_velocity(&(y + k3 * dt));
            y += (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
            if !y.iter().all(|x| x.is_finite()) {
                break;
            }
            points.push(self.from_normalised(&y));
            converged = y.norm() < normalised_tolerance;
        }
        Ok(Rollout { points, converged })
    }
}

/// Rollouts need a positive finite step and tolerance and a finite start.
fn check_rollout_arguments<const D: usize>(
    start: &SVector<f64, D>,
    dt: f64,
    tolerance: f64,
) -> Result<(), Error> {
    for (name, value) in [("dt", dt), ("tolerance", tolerance)] {
        if !(value > 0.0 && value.is_finite()) {
            return Err(Error::DiffeomorphismParameter {
                name,
                value,
                expected: "a finite number > 0",
            });
        }
    }
    if let Some(&value) = start.iter().find(|x| !x.is_finite()) {
        return Err(Error::DiffeomorphismParameter {
            name: "start",
            value,
            expected: "finite coordinates",
        });
    }
    Ok(())
}

/// The goal (last point) and scale (largest per-dimension population standard deviation),
/// after checking the points are finite and at least two are distinct.
fn normalisation<const D: usize>(
    points: &[SVector<f64, D>],
) -> Result<(SVector<f64, D>, f64), Error> {
    if let Some(index) = points.iter().position(|p| !p.iter().all(|x| x.is_finite())) {
        return Err(Error::DiffeomorphismNotFinite { what: "point", index });
    }
    let (Some(first), Some(goal)) = (points.first(), points.last()) else {
        return Err(Error::DiffeomorphismTooFewPoints { points: 0, distinct: 0 });
    };
    if points.iter().all(|p| p == first) {
        return Err(Error::DiffeomorphismTooFewPoints { points: points.len(), distinct: 1 });
    }
    let count = points.len() as f64;
    let mean = points.iter().sum::<SVector<f64, D>>() / count;
    let variance =
        points.iter().map(|p| (p - mean).component_mul(&(p - mean))).sum::<SVector<f64, D>>()
            / count;
    let scale = variance.max().sqrt();
    if !(scale > 0.0 && scale.is_finite()) {
        // Distinct points whose spread underflows or overflows.
        return Err(Error::DiffeomorphismTooFewPoints { points: points.len(), distinct: 1 });
    }
    Ok((*goal, scale))
}

/// The normalised time-to-go τ_i ∈ [0, 1] of each point (1 at the start, 0 at the goal).
fn time_to_go<const D: usize>(
    targets: &[SVector<f64, D>],
    times: Option<&[f64]>,
    untimed: SourceTiming,
) -> Result<Vec<f64>, Error> {
    let last = targets.len() - 1;
    if let Some(times) = times {
        if times.len() != targets.len() {
            return Err(Error::DiffeomorphismTimes {
                index: times.len().min(targets.len()),
                reason: format!("{} time stamps for {} points", times.len(), targets.len()),
            });
        }
        if let Some(index) = times.iter().position(|t| !t.is_finite()) {
            return Err(Error::DiffeomorphismNotFinite { what: "time", index });
        }
        if let Some(index) = times.windows(2).position(|w| w[1] < w[0]) {
            return Err(Error::DiffeomorphismTimes {
                index: index + 1,
                reason: format!(
                    "time {} is before its predecessor {}",
                    times[index + 1],
                    times[index]
                ),
            });
        }
        let span = times[last] - times[0];
        if span.is_nan() || span <= 0.0 {
            return Err(Error::DiffeomorphismTimes {
                index: last,
                reason: "all time stamps are equal".to_owned(),
            });
        }
        return Ok(times.iter().map(|t| (times[last] - t) / span).collect());
    }
    Ok(match untimed {
        SourceTiming::Uniform => (0..=last).map(|i| (last - i) as f64 / last as f64).collect(),
        SourceTiming::ArcLength => {
            let mut travelled = Vec::with_capacity(targets.len());
            let mut length = 0.0;
            travelled.push(0.0);
            for pair in targets.windows(2) {
                length += (pair[1] - pair[0]).norm();
                travelled.push(length);
            }
            // length > 0: at least two points are distinct.
            travelled.iter().map(|l| (length - l) / length).collect()
        }
    })
}

/// The index and length of the largest residual ‖z_i − y_i‖.
fn largest_residual<const D: usize>(
    images: &[SVector<f64, D>],
    targets: &[SVector<f64, D>],
) -> (usize, f64) {
    let (index, squared) = images
        .iter()
        .zip(targets)
        .map(|(z, y)| (z - y).norm_squared())
        .enumerate()
        .fold((0, 0.0), |best, (i, r)| if r > best.1 { (i, r) } else { best });
    (index, squared.sqrt())
}

/// Scratch buffers and parameters of the 1-D search for ρ, reused across iterations.
struct Fitter {
    /// ‖z_i − c‖².
    distance: Vec<f64>,
    /// (z_i − y_i)·v.
    residual_dot_vector: Vec<f64>,
    /// Σ ‖z_i − y_i‖², which the translation's kernel-dependent terms are added to.
    residual_sum: f64,
    mu: f64,
    rho_cap: Option<f64>,
    regulariser: f64,
    search_steps: usize,
}

impl Fitter {
    fn new(points: usize, config: &FitConfig) -> Self {
        Self {
            distance: vec![0.0; points],
            residual_dot_vector: vec![0.0; points],
            residual_sum: 0.0,
            mu: config.mu,
            rho_cap: config.rho_cap,
            regulariser: config.regulariser,
            search_steps: config.search_steps,
        }
    }

    /// The translation by `vector` at `centre` whose ρ ∈ [0, min(μ ρ_max(v), cap)] minimises
    /// mean ‖ψ(z_i) − y_i‖² + λρ². With r_i = z_i − y_i and k_i = exp(−ρ²‖z_i − c‖²), the mean
    /// is Σ (‖r_i‖² + 2 k_i r_i·v + k_i² ‖v‖²) / N: the search only evaluates scalars.
    fn best_translation<const D: usize>(
        &mut self,
        centre: SVector<f64, D>,
        vector: SVector<f64, D>,
        images: &[SVector<f64, D>],
        targets: &[SVector<f64, D>],
    ) -> Option<LocalTranslation<D>> {
        self.residual_sum = 0.0;
        for (i, (z, y)) in images.iter().zip(targets).enumerate() {
            let residual = z - y;
            self.distance[i] = (z - centre).norm_squared();
            self.residual_dot_vector[i] = residual.dot(&vector);
            self.residual_sum += residual.norm_squared();
        }
        let vv = vector.norm_squared();
        let count = images.len() as f64;
        let cost = |rho: f64| {
            let r2 = rho * rho;
            let moved: f64 = self
                .distance
                .iter()
                .zip(&self.residual_dot_vector)
                .map(|(&d, &rv)| {
                    let k = kernel_of_exponent(-r2 * d);
                    k * (2.0 * rv + k * vv)
                })
                .sum();
            (self.residual_sum + moved) / count + self.regulariser * r2
        };
        let mut upper = self.mu * rho_max(&vector);
        if let Some(cap) = self.rho_cap {
            upper = upper.min(cap);
        }
        if !upper.is_finite() {
            return None;
        }
        let rho = golden_section(cost, 0.0, upper, self.search_steps);
        LocalTranslation::new(centre, vector, rho)
    }
}

/// The best point golden-section search finds for `f` on [low, high] in `steps` shrinkings.
fn golden_section(f: impl Fn(f64) -> f64, low: f64, high: f64, steps: usize) -> f64 {
    const INVERSE_PHI: f64 = 0.618_033_988_749_894_9;
    let (mut a, mut b) = (low, high);
    let mut c = b - INVERSE_PHI * (b - a);
    let mut d = a + INVERSE_PHI * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    let (mut best, mut best_cost) = if fc <= fd { (c, fc) } else { (d, fd) };
    for _ in 0..steps {
        if fc <= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - INVERSE_PHI * (b - a);
            fc = f(c);
            if fc < best_cost {
                (best, best_cost) = (c, fc);
            }
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + INVERSE_PHI * (b - a);
            fd = f(d);
            if fd < best_cost {
                (best, best_cost) = (d, fd);
            }
        }
    }
    best
}
