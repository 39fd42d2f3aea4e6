//! A loaded domain folder, ready to run: the domain and problem (through the planner), the
//! bindings, the perception rules, the scene and the learned skills. Everything that can be
//! wrong with the inputs is found here, before anything moves.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use planner::{InitFact, Problem, SearchConfig, Term};
use skills::Skill;

use crate::binding::BindingSet;
use crate::error::{Error, Result};
use crate::facts::{Fact, FactDiff, FactSet};
use crate::monitor::Monitor;
use crate::perception::{Perception, PerceptionBuilder, PerceptionConfig, Universe};
use crate::snapshot::Snapshot;

/// The files of a domain folder, by convention beside the problem.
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
    /// The files for `problem`, with the domain file given or found as the planner finds it.
    pub fn locate(problem: &Path, domain: Option<&Path>) -> Result<Self> {
        let folder = problem.parent().map(Path::to_path_buf).unwrap_or_default();
        let domain = match domain {
            Some(d) => d.to_path_buf(),
            None => planner::locate_domain(problem).unwrap_or_else(|| problem.to_path_buf()),
        };
        let dir = domain.parent().map(Path::to_path_buf).unwrap_or_else(|| folder.clone());
        // Scenes are known by name, never guessed from their text: the problem's own
        // `<problem>.scene.yaml` (as the maze folder ships them), else the folder's `scene.yaml`.
        let stem = problem.file_stem().and_then(|s| s.to_str()).unwrap_or_default();
        let own = folder.join(format!("{stem}.scene.yaml"));
        let scene = if own.is_file() { own } else { dir.join("scene.yaml") };
        Ok(Self {
            problem: problem.to_path_buf(),
            bindings: dir.join("skills.yaml"),
            perception: dir.join("perception.yaml"),
            scene,
            domain,
        })
    }

    /// The domain folder (where `demos/` lives).
    pub fn folder(&self) -> PathBuf {
        self.bindings.parent().map(Path::to_path_buf).unwrap_or_default()
    }
}

/// A domain folder loaded and checked.
#[derive(Debug)]
pub struct Executor {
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
        Self::load_with_progress(problem, domain, &mut |_, _, _| {})
    }

    /// [`Executor::load`], calling `progress(skill, done, total)` while it learns a skill
    /// that no cache holds (a first run; `planner run` shows it as a progress bar).
    pub fn load_with_progress(
        problem: &Path,
        domain: Option<&Path>,
        progress: &mut dyn FnMut(&str, usize, usize),
    ) -> Result<Self> {
        let files = DomainFiles::locate(problem, domain)?;
        // Said without -v: a stale twin means the run plans with what the user did not edit.
        for file in [&files.problem, &files.domain] {
            if let Some(stale) = planner::stale_twin(file) {
                tracing::warn!("{stale}");
            }
        }
        let (domain, problem) = planner::load(&files.problem, domain)?;
        let problem_text = read(&files.problem)?;
        let domain_text =
            if files.domain.is_file() { read(&files.domain)? } else { problem_text.clone() };

        // Bindings first: a missing one is refused before anything else is built.
        let actions: BTreeMap<String, Vec<String>> = domain
            .actions
            .iter()
            .map(|a| (a.name.clone(), a.parameters.iter().map(|p| p.name.to_lowercase()).collect()))
            .collect();
        let bindings = BindingSet::from_file(&files.bindings, &actions)?;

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

        // Grounding, and the effect labels each action can ask of its skill.
        let (task, _) = planner::ground(&domain, &problem)?;
        let mut effects: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for op in task.operators() {
            if let Some(effect) = bindings.get(&op.name).and_then(|b| b.effect(&op.args)) {
                effects.entry(op.name.clone()).or_default().insert(effect);
            }
        }
        let skills =
            crate::skill_store::load_skills(&files.folder(), &bindings, &effects, progress)?;
        let goal_text = planner::write_condition(&problem.goal);
        let monitor = Monitor::new(domain, problem.clone(), task, SearchConfig::optimal());
        let executor = Self {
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
    /// be the problem's `:init` (for the perceived predicates).
    fn check_scene(&self) -> Result<()> {
        let mut robot = crate::robot::SimulatedRobot::new(&self.scene, 0, None);
        let mut snapshot = Snapshot::empty();
        crate::robot::Robot::observe(&mut robot, &mut snapshot)?;
        self.check_facts(&snapshot, &self.perception.perceive(&snapshot))
    }

    pub(crate) fn check_facts(&self, snapshot: &Snapshot, observed: &FactSet) -> Result<()> {
        let mismatch = |message: String| Error::SceneMismatch {
            scene: self.files.scene.clone(),
            problem: self.files.problem.clone(),
            message,
        };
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
            return Err(mismatch(format!(
                "the problem names objects the scene lacks: {}",
                missing.into_iter().cloned().collect::<Vec<_>>().join(", ")
            )));
        }
        let diff = FactDiff::between(&self.init, observed, Some(&scope));
        if !diff.is_empty() {
            return Err(mismatch(format!("the observed facts differ from `:init`: {diff}")));
        }
        Ok(())
    }

    /// The domain folder's files.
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

    /// The problem's `:init` facts.
    pub fn init_facts(&self) -> &FactSet {
        &self.init
    }

    /// The plan from the problem's initial state.
    pub fn initial_plan(&self) -> Result<Vec<crate::monitor::Step>> {
        Ok(self.monitor.plan(&self.init)?.steps.into_iter().map(|s| s.action).collect())
    }
}
