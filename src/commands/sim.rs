//! `planner sim serve SCENE [--robot sim|mujoco]`: the simulated world (kinematic, or MuJoCo's)
//! as a ROS 2 robot, on the topics of `robot.yaml`, for `planner run PROBLEM --robot ros2` (or
//! any ROS 2 controller) in another process. Also where both commands find and check
//! `robot.yaml`.
//!
//! `planner sim model PROBLEM_OR_SCENE [-o FILE]`: the MuJoCo model (MJCF) of the scene a run
//! of that problem (or that scene file, or domain folder) uses, as `--robot mujoco` builds it
//! ([`physics::Model::of`], no MuJoCo needed), for MuJoCo's viewer or a world of one's own
//! (`python/examples/mujoco_kitchen.py` steps it with the `mujoco` Python package).
//!
//! ```text
//! planner sim serve domains/kitchen/scene.yaml --lockstep      # terminal 1
//! planner run domains/kitchen/heat_croissant.pddl --robot ros2  # terminal 2
//! planner sim model domains/kitchen -o kitchen.xml
//! ```
//!
//! With `--live` the served world is also shown in Foxglove, on the channels of `planner run
//! --live` (the world's: `/tf`, `/scene`, `/log`; the plan and the actions are the controller's).

use std::path::{Path, PathBuf};

use crate::exit::{CommandResult, Failure};

#[derive(Debug, clap::Subcommand)]
pub enum SimCommand {
    /// Publish a simulated scene on the ROS 2 topics of robot.yaml and obey the commands sent
    /// on them, at the scene's control rate, until Ctrl-C.
    Serve(ServeArgs),
    /// Write the MuJoCo model (MJCF) of a scene, as `--robot mujoco` builds it: the table,
    /// stoves, containers, food, buttons and the two-finger hand.
    Model(ModelArgs),
}

#[derive(Debug, clap::Args)]
pub struct ModelArgs {
    /// A problem (its scene: `<problem>.scene.yaml` beside it, else its domain folder's
    /// scene.yaml, as `planner run` picks it), a scene file (`scene.yaml`,
    /// `<name>.scene.yaml`), or a domain folder.
    pub input: PathBuf,
    /// Write the model to this file (atomically) instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

#[derive(Debug, clap::Args)]
pub struct ServeArgs {
    /// The scene file (scene.yaml), or a domain folder holding one.
    pub scene: PathBuf,
    /// The topic map (default: robot.yaml beside the scene, else the documented defaults).
    #[arg(long, value_name = "FILE")]
    pub robot_config: Option<PathBuf>,
    /// Seed of the motion-capture noise.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Step once per received twist instead of once per control period of wall time: a run
    /// takes as long as its computation.
    #[arg(long)]
    pub lockstep: bool,
    /// Stop serving after this many simulated seconds.
    #[arg(long, default_value_t = 3600.0, value_name = "SECONDS")]
    pub max_time: f64,
    /// The world served: the kinematic simulator, or the scene in MuJoCo (a build with the
    /// `mujoco` feature), whose gripper holds by friction and reports what it holds from its
    /// fingers' own signals on the `held` topic when robot.yaml names one.
    #[arg(long, value_enum, default_value_t = crate::commands::run::SimWorld::Sim)]
    pub robot: crate::commands::run::SimWorld,
    #[command(flatten)]
    pub live: crate::commands::run::LiveArgs,
}

/// The topic map of a robot of world `world`: `explicit` (`--robot-config`), else the domain
/// folder's `robot.yaml`, else the defaults; checked against the world. A bad file exits 31.
pub fn topic_map(
    explicit: Option<&Path>,
    folder: &executor::DomainFolder,
    world: &world::WorldDescription,
) -> Result<planner_ros2::TopicMap, Failure> {
    let file = match explicit.map(Path::to_path_buf).or_else(|| folder.robot()) {
        Some(path) => planner_ros2::RobotConfig::from_file(&path),
        None => Ok(planner_ros2::robot_config::RobotFile::defaults()),
    };
    let map = file.and_then(|f| f.resolve(world));
    map.map_err(|e| Failure::input(miette::Report::from_err(e)))
}

pub fn run(command: SimCommand) -> CommandResult {
    match command {
        SimCommand::Serve(args) => serve(args),
        SimCommand::Model(args) => model(args),
    }
}

/// Whether `path` is named as scene files are (`scene.yaml`, `<name>.scene.yaml`; `.yml`
/// too): a YAML problem is not, and scenes are known by name, never guessed from their text.
fn named_as_scene(path: &Path) -> bool {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or_default();
    ["scene.yaml", "scene.yml"]
        .iter()
        .any(|s| name == *s || name.strip_suffix(s).is_some_and(|stem| stem.ends_with('.')))
}

/// The scene file `input` names: a domain folder's, a scene file itself, or a problem's.
fn scene_of(input: &Path) -> Result<PathBuf, Failure> {
    let scene = if input.is_dir() {
        executor::DomainFolder::at(input).scene()
    } else if named_as_scene(input) {
        return Ok(input.to_path_buf());
    } else {
        executor::DomainFolder::of_problem(input, None).scene()
    };
    scene.map_err(|e| executor::Error::from(e).into())
}

fn model(args: ModelArgs) -> CommandResult {
    let path = scene_of(&args.input)?;
    if let Some(output) = &args.output {
        crate::output::refuse_overwriting(output, &[args.input.as_path(), path.as_path()])?;
    }
    let scene = sim::Scene::from_yaml_file(&path)?;
    let model = physics::Model::of(&scene);
    match &args.output {
        Some(output) => crate::output::write_atomically(output, model.xml())?,
        None => crate::output::print(model.xml())?,
    }
    Ok(crate::exit::Exit::Success)
}

#[cfg(feature = "ros2")]
fn serve(args: ServeArgs) -> CommandResult {
    use crate::exit::Exit;

    if !(args.max_time.is_finite() && args.max_time > 0.0) {
        return Err(Failure::config(format!(
            "--max-time must be a positive number of seconds, got {}",
            args.max_time
        )));
    }
    let (folder, path) = if args.scene.is_dir() {
        let folder = executor::DomainFolder::at(&args.scene);
        let scene = folder.scene().map_err(executor::Error::from)?;
        (folder, scene)
    } else {
        (executor::DomainFolder::at(args.scene.parent().unwrap_or(Path::new("."))), args.scene)
    };
    let scene = sim::Scene::from_yaml_file(&path)?;
    let map = topic_map(args.robot_config.as_deref(), &folder, &scene.description())?;
    let pacing = if args.lockstep {
        planner_ros2::serve::Pacing::Lockstep
    } else {
        planner_ros2::serve::Pacing::RealTime
    };
    let world = match args.robot {
        crate::commands::run::SimWorld::Sim => "the kinematic simulator",
        crate::commands::run::SimWorld::Mujoco => "MuJoCo",
    };
    eprintln!(
        "serving {} in {world} over ROS 2 (domain {}): end-effector {}, twists on {}",
        scene.name(),
        map.domain_id,
        map.end_effector.describe(),
        map.twist_topic
    );
    let robot =
        |e: planner_ros2::serve::ServeError| Failure::new(Exit::Robot, miette::Report::from_err(e));
    let mut server = match args.robot {
        crate::commands::run::SimWorld::Sim => planner_ros2::SimServer::new(&scene, map, args.seed),
        #[cfg(feature = "mujoco")]
        crate::commands::run::SimWorld::Mujoco => {
            let world = super::run::mujoco_robot(&scene, args.seed, None)?;
            planner_ros2::SimServer::with_robot(&scene, map, Box::new(world))
        }
        #[cfg(not(feature = "mujoco"))]
        crate::commands::run::SimWorld::Mujoco => return Err(super::run::without_mujoco()),
    }
    .map_err(robot)?;
    let live = args.live.serve()?;
    let mut view = live.as_ref().map(executor::live::LiveServer::observer);
    let stop = crate::signals::stop_flag();
    let steps = match view.as_mut() {
        Some(view) => server.run_watched(pacing, args.max_time, stop, view),
        None => server.run(pacing, args.max_time, stop),
    };
    // The trail's last points, then the viewers get what is queued, whatever ended serving.
    drop(view.map(executor::record::RunChannels::into_sink));
    crate::commands::run::finish_live(live, false);
    let steps = steps.map_err(robot)?;
    eprintln!("served {steps} steps ({:.2} s simulated)", server.time());
    Ok(if crate::signals::stopped() { crate::signals::exit_code() } else { Exit::Success })
}

#[cfg(not(feature = "ros2"))]
fn serve(_args: ServeArgs) -> CommandResult {
    Err(Failure::config("this planner was built without ROS 2 (the `ros2` feature)"))
}
