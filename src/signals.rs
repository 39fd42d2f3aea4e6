//! SIGINT and SIGTERM set one flag instead of killing the process, so that a run polls it, stops
//! at its next control cycle and finishes its recording (a valid MCAP with its summary). Commands
//! that do not poll it are not slowed: the flag is only read.

use std::sync::Arc;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

static STOP: OnceLock<Arc<AtomicBool>> = OnceLock::new();

/// Registers the handlers; called once, first thing in `main`.
pub fn install() -> std::io::Result<()> {
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register(signal, Arc::clone(shared_flag()))?;
    }
    Ok(())
}

fn shared_flag() -> &'static Arc<AtomicBool> {
    STOP.get_or_init(|| Arc::new(AtomicBool::new(false)))
}

/// The flag the handlers set.
pub fn stop_flag() -> &'static AtomicBool {
    shared_flag()
}

/// Whether a signal asked the command to stop.
pub fn stopped() -> bool {
    stop_flag().load(Ordering::Relaxed)
}
