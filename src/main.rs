//! The `planner` command. CLI glue only: flags are parsed and validated here, the work is done by
//! the library crates (`planner`, `skills`, `sim`, `executor`).

mod cli;
mod commands;
mod exit;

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
    // A panic is a bug of ours, never the user's: report it as an internal error with its own code.
    std::panic::set_hook(Box::new(|info| {
        if !is_closed_stdout(info.payload()) {
            eprintln!("internal error (a bug in planner, please report it): {info}");
        }
    }));
    match std::panic::catch_unwind(|| commands::dispatch(cli.command)) {
        Ok(Ok(code)) => code.into(),
        Ok(Err(failure)) => {
            eprintln!("{:?}", failure.report);
            failure.code.into()
        }
        // The reader of our output went away (`planner plan ... | head`): stop quietly, as a Unix
        // tool does on SIGPIPE, which Rust ignores so that `println!` panics instead.
        Err(payload) if is_closed_stdout(payload.as_ref()) => exit::Exit::Success.into(),
        Err(_) => exit::Exit::Internal.into(),
    }
}

/// Whether a panic is `println!`'s on a closed stdout pipe rather than a bug.
fn is_closed_stdout(payload: &(dyn std::any::Any + Send)) -> bool {
    let message = payload
        .downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| payload.downcast_ref::<&str>().copied())
        .unwrap_or_default();
    message.starts_with("failed printing to stdout") && message.contains("Broken pipe")
}
