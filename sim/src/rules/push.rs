//! Rule push: the end-effector (a square gripper of half-side `radius` seen from above, spanning
//! `radius` below and above its point) and the object it holds push
//! the movable objects they touch — blocks, and containers by their rim — just far enough that
//! they no longer overlap: objects are not penetrated. A pushed object is stopped by fixed objects
//! (walls, stoves, buttons) and by other movable objects, and then it stops the pusher in turn.
//! What rests on a pushed object moves with it; a container pushed off its stove comes to rest on
//! the table (an [`Event::Displaced`]): an object can be knocked out of place.
//!
//! Food is not pushed: the open fingers pass around it, and it moves with its container.

use nalgebra::{Vector2, Vector3};

use crate::event::Event;
use crate::object::{Kind, Object, ObjectId, Support};
use crate::shape::{Footprint, Shape, direction};
use crate::world::World;

/// A body that pushes: a footprint on the table plane spanning a height interval.
#[derive(Debug, Clone, Copy)]
struct Pusher {
    xy: Vector2<f64>,
    footprint: Footprint,
    /// The radius of the circle around the footprint (what hits a container's rim).
    radius: f64,
    bottom: f64,
    top: f64,
}

/// The end-effector's outline on the table plane: the gripper seen from above, a square of side
/// 2 × radius aligned with the base frame. A flat face pushes an object straight along the push
/// as long as the object's centre lies within the face's width, as a person's push does; a disk
/// would deflect it sideways.
pub(crate) fn end_effector_footprint(radius: f64) -> Footprint {
    Footprint::Rect(Vector2::new(radius, radius))
}

pub(crate) fn resolve_contacts(world: &mut World) {
    let r = world.robot.radius;
    for i in 0..world.objects.len() {
        let o = &world.objects[i];
        if !matches!(o.kind, Kind::Block | Kind::Container) || o.support == Support::Gripper {
            continue;
        }
        let p = world.ee.position;
        let ee = Pusher {
            xy: p.xy(),
            footprint: end_effector_footprint(r),
            radius: r,
            bottom: p.z - r,
            top: p.z + r,
        };
        push_one(world, i, ee);
        if let Some(h) = world.ee.attached {
            if world.is_above_in_chain(ObjectId(i as u16), h) {
                continue;
            }
            let held = &world.objects[h.index()];
            let offset = world.ee.attached_offset;
            let radius = held.shape.bounding_radius();
            let pusher = Pusher {
                xy: world.ee.position.xy() + offset.xy(),
                footprint: Footprint::Circle(radius),
                radius,
                bottom: held.position.z,
                top: held.top(),
            };
            push_one(world, i, pusher);
        }
    }
}

/// Pushes object `i` out of `pusher`; when obstacles stop the object, the end-effector (which
/// carries the pusher) is moved back instead.
fn push_one(world: &mut World, i: usize, pusher: Pusher) {
    let Some(t) = contact(&world.objects[i], &pusher) else { return };
    let id = ObjectId(i as u16);
    world.translate_with_contents(id, Vector3::new(t.x, t.y, 0.0));
    // Obstacles stop the pushed object.
    let blocked = obstacle_separation(world, i);
    if blocked != Vector2::zeros() {
        world.translate_with_contents(id, Vector3::new(blocked.x, blocked.y, 0.0));
        // The object could not make way: the pusher stops against it.
        if let Some(t2) = contact(&world.objects[i], &pusher) {
            // Backing off never takes the arm past its reach or into the table.
            let backed = world.ee.position - Vector3::new(t2.x, t2.y, 0.0);
            world.ee.position =
                crate::rules::reach::clip_to_workspace(backed, &world.robot, world.table.top);
        }
    }
    resettle(world, id);
}

/// The translation that takes object `o` out of the pusher, or `None` without contact.
fn contact(o: &Object, pusher: &Pusher) -> Option<Vector2<f64>> {
    if !o.overlaps_height(pusher.bottom, pusher.top) {
        return None;
    }
    match o.shape {
        Shape::Container { radius, wall, .. } => {
            let inner = radius - wall;
            let d = pusher.xy - o.xy();
            let dist = d.norm();
            if dist >= radius + pusher.radius || dist <= inner - pusher.radius {
                return None;
            }
            Some(if dist > (radius + inner) / 2.0 {
                // Hit from outside: the container moves away.
                -direction(d) * (radius + pusher.radius - dist)
            } else {
                // Hit from inside: the rim is dragged along.
                direction(d) * (dist - (inner - pusher.radius))
            })
        }
        _ => o.shape.footprint().separation(o.xy(), &pusher.footprint, pusher.xy),
    }
}

/// The translation that takes object `i` out of every obstacle it now overlaps: fixed objects and
/// other blocks and containers (not what it carries nor what carries it).
fn obstacle_separation(world: &World, i: usize) -> Vector2<f64> {
    let o = &world.objects[i];
    let id = ObjectId(i as u16);
    let fp = o.shape.footprint();
    let mut total = Vector2::zeros();
    for (j, k) in world.objects.iter().enumerate() {
        if j == i
            || matches!(k.kind, Kind::Food)
            || k.support == Support::Gripper
            || world.is_above_in_chain(ObjectId(j as u16), id)
            || world.is_above_in_chain(id, ObjectId(j as u16))
            || !k.overlaps_height(o.position.z, o.top())
        {
            continue;
        }
        if let Some(sep) = fp.separation(o.xy() + total, &k.shape.footprint(), k.xy()) {
            total += sep;
        }
    }
    total
}

/// After a push: if the object's support no longer holds it, it comes to rest on what is under it.
fn resettle(world: &mut World, id: ObjectId) {
    let o = &world.objects[id.index()];
    let still = match o.support {
        Support::Object(s) => {
            let base = &world.objects[s.index()];
            base.shape.supports_at(o.xy() - base.xy())
        }
        _ => true,
    };
    let from = o.support;
    if still {
        return;
    }
    let xy = o.xy();
    let to = world.settle_at(id, xy);
    if to != from {
        world.events.push(Event::Displaced { object: id, from, to });
    }
}
