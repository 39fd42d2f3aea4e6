//! A scene: the geometry and dynamics a [`crate::World`] is built from, read from YAML.
//!
//! ```yaml
//! name: kitchen
//! time_step: 0.02                 # seconds (50 Hz)
//! table: { top: 0.0, min: [0.25, -0.9], max: [1.05, 0.9] }
//! robot:                          # every key optional, Baxter-like defaults
//!   start: [0.45, -0.1, 0.3]
//! objects:
//!   - name: stove1
//!     kind: stove                 # food | container | stove | button | wall | block
//!     shape: { cylinder: { radius: 0.09, height: 0.01 } }
//!     at: [0.65, 0.3]             # x, y: it rests on what lies under it, else the table
//!   - name: dish
//!     kind: container
//!     shape: { container: { radius: 0.08, height: 0.025, wall: 0.008 } }
//!     on: stove1                  # centred on that object (in it, for a container)
//! ```
//!
//! Parsing errors carry the file's line and column (unknown keys are errors); semantic errors
//! (a reference to a missing object, overlapping objects, impossible values, an object out of
//! reach) name the object and the line of its entry.

use std::path::Path;
use std::sync::Arc;

use located_text::Step;
use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::object::{Kind, Object, ObjectId, Support, Temperature};
use crate::shape::Shape;

/// The table: its top's height and its extent on the table plane (robot base frame, metres).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Table {
    /// Height of the table top.
    pub top: f64,
    /// Corner of the table nearest the robot and to its right ([x, y]).
    pub min: [f64; 2],
    /// The opposite corner.
    pub max: [f64; 2],
}

/// The arm: where it starts, how fast and how far it moves, how it grips.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Arm {
    /// End-effector start position.
    pub start: [f64; 3],
    /// Gripper openness at the start, 0 (closed) to 100 (open).
    pub openness: f64,
    /// The arm's shoulder: the end-effector stays within `reach` of it.
    pub shoulder: [f64; 3],
    /// Reach of the arm from the shoulder, metres (Baxter's arm: about 1.04 m; the default keeps a
    /// margin for the wrist).
    pub reach: f64,
    /// The end-effector's top speed, m/s: each step's displacement is clipped to speed × dt.
    pub speed_limit: f64,
    /// How fast the gripper opens or closes, openness units per second.
    pub gripper_rate: f64,
    /// Radius of the sphere the end-effector pushes with, metres.
    pub radius: f64,
    /// Closing within this distance of a food's centre grips it, metres.
    pub grasp_tolerance: f64,
    /// The physical hand a physics world gives the arm (MuJoCo): a parallel two-finger
    /// gripper. The kinematic world grips by `radius` and `grasp_tolerance` and ignores it.
    pub fingers: Fingers,
}

/// A parallel two-finger gripper: the pads close along the base frame's y axis on the
/// end-effector's point (the pinch point, midway between the pads), which is what every robot
/// reports as the end-effector. Openness is the gap between the pads over `max_gap`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Fingers {
    /// The widest gap between the pads, metres (openness 100).
    pub max_gap: f64,
    /// Each pad's extent along x (the finger's width), metres.
    pub pad_width: f64,
    /// Each pad's thickness along y, metres.
    pub pad_thickness: f64,
    /// How far the pads reach below the pinch point, metres: where a closed hand touches down
    /// (a press, a push from above). The kinematic `radius` plays this part there.
    pub pad_below: f64,
    /// How far the pads reach above the pinch point, where the palm begins, metres.
    pub pad_above: f64,
    /// The most each finger pushes with, newtons.
    pub force: f64,
}

impl Default for Fingers {
    /// A hand for the kitchen: 11 cm between open pads (around the 5 cm croissant with room for
    /// a grasp 3 cm off its centre, inside the dish's rim), 2.4 cm wide pads reaching 1.5 cm
    /// below the pinch point (the kinematic gripper's radius, so a closed hand touches down
    /// where that sphere did), 15 N a finger (Baxter's electric gripper gives up to about 35 N;
    /// half that holds a croissant by friction with force to spare).
    fn default() -> Self {
        Self {
            max_gap: 0.11,
            pad_width: 0.024,
            pad_thickness: 0.008,
            pad_below: 0.015,
            pad_above: 0.025,
            force: 15.0,
        }
    }
}

impl Fingers {
    /// The openness (0 closed … 100 open) of a gap between the pads, metres.
    pub fn openness_of_gap(&self, gap: f64) -> f64 {
        (100.0 * gap / self.max_gap).clamp(0.0, 100.0)
    }

    /// The gap between the pads at an openness, metres.
    pub fn gap_of_openness(&self, openness: f64) -> f64 {
        openness.clamp(0.0, 100.0) / 100.0 * self.max_gap
    }
}

impl Default for Arm {
    fn default() -> Self {
        Self {
            start: [0.45, -0.10, 0.30],
            openness: 100.0,
            shoulder: [0.06, -0.26, 0.35],
            reach: 0.95,
            speed_limit: 0.5,
            gripper_rate: 500.0,
            radius: 0.015,
            grasp_tolerance: 0.025,
            fingers: Fingers::default(),
        }
    }
}

/// How food heats on a lit stove and cools off it (rule `heat`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Heat {
    /// Seconds heated to go from cold to warm.
    pub warm_after: f64,
    /// Seconds heated to go from warm to hot.
    pub hot_after: f64,
    /// Seconds unheated to drop one level (hot to warm, warm to cold).
    pub cool_after: f64,
}

impl Default for Heat {
    fn default() -> Self {
        // The paper: "after few seconds" each; cooling is slow so that hot food survives the way
        // back to the dish.
        Self { warm_after: 4.0, hot_after: 4.0, cool_after: 120.0 }
    }
}

/// Sensing: the motion-capture noise on observed positions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Sensing {
    /// Standard deviation of the Gaussian noise on each observed coordinate, metres.
    pub position_noise: f64,
}

impl Default for Sensing {
    fn default() -> Self {
        Self { position_noise: 0.001 }
    }
}

/// The box start poses are drawn from (the demonstrator, and executors that randomise starts):
/// by default 20–40 cm above the table over the objects' area, as in the paper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StartRegion {
    /// The lower corner (x, y, z), metres.
    pub min: [f64; 3],
    /// The upper corner (x, y, z), metres.
    pub max: [f64; 3],
}

/// A square grid laid over a maze (`domains/maze/README.md`): rows count along +x (row 0 nearest
/// the robot), columns along +y (column 0 the rightmost seen from the robot); cell `(r, c)` is
/// named `c<r>_<c>` and spans `corner + (r, c) × cell` to `corner + (r + 1, c + 1) × cell`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    /// The grid's corner with the smallest x and y, [x, y], metres.
    pub corner: [f64; 2],
    /// Side of a cell, metres.
    pub cell: f64,
    /// Rows of cells (along x).
    pub rows: usize,
    /// Columns of cells (along y).
    pub columns: usize,
}

impl Grid {
    /// The (row, column) of the cell a position lies in, or `None` off the grid.
    pub fn cell_of(&self, position: Vector3<f64>) -> Option<(usize, usize)> {
        let row = ((position.x - self.corner[0]) / self.cell).floor();
        let column = ((position.y - self.corner[1]) / self.cell).floor();
        let inside = |v: f64, n: usize| v >= 0.0 && v < n as f64;
        (inside(row, self.rows) && inside(column, self.columns))
            .then_some((row as usize, column as usize))
    }

    /// The centre of a cell, [x, y].
    pub fn centre(&self, row: usize, column: usize) -> Vector2<f64> {
        Vector2::new(
            self.corner[0] + (row as f64 + 0.5) * self.cell,
            self.corner[1] + (column as f64 + 0.5) * self.cell,
        )
    }

    /// The cell's name, `c<row>_<column>`.
    pub fn cell_name(row: usize, column: usize) -> String {
        format!("c{row}_{column}")
    }

    /// The (row, column) of a cell name `c<row>_<column>` on this grid.
    pub fn parse_cell(&self, name: &str) -> Option<(usize, usize)> {
        let (r, c) = name.strip_prefix('c')?.split_once('_')?;
        let (r, c) = (r.parse().ok()?, c.parse().ok()?);
        (r < self.rows && c < self.columns).then_some((r, c))
    }
}

/// A validated scene, ready to build worlds from.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub(crate) name: String,
    pub(crate) origin: String,
    pub(crate) time_step: f64,
    pub(crate) table: Table,
    pub(crate) robot: Arm,
    pub(crate) heat: Heat,
    pub(crate) sensing: Sensing,
    pub(crate) start_region: StartRegion,
    pub(crate) grid: Option<Grid>,
    pub(crate) objects: Vec<Object>,
}

/// A scene file (`scene.yaml`): the table, the arm, the rules' parameters and the objects, in
/// the robot base frame (metres: x away from the robot, y to its left, z up).
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(title = "scene.yaml")]
struct SceneFile {
    /// The scene's name (`kitchen`, `maze1`).
    name: String,
    /// The simulation's fixed time step, seconds, in [1e-4, 1] (default 0.02: 50 Hz, as the
    /// demonstrations are sampled).
    #[serde(default = "default_time_step")]
    time_step: f64,
    /// The table the objects stand on.
    table: Table,
    /// The arm (defaults: Baxter's right arm in the kitchen).
    #[serde(default)]
    robot: Arm,
    /// How food heats and cools.
    #[serde(default)]
    heat: Heat,
    /// The motion-capture noise.
    #[serde(default)]
    sensing: Sensing,
    /// Where random start poses are drawn (default: 20-40 cm above the objects' area).
    #[serde(default)]
    start_region: Option<StartRegion>,
    /// A maze's grid, which names its cells.
    #[serde(default)]
    grid: Option<Grid>,
    /// The objects, each named once.
    objects: Vec<ObjectEntry>,
}

fn default_time_step() -> f64 {
    0.02
}

/// One object of the scene. Give exactly one of `at` and `on`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct ObjectEntry {
    /// Its name, as the PDDL problem's objects name it.
    name: String,
    /// What it is, which decides the rules that act on it.
    kind: Kind,
    /// Its shape, as a one-key mapping (`cylinder: {radius: 0.1, height: 0.02}`).
    #[serde(with = "serde_yaml::with::singleton_map")]
    #[schemars(with = "Shape")] // externally tagged: the one-key mapping singleton_map reads
    shape: Shape,
    /// The centre of its base on the table, [x, y], metres.
    #[serde(default)]
    at: Option<[f64; 2]>,
    /// The object it stands on or lies in, centred on it.
    #[serde(default)]
    on: Option<String>,
    /// A food's temperature at the start (default cold).
    #[serde(default)]
    temperature: Option<Temperature>,
    /// Whether a stove is lit at the start (default false).
    #[serde(default)]
    lit: Option<bool>,
    /// The stoves a button switches.
    #[serde(default)]
    controls: Option<Vec<String>>,
    /// Its mass, kilograms, for a physics engine (default by kind, [`Kind::default_mass`]: a
    /// croissant 0.04, a pan 0.5, a block 0.3; fixed kinds do not move).
    #[serde(default)]
    mass: Option<f64>,
    /// Its coefficient of sliding friction, for a physics engine (default by kind,
    /// [`Kind::default_friction`]: food 0.9, a container 0.4, a block 0.5, else 0.6).
    #[serde(default)]
    friction: Option<f64>,
}

/// The JSON Schema of scene files (`scene.yaml`), generated from the types the loader reads, so
/// it accepts what [`Scene::from_yaml_str`] parses (its range checks, such as `time_step` in
/// [1e-4, 1], are in the descriptions). `planner schema scene` prints it.
pub fn scene_schema() -> serde_json::Value {
    schemars::schema_for!(SceneFile).to_value()
}

impl Scene {
    /// Reads and validates a scene file.
    pub fn from_yaml_file(path: impl AsRef<Path>) -> Result<Scene, Error> {
        let path = path.as_ref();
        let text = Error::read_text(path)?;
        Scene::from_yaml_str(&text, &path.display().to_string())
    }

    /// Parses and validates a scene from YAML text; `origin` (a file name) prefixes errors.
    pub fn from_yaml_str(text: &str, origin: &str) -> Result<Scene, Error> {
        let file: SceneFile = located_text::from_yaml(text).map_err(|e| Error::yaml(origin, e))?;
        build(file, text, origin)
    }

    /// The scene's name (`kitchen`, `maze1`, ...).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Where the scene came from (its file), for messages.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// The fixed time step of worlds built from it, seconds.
    pub fn time_step(&self) -> f64 {
        self.time_step
    }

    /// The table.
    pub fn table(&self) -> &Table {
        &self.table
    }

    /// This scene with the end-effector starting at `start` (base frame, metres) instead of
    /// the scene file's `robot.start`: to run a skill from perturbed starts
    /// (`executor::Executor::evaluate_step`). The position is not checked against the table
    /// or the reach; the caller draws it.
    #[must_use]
    pub fn with_end_effector_start(mut self, start: [f64; 3]) -> Scene {
        self.robot.start = start;
        self
    }

    /// The arm.
    pub fn robot(&self) -> &Arm {
        &self.robot
    }

    /// The heating times.
    pub fn heat(&self) -> &Heat {
        &self.heat
    }

    /// The sensor noise.
    pub fn sensing(&self) -> &Sensing {
        &self.sensing
    }

    /// The region start poses are drawn from.
    pub fn start_region(&self) -> &StartRegion {
        &self.start_region
    }

    /// The maze grid, when the scene has one.
    pub fn grid(&self) -> Option<&Grid> {
        self.grid.as_ref()
    }

    /// The objects in their initial state, in file order ([`ObjectId::index`]).
    pub fn objects(&self) -> &[Object] {
        &self.objects
    }

    /// The scene as a world description: its objects as they start (name, kind, shape,
    /// position, the kinds of their attributes), the control period and the speed limit; what a
    /// robot other than the simulator (a ROS 2 arm) needs to know of it.
    pub fn description(&self) -> ::world::WorldDescription {
        let objects = self
            .objects
            .iter()
            .map(|o| ::world::ObjectDescription {
                name: o.name().to_owned(),
                kind: o.kind().as_str().to_owned(),
                shape: *o.shape(),
                position: o.position(),
                attributes: crate::world::attributes_of(o)
                    .iter()
                    .map(|(name, value)| {
                        let kind = match value {
                            crate::observation::AttributeValue::Bool(_) => {
                                ::world::AttributeKind::Bool
                            }
                            crate::observation::AttributeValue::Level(_) => {
                                ::world::AttributeKind::Text
                            }
                        };
                        (name.to_owned(), kind)
                    })
                    .collect(),
            })
            .collect();
        ::world::WorldDescription {
            name: self.name.clone(),
            control_period: self.time_step,
            speed_limit: self.robot.speed_limit,
            objects,
        }
    }

    /// The object of that name.
    pub fn object_id(&self, name: &str) -> Option<ObjectId> {
        find(&self.objects, name)
    }

    /// The object of that name, or an error that lists the scene's objects (`referrer` says who
    /// asked, e.g. "perturbation 2").
    pub(crate) fn require(
        &self,
        name: &str,
        referrer: &str,
        line: usize,
    ) -> Result<ObjectId, Error> {
        self.object_id(name).ok_or_else(|| Error::UnknownObject {
            origin: self.origin.clone(),
            line,
            referrer: referrer.to_owned(),
            name: name.to_owned(),
            known: known_names(&self.objects),
        })
    }
}

pub(crate) fn find(objects: &[Object], name: &str) -> Option<ObjectId> {
    objects.iter().position(|o| &*o.name == name).map(|i| ObjectId(i as u16))
}

fn known_names(objects: &[Object]) -> String {
    objects.iter().map(|o| o.name()).collect::<Vec<_>>().join(", ")
}

/// The 1-based line of the dotted key `key` (`robot.reach`), as the parser places it (its
/// parent's line when the text does not give it); 0 when the text does not parse that far.
fn key_line(text: &str, key: &str) -> usize {
    let parts: Vec<&str> = key.split('.').collect();
    let last = parts.len() - 1;
    let path: Vec<Step<'_>> = parts
        .iter()
        .enumerate()
        .map(|(i, k)| if i == last { Step::KeyName(k) } else { Step::Key(k) })
        .collect();
    located_text::locate(text, &path).map_or(0, |p| p.line)
}

/// The 1-based line of the `index`th object's `name:` (0 when the text does not parse that far).
fn object_line(text: &str, index: usize) -> usize {
    located_text::locate(text, &[Step::Key("objects"), Step::Index(index), Step::Key("name")])
        .map_or(0, |p| p.line)
}

fn invalid(origin: &str, line: usize, object: &str, message: impl Into<String>) -> Error {
    Error::InvalidValue {
        origin: origin.to_owned(),
        line,
        object: object.to_owned(),
        message: message.into(),
    }
}

fn build(file: SceneFile, text: &str, origin: &str) -> Result<Scene, Error> {
    let scene_invalid = |message: String| invalid(origin, 0, "", message);
    check_scene_values(&file)
        .map_err(|(key, message)| invalid(origin, key_line(text, key), "", message))?;
    if file.objects.len() > usize::from(u16::MAX) {
        return Err(scene_invalid(format!("{} objects; at most {}", file.objects.len(), u16::MAX)));
    }

    // Objects first without positions, so that `on:` and `controls:` may name any of them.
    let mut objects: Vec<Object> = Vec::with_capacity(file.objects.len());
    for (index, entry) in file.objects.iter().enumerate() {
        let line = object_line(text, index);
        if find(&objects, &entry.name).is_some() {
            return Err(invalid(origin, line, &entry.name, "a second object of this name"));
        }
        if let Some(reason) = entry.shape.invalid_reason() {
            return Err(invalid(origin, line, &entry.name, reason));
        }
        check_kind_fields(entry).map_err(|m| invalid(origin, line, &entry.name, m))?;
        objects.push(Object {
            name: Arc::from(entry.name.as_str()),
            kind: entry.kind,
            shape: entry.shape,
            position: Vector3::zeros(),
            support: Support::Table,
            temperature: (entry.kind == Kind::Food)
                .then(|| entry.temperature.unwrap_or(Temperature::Cold)),
            heat_clock: 0.0,
            heating: false,
            lit: entry.lit.unwrap_or(false),
            pressed: false,
            controls: Vec::new(),
            mass: entry.mass.unwrap_or_else(|| entry.kind.default_mass()),
            friction: entry.friction.unwrap_or_else(|| entry.kind.default_friction()),
            line,
        });
    }
    let unknown =
        |referrer: String, name: &str, line: usize, objects: &[Object]| Error::UnknownObject {
            origin: origin.to_owned(),
            line,
            referrer,
            name: name.to_owned(),
            known: known_names(objects),
        };
    for (i, entry) in file.objects.iter().enumerate() {
        let line = objects[i].line;
        for stove in entry.controls.iter().flatten() {
            let id = find(&objects, stove).ok_or_else(|| {
                unknown(format!("button `{}`", entry.name), stove, line, &objects)
            })?;
            if objects[id.index()].kind != Kind::Stove {
                return Err(invalid(
                    origin,
                    line,
                    &entry.name,
                    format!(
                        "controls `{stove}`, which is a {}, not a stove",
                        objects[id.index()].kind.as_str()
                    ),
                ));
            }
            objects[i].controls.push(id);
        }
    }

    place_all(&file, &mut objects, &file.table, origin, &unknown)?;
    check_overlaps(&objects, origin)?;
    check_reach(&objects, &file.robot, origin)?;

    let table = file.table;
    let start_region = file.start_region.unwrap_or_else(|| default_start_region(&objects, &table));
    Ok(Scene {
        name: file.name,
        origin: origin.to_owned(),
        time_step: file.time_step,
        table,
        robot: file.robot,
        heat: file.heat,
        sensing: file.sensing,
        start_region,
        grid: file.grid,
        objects,
    })
}

/// The shortest time step a scene may have, seconds: below it a run takes minutes of CPU per
/// simulated second.
pub const MIN_TIME_STEP: f64 = 1e-4;
/// The longest time step a scene may have, seconds: beyond it one step spans a whole motion.
pub const MAX_TIME_STEP: f64 = 1.0;

/// A scene value out of range: the dotted key it is written under (`robot.reach`), which
/// [`key_line`] finds in the text, and what is wrong.
type ValueError = (&'static str, String);

fn check_scene_values(file: &SceneFile) -> Result<(), ValueError> {
    let positive = |what: &'static str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err((what, format!("{what} must be positive, not {v}")))
        }
    };
    positive("time_step", file.time_step)?;
    if !(MIN_TIME_STEP..=MAX_TIME_STEP).contains(&file.time_step) {
        return Err((
            "time_step",
            format!(
                "time_step {} s is outside [{MIN_TIME_STEP}, {MAX_TIME_STEP}] s",
                file.time_step
            ),
        ));
    }
    let finite = |what: &'static str, values: &[f64]| {
        if values.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err((what, format!("{what} {values:?} must be finite")))
        }
    };
    let r = &file.robot;
    finite("robot.start", &r.start)?;
    finite("robot.shoulder", &r.shoulder)?;
    finite("table.top", &[file.table.top])?;
    finite("table.min", &file.table.min)?;
    finite("table.max", &file.table.max)?;
    if let Some(region) = &file.start_region {
        finite("start_region.min", &region.min)?;
        finite("start_region.max", &region.max)?;
    }
    positive("robot.reach", r.reach)?;
    positive("robot.speed_limit", r.speed_limit)?;
    positive("robot.gripper_rate", r.gripper_rate)?;
    positive("robot.radius", r.radius)?;
    positive("robot.grasp_tolerance", r.grasp_tolerance)?;
    let f = &r.fingers;
    positive("robot.fingers.max_gap", f.max_gap)?;
    positive("robot.fingers.pad_width", f.pad_width)?;
    positive("robot.fingers.pad_thickness", f.pad_thickness)?;
    positive("robot.fingers.pad_below", f.pad_below)?;
    positive("robot.fingers.pad_above", f.pad_above)?;
    positive("robot.fingers.force", f.force)?;
    if !(0.0..=100.0).contains(&r.openness) {
        return Err((
            "robot.openness",
            format!("robot.openness {} is not in [0, 100]", r.openness),
        ));
    }
    let h = &file.heat;
    positive("heat.warm_after", h.warm_after)?;
    positive("heat.hot_after", h.hot_after)?;
    positive("heat.cool_after", h.cool_after)?;
    let noise = file.sensing.position_noise;
    if !noise.is_finite() || noise < 0.0 {
        return Err((
            "sensing.position_noise",
            format!("sensing.position_noise must be ≥ 0, not {noise}"),
        ));
    }
    let t = &file.table;
    if !(t.min[0] < t.max[0] && t.min[1] < t.max[1]) {
        return Err((
            "table.min",
            format!("table.min {:?} is not below table.max {:?} on both axes", t.min, t.max),
        ));
    }
    let start = Vector3::from(r.start);
    let shoulder = Vector3::from(r.shoulder);
    if (start - shoulder).norm() > r.reach {
        return Err((
            "robot.start",
            format!(
                "robot.start {:?} is {:.3} m from the shoulder, beyond the reach of {} m",
                r.start,
                (start - shoulder).norm(),
                r.reach
            ),
        ));
    }
    if start.z < t.top {
        return Err((
            "robot.start",
            format!("robot.start {:?} is below the table top ({} m)", r.start, t.top),
        ));
    }
    if let Some(region) = &file.start_region
        && !(0..3).all(|i| (region.max[i] - region.min[i]).is_finite())
    {
        return Err((
            "start_region",
            format!("start_region {:?}..{:?} is too wide", region.min, region.max),
        ));
    }
    if let Some(region) = &file.start_region
        && !(0..3).all(|i| region.min[i] <= region.max[i])
    {
        return Err((
            "start_region.min",
            format!("start_region.min {:?} is not below max {:?}", region.min, region.max),
        ));
    }
    if let Some(grid) = &file.grid {
        positive("grid.cell", grid.cell)?;
        if grid.rows == 0 || grid.columns == 0 {
            return Err(("grid", "grid needs at least one row and one column".to_owned()));
        }
    }
    Ok(())
}

/// Which optional fields fit which kind, and which shapes.
fn check_kind_fields(entry: &ObjectEntry) -> Result<(), String> {
    let kind = entry.kind.as_str();
    match (entry.at.is_some(), entry.on.is_some()) {
        (true, true) => return Err("give either `at` or `on`, not both".to_owned()),
        (false, false) => return Err("needs a place: `at: [x, y]` or `on: OBJECT`".to_owned()),
        _ => {}
    }
    if entry.temperature.is_some() && entry.kind != Kind::Food {
        return Err(format!("`temperature` is for food, and this is a {kind}"));
    }
    if entry.lit.is_some() && entry.kind != Kind::Stove {
        return Err(format!("`lit` is for stoves, and this is a {kind}"));
    }
    if entry.controls.is_some() && entry.kind != Kind::Button {
        return Err(format!("`controls` is for buttons, and this is a {kind}"));
    }
    let shape_fits = match entry.kind {
        Kind::Container => matches!(entry.shape, Shape::Container { .. }),
        Kind::Button => matches!(entry.shape, Shape::Button { .. }),
        _ => matches!(entry.shape, Shape::Cylinder { .. } | Shape::Box { .. }),
    };
    if !shape_fits {
        let expected = match entry.kind {
            Kind::Container => "a `container` shape",
            Kind::Button => "a `button` shape",
            _ => "a `cylinder` or `box` shape",
        };
        return Err(format!("a {kind} needs {expected}"));
    }
    for (what, value) in [("mass", entry.mass), ("friction", entry.friction)] {
        if let Some(v) = value
            && !(v.is_finite() && v > 0.0)
        {
            return Err(format!("`{what}` must be positive, not {v}"));
        }
    }
    if entry.at.is_some_and(|xy| xy.iter().any(|v| !v.is_finite())) {
        return Err("`at` must be finite".to_owned());
    }
    Ok(())
}

type Unknown<'a> = dyn Fn(String, &str, usize, &[Object]) -> Error + 'a;

/// Places every object: `on` centres it on (or in) its support, `at` rests it on the highest
/// object under that point, else the table. Supports are placed first; a cycle is an error.
fn place_all(
    file: &SceneFile,
    objects: &mut [Object],
    table: &Table,
    origin: &str,
    unknown: &Unknown<'_>,
) -> Result<(), Error> {
    let n = objects.len();
    let mut placed = vec![false; n];
    let mut supports: Vec<Option<ObjectId>> = vec![None; n];
    for (i, entry) in file.objects.iter().enumerate() {
        if let Some(on) = &entry.on {
            let id = find(objects, on).ok_or_else(|| {
                unknown(format!("object `{}`", entry.name), on, objects[i].line, objects)
            })?;
            if id.index() == i {
                return Err(invalid(origin, objects[i].line, &entry.name, "rests on itself"));
            }
            supports[i] = Some(id);
        }
    }
    // Objects placed `at` a point may rest on objects placed `on` others; place in rounds.
    for _round in 0..=n {
        let mut progress = false;
        for i in 0..n {
            if placed[i] {
                continue;
            }
            let entry = &file.objects[i];
            if let Some(s) = supports[i] {
                if !placed[s.index()] {
                    continue;
                }
                let parent = objects[s.index()].clone();
                check_support(&parent, &objects[i], origin)?;
                objects[i].position = Vector3::new(
                    parent.position.x,
                    parent.position.y,
                    parent.position.z + parent.shape.support_height(),
                );
                objects[i].support = Support::Object(s);
            } else if let Some([x, y]) = entry.at {
                // Rest on the highest already-placed supporting object; wait while an
                // unplaced `on` object could still be it.
                if (0..n).any(|j| j != i && !placed[j] && supports[j].is_some()) {
                    let waiting = (0..n).any(|j| {
                        j != i
                            && !placed[j]
                            && objects[j]
                                .shape
                                .footprint()
                                .contains(Vector2::new(x, y) - objects[j].xy())
                    });
                    if waiting {
                        continue;
                    }
                }
                let xy = Vector2::new(x, y);
                let below = highest_support(objects, xy, |j| j != i && placed[j]);
                objects[i].position = match below {
                    Some(s) => {
                        let p = &objects[s.index()];
                        Vector3::new(x, y, p.position.z + p.shape.support_height())
                    }
                    None => Vector3::new(x, y, table.top),
                };
                objects[i].support = below.map_or(Support::Table, Support::Object);
            }
            placed[i] = true;
            progress = true;
        }
        if !progress {
            break;
        }
    }
    if let Some(i) = placed.iter().position(|p| !p) {
        return Err(invalid(
            origin,
            objects[i].line,
            objects[i].name(),
            "its `on` chain goes round in a circle",
        ));
    }
    for o in objects.iter() {
        let xy = o.xy();
        if xy.x < table.min[0] || xy.x > table.max[0] || xy.y < table.min[1] || xy.y > table.max[1]
        {
            return Err(invalid(
                origin,
                o.line,
                o.name(),
                format!(
                    "at ({:.3}, {:.3}) lies off the table {:?}..{:?}",
                    xy.x, xy.y, table.min, table.max
                ),
            ));
        }
    }
    Ok(())
}

/// The highest object `eligible` by index whose supporting surface is under `xy`.
pub(crate) fn highest_support(
    objects: &[Object],
    xy: Vector2<f64>,
    eligible: impl Fn(usize) -> bool,
) -> Option<ObjectId> {
    objects
        .iter()
        .enumerate()
        .filter(|(j, o)| {
            eligible(*j)
                && matches!(o.kind, Kind::Stove | Kind::Container | Kind::Block)
                && o.support != Support::Gripper
                && o.shape.supports_at(xy - o.xy())
        })
        .max_by(|(_, a), (_, b)| {
            let ha = a.position.z + a.shape.support_height();
            let hb = b.position.z + b.shape.support_height();
            ha.total_cmp(&hb)
        })
        .map(|(j, _)| ObjectId(j as u16))
}

fn check_support(parent: &Object, child: &Object, origin: &str) -> Result<(), Error> {
    let fits = match (parent.kind, parent.shape) {
        (Kind::Container, Shape::Container { radius, wall, .. }) => {
            child.shape.bounding_radius() <= radius - wall
        }
        (Kind::Stove | Kind::Block, _) => true,
        _ => {
            return Err(invalid(
                origin,
                child.line,
                child.name(),
                format!("cannot rest on `{}`, a {}", parent.name(), parent.kind.as_str()),
            ));
        }
    };
    if !fits {
        return Err(invalid(
            origin,
            child.line,
            child.name(),
            format!("does not fit within the rim of `{}`", parent.name()),
        ));
    }
    Ok(())
}

fn check_overlaps(objects: &[Object], origin: &str) -> Result<(), Error> {
    for (i, a) in objects.iter().enumerate() {
        for b in &objects[i + 1..] {
            let related = |x: &Object, y: &Object| {
                find(objects, y.name()).is_some_and(|id| x.support == Support::Object(id))
            };
            if related(a, b) || related(b, a) {
                continue;
            }
            if !a.overlaps_height(b.position.z, b.top()) {
                continue;
            }
            let sep = a.shape.footprint().separation(a.xy(), &b.shape.footprint(), b.xy());
            if sep.is_some_and(|v| v.norm() > 1e-6) {
                return Err(Error::Overlap {
                    origin: origin.to_owned(),
                    line: a.line,
                    first: a.name().to_owned(),
                    second: b.name().to_owned(),
                    second_line: b.line,
                });
            }
        }
    }
    Ok(())
}

fn check_reach(objects: &[Object], robot: &Arm, origin: &str) -> Result<(), Error> {
    let shoulder = Vector3::from(robot.shoulder);
    for o in objects {
        // Walls are never touched. Stoves are checked although the gripper never touches them:
        // containers and food are put onto them, and an unreachable stove only showed as a run
        // that stalled on every attempt (issue 12).
        if o.kind == Kind::Wall {
            continue;
        }
        let distance = (o.centre() - shoulder).norm();
        if distance > robot.reach {
            return Err(Error::OutOfReach {
                origin: origin.to_owned(),
                line: o.line,
                object: o.name().to_owned(),
                distance,
                reach: robot.reach,
            });
        }
    }
    Ok(())
}

/// 20–40 cm above the table, over the bounding box of the objects the robot acts on.
fn default_start_region(objects: &[Object], table: &Table) -> StartRegion {
    let mut min = [f64::INFINITY; 2];
    let mut max = [f64::NEG_INFINITY; 2];
    for o in objects.iter().filter(|o| !matches!(o.kind, Kind::Wall)) {
        for k in 0..2 {
            min[k] = min[k].min(o.position[k]);
            max[k] = max[k].max(o.position[k]);
        }
    }
    if !min[0].is_finite() {
        min = table.min;
        max = table.max;
    }
    StartRegion { min: [min[0], min[1], table.top + 0.20], max: [max[0], max[1], table.top + 0.40] }
}
