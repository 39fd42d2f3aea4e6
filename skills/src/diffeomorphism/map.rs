//! The map Φ = ψ_K ∘ … ∘ ψ_1, its inverse and its Jacobians, in normalised coordinates.

use nalgebra::{SMatrix, SVector};

use super::Diffeomorphism;

impl<const D: usize> Diffeomorphism<D> {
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
    pub(super) fn pull_back(&self, y: &SVector<f64, D>) -> (SVector<f64, D>, SMatrix<f64, D, D>) {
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
}
