//! Dataset augmentation and transformation (paper 3.2.1): waypoints, vicinities, the vector
//! field's movements, and the discrete blocks (δ, H, Δx, ΔG).
//!
//! For each demonstration:
//! 1. The path is split into *phases* where a conditioning high-level state changes (a grasp's
//!    approach and its lift are two phases: one flow cannot go down and back up the same line).
//! 2. Each phase gets waypoints equidistant along its arc length (its share of the configured
//!    count, at least 2, coincident ones removed), and a diffeomorphic vector field fitted to
//!    them, whose goal is the phase's last point. If the fit fails (too few distinct points) the
//!    phase uses the straight direction to its goal.
//! 3. Around each waypoint, for each network, a P×P×P grid of side Q. Each grid point g gives one
//!    block: the relation δ = g − reference object (where the object was at that waypoint), the
//!    high-level states at that waypoint, the movement u(g)·min(Q/(P−1), ‖goal − g‖) with u the
//!    field's unit direction (never past the goal), and next_openness = the openness at the next
//!    waypoint (open when ≥ 50) of the phase's waypoint nearest to g among those within one
//!    grid spacing of it (else g's own waypoint's), so that the grids of an approach do not
//!    outvote the one waypoint where the gripper changes.
//! 4. Optionally (`demo_move_weight` > 0, an ablation, not a default) the demonstrated move at
//!    each waypoint is counted that many more times.

use std::borrow::Cow;

use nalgebra::Vector3;

use crate::diffeomorphism::{Diffeomorphism, FitConfig};
use crate::discretisation::Bins;
use crate::network::{Blocks, FIRST_STATE};
use crate::{Demonstration, Error, config::VicinityConfig, demonstration::Sample};

/// The pseudo-state derived from the gripper openness when a demonstration or an observation
/// carries no state of that name: `open` (openness ≥ 50) or `closed`.
pub const GRIPPER_STATE: &str = "gripper";

/// Openness at or above this counts as open.
pub const OPEN_THRESHOLD: f64 = 50.0;

/// The value of high-level state `name` in a sample (or the gripper pseudo-state).
pub(crate) fn state_value<'a>(sample: &'a Sample, name: &str) -> Option<Cow<'a, str>> {
    match sample.states.get(name) {
        Some(v) => Some(Cow::Borrowed(v.as_str())),
        None if name == GRIPPER_STATE => Some(Cow::Borrowed(gripper_value(sample.openness))),
        None => None,
    }
}

pub(crate) fn gripper_value(openness: f64) -> &'static str {
    if openness >= OPEN_THRESHOLD { "open" } else { "closed" }
}

/// A waypoint of a demonstration.
#[derive(Debug, Clone)]
pub(crate) struct Waypoint {
    pub position: Vector3<f64>,
    /// The sample nearest to the waypoint along the arc.
    pub sample: usize,
    /// The phase the waypoint belongs to.
    pub phase: usize,
}

/// A phase of a demonstration: its waypoints and its field.
pub(crate) struct Phase {
    pub goal: Vector3<f64>,
    pub field: Option<Diffeomorphism<3>>,
}

impl Phase {
    /// The field's unit direction at each point, or where it has none (no field, or at its
    /// goal) the straight direction to the phase's goal; `None` at the goal itself.
    fn directions(&self, points: &[Vector3<f64>], directions: &mut Vec<Option<Vector3<f64>>>) {
        match &self.field {
            Some(field) => field.directions_into(points, directions),
            None => {
                directions.clear();
                directions.resize(points.len(), None);
            }
        }
        for (g, direction) in points.iter().zip(directions.iter_mut()) {
            if direction.is_none() {
                let to_goal = self.goal - g;
                let norm = to_goal.norm();
                *direction = (norm > 1e-12).then(|| to_goal / norm);
            }
        }
    }
}

/// Cumulative arc length at each sample of `samples[range]`.
fn arc_lengths(points: &[Vector3<f64>]) -> Vec<f64> {
    let mut cumulative = Vec::with_capacity(points.len());
    let mut s = 0.0;
    for (k, p) in points.iter().enumerate() {
        if k > 0 {
            s += (p - points[k - 1]).norm();
        }
        cumulative.push(s);
    }
    cumulative
}

/// The phases (sample ranges, inclusive start, exclusive end) where the conditioning states are
/// constant.
fn phase_ranges(demo: &Demonstration, states: &[String], split: bool) -> Vec<(usize, usize)> {
    let mut ranges = Vec::new();
    let mut start = 0;
    for k in 1..demo.samples.len() {
        let changed = split
            && states.iter().any(|name| {
                state_value(&demo.samples[k], name) != state_value(&demo.samples[k - 1], name)
            });
        if changed {
            ranges.push((start, k));
            start = k;
        }
    }
    ranges.push((start, demo.samples.len()));
    ranges
}

/// Waypoints and phases of one demonstration.
pub(crate) fn waypoints(
    demo: &Demonstration,
    states: &[String],
    count: usize,
    split: bool,
    fit: &FitConfig,
) -> (Vec<Waypoint>, Vec<Phase>) {
    let path = demo.end_effector_path();
    let total = arc_lengths(&path).last().copied().unwrap_or(0.0);
    let mut waypoints = Vec::new();
    let mut phases = Vec::new();
    for (start, end) in phase_ranges(demo, states, split) {
        let points = &path[start..end];
        let cumulative = arc_lengths(points);
        let length = cumulative.last().copied().unwrap_or(0.0);
        if length < 1e-6 {
            continue;
        }
        let share = if total > 0.0 { count as f64 * length / total } else { 0.0 };
        let n = (share.round() as usize).max(2);
        let phase = phases.len();
        let mut mine: Vec<Waypoint> = Vec::with_capacity(n);
        let mut segment = 0;
        for k in 0..n {
            let s = length * k as f64 / (n - 1) as f64;
            while segment + 2 < cumulative.len() && cumulative[segment + 1] < s {
                segment += 1;
            }
            let (s0, s1) = (cumulative[segment], cumulative[segment + 1]);
            let f = if s1 > s0 { ((s - s0) / (s1 - s0)).clamp(0.0, 1.0) } else { 0.0 };
            let position = points[segment] + (points[segment + 1] - points[segment]) * f;
            let nearest = if f < 0.5 { segment } else { segment + 1 };
            if mine.last().is_some_and(|w| (w.position - position).norm() < 1e-6) {
                continue;
            }
            mine.push(Waypoint { position, sample: start + nearest, phase });
        }
        let goal = points[points.len() - 1];
        let targets: Vec<Vector3<f64>> = mine.iter().map(|w| w.position).collect();
        let field = Diffeomorphism::<3>::fit(&targets, None, fit).ok();
        phases.push(Phase { goal, field });
        waypoints.extend(mine);
    }
    (waypoints, phases)
}

/// What the augmentation needs to know about the skill.
pub(crate) struct Context<'a> {
    pub reference: &'a str,
    pub states: &'a [String],
    /// The value vocabulary of each state, sorted.
    pub vocabulary: &'a [Vec<String>],
    pub effect: u16,
    /// How many times the demonstrated move itself is counted (0: not at all).
    pub demo_move_weight: u32,
}

/// The blocks of waypoint `k` of one demonstration for one network, appended to `blocks`.
/// `points` and `directions` are scratch buffers (their contents are overwritten), so that
/// the inner loop allocates nothing once they have grown.
#[allow(clippy::too_many_arguments)]
pub(crate) fn add_waypoint_blocks(
    demo: &Demonstration,
    waypoints: &[Waypoint],
    k: usize,
    phases: &[Phase],
    context: &Context<'_>,
    bins: &Bins,
    vicinity: VicinityConfig,
    scratch: &mut Scratch,
    blocks: &mut Blocks,
) -> Result<(), Error> {
    let VicinityConfig { positions, side } = vicinity;
    let spacing = side / (positions - 1) as f64;
    let assignment = &mut scratch.assignment;
    assignment.clear();
    assignment.resize(FIRST_STATE + context.states.len(), 0);
    assignment[0] = context.effect;
    let waypoint = &waypoints[k];
    let sample = &demo.samples[waypoint.sample];
    let object = *sample.objects.get(context.reference).ok_or_else(|| Error::MissingObject {
        origin: demo.origin().to_owned(),
        index: waypoint.sample,
        object: context.reference.to_owned(),
    })?;
    for (i, name) in context.states.iter().enumerate() {
        let value = state_value(sample, name).ok_or_else(|| Error::MissingState {
            origin: demo.origin().to_owned(),
            index: waypoint.sample,
            state: name.clone(),
        })?;
        // The vocabulary was built from these same demonstrations.
        let index = context.vocabulary[i].iter().position(|v| *v == *value).unwrap_or(0);
        assignment[FIRST_STATE + i] = index as u16;
    }
    let next = waypoints.get(k + 1).unwrap_or(waypoint);
    let next_open = next_open_of(demo, waypoints, k);
    let phase = &phases[waypoint.phase];
    let points = &mut scratch.points;
    points.clear();
    for i in 0..positions {
        for j in 0..positions {
            for l in 0..positions {
                let offset = Vector3::new(i as f64, j as f64, l as f64) * spacing
                    - Vector3::repeat(side / 2.0);
                points.push(waypoint.position + offset);
            }
        }
    }
    phase.directions(points, &mut scratch.directions);
    // The gripper command of a grid point is the one of the nearest of the phase's waypoints
    // whose vicinity holds it: the grids of neighbouring waypoints overlap, and labelled by
    // their own waypoint, the few blocks around a release point (the one waypoint whose next
    // is open) were outvoted by the grids of the approach around them, so the skill never
    // opened there. A waypoint labels only points within one grid spacing of it, so that a
    // release does not open far from where the demonstrations did (labelling its whole
    // vicinity, 20 cm a side for the coarse network, opened the hand 15 cm from the pan).
    let reach = spacing + 1e-9;
    let open_near = |g: &Vector3<f64>| {
        waypoints
            .iter()
            .enumerate()
            .filter(|(_, w)| w.phase == waypoint.phase && (w.position - g).amax() <= reach)
            .min_by(|(_, a), (_, b)| {
                (a.position - g).norm_squared().total_cmp(&(b.position - g).norm_squared())
            })
            .map_or(next_open, |(j, _)| next_open_of(demo, waypoints, j))
    };
    for (g, direction) in points.iter().zip(&scratch.directions) {
        let Some(direction) = direction else { continue };
        let length = spacing.min((phase.goal - g).norm());
        let movement = bins.movement(&(direction * length));
        let relation = bins.relation(&(g - object));
        assignment[1..4].copy_from_slice(&relation);
        blocks.push(assignment, [movement[0], movement[1], movement[2], open_near(g)]);
    }
    // The ablation the authors tried: count the demonstrated move itself (from this waypoint
    // towards the next one of the phase, at most one spacing long) `demo_move_weight` times.
    if context.demo_move_weight > 0 && next.phase == waypoint.phase && k + 1 < waypoints.len() {
        let step = next.position - waypoint.position;
        let length = step.norm();
        if length > 1e-9 {
            let movement = bins.movement(&(step * (spacing.min(length) / length)));
            let relation = bins.relation(&(waypoint.position - object));
            assignment[1..4].copy_from_slice(&relation);
            for _ in 0..context.demo_move_weight {
                blocks.push(assignment, [movement[0], movement[1], movement[2], next_open]);
            }
        }
    }
    Ok(())
}

/// The gripper command the blocks of waypoint `k` learn: open (1) when the demonstration's
/// openness at the next waypoint (its last: its own) is at least [`OPEN_THRESHOLD`].
fn next_open_of(demo: &Demonstration, waypoints: &[Waypoint], k: usize) -> u16 {
    let next = waypoints.get(k + 1).unwrap_or(&waypoints[k]);
    u16::from(demo.samples[next.sample].openness >= OPEN_THRESHOLD)
}

/// Reusable buffers of [`add_waypoint_blocks`].
#[derive(Default)]
pub(crate) struct Scratch {
    assignment: Vec<u16>,
    points: Vec<Vector3<f64>>,
    directions: Vec<Option<Vector3<f64>>>,
}
