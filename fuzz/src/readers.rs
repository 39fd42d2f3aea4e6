//! Every reader a user's file reaches, called as the `planner` command calls it: one entry point
//! per fuzz target (`fuzz/fuzz_targets/`), each given the bytes of one file. The bytes are
//! written to a scratch file and read through the same function the command uses (the file
//! reader, with its UTF-8 check), then checked as the command checks them (a problem against its
//! domain, `robot.yaml` against the kitchen's world), and an error is rendered as `main` prints
//! it (miette's report, with its source snippet, so a span off its text is found too). A refused
//! input is `Err(report)`; a panic, an abort, a hang or a huge allocation is what the fuzzer
//! looks for.
//!
//! The stable test `tests/all/fuzz_regressions.rs` includes this file (`#[path]`), so the inputs
//! the fuzzers found (`fuzz/regressions/<target>/`) are replayed in CI through these very
//! functions, and the seeds (`seeds`) are checked to be read whole.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, OnceLock};
use std::time::Duration;

/// What one input gave: `Err` holds the error as the command prints it.
pub type Outcome = Result<(), String>;

/// A fuzz target's name and entry point.
pub type Target = (&'static str, fn(&[u8]) -> Outcome);

/// Every target, by the name of its file in `fuzz/fuzz_targets/`.
pub const TARGETS: &[Target] = &[
    ("pddl", pddl),
    ("yaml_domain", yaml_domain),
    ("scene", scene),
    ("perturbation", perturbation),
    ("teach", teach),
    ("skills_yaml", skills_yaml),
    ("perception_yaml", perception_yaml),
    ("robot_yaml", robot_yaml),
    ("demo", demo),
    ("mcap_records", mcap_records),
    ("cdr", cdr),
];

/// Every scratch file's name starts with this, so a test can tell that an error names its file.
pub const INPUT: &str = "fuzz-input";

/// A file of the repository: the root package's manifest folder is the repository, the fuzz
/// crate's is its `fuzz/`.
pub fn repo(path: &str) -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    let root = if here.join("domains").is_dir() { here } else { here.parent().unwrap_or(here) };
    root.join(path)
}

/// `bytes` as the file `fuzz-input.<extension>` in a folder of its own (inputs of parallel
/// tests never meet), removed with it.
struct Scratch {
    dir: PathBuf,
    path: PathBuf,
}

impl Scratch {
    fn new(extension: &str, bytes: &[u8]) -> Scratch {
        static NEXT: AtomicU64 = AtomicU64::new(0);
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("planner-fuzz-{}-{n}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("a scratch folder in the temporary folder");
        let path = dir.join(format!("{INPUT}.{extension}"));
        std::fs::write(&path, bytes).expect("a scratch file in the temporary folder");
        Scratch { dir, path }
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// An error as `main` prints it (`eprintln!("{report:?}")`).
fn printed(report: miette::Report) -> String {
    format!("{report:?}")
}

fn planner_error(error: planner::Error) -> String {
    printed(miette::Report::new(error))
}

fn error(error: impl std::error::Error + Send + Sync + 'static) -> String {
    printed(miette::Report::from_err(error))
}

/// The shipped domains by name, for a problem file without its own domain.
fn shipped_domains() -> &'static BTreeMap<String, planner::Domain> {
    static DOMAINS: OnceLock<BTreeMap<String, planner::Domain>> = OnceLock::new();
    DOMAINS.get_or_init(|| {
        let mut domains = BTreeMap::new();
        let shipped =
            ["domains", "docs/tutorial"].map(|d| files_under(&repo(d), named("domain.pddl")));
        for path in shipped.iter().flatten() {
            let domain = planner::load::load_domain(path).expect("a shipped domain");
            domains.insert(domain.name.clone(), domain);
        }
        domains
    })
}

fn kitchen_scene() -> &'static sim::Scene {
    static SCENE: OnceLock<sim::Scene> = OnceLock::new();
    SCENE.get_or_init(|| {
        sim::Scene::from_yaml_file(repo("domains/kitchen/scene.yaml")).expect("the kitchen scene")
    })
}

/// A domain or problem file, as `planner plan` reads it: parsed, its domain checked, a problem
/// checked against its domain (its own, else the shipped domain it names) and then planned for
/// under tight limits (grounding and search of a problem the fuzzer blew up are bounded like a
/// user's, by `--timeout` and `--memory-limit`).
fn domain_or_problem(bytes: &[u8], extension: &str) -> Outcome {
    let file = Scratch::new(extension, bytes);
    let (document, source) = planner::load::load_document(&file.path).map_err(planner_error)?;
    if let Some(domain) = &document.domain {
        planner::check::check_domain(domain, &source).map_err(planner_error)?;
    }
    let Some(problem) = &document.problem else { return Ok(()) };
    let Some(domain) = document.domain.as_ref().or_else(|| shipped_domains().get(&problem.domain))
    else {
        return Ok(());
    };
    planner::check::check_problem(domain, problem, &source).map_err(planner_error)?;
    let limits =
        planner::limits::Limits::new().with_timeout(Duration::from_millis(100)).with_memory_mb(64);
    planner::solve(domain, problem, &planner::search::SearchConfig::default(), &limits)
        .map_err(planner_error)?;
    Ok(())
}

/// A PDDL domain or problem.
pub fn pddl(bytes: &[u8]) -> Outcome {
    domain_or_problem(bytes, "pddl")
}

/// A YAML domain or problem.
pub fn yaml_domain(bytes: &[u8]) -> Outcome {
    domain_or_problem(bytes, "yaml")
}

/// A scene file, and the world description a robot is given from it.
pub fn scene(bytes: &[u8]) -> Outcome {
    let file = Scratch::new("scene.yaml", bytes);
    let scene = sim::Scene::from_yaml_file(&file.path).map_err(error)?;
    let _ = scene.description();
    Ok(())
}

/// A perturbation schedule (`--perturb FILE`) against the kitchen scene.
pub fn perturbation(bytes: &[u8]) -> Outcome {
    let file = Scratch::new("yaml", bytes);
    sim::perturbation::Schedule::from_yaml_file(&file.path, kitchen_scene()).map_err(error)?;
    Ok(())
}

/// A teaching file (`demos/<skill>/teach.yaml`) against the kitchen scene.
pub fn teach(bytes: &[u8]) -> Outcome {
    let file = Scratch::new("teach.yaml", bytes);
    sim::demonstrator::Teaching::from_yaml_file(&file.path, "fuzz", kitchen_scene())
        .map_err(error)?;
    Ok(())
}

/// A `skills.yaml` against the kitchen domain's signature.
pub fn skills_yaml(bytes: &[u8]) -> Outcome {
    static SIGNATURE: OnceLock<executor::binding::Signature> = OnceLock::new();
    let signature =
        SIGNATURE.get_or_init(|| executor::binding::Signature::of(&shipped_domains()["kitchen"]));
    let file = Scratch::new("skills.yaml", bytes);
    executor::binding::BindingSet::from_file(&file.path, signature).map_err(error)?;
    Ok(())
}

/// A `perception.yaml`.
pub fn perception_yaml(bytes: &[u8]) -> Outcome {
    let file = Scratch::new("perception.yaml", bytes);
    executor::perception::PerceptionConfig::from_file(&file.path).map_err(error)?;
    Ok(())
}

/// A `robot.yaml`, resolved against the kitchen's world description as `planner run --robot
/// ros2` resolves it.
pub fn robot_yaml(bytes: &[u8]) -> Outcome {
    let file = Scratch::new("robot.yaml", bytes);
    let robot = planner_ros2::RobotConfig::from_file(&file.path).map_err(error)?;
    robot.resolve(&kitchen_scene().description()).map_err(error)?;
    Ok(())
}

/// Bags decoded as the command decodes them (`src/commands/bag.rs`), with robot.yaml's defaults.
#[derive(Debug)]
struct DefaultBags;

impl executor::demo_reader::BagReader for DefaultBags {
    fn read_bag(
        &self,
        path: &Path,
        effect: &str,
    ) -> Result<skills::Demonstration, Box<dyn std::error::Error + Send + Sync>> {
        Ok(planner_ros2::bag::read_bag(path, &planner_ros2::RobotConfig::default(), effect)?)
    }
}

/// A demonstration file of any format (CSV, project MCAP, rosbag2 MCAP), told by its content
/// as `planner learn --demos` tells it.
pub fn demo(bytes: &[u8]) -> Outcome {
    let file = Scratch::new("mcap", bytes);
    let reader = executor::demo_reader::DemoReader::with_bags(Arc::new(DefaultBags));
    reader.read("fuzz", &file.path, Some("fuzzed")).map_err(error)?;
    Ok(())
}

/// The MCAP records with every size bounded, which the demo and bag readers read through.
pub fn mcap_records(bytes: &[u8]) -> Outcome {
    skills::mcap_bounds::bounded_records(bytes, Path::new("fuzz-input.mcap")).map_err(error)?;
    Ok(())
}

/// The CDR message types, by the first byte of a `cdr` input.
const CDR_TYPES: usize = 8;

/// A ROS 2 message in CDR: the first byte chooses the type (the ones the robot and the bag
/// reader decode), the rest is the message.
pub fn cdr(bytes: &[u8]) -> Outcome {
    use planner_ros2::msg::{geometry_msgs, sensor_msgs, std_msgs, tf2_msgs};
    let Some((&kind, message)) = bytes.split_first() else { return Ok(()) };
    fn decoded<M: planner_ros2::cdr::Message>(bytes: &[u8]) -> Outcome {
        planner_ros2::cdr::decode::<M>(bytes).map(drop).map_err(error)
    }
    match usize::from(kind) % CDR_TYPES {
        0 => decoded::<geometry_msgs::PoseStamped>(message),
        1 => decoded::<geometry_msgs::TwistStamped>(message),
        2 => decoded::<geometry_msgs::TransformStamped>(message),
        3 => decoded::<sensor_msgs::JointState>(message),
        4 => decoded::<tf2_msgs::TFMessage>(message),
        5 => decoded::<std_msgs::Bool>(message),
        6 => decoded::<std_msgs::String>(message),
        _ => decoded::<std_msgs::Float64>(message),
    }
}

/// The files under `dir` (recursively, sorted) that `keep` keeps.
pub fn files_under(dir: &Path, keep: impl Fn(&Path) -> bool + Copy) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else { return out };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            out.extend(files_under(&path, keep));
        } else if keep(&path) {
            out.push(path);
        }
    }
    out.sort();
    out
}

fn named(name: &str) -> impl Fn(&Path) -> bool + Copy + '_ {
    move |p: &Path| p.file_name().is_some_and(|f| f == name)
}

fn extension(ext: &str) -> impl Fn(&Path) -> bool + Copy + '_ {
    move |p: &Path| p.extension().is_some_and(|e| e == ext)
}

/// The seed corpus of `target`: the repository's own files of its kind (the shipped domains,
/// scenes, bindings, demonstrations), and where the repository ships none, inputs made from them
/// (a CSV table of a shipped demonstration, the schedule of `sim::perturbation::Schedule`'s documentation, each
/// message type encoded, a bag in `fuzz/seeds/`). Each is read whole by its entry point.
pub fn seeds(target: &str) -> Vec<(String, Vec<u8>)> {
    let files = |dirs: &[&str], keep: &dyn Fn(&Path) -> bool| -> Vec<(String, Vec<u8>)> {
        dirs.iter()
            .flat_map(|d| files_under(&repo(d), |p| keep(p)))
            .map(|p| {
                let name = p.strip_prefix(repo("")).unwrap_or(&p).display().to_string();
                (name.replace('/', "_"), std::fs::read(&p).expect("a seed file"))
            })
            .collect()
    };
    let roots = ["domains", "docs/tutorial"];
    let mut seeds = match target {
        "pddl" => files(&roots, &extension("pddl")),
        "yaml_domain" => files(&["domains"], &|p| {
            extension("yaml")(p) && !p.to_string_lossy().contains("scene") && !is_folder_file(p)
        }),
        "scene" => files(&roots, &|p| p.to_string_lossy().ends_with("scene.yaml")),
        // Read against the kitchen's scene and domain: the kitchen's own files.
        "teach" => files(&["domains/kitchen"], &named("teach.yaml")),
        "skills_yaml" => files(&["domains/kitchen"], &named("skills.yaml")),
        "perception_yaml" => files(&roots, &named("perception.yaml")),
        "robot_yaml" => files(&roots, &is_robot_file),
        "demo" | "mcap_records" => files(&["domains/kitchen/demos/press"], &extension("mcap")),
        _ => Vec::new(),
    };
    // The records reader reads the bags too.
    let own = if target == "mcap_records" { "demo" } else { target };
    seeds.extend(files(&[&format!("fuzz/seeds/{own}")], &|_| true));
    match target {
        "perturbation" => seeds.push(("documented.yaml".into(), DOCUMENTED_SCHEDULE.into())),
        "demo" => seeds.push(("press-0.csv".into(), csv_of_a_shipped_demo().into_bytes())),
        "cdr" => seeds.extend(cdr_messages()),
        _ => {}
    }
    seeds
}

/// A domain folder's own YAML files, which are not domains or problems.
fn is_folder_file(path: &Path) -> bool {
    ["skills.yaml", "perception.yaml", "teach.yaml"].iter().any(|n| named(n)(path))
        || is_robot_file(path)
}

/// `robot.yaml` and the variants shipped beside it (`robot.tf.yaml`).
fn is_robot_file(path: &Path) -> bool {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or_default();
    name.starts_with("robot.") && name.ends_with(".yaml")
}

/// The schedule of `sim::perturbation::Schedule`'s documentation (`sim/src/perturbation.rs`).
const DOCUMENTED_SCHEDULE: &str = "perturbations:
  - when: { phase: grasp, after: 1.0 }
    do: { move: { object: croissant, onto: stove2 } }
  - when: { near: croissant, within: 0.1, phase: grasp }
    do: { move: { object: pan, by: [0.05, -0.02] } }
  - when: { at: 3.0 }
    do: { displace_end_effector: [0.10, 0.0, 0.05] }
  - when: { at: 4.0 }
    do: { hold_end_effector: 1.5 }
  - when: { at: 6.0 }
    do: { switch_stove: { stove: stove4, lit: false } }
  - when: { at: 7.0 }
    do: { set_noise: 0.005 }
";

/// A shipped press demonstration as the CSV table users write (docs/user-guide.md).
fn csv_of_a_shipped_demo() -> String {
    let path = repo("domains/kitchen/demos/press/press-0.mcap");
    let demo = skills::Demonstration::read_mcap(&path).expect("a shipped demonstration");
    let objects = demo.object_names();
    let states = demo.state_names();
    let mut csv = format!("# effect: {}\nt,ee_x,ee_y,ee_z,openness", demo.effect);
    for o in &objects {
        csv.push_str(&format!(",{o}_x,{o}_y,{o}_z"));
    }
    for s in &states {
        csv.push_str(&format!(",state:{s}"));
    }
    csv.push('\n');
    for sample in &demo.samples {
        let e = sample.end_effector;
        csv.push_str(&format!("{},{},{},{},{}", sample.t, e.x, e.y, e.z, sample.openness));
        for o in &objects {
            let p = sample.objects.get(o).copied().unwrap_or_default();
            csv.push_str(&format!(",{},{},{}", p.x, p.y, p.z));
        }
        for s in &states {
            csv.push_str(&format!(",{}", sample.states.get(s).map_or("", String::as_str)));
        }
        csv.push('\n');
    }
    csv
}

/// One message of each type `cdr` decodes, encoded by the project's encoder, its type byte first.
fn cdr_messages() -> Vec<(String, Vec<u8>)> {
    use planner_ros2::msg::{builtin_interfaces, geometry_msgs, sensor_msgs, std_msgs, tf2_msgs};
    let header = std_msgs::Header {
        stamp: builtin_interfaces::Time { sec: 1_765_000_123, nanosec: 456_789 },
        frame_id: "base_link".into(),
    };
    let transform = geometry_msgs::TransformStamped {
        header: header.clone(),
        child_frame_id: "croissant".into(),
        ..Default::default()
    };
    let encoded = |kind: u8, bytes: Result<Vec<u8>, planner_ros2::error::CdrError>| {
        let mut out = vec![kind];
        out.extend(bytes.expect("a sample message encodes"));
        (format!("type-{kind}"), out)
    };
    vec![
        encoded(
            0,
            planner_ros2::cdr::encode(&geometry_msgs::PoseStamped {
                header: header.clone(),
                ..Default::default()
            }),
        ),
        encoded(
            1,
            planner_ros2::cdr::encode(&geometry_msgs::TwistStamped {
                header: header.clone(),
                ..Default::default()
            }),
        ),
        encoded(2, planner_ros2::cdr::encode(&transform)),
        encoded(
            3,
            planner_ros2::cdr::encode(&sensor_msgs::JointState {
                header,
                name: vec!["finger".into()],
                position: vec![0.04],
                velocity: vec![],
                effort: vec![],
            }),
        ),
        encoded(4, planner_ros2::cdr::encode(&tf2_msgs::TFMessage { transforms: vec![transform] })),
        encoded(5, planner_ros2::cdr::encode(&std_msgs::Bool { data: true })),
        encoded(6, planner_ros2::cdr::encode(&std_msgs::String { data: "hot".into() })),
        encoded(7, planner_ros2::cdr::encode(&std_msgs::Float64 { data: 0.25 })),
    ]
}

/// Writes `target`'s seeds into the corpus folder on the fuzzer's command line, when it names
/// one (`cargo fuzz run TARGET` passes `fuzz/corpus/TARGET`), so a first run starts from them;
/// a file named there (a crash to replay) is left alone. Called by each target's `init`.
pub fn seed_corpus(target: &str) {
    let corpus = std::env::args().skip(1).find(|a| !a.starts_with('-')).map(PathBuf::from);
    let Some(corpus) = corpus.filter(|c| c.is_dir()) else { return };
    for (name, bytes) in seeds(target) {
        let path = corpus.join(format!("seed-{name}"));
        if !path.exists() {
            let _ = std::fs::write(path, bytes);
        }
    }
}
