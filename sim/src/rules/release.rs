//! Rule release: when the gripper opens (its openness reaches 50), the held object is let go and
//! comes to rest at once on what is under its centre: in a container when it lies within the
//! container's rim, on a stove or block top, else on the table.

use crate::event::Event;
use crate::world::World;

pub(crate) fn open(world: &mut World) {
    let Some(id) = world.ee.attached.take() else { return };
    let xy = world.objects[id.index()].xy();
    let onto = world.settle_at(id, xy);
    world.events.push(Event::Released { object: id, onto });
}
