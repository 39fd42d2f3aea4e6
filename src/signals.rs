//! SIGINT and SIGTERM set one flag instead of killing the process, so that every command polls
//! it, stops at its next check and leaves no partial output (a run first finishes its
//! recording: a valid MCAP with its summary). The library work reads the same flag: the
//! planner's grounding and search through [`planner::limits::Limits::with_stop`], skill learning and
//! evaluation through [`skills::stop::Stop`]; work that writes nothing and has no checks of its own
//! (`validate`, `convert`: parsing, checking, plan checking) runs on a thread the command
//! abandons on a signal ([`abandon_on_stop`]). A second flag remembers whether SIGTERM was among
//! the signals, for the exit code.

use std::sync::Arc;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::RecvTimeoutError;
use std::time::Duration;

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

/// How often [`abandon_on_stop`] looks for a stop.
const POLL: Duration = Duration::from_millis(20);

/// The stack of [`abandon_on_stop`]'s thread: the main thread's (8 MiB), which the parsers'
/// nesting bounds are sized for.
const WORK_STACK: usize = 8 << 20;

/// Runs `work` on a thread of its own and waits for it, looking for a stop every 20 ms: a signal
/// ends the command at once with [`stopped_failure`] (`left` says what it leaves), and the
/// unfinished work ends with the process. Only for work that writes nothing (the caller writes
/// its result), so that a stop inside one long phase (pest parsing a huge problem, a `forall`
/// over many objects) is as prompt as one between phases, and abandoning it loses nothing. A
/// panic of `work` is resumed here, for `main` to report as the bug it is.
pub fn abandon_on_stop<T: Send + 'static>(
    left: &'static str,
    work: impl FnOnce() -> T + Send + 'static,
) -> Result<T, Failure> {
    let (done, result) = std::sync::mpsc::channel();
    std::thread::Builder::new()
        .name("work".into())
        .stack_size(WORK_STACK)
        .spawn(move || {
            let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(work));
            // The receiver is gone only when the command already ended on a stop.
            let _ = done.send(outcome);
        })
        .map_err(|e| Failure::new(Exit::Internal, miette::miette!("cannot start a thread: {e}")))?;
    loop {
        match result.recv_timeout(POLL) {
            Ok(Ok(value)) => return Ok(value),
            Ok(Err(panic)) => std::panic::resume_unwind(panic),
            Err(RecvTimeoutError::Timeout) => check(left)?,
            Err(RecvTimeoutError::Disconnected) => {
                return Err(Failure::new(
                    Exit::Internal,
                    miette::miette!("the work thread ended without a result"),
                ));
            }
        }
    }
}
