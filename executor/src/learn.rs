//! Learning a domain folder's skills from its bindings, as `planner run` learns them on first use
//! (the same demonstrations, reference object, high-level states and cache file), for
//! `planner learn --domain DIR`.

use std::path::{Path, PathBuf};

use skills::{Demonstration, Skill, SkillConfig};

use crate::binding::{BindingKind, BindingSet};
use crate::demo_reader::DemoReader;
use crate::domain_folder::DomainFolder;
use crate::error::{Error, Result};
use crate::learning::LearningOverrides;
use crate::skill_store::{DataChoices, LearningInputs, learn_skill, learning_inputs, write_skill};

/// One skill of a domain folder to learn from its demonstrations.
#[derive(Debug, Clone)]
pub struct SkillJob {
    /// The skill's name (its demos folder and cache file are named after it).
    pub skill: String,
    /// The actions bound to it, sorted.
    pub actions: Vec<String>,
    /// Its demonstrations, read and sorted by file name.
    pub demos: Vec<Demonstration>,
    /// The folder they were read from (for demonstrations given one by one, the output's).
    pub demos_dir: PathBuf,
    /// The configuration the executor learns it with.
    pub config: SkillConfig,
    /// What the binding leaves to the data (`fine_within: auto`, `fine: auto`).
    pub choose: DataChoices,
    /// The executor's cache file for it ([`DomainFolder::skill_cache`]), or the file given.
    pub cache: PathBuf,
}

impl SkillJob {
    /// The job of demonstrations given one by one (`planner learn --demos`), built as a
    /// binding's is: the reference object and the states as given, else what the demonstrations
    /// record (`skills::SkillConfig::builder_for_demos`), then the same overrides on the same
    /// defaults, written to `output`. The same demonstrations and overrides make the same skill,
    /// byte for byte, as a `skills.yaml` binding.
    pub fn from_demos(
        skill: &str,
        demos: Vec<Demonstration>,
        reference: Option<&str>,
        states: Option<&[String]>,
        overrides: &LearningOverrides,
        output: &Path,
    ) -> std::result::Result<Self, skills::Error> {
        let builder = SkillConfig::builder_for_demos(&demos, reference, states)?;
        let config = overrides.apply(builder).build()?;
        Ok(Self {
            skill: skill.to_owned(),
            actions: Vec::new(),
            demos,
            demos_dir: output.parent().map(Path::to_path_buf).unwrap_or_default(),
            config,
            choose: overrides.choices(),
            cache: output.to_path_buf(),
        })
    }

    /// Learns the skill; `progress(done, total)` is called as demonstrations are processed.
    pub fn learn(&self, progress: impl FnMut(usize, usize)) -> Result<Skill> {
        self.learn_until(progress, skills::stop::Stop::NEVER)
    }

    /// [`SkillJob::learn`] that ends early, with [`skills::Error::Stopped`] inside
    /// [`Error::Skill`], once `stop` is requested.
    pub fn learn_until(
        &self,
        progress: impl FnMut(usize, usize),
        stop: skills::stop::Stop,
    ) -> Result<Skill> {
        learn_skill(&self.skill, &self.demos, &self.config, self.choose, progress, stop)
    }

    /// Writes a learned skill to `path` (atomically: concurrent runs never read half a file).
    pub fn save(&self, skill: &Skill, path: &Path) -> Result<()> {
        write_skill(&self.skill, skill, path)
    }
}

/// The skills that the bindings of domain folder `folder` (its domain file and `skills.yaml`)
/// learn from demonstrations, each once however many actions share it; only the
/// skill of `action` when given. Skills bound to a learned skill `file:` are not listed (they
/// are not learned), nor `wait` actions; naming one of those, or an action the domain lacks, is
/// an [`Error::UnknownAction`]. Demonstrations are read by `reader` (bags too, when it has a
/// bag reader).
pub fn domain_skill_jobs(
    folder: &DomainFolder,
    action: Option<&str>,
    reader: &DemoReader,
) -> Result<Vec<SkillJob>> {
    let domain = planner::load::load_domain(&folder.domain()?)?;
    let bindings =
        BindingSet::from_file(&folder.skills()?, &crate::binding::Signature::of(&domain))?;
    let learnable =
        |b: &&crate::binding::Binding| matches!(&b.kind, BindingKind::Skill { file: None, .. });
    if let Some(wanted) = action {
        let found = bindings.get(&wanted.to_lowercase());
        if !found.as_ref().is_some_and(learnable) {
            let known: Vec<&str> =
                bindings.bindings.values().filter(learnable).map(|b| b.action.as_str()).collect();
            return Err(Error::UnknownAction {
                path: bindings.path.clone(),
                action: wanted.to_string(),
                why: match found {
                    None => "the domain has no such action".to_string(),
                    Some(b) if matches!(b.kind, BindingKind::Wait) => {
                        "it waits: no skill moves".to_string()
                    }
                    Some(_) => "it is bound to a learned skill file, not to demos".to_string(),
                },
                known: known.join(", "),
            });
        }
    }
    let mut jobs: Vec<SkillJob> = Vec::new();
    for binding in bindings.bindings.values().filter(learnable) {
        let BindingKind::Skill { skill, demos, .. } = &binding.kind else { continue };
        let wanted_skill =
            action.and_then(|a| bindings.get(&a.to_lowercase())).and_then(|b| match &b.kind {
                BindingKind::Skill { skill, .. } => Some(skill),
                BindingKind::Wait => None,
            });
        if wanted_skill.is_some_and(|w| w != skill) {
            continue;
        }
        if let Some(job) = jobs.iter_mut().find(|j| &j.skill == skill) {
            job.actions.push(binding.action.clone());
            continue;
        }
        let LearningInputs { demos: demo_list, config, choose } =
            learning_inputs(folder, &bindings, binding, reader)?;
        jobs.push(SkillJob {
            skill: skill.clone(),
            actions: vec![binding.action.clone()],
            demos: demo_list,
            demos_dir: folder.demos(demos),
            config,
            choose,
            cache: folder.skill_cache(skill),
        });
    }
    Ok(jobs)
}
