//! The person of one demonstration ([`Teacher`]) and the minimum-jerk execution of a scripted
//! movement ([`Move`], [`perform`]) in the world.

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::recorder::Recorder;
use super::teach_file::Person;
use crate::command::Command;
use crate::noise::standard_normal;
use crate::world::World;

/// The person of one demonstration: speed, tremor and path variation.
#[derive(Debug, Clone)]
pub(super) struct Teacher {
    rng: ChaCha8Rng,
    /// Mean speed of a segment, m/s.
    speed: f64,
    /// Standard deviation of the tremor, metres.
    tremor: f64,
    tremor_state: Vector3<f64>,
}

impl Teacher {
    /// A person of the shipped skills' kind: 0.12-0.20 m/s, 0.3-0.7 mm of tremor.
    pub(super) fn new(seed: u64) -> Self {
        Self::with_person(seed, Person::default())
    }

    /// A person drawn from `person`'s ranges (checked to be ordered by the teaching file).
    pub(super) fn with_person(seed: u64, person: Person) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let speed = rng.random_range(person.speed[0]..=person.speed[1]);
        let tremor = rng.random_range(person.tremor[0]..=person.tremor[1]);
        Self { rng, speed, tremor, tremor_state: Vector3::zeros() }
    }

    /// A uniform draw in [low, high].
    pub(super) fn uniform(&mut self, low: f64, high: f64) -> f64 {
        self.rng.random_range(low..=high)
    }

    /// A uniform index in 0..count (count > 0).
    pub(super) fn index_below(&mut self, count: usize) -> usize {
        self.rng.random_range(0..count)
    }

    /// A via-point offset on the table plane of about `scale` metres.
    pub(super) fn jitter(&mut self, scale: f64) -> Vector3<f64> {
        Vector3::new(self.uniform(-scale, scale), self.uniform(-scale, scale), 0.0)
    }

    /// The next tremor offset.
    fn tremor(&mut self) -> Vector3<f64> {
        // AR(1) low-pass: a slow wobble rather than white noise.
        let white = Vector3::new(
            standard_normal(&mut self.rng),
            standard_normal(&mut self.rng),
            standard_normal(&mut self.rng),
        ) * self.tremor;
        self.tremor_state = self.tremor_state * 0.85 + white * 0.527; // keeps σ ≈ tremor
        self.tremor_state
    }
}

/// One piece of a scripted movement.
#[derive(Debug, Clone, Copy)]
pub(super) enum Move {
    /// Minimum-jerk to this point with the gripper at this openness.
    To(Vector3<f64>, f64),
    /// Stay for this many seconds with the gripper driven to this openness.
    Dwell(f64, f64),
}

/// Runs the moves in the world (recording samples when `record` is given).
pub(super) fn perform(
    world: &mut World,
    teacher: &mut Teacher,
    moves: &[Move],
    mut record: Option<&mut Recorder>,
) {
    let dt = world.time_step();
    for m in moves {
        let (from, to, duration, target_openness) = match *m {
            Move::To(to, o) => {
                let from = world.end_effector().position();
                let distance = (to - from).norm();
                let duration = (distance / teacher.speed).clamp(0.4, 6.0);
                (from, to, duration, o)
            }
            Move::Dwell(seconds, o) => {
                let p = world.end_effector().position();
                (p, p, seconds, o)
            }
        };
        let openness = target_openness.clamp(0.0, 100.0);
        let steps = (duration / dt).ceil().max(1.0) as usize;
        for k in 1..=steps {
            let s = k as f64 / steps as f64;
            let blend = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
            let desired = from + (to - from) * blend + teacher.tremor();
            let d = desired - world.end_effector().position();
            world.step(&Command::new(d, openness));
            if let Some(r) = record.as_deref_mut() {
                r.motion.push(super::TeacherStep { desired, openness });
                r.sample(world);
            }
        }
    }
}
