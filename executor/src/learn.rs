//! Learning a domain folder's skills from its bindings, as `planner run` learns them on first use
//! (the same demonstrations, reference object, high-level states and cache file), for
//! `planner learn --domain DIR`.

use std::path::{Path, PathBuf};

use skills::{Demonstration, Skill, SkillConfig};

use crate::binding::{BindingKind, BindingSet};
use crate::error::{Error, Result};
use crate::skill_store::{
    DataChoices, LearningInputs, learn_skill, learning_inputs, skill_cache_path, write_skill,
};

/// One skill of a domain folder to learn from its demonstrations.
#[derive(Debug, Clone)]
pub struct SkillJob {
    /// The skill's name (its demos folder and cache file are named after it).
    pub skill: String,
    /// The actions bound to it, sorted.
    pub actions: Vec<String>,
    /// Its demonstrations, read and sorted by file name.
    pub demos: Vec<Demonstration>,
    /// The folder they were read from.
    pub demos_dir: PathBuf,
    /// The configuration the executor learns it with.
    pub config: SkillConfig,
    /// What the binding leaves to the data (`fine_within: auto`, `fine: auto`).
    pub choose: DataChoices,
    /// The executor's cache file for it (`<folder>/.cache/<skill>.skill.json`).
    pub cache: PathBuf,
}

impl SkillJob {
    /// Learns the skill; `progress(done, total)` is called as demonstrations are processed.
    pub fn learn(&self, progress: impl FnMut(usize, usize)) -> Result<Skill> {
        learn_skill(&self.skill, &self.demos, &self.config, self.choose, progress)
    }

    /// Writes a learned skill to `path` (atomically: concurrent runs never read half a file).
    pub fn save(&self, skill: &Skill, path: &Path) -> Result<()> {
        write_skill(&self.skill, skill, path)
    }
}

/// The skills that the bindings of domain folder `folder` (its `domain.pddl` or `domain.yaml` and
/// `skills.yaml`) learn from demonstrations, each once however many actions share it; only the
/// skill of `action` when given. Skills bound to a learned skill `file:` are not listed (they
/// are not learned), nor `wait` actions; naming one of those, or an action the domain lacks, is
/// an [`Error::UnknownAction`].
pub fn domain_skill_jobs(folder: &Path, action: Option<&str>) -> Result<Vec<SkillJob>> {
    let domain_file = ["domain.pddl", "domain.yaml", "domain.yml"]
        .iter()
        .map(|name| folder.join(name))
        .find(|p| p.is_file())
        .ok_or_else(|| Error::NoDomain { folder: folder.to_path_buf() })?;
    let domain = planner::load_domain(&domain_file)?;
    let bindings = BindingSet::from_file(
        &folder.join("skills.yaml"),
        &crate::binding::Signature::of(&domain),
    )?;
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
            learning_inputs(folder, &bindings, binding)?;
        jobs.push(SkillJob {
            skill: skill.clone(),
            actions: vec![binding.action.clone()],
            demos: demo_list,
            demos_dir: folder.join(demos),
            config,
            choose,
            cache: skill_cache_path(folder, skill),
        });
    }
    Ok(jobs)
}
