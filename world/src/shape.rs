//! The geometry of an object: its shape, its footprint on the table plane and the overlap of two
//! footprints.
//!
//! Objects stand upright and are never rotated (the paper's objects only slide and are lifted), so
//! a box is axis-aligned in the robot base frame and every footprint is a circle or an
//! axis-aligned rectangle.

use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// An object's shape. Every length is in metres; the object's position is the centre of its
/// base (the bottom face), so it stands on whatever supports it at that height.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Shape {
    /// An upright cylinder: a stove's plate, the maze cylinder, a cake.
    Cylinder {
        /// Radius, metres.
        radius: f64,
        /// Height, metres.
        height: f64,
    },
    /// An axis-aligned box of full extents `size` = [x, y, z]: a croissant, a wall.
    Box {
        /// Size along x, y, z, metres.
        size: [f64; 3],
    },
    /// A disk container with a rim (dish, pan): outer `radius`, rim `height` above its base, rim
    /// `wall` thickness. What lies within `radius - wall` of its axis is inside it.
    Container {
        /// Radius, metres.
        radius: f64,
        /// Height, metres.
        height: f64,
        /// Wall thickness, metres.
        wall: f64,
    },
    /// A push button: a cylinder of `radius` and `height` whose top sinks by `travel` when pressed.
    Button {
        /// Radius, metres.
        radius: f64,
        /// Height, metres.
        height: f64,
        /// How far it goes down when pressed, metres.
        travel: f64,
    },
}

/// The outline of a shape on the table plane, relative to the object's position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Footprint {
    /// A disk of this radius.
    Circle(f64),
    /// An axis-aligned rectangle of these half extents.
    Rect(Vector2<f64>),
}

/// How thick the floor of a container is: contents rest this far above its base.
pub const CONTAINER_FLOOR: f64 = 0.004;

/// How far a container's handle sticks out beyond its rim, metres. The handle points towards the
/// robot (−x) at rim height, so that a gripper closing on it stays clear of the wall (by this
/// less the gripper's radius) and the rim guard lets it come down beside the container.
pub const HANDLE_REACH: f64 = 0.03;

impl Shape {
    /// The height of the top above the base.
    pub fn height(&self) -> f64 {
        match *self {
            Shape::Cylinder { height, .. }
            | Shape::Container { height, .. }
            | Shape::Button { height, .. } => height,
            Shape::Box { size } => size[2],
        }
    }

    /// The outline on the table plane.
    pub fn footprint(&self) -> Footprint {
        match *self {
            Shape::Cylinder { radius, .. }
            | Shape::Container { radius, .. }
            | Shape::Button { radius, .. } => Footprint::Circle(radius),
            Shape::Box { size } => Footprint::Rect(Vector2::new(size[0] / 2.0, size[1] / 2.0)),
        }
    }

    /// The radius of the smallest circle around the footprint (used when a held object touches
    /// something: the gripper may hold it at any yaw).
    pub fn bounding_radius(&self) -> f64 {
        match self.footprint() {
            Footprint::Circle(r) => r,
            Footprint::Rect(h) => h.norm(),
        }
    }

    /// The height above the base at which contents rest: a container's floor, else the top.
    pub fn support_height(&self) -> f64 {
        match *self {
            Shape::Container { .. } => CONTAINER_FLOOR,
            _ => self.height(),
        }
    }

    /// Where a gripper takes the object by its handle, relative to the object's position: a
    /// container's handle, [`HANDLE_REACH`] beyond its rim towards the robot, at rim height.
    /// Other shapes have none.
    pub fn handle(&self) -> Option<Vector3<f64>> {
        match *self {
            Shape::Container { radius, height, .. } => {
                Some(Vector3::new(-(radius + HANDLE_REACH), 0.0, height))
            }
            _ => None,
        }
    }

    /// Whether the point `xy` (relative to the object's position) lies where this shape supports
    /// what is put on it: within a container's rim, on a cylinder's or box's top.
    pub fn supports_at(&self, xy: Vector2<f64>) -> bool {
        match *self {
            Shape::Container { radius, wall, .. } => xy.norm() <= radius - wall,
            _ => self.footprint().contains(xy),
        }
    }

    /// The first impossible value in the shape (a non-positive or non-finite length, a rim
    /// thicker than the radius, a travel deeper than the button), described.
    pub fn invalid_reason(&self) -> Option<String> {
        let lengths: Vec<(&str, f64)> = match *self {
            Shape::Cylinder { radius, height } => vec![("radius", radius), ("height", height)],
            Shape::Box { size } => {
                vec![("size x", size[0]), ("size y", size[1]), ("size z", size[2])]
            }
            Shape::Container { radius, height, wall } => {
                vec![("radius", radius), ("height", height), ("wall", wall)]
            }
            Shape::Button { radius, height, travel } => {
                vec![("radius", radius), ("height", height), ("travel", travel)]
            }
        };
        for (what, value) in lengths {
            if !value.is_finite() || value <= 0.0 {
                return Some(format!("{what} must be a positive length in metres, not {value}"));
            }
        }
        match *self {
            Shape::Container { radius, wall, .. } if wall >= radius => {
                Some(format!("rim wall {wall} m is not thinner than the radius {radius} m"))
            }
            Shape::Container { height, .. } if height <= CONTAINER_FLOOR => {
                Some(format!("rim height {height} m is not above the floor ({CONTAINER_FLOOR} m)"))
            }
            Shape::Button { height, travel, .. } if travel >= height => {
                Some(format!("travel {travel} m is not less than the height {height} m"))
            }
            _ => None,
        }
    }
}

impl Footprint {
    /// Whether the point `xy` (relative to the footprint's centre) lies within it.
    pub fn contains(&self, xy: Vector2<f64>) -> bool {
        match *self {
            Footprint::Circle(r) => xy.norm() <= r,
            Footprint::Rect(h) => xy.x.abs() <= h.x && xy.y.abs() <= h.y,
        }
    }

    /// The shortest translation that moves footprint `self` (centred at `a`) out of footprint
    /// `other` (centred at `b`), or `None` when they do not overlap. Touching is not overlapping.
    pub fn separation(
        &self,
        a: Vector2<f64>,
        other: &Footprint,
        b: Vector2<f64>,
    ) -> Option<Vector2<f64>> {
        let d = a - b;
        match (*self, *other) {
            (Footprint::Circle(ra), Footprint::Circle(rb)) => {
                let dist = d.norm();
                let depth = ra + rb - dist;
                (depth > 0.0).then(|| direction(d) * depth)
            }
            (Footprint::Circle(r), Footprint::Rect(h)) => circle_out_of_rect(d, r, h),
            (Footprint::Rect(h), Footprint::Circle(r)) => circle_out_of_rect(-d, r, h).map(|v| -v),
            (Footprint::Rect(ha), Footprint::Rect(hb)) => {
                let px = ha.x + hb.x - d.x.abs();
                let py = ha.y + hb.y - d.y.abs();
                if px <= 0.0 || py <= 0.0 {
                    None
                } else if px < py {
                    Some(Vector2::new(px * sign(d.x), 0.0))
                } else {
                    Some(Vector2::new(0.0, py * sign(d.y)))
                }
            }
        }
    }
}

/// The translation that moves a circle of radius `r` whose centre is `d` from a rectangle's centre
/// out of that rectangle of half extents `h`.
fn circle_out_of_rect(d: Vector2<f64>, r: f64, h: Vector2<f64>) -> Option<Vector2<f64>> {
    let nearest = Vector2::new(d.x.clamp(-h.x, h.x), d.y.clamp(-h.y, h.y));
    let gap = d - nearest;
    let dist = gap.norm();
    if dist > 0.0 {
        return (dist < r).then(|| gap / dist * (r - dist));
    }
    // The centre is inside the rectangle: leave by the nearest side.
    let px = h.x - d.x.abs() + r;
    let py = h.y - d.y.abs() + r;
    Some(if px < py {
        Vector2::new(px * sign(d.x), 0.0)
    } else {
        Vector2::new(0.0, py * sign(d.y))
    })
}

/// The unit vector along `d`, or +x when `d` is zero (two coincident centres part along x).
pub fn direction(d: Vector2<f64>) -> Vector2<f64> {
    let n = d.norm();
    if n > 0.0 { d / n } else { Vector2::new(1.0, 0.0) }
}

fn sign(v: f64) -> f64 {
    if v < 0.0 { -1.0 } else { 1.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circles_part_along_the_line_of_centres() {
        let a = Footprint::Circle(0.1);
        let v = a.separation(Vector2::new(0.15, 0.0), &a, Vector2::zeros()).unwrap();
        assert!((v - Vector2::new(0.05, 0.0)).norm() < 1e-12);
        assert!(a.separation(Vector2::new(0.2, 0.0), &a, Vector2::zeros()).is_none());
    }

    #[test]
    fn a_circle_leaves_a_rectangle_by_its_nearest_side() {
        let rect = Footprint::Rect(Vector2::new(0.5, 0.05));
        let c = Footprint::Circle(0.02);
        let v = c.separation(Vector2::new(0.1, 0.06), &rect, Vector2::zeros()).unwrap();
        assert!((v - Vector2::new(0.0, 0.01)).norm() < 1e-12);
        let back = rect.separation(Vector2::zeros(), &c, Vector2::new(0.1, 0.06)).unwrap();
        assert!((back + v).norm() < 1e-12);
    }

    #[test]
    fn impossible_shapes_are_named() {
        assert!(
            Shape::Cylinder { radius: -0.1, height: 0.1 }
                .invalid_reason()
                .unwrap()
                .contains("radius")
        );
        assert!(
            Shape::Container { radius: 0.05, height: 0.03, wall: 0.06 }.invalid_reason().is_some()
        );
        assert!(Shape::Box { size: [0.1, 0.1, 0.1] }.invalid_reason().is_none());
    }
}
