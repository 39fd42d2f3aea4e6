//! A loaded domain folder, ready to run: the domain and problem (through the planner), the
//! bindings, the perception rules, the scene and the learned skills. Everything that can be
//! wrong with the inputs is found here, before anything moves.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use planner::{
    Problem,
    ast::{InitFact, Term},
    search::SearchConfig,
};
use skills::Skill;

use crate::binding::BindingSet;
use crate::demo_reader::DemoReader;
use crate::domain_folder::DomainFolder;
use crate::error::{Error, Result};
use crate::facts::{Fact, FactDiff, FactSet};
use crate::monitor::Monitor;
use crate::perception::{Perception, PerceptionBuilder, PerceptionConfig, Universe};
use crate::snapshot::Snapshot;

/// The files of a domain folder a loaded [`Executor`] read, as the [`DomainFolder`] found them.
#[derive(Debug, Clone)]
pub struct DomainFiles {
    /// The problem file.
    pub problem: PathBuf,
    /// The domain file (the problem file itself when it holds both).
    pub domain: PathBuf,
    /// `skills.yaml`.
    pub bindings: PathBuf,
    /// `perception.yaml`.
    pub perception: PathBuf,
    /// `scene.yaml`, or `<problem>.scene.yaml` when a problem has its own scene.
    pub scene: PathBuf,
}

impl DomainFiles {
    /// Every file read, for commands that must not overwrite one (`--record`, `--plot`).
    pub fn all(&self) -> [&Path; 5] {
        [&self.problem, &self.domain, &self.bindings, &self.perception, &self.scene]
    }
}

/// A domain folder loaded and checked.
#[derive(Debug)]
pub struct Executor {
    pub(crate) folder: DomainFolder,
    /// The files read, found through `folder` once at load.
    pub(crate) files: DomainFiles,
    pub(crate) problem_text: String,
    pub(crate) domain_text: String,
    pub(crate) problem: Problem,
    pub(crate) bindings: BindingSet,
    pub(crate) perception: Perception,
    pub(crate) scene: sim::Scene,
    pub(crate) skills: BTreeMap<String, Skill>,
    pub(crate) monitor: Monitor,
    pub(crate) init: FactSet,
    pub(crate) goal_text: String,
}

fn read(path: &Path) -> Result<String> {
    crate::text_file::read_text(path)
}

impl Executor {
    /// Loads the problem, its domain and the domain folder's `skills.yaml`, `perception.yaml` and
    /// `scene.yaml`, learns the bound skills, and checks that the scene's observed facts match
    /// the problem's `:init`.
    pub fn load(problem: &Path, domain: Option<&Path>) -> Result<Self> {
        Self::load_with(
            problem,
            domain,
            &DemoReader::default(),
            skills::stop::Stop::NEVER,
            &mut |_, _, _| {},
        )
    }

    /// [`Executor::load`], reading the demonstrations with `reader` (which may decode ROS 2
    /// bags), whose learning of skills on first use ends early, with [`skills::Error::Stopped`]
    /// inside [`Error::Skill`], once `stop` is requested, calling `progress(skill, done, total)`
    /// while it learns a skill that no cache holds (a first run; `planner run` shows it as a
    /// progress bar).
    pub fn load_with(
        problem: &Path,
        domain: Option<&Path>,
        reader: &DemoReader,
        stop: skills::stop::Stop,
        progress: &mut dyn FnMut(&str, usize, usize),
    ) -> Result<Self> {
        let folder = DomainFolder::of_problem(problem, domain);
        let domain_file = folder.domain()?;
        // Said without -v: a stale twin means the run plans with what the user did not edit.
        for file in [problem, &domain_file] {
            if let Some(stale) = planner::stale_twin::stale_twin(file) {
                tracing::warn!("{stale}");
            }
        }
        // The domain and problem first: their errors say the most about a broken folder.
        let (domain, problem) = planner::load(problem, domain)?;
        let files = DomainFiles {
            problem: folder.problem().map(Path::to_path_buf).unwrap_or_default(),
            domain: domain_file,
            bindings: folder.skills()?,
            perception: folder.perception()?,
            scene: folder.scene()?,
        };
        let problem_text = read(&files.problem)?;
        let domain_text =
            if files.domain.is_file() { read(&files.domain)? } else { problem_text.clone() };

        // Bindings first: a missing one is refused before anything else is built.
        let bindings =
            BindingSet::from_file(&files.bindings, &crate::binding::Signature::of(&domain))?;

        // Perception over the problem's objects.
        let mut universe = Universe::default();
        for o in domain.constants.iter().chain(&problem.objects) {
            universe.objects.insert(o.name.to_lowercase(), domain.types_of(o.ty.names()));
        }
        for p in &domain.predicates {
            universe.predicates.insert(
                p.name.clone(),
                p.parameters.iter().map(|t| t.ty.names().to_vec()).collect(),
            );
        }
        let init: FactSet = problem
            .init
            .iter()
            .filter_map(|f| match f {
                InitFact::Atom(a) => Some(Fact::new(
                    &a.predicate,
                    &a.terms.iter().map(Term::name).collect::<Vec<_>>(),
                )),
                InitFact::Value { .. } => None,
            })
            .collect();
        let config = PerceptionConfig::from_file(&files.perception)?;
        let perception = PerceptionBuilder::new(universe)
            .config(&config, &files.perception)?
            .static_facts(init.clone())
            .build(&domain.changing_predicates(), &files.perception)?;

        let scene = sim::Scene::from_yaml_file(&files.scene)?;
        check_static_relations(&scene, &domain, &perception, &init).map_err(|message| {
            Error::SceneMismatch {
                scene: files.scene.clone(),
                problem: files.problem.clone(),
                message,
            }
        })?;

        // Grounding, and the effect labels each action can ask of its skill.
        let (task, _) = planner::ground::ground(&domain, &problem)?;
        let mut effects: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for op in task.operators() {
            if let Some(effect) = bindings.get(&op.name).and_then(|b| b.effect(&op.args)) {
                effects.entry(op.name.clone()).or_default().insert(effect);
            }
        }
        let skills =
            crate::skill_store::load_skills(&folder, &bindings, &effects, reader, stop, progress)?;
        let goal_text = planner::write::write_condition(&problem.goal);
        let monitor = Monitor::new(domain, problem.clone(), task, SearchConfig::optimal());
        let executor = Self {
            folder,
            files,
            problem_text,
            domain_text,
            problem,
            bindings,
            perception,
            scene,
            skills,
            monitor,
            init,
            goal_text,
        };
        executor.check_scene()?;
        Ok(executor)
    }

    /// The scene must hold every object the perception rules read, and its observed facts must
    /// be the problem's `:init` (for the perceived predicates; settled over a few observations,
    /// as a run's are, so that sensor noise is not taken for a bad file).
    fn check_scene(&self) -> Result<()> {
        let mut robot = crate::robot::SimulatedRobot::new(&self.scene, 0, None);
        let mut snapshot = Snapshot::empty();
        let settled = self.settled_observation(&mut robot, &mut snapshot, &mut Vec::new())?;
        settled.map(|_| ()).map_err(|message| Error::SceneMismatch {
            scene: self.files.scene.clone(),
            problem: self.files.problem.clone(),
            message,
        })
    }

    /// How the `observed` facts (of `snapshot`) contradict the problem's `:init`, if they do.
    pub(crate) fn facts_disagree(&self, snapshot: &Snapshot, observed: &FactSet) -> Option<String> {
        let scope = self.perception.perceived_predicates();
        // Objects named in `:init` facts of perceived predicates must exist in the scene (cells
        // of a grid are names, not objects, and are exempt by the rule reading them).
        let missing: BTreeSet<&String> = self
            .init
            .iter()
            .filter(|f| scope.contains(&f.predicate))
            .flat_map(|f| f.args.first())
            .filter(|o| !snapshot.objects.contains_key(*o))
            .filter(|o| self.scene.grid().is_none_or(|g| g.parse_cell(o).is_none()))
            .collect();
        if !missing.is_empty() {
            return Some(format!(
                "the problem names objects the scene lacks: {}",
                missing.into_iter().cloned().collect::<Vec<_>>().join(", ")
            ));
        }
        let diff = FactDiff::between(&self.init, observed, Some(&scope));
        (!diff.is_empty()).then(|| format!("the observed facts differ from `:init`: {diff}"))
    }

    /// The domain folder.
    pub fn folder(&self) -> &DomainFolder {
        &self.folder
    }

    /// The files the load read.
    pub fn files(&self) -> &DomainFiles {
        &self.files
    }

    /// The problem's name (`:problem`).
    pub fn problem_name(&self) -> &str {
        &self.problem.name
    }

    /// The simulated scene the runs start from.
    pub fn scene(&self) -> &sim::Scene {
        &self.scene
    }

    /// The world the runs start from as a description (objects, shapes, attribute kinds,
    /// control period, speed limit): what a robot other than the simulator is built from.
    pub fn world(&self) -> world::WorldDescription {
        self.scene.description()
    }

    /// The problem's `:init` facts.
    pub fn init_facts(&self) -> &FactSet {
        &self.init
    }

    /// The plan from the problem's initial state.
    pub fn initial_plan(&self) -> Result<Vec<crate::monitor::Step>> {
        Ok(self.monitor.plan(&self.init)?.steps.into_iter().map(|s| s.action).collect())
    }
}

/// The static facts the scene states too must be the problem's: today the scene's `controls:`
/// (which stoves a button switches), against the domain's binary predicate `controls` when no
/// perception rule reads it. Nothing else would name the disagreement: the plan would press a
/// button for the wrong stove and stall. Only objects the problem names count. The error names
/// both sides.
fn check_static_relations(
    scene: &sim::Scene,
    domain: &planner::Domain,
    perception: &crate::perception::Perception,
    init: &FactSet,
) -> std::result::Result<(), String> {
    const CONTROLS: &str = "controls";
    let binary = domain.predicates.iter().any(|p| p.name == CONTROLS && p.parameters.len() == 2);
    if !binary || perception.perceived_predicates().contains(CONTROLS) {
        return Ok(());
    }
    let named: BTreeSet<&str> =
        init.iter().flat_map(|f| f.args.iter().map(String::as_str)).collect();
    let objects = scene.objects();
    let mut stated: BTreeMap<Fact, usize> = BTreeMap::new();
    for object in objects.iter().filter(|o| named.contains(o.name())) {
        for target in object.controls() {
            let target = objects[target.index()].name();
            stated.insert(Fact::new(CONTROLS, &[object.name(), target]), object.line());
        }
    }
    let given: BTreeSet<&Fact> = init.iter().filter(|f| f.predicate == CONTROLS).collect();
    let only_problem: Vec<String> =
        given.iter().filter(|f| !stated.contains_key(**f)).map(ToString::to_string).collect();
    let only_scene: Vec<String> = stated
        .iter()
        .filter(|(f, _)| !given.contains(f))
        .map(|(f, line)| format!("{f} (`controls:` of `{}`, line {line})", f.args[0]))
        .collect();
    if only_problem.is_empty() && only_scene.is_empty() {
        return Ok(());
    }
    let none = || "nothing".to_string();
    Err(format!(
        "the static `{CONTROLS}` facts differ: the problem's :init has {} that the scene lacks; \
         the scene has {} that the problem lacks",
        if only_problem.is_empty() { none() } else { only_problem.join(", ") },
        if only_scene.is_empty() { none() } else { only_scene.join(", ") },
    ))
}
