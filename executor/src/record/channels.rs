//! The run's channels: every topic a run publishes, its schema, and how each event of the run
//! becomes messages on them. One definition for both sinks, the MCAP recording
//! ([`super::RunRecorder`]) and the live Foxglove WebSocket view (`crate::live`), so a viewer
//! sees exactly what a recording holds.

use std::collections::BTreeMap;

use serde_json::{Value, json};

use crate::facts::{FactSet, format_facts};
use crate::observer::{MovementRecord, RunObserver, RunStart};
use crate::record::schemas;
use crate::report::{ActionOutcome, ActionReport, PerturbationReport, Replan, RunReport};
use crate::snapshot::{AttrValue, ObjectView, ShapeKind, Snapshot};

/// The robot base frame, which demonstrations are recorded in too: every pose is `base_from_…`.
const BASE: &str = skills::demonstration_mcap::BASE_FRAME;
/// How often poses and the growing paths are published, in simulated seconds.
const POSE_PERIOD: f64 = 0.05;
const PATH_PERIOD: f64 = 0.25;
/// The points of a watched world's trail (`RunChannels::trail`): at least 3 m of the
/// hand's path, at 3 mm between points.
const TRAIL: usize = 1000;

/// One channel of a run: its topic, the name of its schema and the schema (JSON Schema; every
/// message is JSON).
#[derive(Debug, Clone)]
pub struct ChannelDef {
    /// The topic, `/tf`.
    pub topic: &'static str,
    /// The schema's name, as Foxglove knows its well-known types: `foxglove.FrameTransforms`.
    pub schema_name: &'static str,
    /// The JSON Schema.
    pub schema: Value,
}

/// Every channel of a run, in the order sinks declare them (the table in `record/mod.rs`).
pub fn run_channels() -> Vec<ChannelDef> {
    let def = |topic, schema_name, schema| ChannelDef { topic, schema_name, schema };
    vec![
        def("/tf", "foxglove.FrameTransforms", schemas::frame_transforms()),
        def("/scene", "foxglove.SceneUpdate", schemas::scene_update()),
        def("/log", "foxglove.Log", schemas::log()),
        def("/is2l/facts", "is2l.Facts", schemas::facts()),
        def("/is2l/plan", "is2l.Plan", schemas::plan()),
        def("/is2l/movement", "is2l.Movement", schemas::movement()),
        def("/is2l/perturbation", "is2l.Perturbation", schemas::perturbation()),
        def("/is2l/action", "is2l.Action", schemas::action()),
        def(
            "/is2l/report",
            "is2l.RunReport",
            json!({ "title": "is2l.RunReport", "type": "object",
            "required": ["goal_reached", "actions", "replans", "perturbations", "final_facts"] }),
        ),
    ]
}

/// Where the run's messages go: an MCAP file, WebSocket viewers. A sink must not block the
/// control loop that calls it.
pub trait ChannelSink {
    /// Whether messages on `topic` are wanted now; the per-cycle ones (`/tf`, `/scene`,
    /// `/is2l/movement`, `/log`) are not even built when not (a live view with no viewer).
    /// When `/scene` is wanted again, the whole scene is published once more.
    fn wants(&self, topic: &'static str) -> bool {
        let _ = topic;
        true
    }
    /// A message on `topic` (one of [`run_channels`]) at simulated `time`.
    fn publish(&mut self, topic: &'static str, time: f64, message: &Value);
    /// A file that rides along with the run (the problem, the plan, the report); sinks that
    /// have no place for files ignore it.
    fn attach(&mut self, time: f64, name: &str, media_type: &str, data: &[u8]) {
        let _ = (time, name, media_type, data);
    }
}

/// Turns a run's events into messages on its channels and hands them to a sink.
pub struct RunChannels<S> {
    sink: S,
    last_pose_time: f64,
    last_path_time: f64,
    emitted: BTreeMap<String, ObjectView>,
    /// Points of each action's end-effector path, by action index.
    paths: BTreeMap<usize, Vec<[f64; 3]>>,
    action_names: BTreeMap<usize, String>,
    current_action: usize,
    time: f64,
    /// The entities that never move (the table, the gripper locked to its frame), built once.
    fixed: Vec<Value>,
    /// The perturbation arrows so far, to show again with the whole scene.
    arrows: Vec<Value>,
    /// `/scene` went unpublished while the sink did not want it: what is out there is stale.
    scene_stale: bool,
    /// The most points a path keeps, its oldest dropped first: set for a watched world, whose
    /// one path would otherwise grow for as long as it is served, and be sent whole each time.
    trail: Option<usize>,
}

impl<S: std::fmt::Debug> std::fmt::Debug for RunChannels<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RunChannels").field("sink", &self.sink).field("time", &self.time).finish()
    }
}

pub(crate) fn nanos(t: f64) -> u64 {
    (t.max(0.0) * 1e9).round() as u64
}

fn stamp(t: f64) -> Value {
    let ns = nanos(t);
    json!({ "sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000 })
}

fn v3(p: [f64; 3]) -> Value {
    json!({ "x": p[0], "y": p[1], "z": p[2] })
}

fn identity() -> Value {
    json!({ "x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0 })
}

fn pose_at(p: [f64; 3]) -> Value {
    json!({ "position": v3(p), "orientation": identity() })
}

fn rgba(c: [f64; 4]) -> Value {
    json!({ "r": c[0], "g": c[1], "b": c[2], "a": c[3] })
}

/// A palette for actions, shared with the plot so a run looks the same in both.
pub(crate) const ACTION_COLOURS: [[f64; 3]; 8] = [
    [0.12, 0.47, 0.71],
    [1.00, 0.50, 0.05],
    [0.17, 0.63, 0.17],
    [0.84, 0.15, 0.16],
    [0.58, 0.40, 0.74],
    [0.55, 0.34, 0.29],
    [0.89, 0.47, 0.76],
    [0.09, 0.75, 0.81],
];

/// An object's display colour from its name, kind and attributes: stoves red when lit, food by
/// temperature as on the paper's screen (cold yellow, warm orange, hot salmon).
pub(crate) fn object_colour(name: &str, o: &ObjectView) -> [f64; 4] {
    let attr = |k: &str| o.attributes.get(k);
    if let Some(t) = attr("temperature") {
        let t = t.to_string().to_lowercase();
        return match t.as_str() {
            "hot" => [0.98, 0.50, 0.45, 1.0],
            "warm" | "mid" => [1.0, 0.65, 0.0, 1.0],
            _ => [1.0, 0.85, 0.1, 1.0],
        };
    }
    if let Some(lit) = attr("lit").or_else(|| attr("on")) {
        return if lit.matches(&AttrValue::Bool(true)) {
            [0.85, 0.1, 0.1, 1.0]
        } else {
            [0.1, 0.1, 0.1, 1.0]
        };
    }
    match o.kind {
        ShapeKind::Container if name.contains("pan") => [0.45, 0.45, 0.5, 1.0],
        ShapeKind::Container => [0.95, 0.95, 0.95, 1.0],
        ShapeKind::Button => [0.2, 0.35, 0.9, 1.0],
        ShapeKind::Box => [0.6, 0.55, 0.5, 1.0],
        _ => [0.3, 0.6, 0.9, 1.0],
    }
}

impl<S: ChannelSink> RunChannels<S> {
    /// Messages of a run, into `sink`.
    pub fn new(sink: S) -> Self {
        Self {
            sink,
            last_pose_time: f64::NEG_INFINITY,
            last_path_time: f64::NEG_INFINITY,
            emitted: BTreeMap::new(),
            paths: BTreeMap::new(),
            action_names: BTreeMap::new(),
            current_action: 0,
            time: 0.0,
            fixed: Vec::new(),
            arrows: Vec::new(),
            scene_stale: false,
            trail: None,
        }
    }

    /// The sink.
    pub fn sink(&self) -> &S {
        &self.sink
    }

    /// Publishes the growing path of the action under way (a run cut short leaves it unsent)
    /// and gives the sink back.
    pub fn into_sink(mut self) -> S {
        self.publish_paths(self.time);
        self.sink
    }

    fn publish(&mut self, topic: &'static str, time: f64, message: &Value) {
        self.sink.publish(topic, time, message);
    }

    fn attach(&mut self, time: f64, name: &str, media_type: &str, data: &[u8]) {
        self.sink.attach(time, name, media_type, data);
    }

    fn log(&mut self, time: f64, level: u8, message: &str) {
        if !self.sink.wants("/log") {
            return;
        }
        let msg = json!({
            "timestamp": stamp(time), "level": level, "message": message,
            "name": "executor", "file": "", "line": 0
        });
        self.publish("/log", time, &msg);
    }

    fn entity(time: f64, id: &str, primitives: Value) -> Value {
        let mut e = json!({
            "timestamp": stamp(time), "frame_id": BASE, "id": id,
            "lifetime": { "sec": 0, "nsec": 0 }, "frame_locked": false, "metadata": [],
            "arrows": [], "cubes": [], "spheres": [], "cylinders": [], "lines": [],
            "triangles": [], "texts": [], "models": []
        });
        if let (Some(e), Some(p)) = (e.as_object_mut(), primitives.as_object()) {
            for (k, v) in p {
                e.insert(k.clone(), v.clone());
            }
        }
        e
    }

    fn object_entity(time: f64, name: &str, o: &ObjectView) -> Value {
        let colour = rgba(object_colour(name, o));
        let centre = [o.position.x, o.position.y, o.position.z + o.height / 2.0];
        let label = json!({
            "pose": pose_at([centre[0], centre[1], o.position.z + o.height + 0.03]),
            "billboard": true, "font_size": 12.0, "scale_invariant": true,
            "color": rgba([1.0, 1.0, 1.0, 1.0]), "text": name
        });
        let shape = match o.kind {
            ShapeKind::Box => json!({ "cubes": [{
                "pose": pose_at(centre), "size": v3(o.size), "color": colour }] }),
            _ => json!({ "cylinders": [{
                "pose": pose_at(centre), "size": v3(o.size),
                "bottom_scale": 1.0, "top_scale": 1.0, "color": colour }] }),
        };
        let mut e = Self::entity(time, &format!("object/{name}"), shape);
        if let Some(texts) = e.get_mut("texts") {
            *texts = json!([label]);
        }
        e
    }

    fn publish_scene(&mut self, time: f64, entities: Vec<Value>) {
        if !entities.is_empty() {
            self.publish("/scene", time, &json!({ "deletions": [], "entities": entities }));
        }
    }

    fn publish_tf(&mut self, world: &Snapshot) {
        let mut transforms = vec![json!({
            "timestamp": stamp(world.time), "parent_frame_id": BASE, "child_frame_id": "gripper",
            "translation": v3(world.end_effector.into()), "rotation": identity()
        })];
        for (name, o) in &world.objects {
            transforms.push(json!({
                "timestamp": stamp(world.time), "parent_frame_id": BASE, "child_frame_id": name,
                "translation": v3(o.position.into()), "rotation": identity()
            }));
        }
        self.publish("/tf", world.time, &json!({ "transforms": transforms }));
    }

    fn path_entity(&self, time: f64, index: usize) -> Option<Value> {
        let points = self.paths.get(&index)?;
        let c = ACTION_COLOURS[index % ACTION_COLOURS.len()];
        let line = json!({
            "type": 0, "pose": pose_at([0.0, 0.0, 0.0]), "thickness": 3.0, "scale_invariant": true,
            "points": points.iter().map(|p| v3(*p)).collect::<Vec<_>>(),
            "color": rgba([c[0], c[1], c[2], 1.0]), "colors": [], "indices": []
        });
        let mut e = Self::entity(time, &format!("path/{index}"), json!({ "lines": [line] }));
        if let (Some(meta), Some(name)) = (e.get_mut("metadata"), self.action_names.get(&index)) {
            *meta = json!([{ "key": "action", "value": name }]);
        }
        Some(e)
    }

    fn publish_paths(&mut self, time: f64) {
        self.last_path_time = time;
        if !self.scene_wanted() {
            return;
        }
        let entity = self.path_entity(time, self.current_action);
        self.publish_scene(time, entity.into_iter().collect());
    }

    /// Whether `/scene` is wanted now; when not, what a viewer has will be stale.
    fn scene_wanted(&mut self) -> bool {
        let wanted = self.sink.wants("/scene");
        self.scene_stale |= !wanted;
        wanted
    }

    /// The whole scene as it is now, for a sink that did not want `/scene` for a while (a
    /// live view whose first viewer just connected): the fixed entities, every object, every
    /// path and arrow so far.
    fn publish_whole_scene(&mut self, world: &Snapshot) {
        let t = world.time;
        let mut entities = self.fixed.clone();
        entities.extend(world.objects.iter().map(|(n, o)| Self::object_entity(t, n, o)));
        let paths: Vec<usize> = self.paths.keys().copied().collect();
        entities.extend(paths.into_iter().filter_map(|i| self.path_entity(t, i)));
        entities.extend(self.arrows.iter().cloned());
        self.emitted = world.objects.clone();
        self.scene_stale = false;
        self.publish_scene(t, entities);
    }

    /// The world's first state: the table (a slab under everything, a little larger than the
    /// objects' spread), the gripper locked to its frame, every object and the poses.
    fn open_world(&mut self, world: &Snapshot) {
        let t = world.time;
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for o in world.objects.values() {
            for k in 0..2 {
                lo[k] = lo[k].min(o.position[k] - o.radius);
                hi[k] = hi[k].max(o.position[k] + o.radius);
            }
        }
        self.fixed.clear();
        if lo[0].is_finite() {
            let table = json!({ "cubes": [{
                "pose": pose_at([(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0, -0.01]),
                "size": v3([hi[0] - lo[0] + 0.3, hi[1] - lo[1] + 0.3, 0.02]),
                "color": rgba([0.76, 0.6, 0.42, 1.0]) }] });
            self.fixed.push(Self::entity(t, "table", table));
        }
        let gripper = Self::entity(
            t,
            "gripper",
            json!({ "spheres": [{
            "pose": pose_at([0.0, 0.0, 0.0]), "size": v3([0.03, 0.03, 0.03]),
            "color": rgba([0.1, 0.8, 0.3, 1.0]) }] }),
        );
        let mut gripper = gripper;
        if let Some(g) = gripper.as_object_mut() {
            g.insert("frame_id".into(), json!("gripper"));
            g.insert("frame_locked".into(), json!(true));
        }
        self.fixed.push(gripper);
        if self.scene_wanted() {
            // The table alone first, then the objects with the gripper, as recordings have it.
            let table = self.fixed[..self.fixed.len() - 1].to_vec();
            self.publish_scene(t, table);
            let objects: Vec<Value> = world
                .objects
                .iter()
                .map(|(n, o)| Self::object_entity(t, n, o))
                .chain(self.fixed.last().cloned())
                .collect();
            self.emitted = world.objects.clone();
            self.publish_scene(t, objects);
        }
        if self.sink.wants("/tf") {
            self.publish_tf(world);
        }
    }
}

/// The attachment name (`problem.pddl`, `domain.yaml`, …) and media type of a domain or
/// problem file, by its real format.
fn source_attachment(role: &str, path: &std::path::Path) -> (String, &'static str) {
    match planner::load::Format::from_extension(path) {
        Some(planner::load::Format::Yaml) => (format!("{role}.yaml"), "application/yaml"),
        // The loader reads a file of no known extension by its content; so does a reader of
        // the recording, whose copy is named as PDDL, the loader's first guess.
        _ => (format!("{role}.pddl"), "text/x-pddl"),
    }
}

/// The initial plan in IPC format with its real cost, as `planner plan` writes plans; a forced
/// plan with a step the task lacks has no cost, and says so.
fn plan_text(start: &RunStart<'_>) -> String {
    let mut text: String = start.plan.iter().map(|step| format!("{step}\n")).collect();
    let kind = if start.unit_cost { "unit cost" } else { "general cost" };
    match start.plan_cost {
        Some(cost) => text.push_str(&format!("; cost = {cost} ({kind})\n")),
        None => text.push_str("; cost unknown: a step is no action of the problem's task\n"),
    }
    text
}

impl<S: ChannelSink> RunObserver for RunChannels<S> {
    fn started(&mut self, start: &RunStart<'_>) {
        let t = start.world.time;
        self.time = t;
        let (name, media_type) = source_attachment("problem", start.problem_file);
        self.attach(t, &name, media_type, start.problem_text.as_bytes());
        // A file that holds both is attached once, as the problem.
        if start.domain_file != start.problem_file {
            let (name, media_type) = source_attachment("domain", start.domain_file);
            self.attach(t, &name, media_type, start.domain_text.as_bytes());
        }
        self.attach(t, "plan.txt", "text/plain", plan_text(start).as_bytes());
        self.open_world(start.world);
        self.publish(
            "/is2l/plan",
            t,
            &json!({ "timestamp": stamp(t), "cause": "initial", "plan": start.plan }),
        );
        self.facts_changed(t, start.facts);
        self.log(t, 2, &format!("run {}: plan {}", start.problem_name, start.plan.join(" ")));
    }

    fn watching(&mut self, name: &str, world: &Snapshot) {
        self.time = world.time;
        self.trail = Some(TRAIL);
        self.open_world(world);
        self.log(world.time, 2, &format!("watching {name}"));
    }

    fn step(&mut self, world: &Snapshot, action: usize, movement: Option<&MovementRecord>) {
        self.time = world.time;
        let p: [f64; 3] = world.end_effector.into();
        let path = self.paths.entry(action).or_default();
        if path.last().is_none_or(|q| {
            ((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) + (q[2] - p[2]).powi(2)).sqrt() > 0.003
        }) {
            path.push(p);
            if let Some(n) = self.trail.filter(|&n| path.len() > n) {
                path.drain(..path.len() - n);
            }
        }
        if let Some(m) = movement.filter(|_| self.sink.wants("/is2l/movement")) {
            let msg = json!({
                "timestamp": stamp(world.time), "action": m.action, "network": m.network,
                "fallback": m.fallback, "displacement": v3(m.displacement),
                "openness": m.openness.clamp(0.0, 100.0)
            });
            self.publish("/is2l/movement", world.time, &msg);
        }
        if world.time - self.last_pose_time >= POSE_PERIOD {
            self.last_pose_time = world.time;
            if self.sink.wants("/tf") {
                self.publish_tf(world);
            }
            let stale = self.scene_stale;
            if !self.scene_wanted() {
                // Built again whole when it is wanted.
            } else if stale {
                self.publish_whole_scene(world);
            } else {
                // Only the objects that moved or changed since they were last published.
                let mut changed = Vec::new();
                for (n, o) in &world.objects {
                    let moved = self.emitted.get(n).is_none_or(|e| {
                        (e.position - o.position).norm() > 0.002 || e.attributes != o.attributes
                    });
                    if moved {
                        changed.push(Self::object_entity(world.time, n, o));
                        self.emitted.insert(n.clone(), o.clone());
                    }
                }
                self.publish_scene(world.time, changed);
            }
        }
        if world.time - self.last_path_time >= PATH_PERIOD {
            self.publish_paths(world.time);
        }
    }

    fn facts_changed(&mut self, time: f64, facts: &FactSet) {
        let list: Vec<String> = facts.iter().map(ToString::to_string).collect();
        self.publish("/is2l/facts", time, &json!({ "timestamp": stamp(time), "facts": list }));
        self.log(time, 1, &format!("facts: {}", format_facts(facts)));
    }

    fn action_started(&mut self, time: f64, index: usize, name: &str) {
        self.publish_paths(time);
        self.current_action = index;
        self.action_names.insert(index, name.to_string());
        self.log(time, 2, &format!("start {name}"));
    }

    fn action_ended(&mut self, report: &ActionReport) {
        let end = report.start_time + report.sim_time;
        self.publish_paths(end);
        let msg = json!({
            "timestamp": stamp(end), "name": report.name, "outcome": report.outcome,
            "steps": report.steps, "sim_time": report.sim_time, "reason": report.reason,
            "movements": report.movements, "fallback_movements": report.fallback_movements
        });
        self.publish("/is2l/action", end, &msg);
        let level = if report.outcome == ActionOutcome::Done { 2 } else { 3 };
        let why = report.reason.as_deref().map(|r| format!(": {r}")).unwrap_or_default();
        self.log(end, level, &format!("{} {}{why}", report.name, report.outcome));
    }

    fn replanned(&mut self, replan: &Replan) {
        let msg = json!({ "timestamp": stamp(replan.time), "cause": replan.cause, "plan": replan.new_plan });
        self.publish("/is2l/plan", replan.time, &msg);
        self.log(
            replan.time,
            3,
            &format!("replan because {}: {}", replan.cause, replan.new_plan.join(" ")),
        );
    }

    fn perturbed(&mut self, p: &PerturbationReport) {
        let msg = json!({
            "timestamp": stamp(p.time), "description": p.description, "target": p.target,
            "from": p.from, "to": p.to
        });
        self.publish("/is2l/perturbation", p.time, &msg);
        self.log(p.time, 3, &format!("perturbation: {}", p.description));
        if let (Some(from), Some(to)) = (p.from, p.to) {
            let d = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
            let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            if len > 1e-6 {
                // Rotate +x onto d: the quaternion of the half-way vector.
                let u = [d[0] / len, d[1] / len, d[2] / len];
                let h = [1.0 + u[0], u[1], u[2]];
                let hn = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
                let q = if hn < 1e-9 {
                    json!({ "x": 0.0, "y": 0.0, "z": 1.0, "w": 0.0 })
                } else {
                    let h = [h[0] / hn, h[1] / hn, h[2] / hn];
                    // q = (cross(x, h), dot(x, h))
                    json!({ "x": 0.0, "y": -h[2], "z": h[1], "w": h[0] })
                };
                let head = (0.3 * len).min(0.04);
                let arrow = json!({ "arrows": [{
                    "pose": { "position": v3(from), "orientation": q },
                    "shaft_length": (len - head).max(0.0), "shaft_diameter": 0.006,
                    "head_length": head, "head_diameter": 0.02,
                    "color": rgba([1.0, 0.55, 0.0, 1.0]) }] });
                let id = format!("perturbation/{}", self.arrows.len() + 1);
                let e = Self::entity(p.time, &id, arrow);
                self.arrows.push(e.clone());
                if self.scene_wanted() {
                    self.publish_scene(p.time, vec![e]);
                }
            }
        }
    }

    fn finished(&mut self, report: &RunReport) {
        let t = report.sim_time.max(self.time);
        let level = if report.goal_reached { 2 } else { 4 };
        self.log(
            t,
            level,
            &format!(
                "goal {}: {}",
                if report.goal_reached { "reached" } else { "not reached" },
                report.end_reason
            ),
        );
        if let Ok(value) = serde_json::to_value(report) {
            self.publish("/is2l/report", t, &value);
        }
        if let Ok(text) = serde_json::to_vec_pretty(report) {
            self.attach(t, "report.json", "application/json", &text);
        }
    }
}

#[cfg(test)]
mod tests {
    use std::cell::Cell;

    use super::*;

    /// A sink like a live view whose first viewer comes after the loop asked `asks` times
    /// whether `/scene` is wanted; it keeps the `/scene` messages.
    struct LateViewer {
        asks: Cell<usize>,
        scenes: Vec<Value>,
    }

    impl ChannelSink for LateViewer {
        fn wants(&self, topic: &'static str) -> bool {
            if topic != "/scene" {
                return self.asks.get() == 0;
            }
            let left = self.asks.get().saturating_sub(1);
            self.asks.set(left);
            left == 0
        }

        fn publish(&mut self, topic: &'static str, _time: f64, message: &Value) {
            if topic == "/scene" {
                assert_eq!(self.asks.get(), 0, "/scene was published while not wanted");
                self.scenes.push(message.clone());
            }
        }
    }

    /// Every `/scene` message.
    #[derive(Default)]
    struct Scenes(Vec<Value>);

    impl ChannelSink for Scenes {
        fn publish(&mut self, topic: &'static str, _time: f64, message: &Value) {
            if topic == "/scene" {
                self.0.push(message.clone());
            }
        }
    }

    /// A served world (`watching`) has no actions: its hand's one path is a trail of its last
    /// `TRAIL` points, not a path that grows (and is sent whole) for as long as it is served.
    #[test]
    fn a_watched_worlds_path_keeps_its_last_points() {
        let mut world = Snapshot::empty();
        let mut channels = RunChannels::new(Scenes::default());
        channels.watching("kitchen", &world);
        let steps = TRAIL + 500;
        for k in 1..=steps {
            world.time = k as f64 * 0.02;
            world.end_effector.x = k as f64 * 0.005;
            channels.step(&world, 0, None);
        }
        let scenes = channels.into_sink().0;
        let trail = scenes
            .iter()
            .flat_map(|m| m["entities"].as_array().into_iter().flatten())
            .rfind(|e| e["id"] == "path/0")
            .expect("the trail is published");
        let points = trail["lines"][0]["points"].as_array().expect("a line's points");
        assert_eq!(points.len(), TRAIL);
        let xs: Vec<f64> = points.iter().filter_map(|p| p["x"].as_f64()).collect();
        let first = (steps + 1 - TRAIL) as f64 * 0.005;
        assert!(
            (xs[0] - first).abs() < 1e-9 && (xs[TRAIL - 1] - steps as f64 * 0.005).abs() < 1e-9
        );
    }

    #[test]
    fn a_sink_that_starts_wanting_the_scene_gets_all_of_it_once_then_only_changes() {
        let problem = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../domains/kitchen/heat_croissant.pddl");
        let executor = crate::Executor::load(&problem, None).expect("the kitchen loads");
        let sink = LateViewer { asks: Cell::new(100), scenes: Vec::new() };
        let mut channels = RunChannels::new(sink);
        executor.run(&crate::RunConfig::default(), &mut channels).expect("the run completes");
        let scenes = channels.into_sink().scenes;
        let ids = |m: &Value| -> Vec<String> {
            m["entities"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|e| e["id"].as_str().map(str::to_string))
                .collect()
        };
        let first = ids(&scenes[0]);
        for id in ["table", "gripper", "object/croissant", "path/0"] {
            assert!(first.iter().any(|i| i == id), "{id} is not in the first scene: {first:?}");
        }
        // After the whole scene, messages carry a few entities: what moved, a path.
        assert!(scenes.len() > 10);
        assert!(scenes[1..].iter().all(|m| ids(m).len() < first.len()));
    }
}
