//! `planner skill show|eval` (being built; see the skills issue).

use std::path::PathBuf;

use crate::exit::{CommandResult, Failure};

#[derive(Debug, clap::Subcommand)]
pub enum SkillCommand {
    /// Print a learned skill's structure, sizes, coverage and learned arcs.
    Show {
        /// The skill file.
        skill: PathBuf,
    },
}

pub fn run(command: SkillCommand) -> CommandResult {
    match command {
        SkillCommand::Show { skill } => Err(Failure::new(
            crate::exit::Exit::Unsupported,
            miette::miette!("`planner skill show` is not built yet ({})", skill.display()),
        )),
    }
}
