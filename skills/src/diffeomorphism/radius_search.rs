//! The 1-D search for the radius parameter ρ of each translation of the fit.

use nalgebra::SVector;

use super::FitConfig;
use crate::translation::{LocalTranslation, kernel_of_exponent, rho_max};

/// Scratch buffers and parameters of the 1-D search for ρ, reused across iterations.
pub(super) struct RadiusSearch {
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

impl RadiusSearch {
    pub(super) fn new(points: usize, config: &FitConfig) -> Self {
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
    pub(super) fn best_translation<const D: usize>(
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
