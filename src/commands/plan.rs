//! `planner plan PROBLEM [--domain D] [--optimal | --search ...] [--heuristic ...] [--anytime]
//! [--timeout S] [--memory-limit MB] [--bound COST] [-o FILE] [--json] [--stats]`: ground and
//! search, print the plan in IPC format.

use std::path::PathBuf;
use std::time::Duration;

use planner::{
    heuristic::HeuristicKind,
    limits::Limits,
    plan::SearchOutcome,
    search::{CostType, SearchAlgorithm, SearchConfig, choice::SearchChoice},
};

use crate::exit::{CommandResult, Exit, Failure};

/// The search asked for with `--search`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SearchFlag {
    /// LAMA's first search: lazy greedy best-first search alternating h_FF and landmark-count
    /// queues with preferred operators (the default).
    Lama,
    /// Lazy greedy best-first search with one heuristic and preferred operators (the default
    /// when --heuristic is given).
    Gbfs,
    /// Eager greedy best-first search.
    EagerGbfs,
    /// A* (cost-optimal with an admissible heuristic).
    Astar,
    /// Breadth-first search (shortest plan in steps).
    Bfs,
}

/// The cost type asked for with `--cost-type`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum CostTypeFlag {
    /// One per action.
    One,
    /// Cost plus one.
    Plusone,
    /// The real costs.
    Normal,
}

/// The heuristic asked for with `--heuristic`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum HeuristicFlag {
    /// h_FF, the relaxed plan's cost, with preferred operators.
    Ff,
    /// h_add.
    Add,
    /// h_max (admissible).
    Hmax,
    /// LM-cut (admissible).
    Lmcut,
    /// 0 everywhere.
    Blind,
}

#[derive(Debug, clap::Args)]
pub struct PlanArgs {
    /// The problem file (PDDL or YAML; may also hold the domain).
    pub input: PathBuf,
    /// The domain file. Default: domain.pddl beside the problem, then <problem>-domain.pddl,
    /// domain_<problem>.pddl (as Fast Downward's driver looks for it).
    #[arg(long, value_name = "FILE")]
    pub domain: Option<PathBuf>,
    /// Find a cost-optimal plan: A* with LM-cut (or --heuristic hmax|blind).
    #[arg(long)]
    pub optimal: bool,
    /// The search algorithm. Default: lama, gbfs when --heuristic is given, astar with --optimal.
    #[arg(long, value_enum)]
    pub search: Option<SearchFlag>,
    /// The heuristic. Default: ff for greedy searches, lmcut for A*.
    #[arg(long, value_enum)]
    pub heuristic: Option<HeuristicFlag>,
    /// After the first plan, keep searching for cheaper ones (rounds of plan neighbourhood
    /// search and weighted A* with weights 5, 3, 2, 1 on the real costs, budgets doubling each
    /// round) until --timeout or a proof of optimality, printing each better plan's cost and
    /// length on stderr; the best plan is the output (with -o, written as each is found).
    #[arg(long)]
    pub anytime: bool,
    /// What the greedy searches' heuristics count per action under action costs: one (as
    /// lama-first), plusone (cost + 1, as LAMA 2011's first search) or normal (real costs).
    #[arg(long, value_enum, default_value_t = CostTypeFlag::One)]
    pub cost_type: CostTypeFlag,
    /// Leave type-based exploration (a queue of random (h, g) buckets, seeded with a constant)
    /// out of the default search's alternation.
    #[arg(long)]
    pub no_type_based: bool,
    /// With A* and LM-cut: evaluate each successor when it is generated instead of when it is
    /// first taken from the open list (queued until then under the landmarks it inherits).
    #[arg(long)]
    pub no_deferred_evaluation: bool,
    /// Stop after this many seconds (grounding included) with exit code 23 (with a plan found,
    /// --anytime stops there and succeeds).
    #[arg(long, value_name = "SECONDS")]
    pub timeout: Option<f64>,
    /// Stop when grounding's tables, or then the search's states and open lists, exceed this
    /// many MiB, with exit code 22.
    #[arg(long, value_name = "MB", default_value_t = planner::limits::DEFAULT_MEMORY_LIMIT_MB)]
    pub memory_limit: u64,
    /// Only look for plans cheaper than this; none found gives exit code 12.
    #[arg(long, value_name = "COST")]
    pub bound: Option<u64>,
    /// Write the plan to this file instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Print a JSON result on stdout instead of the plan.
    #[arg(long)]
    pub json: bool,
    /// Print grounding and search statistics on stderr.
    #[arg(long)]
    pub stats: bool,
}

/// The validated command line.
#[derive(Debug)]
struct Config {
    problem: PathBuf,
    domain: Option<PathBuf>,
    search: SearchConfig,
    limits: Limits,
    memory_mb: u64,
    output: Option<PathBuf>,
    json: bool,
    stats: bool,
}

impl Config {
    fn from_args(args: PlanArgs) -> Result<Self, Failure> {
        let choice = SearchChoice {
            optimal: args.optimal,
            algorithm: args.search.map(|s| match s {
                SearchFlag::Lama => SearchAlgorithm::Lama,
                SearchFlag::Gbfs => SearchAlgorithm::Gbfs,
                SearchFlag::EagerGbfs => SearchAlgorithm::EagerGbfs,
                SearchFlag::Astar => SearchAlgorithm::Astar,
                SearchFlag::Bfs => SearchAlgorithm::Bfs,
            }),
            heuristic: args.heuristic.map(|h| match h {
                HeuristicFlag::Ff => HeuristicKind::Ff,
                HeuristicFlag::Add => HeuristicKind::Add,
                HeuristicFlag::Hmax => HeuristicKind::Max,
                HeuristicFlag::Lmcut => HeuristicKind::LmCut,
                HeuristicFlag::Blind => HeuristicKind::Blind,
            }),
            anytime: args.anytime,
            cost_type: match args.cost_type {
                CostTypeFlag::One => CostType::One,
                CostTypeFlag::Plusone => CostType::PlusOne,
                CostTypeFlag::Normal => CostType::Normal,
            },
            type_based: !args.no_type_based,
            deferred_evaluation: !args.no_deferred_evaluation,
            bound: args.bound,
        };
        let search = choice.config().map_err(Failure::config)?;
        let timeout = match args.timeout {
            None => None,
            Some(t) if t.is_finite() && t > 0.0 && t < 1e9 => Some(Duration::from_secs_f64(t)),
            Some(t) => {
                return Err(Failure::config(format!(
                    "--timeout {t}: expected a positive number of seconds"
                )));
            }
        };
        if args.memory_limit == 0 {
            return Err(Failure::config("--memory-limit 0: expected a positive number of MiB"));
        }
        Ok(Self {
            problem: args.input,
            domain: args.domain,
            search,
            // SIGINT and SIGTERM stop grounding and search at their next deadline check.
            limits: timeout
                .map_or(Limits::new(), |t| Limits::new().with_timeout(t))
                .with_memory_mb(args.memory_limit)
                .with_stop(crate::signals::stop_flag()),
            memory_mb: args.memory_limit,
            output: args.output,
            json: args.json,
            stats: args.stats,
        })
    }
}

/// A planner error as a failure: unsupported features exit 34, other input errors 31.
fn failure(error: planner::Error) -> Failure {
    let code = if error.is_unsupported() { Exit::Unsupported } else { Exit::Input };
    Failure::new(code, error)
}

pub fn run(args: PlanArgs) -> CommandResult {
    let config = Config::from_args(args)?;
    if let Some(output) = &config.output {
        let mut inputs = vec![config.problem.as_path()];
        let candidates = planner::load::domain_candidates(&config.problem);
        match &config.domain {
            Some(domain) => inputs.push(domain),
            None => inputs.extend(candidates.iter().map(PathBuf::as_path)),
        }
        crate::output::refuse_overwriting(output, &inputs)?;
    }
    // Said without -v: a stale twin means the plan is for what the user did not edit.
    let domain = config.domain.clone().or_else(|| planner::load::locate_domain(&config.problem));
    for file in std::iter::once(&config.problem).chain(domain.as_ref()) {
        if let Some(stale) = planner::stale_twin::stale_twin(file) {
            tracing::warn!("{stale}");
        }
    }
    let started = std::time::Instant::now();
    let anytime = config.search.anytime;
    // Each plan goes to -o as it is found, so the file holds the best plan so far whatever ends
    // the run (a bound during improvement, a kill); the first error is returned after.
    let mut write_error = None;
    let mut report = |plan: &planner::Plan| {
        if let Some(path) = &config.output
            && write_error.is_none()
            && let Err(e) = crate::output::write_atomically(path, plan.to_ipc())
        {
            write_error = Some(e);
        }
        if anytime {
            eprintln!(
                "plan: cost {}, {} steps, at {:.3} s",
                plan.cost,
                plan.len(),
                started.elapsed().as_secs_f64()
            );
        }
    };
    let solution = planner::solve::solve_files_reporting(
        &config.problem,
        config.domain.as_deref(),
        &config.search,
        &config.limits,
        &mut report,
    )
    .map_err(failure)?;
    if let Some(e) = write_error {
        return Err(e);
    }
    if crate::signals::stopped() {
        // Each plan -o holds was complete when written; nothing else is.
        return Err(crate::signals::stopped_failure(
            match (&config.output, solution.result.outcome.plan()) {
                (Some(path), Some(plan)) => {
                    format!("{} holds the best plan found (cost {})", path.display(), plan.cost)
                }
                _ => "no plan was written".to_owned(),
            },
        ));
    }
    let ground_stats = &solution.grounding;
    let result = &solution.result;
    let stats = &result.stats;

    if config.stats {
        eprintln!(
            "grounding: {} facts, {} operators ({} reachable atoms) in {:.3} s",
            ground_stats.facts,
            ground_stats.operators,
            ground_stats.reachable_atoms,
            ground_stats.time.as_secs_f64()
        );
        eprintln!(
            "search ({} with {}): {} expanded, {} generated, {} evaluated, {} dead ends, {} symmetric successors pruned, {} states, initial h {}, {:.3} s, ~{:.1} MiB",
            config.search.algorithm,
            config.search.heuristic,
            stats.expanded,
            stats.generated,
            stats.evaluated,
            stats.dead_ends,
            stats.symmetric_pruned,
            stats.registered,
            stats.initial_h.map_or("inf".to_owned(), |h| h.to_string()),
            stats.search_time.as_secs_f64(),
            stats.peak_memory_bytes as f64 / (1024.0 * 1024.0)
        );
        eprintln!("total time: {:.3} s", solution.time.as_secs_f64());
    }

    if let (Some(plan), Some(path)) = (result.outcome.plan(), &config.output) {
        crate::output::write_atomically(path, plan.to_ipc())?;
    }
    if config.json {
        let plan = result.outcome.plan();
        let json = serde_json::json!({
            "solved": plan.is_some(),
            "outcome": result.outcome.name(),
            "plan": plan.map(|p| p.steps.iter().map(|s| s.label()).collect::<Vec<_>>()).unwrap_or_default(),
            "cost": plan.map(|p| p.cost),
            "length": plan.map(|p| p.len()),
            "unit_cost": solution.task.as_ref().map(|t| t.is_unit_cost()),
            "expanded": stats.expanded,
            "generated": stats.generated,
            "evaluated": stats.evaluated,
            "initial_h": stats.initial_h,
            "facts": ground_stats.facts,
            "operators": ground_stats.operators,
            "grounding_time_s": ground_stats.time.as_secs_f64(),
            "search_time_s": stats.search_time.as_secs_f64(),
            "total_time_s": solution.time.as_secs_f64(),
            "search": config.search.algorithm.name(),
            "heuristic": config.search.heuristic.name(),
        });
        crate::output::println(format_args!("{json:#}"))?;
    } else if let Some(plan) = result.outcome.plan() {
        if config.output.is_none() {
            crate::output::print(format_args!("{}", plan.to_ipc()))?;
        } else {
            eprintln!("plan found: {} steps, cost {}", plan.len(), plan.cost);
        }
    }
    Ok(match result.outcome {
        SearchOutcome::Solved(_) => Exit::Success,
        SearchOutcome::Unsolvable => {
            eprintln!("no plan: the task is unsolvable (search space exhausted)");
            Exit::Unsolvable
        }
        SearchOutcome::Incomplete => {
            eprintln!("no plan within the bound: the search ended without a plan (incomplete)");
            Exit::Incomplete
        }
        SearchOutcome::OutOfTime => {
            eprintln!(
                "no plan: out of time after {:.3} s{}",
                solution.time.as_secs_f64(),
                if solution.stopped_in_grounding() { ", during grounding" } else { "" }
            );
            Exit::OutOfTime
        }
        SearchOutcome::OutOfMemory => {
            let stage = if solution.stopped_in_grounding() { "grounding" } else { "the search" };
            eprintln!("no plan: {stage} exceeded the memory bound of {} MiB", config.memory_mb);
            Exit::OutOfMemory
        }
    })
}
