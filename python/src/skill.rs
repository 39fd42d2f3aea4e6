//! `Skill`: an IS²L skill learned from demonstrations (files as `planner learn` reads them, or
//! arrays), asked for its next movement, rolled out over a free-space point model, saved and
//! loaded as the skill files `planner run` caches.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::str::FromStr;
use std::sync::Arc;

use executor::learning::{FinePositions, FineWithin, LearningOverrides};
use nalgebra::Vector3;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use skills::{
    Demonstration,
    demonstration::Sample,
    skill::SkillInput,
    structure::{Score, Structure},
};

use crate::errors;

/// A learned skill.
#[pyclass(module = "is2l", frozen)]
#[derive(Debug, Clone)]
pub struct Skill {
    skill: Arc<skills::Skill>,
}

/// One demonstration given from Python: a file's path, or a dict of arrays (made lists by
/// the Python half: `t` (T), `end_effector` (T x 3), `openness` (T), `objects` {name: T x 3},
/// `states` {name: T values}, `effect`).
fn demonstration(
    index: usize,
    demo: &Bound<'_, PyAny>,
    effect: Option<&str>,
) -> PyResult<Demonstration> {
    if let Ok(path) = demo.extract::<PathBuf>() {
        let reader = executor::demo_reader::DemoReader::default();
        return reader.read("skill", &path, effect).map_err(|e| errors::from_executor(&e));
    }
    let Ok(fields) = demo.cast::<PyDict>() else {
        return Err(errors::config(format!(
            "demos[{index}]: expected a demonstration file's path or a dict of arrays (t, end_effector, openness, objects, states, effect)"
        )));
    };
    let origin = format!("demos[{index}]");
    let field = |name: &str| -> PyResult<Bound<'_, PyAny>> {
        fields.get_item(name)?.ok_or_else(|| {
            errors::raise(
                executor::exit::Exit::Input,
                format!("{origin}: no `{name}`; expected t, end_effector, openness, objects, states and effect"),
                None,
            )
        })
    };
    let bad = |name: &str, expected: &str| {
        errors::raise(
            executor::exit::Exit::Input,
            format!("{origin}: `{name}` must be {expected}"),
            None,
        )
    };
    let t: Vec<f64> = field("t")?.extract().map_err(|_| bad("t", "a 1-D array of seconds"))?;
    let n = t.len();
    let ee: Vec<[f64; 3]> = field("end_effector")?
        .extract()
        .map_err(|_| bad("end_effector", "a T x 3 array of metres"))?;
    let openness: Vec<f64> =
        field("openness")?.extract().map_err(|_| bad("openness", "a 1-D array of 0..100"))?;
    let objects: BTreeMap<String, Vec<[f64; 3]>> = field("objects")?
        .extract()
        .map_err(|_| bad("objects", "a dict of object name -> T x 3 array"))?;
    let states: BTreeMap<String, Vec<Bound<'_, PyAny>>> = match fields.get_item("states")? {
        Some(s) => s.extract().map_err(|_| bad("states", "a dict of state name -> T values"))?,
        None => BTreeMap::new(),
    };
    let label: String = match (fields.get_item("effect")?, effect) {
        (Some(e), _) => e.extract().map_err(|_| bad("effect", "a text"))?,
        (None, Some(e)) => e.to_owned(),
        (None, None) => {
            return Err(bad("effect", "given (the effect label the demonstration shows)"));
        }
    };
    let lengths = std::iter::once(("end_effector", ee.len()))
        .chain(std::iter::once(("openness", openness.len())))
        .chain(objects.iter().map(|(k, v)| (k.as_str(), v.len())))
        .chain(states.iter().map(|(k, v)| (k.as_str(), v.len())));
    for (name, len) in lengths {
        if len != n {
            return Err(bad(name, &format!("as long as `t` ({n} samples), not {len}")));
        }
    }
    let mut samples = Vec::with_capacity(n);
    for i in 0..n {
        samples.push(Sample {
            t: t[i],
            end_effector: Vector3::from(ee[i]),
            openness: openness[i],
            objects: objects.iter().map(|(k, v)| (k.clone(), Vector3::from(v[i]))).collect(),
            states: states
                .iter()
                .map(|(k, v)| Ok((k.clone(), value_text(&v[i])?)))
                .collect::<PyResult<_>>()?,
        });
    }
    Demonstration::new(label, samples, origin).map_err(|e| errors::from_skills(&e))
}

/// A learning option's value, as the CLI flag of the same name reads it.
fn option<T: FromStr>(name: &str, value: &Bound<'_, PyAny>) -> PyResult<T>
where
    T::Err: std::fmt::Display,
{
    let text =
        if let Ok(b) = value.extract::<bool>() { b.to_string() } else { value.str()?.to_string() };
    text.parse::<T>().map_err(|e| errors::config(format!("{name}={text}: {e}")))
}

/// The learning options (`waypoints=`, `fine_within=`, ...) as `planner learn`'s flags.
fn overrides(options: Option<&Bound<'_, PyDict>>) -> PyResult<LearningOverrides> {
    let mut o = LearningOverrides::default();
    let Some(options) = options else { return Ok(o) };
    for (key, value) in options.iter() {
        let key: String = key.extract()?;
        match key.as_str() {
            "fine_within" => o.fine_within = Some(option::<FineWithin>(&key, &value)?),
            "fine_positions" => o.fine_positions = Some(option::<FinePositions>(&key, &value)?),
            "fine_side" => o.fine_side = Some(option(&key, &value)?),
            "coarse_positions" => o.coarse_positions = Some(option(&key, &value)?),
            "coarse_side" => o.coarse_side = Some(option(&key, &value)?),
            "waypoints" => o.waypoints = Some(option(&key, &value)?),
            "move_distance_bins" => o.move_distance_bins = Some(option(&key, &value)?),
            "neighbours" => o.neighbours = Some(option(&key, &value)?),
            "prior" => o.prior = Some(option(&key, &value)?),
            "clamp_to_end" => o.clamp_to_end = Some(option(&key, &value)?),
            "demo_move_weight" => o.demo_move_weight = Some(option(&key, &value)?),
            "structure" => {
                o.structure = Some(match option::<String>(&key, &value)?.as_str() {
                    "fixed" => Structure::Fixed,
                    "learned" => Structure::Learned,
                    other => {
                        return Err(errors::config(format!(
                            "structure={other}: expected fixed or learned"
                        )));
                    }
                })
            }
            "score" => {
                o.score = Some(match option::<String>(&key, &value)?.as_str() {
                    "bic" => Score::Bic,
                    "aic" => Score::Aic,
                    other => {
                        return Err(errors::config(format!("score={other}: expected bic or aic")));
                    }
                })
            }
            other => {
                return Err(errors::config(format!(
                    "unknown learning option `{other}`; expected waypoints, coarse_positions, coarse_side, fine_positions, fine_side, fine_within, move_distance_bins, neighbours, prior, clamp_to_end, demo_move_weight, structure, score"
                )));
            }
        }
    }
    Ok(o)
}

#[pymethods]
impl Skill {
    /// Learns a skill from demonstrations (see the stub).
    #[staticmethod]
    #[pyo3(signature = (demos, *, reference = None, states = None, effect = None, name = "skill", options = None))]
    fn learn(
        py: Python<'_>,
        demos: &Bound<'_, PyList>,
        reference: Option<String>,
        states: Option<Vec<String>>,
        effect: Option<&str>,
        name: &str,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let demos = demos
            .iter()
            .enumerate()
            .map(|(i, d)| demonstration(i, &d, effect))
            .collect::<PyResult<Vec<_>>>()?;
        let overrides = overrides(options)?;
        let job = executor::learn::SkillJob::from_demos(
            name,
            demos,
            reference.as_deref(),
            states.as_deref(),
            &overrides,
            std::path::Path::new(name),
        )
        .map_err(|e| errors::from_skills(&e))?;
        let skill = crate::interrupt::interruptible(py, move |stop| {
            job.learn_until(|_, _| {}, skills::stop::Stop::on(stop))
        })?
        .map_err(|e| errors::from_executor(&e))?;
        Ok(Self { skill: Arc::new(skill) })
    }

    /// Reads a skill file (as `planner learn` writes it).
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        let skill = skills::Skill::load(&path).map_err(|e| errors::from_skills(&e))?;
        Ok(Self { skill: Arc::new(skill) })
    }

    /// Writes the skill file.
    fn save(&self, path: PathBuf) -> PyResult<()> {
        self.skill.save(&path).map_err(|e| errors::from_skills(&e))
    }

    /// The effects it was shown (`grasped`, ...).
    #[getter]
    fn effects(&self) -> Vec<String> {
        self.skill.effects().to_vec()
    }

    /// The object its relation is measured to.
    #[getter]
    fn reference(&self) -> String {
        self.skill.config().reference.clone()
    }

    /// The high-level states its networks are conditioned on.
    #[getter]
    fn states(&self) -> Vec<String> {
        self.skill.config().states.clone()
    }

    /// How many demonstrations it learned from.
    #[getter]
    fn demo_count(&self) -> usize {
        self.skill.demos().len()
    }

    /// The demonstrations' relation paths (end-effector minus reference), one list of
    /// [x, y, z] per demonstration, for plots.
    fn demo_relations(&self) -> Vec<Vec<[f64; 3]>> {
        self.skill
            .demos()
            .iter()
            .map(|d| d.relation_path.iter().map(|v| [v.x, v.y, v.z]).collect())
            .collect()
    }

    /// The next movement for the robot at `end_effector` with the reference object at
    /// `reference` (see the stub); None when the skill stalls (`stall_reason` says why).
    #[pyo3(signature = (end_effector, reference, *, states = None, openness = 100.0, effect = None))]
    fn next_movement(
        &self,
        py: Python<'_>,
        end_effector: [f64; 3],
        reference: [f64; 3],
        states: Option<BTreeMap<String, Bound<'_, PyAny>>>,
        openness: f64,
        effect: Option<&str>,
    ) -> PyResult<Py<PyDict>> {
        let effect = self.effect(effect)?;
        let input = SkillInput {
            end_effector: Vector3::from(end_effector),
            reference: Vector3::from(reference),
            openness,
            states: state_texts(states)?,
        };
        let out = PyDict::new(py);
        match self.skill.next_movement(&input, &effect) {
            Ok(m) => {
                out.set_item(
                    "displacement",
                    [m.displacement.x, m.displacement.y, m.displacement.z],
                )?;
                out.set_item("openness", m.openness)?;
                out.set_item("network", m.network.to_string())?;
                out.set_item("fallback", m.fallback.is_some())?;
                out.set_item("stall_reason", None::<String>)?;
            }
            Err(stall) => {
                out.set_item("displacement", None::<[f64; 3]>)?;
                out.set_item("stall_reason", stall.to_string())?;
            }
        }
        Ok(out.unbind())
    }

    /// Runs the skill in a closed loop over a free-space point model from `start` (see the
    /// stub): the path, the moves, how it ended.
    #[pyo3(signature = (start, reference, *, effect = None, states = None, openness = 100.0, max_moves = None, tolerance = 0.01))]
    #[allow(clippy::too_many_arguments)] // the keywords of one call
    fn rollout(
        &self,
        py: Python<'_>,
        start: [f64; 3],
        reference: [f64; 3],
        effect: Option<&str>,
        states: Option<BTreeMap<String, Bound<'_, PyAny>>>,
        openness: f64,
        max_moves: Option<usize>,
        tolerance: f64,
    ) -> PyResult<Py<PyDict>> {
        let effect = self.effect(effect)?;
        let mut config = skills::rollout::RolloutConfig {
            states: state_texts(states)?,
            openness,
            tolerance,
            ..skills::rollout::RolloutConfig::default()
        };
        if let Some(m) = max_moves {
            config.max_moves = m;
        }
        let skill = Arc::clone(&self.skill);
        let report = crate::interrupt::interruptible(py, move |_| {
            skills::rollout::rollout(
                &skill,
                Vector3::from(start),
                Vector3::from(reference),
                &effect,
                &config,
            )
        })?
        .map_err(|e| errors::from_skills(&e))?;
        let xyz = |v: &Vector3<f64>| [v.x, v.y, v.z];
        let out = PyDict::new(py);
        out.set_item("path", report.path.iter().map(xyz).collect::<Vec<_>>())?;
        out.set_item("reference", report.reference.iter().map(xyz).collect::<Vec<_>>())?;
        out.set_item(
            "displacements",
            report.moves.iter().map(|m| xyz(&m.displacement)).collect::<Vec<_>>(),
        )?;
        out.set_item(
            "fallback",
            report.moves.iter().map(|m| m.fallback.is_some()).collect::<Vec<_>>(),
        )?;
        out.set_item(
            "network",
            report.moves.iter().map(|m| m.network.to_string()).collect::<Vec<_>>(),
        )?;
        out.set_item("succeeded", report.succeeded())?;
        out.set_item("end", rollout_end(&report.end))?;
        out.set_item("final_error", report.final_error)?;
        out.set_item("target", xyz(&report.target))?;
        out.set_item("path_length", report.path_length())?;
        Ok(out.unbind())
    }

    fn __repr__(&self) -> String {
        format!(
            "Skill(reference {:?}, effects {:?}, states {:?}, {} demonstrations)",
            self.skill.config().reference,
            self.skill.effects(),
            self.skill.config().states,
            self.skill.demos().len()
        )
    }
}

impl Skill {
    /// The effect asked for, or the skill's only one.
    fn effect(&self, effect: Option<&str>) -> PyResult<String> {
        match (effect, self.skill.effects()) {
            (Some(e), _) => Ok(e.to_owned()),
            (None, [only]) => Ok(only.clone()),
            (None, all) => Err(errors::config(format!(
                "the skill was shown several effects ({}); say which with effect=",
                all.join(", ")
            ))),
        }
    }
}

/// States as the skills read them: text values, truth values as `true`/`false`.
fn state_texts(
    states: Option<BTreeMap<String, Bound<'_, PyAny>>>,
) -> PyResult<BTreeMap<String, String>> {
    states
        .unwrap_or_default()
        .into_iter()
        .map(|(k, v)| {
            let text =
                if let Ok(b) = v.extract::<bool>() { b.to_string() } else { v.str()?.to_string() };
            Ok((k, text))
        })
        .collect()
}

/// A value as the skills and the CLI's flags read it: truth values as the recorders write them
/// (`true`), not Python's `True`; anything else as its text.
fn value_text(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(b) = value.extract::<bool>() {
        return Ok(b.to_string());
    }
    Ok(value.str()?.to_string())
}

/// How a rollout ended, in words.
fn rollout_end(end: &skills::rollout::RolloutEnd) -> String {
    use skills::rollout::RolloutEnd;
    match end {
        RolloutEnd::Reached => "reached".to_owned(),
        RolloutEnd::MoveLimit => "move limit".to_owned(),
        RolloutEnd::NoProgress => "no progress".to_owned(),
        RolloutEnd::Stalled(stall) => format!("stalled: {stall}"),
    }
}
