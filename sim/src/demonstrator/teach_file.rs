//! Teaching files (`demos/<skill>/teach.yaml`): a new skill's demonstrations described as data,
//! which the scripted teacher performs in the simulator, so that teaching a skill needs no Rust.
//!
//! ```yaml
//! # demos/place/teach.yaml: put the held croissant down on the bare stove 2.
//! reference: stove2            # points are measured from this object; recorded as `target`
//! effect: placed               # the effect label ("{reference}" stands for the reference's name)
//! person:                      # how persons differ (these are the defaults)
//!   speed: [0.12, 0.20]        # mean speed of a segment, m/s, drawn per demonstration
//!   tremor: [0.0003, 0.0007]   # standard deviation of the hand's tremor, metres
//! setup:                       # unrecorded, in order, before each demonstration
//!   - hold: croissant          # the gripper closes on the food where it lies
//!   - start: random            # or [x, y, z], or { above: [x, y, z] } from the reference
//! aim: 0.005                   # one offset (± metres, table plane) shared by every point
//! moves:                       # recorded, in order
//!   - to: [0, 0, [0.10, 0.14]] # a [low, high] pair is drawn per demonstration
//!     jitter: 0.01             # this point's own offset, ± metres in the table plane
//!   - to: [0, 0, 0.035]        # from the reference's top (from: top | centre | base | world)
//!   - dwell: [0.3, 0.45]       # seconds in place
//!     gripper: open            # open | closed | 0..100; a move keeps the gripper as it was
//!   - to: [0, 0, 0.12]
//! expect: { rests_on: { object: croissant, on: stove2 } }   # or holding: X, toggled: STOVE
//! variants:                    # optional: demonstration i uses variant i mod their number,
//!   - {}                       # which replaces reference, effect, setup or expect
//!   - { setup: [ { switch: { stove: stove4, lit: true } }, { hold: croissant }, { start: random } ] }
//! ```
//!
//! Every setup step: `hold: X` (the end-effector is put at the food's centre, or at a
//! container's handle, and the gripper closes there, unrecorded; `hold: { object: X, off: [x, y,
//! z] }` takes it that far off, up to 2 cm, as a person's grip varies), `put: { object: X, onto:
//! Y }` or `put: { object: X, at: [x, y] }` (ranges allowed), `switch: { stove: S, lit: true }`,
//! `wait: SECONDS` (the world runs on, the arm still, e.g. to heat food on a lit stove), `start:
//! random | [x, y, z] | { above: [x, y, z] } | { lift: H }` (the end-effector jumps there, a held
//! object along).
//!
//! A point is measured `from:` the reference's `top` centre (the default), its `centre`, its
//! `base`, its `handle` (a container's, 3 cm beyond its rim towards the robot, at rim height),
//! `held_base` (where the end-effector must be for the held object's base to be at the point:
//! one file sets down a dish and a pan alike) or `world` (absolute).
//!
//! `reference_point: handle` (default `base`) records `target` at the reference's handle instead
//! of its position, for a skill bound with the same key in `skills.yaml` (the kitchen's `fetch`).
//! A demonstration whose setup holds an object also records that object as `held`, which a
//! skill bound with `tool:` measures its relation from (the kitchen's `set-on`).
//!
//! Values drawn per demonstration come from its own random stream, in this order: the person
//! (speed, tremor), the setup's start pose, then each move's values in file order (the three
//! coordinates; at the first point, the aim; the jitter; the dwell), then the tremor while it
//! moves; so the same file, seed and index give the same demonstration byte for byte. The points are where the
//! end-effector goes: a held object keeps its offset below it (the shipped kitchen's croissant
//! hangs 2.2 cm under the end-effector when taken at its centre, see `demos/README.md`).

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::object::{Kind, ObjectId};
use crate::reference_point::ReferencePoint;
use crate::scene::Scene;

/// A number, or a `[low, high]` range drawn uniformly for each demonstration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum Amount {
    /// The same value in every demonstration.
    Fixed(f64),
    /// Drawn uniformly in `[low, high]` for each demonstration.
    Range([f64; 2]),
}

impl Amount {
    /// Whether the value is finite and the range ordered.
    fn is_valid(&self) -> bool {
        match *self {
            Amount::Fixed(v) => v.is_finite(),
            Amount::Range([low, high]) => low.is_finite() && high.is_finite() && low <= high,
        }
    }

    /// Whether every value it can take lies in `low..=high`.
    fn within(&self, low: f64, high: f64) -> bool {
        match *self {
            Amount::Fixed(v) => (low..=high).contains(&v),
            Amount::Range([a, b]) => (low..=high).contains(&a) && (low..=high).contains(&b),
        }
    }
}

/// How the persons who demonstrate differ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Person {
    /// The mean speed of a segment, m/s: `[low, high]`, drawn per demonstration.
    pub speed: [f64; 2],
    /// The standard deviation of the hand's tremor, metres: `[low, high]`.
    pub tremor: [f64; 2],
}

impl Default for Person {
    /// The shipped skills' persons: 0.12-0.20 m/s, 0.3-0.7 mm of tremor.
    fn default() -> Self {
        Self { speed: [0.12, 0.20], tremor: [0.0003, 0.0007] }
    }
}

/// Where a setup's `start` puts the end-effector.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum StartSpec {
    /// `random`: a pose drawn in the scene's start region (20-40 cm above the kitchen).
    Named(StartName),
    /// `[x, y, z]`: this point of the robot's base frame.
    At([Amount; 3]),
    /// `{ above: [x, y, z] }`: this offset from the reference's top centre.
    Above {
        /// The offset, metres.
        above: [Amount; 3],
    },
    /// `{ lift: H }`: this many metres straight up from where the end-effector is.
    Lift {
        /// The lift, metres.
        lift: Amount,
    },
}

/// The named start poses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum StartName {
    /// A pose drawn uniformly in the scene's `start_region`.
    Random,
}

/// `put`: an object moved (with what rests on it) before the demonstration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Put {
    /// The object moved.
    pub object: String,
    /// Centred on this object (into it, for a container).
    #[serde(default)]
    pub onto: Option<String>,
    /// At this point of the table plane `[x, y]` (each may be a range), resting on what lies
    /// there.
    #[serde(default)]
    pub at: Option<[Amount; 2]>,
}

/// `hold`: an object's name, or `{ object: X, off: [x, y, z] }`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum HoldSpec {
    /// Taken exactly at its centre (a food) or handle (a container).
    Exact(String),
    /// Taken this far from there, metres (each may be a range).
    Off {
        /// The object.
        object: String,
        /// The grip's offset from the centre or handle.
        off: [Amount; 3],
    },
}

/// `switch`: a stove switched on or off before the demonstration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Switch {
    /// The stove.
    pub stove: String,
    /// Lit or not.
    pub lit: bool,
}

/// One unrecorded step of the setup before a demonstration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum SetupStep {
    /// The gripper closes on this object where it lies: a food at its centre, a container by its
    /// handle, or that point shifted by `off` (a person's grip is not exact).
    Hold(HoldSpec),
    /// An object is moved.
    Put(Put),
    /// A stove is switched.
    Switch(Switch),
    /// The world runs on for this many seconds, the arm still (food heats on a lit stove).
    Wait(f64),
    /// The end-effector jumps to this pose, a held object along.
    Start(StartSpec),
}

/// What a point is measured from.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum PointFrame {
    /// The centre of the reference's top face.
    #[default]
    Top,
    /// The reference's centre.
    Centre,
    /// The centre of the reference's base.
    Base,
    /// The reference's handle (a container's, `HANDLE_REACH` beyond its rim towards the robot).
    Handle,
    /// Where the end-effector must be for the held object's base centre to be at this offset
    /// from the reference's top centre (to set a carried pan down on a stove, whatever its size).
    HeldBase,
    /// The robot's base frame (absolute coordinates).
    World,
}

/// The gripper during a move.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum GripperSpec {
    /// `open` (100) or `closed` (0).
    Named(GripperName),
    /// An openness from 0 (closed) to 100 (open).
    Openness(f64),
}

/// The named gripper openings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum GripperName {
    /// Openness 100.
    Open,
    /// Openness 0.
    Closed,
}

impl GripperSpec {
    /// The openness, 0 to 100.
    pub fn openness(self) -> f64 {
        match self {
            GripperSpec::Named(GripperName::Open) => 100.0,
            GripperSpec::Named(GripperName::Closed) => 0.0,
            GripperSpec::Openness(o) => o,
        }
    }
}

/// One recorded piece of the movement: `to` a point, or `dwell` in place.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TaughtMove {
    /// Minimum-jerk to this point `[x, y, z]`, metres from `from`.
    #[serde(default)]
    pub to: Option<[Amount; 3]>,
    /// What `to` is measured from (default: the reference's top centre).
    #[serde(default)]
    pub from: PointFrame,
    /// This point's own offset in the table plane, up to ± this many metres.
    #[serde(default)]
    pub jitter: Option<Amount>,
    /// Stay in place for this many seconds.
    #[serde(default)]
    pub dwell: Option<Amount>,
    /// The gripper during the move (default: as it was).
    #[serde(default)]
    pub gripper: Option<GripperSpec>,
}

/// `rests_on`: an object resting on or in another.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RestsOn {
    /// The object that rests.
    pub object: String,
    /// What it rests on (or in).
    pub on: String,
}

/// What every demonstration must have achieved; one that did not is an error, not a demo.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Expect {
    /// The gripper holds this object (a food, or a container by its handle).
    Holding(String),
    /// The object rests on (or in) the other.
    RestsOn(RestsOn),
    /// This stove was switched (on if it was off, off if it was on).
    Toggled(String),
}

/// A variant of the demonstrations: what it replaces of the file's own keys.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Variant {
    /// Replaces `reference`.
    #[serde(default)]
    pub reference: Option<String>,
    /// Replaces `effect`.
    #[serde(default)]
    pub effect: Option<String>,
    /// Replaces `setup`.
    #[serde(default)]
    pub setup: Option<Vec<SetupStep>>,
    /// Replaces `expect`.
    #[serde(default)]
    pub expect: Option<Expect>,
}

/// A teaching file as written (see the module documentation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(title = "teach.yaml")]
pub struct TeachFile {
    /// The object the points are measured from; every sample records its position as `target`.
    pub reference: String,
    /// The point of the reference that `target` records: `base` (its position, the default) or
    /// `handle` (a container's handle, for a skill that takes it there); bind the skill with
    /// the same `reference_point` in skills.yaml.
    #[serde(default)]
    pub reference_point: ReferencePoint,
    /// The effect label of the demonstrations; `{reference}` stands for the reference's name.
    pub effect: String,
    /// How the persons who demonstrate differ.
    #[serde(default)]
    pub person: Person,
    /// Unrecorded steps before each demonstration, in order.
    #[serde(default)]
    pub setup: Vec<SetupStep>,
    /// One offset in the table plane, up to ± this many metres, shared by every point of a
    /// demonstration: where this person aims.
    #[serde(default)]
    pub aim: Option<Amount>,
    /// The recorded movement, in order.
    pub moves: Vec<TaughtMove>,
    /// What each demonstration must achieve.
    pub expect: Expect,
    /// Demonstration `i` uses variant `i mod n` (none: every demonstration is alike).
    #[serde(default)]
    pub variants: Vec<Variant>,
}

/// The JSON Schema of teaching files (`planner schema teach`).
pub fn teach_schema() -> serde_json::Value {
    schemars::schema_for!(TeachFile).to_value()
}

/// A setup step with its objects found in the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Setup {
    Hold(ObjectId, [Amount; 3]),
    PutOnto(ObjectId, ObjectId),
    PutAt(ObjectId, [Amount; 2]),
    Switch(ObjectId, bool),
    Wait(f64),
    Start(StartSpec),
}

/// The expected effect with its objects found in the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Expected {
    Holding(ObjectId),
    RestsOn(ObjectId, ObjectId),
    Toggled(ObjectId),
}

/// One variant of the demonstrations, resolved.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct TaughtVariant {
    pub(super) reference: ObjectId,
    pub(super) effect: String,
    pub(super) setup: Vec<Setup>,
    pub(super) expect: Expected,
}

/// A move, checked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Step {
    To { point: [Amount; 3], from: PointFrame, jitter: Option<Amount>, openness: Option<f64> },
    Dwell { seconds: Amount, openness: Option<f64> },
}

/// A teaching file read and checked against a scene: what [`crate::demonstrator::demonstrate_taught`] performs.
#[derive(Debug, Clone, PartialEq)]
pub struct Teaching {
    pub(super) skill: String,
    pub(super) origin: String,
    pub(super) person: Person,
    pub(super) aim: Option<Amount>,
    pub(super) reference_point: ReferencePoint,
    pub(super) steps: Vec<Step>,
    /// At least one: the file's own keys when it has no variants.
    pub(super) variants: Vec<TaughtVariant>,
}

impl Teaching {
    /// Reads the teaching file of `skill` and checks it against `scene`.
    ///
    /// # Errors
    /// An unreadable file ([`Error::Io`]), YAML that does not parse or has unknown keys
    /// ([`Error::Yaml`], with line and column), a name the scene lacks ([`Error::UnknownObject`])
    /// or an impossible value ([`Error::InvalidValue`]), each at its line.
    pub fn from_yaml_file(
        path: impl AsRef<Path>,
        skill: &str,
        scene: &Scene,
    ) -> Result<Teaching, Error> {
        let path = path.as_ref();
        let text = Error::read_text(path)?;
        Teaching::from_yaml_str(&text, &path.display().to_string(), skill, scene)
    }

    /// As [`Teaching::from_yaml_file`], from text; `origin` names it in messages.
    ///
    /// ```
    /// let scene = sim::Scene::from_yaml_file("../domains/kitchen/scene.yaml")?;
    /// let text = "reference: button\neffect: pressed\nsetup: [ { start: random } ]\n\
    ///             moves: [ { to: [0, 0, 0.1] }, { to: [0, 0, -0.001] }, { to: [0, 0, 0.1] } ]\n\
    ///             expect: { toggled: stove4 }\n";
    /// let teaching = sim::demonstrator::Teaching::from_yaml_str(text, "teach.yaml", "poke", &scene)?;
    /// let demos = sim::demonstrator::demonstrate_taught(&scene, &teaching, 0, 2, 7)?;
    /// assert_eq!(demos[1].demonstration.origin, "poke-1");
    /// assert_eq!(demos[1].demonstration.effect, "pressed");
    /// // A name the scene lacks is an error at its line.
    /// let typo = text.replace("stove4", "stove9");
    /// let error = sim::demonstrator::Teaching::from_yaml_str(&typo, "teach.yaml", "poke", &scene).unwrap_err();
    /// assert!(error.to_string().starts_with("teach.yaml:5: "), "{error}");
    /// # Ok::<(), sim::Error>(())
    /// ```
    pub fn from_yaml_str(
        text: &str,
        origin: &str,
        skill: &str,
        scene: &Scene,
    ) -> Result<Teaching, Error> {
        // Steps and expectations are one-key mappings (`hold: croissant`), which the YAML
        // library reads as enums only through singleton_map (it expects `!hold` tags otherwise).
        let file: TeachFile = located_text::from_yaml_with(text, |d| {
            serde_yaml::with::singleton_map_recursive::deserialize(d)
        })
        .map_err(|e| Error::yaml(origin, e))?;
        let uses_handle = file.reference_point == ReferencePoint::Handle
            || file.moves.iter().any(|m| m.from == PointFrame::Handle);
        let checker = Checker { text, origin, scene, uses_handle };
        checker.teaching(file, skill)
    }

    /// The skill's name: its demonstrations are `<skill>-<i>`.
    pub fn skill(&self) -> &str {
        &self.skill
    }
}

/// Resolves names and checks values, reporting each at its line.
struct Checker<'a> {
    text: &'a str,
    origin: &'a str,
    scene: &'a Scene,
    /// Some move is `from: handle`: every variant's reference must be a container.
    uses_handle: bool,
}

impl Checker<'_> {
    fn teaching(&self, file: TeachFile, skill: &str) -> Result<Teaching, Error> {
        let person = file.person;
        let speed_ok = Amount::Range(person.speed).is_valid() && person.speed[0] > 0.0;
        let tremor_ok = Amount::Range(person.tremor).is_valid() && person.tremor[0] >= 0.0;
        if !speed_ok || !tremor_ok || person.tremor[1] > 0.01 {
            return Err(self.invalid(
                "person",
                "speed must be a [low, high] of positive m/s and tremor a [low, high] of 0 to 0.01 m",
            ));
        }
        if let Some(aim) = file.aim
            && !(aim.is_valid() && aim.within(0.0, 0.1))
        {
            return Err(self.invalid("aim", "the aim is an offset of 0 to 0.1 m"));
        }
        if file.moves.is_empty() {
            return Err(self.invalid("moves", "a demonstration needs at least one move"));
        }
        let steps = file
            .moves
            .iter()
            .enumerate()
            .map(|(i, m)| self.step(i, m))
            .collect::<Result<Vec<_>, _>>()?;
        let base = Variant {
            reference: Some(file.reference),
            effect: Some(file.effect),
            setup: Some(file.setup),
            expect: Some(file.expect),
        };
        let variants =
            if file.variants.is_empty() { vec![Variant::default()] } else { file.variants };
        let variants = variants
            .into_iter()
            .map(|v| {
                self.variant(Variant {
                    reference: v.reference.or_else(|| base.reference.clone()),
                    effect: v.effect.or_else(|| base.effect.clone()),
                    setup: v.setup.or_else(|| base.setup.clone()),
                    expect: v.expect.or_else(|| base.expect.clone()),
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Teaching {
            skill: skill.to_owned(),
            origin: self.origin.to_owned(),
            person,
            aim: file.aim,
            reference_point: file.reference_point,
            steps,
            variants,
        })
    }

    fn step(&self, index: usize, m: &TaughtMove) -> Result<Step, Error> {
        let line = item_line(self.text, "moves", index);
        let invalid = |message: String| Error::InvalidValue {
            origin: self.origin.to_owned(),
            line,
            object: String::new(),
            message: format!("move {}: {message}", index + 1),
        };
        let openness = match m.gripper {
            Some(g) if !(0.0..=100.0).contains(&g.openness()) => {
                return Err(invalid("the gripper's openness is 0 (closed) to 100 (open)".into()));
            }
            g => g.map(GripperSpec::openness),
        };
        if let Some(jitter) = m.jitter
            && !(jitter.is_valid() && jitter.within(0.0, 0.1))
        {
            return Err(invalid("jitter is an offset of 0 to 0.1 m".into()));
        }
        match (m.to, m.dwell) {
            (Some(point), None) => {
                if !point.iter().all(Amount::is_valid) {
                    return Err(invalid(
                        "a coordinate must be a finite number or an ordered [low, high]".into(),
                    ));
                }
                // The reference lies within the arm's reach of the shoulder, so no point farther
                // from it than twice the reach can be reached: a larger offset is a typo, and
                // the teacher would record a demonstration that does not follow the file.
                let bound = 2.0 * self.scene.robot().reach;
                if !point.iter().all(|a| a.within(-bound, bound)) {
                    return Err(invalid(format!(
                        "a coordinate of `to` is an offset from the reference within ±{bound} m \
                         (twice the arm's reach)"
                    )));
                }
                Ok(Step::To { point, from: m.from, jitter: m.jitter, openness })
            }
            (None, Some(seconds)) => {
                if !(seconds.is_valid() && seconds.within(0.0, 60.0)) {
                    return Err(invalid("a dwell lasts 0 to 60 s".into()));
                }
                if m.jitter.is_some() || m.from != PointFrame::Top {
                    return Err(invalid(
                        "a dwell stays in place: it takes no jitter or from".into(),
                    ));
                }
                Ok(Step::Dwell { seconds, openness })
            }
            _ => Err(invalid("give either `to: [x, y, z]` or `dwell: SECONDS`".into())),
        }
    }

    fn variant(&self, v: Variant) -> Result<TaughtVariant, Error> {
        // The base keys are required by the file's type, so every field is present here.
        let (Some(reference), Some(effect), Some(setup), Some(expect)) =
            (v.reference, v.effect, v.setup, v.expect)
        else {
            return Err(self.invalid("reference", "a variant lacks a key the file must give"));
        };
        let reference_id = self.object(&reference, "reference")?;
        let kind = self.scene.objects()[reference_id.index()].kind();
        if kind != Kind::Container && self.uses_handle {
            return Err(self.invalid_at(
                &reference,
                &format!(
                    "a move is `from: handle` or the reference point is its handle, but \
                     `{reference}` is a {}, not a container",
                    kind.as_str()
                ),
            ));
        }
        let effect = effect.replace("{reference}", &reference);
        let setup = setup.iter().map(|s| self.setup(s)).collect::<Result<Vec<_>, _>>()?;
        let expect = match &expect {
            Expect::Holding(object) => Expected::Holding(self.graspable(object, "expect")?),
            Expect::RestsOn(r) => {
                Expected::RestsOn(self.object(&r.object, "expect")?, self.object(&r.on, "expect")?)
            }
            Expect::Toggled(stove) => {
                Expected::Toggled(self.object_of(stove, Kind::Stove, "expect")?)
            }
        };
        Ok(TaughtVariant { reference: reference_id, effect, setup, expect })
    }

    fn setup(&self, step: &SetupStep) -> Result<Setup, Error> {
        Ok(match step {
            SetupStep::Hold(HoldSpec::Exact(object)) => {
                Setup::Hold(self.graspable(object, "hold")?, [Amount::Fixed(0.0); 3])
            }
            SetupStep::Hold(HoldSpec::Off { object, off }) => {
                if !off.iter().all(|a| a.is_valid() && a.within(-0.02, 0.02)) {
                    return Err(self.invalid_at(
                        object,
                        "hold: `off` is at most 2 cm along each axis (the gripper's tolerance is \
                         2.5 cm)",
                    ));
                }
                Setup::Hold(self.graspable(object, "hold")?, *off)
            }
            SetupStep::Put(put) => {
                let object = self.object(&put.object, "put")?;
                match (&put.onto, put.at) {
                    (Some(onto), None) => Setup::PutOnto(object, self.object(onto, "put")?),
                    (None, Some(at)) if at.iter().all(Amount::is_valid) => Setup::PutAt(object, at),
                    _ => {
                        return Err(self.invalid_at(
                            &put.object,
                            "put takes `onto: OBJECT` or `at: [x, y]` (finite), one of them",
                        ));
                    }
                }
            }
            SetupStep::Switch(s) => {
                Setup::Switch(self.object_of(&s.stove, Kind::Stove, "switch")?, s.lit)
            }
            SetupStep::Wait(seconds) => {
                if !(0.0..=600.0).contains(seconds) {
                    return Err(self.invalid("wait", "a wait lasts 0 to 600 s"));
                }
                Setup::Wait(*seconds)
            }
            SetupStep::Start(spec) => {
                let valid = match spec {
                    StartSpec::Named(StartName::Random) => true,
                    StartSpec::At(p) | StartSpec::Above { above: p } => {
                        p.iter().all(Amount::is_valid)
                    }
                    StartSpec::Lift { lift } => lift.is_valid(),
                };
                if !valid {
                    return Err(self.invalid("start", "a start coordinate must be finite"));
                }
                Setup::Start(*spec)
            }
        })
    }

    /// The scene's object `name`, to which `referrer` refers.
    fn object(&self, name: &str, referrer: &str) -> Result<ObjectId, Error> {
        self.scene.object_id(name).ok_or_else(|| Error::UnknownObject {
            origin: self.origin.to_owned(),
            line: word_line(self.text, name),
            referrer: referrer.to_owned(),
            name: name.to_owned(),
            known: self.scene.objects().iter().map(|o| o.name()).collect::<Vec<_>>().join(", "),
        })
    }

    /// As [`Checker::object`], and the object must be of `kind`.
    fn object_of(&self, name: &str, kind: Kind, referrer: &str) -> Result<ObjectId, Error> {
        let id = self.object(name, referrer)?;
        let actual = self.scene.objects()[id.index()].kind();
        if actual != kind {
            return Err(self.invalid_at(
                name,
                &format!("{referrer} needs a {}, `{name}` is a {}", kind.as_str(), actual.as_str()),
            ));
        }
        Ok(id)
    }

    /// The scene's object `name`, which the gripper can take: a food or a container.
    fn graspable(&self, name: &str, referrer: &str) -> Result<ObjectId, Error> {
        let id = self.object(name, referrer)?;
        let kind = self.scene.objects()[id.index()].kind();
        if !matches!(kind, Kind::Food | Kind::Container) {
            return Err(self.invalid_at(
                name,
                &format!(
                    "{referrer} needs a food or a container (by its handle), `{name}` is a {}",
                    kind.as_str()
                ),
            ));
        }
        Ok(id)
    }

    /// An impossible value under the top-level `key`.
    fn invalid(&self, key: &str, message: &str) -> Error {
        Error::InvalidValue {
            origin: self.origin.to_owned(),
            line: word_line(self.text, key),
            object: String::new(),
            message: format!("{key}: {message}"),
        }
    }

    /// An impossible value at the first line that names `word`.
    fn invalid_at(&self, word: &str, message: &str) -> Error {
        Error::InvalidValue {
            origin: self.origin.to_owned(),
            line: word_line(self.text, word),
            object: String::new(),
            message: message.to_owned(),
        }
    }
}

/// The first line (from 1) outside comments where `word` stands as a whole word; 0 if none.
fn word_line(text: &str, word: &str) -> usize {
    let is_word_char = |c: char| c.is_alphanumeric() || c == '_' || c == '-';
    text.lines()
        .position(|line| {
            let content = line.split('#').next().unwrap_or_default();
            content.match_indices(word).any(|(at, _)| {
                let before = content[..at].chars().next_back();
                let after = content[at + word.len()..].chars().next();
                !before.is_some_and(is_word_char) && !after.is_some_and(is_word_char)
            })
        })
        .map_or(0, |i| i + 1)
}

/// The line (from 1) of item `index` of the top-level list `key`, as the parser places it (the
/// key's own line when the list is shorter; 0 when the text does not parse that far).
fn item_line(text: &str, key: &str, index: usize) -> usize {
    use located_text::Step::{Index, Key};
    located_text::locate(text, &[Key(key), Index(index)]).map_or(0, |p| p.line)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn item_line_finds_block_items_and_falls_back_to_the_key() {
        let text =
            "reference: b\nmoves:\n  - to: [0, 0, 1]\n    jitter: 0.1\n  # c\n  - dwell: 1\n";
        assert_eq!(item_line(text, "moves", 0), 3);
        assert_eq!(item_line(text, "moves", 1), 6);
        assert_eq!(item_line("moves: [ { dwell: 1 } ]\n", "moves", 0), 1);
        assert_eq!(item_line("moves:\n  - {dwell: 1}\nmore: [1]\n", "moves", 3), 2);
    }

    /// A `to` offset no arm could reach (`-1e308` is finite) is refused at its move's line:
    /// the teacher would record a demonstration that does not follow the file.
    #[test]
    fn an_unreachable_offset_is_refused_at_its_move() {
        let scene = Scene::from_yaml_file("../domains/kitchen/scene.yaml").expect("scene");
        let text = "reference: button\neffect: pressed\nsetup: [ { start: random } ]\nmoves:\n  \
                    - to: [0, 0, 0.1]\n  - to: [0, -1e308, 0.3]\nexpect: { toggled: stove4 }\n";
        let err = Teaching::from_yaml_str(text, "teach.yaml", "poke", &scene).expect_err("far");
        let message = err.to_string();
        assert!(message.starts_with("teach.yaml:6: move 2: a coordinate of `to`"), "{message}");
        assert!(message.contains("within ±1.9 m"), "{message}");
        let near = text.replace("-1e308", "-0.2");
        assert!(Teaching::from_yaml_str(&near, "teach.yaml", "poke", &scene).is_ok());
    }

    #[test]
    fn word_line_skips_comments_and_longer_names() {
        let text = "# stove4 here is a comment\nreference: stove44\nexpect: { toggled: stove4 }\n";
        assert_eq!(word_line(text, "stove4"), 3);
        assert_eq!(word_line(text, "pan"), 0);
    }
}
