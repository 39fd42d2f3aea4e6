//! What one shard of an experiment made, as `planner experiment --shard K/N --json` prints it,
//! and the merge of every shard's results into the unsharded experiment's summaries (issue 27).
//!
//! A shard's results name the experiment and the settings that decide its runs, the shard, the
//! problems in order, and each run made with its number over the whole experiment
//! ([`crate::shard`]), its problem and its seed. Merging checks that the files are shards of one
//! experiment and that together they hold every run exactly once, then summarises each problem's
//! reports in seed order: the summaries equal the unsharded experiment's, field for field, since
//! the same seed makes the same report.
//!
//! A caller that runs an experiment itself (the Python bindings) makes the same file: for each
//! problem `p`, run [`crate::shard::Shard::problem_runs`]`(p, runs)` with
//! [`crate::experiment::run_indices_on`] and [`ShardResults::push`] each report.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::experiment::ExperimentSummary;
use crate::report::RunReport;
use crate::shard::Shard;

/// One shard's runs of an experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShardResults {
    /// The experiment as named (`heat-croissant`, a problem file).
    pub experiment: String,
    /// The settings that decide its runs, as one string (the CLI's flags: `--perturb random
    /// --random-count 3 --execution per-cycle ...`); shards merge only when it is the same.
    pub settings: String,
    /// Which shard.
    pub shard: Shard,
    /// The first seed: run `i` of a problem has seed `seed + i`.
    pub seed: u64,
    /// Runs per problem.
    pub runs_per_problem: usize,
    /// The problems' names, in order (a problem of no run of this shard too).
    pub problems: Vec<String>,
    /// The runs made, in run order.
    pub runs: Vec<ShardRun>,
}

/// One run of a sharded experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShardRun {
    /// Its number over the whole experiment: `problem index * runs_per_problem + i`.
    pub run: usize,
    /// The problem's name (one of [`ShardResults::problems`]).
    pub problem: String,
    /// Its seed, `seed + i`.
    pub seed: u64,
    /// The object's final distance to the goal cell's centre (maze experiments).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub final_error: Option<f64>,
    /// The run's report, as `planner run --json` prints it.
    pub report: RunReport,
}

/// Why shards' results do not merge. Each names the file (and the record) at fault.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    /// A file is not JSON, or not a shard's results.
    #[error(
        "{}:{line}:{column}: not the --json of `planner experiment --shard K/N`: {message}",
        path.display()
    )]
    Json {
        /// The file.
        path: PathBuf,
        /// Where, from 1.
        line: usize,
        /// Where, from 1.
        column: usize,
        /// serde's message: what was expected.
        message: String,
    },
    /// Two files are shards of different experiments, or of different splits.
    #[error(
        "{} and {} are shards of different experiments: {field} `{this}` against `{that}`",
        path.display(), other.display()
    )]
    Different {
        /// The file that differs from the first.
        path: PathBuf,
        /// The first file.
        other: PathBuf,
        /// The field that differs (`settings`, `shard count`, …).
        field: &'static str,
        /// Its value in `path`.
        this: String,
        /// Its value in `other`.
        that: String,
    },
    /// A run record that does not fit its file's experiment or shard.
    #[error("{}: run record {index} (run {run}): {why}", path.display())]
    Record {
        /// The file.
        path: PathBuf,
        /// The record's position in `runs`, from 0.
        index: usize,
        /// Its run number.
        run: usize,
        /// What does not fit.
        why: String,
    },
    /// A run is in two files (the same shard given twice).
    #[error("run {run} is in both {} and {} (the same shard given twice?)", first.display(), second.display())]
    Duplicate {
        /// The run number.
        run: usize,
        /// The first file holding it.
        first: PathBuf,
        /// The second.
        second: PathBuf,
    },
    /// Runs no file holds.
    #[error(
        "{missing} of the experiment's {total} runs in no file: runs {runs} (of shard {shards}); \
         merge every shard's results (a shard that was stopped holds fewer runs)"
    )]
    Missing {
        /// How many.
        missing: usize,
        /// The experiment's runs.
        total: usize,
        /// The first missing runs, listed.
        runs: String,
        /// The shards that should have held them, listed.
        shards: String,
    },
    /// No file was given.
    #[error("no shard results to merge")]
    Nothing,
}

impl ShardResults {
    /// The results of `shard` of an experiment, before its runs.
    pub fn new(
        experiment: impl Into<String>,
        settings: impl Into<String>,
        shard: Shard,
        seed: u64,
        runs_per_problem: usize,
        problems: Vec<String>,
    ) -> Self {
        Self {
            experiment: experiment.into(),
            settings: settings.into(),
            shard,
            seed,
            runs_per_problem,
            problems,
            runs: Vec::new(),
        }
    }

    /// The experiment's runs over every problem (all shards).
    pub fn total_runs(&self) -> usize {
        self.problems.len() * self.runs_per_problem
    }

    /// Adds problem `problem`'s run with `report` (its seed says which run it is).
    pub fn push(&mut self, problem: usize, report: RunReport, final_error: Option<f64>) {
        let i = report.seed.wrapping_sub(self.seed) as usize;
        self.runs.push(ShardRun {
            run: problem * self.runs_per_problem + i,
            problem: self.problems.get(problem).cloned().unwrap_or_default(),
            seed: report.seed,
            final_error,
            report,
        });
    }

    /// Per problem with runs here, in problem order, the summary of its runs in run order; for
    /// merged results, the unsharded experiment's summaries.
    pub fn summaries(&self) -> Vec<ExperimentSummary> {
        let mut by_problem: BTreeMap<usize, Vec<&ShardRun>> = BTreeMap::new();
        for r in &self.runs {
            by_problem.entry(r.run / self.runs_per_problem.max(1)).or_default().push(r);
        }
        by_problem
            .into_values()
            .map(|mut runs| {
                runs.sort_by_key(|r| r.run);
                let name = runs[0].problem.clone();
                let errors = runs.iter().filter_map(|r| r.final_error).collect();
                let reports = runs.into_iter().map(|r| r.report.clone()).collect();
                ExperimentSummary::new(name, reports, errors)
            })
            .collect()
    }

    /// Reads a shard's `--json`.
    ///
    /// # Errors
    /// [`Error::Read`], or [`MergeError::Json`] at the line and column serde stopped.
    pub fn read(path: &Path) -> Result<Self> {
        let text = crate::text_file::read_text(path)?;
        // serde would read the array as the struct's fields in order, and say so obscurely.
        if text.trim_start().starts_with('[') {
            let at = text.len() - text.trim_start().len();
            let line = 1 + text[..at].matches('\n').count();
            let column = 1 + at - text[..at].rfind('\n').map_or(0, |i| i + 1);
            return Err(Error::from(MergeError::Json {
                path: path.to_path_buf(),
                line,
                column,
                message: "an array: the --json of an unsharded experiment (its summaries); only \
                          shards' results merge"
                    .into(),
            }));
        }
        serde_json::from_str(&text).map_err(|e| {
            let (line, column) = (e.line(), e.column());
            let message = e.to_string();
            // The location leads the message already.
            let suffix = format!(" at line {line} column {column}");
            let message = message.strip_suffix(&suffix).unwrap_or(&message).to_string();
            Error::from(MergeError::Json { path: path.to_path_buf(), line, column, message })
        })
    }

    /// The experiment's results from its shards' (each with the file it came from): every run
    /// once, in run order, as [`Shard::WHOLE`].
    ///
    /// # Errors
    /// [`MergeError`]: shards of different experiments or splits, a record that does not fit
    /// its shard, a run in two files, runs in none.
    pub fn merge(files: Vec<(PathBuf, ShardResults)>) -> std::result::Result<Self, MergeError> {
        let mut files = files.into_iter();
        let (first_path, first) = files.next().ok_or(MergeError::Nothing)?;
        let mut held: BTreeMap<usize, PathBuf> = BTreeMap::new();
        let mut merged = Self { shard: Shard::WHOLE, runs: Vec::new(), ..first.clone() };
        for (path, mut results) in std::iter::once((first_path.clone(), first.clone())).chain(files)
        {
            first.same_experiment(&results).map_err(|(field, that, this)| {
                MergeError::Different {
                    path: path.clone(),
                    other: first_path.clone(),
                    field,
                    this,
                    that,
                }
            })?;
            for (index, run) in std::mem::take(&mut results.runs).into_iter().enumerate() {
                let record = |why: String| MergeError::Record {
                    path: path.clone(),
                    index,
                    run: run.run,
                    why,
                };
                results.check(&run).map_err(record)?;
                if let Some(first) = held.insert(run.run, path.clone()) {
                    return Err(MergeError::Duplicate { run: run.run, first, second: path });
                }
                merged.runs.push(run);
            }
        }
        let total = merged.total_runs();
        let missing: Vec<usize> = (0..total).filter(|r| !held.contains_key(r)).collect();
        if !missing.is_empty() {
            let mut shards: Vec<Shard> = missing.iter().map(|&r| first.shard.holding(r)).collect();
            shards.sort_by_key(Shard::number);
            shards.dedup();
            return Err(MergeError::Missing {
                missing: missing.len(),
                total,
                runs: listed(&missing, 10),
                shards: listed(&shards, 10),
            });
        }
        merged.runs.sort_by_key(|r| r.run);
        Ok(merged)
    }

    /// `Err((field, self's value, other's value))` when `other` is not a shard of the same
    /// experiment split the same way.
    fn same_experiment(
        &self,
        other: &Self,
    ) -> std::result::Result<(), (&'static str, String, String)> {
        let fields = [
            ("experiment", self.experiment.clone(), other.experiment.clone()),
            ("settings", self.settings.clone(), other.settings.clone()),
            ("seed", self.seed.to_string(), other.seed.to_string()),
            (
                "runs_per_problem",
                self.runs_per_problem.to_string(),
                other.runs_per_problem.to_string(),
            ),
            ("problems", self.problems.join(", "), other.problems.join(", ")),
            ("shard count", self.shard.count().to_string(), other.shard.count().to_string()),
        ];
        match fields.into_iter().find(|(_, a, b)| a != b) {
            Some(differs) => Err(differs),
            None => Ok(()),
        }
    }

    /// Why `run` is not one of this shard's runs as numbered, named and seeded.
    fn check(&self, run: &ShardRun) -> std::result::Result<(), String> {
        let total = self.total_runs();
        if run.run >= total {
            return Err(format!("the experiment has runs 0 to {}", total.saturating_sub(1)));
        }
        if !self.shard.contains(run.run) {
            return Err(format!(
                "shard {} holds runs {} modulo {}, not this one (shard {})",
                self.shard,
                self.shard.number() - 1,
                self.shard.count(),
                self.shard.holding(run.run)
            ));
        }
        let problem = &self.problems[run.run / self.runs_per_problem];
        if &run.problem != problem {
            return Err(format!(
                "its problem is `{}`, the experiment's is `{problem}`",
                run.problem
            ));
        }
        let seed = self.seed + (run.run % self.runs_per_problem) as u64;
        if run.seed != seed || run.report.seed != seed {
            return Err(format!(
                "its seed is {} (report {}), the experiment's is {seed}",
                run.seed, run.report.seed
            ));
        }
        Ok(())
    }
}

/// The first `most` of `items`, comma separated, `…` after them when there are more.
fn listed<T: std::fmt::Display>(items: &[T], most: usize) -> String {
    let mut text: Vec<String> = items.iter().take(most).map(ToString::to_string).collect();
    if items.len() > most {
        text.push("…".into());
    }
    text.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A run report of `problem` with `seed`, its goal reached on even seeds.
    fn report(problem: &str, seed: u64) -> RunReport {
        serde_json::from_value(serde_json::json!({
            "problem": problem, "seed": seed, "goal_reached": seed.is_multiple_of(2), "goal": "(done)",
            "end_reason": "", "initial_plan": ["(a)"], "actions": [], "replans": [],
            "perturbations": [], "final_facts": [], "final_positions": {}, "steps": seed,
            "sim_time": 0.1 * seed as f64
        }))
        .expect("a report")
    }

    /// Shard `k` of `n` of two problems of three runs from seed 10, made as a caller would.
    fn shard(k: usize, n: usize) -> ShardResults {
        let shard = Shard::new(k, n).expect("a shard");
        let problems = vec!["a".to_string(), "b".to_string()];
        let mut results = ShardResults::new("exp", "--flags", shard, 10, 3, problems.clone());
        for (p, name) in problems.iter().enumerate() {
            for i in shard.problem_runs(p, 3) {
                results.push(p, report(name, 10 + i as u64), None);
            }
        }
        results
    }

    fn files(shards: &[(usize, usize)]) -> Vec<(PathBuf, ShardResults)> {
        shards.iter().map(|&(k, n)| (PathBuf::from(format!("{k}.json")), shard(k, n))).collect()
    }

    #[test]
    fn merged_shards_summarise_as_the_whole_experiment() {
        let whole = shard(1, 1);
        let merged = ShardResults::merge(files(&[(2, 2), (1, 2)])).expect("merges");
        assert_eq!(merged, whole);
        assert_eq!(merged.runs.iter().map(|r| r.run).collect::<Vec<_>>(), [0, 1, 2, 3, 4, 5]);
        let summaries = merged.summaries();
        assert_eq!(summaries.len(), 2);
        let direct =
            ExperimentSummary::new("b", (10..13).map(|s| report("b", s)).collect(), vec![]);
        assert_eq!(
            serde_json::to_value(&summaries[1]).expect("JSON"),
            serde_json::to_value(&direct).expect("JSON")
        );
    }

    #[test]
    fn shards_that_do_not_make_the_experiment_do_not_merge() {
        let error = ShardResults::merge(files(&[(1, 2)])).expect_err("run 1, 3, 5 missing");
        assert!(matches!(&error, MergeError::Missing { missing: 3, .. }), "{error}");
        assert!(error.to_string().contains("runs 1, 3, 5 (of shard 2/2)"), "{error}");
        let error = ShardResults::merge(files(&[(1, 2), (2, 2), (1, 2)])).expect_err("twice");
        assert!(matches!(error, MergeError::Duplicate { run: 0, .. }), "{error}");
        let error = ShardResults::merge(files(&[(1, 2), (2, 3)])).expect_err("splits differ");
        assert!(matches!(error, MergeError::Different { field: "shard count", .. }), "{error}");
        let mut moved = files(&[(1, 2), (2, 2)]);
        moved[1].1.runs[0].run = 3;
        let error = ShardResults::merge(moved).expect_err("run 3 is shard 2's");
        assert!(matches!(error, MergeError::Record { index: 0, run: 3, .. }), "{error}");
        assert!(matches!(ShardResults::merge(Vec::new()), Err(MergeError::Nothing)));
    }
}
