//! The skill file: versioned, inspectable JSON with the parameters, the bins, the SHA-256 of every
//! source demonstration, the structure and the CPD counts (sparse: only parent configurations
//! with data). The format is documented in the crate's README.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::demo_event::DemoEvent;
use crate::discretisation::Bins;
use crate::network::{CHILD_NAMES, Cpd, Network, NetworkKind, Variable};
use crate::shallow_pretty::ShallowPretty;
use crate::skill::{DemoSummary, end_relations, variables};
use crate::{Error, Skill, SkillConfig};

/// The `format` field of every skill file.
pub const SKILL_FORMAT: &str = "is2l-skill";
/// The skill file format version this build writes and reads. 2: each demonstration's summary
/// carries its events (state switches, carries) and only the start states it records. 3: a
/// carry counts as pushed only with the object 5 mm ahead of the hand, and `fine_within: auto`
/// is chosen by rollouts executed as `planner run` executes (one control cycle at a time). 4:
/// a state event records the gripper's openness, and the networks' gripper commands come from
/// the nearest waypoint (`augmentation.rs`).
pub const SKILL_FORMAT_VERSION: u32 = 4;

/// Containers nested this deep or less are written one element per line: the file's sections,
/// the config, each demonstration's and each network's fields; the number tables below them
/// are compact (`shallow_pretty.rs`).
const SKILL_FILE_PRETTY_DEPTH: usize = 3;

#[derive(Debug, Serialize, Deserialize)]
struct Header {
    format: String,
    format_version: u32,
}

#[derive(Debug, Serialize, Deserialize)]
struct SkillFile {
    format: String,
    format_version: u32,
    config: SkillConfig,
    effects: Vec<String>,
    states: Vec<Variable>,
    demos: Vec<DemoSummary>,
    /// The (effect, states) combinations some demonstration showed.
    contexts: Vec<ContextFile>,
    networks: BTreeMap<NetworkKind, NetworkFile>,
    /// How `config.fine_within` was chosen from the data; absent when it was set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    fine_switch: Option<crate::fine_switch::FineSwitchChoice>,
    /// How `config.fine.positions` was chosen from the data; absent when it was set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    fine_resolution: Option<crate::fine_resolution::FineResolutionChoice>,
}

#[derive(Debug, Serialize, Deserialize)]
struct ContextFile {
    effect: String,
    states: BTreeMap<String, String>,
}

#[derive(Debug, Serialize, Deserialize)]
struct NetworkFile {
    bins: Bins,
    blocks: usize,
    parents: Vec<Variable>,
    children: Vec<Variable>,
    cpds: Vec<CpdFile>,
}

#[derive(Debug, Serialize, Deserialize)]
struct CpdFile {
    child: String,
    parents: Vec<String>,
    /// One row per parent configuration with data: its parent values (in `parents` order) and
    /// the count of each child value.
    rows: Vec<RowFile>,
}

#[derive(Debug, Serialize, Deserialize)]
struct RowFile {
    parents: Vec<u16>,
    counts: Vec<u32>,
}

impl Skill {
    /// The skill file's JSON text (deterministic: the same skill gives the same bytes).
    ///
    /// # Errors
    /// [`Error::Serialise`] if serde_json refuses a value (never seen with plain data; the
    /// error keeps an empty file from being written in its place).
    pub fn to_json(&self) -> Result<String, Error> {
        let states = self
            .config
            .states
            .iter()
            .zip(&self.vocabulary)
            .map(|(name, values)| Variable { name: name.clone(), values: values.clone() })
            .collect();
        let mut networks = BTreeMap::new();
        for network in [&self.coarse, &self.fine] {
            networks.insert(network.kind, network_file(network));
        }
        let file = SkillFile {
            format: SKILL_FORMAT.to_owned(),
            format_version: SKILL_FORMAT_VERSION,
            config: self.config.clone(),
            effects: self.effects.clone(),
            states,
            demos: self.demos.clone(),
            contexts: self.context_files(),
            networks,
            fine_switch: self.fine_switch.clone(),
            fine_resolution: self.fine_resolution.clone(),
        };
        let mut out = Vec::new();
        let mut serializer = serde_json::Serializer::with_formatter(
            &mut out,
            ShallowPretty::new(SKILL_FILE_PRETTY_DEPTH),
        );
        file.serialize(&mut serializer)
            .map_err(|source| Error::Serialise { what: "skill file".to_owned(), source })?;
        // serde_json writes UTF-8 only, so this never copies.
        Ok(String::from_utf8(out)
            .unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned()))
    }

    fn context_files(&self) -> Vec<ContextFile> {
        let product: usize = self.vocabulary.iter().map(Vec::len).product();
        let mut out = Vec::new();
        for (index, _) in self.contexts.iter().enumerate().filter(|(_, seen)| **seen) {
            let effect = self.effects[index / product.max(1)].clone();
            let mut rest = index % product.max(1);
            let mut states = BTreeMap::new();
            for (name, values) in self.config.states.iter().zip(&self.vocabulary).rev() {
                states.insert(name.clone(), values[rest % values.len()].clone());
                rest /= values.len();
            }
            out.push(ContextFile { effect, states });
        }
        out
    }

    /// Writes the skill file.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), Error> {
        let path = path.as_ref();
        std::fs::write(path, self.to_json()?)
            .map_err(|source| Error::Io { path: path.to_owned(), source })
    }

    /// Reads a skill file written by [`Skill::save`] of the same format version.
    pub fn load(path: impl AsRef<Path>) -> Result<Skill, Error> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|source| Error::Io { path: path.to_owned(), source })?;
        Self::from_json(&text, path)
    }

    /// Parses a skill file's text; `path` names it in errors.
    pub fn from_json(text: &str, path: &Path) -> Result<Skill, Error> {
        let bad = |reason: String| Error::SkillFile { path: path.to_owned(), reason };
        let json =
            |what| move |source| Error::SkillFileJson { path: path.to_owned(), what, source };
        let header: Header = serde_json::from_str(text)
            .map_err(json("not a skill file (expected `format` and `format_version`)"))?;
        if header.format != SKILL_FORMAT {
            return Err(bad(format!("format `{}`, expected `{SKILL_FORMAT}`", header.format)));
        }
        if header.format_version != SKILL_FORMAT_VERSION {
            return Err(Error::SkillVersion {
                path: path.to_owned(),
                found: header.format_version,
                expected: SKILL_FORMAT_VERSION,
            });
        }
        let file: SkillFile =
            serde_json::from_str(text).map_err(json("not a skill file of this format version"))?;
        file.config
            .validate()
            .map_err(|e| Error::SkillFileConfig { path: path.to_owned(), source: Box::new(e) })?;
        let config = file.config;
        if file.states.len() != config.states.len()
            || file.states.iter().zip(&config.states).any(|(v, name)| v.name != *name)
        {
            return Err(bad("`states` does not list the config's states in order".to_owned()));
        }
        let vocabulary: Vec<Vec<String>> = file.states.into_iter().map(|v| v.values).collect();
        if vocabulary.iter().any(Vec::is_empty) || file.effects.is_empty() {
            return Err(bad("an effect list or a state's value list is empty".to_owned()));
        }
        for (k, demo) in file.demos.iter().enumerate() {
            check_demo_summary(demo).map_err(|(name, value, expected)| Error::SkillFileValue {
                path: path.to_owned(),
                field: format!("demos[{k}].{name}"),
                value,
                expected,
            })?;
        }
        let product: usize = vocabulary.iter().map(Vec::len).product();
        let mut contexts = vec![false; file.effects.len() * product];
        for (k, c) in file.contexts.iter().enumerate() {
            let effect = file
                .effects
                .iter()
                .position(|e| *e == c.effect)
                .ok_or_else(|| bad(format!("contexts[{k}]: unknown effect `{}`", c.effect)))?;
            let mut index = effect;
            for (name, values) in config.states.iter().zip(&vocabulary) {
                let value = c
                    .states
                    .get(name)
                    .ok_or_else(|| bad(format!("contexts[{k}]: no value for state `{name}`")))?;
                let v = values.iter().position(|x| x == value).ok_or_else(|| {
                    bad(format!("contexts[{k}]: unknown value `{value}` of state `{name}`"))
                })?;
                index = index * values.len() + v;
            }
            contexts[index] = true;
        }
        let mut networks = file.networks;
        let mut take = |kind: NetworkKind| {
            let vicinity = match kind {
                NetworkKind::Coarse => config.coarse,
                NetworkKind::Fine => config.fine,
            };
            let expected_bins = Bins::new(
                vicinity.positions,
                vicinity.side,
                config.max_distance,
                config.orientation_bins,
                config.inclination_bins,
                config.move_distance_bins,
            );
            let network =
                networks.remove(&kind).ok_or_else(|| bad(format!("no `{kind}` network")))?;
            load_network(kind, network, expected_bins, &file.effects, &config, &vocabulary)
                .map_err(|reason| bad(format!("{kind} network: {reason}")))
        };
        let coarse = take(NetworkKind::Coarse)?;
        let fine = take(NetworkKind::Fine)?;
        let ends = end_relations(&file.effects, &file.demos);
        Ok(Skill {
            config,
            effects: file.effects,
            vocabulary,
            demos: file.demos,
            contexts,
            coarse,
            fine,
            ends,
            fine_switch: file.fine_switch,
            fine_resolution: file.fine_resolution,
        })
    }
}

/// The first value of a demonstration summary out of range: (field, value, expected).
fn check_demo_summary(demo: &DemoSummary) -> Result<(), (&'static str, String, &'static str)> {
    if !(demo.path_length >= 0.0 && demo.path_length.is_finite()) {
        return Err(("path_length", demo.path_length.to_string(), "a finite length ≥ 0"));
    }
    if !(0.0..=100.0).contains(&demo.start_openness) {
        return Err(("start_openness", demo.start_openness.to_string(), "a number in [0, 100]"));
    }
    if demo.relation_path.is_empty() {
        return Err(("relation_path", "[]".to_owned(), "at least one point"));
    }
    if let Some(p) = demo.relation_path.iter().find(|p| !p.iter().all(|x| x.is_finite())) {
        return Err(("relation_path", format!("{:?}", p.as_slice()), "finite points"));
    }
    let finite = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
    for event in &demo.events {
        let vector = match event {
            DemoEvent::States { relation, .. } | DemoEvent::CarryStart { relation, .. } => relation,
            DemoEvent::CarryEnd { displacement } => displacement,
        };
        if !finite(vector) {
            return Err(("events", format!("{:?}", vector.as_slice()), "finite vectors"));
        }
    }
    Ok(())
}

fn network_file(network: &Network) -> NetworkFile {
    let cards: Vec<usize> = network.parents.iter().map(Variable::card).collect();
    let cpds = network
        .cpds
        .iter()
        .enumerate()
        .map(|(c, cpd)| CpdFile {
            child: CHILD_NAMES[c].to_owned(),
            parents: cpd.parents.iter().map(|&p| network.parents[p].name.clone()).collect(),
            rows: (0..cpd.configs())
                .filter(|&config| cpd.row(config).iter().any(|&n| n > 0))
                .map(|config| RowFile {
                    parents: cpd.decode_config(config, &cards),
                    counts: cpd.row(config).to_vec(),
                })
                .collect(),
        })
        .collect();
    NetworkFile {
        bins: network.bins.clone(),
        blocks: network.blocks,
        parents: network.parents.clone(),
        children: network.children.to_vec(),
        cpds,
    }
}

fn load_network(
    kind: NetworkKind,
    file: NetworkFile,
    expected_bins: Bins,
    effects: &[String],
    config: &SkillConfig,
    vocabulary: &[Vec<String>],
) -> Result<Network, String> {
    if file.bins != expected_bins {
        return Err(format!(
            "bins {:?} do not follow from the config ({expected_bins:?})",
            file.bins
        ));
    }
    let (parents, children) = variables(&file.bins, effects, &config.states, vocabulary);
    if file.parents != parents || file.children != children.to_vec() {
        return Err("the variables do not follow from the config, effects and states".to_owned());
    }
    if file.cpds.len() != 4 {
        return Err(format!("{} CPDs, expected 4", file.cpds.len()));
    }
    let cards: Vec<usize> = parents.iter().map(Variable::card).collect();
    let mut cpds = Vec::with_capacity(4);
    for (c, cpd_file) in file.cpds.into_iter().enumerate() {
        if cpd_file.child != CHILD_NAMES[c] {
            return Err(format!(
                "CPD {c} is for `{}`, expected `{}`",
                cpd_file.child, CHILD_NAMES[c]
            ));
        }
        let mut indices = Vec::with_capacity(cpd_file.parents.len());
        for name in &cpd_file.parents {
            let p = parents
                .iter()
                .position(|v| v.name == *name)
                .ok_or_else(|| format!("CPD `{}`: unknown parent `{name}`", cpd_file.child))?;
            indices.push(p);
        }
        if indices.windows(2).any(|w| w[0] >= w[1]) || !indices.starts_with(&[0]) {
            return Err(format!(
                "CPD `{}`: parents must start with effect and follow the variables' order",
                cpd_file.child
            ));
        }
        let card = children[c].card();
        let mut cpd = Cpd::new(indices, &cards, card);
        let mut assignment = vec![0u16; parents.len()];
        for (r, row) in cpd_file.rows.iter().enumerate() {
            if row.parents.len() != cpd.parents.len() || row.counts.len() != card {
                return Err(format!(
                    "CPD `{}` row {r}: {} parent values and {} counts, expected {} and {card}",
                    cpd_file.child,
                    row.parents.len(),
                    row.counts.len(),
                    cpd.parents.len()
                ));
            }
            for (&p, &v) in cpd.parents.iter().zip(&row.parents) {
                if usize::from(v) >= cards[p] {
                    return Err(format!(
                        "CPD `{}` row {r}: value {v} of `{}` out of range",
                        cpd_file.child, parents[p].name
                    ));
                }
                assignment[p] = v;
            }
            if row.counts.iter().all(|&n| n == 0) {
                return Err(format!(
                    "CPD `{}` row {r}: every count is 0 (the file lists only rows with data)",
                    cpd_file.child
                ));
            }
            let config_index = cpd.config(&assignment);
            cpd.counts[config_index * card..(config_index + 1) * card].copy_from_slice(&row.counts);
        }
        // Every block is counted once into each CPD: the counts sum to `blocks` exactly.
        let total: u64 = cpd.counts.iter().map(|&n| u64::from(n)).sum();
        if total != file.blocks as u64 {
            return Err(format!(
                "CPD `{}`: the counts sum to {total}, expected `blocks` = {}",
                cpd_file.child, file.blocks
            ));
        }
        cpd.refresh();
        cpds.push(cpd);
    }
    let cpds: [Cpd; 4] = cpds.try_into().map_err(|_| "4 CPDs expected".to_owned())?;
    let mut network =
        Network { kind, bins: file.bins, parents, children, cpds, blocks: file.blocks };
    network.prepare(config.neighbours, config.clear_margin, config.prior);
    Ok(network)
}
