//! The building block of the diffeomorphism: a local Gaussian translation
//! ψ(x) = x + k(x) v with k(x) = exp(−ρ² ‖x − c‖²) (Perrin & Schlehuber-Caissier 2016, §3).
//!
//! ψ moves the centre `c` by exactly `v` and points far from `c` hardly at all. It is a
//! diffeomorphism if and only if ρ‖v‖ < e^{1/2}/√2 ≈ 1.1658: det J_ψ = 1 − 2ρ² k(x) vᵀ(x − c)
//! is smallest along `v`, at distance 1/(√2 ρ) from `c`, where it equals 1 − √2 e^{−1/2} ρ‖v‖.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

/// e^{1/2}/√2: the supremum of ρ‖v‖ for which a local translation is a diffeomorphism.
pub const VALIDITY_BOUND: f64 = 1.165_821_990_798_562_8;

/// Exponents −ρ²‖x − c‖² below this give k < 4e-18: the translation is treated as the identity
/// there, which saves the `exp` for the many narrow translations far from a query point.
const NEGLIGIBLE_EXPONENT: f64 = -40.0;

/// Newton's residual tolerance on g(λ) = k(y − λv) − λ (the note's 1e-12).
const NEWTON_TOLERANCE: f64 = 1e-12;

/// Safeguarded Newton gives up after this many steps; bisection inside the bracket makes each
/// step at least halve the interval, so 200 steps are far more than the 1e-12 needs.
const NEWTON_MAX_STEPS: usize = 200;

/// The largest radius parameter ρ for which a translation by `v` stays a diffeomorphism:
/// ρ_max(v) = e^{1/2} / (√2 ‖v‖). Infinite for `v = 0` (any radius is valid).
pub fn rho_max<const D: usize>(vector: &SVector<f64, D>) -> f64 {
    VALIDITY_BOUND / vector.norm()
}

/// One local Gaussian translation ψ(x) = x + exp(−ρ² ‖x − c‖²) v.
///
/// Construct with [`LocalTranslation::new`], which enforces the validity bound; a value that
/// exists is always a diffeomorphism of ℝᴰ.
///
/// Deserialising checks the same conditions, so a translation read from a skill file is valid too.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TranslationData<D>")]
pub struct LocalTranslation<const D: usize> {
    centre: SVector<f64, D>,
    vector: SVector<f64, D>,
    rho: f64,
}

/// The unchecked serialised form of [`LocalTranslation`].
#[derive(Deserialize)]
struct TranslationData<const D: usize> {
    centre: SVector<f64, D>,
    vector: SVector<f64, D>,
    rho: f64,
}

impl<const D: usize> TryFrom<TranslationData<D>> for LocalTranslation<D> {
    type Error = String;

    fn try_from(data: TranslationData<D>) -> Result<Self, String> {
        Self::new(data.centre, data.vector, data.rho).ok_or_else(|| {
            format!(
                "translation with rho {} and |v| {} violates rho |v| < e^(1/2)/sqrt(2) or is not finite",
                data.rho,
                data.vector.norm()
            )
        })
    }
}

impl<const D: usize> LocalTranslation<D> {
    /// The translation moving `centre` by `vector` with radius parameter `rho` (an inverse
    /// length: the kernel's width is 1/ρ). `None` unless every value is finite, ρ ≥ 0 and
    /// ρ‖v‖ < e^{1/2}/√2 (the diffeomorphism condition).
    pub fn new(centre: SVector<f64, D>, vector: SVector<f64, D>, rho: f64) -> Option<Self> {
        let finite = centre.iter().chain(vector.iter()).all(|x| x.is_finite());
        (finite && rho.is_finite() && rho >= 0.0 && rho * vector.norm() < VALIDITY_BOUND)
            .then_some(Self { centre, vector, rho })
    }

    /// The point `c` that is moved by exactly `v`.
    pub fn centre(&self) -> &SVector<f64, D> {
        &self.centre
    }

    /// The displacement `v` of the centre.
    pub fn vector(&self) -> &SVector<f64, D> {
        &self.vector
    }

    /// The radius parameter ρ (inverse length).
    pub fn rho(&self) -> f64 {
        self.rho
    }

    /// The kernel k(x) = exp(−ρ² ‖x − c‖²) ∈ (0, 1].
    #[inline]
    pub fn kernel(&self, x: &SVector<f64, D>) -> f64 {
        kernel_of_exponent(-self.rho * self.rho * (x - self.centre).norm_squared())
    }

    /// ψ(x) = x + k(x) v.
    #[inline]
    pub fn apply(&self, x: &SVector<f64, D>) -> SVector<f64, D> {
        x + self.vector * self.kernel(x)
    }

    /// ψ(x) and J_ψ(x) w = w − 2ρ² k(x) v ((x − c)ᵀ w), without forming J_ψ.
    #[inline]
    pub fn push_forward(
        &self,
        x: &SVector<f64, D>,
        w: &SVector<f64, D>,
    ) -> (SVector<f64, D>, SVector<f64, D>) {
        let d = x - self.centre;
        let k = kernel_of_exponent(-self.rho * self.rho * d.norm_squared());
        let image = x + self.vector * k;
        let pushed = w - self.vector * (2.0 * self.rho * self.rho * k * d.dot(w));
        (image, pushed)
    }

    /// The Jacobian J_ψ(x) = I − 2ρ² k(x) v (x − c)ᵀ.
    pub fn jacobian(&self, x: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        let d = x - self.centre;
        let k = kernel_of_exponent(-self.rho * self.rho * d.norm_squared());
        SMatrix::<f64, D, D>::identity()
            - self.vector * d.transpose() * (2.0 * self.rho * self.rho * k)
    }

    /// det J_ψ(x) = 1 − 2ρ² k(x) vᵀ(x − c), positive everywhere for a valid translation.
    pub fn jacobian_determinant(&self, x: &SVector<f64, D>) -> f64 {
        let d = x - self.centre;
        let k = kernel_of_exponent(-self.rho * self.rho * d.norm_squared());
        1.0 - 2.0 * self.rho * self.rho * k * self.vector.dot(&d)
    }

    /// ψ⁻¹(y), together with the kernel value λ = k(ψ⁻¹(y)).
    ///
    /// The preimage is x = y − λ v where λ ∈ [0, 1] is the root of the strictly decreasing
    /// g(λ) = exp(−ρ² ‖y − λv − c‖²) − λ (g(0) ≥ 0 ≥ g(1)). Newton from λ = 0, clamped to the
    /// bracket that the signs of g maintain and falling back to bisection when a step would
    /// leave it, runs until |g| < 1e-12; one more Newton step then polishes λ to round-off.
    /// Returning λ lets callers build J_ψ at the preimage without another `exp`.
    #[inline]
    pub fn inverse_with_kernel(&self, y: &SVector<f64, D>) -> (SVector<f64, D>, f64) {
        let d = y - self.centre;
        // ‖d − λv‖² = dd − 2λ dv + λ² vv: g and g' are scalar functions of λ.
        let dd = d.norm_squared();
        let dv = d.dot(&self.vector);
        let vv = self.vector.norm_squared();
        let r2 = self.rho * self.rho;
        if !(dd.is_finite() && dv.is_finite()) {
            // A non-finite query has no preimage; pass it through rather than iterate on NaN.
            return (*y, 0.0);
        }
        // The preimage lies on the segment {y − λv : λ ∈ [0, 1]}; when even its point nearest
        // to c has a negligible kernel, λ = 0 (exactly what the forward map computes there).
        let nearest = if vv > 0.0 { (dv / vv).clamp(0.0, 1.0) } else { 0.0 };
        if -r2 * (dd - 2.0 * nearest * dv + nearest * nearest * vv) < NEGLIGIBLE_EXPONENT {
            return (*y, 0.0);
        }
        let (mut low, mut high) = (0.0_f64, 1.0_f64);
        let mut lambda = 0.0_f64;
        for _ in 0..NEWTON_MAX_STEPS {
            let k = kernel_of_exponent(-r2 * (dd - 2.0 * lambda * dv + lambda * lambda * vv));
            let g = k - lambda;
            // g' = 2ρ² k (dv − λ vv) − 1 = −det J_ψ(x) < 0 under the validity bound.
            let slope = 2.0 * r2 * k * (dv - lambda * vv) - 1.0;
            if g > 0.0 {
                low = lambda;
            } else {
                high = lambda;
            }
            let step = if slope < 0.0 { lambda - g / slope } else { f64::NAN };
            if g.abs() < NEWTON_TOLERANCE {
                if step.is_finite() {
                    lambda = step.clamp(0.0, 1.0);
                }
                break;
            }
            lambda = if step > low && step < high { step } else { 0.5 * (low + high) };
        }
        (y - self.vector * lambda, lambda)
    }

    /// ψ⁻¹(y) (see [`LocalTranslation::inverse_with_kernel`]).
    #[inline]
    pub fn inverse(&self, y: &SVector<f64, D>) -> SVector<f64, D> {
        self.inverse_with_kernel(y).0
    }
}

/// exp(e), with the negligible tail cut to exactly zero (no `exp` call there).
#[inline]
pub(crate) fn kernel_of_exponent(exponent: f64) -> f64 {
    if exponent < NEGLIGIBLE_EXPONENT { 0.0 } else { exponent.exp() }
}
