//! Speed of the diffeomorphic dynamical system: fitting one 3-D demonstration (target < 1 ms),
//! evaluating the field (direction), the inverse Φ⁻¹ and the forward-pushed Jacobian.
//!
//! `cargo bench -p skills --bench diffeomorphism`

use std::hint::black_box;

use nalgebra::Vector3;
use skills::diffeomorphism::{Diffeomorphism, FitConfig};
use skills::synthetic::lifted_reach;

fn main() {
    divan::main();
}

/// 512 query points: an 8 × 8 × 8 vicinity grid of side 0.4 m around the demo's middle.
fn vicinity() -> Vec<Vector3<f64>> {
    let (points, _) = lifted_reach(10);
    let middle = points[points.len() / 2];
    let mut grid = Vec::with_capacity(512);
    for i in 0..8 {
        for j in 0..8 {
            for k in 0..8 {
                let offset =
                    Vector3::new(i as f64, j as f64, k as f64) / 7.0 - Vector3::repeat(0.5);
                grid.push(middle + offset * 0.4);
            }
        }
    }
    grid
}

#[divan::bench(args = [8, 10, 30])]
fn fit_3d(bencher: divan::Bencher, waypoints: usize) {
    let (points, times) = lifted_reach(waypoints);
    let config = FitConfig::default();
    bencher.bench(|| Diffeomorphism::fit(black_box(&points), Some(&times), &config));
}

fn fitted() -> Diffeomorphism<3> {
    let (points, times) = lifted_reach(10);
    match Diffeomorphism::fit(&points, Some(&times), &FitConfig::default()) {
        Ok(phi) => phi,
        Err(error) => panic!("the benchmark demo fits: {error}"),
    }
}

/// The unit direction at all 512 points of one vicinity grid (what IS²L's augmentation needs
/// per waypoint); divide by 512 for one evaluation.
#[divan::bench]
fn direction_512(bencher: divan::Bencher) {
    let phi = fitted();
    let grid = vicinity();
    bencher.bench(|| grid.iter().filter_map(|p| phi.direction(black_box(p))).count());
}

/// Φ⁻¹ at all 512 points of one vicinity grid.
#[divan::bench]
fn inverse_512(bencher: divan::Bencher) {
    let phi = fitted();
    let grid: Vec<Vector3<f64>> = vicinity().iter().map(|p| phi.to_normalised(p)).collect();
    bencher.bench(|| grid.iter().map(|y| phi.inverse(black_box(y))).sum::<Vector3<f64>>());
}

/// Φ and J_Φ w pushed forward at all 512 points of one vicinity grid.
#[divan::bench]
fn push_forward_512(bencher: divan::Bencher) {
    let phi = fitted();
    let grid: Vec<Vector3<f64>> = vicinity().iter().map(|p| phi.to_normalised(p)).collect();
    let w = Vector3::new(1.0, -0.5, 0.25);
    bencher
        .bench(|| grid.iter().map(|x| phi.push_forward(black_box(x), &w).1).sum::<Vector3<f64>>());
}
