//! Seeded Gaussian sensor noise (the motion-capture system's).

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Gaussian noise of standard deviation `sigma` on each coordinate, from its own seeded stream so
/// that observing never changes what else the world draws. Public so that another world built
/// from the same scene (the physics engine's) observes with the same noise.
#[derive(Debug, Clone)]
pub struct Noise {
    pub(crate) sigma: f64,
    rng: ChaCha8Rng,
}

impl Noise {
    /// Noise of standard deviation `sigma`, metres, drawn from a stream seeded with `seed`.
    pub fn new(sigma: f64, seed: u64) -> Self {
        Self { sigma, rng: ChaCha8Rng::seed_from_u64(seed) }
    }

    /// `v` plus noise (exactly `v` when sigma is 0, drawing nothing).
    pub fn perturb(&mut self, v: Vector3<f64>) -> Vector3<f64> {
        if self.sigma <= 0.0 {
            return v;
        }
        v + Vector3::new(self.gaussian(), self.gaussian(), self.gaussian()) * self.sigma
    }

    /// Changes the standard deviation (a `set_noise` perturbation), metres.
    pub fn set_sigma(&mut self, sigma: f64) {
        self.sigma = sigma;
    }

    /// A standard normal draw (Box–Muller; one of the pair is used so draws stay aligned).
    pub(crate) fn gaussian(&mut self) -> f64 {
        standard_normal(&mut self.rng)
    }
}

/// A standard normal draw from any generator (Box–Muller).
pub(crate) fn standard_normal(rng: &mut impl Rng) -> f64 {
    // 1 - u lies in (0, 1], so the logarithm is finite.
    let u: f64 = 1.0 - rng.random::<f64>();
    let v: f64 = rng.random::<f64>();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}
