//! Rule heat: food in a container that stands on a lit stove warms one level (cold -> warm ->
//! hot) after being heated for the scene's `warm_after` (then `hot_after`) seconds; food not so
//! heated cools one level after `cool_after` seconds. A change between heated and unheated
//! restarts the clock.

use crate::event::Event;
use crate::object::{Kind, ObjectId, Support, Temperature};
use crate::world::World;

pub(crate) fn update(world: &mut World) {
    let dt = world.time_step;
    let heat = world.heat;
    for i in 0..world.objects.len() {
        let Some(level) = world.objects[i].temperature else { continue };
        let heated = match world.objects[i].support {
            Support::Object(c) if world.objects[c.index()].kind == Kind::Container => {
                match world.objects[c.index()].support {
                    Support::Object(s) => {
                        let stove = &world.objects[s.index()];
                        stove.kind == Kind::Stove && stove.lit
                    }
                    _ => false,
                }
            }
            _ => false,
        };
        let o = &mut world.objects[i];
        if o.heating != heated {
            o.heating = heated;
            o.heat_clock = 0.0;
        }
        let (next, after) = match (heated, level) {
            (true, Temperature::Cold) => (Temperature::Warm, heat.warm_after),
            (true, Temperature::Warm) => (Temperature::Hot, heat.hot_after),
            (false, Temperature::Warm | Temperature::Hot) => (level.cooler(), heat.cool_after),
            _ => {
                o.heat_clock = 0.0;
                continue;
            }
        };
        debug_assert!(next == level.warmer() || next == level.cooler());
        o.heat_clock += dt;
        // Compare with a half-step slack so that `after` is reached on the step it is due.
        if o.heat_clock >= after - dt / 2.0 {
            o.temperature = Some(next);
            o.heat_clock = 0.0;
            world.events.push(Event::TemperatureChanged {
                object: ObjectId(i as u16),
                from: level,
                to: next,
            });
        }
    }
}
