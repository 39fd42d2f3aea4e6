//! `planner validate [--domain D] PROBLEM PLAN [--json]`: check a plan like VAL. Exit 0 when the
//! plan is valid, 1 when it is not (the first failing step and literal, or the unmet goal).

use std::path::PathBuf;

use crate::exit::{CommandResult, Exit, Failure};

#[derive(Debug, clap::Args)]
pub struct ValidateArgs {
    /// The problem file (PDDL or YAML; may also hold the domain).
    pub problem: PathBuf,
    /// The plan file, IPC format: one `(action arg ...)` per line, `;` comments.
    pub plan: PathBuf,
    /// The domain file. Default: found beside the problem, as `planner plan` does.
    #[arg(long, value_name = "FILE")]
    pub domain: Option<PathBuf>,
    /// Print the verdict as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// A planner error as a failure: unsupported features exit 34, other input errors 31.
fn failure(error: planner::Error) -> Failure {
    let code = if error.is_unsupported() { Exit::Unsupported } else { Exit::Input };
    Failure::new(code, error)
}

pub fn run(args: ValidateArgs) -> CommandResult {
    // A signal is seen between the phases, each one pass over its input.
    let (domain, problem) =
        planner::load(&args.problem, args.domain.as_deref()).map_err(failure)?;
    crate::signals::check("no verdict")?;
    let steps = planner::validate::read_ipc_plan(&args.plan).map_err(failure)?;
    crate::signals::check("no verdict")?;
    let verdict = planner::validate(&domain, &problem, &steps).map_err(failure)?;
    crate::signals::check("no verdict")?;
    if args.json {
        let json = serde_json::json!({
            "valid": verdict.is_valid(),
            "plan_file": args.plan.display().to_string(),
            "steps": steps.len(),
            "steps_applied": verdict.steps_applied,
            "cost": verdict.cost,
            "unit_cost": verdict.unit_cost,
            "failure": verdict.failure.as_ref().map(|f| f.to_string()),
            "failure_detail": verdict.failure,
        });
        crate::output::println(format_args!("{json:#}"))?;
    }
    match &verdict.failure {
        None => {
            if !args.json {
                let kind = if verdict.unit_cost { "unit cost" } else { "general cost" };
                crate::output::println(format_args!(
                    "Plan valid: {} steps, cost {} ({kind})",
                    steps.len(),
                    verdict.cost
                ))?;
            }
            Ok(Exit::Success)
        }
        Some(f) => {
            if !args.json {
                // The plan file is named: the step's line alone does not say which file it is in.
                crate::output::println(format_args!("Plan invalid: {}: {f}", args.plan.display()))?;
            }
            Ok(Exit::Negative)
        }
    }
}
