//! `robot=`: any Python object with the robot interface's methods drives the executor
//! in-process, as the simulator and a ROS 2 robot do behind [`executor::Robot`].
//!
//! The protocol (duck-typed, `is2l.Robot` documents it): `observe()` returns the end-effector
//! position, the gripper's openness, optionally what it holds, and each object's base position
//! and attributes; `move_end_effector(d)`, `drive_gripper(openness)` and `advance()` command it;
//! `period` (seconds) and `time()` give its clock; `arm()`, `set_phase(label)` and `stop()` are
//! optional. Geometry (kind, size, radius, handle) comes from scene.yaml, as for a ROS 2 robot:
//! the world reports only what moves.
//!
//! A Python exception inside a method ends the run as a robot failure (code 40, the arm told to
//! stop first); `run` raises `is2l.RobotError` with that exception as its cause.

use std::collections::BTreeMap;

use executor::report::PerturbationReport;
use executor::robot::{ArmState, RobotError};
use executor::snapshot::{AttrValue, ObjectView, Snapshot};
use nalgebra::Vector3;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A Python object behind the executor's robot interface.
#[derive(Debug)]
pub struct PythonRobot {
    object: Py<PyAny>,
    period: f64,
    /// Each object of the world description, its geometry fixed, its pose and attributes the
    /// last observed.
    views: Vec<(String, ObjectView)>,
    /// The arm as last observed, for a robot without `arm()`.
    last_arm: ArmState,
    /// The robot's clock at the last observation or period (`time()`).
    now: f64,
    /// The first exception a method raised.
    pub error: Option<PyErr>,
    optional: Optional,
}

/// Which optional methods the object has.
#[derive(Debug, Clone, Copy)]
struct Optional {
    arm: bool,
    set_phase: bool,
    stop: bool,
}

/// The source name errors give.
const SOURCE: &str = "the Python robot";

impl PythonRobot {
    /// Wraps `object` for a run in `world`; its `period` (attribute or method) or else the
    /// scene's control period.
    pub fn new(object: Py<PyAny>, world: &world::WorldDescription) -> PyResult<Self> {
        Python::attach(|py| {
            let o = object.bind(py);
            for method in ["observe", "move_end_effector", "drive_gripper", "advance", "time"] {
                if !o.hasattr(method)? {
                    return Err(crate::errors::config(format!(
                        "robot= has no method `{method}`; a robot needs observe, move_end_effector, drive_gripper, advance and time (is2l.Robot)"
                    )));
                }
            }
            let period = if o.hasattr("period")? {
                let p = o.getattr("period")?;
                let p = if p.is_callable() { p.call0()? } else { p };
                p.extract::<f64>().map_err(|_| {
                    crate::errors::config("robot.period must be a number of seconds")
                })?
            } else {
                world.control_period
            };
            if !(period.is_finite() && period > 0.0) {
                return Err(crate::errors::config(format!(
                    "robot.period is {period}; expected a positive number of seconds"
                )));
            }
            let optional = Optional {
                arm: o.hasattr("arm")?,
                set_phase: o.hasattr("set_phase")?,
                stop: o.hasattr("stop")?,
            };
            let views = world
                .objects
                .iter()
                .map(|d| (d.name.clone(), executor::robot::object_view(&d.shape, d.position)))
                .collect();
            let now: f64 = o
                .call_method0("time")?
                .extract()
                .map_err(|_| crate::errors::config("robot.time() must return seconds"))?;
            Ok(Self {
                object: object.clone_ref(py),
                period,
                views,
                last_arm: ArmState { position: Vector3::zeros(), openness: 0.0, held: false },
                now,
                error: None,
                optional,
            })
        })
    }

    /// Calls `method(*args)`; an exception is kept and becomes a robot error.
    fn call<'py, A>(
        &mut self,
        py: Python<'py>,
        method: &str,
        args: A,
    ) -> Result<Bound<'py, PyAny>, RobotError>
    where
        A: pyo3::call::PyCallArgs<'py>,
    {
        self.object.bind(py).call_method1(method, args).map_err(|e| self.failed(py, method, e))
    }

    fn failed(&mut self, py: Python<'_>, method: &str, error: PyErr) -> RobotError {
        let why = format!("{method}() raised {error}");
        if self.error.is_none() {
            self.error = Some(error.clone_ref(py));
        }
        RobotError::Invalid { source_name: SOURCE.to_owned(), why }
    }

    /// Reads the robot's clock.
    fn tick(&mut self, py: Python<'_>) -> Result<(), RobotError> {
        let time = self.call(py, "time", ())?;
        self.now = time.extract::<f64>().map_err(|e| self.failed(py, "time", e))?;
        Ok(())
    }

    /// Reads one observation into the views and `snapshot`.
    fn read(&mut self, observation: &Bound<'_, PyAny>, snapshot: &mut Snapshot) -> PyResult<()> {
        let o = observation.cast::<PyDict>().map_err(|_| {
            crate::errors::config("observe() must return a dict with end_effector, openness, objects (and optionally held)")
        })?;
        let get = |key: &str| -> PyResult<Bound<'_, PyAny>> {
            o.get_item(key)?
                .ok_or_else(|| crate::errors::config(format!("observe() returned no `{key}`")))
        };
        let ee: [f64; 3] = get("end_effector")?.extract()?;
        let openness: f64 = get("openness")?.extract()?;
        snapshot.end_effector = Vector3::from(ee);
        snapshot.openness = openness;
        match o.get_item("held")? {
            Some(held) => {
                snapshot.held_known = true;
                snapshot.held = held.extract::<Option<String>>()?;
            }
            None => {
                snapshot.held_known = false;
                snapshot.held = None;
            }
        }
        let objects = get("objects")?;
        let objects = objects.cast::<PyDict>().map_err(|_| {
            crate::errors::config(
                "observe()['objects'] must be a dict of name -> {position, attributes}",
            )
        })?;
        for (name, fields) in objects.iter() {
            let name: String = name.extract()?;
            let Some((_, view)) = self.views.iter_mut().find(|(n, _)| *n == name) else {
                return Err(crate::errors::config(format!(
                    "observe() reports `{name}`, which scene.yaml does not have"
                )));
            };
            let fields = fields.cast::<PyDict>().map_err(|_| {
                crate::errors::config(format!(
                    "observe()['objects']['{name}'] must be a dict with position (and attributes)"
                ))
            })?;
            let position: [f64; 3] = fields
                .get_item("position")?
                .ok_or_else(|| {
                    crate::errors::config(format!(
                        "observe()['objects']['{name}'] has no `position`"
                    ))
                })?
                .extract()?;
            view.position = Vector3::from(position);
            if let Some(attributes) = fields.get_item("attributes")? {
                let attributes: BTreeMap<String, Bound<'_, PyAny>> = attributes.extract()?;
                for (key, value) in attributes {
                    view.attributes.insert(key, attr_value(&value)?);
                }
            }
        }
        for (name, view) in &self.views {
            snapshot.refresh(name, view);
        }
        self.last_arm = ArmState { position: snapshot.end_effector, openness, held: false };
        Ok(())
    }
}

/// An attribute as the perception rules compare it.
fn attr_value(value: &Bound<'_, PyAny>) -> PyResult<AttrValue> {
    if let Ok(b) = value.extract::<bool>() {
        return Ok(AttrValue::Bool(b));
    }
    if let Ok(n) = value.extract::<f64>() {
        return Ok(AttrValue::Number(n));
    }
    Ok(AttrValue::Text(value.str()?.to_string()))
}

impl executor::Robot for PythonRobot {
    fn time(&self) -> f64 {
        self.now
    }

    fn period(&self) -> f64 {
        self.period
    }

    fn observe(&mut self, snapshot: &mut Snapshot) -> Result<(), RobotError> {
        Python::attach(|py| {
            let observation = self.call(py, "observe", ())?;
            self.tick(py)?;
            snapshot.time = self.now;
            self.read(&observation, snapshot).map_err(|e| self.failed(py, "observe", e))
        })
    }

    fn arm(&self) -> ArmState {
        if !self.optional.arm {
            return self.last_arm;
        }
        Python::attach(|py| {
            let read = || -> PyResult<ArmState> {
                let arm = self.object.bind(py).call_method0("arm")?;
                let arm = arm.cast::<PyDict>()?;
                let position: [f64; 3] =
                    arm.get_item("position")?.map_or(Ok([0.0; 3]), |p| p.extract())?;
                let openness: f64 = arm
                    .get_item("openness")?
                    .map_or(Ok(self.last_arm.openness), |p| p.extract())?;
                let held: bool = arm.get_item("held")?.map_or(Ok(false), |p| p.extract())?;
                Ok(ArmState { position: Vector3::from(position), openness, held })
            };
            // The interface has no error here: a failing arm() reads as the last observation,
            // and observe() fails on the same world soon enough.
            read().unwrap_or(self.last_arm)
        })
    }

    fn move_end_effector(&mut self, displacement: Vector3<f64>) -> Result<(), RobotError> {
        Python::attach(|py| {
            self.call(py, "move_end_effector", ([displacement.x, displacement.y, displacement.z],))
                .map(drop)
        })
    }

    fn drive_gripper(&mut self, openness: f64) -> Result<(), RobotError> {
        Python::attach(|py| self.call(py, "drive_gripper", (openness,)).map(drop))
    }

    fn advance(&mut self, _perturbed: &mut Vec<PerturbationReport>) -> Result<(), RobotError> {
        Python::attach(|py| {
            self.call(py, "advance", ())?;
            self.tick(py)
        })
    }

    fn set_phase(&mut self, label: Option<&str>) {
        if self.optional.set_phase {
            Python::attach(|py| {
                let _ = self.call(py, "set_phase", (label,));
            });
        }
    }

    fn stop(&mut self) -> Result<(), RobotError> {
        if self.optional.stop {
            Python::attach(|py| self.call(py, "stop", ()).map(drop))
        } else {
            self.move_end_effector(Vector3::zeros())
        }
    }
}
