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

/// A Newton step is taken as the root once its predicted error |g''| g² / (2|g'|³) is below
/// 1e-16 (the test compares |g''| g² with twice that times |g'|³).
const ACCEPT: f64 = 2e-16;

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
    /// leave it, runs until |g| < 1e-12 or until the next step's predicted error
    /// |g''| g² / (2 |g'|³) is below 1e-16 (quadratic convergence); that last Newton step gives
    /// λ to round-off. The second test saves an `exp` per inverse: most preimages lie in a
    /// kernel's tail, where the first step from λ = 0 is already exact. Returning λ lets
    /// callers build J_ψ at the preimage without another `exp`. When even the point of the
    /// segment {y − λv} nearest to c has a negligible kernel (below e^−40), λ = 0.
    #[inline]
    pub fn inverse_with_kernel(&self, y: &SVector<f64, D>) -> (SVector<f64, D>, f64) {
        // One lane of the batched inverse: the same arithmetic, so the same bits.
        let (preimages, kernels) = self.inverse_with_kernel_lanes::<1>(&[*y], 1);
        (preimages[0], kernels[0])
    }

    /// [`LocalTranslation::inverse_with_kernel`] of the first `n` of `L` points at once, each
    /// lane's result bit for bit what a one-lane call gives: the lanes run the same safeguarded Newton
    /// iteration in lockstep, a lane that has converged staying frozen, so that their
    /// independent `exp` → slope → division chains overlap in the pipeline instead of each
    /// waiting for the last (and the loop's exit is one branch for all lanes, not one
    /// mispredicted exit per point).
    #[inline]
    pub(crate) fn inverse_with_kernel_lanes<const L: usize>(
        &self,
        ys: &[SVector<f64, D>; L],
        n: usize,
    ) -> ([SVector<f64, D>; L], [f64; L]) {
        let vv = self.vector.norm_squared();
        let r2 = self.rho * self.rho;
        // One division for all lanes (the cut-off test below needs no more precision).
        let inverse_vv = 1.0 / vv;
        let (mut dd, mut dv) = ([0.0_f64; L], [0.0_f64; L]);
        let mut active = [false; L];
        let mut remaining = 0usize;
        for k in 0..n.min(L) {
            let d = ys[k] - self.centre;
            dd[k] = d.norm_squared();
            dv[k] = d.dot(&self.vector);
            if !(dd[k].is_finite() && dv[k].is_finite()) {
                // A non-finite query has no preimage; pass it through rather than iterate.
                continue;
            }
            let nearest = if vv > 0.0 { (dv[k] * inverse_vv).clamp(0.0, 1.0) } else { 0.0 };
            if -r2 * (dd[k] - 2.0 * nearest * dv[k] + nearest * nearest * vv) >= NEGLIGIBLE_EXPONENT
            {
                active[k] = true;
                remaining += 1;
            }
        }
        let iterated = active;
        let (mut low, mut high, mut lambda) = ([0.0_f64; L], [1.0_f64; L], [0.0_f64; L]);
        let mut steps = 0;
        while remaining > 0 && steps < NEWTON_MAX_STEPS {
            steps += 1;
            // Three passes over the lanes, so that the arithmetic around the `exp` calls is
            // straight-line code over arrays (vectorised); inactive lanes compute too and keep
            // their values.
            let exponents: [f64; L] = std::array::from_fn(|k| {
                let lam = lambda[k];
                -r2 * (dd[k] - 2.0 * lam * dv[k] + lam * lam * vv)
            });
            let kernels: [f64; L] = std::array::from_fn(|k| kernel_of_exponent(exponents[k]));
            for k in 0..L {
                let lam = lambda[k];
                let kernel = kernels[k];
                let g = kernel - lam;
                let u = dv[k] - lam * vv;
                let slope = 2.0 * r2 * kernel * u - 1.0;
                let (lo, hi) = if g > 0.0 { (lam, high[k]) } else { (low[k], lam) };
                let step = if slope < 0.0 { lam - g / slope } else { f64::NAN };
                // Quadratic convergence: the step from λ lands within |g''| g² / (2|g'|³) of
                // the root; once that is below round-off the step is the answer.
                let curvature = (kernel * (4.0 * r2 * r2 * u * u - 2.0 * r2 * vv)).abs();
                let converged = g.abs() < NEWTON_TOLERANCE
                    || (g.abs() < 1e-6
                        && curvature * g * g < ACCEPT * (slope * slope * slope).abs());
                let next = if converged {
                    if step.is_finite() { step.clamp(0.0, 1.0) } else { lam }
                } else if step > lo && step < hi {
                    step
                } else {
                    0.5 * (lo + hi)
                };
                let live = active[k];
                low[k] = if live { lo } else { low[k] };
                high[k] = if live { hi } else { high[k] };
                lambda[k] = if live { next } else { lam };
                active[k] = live && !converged;
            }
            remaining = active.iter().filter(|&&a| a).count();
        }
        // A lane that never iterated passes through unchanged (λ = 0).
        let preimages =
            std::array::from_fn(
                |k| {
                    if iterated[k] { ys[k] - self.vector * lambda[k] } else { ys[k] }
                },
            );
        (preimages, lambda)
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
