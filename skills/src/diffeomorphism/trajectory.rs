//! Trajectories of the learned system: the exact flow through Φ and a numerical integration of
//! the field.

use nalgebra::SVector;

use super::Diffeomorphism;
use crate::Error;

/// A trajectory of the learned system ([`Diffeomorphism::rollout`], [`Diffeomorphism::integrate`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Rollout<const D: usize> {
    /// The visited points, from the start; the last is the end.
    pub points: Vec<SVector<f64, D>>,
    /// Whether the rollout came within the tolerance of the goal.
    pub converged: bool,
}

impl<const D: usize> Diffeomorphism<D> {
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
