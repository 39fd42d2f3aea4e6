//! Shard K of N of an experiment's runs (issue 27): the deterministic split that lets one sweep
//! run as N independent jobs (a Slurm job array, Ray tasks) whose merged reports are the
//! unsharded experiment's, run for run.
//!
//! An experiment's runs are numbered from 0 over its problems in order and each problem's seeds
//! in order (run `p * runs + i` is problem `p` with seed `seed + i`, the numbering of
//! `--live-run`). Shard K holds the runs whose number is `K - 1` modulo N: round-robin, not
//! contiguous blocks, so every shard gets a share of every problem (a kitchen layout whose runs
//! are slow, or a long perturbation test, is spread over the shards instead of making one shard
//! the straggler), and the shards' sizes differ by at most one run. K counts from 1, as `1/3`
//! reads ("the first of three") and as `#SBATCH --array=1-N` numbers the tasks of a job array:
//! `--shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

/// Shard `k` of `n` (1 <= k <= n). [`Shard::WHOLE`] (1/1) is the unsharded experiment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "ShardFields", into = "ShardFields")]
pub struct Shard {
    k: usize,
    n: usize,
}

/// A shard that cannot be: not `K/N`, or K outside 1..=N.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ShardError {
    /// The text is not two whole numbers around a slash.
    #[error(
        "shard `{text}`: expected K/N, two whole numbers with 1 <= K <= N (1/3 is the first of \
         three shards)"
    )]
    Malformed {
        /// What was given.
        text: String,
    },
    /// K is 0 or greater than N (or N is 0).
    #[error("shard {k}/{n}: {}", out_of_range(*n))]
    OutOfRange {
        /// The shard's number.
        k: usize,
        /// The number of shards.
        n: usize,
    },
}

/// What K and N may be, for N shards.
fn out_of_range(n: usize) -> String {
    if n == 0 {
        "N counts the shards, at least 1".into()
    } else {
        format!(
            "K counts from 1 to N (the shards of {n} are 1/{n} to {n}/{n}; with Slurm, --array=1-{n})"
        )
    }
}

impl Shard {
    /// The whole experiment, as one shard.
    pub const WHOLE: Self = Self { k: 1, n: 1 };

    /// Shard `k` of `n`.
    ///
    /// # Errors
    /// [`ShardError::OutOfRange`] unless 1 <= k <= n.
    pub fn new(k: usize, n: usize) -> Result<Self, ShardError> {
        if k == 0 || k > n {
            return Err(ShardError::OutOfRange { k, n });
        }
        Ok(Self { k, n })
    }

    /// K, from 1.
    pub fn number(&self) -> usize {
        self.k
    }

    /// N.
    pub fn count(&self) -> usize {
        self.n
    }

    /// Whether run `run` (numbered over the whole experiment) is this shard's.
    pub fn contains(&self, run: usize) -> bool {
        run % self.n == self.k - 1
    }

    /// The shard that holds run `run` of a split into as many shards as this one's.
    pub fn holding(&self, run: usize) -> Self {
        Self { k: run % self.n + 1, n: self.n }
    }

    /// This shard's runs among `total`, in order.
    pub fn runs(&self, total: usize) -> std::iter::StepBy<std::ops::Range<usize>> {
        (self.k - 1..total).step_by(self.n)
    }

    /// How many of `total` runs are this shard's.
    pub fn len(&self, total: usize) -> usize {
        total.saturating_sub(self.k - 1).div_ceil(self.n)
    }

    /// Whether this shard holds none of `total` runs (it has more shards than runs).
    pub fn is_empty(&self, total: usize) -> bool {
        self.len(total) == 0
    }

    /// This shard's runs of problem `problem` when each problem has `runs` runs: the indices
    /// `i` (seed `seed + i`) within the problem, in order.
    pub fn problem_runs(&self, problem: usize, runs: usize) -> Vec<usize> {
        (0..runs).filter(|i| self.contains(problem * runs + i)).collect()
    }
}

impl Default for Shard {
    fn default() -> Self {
        Self::WHOLE
    }
}

/// The two numbers of `K/N`, whatever they are: a command line tells text that is no shard
/// (a usage error) from a shard that cannot be ([`Shard::new`]'s).
///
/// # Errors
/// [`ShardError::Malformed`] unless `text` is two whole numbers around a slash.
pub fn parse_numbers(text: &str) -> Result<(usize, usize), ShardError> {
    let malformed = || ShardError::Malformed { text: text.to_string() };
    let (k, n) = text.split_once('/').ok_or_else(malformed)?;
    let number = |s: &str| {
        // `usize::from_str` takes a leading `+`; a shard is digits only.
        let s = s.trim();
        if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit()) {
            return Err(malformed());
        }
        s.parse::<usize>().map_err(|_| malformed())
    };
    Ok((number(k)?, number(n)?))
}

impl FromStr for Shard {
    type Err = ShardError;

    /// `K/N`, as `--shard` takes it: `2/3`.
    fn from_str(text: &str) -> Result<Self, ShardError> {
        let (k, n) = parse_numbers(text)?;
        Self::new(k, n)
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

/// A shard as JSON: `{"k": 2, "n": 3}`, checked when read.
#[derive(Serialize, Deserialize)]
struct ShardFields {
    k: usize,
    n: usize,
}

impl TryFrom<ShardFields> for Shard {
    type Error = ShardError;

    fn try_from(fields: ShardFields) -> Result<Self, ShardError> {
        Self::new(fields.k, fields.n)
    }
}

impl From<Shard> for ShardFields {
    fn from(shard: Shard) -> Self {
        Self { k: shard.k, n: shard.n }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shards_cover_every_run_once_and_differ_by_at_most_one_run() {
        for n in 1..=7 {
            for total in 0..=20 {
                let mut seen = vec![0; total];
                let sizes: Vec<usize> = (1..=n)
                    .map(|k| {
                        let shard = Shard::new(k, n).unwrap();
                        let runs: Vec<usize> = shard.runs(total).collect();
                        for &r in &runs {
                            seen[r] += 1;
                            assert!(shard.contains(r) && shard.holding(r) == shard);
                        }
                        assert_eq!(runs.len(), shard.len(total), "{shard} of {total}");
                        runs.len()
                    })
                    .collect();
                assert!(seen.iter().all(|&c| c == 1), "n {n} total {total}: {seen:?}");
                let (min, max) = (sizes.iter().min().unwrap(), sizes.iter().max().unwrap());
                assert!(max - min <= 1, "n {n} total {total}: {sizes:?}");
            }
        }
    }

    #[test]
    fn a_shard_takes_every_nth_run_across_the_problems() {
        let shard: Shard = "2/3".parse().unwrap();
        assert_eq!(shard.runs(10).collect::<Vec<_>>(), [1, 4, 7]);
        // Two problems of 4 runs: runs 0-3 and 4-7; shard 2/3 holds 1, 4 and 7.
        assert_eq!(shard.problem_runs(0, 4), [1]);
        assert_eq!(shard.problem_runs(1, 4), [0, 3]);
        assert!(Shard::new(3, 3).unwrap().is_empty(2));
    }

    #[test]
    fn only_k_of_n_with_k_from_1_to_n_is_a_shard() {
        assert_eq!(" 1 / 3 ".parse::<Shard>().unwrap(), Shard::new(1, 3).unwrap());
        for bad in ["", "1", "1/", "/3", "a/3", "1/3/4", "-1/3", "+1/3", "1.0/3", "1 3"] {
            assert!(
                matches!(bad.parse::<Shard>(), Err(ShardError::Malformed { .. })),
                "{bad:?} parsed"
            );
        }
        for (k, n) in [(0, 3), (4, 3), (0, 0), (1, 0)] {
            assert_eq!(format!("{k}/{n}").parse::<Shard>(), Err(ShardError::OutOfRange { k, n }));
        }
        let json = serde_json::to_string(&Shard::new(2, 3).unwrap()).unwrap();
        assert_eq!(json, r#"{"k":2,"n":3}"#);
        assert!(serde_json::from_str::<Shard>(r#"{"k":4,"n":3}"#).is_err());
    }
}
