//! The `planner` command. CLI glue only: flags are parsed and validated here, the work is done by
//! the library crates (`planner`, `skills`, `sim`, `executor`).

mod cli;
mod commands;
mod exit;
mod output;
mod progress;
mod signals;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(err) => {
            // `--help` and `--version` are "errors" that print to stdout and succeed.
            let code = if err.use_stderr() { exit::Exit::Usage } else { exit::Exit::Success };
            let _ = err.print();
            return code.into();
        }
    };
    cli::init_tracing(cli.verbose);
    if let Err(error) = signals::install() {
        eprintln!("cannot install the SIGINT/SIGTERM handler: {error}");
        return exit::Exit::Internal.into();
    }
    // A panic is a bug of ours, never the user's: report it as an internal error with its own code.
    std::panic::set_hook(Box::new(|info| {
        eprintln!("internal error (a bug in planner, please report it): {info}");
    }));
    match std::panic::catch_unwind(|| commands::dispatch(cli.command)) {
        Ok(Ok(code)) => code.into(),
        Ok(Err(failure)) => {
            if let Some(report) = &failure.report {
                eprintln!("{report:?}");
            }
            failure.code.into()
        }
        Err(_) => exit::Exit::Internal.into(),
    }
}
