//! Synthetic demonstrations: seeded minimum-jerk reaches, grasps, pushes of a `croissant` and its
//! releases into a `pan`, for tests, benchmarks and trying the CLI without a simulator. Every
//! function takes a seed; the same seed gives the same demonstrations.

use std::collections::BTreeMap;

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::{Demonstration, demonstration::Sample};

/// Where the synthetic object sits.
pub const OBJECT: Vector3<f64> = Vector3::new(0.60, 0.10, 0.05);
/// The demonstrated final relation (end-effector − object): just above the object.
pub const END: Vector3<f64> = Vector3::new(0.0, 0.0, 0.01);
/// The nominal start of the end-effector.
pub const START: Vector3<f64> = Vector3::new(0.30, -0.15, 0.30);

fn min_jerk(tau: f64) -> f64 {
    tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau)
}

/// A minimum-jerk reach from `start` to `object + END`, bowed upwards by 5 cm, with 1 mm noise.
/// The points of one reach (60 samples).
pub fn reach(start: Vector3<f64>, object: Vector3<f64>, rng: &mut ChaCha8Rng) -> Vec<Vector3<f64>> {
    let goal = object + END;
    let n = 60;
    (0..n)
        .map(|k| {
            let tau = k as f64 / (n - 1) as f64;
            let s = min_jerk(tau);
            let bow = Vector3::new(0.0, 0.0, 0.05 * (std::f64::consts::PI * s).sin());
            let noise = if k == 0 || k == n - 1 {
                Vector3::zeros()
            } else {
                Vector3::new(
                    rng.random_range(-0.001..0.001),
                    rng.random_range(-0.001..0.001),
                    rng.random_range(-0.001..0.001),
                )
            };
            start + (goal - start) * s + bow + noise
        })
        .collect()
}

/// A 3-D end-effector reach with a lift (metres): `n` ≥ 2 waypoints over 2 s with minimum-jerk
/// timing, from (0.45, 0.25, 0.30) to (0.62, −0.10, 0.06), bowed up to 12 cm up and 5 cm left.
/// The points and their times (the fixture of the diffeomorphism tests and benchmarks).
pub fn lifted_reach(n: usize) -> (Vec<Vector3<f64>>, Vec<f64>) {
    let from = Vector3::new(0.45, 0.25, 0.30);
    let to = Vector3::new(0.62, -0.10, 0.06);
    let times: Vec<f64> = (0..n).map(|i| 2.0 * i as f64 / (n.max(2) - 1) as f64).collect();
    let points = times
        .iter()
        .map(|t| {
            let progress = min_jerk(t / 2.0);
            let lift = Vector3::new(0.0, 0.05, 0.12) * (std::f64::consts::PI * progress).sin();
            from + (to - from) * progress + lift
        })
        .collect();
    (points, times)
}

fn sample(t: f64, ee: Vector3<f64>, openness: f64, object: Vector3<f64>, grasped: bool) -> Sample {
    let mut objects = BTreeMap::new();
    objects.insert("croissant".to_owned(), object);
    let mut states = BTreeMap::new();
    states.insert("grasped".to_owned(), grasped.to_string());
    Sample { t, end_effector: ee, openness, objects, states }
}

/// `count` reach demonstrations from starts within ±5 cm of [`START`] (seeded).
pub fn reach_demos(count: usize, seed: u64, effect: &str) -> Vec<Demonstration> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|k| {
            let jitter = if k == 0 { Vector3::zeros() } else { jitter(&mut rng) };
            let path = reach(START + jitter, OBJECT, &mut rng);
            let samples = path
                .iter()
                .enumerate()
                .map(|(i, &p)| sample(i as f64 * 0.05, p, 100.0, OBJECT, false))
                .collect();
            demo(effect, effect, k, samples)
        })
        .collect()
}

/// A grasp: reach open, close at the object, then lift 15 cm with the object grasped.
pub fn grasp_demos(count: usize, seed: u64) -> Vec<Demonstration> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|k| {
            let jitter = jitter(&mut rng);
            let reach = reach(START + jitter, OBJECT, &mut rng);
            let mut samples: Vec<Sample> = Vec::new();
            let mut t = 0.0;
            for (i, &p) in reach.iter().enumerate() {
                let openness = if i + 1 == reach.len() { 0.0 } else { 100.0 };
                samples.push(sample(t, p, openness, OBJECT, false));
                t += 0.05;
            }
            let top = OBJECT + END;
            for i in 1..=20 {
                let lift = Vector3::new(0.0, 0.0, 0.15 * min_jerk(i as f64 / 20.0));
                samples.push(sample(t, top + lift, 0.0, OBJECT + lift, true));
                t += 0.05;
            }
            demo("grasped", "grasp", k, samples)
        })
        .collect()
}

/// A push: reach behind the object, then push it 15 cm along +x (the object moves along).
pub fn push_demos(count: usize, seed: u64) -> Vec<Demonstration> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|k| {
            let jitter = jitter(&mut rng);
            let behind = Vector3::new(-0.05, 0.0, -0.04);
            let reach = reach(START + jitter, OBJECT + behind - END, &mut rng);
            let mut samples: Vec<Sample> = Vec::new();
            let mut t = 0.0;
            for &p in &reach {
                samples.push(sample(t, p, 100.0, OBJECT, false));
                t += 0.05;
            }
            let contact = reach[reach.len() - 1];
            for i in 1..=20 {
                let push = Vector3::new(0.15 * min_jerk(i as f64 / 20.0), 0.0, 0.0);
                samples.push(sample(t, contact + push, 100.0, OBJECT + push, false));
                t += 0.05;
            }
            demo("pushed_far", "push", k, samples)
        })
        .collect()
}

/// Where the synthetic release puts the croissant: a pan (the release's reference object).
pub const PAN: Vector3<f64> = Vector3::new(0.55, -0.20, 0.02);
/// Where the release opens the gripper: end-effector − pan.
pub const RELEASE: Vector3<f64> = Vector3::new(0.0, 0.0, 0.06);

/// A release into the `pan`: carry the grasped croissant (3 cm below the end-effector) from
/// within ±5 cm of [`START`] to [`RELEASE`] above the pan, open the gripper in place
/// (`grasped` turns false once it is half open, and the croissant drops into the pan), then
/// back off 10 cm upwards.
pub fn release_demos(count: usize, seed: u64) -> Vec<Demonstration> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let held = Vector3::new(0.0, 0.0, -0.03);
    let at = |t: f64, ee: Vector3<f64>, openness: f64, croissant: Vector3<f64>, grasped: bool| {
        let mut s = sample(t, ee, openness, croissant, grasped);
        s.objects.insert("pan".to_owned(), PAN);
        s
    };
    (0..count)
        .map(|k| {
            let jitter = jitter(&mut rng);
            let reach = reach(START + jitter, PAN + RELEASE - END, &mut rng);
            let mut samples: Vec<Sample> = Vec::new();
            let mut t = 0.0;
            for &p in &reach {
                samples.push(at(t, p, 0.0, p + held, true));
                t += 0.05;
            }
            let release = PAN + RELEASE;
            let dropped = PAN + Vector3::new(0.0, 0.0, 0.01);
            for i in 1..=5 {
                let openness = 20.0 * i as f64;
                let grasped = openness < crate::augmentation::OPEN_THRESHOLD;
                let croissant = if grasped { release + held } else { dropped };
                samples.push(at(t, release, openness, croissant, grasped));
                t += 0.05;
            }
            for i in 1..=20 {
                let lift = Vector3::new(0.0, 0.0, 0.10 * min_jerk(i as f64 / 20.0));
                samples.push(at(t, release + lift, 100.0, dropped, false));
                t += 0.05;
            }
            demo("released", "release", k, samples)
        })
        .collect()
}

/// A start offset within ±5 cm on each axis.
fn jitter(rng: &mut ChaCha8Rng) -> Vector3<f64> {
    Vector3::new(
        rng.random_range(-0.05..0.05),
        rng.random_range(-0.05..0.05),
        rng.random_range(-0.05..0.05),
    )
}

/// The `k`-th synthetic demonstration of a `kind` (its origin `synthetic-<kind>-<k>`).
fn demo(effect: &str, kind: &str, k: usize, samples: Vec<Sample>) -> Demonstration {
    valid(Demonstration {
        effect: effect.to_owned(),
        samples,
        origin: format!("synthetic-{kind}-{k}"),
    })
}

/// The generators build valid demonstrations by construction (finite values, increasing times,
/// the same objects and states in every sample); validation is kept as a debug check.
fn valid(demo: Demonstration) -> Demonstration {
    debug_assert!(demo.validate().is_ok());
    demo
}
