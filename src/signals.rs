//! SIGINT and SIGTERM set one flag instead of killing the process, so that every command polls
//! it, stops at its next check and leaves no partial output (a run first finishes its
//! recording: a valid MCAP with its summary). The library work reads the same flag: the
//! planner's grounding and search through [`planner::limits::Limits::with_stop`], skill learning and
//! evaluation through [`skills::stop::Stop`]. A second flag remembers whether SIGTERM was among the
//! signals, for the exit code.

use std::sync::Arc;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::exit::{Exit, Failure};

static STOP: OnceLock<Arc<AtomicBool>> = OnceLock::new();
static TERMINATED: OnceLock<Arc<AtomicBool>> = OnceLock::new();

/// Registers the handlers; called once, first thing in `main`.
pub fn install() -> std::io::Result<()> {
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register(signal, Arc::clone(shared(&STOP)))?;
    }
    signal_hook::flag::register(signal_hook::consts::SIGTERM, Arc::clone(shared(&TERMINATED)))?;
    Ok(())
}

fn shared(flag: &'static OnceLock<Arc<AtomicBool>>) -> &'static Arc<AtomicBool> {
    flag.get_or_init(|| Arc::new(AtomicBool::new(false)))
}

/// The flag the handlers set.
pub fn stop_flag() -> &'static AtomicBool {
    shared(&STOP)
}

/// Whether a signal asked the command to stop.
pub fn stopped() -> bool {
    stop_flag().load(Ordering::Relaxed)
}

/// The exit code of a command a signal stopped: 143 when SIGTERM was sent, else 130 (SIGINT),
/// as shells report a process the signal killed (128 + its number).
pub fn exit_code() -> Exit {
    if shared(&TERMINATED).load(Ordering::Relaxed) { Exit::Terminated } else { Exit::Interrupted }
}

/// The failure of a command a signal stopped; `left` says what it leaves behind.
pub fn stopped_failure(left: impl std::fmt::Display) -> Failure {
    let signal = if exit_code() == Exit::Terminated { "SIGTERM" } else { "SIGINT" };
    Failure::new(exit_code(), miette::miette!("stopped by {signal}: {left}"))
}

/// Ends the command with [`stopped_failure`] when a signal arrived: the check between two
/// bounded pieces of work (a demonstration, a skill, a file).
pub fn check(left: impl std::fmt::Display) -> Result<(), Failure> {
    if stopped() { Err(stopped_failure(left)) } else { Ok(()) }
}
