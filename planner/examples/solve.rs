//! Plans one problem with the library API and prints the plan's cost and the search counters:
//! a quick way to compare search settings without the CLI.
//!
//! ```text
//! cargo run --release -p planner --example solve -- PROBLEM [DOMAIN] [gbfs|eager-gbfs|astar|bfs] [ff|add|hmax|lmcut|blind]
//! ```

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use planner::{
    heuristic::HeuristicKind,
    limits::Limits,
    search::{SearchAlgorithm, SearchConfig},
};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(problem) = args.first().map(PathBuf::from) else {
        eprintln!("usage: solve PROBLEM [DOMAIN] [SEARCH] [HEURISTIC]");
        return ExitCode::from(2);
    };
    let domain =
        args.get(1).filter(|a| a.ends_with(".pddl") || a.ends_with(".yaml")).map(PathBuf::from);
    let rest: Vec<&String> = args.iter().skip(if domain.is_some() { 2 } else { 1 }).collect();
    let mut config = SearchConfig::satisficing();
    if let Some(s) = rest.first() {
        match s.parse::<SearchAlgorithm>() {
            Ok(a) => config.algorithm = a,
            Err(e) => {
                eprintln!("{e}");
                return ExitCode::from(2);
            }
        }
        config.heuristic = match config.algorithm {
            SearchAlgorithm::Astar => HeuristicKind::LmCut,
            SearchAlgorithm::Bfs => HeuristicKind::Blind,
            _ => HeuristicKind::Ff,
        };
    }
    if let Some(h) = rest.get(1) {
        match h.parse::<HeuristicKind>() {
            Ok(k) => config.heuristic = k,
            Err(e) => {
                eprintln!("{e}");
                return ExitCode::from(2);
            }
        }
    }
    config.preferred_operators = config.heuristic == HeuristicKind::Ff;
    let start = Instant::now();
    let (d, p) = match planner::load(&problem, domain.as_deref()) {
        Ok(dp) => dp,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(31);
        }
    };
    let (task, _) = match planner::ground::ground(&d, &p) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(31);
        }
    };
    let result = planner::search::search(&task, &config, &Limits::default());
    let s = &result.stats;
    let cost = result.outcome.plan().map(|p| p.cost.to_string()).unwrap_or_else(|| "-".into());
    println!(
        "{} cost {cost} expanded {} evaluated {} search {:.3}s total {:.3}s",
        result.outcome.name(),
        s.expanded,
        s.evaluated,
        s.search_time.as_secs_f64(),
        start.elapsed().as_secs_f64()
    );
    ExitCode::SUCCESS
}
