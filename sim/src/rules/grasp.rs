//! Rule grasp: when the gripper closes (its openness falls below 50), the nearest graspable point
//! within the robot's `grasp_tolerance` of the end-effector is taken: a food's centre, or a
//! container's handle ([`crate::shape::Shape::handle`]). The object is attached: from then on it moves
//! rigidly with the end-effector, keeping the offset it had, and what rests in it moves along.
//! Closing elsewhere grips nothing ([`Event::ClosedOnNothing`]).

use crate::event::Event;
use crate::object::{Kind, ObjectId, Support};
use crate::world::World;

pub(crate) fn close(world: &mut World) {
    if world.ee.attached.is_some() {
        return;
    }
    let p = world.ee.position;
    let tolerance = world.robot.grasp_tolerance;
    let nearest = world
        .objects
        .iter()
        .enumerate()
        .filter_map(|(i, o)| match o.kind {
            Kind::Food => Some((i, (o.centre() - p).norm())),
            Kind::Container => o.handle().map(|h| (i, (h - p).norm())),
            _ => None,
        })
        .filter(|(_, d)| *d <= tolerance)
        .min_by(|a, b| a.1.total_cmp(&b.1));
    match nearest {
        Some((i, _)) => {
            let id = ObjectId(i as u16);
            world.ee.attached = Some(id);
            world.ee.attached_offset = world.objects[i].position - p;
            world.objects[i].support = Support::Gripper;
            world.events.push(Event::Attached { object: id });
        }
        None => world.events.push(Event::ClosedOnNothing),
    }
}
