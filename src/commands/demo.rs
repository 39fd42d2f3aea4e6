//! `planner demo SKILL --scene FILE [-n K] [--seed S] [--first-index N] [--teach FILE] -o DIR`:
//! record K demonstrations of a skill with the scripted teacher in a simulated scene, as MCAP
//! files `DIR/<skill>-<i>.mcap`, i from N. A skill with a teaching file (`--teach FILE`, or
//! `DIR/demos/SKILL/teach.yaml` with `--domain DIR`) is performed as that file says; the
//! shipped skills without one have their scripts built in. With `--robot mujoco` each
//! demonstration is also performed by MuJoCo's gripper and recorded from it
//! (`physics::teach`), kept only if it did what it did in the simulator.

use std::path::{Path, PathBuf};

use sim::demonstrator::Recording;
use skills::Demonstration;

use super::run::SimWorld;
use crate::exit::{CommandResult, Exit, Failure};

#[derive(Debug, clap::Args)]
pub struct DemoArgs {
    /// The skill to demonstrate: any skill with a teaching file (the kitchen's press is one), or
    /// a built-in one: grasp, grasp-from-dish, grasp-from-pan, release, release-into-pan,
    /// release-into-dish, push-{left,right,far,close}, set-{left,right,front,back}.
    pub skill: String,
    /// The skill's teaching file (default: DIR/demos/SKILL/teach.yaml with --domain DIR, when
    /// it exists).
    #[arg(long, value_name = "FILE")]
    pub teach: Option<PathBuf>,
    /// The scene file (YAML), e.g. domains/kitchen/scene.yaml. Default: scene.yaml in --domain.
    #[arg(long, value_name = "FILE")]
    pub scene: Option<PathBuf>,
    /// A domain folder: the scene defaults to DIR/scene.yaml and the output to DIR/demos/SKILL.
    #[arg(long, value_name = "DIR")]
    pub domain: Option<PathBuf>,
    /// How many demonstrations to record (1 to 1000, `sim::demonstrator::MAX_DEMONSTRATIONS`).
    #[arg(short = 'n', long = "count", default_value_t = 3, value_name = "K")]
    pub count: usize,
    /// Seed of the teacher's variation and of the sensor noise.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Number the demonstrations from N (`<skill>-N.mcap` on), to add to a folder that already
    /// holds 0..N, e.g. ones recorded in another scene.
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub first_index: usize,
    /// The folder to write the MCAP files to (created if missing).
    #[arg(short = 'o', long = "output", value_name = "DIR")]
    pub output: Option<PathBuf>,
    /// The world the demonstrations are performed and recorded in: the kinematic simulator, or
    /// the scene in MuJoCo (a build with the `mujoco` feature), where the teacher's moves are
    /// performed by a gripper that holds by friction and a demonstration counts only if it did
    /// what it did in the simulator (the food really lifted, the button really pressed); those
    /// that did not are discarded and further ones drawn, up to 3K in all.
    #[arg(long, value_enum, default_value_t = SimWorld::Sim)]
    pub robot: SimWorld,
}

/// How the teacher knows the skill.
#[derive(Debug)]
enum Source {
    /// A script built into `sim`.
    BuiltIn(sim::demonstrator::DemoSkill),
    /// A teaching file.
    Taught(PathBuf),
}

/// The flags, validated.
#[derive(Debug)]
struct DemoConfig {
    skill: String,
    source: Source,
    scene: PathBuf,
    count: usize,
    first_index: usize,
    seed: u64,
    output: PathBuf,
    robot: SimWorld,
}

impl DemoArgs {
    fn validate(self) -> Result<DemoConfig, Failure> {
        let folder = self.domain.as_deref().map(executor::DomainFolder::at);
        let found = folder.as_ref().map(|f| f.teach_path(&self.skill));
        let source = match (self.teach, found) {
            (Some(file), _) => Source::Taught(file),
            (None, Some(file)) if file.is_file() => Source::Taught(file),
            (None, found) => match sim::demonstrator::DemoSkill::parse(&self.skill) {
                Ok(skill) => Source::BuiltIn(skill),
                Err(e) => {
                    let hint = found.map_or_else(
                        || "give its teaching file with --teach FILE".to_owned(),
                        |f| format!("write its teaching file {} or give --teach FILE", f.display()),
                    );
                    return Err(Failure::config_error(
                        format!("`{}` has no teaching file: {hint}", self.skill),
                        e,
                    ));
                }
            },
        };
        let scene = match (self.scene, &folder) {
            (Some(scene), _) => scene,
            (None, Some(folder)) => folder.scene().map_err(executor::Error::from)?,
            (None, None) => {
                return Err(Failure::config("give the scene with --scene FILE (or --domain DIR)"));
            }
        };
        let output = match (self.output, &folder) {
            (Some(output), _) => output,
            (None, Some(folder)) => folder.skill_demos(&self.skill),
            (None, None) => return Err(Failure::config("give the output folder with -o DIR")),
        };
        Ok(DemoConfig {
            skill: self.skill,
            source,
            scene,
            count: self.count,
            first_index: self.first_index,
            seed: self.seed,
            output,
            robot: self.robot,
        })
    }
}

pub fn run(args: DemoArgs) -> CommandResult {
    let config = args.validate()?;
    #[cfg(not(feature = "mujoco"))]
    if config.robot == SimWorld::Mujoco {
        return Err(super::run::without_mujoco());
    }
    let inputs: Vec<&Path> = match &config.source {
        Source::Taught(file) => vec![&config.scene, file],
        Source::BuiltIn(_) => vec![&config.scene],
    };
    // The folder itself, and every file it will hold, must not be one of the inputs.
    crate::output::refuse_overwriting(&config.output, &inputs)?;
    let path =
        |index: usize| config.output.join(sim::demonstrator::demo_file_name(&config.skill, index));
    for index in config.first_index..config.first_index.saturating_add(config.count) {
        crate::output::refuse_overwriting(&path(index), &inputs)?;
    }
    let scene = sim::Scene::from_yaml_file(&config.scene).map_err(|e| match e {
        // --scene names a file that cannot be read.
        sim::Error::Io { .. } => Failure::config_error("--scene cannot be read", e),
        other => Failure::from(other),
    })?;
    /// The teacher, its teaching file read.
    enum Teacher {
        Script(sim::demonstrator::DemoSkill),
        File(sim::demonstrator::Teaching, PathBuf),
    }
    let teacher = match &config.source {
        Source::BuiltIn(skill) => Teacher::Script(*skill),
        Source::Taught(file) => Teacher::File(
            sim::demonstrator::Teaching::from_yaml_file(file, &config.skill, &scene).map_err(
                |e| match e {
                    sim::Error::Io { .. } => Failure::config_error("--teach cannot be read", e),
                    other => Failure::from(other),
                },
            )?,
            file.clone(),
        ),
    };
    let stop = skills::stop::Stop::on(crate::signals::stop_flag());
    let record = |first: usize, count: usize| -> Result<Vec<Recording>, Failure> {
        let seed = config.seed;
        match &teacher {
            Teacher::File(teaching, file) => {
                sim::demonstrator::demonstrate_taught_until(
                    &scene, teaching, first, count, seed, stop,
                )
                .map_err(|e| match e {
                    // The teaching file's moves do not do what it expects: the file is wrong.
                    sim::Error::DemonstrationFailed { .. } => {
                        Failure::input(miette::Report::from_err(e).wrap_err(format!(
                            "{}: the moves do not achieve `expect`",
                            file.display()
                        )))
                    }
                    other => demo_failure(other),
                })
            }
            Teacher::Script(skill) => {
                sim::demonstrator::demonstrate_from_until(&scene, *skill, first, count, seed, stop)
                    .map_err(demo_failure)
            }
        }
    };
    let demos: Vec<(usize, Demonstration)> = match config.robot {
        SimWorld::Sim => record(config.first_index, config.count)?
            .into_iter()
            .enumerate()
            .map(|(k, r)| (config.first_index + k, r.demonstration))
            .collect(),
        SimWorld::Mujoco => in_physics(&config, &scene, &record)?,
    };
    // An output that cannot be written exits 31, as in every command; none is made for nothing.
    if !demos.is_empty() {
        std::fs::create_dir_all(&config.output)
            .map_err(|source| executor::Error::Write { path: config.output.clone(), source })?;
    }
    for (written, (index, demo)) in demos.iter().enumerate() {
        // Each file is complete or absent; a stop between two leaves the ones before it.
        crate::signals::check(format_args!(
            "{written} of {} demonstration(s) written to {}, each complete",
            demos.len(),
            config.output.display()
        ))?;
        let path = path(*index);
        crate::output::write_atomically(&path, demo.to_mcap_bytes()?)?;
        crate::output::println(format_args!(
            "{}  {} samples, {:.2} s, effect {}",
            path.display(),
            demo.samples.len(),
            demo.samples.last().map_or(0.0, |s| s.t),
            demo.effect
        ))?;
    }
    if demos.len() < config.count {
        return Err(Failure::new(
            Exit::Negative,
            miette::miette!(
                "{} of {} demonstration(s) did in MuJoCo what they did in the simulator after {} \
                 attempts; the others were discarded (above)",
                demos.len(),
                config.count,
                config.count.saturating_mul(ATTEMPTS_PER_DEMONSTRATION)
            ),
        ));
    }
    Ok(Exit::Success)
}

/// How many demonstrations `demo --robot mujoco` draws at most for each one it must keep.
const ATTEMPTS_PER_DEMONSTRATION: usize = 3;

/// The teacher's demonstrations performed in MuJoCo, one index at a time from the first, until
/// K did what they did in the simulator or 3K were tried; each discarded one is said on stderr.
/// The kept ones are numbered from the first index in the order kept.
#[cfg(feature = "mujoco")]
fn in_physics(
    config: &DemoConfig,
    scene: &sim::Scene,
    record: &dyn Fn(usize, usize) -> Result<Vec<Recording>, Failure>,
) -> Result<Vec<(usize, Demonstration)>, Failure> {
    use physics::teach::{TeachError, perform_in_physics};
    let mut kept = Vec::with_capacity(config.count);
    for index in
        (config.first_index..).take(config.count.saturating_mul(ATTEMPTS_PER_DEMONSTRATION))
    {
        if kept.len() == config.count {
            break;
        }
        crate::signals::check(format_args!("no demonstration was written"))?;
        let Some(recording) = record(index, 1)?.pop() else { break };
        // The noise of each demonstration its own stream, as in the simulator.
        let seed = config.seed ^ (index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        match perform_in_physics(scene, &recording, seed) {
            // Numbered as kept, so that K files are first..first+K as in the simulator.
            Ok(demo) => kept.push((config.first_index + kept.len(), demo)),
            Err(TeachError::Mismatch(why)) => {
                eprintln!("discarded the demonstration drawn as index {index}: in MuJoCo {why}")
            }
            Err(TeachError::Skills(e)) => return Err(Failure::from(e)),
            Err(e @ (TeachError::Model(_) | TeachError::Robot(_))) => {
                return Err(Failure::new(Exit::Robot, miette::Report::from_err(e)));
            }
        }
    }
    Ok(kept)
}

#[cfg(not(feature = "mujoco"))]
fn in_physics(
    _: &DemoConfig,
    _: &sim::Scene,
    _: &dyn Fn(usize, usize) -> Result<Vec<Recording>, Failure>,
) -> Result<Vec<(usize, Demonstration)>, Failure> {
    Err(super::run::without_mujoco())
}

/// A demonstrator error that is not the teaching file's: flags that do not fit, or a bug.
fn demo_failure(e: sim::Error) -> Failure {
    match e {
        sim::Error::Skills(skills::Error::Stopped) => {
            crate::signals::stopped_failure("no demonstration was written")
        }
        // The skill needs objects the scene lacks: the flags do not fit together.
        sim::Error::Demonstrator { .. } => {
            Failure::config_error("the skill and --scene do not fit together", e)
        }
        sim::Error::OutOfRange { .. } => {
            Failure::config_error("-n or --first-index is out of range", e)
        }
        other => Failure::new(Exit::Internal, miette::Report::from_err(other)),
    }
}
