//! Loads the skills a domain folder's bindings name: from a learned skill file when the binding
//! gives one, else learned from the demonstrations (`demos/<skill>/*.mcap`) on first use.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use skills::{Demonstration, Skill, SkillConfig};

use crate::binding::{BindingKind, BindingSet};
use crate::demo_reader::DemoReader;
use crate::domain_folder::DomainFolder;
use crate::error::{Error, Result};
use crate::pending_file::PendingFile;

/// The demonstrations of a folder, sorted by file name so learning is deterministic, each read
/// by its content; `effect` labels those that carry no label of their own.
pub(crate) fn read_demos(
    skill: &str,
    dir: &Path,
    effect: Option<&str>,
    reader: &DemoReader,
) -> Result<Vec<Demonstration>> {
    let files = DomainFolder::demo_files(dir)
        .map_err(|source| Error::Read { path: dir.to_path_buf(), source })?;
    if files.is_empty() {
        return Err(Error::NoDemos { skill: skill.to_string(), dir: dir.to_path_buf() });
    }
    files.iter().map(|f| reader.read(skill, f, effect)).collect()
}

/// Learns (or loads) every skill the bindings name, checking each against its bindings: the
/// high-level states must be the skill's, and every effect label the domain's actions can ask
/// for must be one the skill was shown (`effects` lists them per skill).
pub(crate) fn load_skills(
    folder: &DomainFolder,
    bindings: &BindingSet,
    effects: &BTreeMap<String, BTreeSet<String>>,
    reader: &DemoReader,
    stop: skills::stop::Stop,
    progress: &mut dyn FnMut(&str, usize, usize),
) -> Result<BTreeMap<String, Skill>> {
    let mut out = BTreeMap::new();
    for binding in bindings.bindings.values() {
        let BindingKind::Skill { skill, file, states, .. } = &binding.kind else {
            continue;
        };
        if let (false, Some(file)) = (out.contains_key(skill), file) {
            let path = folder.relative(file);
            let loaded = Skill::load(&path).map_err(|e| Error::skill(skill, e))?;
            out.insert(skill.clone(), loaded);
        }
        if !out.contains_key(skill) {
            let inputs = learning_inputs(folder, bindings, binding, reader)?;
            let learned = cached_or_learned(folder, skill, &inputs, stop, progress)?;
            out.insert(skill.clone(), learned);
        }
        let Some(learned) = out.get(skill) else { continue };
        let wanted: BTreeSet<&String> = states.keys().collect();
        let has: BTreeSet<&String> = learned.config().states.iter().collect();
        if wanted != has {
            return Err(Error::BindingMismatch {
                path: bindings.path.clone(),
                action: binding.action.clone(),
                skill: skill.clone(),
                message: format!(
                    "the binding conditions it on states [{}] while the skill's networks are \
                     conditioned on [{}]",
                    wanted.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(", "),
                    has.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(", ")
                ),
            });
        }
        for effect in effects.get(&binding.action).into_iter().flatten() {
            if !learned.effects().contains(effect) {
                return Err(Error::BindingMismatch {
                    path: bindings.path.clone(),
                    action: binding.action.clone(),
                    skill: skill.clone(),
                    message: format!(
                        "the action asks for effect `{effect}` but the skill was shown only [{}]",
                        learned.effects().join(", ")
                    ),
                });
            }
        }
    }
    Ok(out)
}

/// What a binding leaves to the data: chosen by evaluating the learned skill
/// (`skills::evaluation::evaluate`, 100 starts, seed 0, in the run's loop).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct DataChoices {
    /// `fine_within: auto`: the distance under which the fine network answers.
    pub fine_within: bool,
    /// `fine: auto` (or `positions: auto`): the fine network's relation positions a side.
    pub fine_resolution: bool,
}

/// What a skill binding learns from and how.
#[derive(Debug, Clone)]
pub(crate) struct LearningInputs {
    /// Its demonstrations, read and sorted by file name.
    pub demos: Vec<Demonstration>,
    /// The configuration (with `auto`, the default value until it is chosen).
    pub config: SkillConfig,
    /// What is chosen by evaluation when the skill is learned.
    pub choose: DataChoices,
}

impl LearningInputs {
    /// Whether `cached` was learned from these inputs: the same demonstrations (by SHA-256, and
    /// the values it keeps of them recomputed) and configuration, what the binding leaves to the
    /// data chosen by evaluation (whatever the
    /// value chosen).
    pub fn made(&self, cached: &Skill) -> bool {
        let mut config = cached.config().clone();
        if self.choose.fine_within {
            if cached.fine_switch().is_none() {
                return false;
            }
            config.fine_within = self.config.fine_within;
        }
        if self.choose.fine_resolution {
            if cached.fine_resolution().is_none() {
                return false;
            }
            config.fine.positions = self.config.fine.positions;
        }
        config == self.config
            && cached.check_demos(&self.demos).is_ok()
            && cached.summaries_follow_from(&self.demos)
    }
}

/// Learns skill `skill` from `demos` with `config`, choosing by evaluation what `choose` leaves
/// to the data: the fine network's resolution (one learning per candidate), its `fine_within`.
/// `stop` ends learning and the evaluations early ([`skills::Error::Stopped`]).
pub(crate) fn learn_skill(
    skill: &str,
    demos: &[Demonstration],
    config: &SkillConfig,
    choose: DataChoices,
    mut progress: impl FnMut(usize, usize),
    stop: skills::stop::Stop,
) -> Result<Skill> {
    let eval = skills::evaluation::EvalConfig { stop, ..skills::evaluation::EvalConfig::default() };
    if choose.fine_resolution {
        // One learning per candidate: progress counts them, not demonstrations.
        let total = skills::fine_resolution::FINE_POSITIONS_CANDIDATES.len();
        progress(0, total);
        let learned = Skill::learn_choosing_fine_resolution(
            demos,
            config,
            &eval,
            &skills::fine_resolution::FINE_POSITIONS_CANDIDATES,
            choose.fine_within,
        )
        .map_err(|e| Error::skill(skill, e))?;
        progress(total, total);
        return Ok(learned);
    }
    let mut learned =
        Skill::learn_until(demos, config, progress, stop).map_err(|e| Error::skill(skill, e))?;
    if choose.fine_within {
        learned.choose_fine_within(&eval).map_err(|e| Error::skill(skill, e))?;
    }
    Ok(learned)
}

/// The demonstrations of a skill binding and the configuration `planner run` learns it with: the
/// reference object named by `demo_reference`, else the one the demonstrations imply
/// ([`skills::config_from_demos::reference_object`]), the binding's states and fine radius.
pub(crate) fn learning_inputs(
    folder: &DomainFolder,
    bindings: &BindingSet,
    binding: &crate::binding::Binding,
    reader: &DemoReader,
) -> Result<LearningInputs> {
    let BindingKind::Skill { skill, demos, demo_reference, tool, states, learning, effect, .. } =
        &binding.kind
    else {
        return Err(Error::config(
            &bindings.path,
            format!("action `{}` waits: it has no skill to learn", binding.action),
        ));
    };
    let dir = folder.demos(demos);
    if !dir.is_dir() {
        return Err(Error::MissingDemos {
            path: bindings.path.clone(),
            line: bindings.line_of(&binding.action),
            action: binding.action.clone(),
            skill: skill.clone(),
            dir,
        });
    }
    // A fixed effect label (no `{?x}`) labels the demonstrations that carry none (a bag).
    let fixed = Some(effect.as_str()).filter(|e| !e.contains('{'));
    let demos = read_demos(skill, &dir, fixed, reader)?;
    let reference = match demo_reference {
        Some(r) => {
            if let Some(doubt) = skills::config_from_demos::check_reference(&demos, r) {
                tracing::warn!(
                    skills_yaml = %bindings.path.display(),
                    action = %binding.action,
                    "demo_reference: {r}: {doubt}"
                );
            }
            r.clone()
        }
        None => skills::config_from_demos::reference_object(&demos).map_err(|e| match e {
            skills::Error::AmbiguousReference { objects } => Error::BindingMismatch {
                path: bindings.path.clone(),
                action: binding.action.clone(),
                skill: skill.clone(),
                message: format!(
                    "its demonstrations show several objects ({}); name the reference one \
                     with `demo_reference:`",
                    objects.join(", ")
                ),
            },
            other => Error::skill(skill, other),
        })?,
    };
    let mut builder = SkillConfig::builder(reference).states(states.keys().cloned());
    if tool.is_some() {
        builder = builder.tool(skills::tool_point::TOOL_OBJECT);
    }
    let config = learning.apply(builder).build().map_err(|e| Error::skill(skill, e))?;
    let choose = learning.choices();
    Ok(LearningInputs { demos, config, choose })
}

/// Writes `skill` to `path` under a unique temporary name, then renames it, so that concurrent
/// runs never read half a file.
pub(crate) fn write_skill(name: &str, skill: &Skill, path: &Path) -> Result<()> {
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent)
            .map_err(|source| Error::Write { path: path.to_path_buf(), source })?;
    }
    let text = skill.to_json().map_err(|e| Error::skill(name, e))?;
    PendingFile::write(path, text.as_bytes()).map(drop)
}

/// The skill learned from `demos` with `config`: read from the folder's cache
/// ([`DomainFolder::skill_cache`])
/// when that file was learned from exactly these demonstrations (by SHA-256) with this
/// configuration, else learned and written there (best effort: a read-only folder only costs
/// the learning time of the next run).
fn cached_or_learned(
    folder: &DomainFolder,
    skill: &str,
    inputs: &LearningInputs,
    stop: skills::stop::Stop,
    progress: &mut dyn FnMut(&str, usize, usize),
) -> Result<Skill> {
    let cache = folder.skill_cache(skill);
    match Skill::load(&cache) {
        Ok(cached) if inputs.made(&cached) => {
            return Ok(cached);
        }
        // Said without -v: a relearn costs time and means the skill's inputs changed.
        Ok(_) => tracing::warn!(
            skill,
            cache = %cache.display(),
            "the demonstrations or the binding changed since the cached skill was learned: relearning"
        ),
        // No cache yet: the first run learns.
        Err(skills::Error::Io { source, .. }) if source.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => tracing::warn!(
            skill,
            cache = %cache.display(),
            "the cached skill cannot be used ({e}): relearning"
        ),
    }
    let learned = learn_skill(
        skill,
        &inputs.demos,
        &inputs.config,
        inputs.choose,
        |done, total| progress(skill, done, total),
        stop,
    )?;
    // Best effort: a read-only folder only costs the learning time of the next run.
    if let Err(e) = write_skill(skill, &learned, &cache) {
        let cause = std::error::Error::source(&e).map(ToString::to_string).unwrap_or_default();
        tracing::warn!(skill, cache = %cache.display(), "cannot cache the learned skill: {e}: {cause}");
    }
    Ok(learned)
}
