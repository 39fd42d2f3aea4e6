//! Rule reach: the end-effector moves by the commanded displacement, clipped to the speed limit
//! (|Δ| ≤ speed × dt) and to the arm's reach (within `reach` of the shoulder, the paper's
//! failures came from such limits); it cannot pass through the table or fixed objects (walls,
//! stoves, buttons): it comes to rest on what it moves down onto and slides along what it moves
//! into sideways. A held object is kept out of them in the same way.

use nalgebra::{Vector2, Vector3};

use crate::object::{Kind, Object};
use crate::shape::{Footprint, Shape};
use crate::world::World;

pub(crate) fn move_end_effector(world: &mut World, displacement: Vector3<f64>) {
    let robot = world.robot;
    let d =
        if displacement.iter().all(|v| v.is_finite()) { displacement } else { Vector3::zeros() };
    let max = robot.speed_limit * world.time_step;
    let norm = d.norm();
    let d = if norm > max { d * (max / norm) } else { d };
    let old = world.ee.position;
    let mut p = clip_to_reach(old + d, &robot);

    let held = world.ee.attached;
    let offset = world.ee.attached_offset;
    let r = robot.radius;
    // Vertical: rest on the surfaces the end-effector (or the held object) was above.
    let ee_floor = floor_under(&world.objects, p.xy(), old.z - r, held.map(|h| h.index()));
    p.z = p.z.max(ee_floor.max(world.table.top) + r);
    if let Some(h) = held {
        let object = &world.objects[h.index()];
        let floor =
            floor_under(&world.objects, p.xy() + offset.xy(), old.z + offset.z, Some(h.index()));
        p.z = p.z.max(floor.max(world.table.top) - offset.z);
        // Sideways: the held object slides along fixed objects.
        let fp = Footprint::Circle(object.shape.bounding_radius());
        let bottom = p.z + offset.z;
        let top = bottom + object.shape.height();
        p += slide_out(&world.objects, fp, p.xy() + offset.xy(), bottom, top, Some(h.index()));
    }
    // Sideways: the end-effector slides along fixed objects.
    p += slide_out(
        &world.objects,
        crate::rules::push::end_effector_footprint(r),
        p.xy(),
        p.z - r,
        p.z + r,
        None,
    );
    world.ee.position = clip_to_workspace(p, &robot, world.table.top);
}

/// `p` pulled back onto the reach sphere around the shoulder when beyond it.
pub(crate) fn clip_to_reach(p: Vector3<f64>, robot: &crate::scene::Arm) -> Vector3<f64> {
    let shoulder = Vector3::from(robot.shoulder);
    let arm = p - shoulder;
    let length = arm.norm();
    if length > robot.reach { shoulder + arm * (robot.reach / length) } else { p }
}

/// The point nearest `p` where the end-effector can be: within `reach` of the shoulder and its
/// centre at least `radius` above the table top.
///
/// This is the exact projection onto the intersection of the reach ball and the half-space over
/// the table. Clipping to the ball and then raising onto the table (the two one at a time) can
/// leave the point outside the ball: near the table at the edge of the reach, raising moves it
/// away from a shoulder that is lower than the point, or along the sphere's surface outwards.
pub(crate) fn clip_to_workspace(
    p: Vector3<f64>,
    robot: &crate::scene::Arm,
    table_top: f64,
) -> Vector3<f64> {
    let floor = table_top + robot.radius;
    let shoulder = Vector3::from(robot.shoulder);
    let inside_ball = |q: Vector3<f64>| (q - shoulder).norm() <= robot.reach;
    if p.z >= floor && inside_ball(p) {
        return p;
    }
    // The ball's projection is the answer when it lies over the table, the plane's when it lies
    // within reach; otherwise the answer is on the circle where the sphere meets the plane.
    let on_ball = clip_to_reach(p, robot);
    if on_ball.z >= floor {
        return on_ball;
    }
    let on_plane = Vector3::new(p.x, p.y, floor);
    if inside_ball(on_plane) {
        return on_plane;
    }
    let height = floor - shoulder.z;
    // Scenes put the table within reach below the shoulder; a circle of radius 0 otherwise.
    let circle = (robot.reach * robot.reach - height * height).max(0.0).sqrt();
    let across = p.xy() - shoulder.xy();
    let direction = if across.norm() > 0.0 { across / across.norm() } else { Vector2::x() };
    // A hair inside the circle, so that rounding never leaves the point beyond the reach.
    let xy = shoulder.xy() + direction * circle * (1.0 - 1e-12);
    Vector3::new(xy.x, xy.y, floor)
}

/// The highest surface under `xy` at or below `bottom` (the height the moving body's bottom was
/// at): the tops of fixed objects and blocks, a container's floor within its rim or its rim top
/// over the rim. Food is no floor: open fingers pass around it. `NEG_INFINITY` when none.
pub(crate) fn floor_under(
    objects: &[Object],
    xy: Vector2<f64>,
    bottom: f64,
    except: Option<usize>,
) -> f64 {
    let mut floor = f64::NEG_INFINITY;
    for (i, o) in objects.iter().enumerate() {
        if Some(i) == except
            || matches!(o.kind, Kind::Food)
            || o.support == crate::object::Support::Gripper
        {
            continue;
        }
        let local = xy - o.xy();
        let surface = match o.shape {
            Shape::Container { radius, wall, .. } => {
                let d = local.norm();
                if d <= radius - wall {
                    o.position.z + o.shape.support_height()
                } else if d <= radius {
                    o.top()
                } else {
                    continue;
                }
            }
            Shape::Button { travel, .. } => {
                if !o.shape.footprint().contains(local) {
                    continue;
                }
                o.top() - travel
            }
            _ => {
                if !o.shape.footprint().contains(local) {
                    continue;
                }
                o.top()
            }
        };
        // Only surfaces the body was above: what it meets sideways is a push, not a floor.
        if surface <= bottom + 1e-6 {
            floor = floor.max(surface);
        }
    }
    floor
}

/// The translation that takes a body of footprint `fp` at `xy`, spanning heights
/// [`bottom`, `top`], out of the fixed objects it overlaps.
fn slide_out(
    objects: &[Object],
    fp: Footprint,
    xy: Vector2<f64>,
    bottom: f64,
    top: f64,
    except: Option<usize>,
) -> Vector3<f64> {
    let mut total = Vector2::zeros();
    for (i, o) in objects.iter().enumerate() {
        let overlaps = bottom < o.solid_top() - 1e-9 && top > o.position.z + 1e-9;
        if Some(i) == except || !o.kind.is_fixed() || !overlaps {
            continue;
        }
        if let Some(sep) = fp.separation(xy + total, &o.shape.footprint(), o.xy()) {
            total += sep;
        }
    }
    Vector3::new(total.x, total.y, 0.0)
}

#[cfg(test)]
mod tests {
    use nalgebra::Vector3;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::clip_to_workspace;
    use crate::scene::Arm;

    /// The clipped point is feasible, feasible points stay put, and no feasible point drawn at
    /// random is nearer the commanded one (the projection is exact, not one clip after another).
    #[test]
    fn the_workspace_projection_is_feasible_and_nearest() {
        let robot = Arm::default();
        let shoulder = Vector3::from(robot.shoulder);
        let feasible = |q: Vector3<f64>| {
            (q - shoulder).norm() <= robot.reach + 1e-12 && q.z >= robot.radius - 1e-12
        };
        let mut rng = ChaCha8Rng::seed_from_u64(15);
        let draw = |rng: &mut ChaCha8Rng| {
            Vector3::new(
                rng.random_range(-1.2..1.4),
                rng.random_range(-1.4..1.2),
                rng.random_range(-0.4..1.4),
            )
        };
        for _ in 0..2000 {
            let p = draw(&mut rng);
            let q = clip_to_workspace(p, &robot, 0.0);
            assert!(feasible(q), "{p:?} -> {q:?}");
            if feasible(p) {
                assert_eq!(p, q);
            }
            for _ in 0..50 {
                let other = draw(&mut rng);
                if feasible(other) {
                    assert!(
                        (p - q).norm() <= (p - other).norm() + 1e-9,
                        "{p:?} -> {q:?}, {other:?}"
                    );
                }
            }
        }
    }
}
