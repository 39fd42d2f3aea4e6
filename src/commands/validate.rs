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
    let (domain, problem) =
        planner::load(&args.problem, args.domain.as_deref()).map_err(failure)?;
    let text = std::fs::read(&args.plan)
        .map_err(|source| failure(planner::Error::Io { path: args.plan.clone(), source }))?;
    let text = String::from_utf8(text).map_err(|e| {
        failure(planner::Error::NotText {
            file: args.plan.display().to_string(),
            offset: e.utf8_error().valid_up_to(),
        })
    })?;
    let source = planner::Source::new(args.plan.display().to_string(), text);
    let steps = planner::parse_plan(&source).map_err(failure)?;
    let verdict = planner::validate(&domain, &problem, &steps).map_err(failure)?;
    if args.json {
        let json = serde_json::json!({
            "valid": verdict.is_valid(),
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
                crate::output::println(format_args!("Plan invalid: {f}"))?;
            }
            Ok(Exit::Negative)
        }
    }
}
