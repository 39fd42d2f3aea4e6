//! The learned vector field f(y) = J_Φ(Φ⁻¹(y)) · A · Φ⁻¹(y), its unit directions (what IS²L
//! keeps) and its Lyapunov function.

use nalgebra::{SMatrix, SVector};

use super::Diffeomorphism;

/// Points evaluated together by [`Diffeomorphism::directions_into`]: enough independent Newton
/// chains to hide the latency of `exp` and of the Newton division.
const LANES: usize = 4;

impl<const D: usize> Diffeomorphism<D> {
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
    /// four (`LANES`) at a time, translation by translation, so that the lanes' independent Newton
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
}
