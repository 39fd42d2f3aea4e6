//! The compiled half of the Python package `is2l` (`is2l._is2l`): the planner, IS²L skills and
//! the executor in-process, with the CLI's concepts rather than its flags. The pure-Python half
//! (`python/is2l/`) re-exports it, turns arrays into numpy and documents it (`_is2l.pyi`).
//!
//! Every long call releases the GIL and runs on a worker thread while the calling thread keeps
//! answering Python's signal handlers ([`interrupt`]), so Ctrl-C raises `KeyboardInterrupt`
//! as the CLI's SIGINT stops it; every failure is an exception carrying the CLI's exit code
//! ([`errors`]).

// `cargo test --all-targets` builds a test harness of every library, `test = false` or not; the
// module's tests are python/tests (pytest), so under cfg(test) the crate is empty rather than
// compiled and linked a second time.
#![cfg(not(test))]
// The executor's own error type crosses threads as its functions return it.
#![allow(clippy::result_large_err)]

mod domain;
mod errors;
mod events;
mod experiment;
mod interrupt;
mod plan;
mod robot;
mod run;
mod skill;

use pyo3::prelude::*;

#[pymodule]
fn _is2l(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<domain::Domain>()?;
    m.add_class::<domain::Problem>()?;
    m.add_class::<plan::Plan>()?;
    m.add_class::<plan::Verdict>()?;
    m.add_class::<skill::Skill>()?;
    m.add_function(wrap_pyfunction!(plan::plan, m)?)?;
    m.add_function(wrap_pyfunction!(plan::validate, m)?)?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(experiment::experiment, m)?)?;
    m.add_function(wrap_pyfunction!(domain::mujoco_model, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
