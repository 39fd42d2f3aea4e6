//! Resource bounds of grounding and search: a wall-clock timeout and a memory bound, checked
//! cheaply.

use std::time::{Duration, Instant};

/// The default memory bound, in MiB: enough for tens of millions of states, and well below the
/// memory of the 2-core, 24 GiB machines this project targets, so several planners can run at once.
pub const DEFAULT_MEMORY_LIMIT_MB: u64 = 4096;

/// How much time and memory a search may use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Wall-clock time: of the search for [`crate::search`], of grounding and search together
    /// for [`crate::solve`]; `None` is unbounded.
    pub timeout: Option<Duration>,
    /// Bound on the search's own data (state registry, search nodes, open lists), in bytes, and
    /// for [`crate::solve`] on grounding's tables before it. Each estimates its size from what
    /// it stores and stops with an out-of-memory outcome.
    pub memory_bytes: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Self { timeout: None, memory_bytes: DEFAULT_MEMORY_LIMIT_MB * 1024 * 1024 }
    }
}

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
    deadline: Option<Instant>,
    memory_bytes: u64,
    calls: u32,
}

impl LimitChecker {
    /// How many calls between two real checks.
    const EVERY: u32 = 256;

    pub(crate) fn new(limits: &Limits, start: Instant) -> Self {
        Self {
            deadline: limits.timeout.map(|t| start + t),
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
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// The deadline, if there is a timeout.
    pub(crate) fn deadline(&self) -> Option<Instant> {
        self.deadline
    }

    /// A check right now (also done once before the search starts).
    pub(crate) fn check_now(&self, used_bytes: u64) -> Option<LimitHit> {
        if used_bytes > self.memory_bytes {
            return Some(LimitHit::Memory);
        }
        match self.deadline {
            Some(d) if Instant::now() >= d => Some(LimitHit::Time),
            _ => None,
        }
    }
}
