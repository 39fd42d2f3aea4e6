//! The built-in perception rules, one per geometric or attribute relation (see [`RuleConfig`]).

use crate::perception::config::{RuleConfig, Side};
use crate::perception::expression::{Expression, ExpressionError};
use crate::perception::perceive::Perceive;
use crate::snapshot::{AttrValue, ObjectView, ShapeKind, Snapshot};

/// Builds the rule object for a configured built-in; `objects` are the problem's objects (what
/// `cell-free` looks for).
pub(crate) fn build(
    rule: &RuleConfig,
    objects: &[String],
) -> Result<Box<dyn Perceive>, ExpressionError> {
    Ok(match rule.clone() {
        RuleConfig::Inside { margin, below, above, floor } => {
            Box::new(Inside { margin, below, above, floor })
        }
        RuleConfig::On { margin, tolerance } => Box::new(On { margin, tolerance }),
        RuleConfig::Near { distance } => Box::new(Near { distance }),
        RuleConfig::Above { margin } => Box::new(Above { margin }),
        RuleConfig::Holding { max_distance } => Box::new(Holding { max_distance }),
        RuleConfig::HandEmpty { max_distance } => Box::new(HandEmpty { max_distance }),
        RuleConfig::Attribute { attribute, equals } => Box::new(Attribute { attribute, equals }),
        RuleConfig::CellOf { origin, size, pattern, first } => {
            Box::new(CellOf { origin, size, pattern: CellPattern::parse(&pattern), first })
        }
        RuleConfig::CellCentred { origin, size, within, across } => {
            Box::new(CellCentred { origin, size, within, across: across.unwrap_or(within) })
        }
        RuleConfig::CellFree { origin, size, pattern, first } => Box::new(CellFree {
            grid: CellOf { origin, size, pattern: CellPattern::parse(&pattern), first },
            objects: objects.to_vec(),
        }),
        RuleConfig::EndEffectorAt { side, max_distance, across, max_height } => {
            let u = match side {
                Side::Left => [0.0, 1.0],
                Side::Right => [0.0, -1.0],
                Side::Front => [-1.0, 0.0],
                Side::Back => [1.0, 0.0],
            };
            Box::new(EndEffectorAt { u, max_distance, across, max_height })
        }
        RuleConfig::Expression { args, test } => Box::new(Expression::compile(&args, &test)?),
    })
}

fn two<'a>(args: &[String], world: &'a Snapshot) -> Option<(&'a ObjectView, &'a ObjectView)> {
    match args {
        [a, b] if a != b => Some((world.object(a)?, world.object(b)?)),
        _ => None,
    }
}

fn horizontal(a: &ObjectView, b: &ObjectView) -> f64 {
    (a.position.xy() - b.position.xy()).norm()
}

/// Whether the gripper holds `name`: by its sensor when it has one, else by geometry.
pub(crate) fn held(world: &Snapshot, name: &str, max_distance: f64) -> bool {
    if world.held_known {
        return world.held.as_deref() == Some(name);
    }
    !world.gripper_open()
        && world.object(name).is_some_and(|o| {
            // A container is taken by its handle: a hand closed on the food inside it, near
            // its centre, carries the food, not the container.
            let grasp_point = match (o.kind, o.handle) {
                (ShapeKind::Container, Some(handle)) => o.position + handle,
                // A button is pressed with the closed hand, never taken.
                (ShapeKind::Container, None) | (ShapeKind::Button, _) => return false,
                _ => o.position + nalgebra::Vector3::new(0.0, 0.0, o.height / 2.0),
            };
            (grasp_point - world.end_effector).norm() <= max_distance
        })
}

#[derive(Debug)]
struct Inside {
    margin: f64,
    below: f64,
    above: f64,
    floor: Option<f64>,
}

impl Perceive for Inside {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        let Some((inner, container)) = two(args, world) else { return false };
        if held(world, &args[0], f64::INFINITY) && world.held_known {
            return false;
        }
        let dz = inner.position.z - container.position.z;
        let floor = match container.kind {
            ShapeKind::Container => world::shape::CONTAINER_FLOOR,
            _ => 0.0,
        };
        horizontal(inner, container) <= container.inner_radius - self.margin
            && dz >= -self.below
            && dz <= container.height + self.above
            && self.floor.is_none_or(|within| dz <= floor + within)
    }
}

#[derive(Debug)]
struct On {
    margin: f64,
    tolerance: f64,
}

impl Perceive for On {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        let Some((upper, lower)) = two(args, world) else { return false };
        let top = lower.position.z + lower.height;
        horizontal(upper, lower) <= lower.radius + self.margin
            && (upper.position.z - top).abs() <= self.tolerance
    }
}

#[derive(Debug)]
struct Near {
    distance: f64,
}

impl Perceive for Near {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        two(args, world).is_some_and(|(a, b)| (a.position - b.position).norm() <= self.distance)
    }
}

#[derive(Debug)]
struct Above {
    margin: f64,
}

impl Perceive for Above {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        two(args, world).is_some_and(|(a, b)| {
            a.position.z > b.position.z + b.height && horizontal(a, b) <= b.radius + self.margin
        })
    }
}

#[derive(Debug)]
struct Holding {
    max_distance: f64,
}

impl Perceive for Holding {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        matches!(args, [o] if held(world, o, self.max_distance))
    }
}

#[derive(Debug)]
struct HandEmpty {
    max_distance: f64,
}

impl Perceive for HandEmpty {
    fn holds(&self, _args: &[String], world: &Snapshot) -> bool {
        if world.held_known {
            return world.held.is_none();
        }
        !world.objects.keys().any(|o| held(world, o, self.max_distance))
    }
}

#[derive(Debug)]
struct Attribute {
    attribute: String,
    equals: AttrValue,
}

impl Perceive for Attribute {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        let [o] = args else { return false };
        world
            .object(o)
            .and_then(|o| o.attributes.get(&self.attribute))
            .is_some_and(|v| v.matches(&self.equals))
    }
}

#[derive(Debug)]
struct CellOf {
    origin: [f64; 2],
    size: f64,
    pattern: CellPattern,
    first: i64,
}

impl Perceive for CellOf {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        let [o, cell] = args else { return false };
        let (Some(object), Some((row, col))) = (world.object(o), self.pattern.cell(cell)) else {
            return false;
        };
        let (r, c) = self.cell_at(object.position.x, object.position.y);
        r == row && c == col
    }
}

impl CellOf {
    /// The (row, col) of a point: rows along x, columns along y.
    fn cell_at(&self, x: f64, y: f64) -> (i64, i64) {
        let row = ((x - self.origin[0]) / self.size).floor() as i64 + self.first;
        let col = ((y - self.origin[1]) / self.size).floor() as i64 + self.first;
        (row, col)
    }
}

/// The object within `within` of its cell's centre along the grid axis from the end-effector to
/// the object, within `across` along the other.
#[derive(Debug)]
struct CellCentred {
    origin: [f64; 2],
    size: f64,
    within: f64,
    across: f64,
}

impl Perceive for CellCentred {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        let [o] = args else { return false };
        let Some(object) = world.object(o) else { return false };
        let off = |v: f64, origin: f64| {
            let u = (v - origin) / self.size;
            ((u - u.floor()) - 0.5).abs() * self.size
        };
        let (x, y) =
            (off(object.position.x, self.origin[0]), off(object.position.y, self.origin[1]));
        let to_object = object.position - world.end_effector;
        let (along, across) = if to_object.x.abs() >= to_object.y.abs() { (x, y) } else { (y, x) };
        along <= self.within && across <= self.across
    }
}

#[derive(Debug)]
struct CellFree {
    grid: CellOf,
    objects: Vec<String>,
}

impl Perceive for CellFree {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        let [cell] = args else { return false };
        let Some((row, col)) = self.grid.pattern.cell(cell) else { return false };
        !self
            .objects
            .iter()
            .filter_map(|o| world.object(o))
            .any(|o| self.grid.cell_at(o.position.x, o.position.y) == (row, col))
    }
}

#[derive(Debug)]
struct EndEffectorAt {
    u: [f64; 2],
    max_distance: f64,
    across: f64,
    max_height: f64,
}

impl Perceive for EndEffectorAt {
    fn holds(&self, args: &[String], world: &Snapshot) -> bool {
        let [o] = args else { return false };
        let Some(o) = world.object(o) else { return false };
        let d = world.end_effector - o.position;
        let along = d.x * self.u[0] + d.y * self.u[1];
        let side = (d.x * self.u[1] - d.y * self.u[0]).abs();
        // The object's extent along the side's direction (a box's half side, a cylinder's radius).
        let extent = (o.size[0] / 2.0 * self.u[0]).abs() + (o.size[1] / 2.0 * self.u[1]).abs();
        // The side is the one the offset points to most, so neighbouring sides never overlap.
        along >= extent
            && along <= extent + self.max_distance
            && side <= self.across
            && side < along
            && d.z <= self.max_height
    }
}

/// A cell-name pattern like `c{row}_{col}`: literal pieces and two integer placeholders.
#[derive(Debug, Clone)]
pub(crate) struct CellPattern {
    pieces: Vec<Piece>,
}

#[derive(Debug, Clone, PartialEq)]
enum Piece {
    Literal(String),
    Row,
    Col,
}

impl CellPattern {
    pub(crate) fn parse(pattern: &str) -> Self {
        let mut pieces = Vec::new();
        let mut rest = pattern.to_lowercase();
        while !rest.is_empty() {
            let next = [("{row}", Piece::Row), ("{col}", Piece::Col)]
                .into_iter()
                .filter_map(|(tag, piece)| rest.find(tag).map(|at| (at, tag.len(), piece)))
                .min_by_key(|(at, _, _)| *at);
            match next {
                Some((at, len, piece)) => {
                    if at > 0 {
                        pieces.push(Piece::Literal(rest[..at].to_string()));
                    }
                    pieces.push(piece);
                    rest = rest[at + len..].to_string();
                }
                None => {
                    pieces.push(Piece::Literal(std::mem::take(&mut rest)));
                }
            }
        }
        Self { pieces }
    }

    /// The (row, col) a cell name encodes, or `None` when it does not fit the pattern.
    pub(crate) fn cell(&self, name: &str) -> Option<(i64, i64)> {
        let mut rest = name;
        let (mut row, mut col) = (None, None);
        for piece in &self.pieces {
            match piece {
                Piece::Literal(text) => rest = rest.strip_prefix(text.as_str())?,
                Piece::Row | Piece::Col => {
                    let len = rest
                        .char_indices()
                        .take_while(|(i, c)| c.is_ascii_digit() || (*i == 0 && *c == '-'))
                        .count();
                    let value: i64 = rest[..len].parse().ok()?;
                    rest = &rest[len..];
                    if *piece == Piece::Row { row = Some(value) } else { col = Some(value) }
                }
            }
        }
        if rest.is_empty() { Some((row?, col?)) } else { None }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use std::collections::BTreeMap;

    use nalgebra::Vector3;

    use super::*;
    use crate::snapshot::ShapeKind;

    /// A round object of `kind` with its base centred at `p`.
    pub(crate) fn object(kind: ShapeKind, p: [f64; 3], radius: f64, height: f64) -> ObjectView {
        ObjectView {
            kind,
            position: Vector3::from(p),
            radius,
            inner_radius: radius,
            height,
            size: [2.0 * radius, 2.0 * radius, height],
            attributes: BTreeMap::new(),
            handle: None,
        }
    }

    fn world() -> Snapshot {
        let mut objects = BTreeMap::new();
        objects.insert("dish".into(), object(ShapeKind::Container, [0.6, 0.2, 0.02], 0.09, 0.02));
        objects.insert("stove1".into(), object(ShapeKind::Other, [0.6, 0.2, 0.0], 0.1, 0.02));
        objects
            .insert("croissant".into(), object(ShapeKind::Other, [0.61, 0.21, 0.03], 0.04, 0.03));
        let mut lit = object(ShapeKind::Other, [0.6, -0.2, 0.0], 0.1, 0.02);
        lit.attributes.insert("lit".into(), AttrValue::Bool(true));
        objects.insert("stove4".into(), lit);
        Snapshot {
            time: 0.0,
            end_effector: Vector3::new(0.6, 0.21, 0.3),
            openness: 100.0,
            held: None,
            held_known: false,
            objects,
        }
    }

    fn build_one(rule: &RuleConfig) -> Box<dyn Perceive> {
        build(rule, &[]).expect("a built-in rule builds")
    }

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn inside_on_and_attribute() {
        let w = world();
        let inside =
            build_one(&RuleConfig::Inside { margin: 0.0, below: 0.02, above: 0.04, floor: None });
        assert!(inside.holds(&args(&["croissant", "dish"]), &w));
        assert!(!inside.holds(&args(&["croissant", "stove4"]), &w));
        let on = build_one(&RuleConfig::On { margin: 0.0, tolerance: 0.01 });
        assert!(on.holds(&args(&["dish", "stove1"]), &w));
        assert!(!on.holds(&args(&["dish", "stove4"]), &w));
        let lit = build_one(&RuleConfig::Attribute {
            attribute: "lit".into(),
            equals: AttrValue::Text("on".into()),
        });
        assert!(lit.holds(&args(&["stove4"]), &w));
        assert!(!lit.holds(&args(&["stove1"]), &w));
    }

    #[test]
    fn inside_with_a_floor_bound_wants_the_object_resting_not_held_up_within_the_rim() {
        let mut w = world();
        let resting = |floor| RuleConfig::Inside { margin: 0.0, below: 0.02, above: 0.04, floor };
        let (rim, floor) = (build_one(&resting(None)), build_one(&resting(Some(0.015))));
        let dish = w.objects["dish"].position;
        let croissant = w.objects.get_mut("croissant").expect("the croissant");
        croissant.position = dish + Vector3::new(0.0, 0.0, world::shape::CONTAINER_FLOOR);
        let pair = args(&["croissant", "dish"]);
        assert!(rim.holds(&pair, &w) && floor.holds(&pair, &w), "on the floor");
        // Wedged between open fingers 2 cm above the floor: within the rim, not resting.
        w.objects.get_mut("croissant").expect("the croissant").position.z += 0.02;
        assert!(rim.holds(&pair, &w));
        assert!(!floor.holds(&pair, &w));
    }

    #[test]
    fn holding_by_geometry_and_by_sensor() {
        let mut w = world();
        let holding = build_one(&RuleConfig::Holding { max_distance: 0.05 });
        let empty = build_one(&RuleConfig::HandEmpty { max_distance: 0.05 });
        assert!(!holding.holds(&args(&["croissant"]), &w));
        assert!(empty.holds(&[], &w));
        w.end_effector = Vector3::new(0.61, 0.21, 0.07);
        w.openness = 0.0;
        assert!(holding.holds(&args(&["croissant"]), &w));
        assert!(!empty.holds(&[], &w));
        w.held_known = true;
        assert!(!holding.holds(&args(&["croissant"]), &w), "the sensor says nothing is held");
        w.held = Some("croissant".into());
        assert!(holding.holds(&args(&["croissant"]), &w));
    }

    #[test]
    fn a_closed_hand_holds_what_it_closed_on_not_the_container_around_it_nor_a_button() {
        let mut w = world();
        let holding = build_one(&RuleConfig::Holding { max_distance: 0.025 });
        let dish = w.objects["dish"].position;
        let handle = Vector3::new(-0.1, 0.0, 0.02);
        w.objects.get_mut("dish").expect("the dish").handle = Some(handle);
        // Closed over the dish's centre, on the croissant lying there.
        w.objects.get_mut("croissant").expect("the croissant").position = dish;
        w.end_effector = dish + Vector3::new(0.0, 0.0, 0.015);
        w.openness = 0.0;
        assert!(holding.holds(&args(&["croissant"]), &w));
        assert!(!holding.holds(&args(&["dish"]), &w), "no carrying from being near its centre");
        // Closed on its handle.
        w.end_effector = dish + handle;
        assert!(holding.holds(&args(&["dish"]), &w));
        // Pressing a button with the closed hand holds nothing.
        let button = object(ShapeKind::Button, [0.5, -0.1, 0.0], 0.03, 0.03);
        w.end_effector = button.position + Vector3::new(0.0, 0.0, 0.02);
        w.objects.insert("button".into(), button);
        assert!(!holding.holds(&args(&["button"]), &w));
        let empty = build_one(&RuleConfig::HandEmpty { max_distance: 0.025 });
        assert!(empty.holds(&[], &w), "the hand on the button is empty");
    }

    #[test]
    fn cell_patterns() {
        let p = CellPattern::parse("c{row}_{col}");
        assert_eq!(p.cell("c3_12"), Some((3, 12)));
        assert_eq!(p.cell("c3_"), None);
        assert_eq!(p.cell("d3_1"), None);
        let w = world();
        let cell = build_one(&RuleConfig::CellOf {
            origin: [0.5, 0.1],
            size: 0.1,
            pattern: "c{row}_{col}".into(),
            first: 0,
        });
        assert!(cell.holds(&args(&["croissant", "c1_1"]), &w));
        assert!(!cell.holds(&args(&["croissant", "c0_1"]), &w));
        // The croissant at (0.61, 0.21) is 4 cm from the centre (0.65, 0.25) of its cell along
        // x and along y; the end-effector at (0.6, 0.21) is behind it along x.
        let centred = |within, across| {
            build_one(&RuleConfig::CellCentred { origin: [0.5, 0.1], size: 0.1, within, across })
        };
        assert!(!centred(0.035, None).holds(&args(&["croissant"]), &w));
        assert!(centred(0.045, None).holds(&args(&["croissant"]), &w));
        assert!(!centred(0.045, None).holds(&args(&["nothing"]), &w));
        let mut w = w;
        if let Some(c) = w.objects.get_mut("croissant") {
            c.position = Vector3::new(0.645, 0.21, 0.03);
        }
        // 0.5 cm from the centre along x (the end-effector's axis), 4 cm across.
        assert!(!centred(0.01, None).holds(&args(&["croissant"]), &w));
        assert!(centred(0.01, Some(0.045)).holds(&args(&["croissant"]), &w));
        // Seen from the side (the end-effector along y), along and across swap.
        w.end_effector = Vector3::new(0.645, 0.1, 0.03);
        assert!(!centred(0.01, Some(0.045)).holds(&args(&["croissant"]), &w));
    }
}
