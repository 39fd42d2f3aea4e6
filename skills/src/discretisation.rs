//! Discretisation of relation states and movements in spherical coordinates (paper 3.2.1, step 4).
//!
//! The relation vector is Δ = end-effector − reference object (the convention of the authors'
//! code), in the robot base frame. Every vector is rounded to millimetres, then split into
//!
//! * distance ‖Δ‖: equal bins of size Q/(P−1) from 0 to the maximal reach (0.5 m), values
//!   beyond clamped into the last bin (coarse P=8, Q=0.40 m: 9 bins of 5.71 cm; fine P=7,
//!   Q=0.20 m: 15 bins of 3.33 cm);
//! * orientation atan2(Δy, Δx): 16 equal sections of [−π + o, π + o) with the half-bin offset
//!   o = (2π/16)/2, so that typical start poses do not sit on a bin edge;
//! * inclination atan2(√(Δx² + Δy²), Δz) in [0, π]: 16 equal sections.
//!
//! Movements use the same angular bins. Their length is binned finer, in `move_distance_bins`
//! equal bins over [0, Q/(P−1)] (the longest augmented move is one grid spacing), so that a skill
//! can slow down at the end of a demonstration; with `move_distance_bins = 1` every move is half
//! a spacing. A discrete value maps back to the mid-value of its bin.

use std::f64::consts::PI;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The bins of one network (coarse or fine).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Bins {
    /// Relation distance bin size Q/(P−1), metres.
    pub distance_bin: f64,
    /// Number of relation distance bins, ⌈max_distance / distance_bin⌉.
    pub distance_count: usize,
    /// Number of orientation bins.
    pub orientation_count: usize,
    /// The orientation offset o (half a bin), radians.
    pub orientation_offset: f64,
    /// Number of inclination bins.
    pub inclination_count: usize,
    /// Movement length bin size, metres.
    pub move_distance_bin: f64,
    /// Number of movement length bins.
    pub move_distance_count: usize,
}

/// A vector's three bins: (distance, orientation, inclination).
pub type Spherical = [u16; 3];

impl Bins {
    /// The bins of a network with `positions` (P) grid values a side of length `side` (Q).
    pub fn new(
        positions: usize,
        side: f64,
        max_distance: f64,
        orientation_count: usize,
        inclination_count: usize,
        move_distance_count: usize,
    ) -> Self {
        let distance_bin = side / (positions.max(2) - 1) as f64;
        // The tolerance keeps 0.5 / (0.2 / 6) = 15 bins, not 16, despite rounding.
        let distance_count = ((max_distance / distance_bin) - 1e-9).ceil().max(1.0) as usize;
        Self {
            distance_bin,
            distance_count,
            orientation_count,
            orientation_offset: PI / orientation_count as f64,
            inclination_count,
            move_distance_bin: distance_bin / move_distance_count.max(1) as f64,
            move_distance_count: move_distance_count.max(1),
        }
    }

    /// The bins of a relation vector Δ = end-effector − object.
    pub fn relation(&self, delta: &Vector3<f64>) -> Spherical {
        let v = round_mm(delta);
        let (d, o, c) = spherical(&v);
        [
            bin_linear(d, self.distance_bin, self.distance_count),
            self.orientation_bin(o),
            self.inclination_bin(c),
        ]
    }

    /// The bins of a movement vector.
    pub fn movement(&self, movement: &Vector3<f64>) -> Spherical {
        let v = round_mm(movement);
        let (d, o, c) = spherical(&v);
        [
            bin_linear(d, self.move_distance_bin, self.move_distance_count),
            self.orientation_bin(o),
            self.inclination_bin(c),
        ]
    }

    /// The continuous movement of a discrete one: the mid-value of each bin.
    pub fn decode_movement(&self, bins: Spherical) -> Vector3<f64> {
        let d = (f64::from(bins[0]) + 0.5) * self.move_distance_bin;
        from_spherical(d, self.orientation_mid(bins[1]), self.inclination_mid(bins[2]))
    }

    /// The mid-point of a relation bin, as a vector Δ.
    pub fn decode_relation(&self, bins: Spherical) -> Vector3<f64> {
        let d = (f64::from(bins[0]) + 0.5) * self.distance_bin;
        from_spherical(d, self.orientation_mid(bins[1]), self.inclination_mid(bins[2]))
    }

    fn orientation_width(&self) -> f64 {
        2.0 * PI / self.orientation_count as f64
    }

    fn orientation_bin(&self, o: f64) -> u16 {
        let width = self.orientation_width();
        let shifted = (o - (-PI + self.orientation_offset)).rem_euclid(2.0 * PI);
        ((shifted / width).floor() as usize).min(self.orientation_count - 1) as u16
    }

    fn orientation_mid(&self, bin: u16) -> f64 {
        -PI + self.orientation_offset + (f64::from(bin) + 0.5) * self.orientation_width()
    }

    fn inclination_bin(&self, c: f64) -> u16 {
        let width = PI / self.inclination_count as f64;
        ((c / width).floor().max(0.0) as usize).min(self.inclination_count - 1) as u16
    }

    fn inclination_mid(&self, bin: u16) -> f64 {
        (f64::from(bin) + 0.5) * PI / self.inclination_count as f64
    }
}

fn round_mm(v: &Vector3<f64>) -> Vector3<f64> {
    v.map(|c| (c * 1000.0).round() / 1000.0)
}

/// (distance, orientation in (−π, π], inclination in [0, π]).
fn spherical(v: &Vector3<f64>) -> (f64, f64, f64) {
    let planar = v.x.hypot(v.y);
    (v.norm(), v.y.atan2(v.x), planar.atan2(v.z))
}

fn from_spherical(d: f64, orientation: f64, inclination: f64) -> Vector3<f64> {
    let planar = d * inclination.sin();
    Vector3::new(planar * orientation.cos(), planar * orientation.sin(), d * inclination.cos())
}

fn bin_linear(value: f64, size: f64, count: usize) -> u16 {
    ((value / size).floor().max(0.0) as usize).min(count - 1) as u16
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bin_counts_match_the_notes() {
        let coarse = Bins::new(8, 0.40, 0.5, 16, 16, 4);
        assert_eq!(coarse.distance_count, 9);
        assert!((coarse.distance_bin - 0.0571428).abs() < 1e-6);
        let fine = Bins::new(7, 0.20, 0.5, 16, 16, 4);
        assert_eq!(fine.distance_count, 15);
        assert!((fine.orientation_offset - 0.19635).abs() < 1e-5);
    }

    #[test]
    fn bins_round_trip_through_mid_values() {
        let bins = Bins::new(7, 0.20, 0.5, 16, 16, 4);
        for &v in &[Vector3::new(0.1, 0.05, -0.02), Vector3::new(-0.2, 0.01, 0.3)] {
            let b = bins.relation(&v);
            let back = bins.relation(&bins.decode_relation(b));
            assert_eq!(b, back);
        }
        // Straight along +x sits mid-bin thanks to the offset.
        let b = bins.relation(&Vector3::new(0.1, 0.0, 0.0));
        let mid = bins.orientation_mid(b[1]);
        assert!(mid.abs() < 1e-12, "{mid}");
        // Far beyond reach clamps into the last bin.
        assert_eq!(bins.relation(&Vector3::new(3.0, 0.0, 0.0))[0], 14);
    }
}
