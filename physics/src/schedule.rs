//! A perturbation schedule as the physics world fires it: the same triggers as the kinematic
//! simulator's (a time, a phase run for so long, the hand near an object), each entry once, in
//! order.

use nalgebra::Vector3;
use sim::{
    object::ObjectId,
    perturbation::{Perturbation, Schedule, Scheduled, Trigger},
};

/// A schedule with its next entry and the running phase.
#[derive(Debug, Clone, Default)]
pub(crate) struct Armed {
    entries: Vec<Scheduled>,
    next: usize,
    phase: Option<String>,
    phase_started: f64,
}

impl Armed {
    pub(crate) fn new(schedule: Option<Schedule>) -> Self {
        Self {
            entries: schedule.map(|s| s.entries().to_vec()).unwrap_or_default(),
            ..Self::default()
        }
    }

    /// Names the running phase at `now`; the same label again keeps its start time.
    pub(crate) fn set_phase(&mut self, label: Option<&str>, now: f64) {
        if self.phase.as_deref() != label {
            self.phase = label.map(str::to_owned);
            self.phase_started = now;
        }
    }

    /// The next entry's perturbation if its trigger holds at `now` (with half a period of
    /// slack), the hand at `hand`, objects' centres from `centre`.
    pub(crate) fn due(
        &mut self,
        now: f64,
        slack: f64,
        hand: Vector3<f64>,
        centre: impl Fn(ObjectId) -> Vector3<f64>,
    ) -> Option<Perturbation> {
        let entry = self.entries.get(self.next)?;
        let in_phase = |wanted: &str| self.phase.as_deref() == Some(wanted);
        let due = match &entry.trigger {
            Trigger::At { time } => now >= time - slack,
            Trigger::PhaseFor { phase, seconds } => {
                in_phase(phase) && now - self.phase_started >= seconds - slack
            }
            Trigger::Near { object, within, phase } => {
                phase.as_deref().is_none_or(in_phase) && (centre(*object) - hand).norm() <= *within
            }
        };
        due.then(|| {
            self.next += 1;
            entry.perturbation
        })
    }
}
