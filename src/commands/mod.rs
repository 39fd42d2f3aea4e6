//! One file per subcommand: its raw flags (clap), their validation into a config, and the call
//! into the library crates.

pub mod bag;
pub mod convert;
pub mod demo;
pub mod experiment;
pub mod learn;
pub mod plan;
pub mod run;
pub mod schema;
pub mod sim;
pub mod skill;
pub mod validate;

use crate::cli::Command;
use crate::exit::CommandResult;

pub fn dispatch(command: Command) -> CommandResult {
    match command {
        Command::Plan(args) => plan::run(args),
        Command::Validate(args) => validate::run(args),
        Command::Convert(args) => convert::run(args),
        Command::Learn(args) => learn::run(args),
        Command::Skill(command) => skill::run(command),
        Command::Demo(args) => demo::run(args),
        Command::Run(args) => run::run(args),
        Command::Experiment(args) => experiment::run(args),
        Command::Schema(args) => schema::run(args),
        Command::Sim(command) => sim::run(command),
    }
}
