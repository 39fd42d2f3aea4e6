//! The rim guard: a reflex under every skill movement that keeps the end-effector (and what it
//! holds) from running into a container's outer wall.
//!
//! The skills were demonstrated approaching from above, so their networks know nothing of a
//! dish's rim standing beside the end-effector: after a shove that leaves the end-effector low
//! beside a container, the inferred movement heads straight for the reference object and drags
//! the container off its stove, which no action of a kitchen-like domain undoes. The guard looks
//! one step ahead at the observed containers: a movement that would bring the end-effector's
//! footprint (or the held object's) into contact with a container's outer wall at rim height is
//! replaced, from above the rim, by the same movement without its descent (it passes over), and
//! from beside the rim, by a lift of the same length (it climbs first). Contact from inside a
//! container (food lowered into it) is left alone: the container follows the food by millimetres.

use nalgebra::Vector3;

use crate::body::{Body, moving_bodies};
use crate::snapshot::{ShapeKind, Snapshot};

/// Clearance kept from a rim, metres (above the motion capture's noise).
const MARGIN: f64 = 0.005;

/// The movement to command instead of `displacement`, or `None` when it is clear of every rim.
/// `target` is the skill's reference object (a wall it lies against is not guarded), `radius` the
/// end-effector's (the scene's robot radius), `max_step` the longest movement the
/// arm makes in one step (speed limit × time step): the movement is looked at as the arm will
/// make it, so that no step jumps across a rim unseen.
pub(crate) fn keep_clear_of_rims(
    snapshot: &Snapshot,
    radius: f64,
    max_step: f64,
    target: Vector3<f64>,
    displacement: Vector3<f64>,
) -> Option<Vector3<f64>> {
    let bodies = moving_bodies(snapshot, radius);
    let held = snapshot.held.as_deref();
    let norm = displacement.norm();
    let mut d = if norm > max_step { displacement * (max_step / norm) } else { displacement };
    let mut changed = false;
    for (name, c) in &snapshot.objects {
        if c.kind != ShapeKind::Container || Some(name.as_str()) == held {
            continue;
        }
        // The skill's reference object lies against this wall (food knocked against a rim): the
        // end-effector must go there, so the wall is not guarded.
        let target_distance =
            ((target.x - c.position.x).powi(2) + (target.y - c.position.y).powi(2)).sqrt();
        if target_distance > 0.8 * c.inner_radius && target_distance < c.radius + 3.0 * radius {
            continue;
        }
        let rim_top = c.position.z + c.height;
        let axis_distance =
            |b: &Body| ((b.xy[0] - c.position.x).powi(2) + (b.xy[1] - c.position.y).powi(2)).sqrt();
        let at_rim_height = |b: &Body| b.bottom < rim_top + MARGIN && b.top > c.position.z;
        // Outside contact: the body's footprint reaches the outer wall from the outer half of
        // the rim band, at a height the wall spans.
        let outside_contact = |b: &Body| {
            let dist = axis_distance(b);
            dist < c.radius + b.radius + MARGIN
                && dist > (c.radius + c.inner_radius) / 2.0
                && at_rim_height(b)
        };
        // Inside contact while heading out: the body would drag the rim along.
        let dragging = |b: &Body, next: &Body| {
            let dist = axis_distance(next);
            dist <= (c.radius + c.inner_radius) / 2.0
                && dist > c.inner_radius - b.radius - MARGIN
                && dist > axis_distance(b)
                && at_rim_height(next)
        };
        for b in bodies.iter().flatten() {
            let next = b.moved(&d);
            if dragging(b, &next) {
                changed = true;
                d = Vector3::new(0.0, 0.0, d.norm().max(1e-3));
                continue;
            }
            if !outside_contact(&next) {
                continue;
            }
            changed = true;
            let over = b.bottom >= rim_top + MARGIN;
            let mut passing = d;
            passing.z = d.z.max(rim_top + MARGIN - b.bottom);
            d = if over && !outside_contact(&b.moved(&passing)) {
                passing
            } else {
                Vector3::new(0.0, 0.0, d.norm().max(1e-3))
            };
        }
    }
    changed.then_some(d)
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;
    use crate::snapshot::ObjectView;

    /// The food in the dish's centre, the usual reference.
    const CENTRE: Vector3<f64> = Vector3::new(0.65, 0.30, 0.014);

    fn dish_world(ee: [f64; 3]) -> Snapshot {
        let dish = ObjectView {
            kind: ShapeKind::Container,
            position: Vector3::new(0.65, 0.30, 0.01),
            radius: 0.085,
            inner_radius: 0.077,
            height: 0.025,
            size: [0.17, 0.17, 0.025],
            attributes: BTreeMap::new(),
            handle: None,
        };
        Snapshot {
            time: 0.0,
            end_effector: Vector3::from(ee),
            openness: 100.0,
            held: None,
            held_known: true,
            objects: [("dish".to_string(), dish)].into(),
        }
    }

    #[test]
    fn a_low_approach_from_beside_the_rim_climbs_first() {
        // Low beside the dish's outer wall, heading for its centre.
        let world = dish_world([0.65, 0.40, 0.02]);
        let d = Vector3::new(0.0, -0.01, 0.0);
        let lifted = keep_clear_of_rims(&world, 0.015, 0.01, CENTRE, d).expect("guarded");
        assert_eq!(lifted, Vector3::new(0.0, 0.0, 0.01));
    }

    #[test]
    fn a_descent_over_the_rim_passes_over_it() {
        let world = dish_world([0.65, 0.40, 0.06]);
        let d = Vector3::new(0.0, -0.006, -0.006);
        let passing = keep_clear_of_rims(&world, 0.015, 0.01, CENTRE, d).expect("guarded");
        assert_eq!(passing.y, -0.006);
        assert!(passing.z > -0.006, "{passing:?}");
    }

    #[test]
    fn movements_clear_of_rims_and_inside_the_dish_are_left_alone() {
        let above = dish_world([0.65, 0.40, 0.20]);
        assert_eq!(
            keep_clear_of_rims(&above, 0.015, 0.01, CENTRE, Vector3::new(0.0, -0.01, -0.01)),
            None
        );
        let inside = dish_world([0.65, 0.31, 0.03]);
        assert_eq!(
            keep_clear_of_rims(&inside, 0.015, 0.01, CENTRE, Vector3::new(0.0, 0.01, 0.0)),
            None
        );
    }

    #[test]
    fn heading_out_of_the_dish_at_rim_height_climbs_first() {
        let inside = dish_world([0.65, 0.35, 0.03]);
        let d = Vector3::new(0.0, 0.01, 0.0);
        assert_eq!(
            keep_clear_of_rims(&inside, 0.015, 0.01, CENTRE, d),
            Some(Vector3::new(0.0, 0.0, 0.01))
        );
        // Heading back in is left alone.
        assert_eq!(keep_clear_of_rims(&inside, 0.015, 0.01, CENTRE, -d), None);
    }

    #[test]
    fn food_lying_against_the_rim_can_be_reached() {
        let world = dish_world([0.65, 0.40, 0.02]);
        let against = Vector3::new(0.65, 0.39, 0.0);
        assert_eq!(
            keep_clear_of_rims(&world, 0.015, 0.01, against, Vector3::new(0.0, -0.01, 0.0)),
            None
        );
    }
}
