//! The diffeomorphic dynamical system (Perrin & Schlehuber-Caissier 2016): the properties a
//! correct implementation shows, on 2-D and 3-D demonstrations.

use nalgebra::{SMatrix, SVector, Vector2, Vector3};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use skills::synthetic::lifted_reach;
use skills::{
    Error,
    diffeomorphism::{Diffeomorphism, FitConfig},
    translation::{LocalTranslation, VALIDITY_BOUND, rho_max},
};

/// A 2-D C-shaped curve (millimetres, like LASA): 12 waypoints, no time stamps.
fn curve_2d() -> Vec<Vector2<f64>> {
    (0..12)
        .map(|i| {
            let a = std::f64::consts::PI * (0.25 + 1.25 * i as f64 / 11.0);
            Vector2::new(30.0 * a.cos(), 40.0 * a.sin()) + Vector2::new(5.0, -3.0)
        })
        .collect()
}

/// The largest per-dimension extent of the points.
fn span<const D: usize>(points: &[SVector<f64, D>]) -> f64 {
    (0..D)
        .map(|d| {
            let (low, high) = points
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| (l.min(p[d]), h.max(p[d])));
            high - low
        })
        .fold(0.0, f64::max)
}

/// A grid of `per_axis`ᴰ normalised points covering the demonstration's box, enlarged by half.
fn grid<const D: usize>(
    phi: &Diffeomorphism<D>,
    points: &[SVector<f64, D>],
    per_axis: usize,
) -> Vec<SVector<f64, D>> {
    let normalised: Vec<_> = points.iter().map(|p| phi.to_normalised(p)).collect();
    let mut low = SVector::<f64, D>::repeat(f64::INFINITY);
    let mut high = SVector::<f64, D>::repeat(f64::NEG_INFINITY);
    for y in &normalised {
        low = low.inf(y);
        high = high.sup(y);
    }
    let margin = (high - low) * 0.5;
    let (low, high) = (low - margin, high + margin);
    let total = per_axis.pow(D as u32);
    (0..total)
        .map(|mut index| {
            let mut y = SVector::<f64, D>::zeros();
            for d in 0..D {
                let step = (index % per_axis) as f64 / (per_axis - 1) as f64;
                y[d] = low[d] + (high[d] - low[d]) * step;
                index /= per_axis;
            }
            y
        })
        .collect()
}

fn fitted_3d() -> (Diffeomorphism<3>, Vec<Vector3<f64>>) {
    let (points, times) = lifted_reach(10);
    let phi =
        Diffeomorphism::fit(&points, Some(&times), &FitConfig::default()).expect("valid demo");
    (phi, points)
}

fn fitted_2d() -> (Diffeomorphism<2>, Vec<Vector2<f64>>) {
    let points = curve_2d();
    let phi = Diffeomorphism::fit(&points, None, &FitConfig::default()).expect("valid demo");
    (phi, points)
}

#[test]
fn a_beta_schedule_fits_as_well() {
    let (points, times) = lifted_reach(10);
    let config = FitConfig { beta: 1.0 / 3.0, beta_final: Some(0.8), ..FitConfig::default() };
    let phi = Diffeomorphism::fit(&points, Some(&times), &config).expect("valid demo");
    assert!(phi.forward(&Vector3::zeros()).norm() < 1e-12);
    assert!(phi.report().max_residual < 1e-4 * span(&points));
    check_round_trip(&phi, &points);
}

fn check_round_trip<const D: usize>(phi: &Diffeomorphism<D>, points: &[SVector<f64, D>]) {
    for y in grid(phi, points, if D == 2 { 25 } else { 9 }) {
        let back = phi.forward(&phi.inverse(&y));
        assert!((back - y).norm() < 1e-9, "Φ(Φ⁻¹({y:?})) = {back:?}");
        let x = phi.forward(&y);
        assert!((phi.inverse(&x) - y).norm() < 1e-9, "Φ⁻¹(Φ({y:?})) ≠ itself");
    }
}

#[test]
fn inverse_round_trips_3d_and_2d() {
    let (phi, points) = fitted_3d();
    check_round_trip(&phi, &points);
    let (phi, points) = fitted_2d();
    check_round_trip(&phi, &points);
}

#[test]
fn origin_is_fixed() {
    let (phi, _) = fitted_3d();
    assert!(phi.forward(&Vector3::zeros()).norm() < 1e-12);
    assert!(phi.inverse(&Vector3::zeros()).norm() < 1e-12);
    let (phi, _) = fitted_2d();
    assert!(phi.forward(&Vector2::zeros()).norm() < 1e-12);
    // The field vanishes at the goal, and only there is there no direction.
    assert_eq!(phi.direction(phi.goal()), None);
    assert_eq!(phi.lyapunov(phi.goal()), 0.0);
}

fn check_jacobian<const D: usize>(phi: &Diffeomorphism<D>, points: &[SVector<f64, D>]) {
    let h = 1e-5;
    for x in grid(phi, points, if D == 2 { 15 } else { 6 }) {
        let analytic = phi.jacobian(&x);
        let determinant = phi.jacobian_determinant(&x);
        assert!(determinant > 0.0, "det J_Φ({x:?}) = {determinant}");
        let mut numeric = SMatrix::<f64, D, D>::zeros();
        for j in 0..D {
            let mut step = SVector::<f64, D>::zeros();
            step[j] = h;
            let column = (phi.forward(&(x + step)) - phi.forward(&(x - step))) / (2.0 * h);
            numeric.set_column(j, &column);
        }
        let error = (analytic - numeric).abs().max();
        assert!(error < 1e-6, "Jacobian at {x:?} differs from central differences by {error}");
        // Pushing a vector without forming the matrix gives the same product.
        let w = SVector::<f64, D>::from_fn(|i, _| 0.3 + i as f64);
        let (image, pushed) = phi.push_forward(&x, &w);
        assert!((image - phi.forward(&x)).norm() < 1e-14);
        assert!((pushed - analytic * w).norm() < 1e-10 * (1.0 + pushed.norm()));
    }
}

#[test]
fn jacobian_matches_central_differences_and_is_positive() {
    let (phi, points) = fitted_3d();
    check_jacobian(&phi, &points);
    for x in grid(&phi, &points, 4) {
        let matrix = phi.jacobian(&x).determinant();
        assert!((phi.jacobian_determinant(&x) - matrix).abs() < 1e-9 * matrix.abs().max(1.0));
    }
    let (phi, points) = fitted_2d();
    check_jacobian(&phi, &points);
    for x in grid(&phi, &points, 6) {
        let matrix = phi.jacobian(&x).determinant();
        assert!((phi.jacobian_determinant(&x) - matrix).abs() < 1e-9 * matrix.abs().max(1.0));
    }
}

#[test]
fn field_is_the_pushed_linear_field() {
    let (phi, points) = fitted_3d();
    for y in grid(&phi, &points, 5) {
        let x = phi.inverse(&y);
        let expected = phi.jacobian(&x) * (-x * phi.gain());
        let got = phi.normalised_velocity(&y);
        assert!((got - expected).norm() < 1e-9 * (1.0 + expected.norm()), "f({y:?})");
        let p = phi.from_normalised(&y);
        assert!((phi.velocity(&p) - got * phi.scale()).norm() < 1e-9);
        if y == Vector3::zeros() {
            assert_eq!(phi.direction(&p), None, "the goal has no direction");
            continue;
        }
        let Some(direction) = phi.direction(&p) else {
            panic!("no direction at {p:?} (y = {y:?}, f = {got:?})");
        };
        assert!((direction.norm() - 1.0).abs() < 1e-12);
        assert!((direction - got.normalize()).norm() < 1e-12);
    }
}

fn check_residual<const D: usize>(
    phi: &Diffeomorphism<D>,
    points: &[SVector<f64, D>],
    taus: &[f64],
) {
    let span = span(points);
    let worst = points
        .iter()
        .zip(taus)
        .map(|(p, &tau)| (phi.reproduce(tau) - p).norm())
        .fold(0.0, f64::max);
    assert!(worst < 1e-4 * span, "largest residual {worst} of span {span}");
    assert!((phi.report().max_residual - worst).abs() < 1e-9 * span);
    assert!(phi.translations().len() <= 151);
}

#[test]
fn small_demos_fit_to_a_ten_thousandth_of_their_span() {
    let (points, times) = lifted_reach(10);
    let (phi, _) = fitted_3d();
    let taus: Vec<f64> = times.iter().map(|t| (times[9] - t) / times[9]).collect();
    check_residual(&phi, &points, &taus);

    let (phi, points) = fitted_2d();
    // Untimed: τ is the remaining arc length.
    let lengths: Vec<f64> = std::iter::once(0.0)
        .chain(points.windows(2).scan(0.0, |l, w| {
            *l += (w[1] - w[0]).norm();
            Some(*l)
        }))
        .collect();
    let total = lengths[lengths.len() - 1];
    let taus: Vec<f64> = lengths.iter().map(|l| (total - l) / total).collect();
    check_residual(&phi, &points, &taus);
}

fn check_rollouts<const D: usize>(phi: &Diffeomorphism<D>, points: &[SVector<f64, D>], seed: u64) {
    let span = span(points);
    // Deterministic perturbations: a small linear congruential sequence in [−1, 1].
    let mut state = seed;
    let mut uniform = move || {
        state =
            state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    for _ in 0..12 {
        let offset = SVector::<f64, D>::from_fn(|_, _| uniform()) * (0.2 * span);
        let start = points[0] + offset;
        // The exact flow, and the field followed by Runge–Kutta steps.
        let exact = phi.rollout(&start, 0.02, 3000, 1e-4 * span).expect("valid arguments");
        let stepped = phi.integrate(&start, 0.02, 3000, 1e-4 * span).expect("valid arguments");
        for rollout in [exact, stepped] {
            assert!(rollout.converged, "rollout from {start:?} did not converge");
            let end = rollout.points[rollout.points.len() - 1];
            assert!((end - phi.goal()).norm() < 1e-4 * span);
            let values: Vec<f64> = rollout.points.iter().map(|p| phi.lyapunov(p)).collect();
            for pair in values.windows(2) {
                assert!(pair[1] < pair[0], "V rose from {} to {}", pair[0], pair[1]);
            }
        }
    }
}

#[test]
fn rollouts_from_perturbed_starts_converge_with_decreasing_lyapunov() {
    let (phi, points) = fitted_3d();
    check_rollouts(&phi, &points, 7);
    let (phi, points) = fitted_2d();
    check_rollouts(&phi, &points, 11);
}

#[test]
fn the_field_follows_the_demonstration() {
    // Started at the demonstrated start, the field retraces the path: every rollout point is
    // near the demonstration's polyline.
    let (phi, points) = fitted_3d();
    let rollout = phi.integrate(&points[0], 0.01, 5000, 1e-5).expect("valid arguments");
    assert!(rollout.converged);
    // The exact flow and the Runge–Kutta steps agree sample by sample.
    let exact = phi.rollout(&points[0], 0.01, 5000, 1e-5).expect("valid arguments");
    for (p, q) in rollout.points.iter().zip(&exact.points) {
        assert!((p - q).norm() < 1e-4, "RK4 {p:?} vs exact {q:?}");
    }
    let dense: Vec<Vector3<f64>> =
        (0..=400).map(|i| phi.reproduce(1.0 - i as f64 / 400.0)).collect();
    for p in &rollout.points {
        let distance = dense.iter().map(|q| (p - q).norm()).fold(f64::INFINITY, f64::min);
        assert!(distance < 2e-3, "rollout point {p:?} is {distance} m off the fitted path");
    }
}

#[test]
fn serde_round_trip_and_validation() {
    let (phi, _) = fitted_3d();
    let json = serde_json::to_string(&phi).expect("serialisable");
    let back: Diffeomorphism<3> = serde_json::from_str(&json).expect("own output reads back");
    assert_eq!(back, phi);
    // A translation beyond the validity bound is refused on load.
    let mut value: serde_json::Value = serde_json::from_str(&json).expect("json");
    value["translations"][0]["rho"] = serde_json::json!(1e9);
    let error = serde_json::from_value::<Diffeomorphism<3>>(value).expect_err("invalid");
    assert!(error.to_string().contains("violates"), "{error}");
}

#[test]
fn bad_demonstrations_and_parameters_are_refused() {
    let config = FitConfig::default();
    let a = Vector2::new(1.0, 2.0);
    let b = Vector2::new(0.0, 0.0);
    assert!(matches!(
        Diffeomorphism::fit(&[a], None, &config),
        Err(Error::DiffeomorphismTooFewPoints { points: 1, distinct: 1 })
    ));
    assert!(matches!(
        Diffeomorphism::<2>::fit(&[], None, &config),
        Err(Error::DiffeomorphismTooFewPoints { points: 0, .. })
    ));
    assert!(matches!(
        Diffeomorphism::fit(&[a, a, a], None, &config),
        Err(Error::DiffeomorphismTooFewPoints { distinct: 1, .. })
    ));
    assert!(matches!(
        Diffeomorphism::fit(&[a, Vector2::new(f64::NAN, 0.0), b], None, &config),
        Err(Error::DiffeomorphismNotFinite { what: "point", index: 1 })
    ));
    assert!(matches!(
        Diffeomorphism::fit(&[a, b], Some(&[0.0]), &config),
        Err(Error::DiffeomorphismTimes { .. })
    ));
    assert!(matches!(
        Diffeomorphism::fit(&[a, b, a * 0.5], Some(&[0.0, 1.0, 0.5]), &config),
        Err(Error::DiffeomorphismTimes { index: 2, .. })
    ));
    assert!(matches!(
        Diffeomorphism::fit(&[a, b], Some(&[0.0, f64::INFINITY]), &config),
        Err(Error::DiffeomorphismNotFinite { what: "time", index: 1 })
    ));
    assert!(matches!(
        Diffeomorphism::fit(&[a, b, a], None, &config),
        Err(Error::DiffeomorphismStartAtGoal { points: 3 })
    ));
    let bad = FitConfig { mu: 1.0, ..FitConfig::default() };
    let error = Diffeomorphism::fit(&[a, b], None, &bad).expect_err("mu = 1 is not < 1");
    assert!(error.to_string().contains("`mu`"), "{error}");
    let bad = FitConfig { beta_final: Some(1.5), ..FitConfig::default() };
    let error = Diffeomorphism::fit(&[a, b], None, &bad).expect_err("beta_final > 1");
    assert!(error.to_string().contains("`beta_final`"), "{error}");
    let bad = FitConfig { rho_cap: Some(f64::NAN), ..FitConfig::default() };
    assert!(matches!(
        Diffeomorphism::fit(&[a, b], None, &bad),
        Err(Error::DiffeomorphismParameter { name: "rho_cap", .. })
    ));
    let (phi, _) = fitted_2d();
    assert!(matches!(
        phi.rollout(&a, 0.0, 10, 1e-3),
        Err(Error::DiffeomorphismParameter { name: "dt", .. })
    ));
    assert!(matches!(
        phi.integrate(&Vector2::new(f64::NAN, 0.0), 0.1, 10, 1e-3),
        Err(Error::DiffeomorphismParameter { name: "start", .. })
    ));
}

#[test]
fn direction_is_the_fitted_path_tangent() {
    // On the fitted path p(τ) = goal + s Φ(τ y_0), f = −gain τ J_Φ y_0 ∝ −dp/dτ: the direction
    // IS²L keeps is the path's tangent towards the goal.
    let (phi, _) = fitted_3d();
    let h = 1e-6;
    for i in 1..40 {
        let tau = i as f64 / 40.0;
        let tangent = (phi.reproduce(tau - h) - phi.reproduce(tau + h)).normalize();
        let direction = phi.direction(&phi.reproduce(tau)).expect("not the goal");
        assert!((direction - tangent).norm() < 1e-4, "τ = {tau}: {direction:?} vs {tangent:?}");
    }
}

#[test]
fn the_fit_is_invariant_to_units_and_placement() {
    // Normalising by the goal and the largest standard deviation makes millimetres, metres and
    // a shifted demonstration give the same field, up to round-off.
    let (points, times) = lifted_reach(10);
    let (phi, _) = fitted_3d();
    let shift = Vector3::new(-3.0, 10.0, 0.5);
    let moved: Vec<Vector3<f64>> = points.iter().map(|p| p * 1000.0 + shift).collect();
    let other = Diffeomorphism::fit(&moved, Some(&times), &FitConfig::default()).expect("valid");
    assert_eq!(other.translations().len(), phi.translations().len());
    for y in grid(&phi, &points, 4) {
        let p = phi.from_normalised(&y);
        let (Some(a), Some(b)) = (phi.direction(&p), other.direction(&(p * 1000.0 + shift))) else {
            continue;
        };
        assert!((a - b).norm() < 1e-6, "{a:?} vs {b:?}");
    }
}

#[test]
fn far_and_non_finite_queries() {
    let (phi, points) = fitted_3d();
    // Far from every kernel Φ is the identity: the field points straight at the goal.
    let far = phi.goal() + Vector3::new(1e3, -2e3, 5e2);
    let direction = phi.direction(&far).expect("not the goal");
    assert!((direction - (phi.goal() - far).normalize()).norm() < 1e-9);
    // Non-finite queries answer "no direction" instead of iterating on NaN.
    assert_eq!(phi.direction(&Vector3::new(f64::NAN, 0.0, 0.0)), None);
    assert_eq!(phi.direction(&Vector3::new(f64::INFINITY, 0.0, 0.0)), None);
    assert!(phi.lyapunov(&points[0]) > phi.lyapunov(&points[5]));
}

#[test]
fn two_points_fit_exactly() {
    // The simplest demonstration: the straight line itself, Φ = identity up to round-off.
    let points = [Vector3::new(0.3, 0.1, 0.2), Vector3::new(0.5, 0.0, 0.0)];
    let phi = Diffeomorphism::fit(&points, None, &FitConfig::default()).expect("valid");
    assert!(phi.report().reached_tolerance);
    assert!(phi.report().max_residual < 1e-12);
    let direction = phi.direction(&points[0]).expect("not the goal");
    assert!((direction - (points[1] - points[0]).normalize()).norm() < 1e-12);
}

proptest! {
    // Failures are kept beside this file (diffeomorphism.proptest-regressions).
    #![proptest_config(ProptestConfig {
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        cases: 64,
        ..ProptestConfig::default()
    })]

    /// One translation, up to 0.999 of the validity bound: the Newton inverse is exact.
    #[test]
    fn translation_inverse_is_exact(
        c in prop::array::uniform3(-2.0..2.0f64),
        v in prop::array::uniform3(-2.0..2.0f64),
        y in prop::array::uniform3(-3.0..3.0f64),
        fraction in 0.0..0.999f64,
    ) {
        let v = Vector3::from(v);
        prop_assume!(v.norm() > 1e-6);
        let rho = fraction * rho_max(&v);
        let t = LocalTranslation::new(Vector3::from(c), v, rho).expect("within the bound");
        let y = Vector3::from(y);
        prop_assert!((t.apply(&t.inverse(&y)) - y).norm() < 1e-11);
        prop_assert!(t.jacobian_determinant(&t.inverse(&y)) > 0.0);
        let beyond = VALIDITY_BOUND / v.norm() * (1.0 + 1e-12);
        prop_assert!(LocalTranslation::new(Vector3::from(c), v, beyond).is_none());
    }

    /// Random 2-D demonstrations: Φ(0) = 0, Φ∘Φ⁻¹ = id and det J > 0 wherever we look.
    #[test]
    fn random_demonstrations_give_diffeomorphisms(
        raw in prop::collection::vec(prop::array::uniform2(-1.0..1.0f64), 3..9),
        probes in prop::collection::vec(prop::array::uniform2(-3.0..3.0f64), 8),
    ) {
        let points: Vec<Vector2<f64>> = raw.into_iter().map(Vector2::from).collect();
        let config = FitConfig { iterations: 60, ..FitConfig::default() };
        let phi = match Diffeomorphism::fit(&points, None, &config) {
            Ok(phi) => phi,
            Err(Error::DiffeomorphismStartAtGoal { .. } | Error::DiffeomorphismTooFewPoints { .. }) => {
                return Ok(());
            }
            Err(other) => return Err(TestCaseError::fail(other.to_string())),
        };
        prop_assert!(phi.forward(&Vector2::zeros()).norm() < 1e-12);
        for probe in probes {
            let y = Vector2::from(probe);
            prop_assert!((phi.forward(&phi.inverse(&y)) - y).norm() < 1e-9);
            prop_assert!(phi.jacobian_determinant(&y) > 0.0);
            prop_assert!(phi.jacobian(&y).determinant() > 0.0);
        }
    }
}
