//! A domain folder and every file convention it has, in one place: the domain and problem,
//! `skills.yaml`, `perception.yaml`, `scene.yaml` (or the problem's own `<problem>.scene.yaml`),
//! `robot.yaml`, `demos/<skill>/` (`teach.yaml` and the demonstrations) and `.cache/` (the
//! skills learned from them). Every subcommand finds its files here, so a convention changes in
//! one place and a missing file is always the same error, naming what was looked for.
//!
//! ```
//! use executor::DomainFolder;
//!
//! let kitchen = DomainFolder::of_problem("../domains/kitchen/heat_croissant.pddl".as_ref(), None);
//! assert!(kitchen.domain()?.ends_with("kitchen/domain.pddl"));
//! assert!(kitchen.scene()?.ends_with("kitchen/scene.yaml"));
//! assert!(kitchen.skill_cache("grasp").ends_with("kitchen/.cache/grasp.skill.json"));
//! // A folder without a file says what it looked for, and where.
//! let empty = DomainFolder::at("../domains/no-such-folder".as_ref());
//! let missing = empty.skills().expect_err("no skills.yaml");
//! assert!(missing.to_string().contains("no-such-folder/skills.yaml"), "{missing}");
//! # Ok::<(), executor::Error>(())
//! ```

use std::fmt;
use std::path::{Path, PathBuf};

/// A file (or folder) a domain folder should hold and does not.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("no {what}: looked for {}", list(.looked_for))]
pub struct MissingFile {
    /// What the file is for (`the scene`, `the skill bindings (skills.yaml)`).
    pub what: String,
    /// Every path that was tried, in order.
    pub looked_for: Vec<PathBuf>,
}

fn list(paths: &[PathBuf]) -> String {
    let names: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
    match names.as_slice() {
        [] => "nothing".to_owned(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

/// A domain folder: where its files are, found by convention (nothing is read here).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DomainFolder {
    /// The folder holding `skills.yaml`, `perception.yaml`, `demos/` and `.cache/`: the domain
    /// file's folder.
    dir: PathBuf,
    /// The problem, when the folder is opened for one.
    problem: Option<PathBuf>,
    /// The domain file when known (given, or located beside the problem).
    domain: Option<PathBuf>,
}

/// The name of a learned skill's file (`<skill>.skill.json`), in `.cache/` or a folder given
/// with `planner learn --domain DIR -o OUT_DIR`.
fn skill_file_name(skill: &str) -> String {
    format!("{skill}.skill.json")
}

impl DomainFolder {
    /// The domain folder `dir` (for `planner learn --domain DIR`, `planner demo --domain DIR`,
    /// `planner sim serve DIR`). Its domain file is looked for when asked for.
    pub fn at(dir: &Path) -> Self {
        Self { dir: dir.to_path_buf(), problem: None, domain: None }
    }

    /// The domain folder of `problem`: the domain is `domain` when given, else the one the
    /// planner finds beside the problem (`planner::load::locate_domain`), else the problem file itself
    /// (a file holding both). The folder is the domain file's.
    pub fn of_problem(problem: &Path, domain: Option<&Path>) -> Self {
        let domain = match domain {
            Some(d) => d.to_path_buf(),
            None => planner::load::locate_domain(problem).unwrap_or_else(|| problem.to_path_buf()),
        };
        let dir = domain.parent().or(problem.parent()).map(Path::to_path_buf).unwrap_or_default();
        Self { dir, problem: Some(problem.to_path_buf()), domain: Some(domain) }
    }

    /// The folder itself.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The problem file, when the folder was opened for one.
    pub fn problem(&self) -> Option<&Path> {
        self.problem.as_deref()
    }

    /// The domain file: as given or located for the problem, else the first of the planner's
    /// candidates in the folder (`domain.pddl`, `domain.yaml`, `domain.yml`) that exists.
    pub fn domain(&self) -> Result<PathBuf, MissingFile> {
        if let Some(d) = &self.domain {
            return Ok(d.clone());
        }
        let candidates = planner::load::folder_domain_candidates(&self.dir);
        candidates
            .iter()
            .find(|p| p.is_file())
            .cloned()
            .ok_or(MissingFile { what: "domain file".to_owned(), looked_for: candidates })
    }

    /// `path` if it is a file, else the error naming it as `what`.
    fn file(path: PathBuf, what: &str) -> Result<PathBuf, MissingFile> {
        if path.is_file() {
            Ok(path)
        } else {
            Err(MissingFile { what: what.to_owned(), looked_for: vec![path] })
        }
    }

    /// `skills.yaml`: which skill each action is bound to.
    pub fn skills(&self) -> Result<PathBuf, MissingFile> {
        Self::file(self.dir.join("skills.yaml"), "skill bindings (skills.yaml)")
    }

    /// `perception.yaml`: how observed facts are abstracted from the world.
    pub fn perception(&self) -> Result<PathBuf, MissingFile> {
        Self::file(self.dir.join("perception.yaml"), "perception rules (perception.yaml)")
    }

    /// The scene the simulator builds its world from: the problem's own
    /// `<problem>.scene.yaml` beside it (as the maze folder ships them), else the folder's
    /// `scene.yaml`. Scenes are known by name, never guessed from their text.
    pub fn scene(&self) -> Result<PathBuf, MissingFile> {
        let mut looked_for = Vec::new();
        if let Some(problem) = &self.problem {
            looked_for.push(Self::problem_scene(problem));
        }
        looked_for.push(self.dir.join("scene.yaml"));
        match looked_for.iter().find(|p| p.is_file()) {
            Some(found) => Ok(found.clone()),
            None => Err(MissingFile { what: "scene".to_owned(), looked_for }),
        }
    }

    /// The scene of `problem` alone: `<problem>.scene.yaml` beside it.
    pub fn problem_scene(problem: &Path) -> PathBuf {
        let stem = problem.file_stem().and_then(|s| s.to_str()).unwrap_or_default();
        problem.with_file_name(format!("{stem}.scene.yaml"))
    }

    /// `robot.yaml` (the ROS 2 topic map), when the folder has one; without it a ROS 2 robot
    /// uses the documented defaults.
    pub fn robot(&self) -> Option<PathBuf> {
        Some(self.dir.join("robot.yaml")).filter(|p| p.is_file())
    }

    /// Where a binding's demonstrations are by default, relative to the folder:
    /// `demos/<skill>`.
    pub fn default_demos(skill: &str) -> PathBuf {
        Path::new("demos").join(skill)
    }

    /// A binding's demonstrations folder (`demos:` in `skills.yaml`, relative to the folder).
    pub fn demos(&self, relative: &Path) -> PathBuf {
        self.dir.join(relative)
    }

    /// The demonstrations folder of `skill` by default: `demos/<skill>/`.
    pub fn skill_demos(&self, skill: &str) -> PathBuf {
        self.demos(&Self::default_demos(skill))
    }

    /// The teaching file of `skill`: `demos/<skill>/teach.yaml`, when it exists.
    pub fn teach_file(&self, skill: &str) -> Option<PathBuf> {
        Some(self.teach_path(skill)).filter(|p| p.is_file())
    }

    /// Where the teaching file of `skill` goes (`demos/<skill>/teach.yaml`), existing or not.
    pub fn teach_path(&self, skill: &str) -> PathBuf {
        self.skill_demos(skill).join("teach.yaml")
    }

    /// A file a binding names (`file:` in `skills.yaml`), relative to the folder.
    pub fn relative(&self, path: &Path) -> PathBuf {
        self.dir.join(path)
    }

    /// The folder of learned skills `planner run` reads and writes: `.cache/`.
    pub fn cache(&self) -> PathBuf {
        self.dir.join(".cache")
    }

    /// Where `planner run` caches skill `skill` learned from its demos:
    /// `.cache/<skill>.skill.json`.
    pub fn skill_cache(&self, skill: &str) -> PathBuf {
        Self::skill_file_in(&self.cache(), skill)
    }

    /// The file of skill `skill` in folder `dir` (`<dir>/<skill>.skill.json`), as the cache
    /// names it.
    pub fn skill_file_in(dir: &Path, skill: &str) -> PathBuf {
        dir.join(skill_file_name(skill))
    }

    /// The demonstration files of a demos folder, sorted by name so learning is deterministic:
    /// every `.mcap` (a `planner demo` recording or a rosbag2 MCAP) and `.csv` file; the
    /// teaching file and anything else are not demonstrations.
    pub fn demo_files(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
        let mut files: Vec<PathBuf> = std::fs::read_dir(dir)?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file())
            .filter(|p| {
                p.extension().is_some_and(|x| {
                    x.eq_ignore_ascii_case("mcap") || x.eq_ignore_ascii_case("csv")
                })
            })
            .collect();
        files.sort();
        Ok(files)
    }
}

impl fmt::Display for DomainFolder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.dir.display())
    }
}
