//! `planner learn` (being built; see the issue that owns it).

use std::path::PathBuf;

use crate::exit::{CommandResult, Failure};

#[derive(Debug, clap::Args)]
pub struct LearnArgs {
    /// Input file.
    pub input: PathBuf,
}

pub fn run(args: LearnArgs) -> CommandResult {
    Err(Failure::new(
        crate::exit::Exit::Unsupported,
        miette::miette!("`planner learn` is not built yet (input {})", args.input.display()),
    ))
}
