//! A request to stop long work early (a signal handler's flag), checked at bounded intervals:
//! before each vicinity that learning builds (one waypoint of one demonstration in one network)
//! and before each rollout of an evaluation, so a stop is seen within one of those, never after
//! the whole job.

use std::sync::atomic::{AtomicBool, Ordering};

use crate::Error;

/// Where to look for a stop request; [`Stop::NEVER`] (the default) never stops.
///
/// ```
/// use std::sync::atomic::{AtomicBool, Ordering};
///
/// static FLAG: AtomicBool = AtomicBool::new(false);
/// let stop = skills::stop::Stop::on(&FLAG);
/// assert!(!stop.requested());
/// FLAG.store(true, Ordering::Relaxed);
/// assert!(stop.requested());
/// assert!(!skills::stop::Stop::NEVER.requested());
/// ```
#[derive(Debug, Clone, Copy, Default)]
pub struct Stop(Option<&'static AtomicBool>);

impl Stop {
    /// Never stops.
    pub const NEVER: Stop = Stop(None);

    /// Stops once `flag` is set.
    pub fn on(flag: &'static AtomicBool) -> Self {
        Self(Some(flag))
    }

    /// Whether the stop was requested.
    pub fn requested(self) -> bool {
        self.0.is_some_and(|f| f.load(Ordering::Relaxed))
    }

    /// The flag it reads, for loops that take one (a run's control loop).
    pub fn flag(self) -> Option<&'static AtomicBool> {
        self.0
    }

    /// [`Error::Stopped`] once the stop was requested.
    pub(crate) fn check(self) -> Result<(), Error> {
        if self.requested() { Err(Error::Stopped) } else { Ok(()) }
    }
}

/// Two stops are equal when they read the same flag (or both never stop).
impl PartialEq for Stop {
    fn eq(&self, other: &Self) -> bool {
        match (self.0, other.0) {
            (Some(a), Some(b)) => std::ptr::eq(a, b),
            (None, None) => true,
            _ => false,
        }
    }
}
