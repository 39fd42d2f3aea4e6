//! `planner run`: plan, then execute the plan with IS²L skills in the simulated world (or on a ROS
//! 2 robot, `--robot ros2`), replanning when a skill stalls. Exit 0 when the goal is observed at
//! the end, 1 when the run ended without it; a failure exits with its code from `src/exit.rs` (31
//! for a bad input file, robot.yaml included, 34 for an unsupported feature, 11 when no plan
//! reaches the goal from the observed start, 36 for flags that make no sense, 40 when the robot
//! failed: a topic lost, a pose stale or impossible).

use std::path::PathBuf;

use executor::{
    Executor, RunConfig, observer::Observers, plot::RunTrace, record::RunRecorder,
    run::PerturbationSource,
};

use crate::exit::{CommandResult, Exit, Failure};

#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// The problem file (PDDL or YAML); its folder holds skills.yaml, perception.yaml, scene.yaml
    /// and demos/.
    pub input: PathBuf,
    /// The domain file (default: found beside the problem, as `planner plan` finds it).
    #[arg(long)]
    pub domain: Option<PathBuf>,
    /// Seed of the sensor noise, the random start poses and random perturbations.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    #[command(flatten)]
    pub perturb: PerturbArgs,
    /// Record the run as MCAP (opens in Foxglove as a 3D scene).
    #[arg(long, value_name = "FILE.mcap")]
    pub record: Option<PathBuf>,
    #[command(flatten)]
    pub live: LiveArgs,
    /// Draw the run seen from above as SVG.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Print the run report as JSON instead of the human summary.
    #[arg(long)]
    pub json: bool,
    /// Replans allowed before the run gives up.
    #[arg(long, default_value_t = 5, value_name = "K")]
    pub max_replans: usize,
    /// Start every action from where the last one ended (no random start poses).
    #[arg(long)]
    pub no_random_starts: bool,
    /// Execute this plan file (IPC format) first instead of planning, e.g. to force the grasp
    /// of a still-cold croissant; the executor checks each step and replans when one fails.
    #[arg(long, value_name = "PLAN")]
    pub force_plan: Option<PathBuf>,
    /// End the run after this many simulated seconds.
    #[arg(long, default_value_t = 600.0, value_name = "SECONDS")]
    pub max_time: f64,
    #[command(flatten)]
    pub skill_loop: crate::commands::run::LoopArgs,
    /// The world to run in: the simulator of scene.yaml, a ROS 2 robot over DDS on the topics of
    /// robot.yaml (try it with `planner sim serve` in another terminal), or scene.yaml in the
    /// MuJoCo physics engine (a build with the `mujoco` feature).
    #[arg(long, value_enum, default_value_t = RobotFlag::Sim)]
    pub robot: RobotFlag,
    /// The ROS 2 topic map for --robot ros2 (default: robot.yaml beside the problem, else the
    /// documented defaults).
    #[arg(long, value_name = "FILE")]
    pub robot_config: Option<PathBuf>,
}

/// `--live [ADDR]` and `--live-wait`, shared by `planner run`, `planner experiment` and
/// `planner sim serve`.
#[derive(Debug, clap::Args)]
pub struct LiveArgs {
    /// Show the run (or the served world) live in Foxglove: serve the Foxglove WebSocket
    /// protocol on ADDR (default 127.0.0.1:8765, loopback only) with the recording's channels
    /// (/tf, /scene, /log, /is2l/*). A slow or absent viewer never slows the loop: it misses
    /// messages instead.
    #[arg(long, value_name = "ADDR", num_args = 0..=1,
          default_missing_value = executor::live::DEFAULT_ADDR)]
    pub live: Option<String>,
    /// With --live: start only once a viewer has connected and subscribed.
    #[arg(long, requires = "live")]
    pub live_wait: bool,
}

impl LiveArgs {
    /// The server, listening, when `--live` was given: its address said on stderr (the port
    /// chosen when ADDR's is 0), and with `--live-wait` a viewer waited for. `Ok(None)` also
    /// when a signal stopped the wait.
    pub fn serve(&self) -> Result<Option<executor::live::LiveServer>, Failure> {
        let Some(addr) = &self.live else { return Ok(None) };
        let server = executor::live::LiveServer::bind(addr)?;
        eprintln!(
            "live view on ws://{} (Foxglove: Open connection, Foxglove WebSocket)",
            server.local_addr()
        );
        if self.live_wait {
            eprintln!("waiting for a viewer to subscribe");
            if !server.wait_for_viewer(crate::signals::stop_flag()) {
                return Err(Failure::quiet(Exit::Interrupted));
            }
        }
        Ok(Some(server))
    }
}

/// Ends the live view after the run: its viewers get what is queued; what a slow viewer
/// missed is said, unless `quiet`.
pub fn finish_live(server: Option<executor::live::LiveServer>, quiet: bool) {
    if let Some(server) = server {
        let stats = server.finish();
        if !quiet && stats.dropped > 0 {
            eprintln!(
                "live view: {} of {} messages dropped for slow viewers",
                stats.dropped, stats.published
            );
        }
    }
}

/// How the loop executes the skills, shared by `planner run`, `planner experiment` and
/// `planner skill eval-step` (issue 11's ablation).
#[derive(Debug, clap::Args)]
pub struct LoopArgs {
    /// How the skills' movements are executed (issue 11's ablation).
    #[arg(long, value_enum, default_value_t = ExecutionFlag::PerCycle)]
    pub execution: ExecutionFlag,
    /// How a skill answers a relation configuration: `default` (its own counts when the
    /// demonstrations visited it, else pooled neighbours up to the skill's `neighbours` bins
    /// with a margin rule), `paper` (always the mean over the current relation bin and its
    /// neighbours, one on each side: the paper's N=1 rule), `none` (visited configurations
    /// only). The ablation of issues 11 and 26.
    #[arg(long, value_enum, default_value_t = FallbackFlag::Default)]
    pub fallback: FallbackFlag,
    /// The same as --fallback none.
    #[arg(long, conflicts_with = "fallback")]
    pub no_fallback: bool,
    /// Containers' walls no longer bend the skills' movements away before the hand touches
    /// them (the repellers of issue 11, on by default with any --execution; the ablation).
    #[arg(long)]
    pub no_repellers: bool,
}

impl LoopArgs {
    /// `config` with these flags' execution, fallback and repellers.
    pub fn apply(&self, config: RunConfig) -> RunConfig {
        RunConfig {
            execution: self.execution.into(),
            fallback: if self.no_fallback {
                skills::fallback::Fallback::None
            } else {
                self.fallback.into()
            },
            repellers: !self.no_repellers,
            ..config
        }
    }
}

/// `--fallback`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum FallbackFlag {
    /// Own counts when visited, else neighbours pooled up to the skill's radius.
    #[default]
    Default,
    /// The paper's rule: the mean over the bin and its neighbours, one on each side.
    Paper,
    /// Visited configurations only.
    None,
}

impl From<FallbackFlag> for skills::fallback::Fallback {
    fn from(flag: FallbackFlag) -> Self {
        match flag {
            FallbackFlag::Default => Self::Default,
            FallbackFlag::Paper => Self::Paper,
            FallbackFlag::None => Self::None,
        }
    }
}

/// `--robot`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum RobotFlag {
    /// The simulator, built from scene.yaml.
    #[default]
    Sim,
    /// A ROS 2 robot over DDS (robot.yaml).
    Ros2,
    /// The scene in the MuJoCo physics engine: rigid-body contact, a two-finger gripper that
    /// holds by friction (needs a build with the `mujoco` feature).
    Mujoco,
}

/// `--robot` of `planner demo`, `planner skill eval-step` and `planner sim serve`: which
/// simulated world.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum SimWorld {
    /// The kinematic simulator, built from scene.yaml.
    #[default]
    Sim,
    /// The scene in the MuJoCo physics engine.
    Mujoco,
}

/// `--execution`, shared by `planner run` and `planner experiment`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ExecutionFlag {
    /// Infer every control cycle, each movement clipped to one cycle, the rim guard on.
    #[default]
    PerCycle,
    /// Infer every control cycle, without the rim guard.
    Unguarded,
    /// As the paper: each inferred movement executed in full before the next inference, no
    /// rim guard.
    Paper,
}

impl From<ExecutionFlag> for executor::run::Execution {
    fn from(flag: ExecutionFlag) -> Self {
        match flag {
            ExecutionFlag::PerCycle => Self::PerCycle,
            ExecutionFlag::Unguarded => Self::PerCycleUnguarded,
            ExecutionFlag::Paper => Self::Paper,
        }
    }
}

/// `--perturb` and `--random-count`, shared by `planner run` and `planner experiment`.
#[derive(Debug, clap::Args)]
pub struct PerturbArgs {
    /// Perturbations: a schedule file (YAML), a built-in schedule name
    /// (croissant-and-pan-moved, displaced-and-moved-twice) or `random` (for `planner
    /// experiment`, applied to every run; perturbation-tests brings its own).
    #[arg(long, value_name = "FILE|NAME|random")]
    pub perturb: Option<String>,
    /// How many random perturbations `--perturb random` draws per run.
    #[arg(long, default_value_t = 3, value_name = "N")]
    pub random_count: usize,
}

impl PerturbArgs {
    /// `--perturb` as given: a file when it names one, `random`, else a built-in schedule's name.
    pub fn source(&self) -> PerturbationSource {
        self.perturb.as_deref().map_or(PerturbationSource::None, |spec| {
            PerturbationSource::parse(spec, self.random_count)
        })
    }
}

/// The steps of an IPC plan file, read by the planner's plan reader (errors name the line).
fn read_plan(path: &std::path::Path) -> Result<Vec<planner::ground_action::GroundAction>, Failure> {
    Ok(planner::validate::read_ipc_plan(path)?.into_iter().map(|line| line.action).collect())
}

pub fn run(args: RunArgs) -> CommandResult {
    if !(args.max_time.is_finite() && args.max_time > 0.0) {
        return Err(Failure::config(format!(
            "--max-time must be a positive number of seconds, got {}",
            args.max_time
        )));
    }
    // Before the skills are learned or loaded: a build without the physics world says so at once.
    #[cfg(not(feature = "mujoco"))]
    if args.robot == RobotFlag::Mujoco {
        return Err(without_mujoco());
    }
    if args.robot != RobotFlag::Ros2 {
        if args.robot_config.is_some() {
            return Err(Failure::config("--robot-config is for --robot ros2"));
        }
    } else if args.perturb.perturb.is_some() {
        return Err(Failure::config(
            "--perturb schedules are the simulator's; on a ROS 2 robot the world perturbs itself",
        ));
    }
    let config = args.skill_loop.apply(RunConfig {
        seed: args.seed,
        perturbations: args.perturb.source(),
        max_replans: args.max_replans,
        random_starts: !args.no_random_starts,
        forced_plan: args.force_plan.as_deref().map(read_plan).transpose()?,
        max_time: args.max_time,
        ..RunConfig::default()
    });
    // Bags among the demos are read through robot.yaml's topics, as the ROS 2 robot reads them.
    let folder = executor::DomainFolder::of_problem(&args.input, args.domain.as_deref());
    let robot_config = args.robot_config.clone().or_else(|| folder.robot());
    let reader = super::bag::demo_reader(robot_config.as_deref());
    let stop = skills::stop::Stop::on(crate::signals::stop_flag());
    let executor = crate::progress::load_executor(
        &args.input,
        args.domain.as_deref(),
        &reader,
        stop,
        args.json,
    )?;
    let inputs = executor.files().all();
    for output in args.record.iter().chain(&args.plot) {
        crate::output::refuse_overwriting(output, &inputs)?;
    }
    let mut recorder = args.record.as_deref().map(RunRecorder::create).transpose()?;
    let mut trace = RunTrace::default();
    let live = args.live.serve()?;
    let mut live_view = live.as_ref().map(executor::live::LiveServer::observer);
    let report = {
        let mut observers = Observers::default();
        if let Some(r) = recorder.as_mut() {
            observers.list.push(r);
        }
        if let Some(l) = live_view.as_mut() {
            observers.list.push(l);
        }
        if args.plot.is_some() {
            observers.list.push(&mut trace);
        }
        match args.robot {
            RobotFlag::Sim => {
                executor.run_until(&config, &mut observers, crate::signals::stop_flag())
            }
            RobotFlag::Ros2 => run_ros2(&executor, &args, &config, &mut observers)?,
            RobotFlag::Mujoco => run_mujoco(&executor, &config, &mut observers)?,
        }
    };
    // The last path, then the viewers get what is queued.
    drop(live_view.map(executor::record::RunChannels::into_sink));
    finish_live(live, args.json);
    // A run the robot ended still leaves its recording (the observers saw it finish); any
    // other failure leaves none, and the file that was there stays.
    let report = match report {
        Ok(report) => report,
        Err(error) => {
            if let (Some(r), executor::Error::Robot(_)) = (recorder, &error) {
                let path = r.finish()?;
                eprintln!("recorded {}", path.display());
            }
            if crate::signals::stopped() {
                return Err(Failure::new(
                    crate::signals::exit_code(),
                    miette::Report::from_err(error),
                ));
            }
            return Err(error.into());
        }
    };
    if let Some(r) = recorder {
        if crate::signals::stopped() && r.steps() == 0 {
            // Stopped before the arm moved: the recording would hold nothing, and the one that
            // was at the path (an earlier run) stays.
            eprintln!("nothing recorded: the run was stopped before its first cycle");
        } else {
            let path = r.finish()?;
            if !args.json {
                eprintln!("recorded {}", path.display());
            }
        }
    }
    if let Some(plot) = &args.plot {
        trace.plot_svg(plot)?;
        if !args.json {
            eprintln!("plotted {}", plot.display());
        }
    }
    if args.json {
        let text = crate::output::json(&report)?;
        crate::output::println(format_args!("{text}"))?;
    } else {
        crate::output::print(format_args!("{report}"))?;
    }
    Ok(if crate::signals::stopped() {
        crate::signals::exit_code()
    } else if report.goal_reached {
        Exit::Success
    } else {
        Exit::Negative
    })
}

/// The run on a ROS 2 robot: the topic map checked before anything connects (a bad robot.yaml
/// exits 31), the robot's own failures end the run with 40.
#[cfg(feature = "ros2")]
fn run_ros2(
    executor: &Executor,
    args: &RunArgs,
    config: &RunConfig,
    observers: &mut Observers<'_>,
) -> Result<executor::Result<executor::RunReport>, Failure> {
    // The robot is built from the world description, never from the simulator's scene.
    let world = executor.world();
    let map = super::sim::topic_map(args.robot_config.as_deref(), executor.folder(), &world)?;
    let stop = crate::signals::stop_flag();
    let robot = planner_ros2::Ros2Robot::connect(map, &world)
        .map_err(|e| Failure::new(Exit::Robot, miette::Report::from_err(e)))?;
    let mut robot = robot.with_interrupt(stop);
    Ok(executor.run_on(&mut robot, config, observers, stop))
}

#[cfg(not(feature = "ros2"))]
fn run_ros2(
    _executor: &Executor,
    _args: &RunArgs,
    _config: &RunConfig,
    _observers: &mut Observers<'_>,
) -> Result<executor::Result<executor::RunReport>, Failure> {
    Err(Failure::config("this planner was built without ROS 2 (the `ros2` feature)"))
}

/// The run in the physics engine: the scene's model in MuJoCo, the simulator's perturbation
/// schedules applied to it.
#[cfg(feature = "mujoco")]
fn run_mujoco(
    executor: &Executor,
    config: &RunConfig,
    observers: &mut Observers<'_>,
) -> Result<executor::Result<executor::RunReport>, Failure> {
    let mut robot = mujoco_world(executor, config)?;
    Ok(executor.run_on(&mut robot, config, observers, crate::signals::stop_flag()))
}

/// The physics world of a run of `config`: a schedule file's error is the executor's (exit 31);
/// a model MuJoCo refuses is a robot that cannot start (exit 40).
#[cfg(feature = "mujoco")]
#[allow(clippy::result_large_err)] // the executor's own error type, as its run functions return
pub fn mujoco_world(
    executor: &Executor,
    config: &RunConfig,
) -> executor::Result<physics::MujocoRobot> {
    let schedule = executor.schedule(config)?;
    mujoco_robot(executor.scene(), config.seed, schedule)
}

/// `scene` in MuJoCo (`seed` drives the sensing noise): a model MuJoCo refuses is a robot that
/// cannot start (exit 40), in every command that takes `--robot mujoco`.
#[cfg(feature = "mujoco")]
#[allow(clippy::result_large_err)] // the executor's own error type, as its run functions return
pub fn mujoco_robot(
    scene: &sim::Scene,
    seed: u64,
    schedule: Option<sim::perturbation::Schedule>,
) -> executor::Result<physics::MujocoRobot> {
    physics::MujocoRobot::new(scene, seed, schedule).map_err(|e| {
        executor::Error::Robot(executor::robot::RobotError::Invalid {
            source_name: "MuJoCo".to_owned(),
            why: e.to_string(),
        })
    })
}

#[cfg(not(feature = "mujoco"))]
fn run_mujoco(
    _executor: &Executor,
    _config: &RunConfig,
    _observers: &mut Observers<'_>,
) -> Result<executor::Result<executor::RunReport>, Failure> {
    Err(without_mujoco())
}

/// `--robot mujoco` in a build without the physics engine: exit 36, as `--robot ros2` in a
/// build without ROS 2, and how to build with it.
#[cfg(not(feature = "mujoco"))]
pub fn without_mujoco() -> Failure {
    Failure::new(
        Exit::Config,
        miette::miette!(
            help = "install MuJoCo's library and build with the feature: eval \"$(bash \
                    ci/install-mujoco.sh)\" && cargo install --path . --features mujoco \
                    (README, \"In a physics simulator\")",
            "--robot mujoco needs a planner built with the `mujoco` feature; this one was built \
             without it"
        ),
    )
}
