//! Rule grasp: when the gripper closes (its openness falls below 50), the food whose centre is
//! nearest the end-effector, if within the robot's `grasp_tolerance`, is attached: from then on it
//! moves rigidly with the end-effector, keeping the offset it had. Closing elsewhere grips nothing
//! ([`Event::ClosedOnNothing`]).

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
        .filter(|(_, o)| o.kind == Kind::Food)
        .map(|(i, o)| (i, (o.centre() - p).norm()))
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
