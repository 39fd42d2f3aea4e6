//! Rule press: when the end-effector comes down onto a button (its bottom within the button's
//! footprint and at least half the travel below the button's top), the button goes down and
//! toggles every stove it controls, once. It comes back up when the end-effector rises 5 mm above
//! its top or leaves its footprint; only then can it be pressed again.

use crate::event::Event;
use crate::object::{Kind, ObjectId};
use crate::shape::Shape;
use crate::world::World;

/// How far above the button's top the end-effector must rise to let it up.
const RELEASE_MARGIN: f64 = 0.005;

pub(crate) fn update(world: &mut World) {
    let p = world.ee.position;
    let bottom = p.z - world.robot.radius;
    for i in 0..world.objects.len() {
        let b = &world.objects[i];
        let Shape::Button { travel, .. } = b.shape else { continue };
        if b.kind != Kind::Button {
            continue;
        }
        let within = b.shape.footprint().contains(p.xy() - b.xy());
        let top = b.top();
        let id = ObjectId(i as u16);
        if !b.pressed && within && bottom <= top - travel / 2.0 {
            world.objects[i].pressed = true;
            world.events.push(Event::ButtonPressed { button: id });
            for k in 0..world.objects[i].controls.len() {
                let stove = world.objects[i].controls[k];
                let s = &mut world.objects[stove.index()];
                s.lit = !s.lit;
                let lit = s.lit;
                world.events.push(Event::StoveSwitched { stove, lit });
            }
        } else if b.pressed && (!within || bottom > top + RELEASE_MARGIN) {
            world.objects[i].pressed = false;
            world.events.push(Event::ButtonReleased { button: id });
        }
    }
}
