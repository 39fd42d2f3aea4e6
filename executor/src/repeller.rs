//! Repellers: containers that are not where the skill is going bend its movement away from
//! their walls, smoothly, before the end-effector (or what it holds) touches them. The paper's
//! section 5 names obstacle avoidance as future work; issue 11 asks for it so that the rim guard
//! (`guard.rs`, a reflex that replaces a movement at the moment of contact) is needed rarely.
//!
//! The modulation is the one of dynamical-system obstacle avoidance (Khansari-Zadeh and Billard
//! 2012), on one wall at a time: within [`INFLUENCE`] of a wall, the part of the movement that
//! heads into it shrinks linearly with the distance, to nothing at [`MARGIN`], and what was
//! taken off a movement heading into the side of a wall is given back upwards, so that the
//! hand climbs over the rim instead of stopping at it (a wall is lower than its reach above
//! the table). The part along the wall, and any movement away from it, is untouched. A wall the
//! skill's reference point lies against (a croissant knocked against a rim, a handle just
//! outside it) and the carried container repel nothing; the container the reference lies in
//! (food lowered into a pan, taken from a dish) repels a hand beside its wall, not one coming
//! down over its rim; no wall repels from inside its container.

use nalgebra::Vector3;

use crate::body::{Body, moving_bodies};
use crate::snapshot::{ObjectView, ShapeKind, Snapshot};

/// Distance from a wall at which repulsion starts, metres.
const INFLUENCE: f64 = 0.04;

/// Distance at which the movement into a wall is removed entirely, metres (above the motion
/// capture's noise).
const MARGIN: f64 = 0.005;

/// `displacement` bent away from the walls of the containers in `snapshot`. `radius` is the
/// end-effector's, `reference` the skill's reference point.
pub(crate) fn repel(
    snapshot: &Snapshot,
    radius: f64,
    reference: Vector3<f64>,
    displacement: Vector3<f64>,
) -> Vector3<f64> {
    let bodies = moving_bodies(snapshot, radius);
    let held = snapshot.held.as_deref();
    let mut d = displacement;
    for (name, c) in &snapshot.objects {
        if c.kind != ShapeKind::Container || Some(name.as_str()) == held {
            continue;
        }
        let goal = Goal::of(c, reference, radius);
        if goal == Goal::AgainstWall {
            continue;
        }
        for body in bodies.iter().flatten() {
            match wall_distance(c, body) {
                // Coming down into the container the skill goes to is the way in.
                Some((_, normal)) if goal == Goal::Inside && normal.z > 1e-9 => {}
                Some((distance, normal)) => d = modulate(d, distance, normal),
                None => {}
            }
        }
    }
    d
}

/// Where the skill's reference point lies relative to a container.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Goal {
    /// Well within it.
    Inside,
    /// Against its wall, inside or out (the rim guard's test): the hand must get there.
    AgainstWall,
    /// Elsewhere.
    Elsewhere,
}

impl Goal {
    fn of(c: &ObjectView, reference: Vector3<f64>, radius: f64) -> Self {
        let axis =
            ((reference.x - c.position.x).powi(2) + (reference.y - c.position.y).powi(2)).sqrt();
        if axis <= 0.8 * c.inner_radius {
            Self::Inside
        } else if axis < c.radius + 3.0 * radius {
            Self::AgainstWall
        } else {
            Self::Elsewhere
        }
    }
}

/// The gap between `body` and the outside of `c`'s wall and the wall's outward normal there;
/// `None` from inside the container or beyond [`INFLUENCE`].
fn wall_distance(c: &ObjectView, body: &Body) -> Option<(f64, Vector3<f64>)> {
    let (dx, dy) = (body.xy[0] - c.position.x, body.xy[1] - c.position.y);
    let axis = (dx * dx + dy * dy).sqrt();
    if axis + body.radius < c.inner_radius || axis < 1e-9 {
        return None;
    }
    let outward = Vector3::new(dx / axis, dy / axis, 0.0);
    let rim_top = c.position.z + c.height;
    let horizontal = axis - body.radius - c.radius;
    let vertical = body.bottom - rim_top;
    let (distance, normal) = if vertical <= 0.0 {
        (horizontal, outward)
    } else if horizontal <= 0.0 {
        (vertical, Vector3::z())
    } else {
        let gap = (horizontal * horizontal + vertical * vertical).sqrt();
        (gap, (outward * horizontal + Vector3::z() * vertical) / gap)
    };
    (distance < INFLUENCE).then_some((distance.max(0.0), normal))
}

/// `d` with its part into the wall (against `normal`) scaled down by the distance, the removed
/// part of a side approach given back upwards.
fn modulate(d: Vector3<f64>, distance: f64, normal: Vector3<f64>) -> Vector3<f64> {
    let into = d.dot(&normal);
    if into >= 0.0 {
        return d;
    }
    let keep = ((distance - MARGIN) / (INFLUENCE - MARGIN)).clamp(0.0, 1.0);
    let removed = (1.0 - keep) * into;
    let mut out = d - normal * removed;
    // A side approach: climb by what was removed (the rim is below the hand's reach).
    if normal.z < 0.5 {
        out.z += removed.abs() * (1.0 - normal.z);
    }
    out
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;

    fn pan() -> ObjectView {
        ObjectView {
            kind: ShapeKind::Container,
            position: Vector3::new(0.65, -0.30, 0.01),
            radius: 0.095,
            inner_radius: 0.087,
            height: 0.05,
            size: [0.19, 0.19, 0.05],
            attributes: BTreeMap::new(),
            handle: None,
        }
    }

    fn world(ee: Vector3<f64>) -> Snapshot {
        let mut s = Snapshot::empty();
        s.end_effector = ee;
        s.objects.insert("pan".into(), pan());
        s
    }

    const RADIUS: f64 = 0.02;
    const ELSEWHERE: Vector3<f64> = Vector3::new(0.3, 0.3, 0.0);

    #[test]
    fn far_from_a_wall_nothing_changes() {
        let d = Vector3::new(0.01, 0.0, -0.002);
        let ee = Vector3::new(0.40, -0.30, 0.04);
        assert_eq!(repel(&world(ee), RADIUS, ELSEWHERE, d), d);
    }

    #[test]
    fn a_movement_into_the_side_of_a_wall_slows_and_climbs_and_stops_entering_at_the_margin() {
        let d = Vector3::new(0.01, 0.0, 0.0);
        // 2 cm from the wall, at rim height: part of the approach is taken off and given back up.
        let ee = Vector3::new(0.65 - 0.095 - RADIUS - 0.02, -0.30, 0.04);
        let out = repel(&world(ee), RADIUS, ELSEWHERE, d);
        assert!(out.x > 0.0 && out.x < d.x, "{out}");
        assert!(out.z > 0.0, "{out}");
        // At the margin nothing heads into the wall any more.
        let ee = Vector3::new(0.65 - 0.095 - RADIUS - MARGIN, -0.30, 0.04);
        let out = repel(&world(ee), RADIUS, ELSEWHERE, d);
        assert!(out.x.abs() < 1e-12 && out.z > 0.0, "{out}");
        // Moving away or along the wall is untouched.
        let away = Vector3::new(-0.01, 0.003, 0.0);
        assert_eq!(repel(&world(ee), RADIUS, ELSEWHERE, away), away);
    }

    #[test]
    fn over_the_rim_the_descent_stops_and_inside_or_towards_the_reference_nothing_repels() {
        // Just above the rim band, coming down: the descent is removed, the rest kept.
        let ee = Vector3::new(0.65 - 0.091, -0.30, 0.06 + RADIUS + 0.004);
        let out = repel(&world(ee), RADIUS, ELSEWHERE, Vector3::new(0.002, 0.0, -0.01));
        assert!(out.z.abs() < 1e-12 && (out.x - 0.002).abs() < 1e-12, "{out}");
        // Inside the pan (food lowered into it): no repulsion.
        let inside = Vector3::new(0.65, -0.30, 0.04);
        let d = Vector3::new(0.0, 0.0, -0.01);
        assert_eq!(repel(&world(inside), RADIUS, ELSEWHERE, d), d);
        // Going into the pan: beside its wall the hand is repelled, over its rim it comes down.
        let centre = Vector3::new(0.65, -0.30, 0.02);
        let side = Vector3::new(0.65 - 0.095 - RADIUS - 0.01, -0.30, 0.04);
        let d = Vector3::new(0.01, 0.0, 0.0);
        assert!(repel(&world(side), RADIUS, centre, d).x < d.x);
        let over = Vector3::new(0.65 - 0.091, -0.30, 0.06 + RADIUS + 0.004);
        let down = Vector3::new(0.002, 0.0, -0.01);
        assert_eq!(repel(&world(over), RADIUS, centre, down), down);
        // The reference lies against the wall (the pan's handle): the wall does not repel.
        let handle = Vector3::new(0.65 - 0.125, -0.30, 0.06);
        let ee = Vector3::new(0.65 - 0.095 - RADIUS - 0.01, -0.30, 0.04);
        let d = Vector3::new(0.01, 0.0, 0.0);
        assert_eq!(repel(&world(ee), RADIUS, handle, d), d);
    }
}
