//! Perturbations (paper experiment 2): external changes to the world during a run — an object
//! moved, the end-effector pushed away or held still, a stove switched, the sensor noise changed —
//! and schedules that say when they happen.
//!
//! A [`Schedule`] is a sequence: each entry's trigger is watched only once the entry before it has
//! fired, and each fires once. Triggers: a time, an action (phase, see [`crate::World::set_phase`])
//! having run for some seconds, or the end-effector coming within a distance of an object's
//! centre (optionally only during a phase). Every perturbation applied is reported as
//! [`crate::event::Event::Perturbed`].
//!
//! Schedule files (YAML):
//!
//! ```yaml
//! perturbations:
//!   - when: { phase: grasp, after: 1.0 }          # or { at: 2.5 } or { near: croissant, within: 0.1, phase: grasp }
//!     do: { move: { object: croissant, onto: stove2 } }     # or at: [x, y], or by: [dx, dy]
//!   - when: { at: 3.0 }
//!     do: { displace_end_effector: [0.10, 0.0, 0.05] }
//!   - when: { at: 4.0 }
//!     do: { hold_end_effector: 1.5 }                  # seconds
//!   - when: { at: 6.0 }
//!     do: { switch_stove: { stove: stove4, lit: false } }
//!   - when: { at: 7.0 }
//!     do: { set_noise: 0.005 }                        # metres
//! ```

use std::path::Path;

use nalgebra::{Vector2, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::event::Event;
use crate::object::{Kind, Object, ObjectId, Support};
use crate::rules::reach::clip_to_workspace;
use crate::scene::Scene;
use crate::shape::Shape;
use crate::world::World;

/// Where a moved object is put.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Placement {
    /// At this point of the table plane [x, y], resting on what lies there (else the table).
    At(Vector2<f64>),
    /// Centred on this object, resting on the topmost thing there (onto a stove that carries a
    /// pan means into the pan).
    Onto(ObjectId),
    /// Slid by this vector [dx, dy] from where it is, resting on what lies there.
    Shift(Vector2<f64>),
}

/// One external change to the world.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Perturbation {
    /// Move an object (with what rests on it); a held object is taken out of the gripper.
    MoveObject {
        /// The object moved.
        object: ObjectId,
        /// Where to.
        to: Placement,
    },
    /// Push the end-effector by a vector (clipped to the reach and the table), held object along.
    DisplaceEndEffector {
        /// The displacement, metres.
        by: Vector3<f64>,
    },
    /// Hold the end-effector and gripper still for this many seconds (the temporal perturbation).
    HoldEndEffector {
        /// How long, seconds.
        seconds: f64,
    },
    /// Switch a stove on or off.
    SwitchStove {
        /// The stove.
        stove: ObjectId,
        /// Lit or not.
        lit: bool,
    },
    /// Set the standard deviation of the position noise, metres.
    SetNoise {
        /// The new position noise σ, metres.
        sigma: f64,
    },
}

impl Perturbation {
    /// A one-line description with object names.
    pub fn describe(&self, objects: &[Object]) -> String {
        let name = |id: &ObjectId| objects.get(id.index()).map_or("?", |o| o.name());
        match self {
            Perturbation::MoveObject { object, to: Placement::Onto(target) } => {
                format!("moved {} onto {}", name(object), name(target))
            }
            Perturbation::MoveObject { object, to: Placement::At(xy) } => {
                format!("moved {} to ({:.3}, {:.3})", name(object), xy.x, xy.y)
            }
            Perturbation::MoveObject { object, to: Placement::Shift(by) } => {
                format!("slid {} by ({:.3}, {:.3})", name(object), by.x, by.y)
            }
            Perturbation::DisplaceEndEffector { by } => {
                format!("displaced the end-effector by ({:.3}, {:.3}, {:.3})", by.x, by.y, by.z)
            }
            Perturbation::HoldEndEffector { seconds } => {
                format!("held the end-effector still for {seconds:.2} s")
            }
            Perturbation::SwitchStove { stove, lit } => {
                format!("switched {} {}", name(stove), if *lit { "on" } else { "off" })
            }
            Perturbation::SetNoise { sigma } => format!("set the position noise to {sigma:.4} m"),
        }
    }
}

/// When a scheduled perturbation fires.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Trigger {
    /// At this time (seconds since the world started).
    At {
        /// Seconds since the world started.
        time: f64,
    },
    /// When the phase (action) `phase` has run for `seconds`.
    PhaseFor {
        /// The phase (action) name.
        phase: String,
        /// Seconds into it.
        seconds: f64,
    },
    /// When the end-effector is within `within` metres of the object's centre (during `phase`
    /// only, when given).
    Near {
        /// The object.
        object: ObjectId,
        /// The distance to its centre, metres.
        within: f64,
        /// Only during this phase, if given.
        phase: Option<String>,
    },
}

/// A perturbation and its trigger.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scheduled {
    /// When it fires.
    pub trigger: Trigger,
    /// What it does.
    pub perturbation: Perturbation,
}

/// A sequence of scheduled perturbations (see the module documentation).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Schedule {
    entries: Vec<Scheduled>,
}

/// The named schedules of the paper's experiment 2 (kitchen scene).
pub const SCHEDULE_NAMES: [&str; 2] = ["croissant-and-pan-moved", "displaced-and-moved-twice"];

/// Parameters of [`Schedule::random`].
#[derive(Debug, Clone, PartialEq)]
pub struct RandomPerturbations {
    /// How many perturbations.
    pub count: usize,
    /// They fire at times drawn uniformly in [`start`, `end`] seconds (of the phase, if given).
    pub start: f64,
    /// The end of that window, seconds.
    pub end: f64,
    /// Measure times from the start of this phase instead of the world's start.
    pub phase: Option<String>,
    /// Largest end-effector displacement, metres.
    pub max_displacement: f64,
}

impl Default for RandomPerturbations {
    fn default() -> Self {
        Self { count: 3, start: 0.5, end: 5.0, phase: None, max_displacement: 0.15 }
    }
}

impl Schedule {
    /// An empty schedule.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends an entry (it is watched once the previous ones have fired).
    pub fn push(&mut self, trigger: Trigger, perturbation: Perturbation) -> &mut Self {
        self.entries.push(Scheduled { trigger, perturbation });
        self
    }

    /// The entries, in order.
    pub fn entries(&self) -> &[Scheduled] {
        &self.entries
    }

    /// Whether the schedule has no entry.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// One of [`SCHEDULE_NAMES`], for a scene with the kitchen's objects.
    ///
    /// - `croissant-and-pan-moved` (Figure 9a): during `grasp`, when the end-effector comes within
    ///   10 cm of the croissant, the croissant is moved onto stove 2; during `release`, when the
    ///   end-effector comes within 15 cm of the pan, the pan is slid 6 cm (5 cm towards the robot,
    ///   3 cm to the left). In the paper the pan went from stove 4 to stove 1; here stove 1 holds
    ///   the dish and only stove 4 can be lit, and the pan must stay on a lit stove for the
    ///   croissant to go in (the PDDL's cookware rule), so it moves on its stove.
    /// - `displaced-and-moved-twice` (Figure 9b), all during `grasp`: within 12 cm of the croissant
    ///   it is moved onto stove 3; within 15 cm the end-effector is pushed 15 cm away (and 5 cm
    ///   up); within 12 cm the croissant is moved onto stove 2; within 15 cm the end-effector is
    ///   pushed 25 cm to the left; within 15 cm it is pushed back 8 cm and up 8 cm. In the paper
    ///   the second move went to stove 4, which holds the pan here: a croissant put into the pan
    ///   reached `cold_to_pan`'s goal without any grasp (issue 11), so it goes to the bare stove 2,
    ///   and the test's problem is the grasp itself (`grasp_croissant.pddl`).
    pub fn named(name: &str, scene: &Scene) -> Result<Schedule, Error> {
        let id = |n: &str| scene.require(n, &format!("schedule `{name}`"), 0);
        let near = |object, within, phase: &str| Trigger::Near {
            object,
            within,
            phase: Some(phase.to_owned()),
        };
        let mut s = Schedule::new();
        match name {
            "croissant-and-pan-moved" => {
                let (croissant, pan) = (id("croissant")?, id("pan")?);
                s.push(
                    near(croissant, 0.10, "grasp"),
                    Perturbation::MoveObject {
                        object: croissant,
                        to: Placement::Onto(id("stove2")?),
                    },
                );
                s.push(
                    near(pan, 0.15, "release"),
                    Perturbation::MoveObject {
                        object: pan,
                        to: Placement::Shift(Vector2::new(-0.05, 0.03)),
                    },
                );
            }
            "displaced-and-moved-twice" => {
                let croissant = id("croissant")?;
                let displace =
                    |x, y, z| Perturbation::DisplaceEndEffector { by: Vector3::new(x, y, z) };
                s.push(
                    near(croissant, 0.12, "grasp"),
                    Perturbation::MoveObject {
                        object: croissant,
                        to: Placement::Onto(id("stove3")?),
                    },
                );
                s.push(near(croissant, 0.15, "grasp"), displace(0.15, 0.0, 0.05));
                s.push(
                    near(croissant, 0.12, "grasp"),
                    Perturbation::MoveObject {
                        object: croissant,
                        to: Placement::Onto(id("stove2")?),
                    },
                );
                s.push(near(croissant, 0.15, "grasp"), displace(0.0, 0.25, 0.0));
                s.push(near(croissant, 0.15, "grasp"), displace(-0.08, 0.0, 0.08));
            }
            _ => {
                return Err(Error::UnknownName {
                    what: "perturbation schedule",
                    name: name.to_owned(),
                    known: SCHEDULE_NAMES.join(", "),
                });
            }
        }
        Ok(s)
    }

    /// A schedule drawn from `seed`: `count` perturbations at sorted random times, each one of
    ///
    /// - moving an object: a food or block onto a random stove or to a random point of the
    ///   scene's start region (on what lies there); a **container anywhere it fits**: to a
    ///   random spot of the table within the arm's reach where it touches nothing of the scene
    ///   as laid out (no stove: a kitchen domain's `fetch` and `set-on` carry it back by its
    ///   handle), or within 60% of the radius of its support when 100 draws find no such spot;
    /// - displacing the end-effector (up to `max_displacement`), holding it still (0.5–2 s),
    ///   switching a random stove, or setting the noise (0–5 mm).
    ///
    /// Kinds the scene has no objects for are not drawn.
    pub fn random(scene: &Scene, seed: u64, spec: &RandomPerturbations) -> Schedule {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let ids = |kinds: &[Kind]| -> Vec<ObjectId> {
            scene
                .objects()
                .iter()
                .enumerate()
                .filter(|(_, o)| kinds.contains(&o.kind()))
                .map(|(i, _)| ObjectId(i as u16))
                .collect()
        };
        let movable = ids(&[Kind::Food, Kind::Container, Kind::Block]);
        let stoves = ids(&[Kind::Stove]);
        let region = scene.start_region();
        let mut times: Vec<f64> = (0..spec.count)
            .map(|_| rng.random_range(spec.start..=spec.end.max(spec.start)))
            .collect();
        times.sort_by(f64::total_cmp);
        let mut s = Schedule::new();
        // Where this schedule has put containers so far: a later one must not land on them.
        let mut placed: Vec<(ObjectId, Vector2<f64>)> = Vec::new();
        for time in times {
            let perturbation = loop {
                match rng.random_range(0..5) {
                    0 if !movable.is_empty() => {
                        let object = movable[rng.random_range(0..movable.len())];
                        let o = &scene.objects()[object.index()];
                        let to = if o.kind() == Kind::Container {
                            let spot = anywhere_it_fits(scene, object, &placed, &mut rng);
                            placed.retain(|(id, _)| *id != object);
                            if let Some(Placement::At(xy)) = spot {
                                placed.push((object, xy));
                            }
                            spot.unwrap_or_else(|| within_support(scene, o, &mut rng))
                        } else if !stoves.is_empty() && rng.random_bool(0.5) {
                            Placement::Onto(stoves[rng.random_range(0..stoves.len())])
                        } else {
                            Placement::At(Vector2::new(
                                rng.random_range(region.min[0]..=region.max[0]),
                                rng.random_range(region.min[1]..=region.max[1]),
                            ))
                        };
                        break Perturbation::MoveObject { object, to };
                    }
                    1 => {
                        let length = rng.random_range(0.3..=1.0) * spec.max_displacement;
                        let v = Vector3::new(
                            crate::noise::standard_normal(&mut rng),
                            crate::noise::standard_normal(&mut rng),
                            crate::noise::standard_normal(&mut rng),
                        );
                        let by =
                            if v.norm() > 0.0 { v / v.norm() * length } else { Vector3::zeros() };
                        break Perturbation::DisplaceEndEffector { by };
                    }
                    2 => {
                        break Perturbation::HoldEndEffector {
                            seconds: rng.random_range(0.5..=2.0),
                        };
                    }
                    3 if !stoves.is_empty() => {
                        let stove = stoves[rng.random_range(0..stoves.len())];
                        break Perturbation::SwitchStove { stove, lit: rng.random_bool(0.5) };
                    }
                    4 => break Perturbation::SetNoise { sigma: rng.random_range(0.0..=0.005) },
                    _ => {}
                }
            };
            let trigger = match &spec.phase {
                Some(phase) => Trigger::PhaseFor { phase: phase.clone(), seconds: time },
                None => Trigger::At { time },
            };
            s.push(trigger, perturbation);
        }
        s
    }

    /// Reads a schedule file, resolving object names in `scene`.
    pub fn from_yaml_file(path: impl AsRef<Path>, scene: &Scene) -> Result<Schedule, Error> {
        let path = path.as_ref();
        let text = Error::read_text(path)?;
        Schedule::from_yaml_str(&text, &path.display().to_string(), scene)
    }

    /// Parses a schedule from YAML text (`origin` names it in errors).
    pub fn from_yaml_str(text: &str, origin: &str, scene: &Scene) -> Result<Schedule, Error> {
        let file: ScheduleFile =
            located_text::from_yaml(text).map_err(|e| Error::yaml(origin, e))?;
        let mut s = Schedule::new();
        for (n, entry) in file.perturbations.iter().enumerate() {
            use located_text::Step::{Index, Key};
            let line =
                located_text::locate(text, &[Key("perturbations"), Index(n)]).map_or(0, |p| p.line);
            let referrer = format!("perturbation {}", n + 1);
            let bad = |message: String| Error::InvalidValue {
                origin: origin.to_owned(),
                line,
                object: String::new(),
                message: format!("{referrer}: {message}"),
            };
            let lookup = |name: &str| {
                scene.require(name, &referrer, line).map_err(|e| match e {
                    Error::UnknownObject { line, referrer, name, known, .. } => {
                        Error::UnknownObject {
                            origin: origin.to_owned(),
                            line,
                            referrer,
                            name,
                            known,
                        }
                    }
                    other => other,
                })
            };
            let w = &entry.when;
            let non_negative = |what: &str, v: f64| {
                if v.is_finite() && v >= 0.0 {
                    Ok(v)
                } else {
                    Err(bad(format!("{what} must be ≥ 0, not {v}")))
                }
            };
            let trigger = match (w.at, &w.phase, w.after, &w.near, w.within) {
                (Some(time), None, None, None, None) => {
                    Trigger::At { time: non_negative("at", time)? }
                }
                (None, Some(phase), Some(after), None, None) => Trigger::PhaseFor {
                    phase: phase.clone(),
                    seconds: non_negative("after", after)?,
                },
                (None, phase, None, Some(near), Some(within)) => Trigger::Near {
                    object: lookup(near)?,
                    within: non_negative("within", within)?,
                    phase: phase.clone(),
                },
                _ => {
                    return Err(bad(
                        "`when` takes `{ at: SECONDS }`, `{ phase: ACTION, after: SECONDS }` or \
                         `{ near: OBJECT, within: METRES }` (optionally with `phase`)"
                            .to_owned(),
                    ));
                }
            };
            let perturbation = match &entry.action {
                Action::Move { object, onto, at, by } => {
                    let object = lookup(object)?;
                    let finite = |v: &[f64; 2]| v.iter().all(|c| c.is_finite());
                    let to = match (onto, at, by) {
                        (Some(target), None, None) => Placement::Onto(lookup(target)?),
                        (None, Some(xy), None) if finite(xy) => {
                            Placement::At(Vector2::new(xy[0], xy[1]))
                        }
                        (None, None, Some(d)) if finite(d) => {
                            Placement::Shift(Vector2::new(d[0], d[1]))
                        }
                        _ => {
                            return Err(bad(
                                "`move` takes one of `onto: OBJECT`, `at: [x, y]`, `by: [dx, dy]`"
                                    .to_owned(),
                            ));
                        }
                    };
                    Perturbation::MoveObject { object, to }
                }
                Action::DisplaceEndEffector(v) => {
                    if v.iter().any(|c| !c.is_finite()) {
                        return Err(bad("displacement must be finite".to_owned()));
                    }
                    Perturbation::DisplaceEndEffector { by: Vector3::from(*v) }
                }
                Action::HoldEndEffector(seconds) => Perturbation::HoldEndEffector {
                    seconds: non_negative("hold_end_effector", *seconds)?,
                },
                Action::SwitchStove { stove, lit } => {
                    let id = lookup(stove)?;
                    if scene.objects()[id.index()].kind() != Kind::Stove {
                        return Err(bad(format!("`{stove}` is not a stove")));
                    }
                    Perturbation::SwitchStove { stove: id, lit: *lit }
                }
                Action::SetNoise(sigma) => {
                    Perturbation::SetNoise { sigma: non_negative("set_noise", *sigma)? }
                }
            };
            s.push(trigger, perturbation);
        }
        Ok(s)
    }
}

/// Clearance a randomly placed container keeps from every other object, metres.
const PLACEMENT_CLEARANCE: f64 = 0.01;

/// A random spot of the table for container `id`: its footprint (grown by
/// [`PLACEMENT_CLEARANCE`]) overlaps no other object of the scene but its contents, nor another
/// container where the schedule has `placed` it; its centre and its handle are within the arm's
/// reach less 5 cm, and the handle is over the table. `None` when 100 draws find none.
fn anywhere_it_fits(
    scene: &Scene,
    id: ObjectId,
    placed: &[(ObjectId, Vector2<f64>)],
    rng: &mut ChaCha8Rng,
) -> Option<Placement> {
    let objects = scene.objects();
    let container = &objects[id.index()];
    let radius = container.shape().bounding_radius();
    let footprint = crate::shape::Footprint::Circle(radius + PLACEMENT_CLEARANCE);
    let handle = container.shape().handle().unwrap_or_default();
    let (table, robot) = (scene.table(), scene.robot());
    let shoulder = Vector3::from(robot.shoulder);
    let (x_min, x_max) = (table.min[0] - handle.x, table.max[0] - radius);
    let (y_min, y_max) = (table.min[1] + radius, table.max[1] - radius);
    if x_min >= x_max || y_min >= y_max {
        return None;
    }
    let within_reach = |p: Vector3<f64>| (p - shoulder).norm() <= robot.reach - 0.05;
    (0..100).find_map(|_| {
        let xy = Vector2::new(rng.random_range(x_min..=x_max), rng.random_range(y_min..=y_max));
        let centre = Vector3::new(xy.x, xy.y, table.top);
        let fits = within_reach(centre)
            && within_reach(centre + handle)
            && objects.iter().enumerate().all(|(j, other)| {
                j == id.index()
                    || other.support() == Support::Object(id)
                    || footprint.separation(xy, &other.shape().footprint(), other.xy()).is_none()
            })
            && placed.iter().all(|&(j, at)| {
                j == id
                    || (at - xy).norm()
                        > radius
                            + objects[j.index()].shape().bounding_radius()
                            + PLACEMENT_CLEARANCE
            });
        fits.then_some(Placement::At(xy))
    })
}

/// Where a random move puts a container when it fits nowhere else: a random point within 60% of
/// the supporting radius of what it stands on in the scene (so it stays there), or a slide of up
/// to 5 cm on the table.
fn within_support(scene: &Scene, container: &Object, rng: &mut ChaCha8Rng) -> Placement {
    let mut in_disc = |radius: f64| {
        // Uniform over the disc: the square root of a uniform radius fraction.
        let r = radius * rng.random_range(0.0..=1.0f64).sqrt();
        let angle = rng.random_range(-std::f64::consts::PI..=std::f64::consts::PI);
        Vector2::new(r * angle.cos(), r * angle.sin())
    };
    match container.support() {
        Support::Object(s) => {
            let base = &scene.objects()[s.index()];
            let radius = match *base.shape() {
                Shape::Cylinder { radius, .. } | Shape::Button { radius, .. } => radius,
                Shape::Container { radius, wall, .. } => radius - wall,
                Shape::Box { size } => size[0].min(size[1]) / 2.0,
            };
            Placement::At(base.xy() + in_disc(0.6 * radius))
        }
        _ => Placement::Shift(in_disc(0.05)),
    }
}

/// A perturbation schedule file (`planner run --perturb FILE`): entries fire in order, each once,
/// when its trigger holds after the one before it fired.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(title = "perturbation schedule")]
struct ScheduleFile {
    /// The entries, in the order they fire.
    perturbations: Vec<Entry>,
}

/// One perturbation and its trigger.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct Entry {
    /// When it fires: `at` alone, `phase` with `after`, or `near` with `within` (and optionally
    /// `phase`).
    when: When,
    /// What it does, as a one-key mapping (`move: {object: croissant, onto: stove2}`).
    #[serde(rename = "do", with = "serde_yaml::with::singleton_map")]
    #[schemars(with = "Action")] // externally tagged: the one-key mapping singleton_map reads
    action: Action,
}

/// A trigger; which keys go together is in [`Entry::when`].
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct When {
    /// Simulated time since the run started, seconds.
    at: Option<f64>,
    /// An action (phase) by name, such as `grasp`.
    phase: Option<String>,
    /// Seconds the phase has run.
    after: Option<f64>,
    /// An object: fires when the end-effector comes within `within` of its centre.
    near: Option<String>,
    /// The distance for `near`, metres.
    within: Option<f64>,
}

/// A perturbation.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
enum Action {
    /// Moves an object: `onto` another (centred on it), `at` a place [x, y], or `by` an offset
    /// [dx, dy], metres; give one.
    Move {
        /// The object moved.
        object: String,
        /// The object it is put on or in.
        #[serde(default)]
        onto: Option<String>,
        /// Where it is put, [x, y], metres.
        #[serde(default)]
        at: Option<[f64; 2]>,
        /// How far it is shifted, [dx, dy], metres.
        #[serde(default)]
        by: Option<[f64; 2]>,
    },
    /// Pushes the end-effector by [dx, dy, dz], metres (clipped to the arm's workspace).
    DisplaceEndEffector([f64; 3]),
    /// Holds the end-effector still for this many seconds, whatever it is commanded.
    HoldEndEffector(f64),
    /// Switches a stove on or off.
    SwitchStove {
        /// The stove.
        stove: String,
        /// Lit or not.
        lit: bool,
    },
    /// Sets the standard deviation of the sensor noise, metres.
    SetNoise(f64),
}

/// The JSON Schema of perturbation schedule files, generated from the types the loader reads.
/// `planner schema perturbation` prints it.
pub fn perturbation_schema() -> serde_json::Value {
    schemars::schema_for!(ScheduleFile).to_value()
}

/// A schedule installed in a world: which entry is next, and whether the running phase is the one
/// it waits for (computed when the phase changes, so that steps compare no strings).
#[derive(Debug, Clone, Default)]
pub(crate) struct ArmedSchedule {
    entries: Vec<Scheduled>,
    next: usize,
    phase_matches: bool,
}

impl ArmedSchedule {
    pub(crate) fn new(schedule: Schedule, phase: Option<&str>) -> Self {
        let mut armed = Self { entries: schedule.entries, next: 0, phase_matches: false };
        armed.set_phase(phase);
        armed
    }

    pub(crate) fn set_phase(&mut self, phase: Option<&str>) {
        self.phase_matches = match self.entries.get(self.next).map(|e| &e.trigger) {
            Some(Trigger::PhaseFor { phase: wanted, .. })
            | Some(Trigger::Near { phase: Some(wanted), .. }) => phase == Some(wanted.as_str()),
            _ => false,
        };
    }

    /// How many entries have fired.
    pub(crate) fn fired(&self) -> usize {
        self.next
    }
}

impl World {
    /// Fires the schedule's next entries while their triggers hold.
    pub(crate) fn fire_due_perturbations(&mut self) {
        let now = self.time();
        let slack = self.time_step / 2.0;
        while let Some(entry) = self.schedule.entries.get(self.schedule.next) {
            let due = match &entry.trigger {
                Trigger::At { time } => now >= time - slack,
                Trigger::PhaseFor { seconds, .. } => {
                    self.schedule.phase_matches && now - self.phase_started >= seconds - slack
                }
                Trigger::Near { object, within, phase } => {
                    (phase.is_none() || self.schedule.phase_matches)
                        && (self.objects[object.index()].centre() - self.ee.position).norm()
                            <= *within
                }
            };
            if !due {
                break;
            }
            let perturbation = entry.perturbation;
            self.schedule.next += 1;
            let phase = self.phase.take();
            self.schedule.set_phase(phase.as_deref());
            self.phase = phase;
            self.apply_perturbation(&perturbation);
        }
    }

    /// How many entries of the installed schedule have fired.
    pub fn perturbations_fired(&self) -> usize {
        self.schedule.fired()
    }

    pub(crate) fn apply_perturbation(&mut self, perturbation: &Perturbation) {
        self.events.push(Event::Perturbed { perturbation: *perturbation });
        match *perturbation {
            Perturbation::MoveObject { object, to } => {
                if self.ee.attached == Some(object) {
                    self.ee.attached = None;
                }
                let xy = match to {
                    Placement::At(xy) => xy,
                    Placement::Onto(target) => self.objects[target.index()].xy(),
                    Placement::Shift(by) => self.objects[object.index()].xy() + by,
                };
                self.settle_at(object, xy);
            }
            Perturbation::DisplaceEndEffector { by } => {
                self.ee.position =
                    clip_to_workspace(self.ee.position + by, &self.robot, self.table.top);
                self.carry_attached();
            }
            Perturbation::HoldEndEffector { seconds } => {
                self.ee.held_until = self.time() + seconds;
            }
            Perturbation::SwitchStove { stove, lit } => {
                self.objects[stove.index()].lit = lit;
                self.events.push(Event::StoveSwitched { stove, lit });
            }
            Perturbation::SetNoise { sigma } => self.noise.sigma = sigma,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn random_moves_put_containers_where_they_fit_and_food_anywhere() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../domains/kitchen/scene.yaml");
        let scene = Scene::from_yaml_file(path).unwrap();
        let spec = RandomPerturbations { count: 6, ..RandomPerturbations::default() };
        let (mut containers, mut food_off) = (0, 0);
        for seed in 0..200 {
            for entry in Schedule::random(&scene, seed, &spec).entries() {
                let Perturbation::MoveObject { object, .. } = entry.perturbation else { continue };
                let mut world = World::new(&scene, seed);
                world.apply(&entry.perturbation);
                let (before, after) = (&scene.objects()[object.index()], world.object(object));
                match before.kind() {
                    Kind::Container => {
                        containers += 1;
                        // On the table, clear of every stove, the button and the other
                        // container, its handle over the table and within reach.
                        assert_eq!(after.support(), Support::Table, "{:?}", entry.perturbation);
                        let r = after.shape().bounding_radius();
                        for other in world.objects() {
                            if other.name() == after.name()
                                || other.support() == Support::Object(object)
                            {
                                continue;
                            }
                            let gap = (other.xy() - after.xy()).norm()
                                - other.shape().bounding_radius()
                                - r;
                            assert!(gap > 0.0, "{} touches {}", after.name(), other.name());
                        }
                        let handle = after.handle().unwrap();
                        assert!(handle.x >= scene.table().min[0]);
                        let shoulder = Vector3::from(scene.robot().shoulder);
                        assert!((handle - shoulder).norm() <= scene.robot().reach);
                    }
                    Kind::Food => food_off += usize::from(after.support() != before.support()),
                    _ => {}
                }
            }
        }
        assert!(containers > 50 && food_off > 50, "{containers} {food_off}");
    }
}
