//! `planner schema FILE-KIND`: the JSON Schema of a YAML file users write, generated from the
//! types its loader reads. Editors use it to complete and check the file (with the YAML language
//! server: `# yaml-language-server: $schema=scene.schema.json` on the first line).

use clap::{Args, ValueEnum};

use crate::exit::{Exit, Failure};

#[derive(Debug, Args)]
pub struct SchemaArgs {
    /// Which file's schema to print.
    pub kind: SchemaKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SchemaKind {
    /// `scene.yaml`: the simulated world.
    Scene,
    /// `skills.yaml`: which skill carries out each action.
    Skills,
    /// `perception.yaml`: the rule that perceives each predicate.
    Perception,
    /// A perturbation schedule (`planner run --perturb FILE`).
    Perturbation,
    /// A teaching file (`demos/<skill>/teach.yaml`): how `planner demo` teaches a skill.
    Teach,
    /// `robot.yaml`: the ROS 2 topics of a real robot (`planner run --robot ros2`).
    Robot,
}

impl SchemaKind {
    /// The schema as pretty JSON text, with a final newline.
    pub fn text(self) -> Result<String, Failure> {
        let schema = match self {
            SchemaKind::Scene => sim::scene::scene_schema(),
            SchemaKind::Skills => executor::binding::skills_schema(),
            SchemaKind::Perception => executor::perception::PerceptionConfig::schema(),
            SchemaKind::Perturbation => sim::perturbation::perturbation_schema(),
            SchemaKind::Teach => sim::demonstrator::teach_schema(),
            SchemaKind::Robot => planner_ros2::RobotConfig::schema(),
        };
        serde_json::to_string_pretty(&schema)
            .map(|text| text + "\n")
            .map_err(|e| Failure::new(Exit::Internal, miette::Report::from_err(e)))
    }
}

pub fn run(args: SchemaArgs) -> Result<Exit, Failure> {
    crate::output::print(args.kind.text()?)?;
    Ok(Exit::Success)
}
