//! The raw command line (clap derive). Each subcommand's flags live beside its code in
//! `commands/`, and each command validates them into a config before anything runs.

use clap::{ArgAction, Parser, Subcommand};

use crate::commands;

#[derive(Debug, Parser)]
#[command(
    name = "planner",
    version,
    about = "Task planning with IS²L learned skills: plan PDDL/YAML domains, learn skills from demonstrations, run them in a simulated kitchen",
    propagate_version = true
)]
pub struct Cli {
    /// More log output on stderr (-v info, -vv debug, -vvv trace). RUST_LOG overrides it.
    #[arg(short, long, action = ArgAction::Count, global = true)]
    pub verbose: u8,

    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Plan a PDDL or YAML problem and print the plan in IPC format.
    Plan(commands::plan::PlanArgs),
    /// Check a plan against a problem, like VAL: the first failing step, or the unmet goal.
    Validate(commands::validate::ValidateArgs),
    /// Convert a domain or problem between PDDL and YAML.
    Convert(commands::convert::ConvertArgs),
    /// Learn an IS²L skill from demonstrations.
    Learn(commands::learn::LearnArgs),
    /// Inspect or evaluate a learned skill.
    #[command(subcommand)]
    Skill(commands::skill::SkillCommand),
    /// Record demonstrations of a skill with the scripted teacher in a simulated scene.
    Demo(commands::demo::DemoArgs),
    /// Plan, then execute the plan with IS²L skills in the simulated world or on a ROS 2 robot
    /// (--robot ros2), replanning on stalls.
    Run(commands::run::RunArgs),
    /// Run one of the paper's experiments over many seeds and print its table.
    Experiment(commands::experiment::ExperimentArgs),
    /// Print the JSON Schema of a YAML file kind (scene, skills, perception, perturbation, robot, teach) for editors.
    Schema(commands::schema::SchemaArgs),
    /// The simulator as a ROS 2 robot (`planner sim serve SCENE`).
    #[command(subcommand)]
    Sim(commands::sim::SimCommand),
}

pub fn init_tracing(verbose: u8) {
    let level = match verbose {
        0 => "warn",
        1 => "info",
        2 => "debug",
        _ => "trace",
    };
    // rustdds warns of every datagram it splits (loopback's MTU): below the default's interest.
    let level = if verbose < 2 { format!("{level},rustdds=error") } else { level.to_string() };
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(level));
    // Colours only on a terminal: logs piped to a file stay plain text.
    let ansi = std::io::IsTerminal::is_terminal(&std::io::stderr());
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_ansi(ansi)
        .try_init();
}
