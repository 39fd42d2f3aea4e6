//! `planner plan` (being built; see the issue that owns it).

use std::path::PathBuf;

use crate::exit::{CommandResult, Failure};

#[derive(Debug, clap::Args)]
pub struct PlanArgs {
    /// Input file.
    pub input: PathBuf,
}

pub fn run(args: PlanArgs) -> CommandResult {
    Err(Failure::new(
        crate::exit::Exit::Unsupported,
        miette::miette!("`planner plan` is not built yet (input {})", args.input.display()),
    ))
}
