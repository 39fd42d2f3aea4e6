//! `planner convert IN [-o OUT] [--to pddl|yaml]`: a domain and/or problem between PDDL and YAML.

use std::path::{Path, PathBuf};

use crate::exit::{CommandResult, Exit, Failure};

/// The output format asked for with `--to`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Target {
    /// PDDL, IPC syntax.
    Pddl,
    /// The YAML form of the same AST.
    Yaml,
}

#[derive(Debug, clap::Args)]
pub struct ConvertArgs {
    /// The domain or problem file to convert (.pddl, .yaml or .yml; a file may hold both).
    pub input: PathBuf,
    /// Write the result to this file instead of stdout; its extension gives the format.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// The output format. Default: from the extension of -o, else the other format than the
    /// input's.
    #[arg(long, value_enum)]
    pub to: Option<Target>,
}

/// The validated command line.
#[derive(Debug)]
struct Config {
    input: PathBuf,
    output: Option<PathBuf>,
    to: planner::load::Format,
}

impl Config {
    fn from_args(args: ConvertArgs) -> Result<Self, Failure> {
        let from_output = match &args.output {
            Some(path) => match planner::load::Format::from_extension(path) {
                Some(format) => Some(format),
                None if args.to.is_some() => None,
                None => {
                    return Err(Failure::config(format!(
                        "cannot tell the output format from {}: expected a .pddl, .yaml or .yml file, or --to pddl|yaml",
                        path.display()
                    )));
                }
            },
            None => None,
        };
        let asked = args.to.map(|t| match t {
            Target::Pddl => planner::load::Format::Pddl,
            Target::Yaml => planner::load::Format::Yaml,
        });
        let to = match (asked, from_output) {
            (Some(asked), Some(ext)) if asked != ext => {
                return Err(Failure::config(format!(
                    "--to {} contradicts the extension of {}",
                    if asked == planner::load::Format::Pddl { "pddl" } else { "yaml" },
                    args.output
                        .as_deref()
                        .map(Path::display)
                        .map(|d| d.to_string())
                        .unwrap_or_default()
                )));
            }
            (Some(format), _) | (None, Some(format)) => format,
            // No hint: the other format than the input's.
            (None, None) => match planner::load::Format::from_extension(&args.input) {
                Some(planner::load::Format::Yaml) => planner::load::Format::Pddl,
                _ => planner::load::Format::Yaml,
            },
        };
        Ok(Self { input: args.input, output: args.output, to })
    }
}

/// A planner error as a failure: unsupported features exit 34, other input errors 31.
fn failure(error: planner::Error) -> Failure {
    let code = if error.is_unsupported() { Exit::Unsupported } else { Exit::Input };
    Failure::new(code, error)
}

pub fn run(args: ConvertArgs) -> CommandResult {
    let config = Config::from_args(args)?;
    if let Some(output) = &config.output {
        crate::output::refuse_overwriting(output, &[&config.input])?;
    }
    // A signal is seen between the phases, each one pass over the input; -o is written whole
    // or not at all.
    let (document, source) = planner::load::load_document(&config.input).map_err(failure)?;
    crate::signals::check("nothing was written")?;
    // A domain is self-contained: check it, so a converted file is a valid one. A problem is
    // checked when its domain is in the same file.
    if let Some(domain) = &document.domain {
        planner::check::check_domain(domain, &source).map_err(failure)?;
        if let Some(problem) = &document.problem {
            planner::check::check_problem(domain, problem, &source).map_err(failure)?;
        }
    }
    let text = match config.to {
        planner::load::Format::Pddl => planner::write::write_document(&document),
        planner::load::Format::Yaml => planner::yaml::to_yaml(&document).map_err(failure)?,
    };
    crate::signals::check("nothing was written")?;
    match &config.output {
        Some(path) => crate::output::write_atomically(path, &text)?,
        None => crate::output::print(format_args!("{text}"))?,
    }
    Ok(Exit::Success)
}
