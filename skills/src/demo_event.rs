//! What a demonstration did to the world besides moving the end-effector: where its high-level
//! states switched, and where the reference object moved along with the end-effector (pushed or
//! carried). [`crate::rollout::rollout`] replays these events over its point model, so that an evaluation
//! drives the world through the skill's phases the way the demonstration did.
//!
//! Detection (generic: the crate knows nothing of grasps or pushes):
//! - a state event at every sample where a conditioning state recorded in the demonstration
//!   changes value, with the gripper's openness then (the `gripper` pseudo-state is left out: a
//!   rollout derives it from the openness the skill commands);
//! - the reference object counts as moved when its last position is at least [`MOVED`] from its
//!   first (the notes' effect threshold). Its carry ends at the first sample within [`MOVED`]
//!   of its last position and starts just after the last sample before that still within
//!   [`MOVED`] of its first (so that perception noise early on is not taken for the move); it
//!   was moved *along with the end-effector* when the relation
//!   Δ = end-effector − reference stayed within [`ALONG`] of its value at the carry's start
//!   meanwhile. It was *pushed* when it lay ahead of the end-effector along its displacement
//!   by more than [`MOVED`] (−Δ · â > 5 mm: a pusher touches the object's surface, not its
//!   reference point), else *carried* (attached; a hand closed on the reference point, as a
//!   fetch on a handle, has Δ within noise of zero, and the sign of −Δ · â is noise there). An object that moved otherwise (not with the end-effector) gives no events: the
//!   point model cannot reproduce it.

use std::collections::BTreeMap;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::Demonstration;

/// An object counts as moved from this displacement on, metres (5 mm).
pub const MOVED: f64 = 0.005;

/// While carried, the relation to the end-effector stays within this of its start, metres.
pub const ALONG: f64 = 0.03;

/// One change of the world during a demonstration, in time order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "event", rename_all = "snake_case")]
#[non_exhaustive]
pub enum DemoEvent {
    /// The conditioning states took these values (those the demonstration records) when the
    /// relation was `relation`.
    States {
        /// The relation Δ = end-effector − reference then, metres.
        relation: Vector3<f64>,
        /// The states' new values.
        states: BTreeMap<String, String>,
        /// The gripper's openness then (0 closed to 100 open): a replay switches the states
        /// only with the gripper as open or as closed, as the world switches `grasped` only
        /// when the gripper opens or closes (absent in files written before it was recorded).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        openness: Option<f64>,
    },
    /// The reference object started to move along with the end-effector at this relation:
    /// pushed (it lay ahead of the end-effector along its displacement, so the end-effector
    /// drove it by contact) or, otherwise, carried (attached, e.g. grasped).
    CarryStart {
        /// The relation Δ = end-effector − reference then, metres.
        relation: Vector3<f64>,
        /// Whether it was pushed (else carried).
        pushed: bool,
    },
    /// It stopped, displaced by `displacement` from its first position, metres.
    CarryEnd {
        /// Its displacement from its first position, metres.
        displacement: Vector3<f64>,
    },
}

/// The events of one demonstration, for the reference object `reference` and the conditioning
/// `states`.
pub(crate) fn demo_events(
    demo: &Demonstration,
    reference: &str,
    states: &[String],
) -> Vec<DemoEvent> {
    let samples = &demo.samples;
    let object =
        |k: usize| samples[k].objects.get(reference).copied().unwrap_or_else(Vector3::zeros);
    let relation = |k: usize| samples[k].end_effector - object(k);
    let recorded = |k: usize| -> BTreeMap<String, String> {
        states
            .iter()
            .filter_map(|name| samples[k].states.get(name).map(|v| (name.clone(), v.clone())))
            .collect()
    };
    // (sample index, order within the sample, event)
    let mut events: Vec<(usize, u8, DemoEvent)> = Vec::new();
    let mut previous = samples.first().map(|_| recorded(0)).unwrap_or_default();
    for (k, sample) in samples.iter().enumerate().skip(1) {
        let current = recorded(k);
        if current != previous {
            events.push((
                k,
                0,
                DemoEvent::States {
                    relation: relation(k),
                    states: current.clone(),
                    openness: Some(sample.openness),
                },
            ));
            previous = current;
        }
    }
    if let Some((start, end)) = carry(demo, reference) {
        let along = (start..=end).all(|k| (relation(k) - relation(start)).norm() <= ALONG);
        if along {
            let displacement = object(samples.len() - 1) - object(0);
            // Δ = end-effector − object: the object lies ahead along the displacement when
            // −Δ points the same way.
            let ahead = displacement.try_normalize(0.0).map_or(0.0, |a| a.dot(&-relation(start)));
            let pushed = ahead > MOVED;
            events.push((start, 1, DemoEvent::CarryStart { relation: relation(start), pushed }));
            events.push((end, 2, DemoEvent::CarryEnd { displacement }));
        }
    }
    events.sort_by_key(|(k, order, _)| (*k, *order));
    events.into_iter().map(|(_, _, e)| e).collect()
}

/// The samples where the reference object's move starts and ends, when it moved at least
/// [`MOVED`] from its first to its last position.
fn carry(demo: &Demonstration, reference: &str) -> Option<(usize, usize)> {
    let positions: Vec<Vector3<f64>> =
        demo.samples.iter().map(|s| s.objects.get(reference).copied()).collect::<Option<_>>()?;
    let (first, last) = (*positions.first()?, *positions.last()?);
    if (last - first).norm() < MOVED {
        return None;
    }
    // The first arrival within MOVED of the end, and the last departure from within MOVED of
    // the start before it: a noisy position that strays from the start early on does not
    // count as the move.
    let end = positions.iter().position(|p| (p - last).norm() <= MOVED)?;
    let start =
        positions[..end].iter().rposition(|p| (p - first).norm() < MOVED).map_or(0, |k| k + 1);
    Some((start, end))
}
