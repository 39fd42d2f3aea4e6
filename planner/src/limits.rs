//! Resource bounds of grounding and search: a wall-clock timeout, a memory bound and a stop
//! flag (Ctrl-C), checked cheaply.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// The default memory bound, in MiB: enough for tens of millions of states, and well below the
/// memory of the 2-core, 24 GiB machines this project targets, so several planners can run at once.
pub const DEFAULT_MEMORY_LIMIT_MB: u64 = 4096;

/// How much time and memory a search may use, and whether it is to stop now.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Wall-clock time: of the search for [`crate::search::search`], of grounding and search together
    /// for [`crate::solve()`]; `None` is unbounded.
    pub timeout: Option<Duration>,
    /// Bound on the search's own data (state registry, search nodes, open lists), in bytes, and
    /// for [`crate::solve()`] on grounding's tables before it. Each estimates its size from what
    /// it stores and stops with an out-of-memory outcome.
    pub memory_bytes: u64,
    /// A flag another thread (a signal handler) sets to stop early: wherever the deadline is
    /// checked the flag is read too, and once it is set the time bound counts as passed (the
    /// outcome is [`crate::plan::SearchOutcome::OutOfTime`]; the caller knows it set the flag).
    pub stop: Option<StopFlag>,
}

impl Default for Limits {
    fn default() -> Self {
        Self { timeout: None, memory_bytes: DEFAULT_MEMORY_LIMIT_MB * 1024 * 1024, stop: None }
    }
}

/// The flag of [`Limits::stop`]. Two are equal when they are the same flag.
#[derive(Debug, Clone, Copy)]
pub struct StopFlag(pub &'static AtomicBool);

impl StopFlag {
    fn is_set(self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

impl PartialEq for StopFlag {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self.0, other.0)
    }
}

impl Eq for StopFlag {}

impl Limits {
    /// No timeout, the default memory bound.
    pub fn new() -> Self {
        Self::default()
    }

    /// With a timeout.
    pub fn with_timeout(mut self, timeout: Duration) -> Self {
        self.timeout = Some(timeout);
        self
    }

    /// With a memory bound in MiB.
    pub fn with_memory_mb(mut self, mb: u64) -> Self {
        self.memory_bytes = mb.saturating_mul(1024 * 1024);
        self
    }

    /// Stopping as soon as `flag` is set (see [`Limits::stop`]).
    pub fn with_stop(mut self, flag: &'static AtomicBool) -> Self {
        self.stop = Some(StopFlag(flag));
        self
    }
}

/// When the time bound passes: at the deadline, or as soon as the stop flag is set. Copied into
/// the slow heuristics that check it within one evaluation.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Deadline {
    at: Option<Instant>,
    stop: Option<StopFlag>,
}

impl Deadline {
    /// Whether it has passed: a flag read and, with a timeout, a clock read.
    pub(crate) fn passed(&self) -> bool {
        self.stop.is_some_and(StopFlag::is_set) || self.at.is_some_and(|d| Instant::now() >= d)
    }
}

/// Which bound a search hit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum LimitHit {
    Time,
    Memory,
}

/// Checks the limits every few calls, so the hot loop pays for a clock read rarely.
#[derive(Debug)]
pub(crate) struct LimitChecker {
    deadline: Deadline,
    memory_bytes: u64,
    calls: u32,
}

impl LimitChecker {
    /// How many calls between two real checks.
    const EVERY: u32 = 256;

    pub(crate) fn new(limits: &Limits, start: Instant) -> Self {
        Self {
            deadline: Deadline { at: limits.timeout.map(|t| start + t), stop: limits.stop },
            memory_bytes: limits.memory_bytes,
            calls: 0,
        }
    }

    /// `used_bytes` is evaluated only on the calls that check, so it may be costly-ish.
    #[inline]
    pub(crate) fn check(&mut self, used_bytes: impl FnOnce() -> u64) -> Option<LimitHit> {
        self.calls = self.calls.wrapping_add(1);
        if !self.calls.is_multiple_of(Self::EVERY) {
            return None;
        }
        self.check_now(used_bytes())
    }

    /// Whether the deadline has passed, read from the clock on every call: for the places where
    /// one call costs far more than the clock (a heuristic evaluation), so that a slow
    /// heuristic such as LM-cut on a large task cannot run hundreds of evaluations past it.
    pub(crate) fn deadline_passed(&self) -> bool {
        self.deadline.passed()
    }

    /// The deadline (the timeout and the stop flag).
    pub(crate) fn deadline(&self) -> Deadline {
        self.deadline
    }

    /// A check right now (also done once before the search starts).
    pub(crate) fn check_now(&self, used_bytes: u64) -> Option<LimitHit> {
        if used_bytes > self.memory_bytes {
            return Some(LimitHit::Memory);
        }
        self.deadline.passed().then_some(LimitHit::Time)
    }
}
