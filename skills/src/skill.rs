//! A skill: a coarse and a fine Bayesian network learned from demonstrations (paper 3.2.2), and
//! the next movement they infer for an observation (paper 3.3).

use std::collections::BTreeMap;

use nalgebra::Vector3;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::augmentation::{self, Context, GRIPPER_STATE, gripper_value};
use crate::demo_event::demo_events;
use crate::discretisation::{Bins, Spherical};
use crate::network::{
    Blocks, CHILD_NAMES, Cpd, FIRST_STATE, Lookup, Network, NetworkKind, Variable,
};
use crate::structure;
use crate::{Demonstration, Error, SkillConfig, demo_event::DemoEvent, fallback::Fallback};

/// What a skill knows about one source demonstration (kept in the skill file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DemoSummary {
    /// SHA-256 of the demonstration's content ([`Demonstration::sha256`]).
    pub sha256: String,
    /// Its effect label.
    pub effect: String,
    /// Where it was read from.
    pub origin: String,
    /// The relation Δ = end-effector − reference at each sample (at most 200, evenly picked).
    pub relation_path: Vec<Vector3<f64>>,
    /// The end-effector path length, metres.
    pub path_length: f64,
    /// The conditioning states the demonstration records at its first sample (the `gripper`
    /// pseudo-state, when derived, is not among them: it follows the openness).
    pub start_states: BTreeMap<String, String>,
    /// The gripper openness at the first sample.
    pub start_openness: f64,
    /// Where the states switched and the reference object was carried, in time order (what
    /// an evaluation replays).
    pub events: Vec<DemoEvent>,
}

impl DemoSummary {
    /// The demonstrated final relation.
    pub fn end_relation(&self) -> Vector3<f64> {
        self.relation_path.last().copied().unwrap_or_else(Vector3::zeros)
    }
}

/// What the skill sees: positions in the robot base frame.
#[derive(Debug, Clone, PartialEq)]
pub struct SkillInput {
    /// End-effector position, metres.
    pub end_effector: Vector3<f64>,
    /// The reference object's position, metres.
    pub reference: Vector3<f64>,
    /// Gripper openness, 0 closed … 100 open.
    pub openness: f64,
    /// The current high-level states by name.
    pub states: BTreeMap<String, String>,
}

/// One inferred movement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Movement {
    /// The end-effector displacement to execute, metres, base frame.
    pub displacement: Vector3<f64>,
    /// The gripper openness to command: 100 (open) or 0 (closed).
    pub openness: f64,
    /// The network that inferred it.
    pub network: NetworkKind,
    /// The largest neighbour radius pooled for any movement variable; `None` when every
    /// parent configuration was seen.
    pub fallback: Option<u16>,
    /// Whether the other network had to answer because this one had no data nearby.
    pub switched: bool,
    /// The discrete movement (distance, orientation, inclination bins).
    pub bins: Spherical,
    /// Whether the displacement was shortened so as not to pass the demonstrated end relation
    /// ([`SkillConfig::clamp_to_end`]).
    pub clamped: bool,
    /// Whether the demonstrations visited the observed configuration of the network Δ selects
    /// (every child's CPD has data for it), whichever rule or network answered.
    pub seen: bool,
}

/// One configuration an observation visits ([`Skill::visit`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Visit {
    /// The network Δ selects.
    pub network: NetworkKind,
    /// The parent configuration (effect, relation bins, states) as one mixed-radix index.
    pub configuration: u64,
    /// Whether the demonstrations visited it.
    pub seen: bool,
}

/// Why a skill gives no movement: the skill stalls, and an executor replans.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Stall {
    /// The skill was never shown this effect.
    UnknownEffect {
        /// The effect asked for.
        effect: String,
    },
    /// The observation has no value for a high-level state the skill is conditioned on.
    MissingState {
        /// The state not observed.
        state: String,
    },
    /// A state has a value no demonstration showed.
    UnseenState {
        /// The state.
        state: String,
        /// Its observed value, never demonstrated.
        value: String,
    },
    /// Every state value is known, but no demonstration of this effect showed them together.
    NoDataForStates {
        /// The effect asked for.
        effect: String,
        /// The observed (state, value) pairs.
        states: Vec<(String, String)>,
    },
    /// No data at or near the current relation state in either network.
    UnseenRelation {
        /// The network asked last.
        network: NetworkKind,
        /// The discretised relation.
        relation: Spherical,
    },
}

impl std::fmt::Display for Stall {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stall::UnknownEffect { effect } => {
                write!(f, "effect `{effect}` was never demonstrated")
            }
            Stall::MissingState { state } => write!(f, "no value observed for state `{state}`"),
            Stall::UnseenState { state, value } => {
                write!(f, "state `{state}` = `{value}` was never demonstrated")
            }
            Stall::NoDataForStates { effect, states } => {
                let states: Vec<String> = states.iter().map(|(s, v)| format!("{s}={v}")).collect();
                write!(f, "no demonstration of `{effect}` with {}", states.join(", "))
            }
            Stall::UnseenRelation { network, relation } => write!(
                f,
                "no movement known near relation (d{}, o{}, i{}) in the {network} network",
                relation[0], relation[1], relation[2]
            ),
        }
    }
}

/// A learned skill.
#[derive(Debug, Clone)]
pub struct Skill {
    pub(crate) config: SkillConfig,
    pub(crate) effects: Vec<String>,
    /// Value vocabulary of each conditioning state, sorted.
    pub(crate) vocabulary: Vec<Vec<String>>,
    pub(crate) demos: Vec<DemoSummary>,
    /// `contexts[effect * states_product + states_index]`: a demonstration showed it.
    pub(crate) contexts: Vec<bool>,
    pub(crate) coarse: Network,
    pub(crate) fine: Network,
    /// The demonstrated final relation of each effect (mean over its demonstrations).
    pub(crate) ends: Vec<Vector3<f64>>,
    /// How `config.fine_within` was chosen from the data, if it was
    /// ([`Skill::choose_fine_within`]).
    pub(crate) fine_switch: Option<crate::fine_switch::FineSwitchChoice>,
    /// How `config.fine.positions` was chosen from the data, when it was
    /// ([`Skill::learn_choosing_fine_resolution`]).
    pub(crate) fine_resolution: Option<crate::fine_resolution::FineResolutionChoice>,
}

impl Skill {
    /// Learns a skill from demonstrations (several demonstrations and effects combine).
    ///
    /// # Errors
    /// No demonstrations, an invalid configuration, an invalid demonstration, or one missing the
    /// reference object or a conditioning state.
    pub fn learn(demos: &[Demonstration], config: &SkillConfig) -> Result<Skill, Error> {
        Self::learn_with_progress(demos, config, |_, _| {})
    }

    /// [`Skill::learn`], calling `progress(done, total)` after each demonstration's augmentation.
    pub fn learn_with_progress(
        demos: &[Demonstration],
        config: &SkillConfig,
        progress: impl FnMut(usize, usize),
    ) -> Result<Skill, Error> {
        Self::learn_until(demos, config, progress, crate::stop::Stop::NEVER)
    }

    /// [`Skill::learn_with_progress`] that ends with [`Error::Stopped`] once `stop` is
    /// requested, checked before each vicinity (a waypoint of a demonstration in a network).
    pub fn learn_until(
        demos: &[Demonstration],
        config: &SkillConfig,
        mut progress: impl FnMut(usize, usize),
        stop: crate::stop::Stop,
    ) -> Result<Skill, Error> {
        config.validate()?;
        if demos.is_empty() {
            return Err(Error::NoDemonstrations);
        }
        for demo in demos {
            demo.validate()?;
            demo.require_object(&config.reference)?;
            for state in &config.states {
                if state != GRIPPER_STATE {
                    demo.require_state(state)?;
                }
            }
        }
        // Measured from the tool point, a demonstration is the same recording with the
        // end-effector moved by a constant offset; the summaries keep the recorded files'
        // hashes, which is what a cache is checked against.
        let from_tool: Vec<Demonstration>;
        let recorded = demos;
        let demos = match &config.tool {
            None => demos,
            Some(tool) => {
                from_tool = demos
                    .iter()
                    .map(|d| crate::tool_point::from_tool_point(d, tool))
                    .collect::<Result<_, _>>()?;
                &from_tool[..]
            }
        };
        let mut effects: Vec<String> = demos.iter().map(|d| d.effect.clone()).collect();
        effects.sort();
        effects.dedup();
        let vocabulary: Vec<Vec<String>> = config
            .states
            .iter()
            .map(|name| {
                let mut values: Vec<String> = demos
                    .iter()
                    .flat_map(|d| &d.samples)
                    .filter_map(|s| augmentation::state_value(s, name).map(|v| v.into_owned()))
                    .collect();
                values.sort();
                values.dedup();
                values
            })
            .collect();

        let bins = |v: crate::config::VicinityConfig| {
            Bins::new(
                v.positions,
                v.side,
                config.max_distance,
                config.orientation_bins,
                config.inclination_bins,
                config.move_distance_bins,
            )
        };
        let (coarse_bins, fine_bins) = (bins(config.coarse), bins(config.fine));
        let parent_count = FIRST_STATE + config.states.len();
        let mut coarse_blocks = Blocks::with_parents(parent_count);
        let mut fine_blocks = Blocks::with_parents(parent_count);
        let states_product: usize = vocabulary.iter().map(Vec::len).product();
        let mut contexts = vec![false; effects.len() * states_product];
        let mut summaries = Vec::with_capacity(demos.len());
        for (k, demo) in demos.iter().enumerate() {
            // The waypoints' fit is one demonstration's work.
            stop.check()?;
            let effect = effects.iter().position(|e| *e == demo.effect).unwrap_or(0);
            let (waypoints, phases) = augmentation::waypoints(
                demo,
                &config.states,
                config.waypoints,
                config.split_phases,
                &config.fit,
            );
            let context = Context {
                reference: &config.reference,
                states: &config.states,
                vocabulary: &vocabulary,
                effect: effect as u16,
                demo_move_weight: config.demo_move_weight,
            };
            // Every (network, waypoint) vicinity is independent: rayon builds them in parallel
            // (the field evaluations dominate learning), each into its own blocks, appended in
            // task order, so the result does not depend on scheduling.
            let networks = [(&coarse_bins, config.coarse), (&fine_bins, config.fine)];
            let tasks = networks.len() * waypoints.len();
            let built: Vec<Result<Blocks, Error>> = (0..tasks)
                .into_par_iter()
                .map_init(augmentation::Scratch::default, |scratch, task| {
                    stop.check()?;
                    let (bins, vicinity) = networks[task / waypoints.len()];
                    let mut blocks = Blocks::with_parents(parent_count);
                    augmentation::add_waypoint_blocks(
                        demo,
                        &waypoints,
                        task % waypoints.len(),
                        &phases,
                        &context,
                        bins,
                        vicinity,
                        scratch,
                        &mut blocks,
                    )?;
                    Ok(blocks)
                })
                .collect();
            for (task, blocks) in built.into_iter().enumerate() {
                let target =
                    if task < waypoints.len() { &mut coarse_blocks } else { &mut fine_blocks };
                target.append(&mut blocks?);
            }
            for w in &waypoints {
                let sample = &demo.samples[w.sample];
                let mut index = 0;
                for (name, values) in config.states.iter().zip(&vocabulary) {
                    let value = augmentation::state_value(sample, name);
                    let v = values.iter().position(|x| Some(x.as_str()) == value.as_deref());
                    index = index * values.len() + v.unwrap_or(0);
                }
                contexts[effect * states_product + index] = true;
            }
            summaries.push(summarise(
                demo,
                recorded[k].sha256(),
                &config.reference,
                &config.states,
            ));
            progress(k + 1, demos.len());
        }
        let make = |kind, bins: Bins, blocks: Blocks| {
            network(kind, bins, blocks, &effects, &config.states, &vocabulary, config)
        };
        let ends = end_relations(&effects, &summaries);
        // Counting and the fallback tables of the two networks are independent.
        let (coarse, fine) = rayon::join(
            || make(NetworkKind::Coarse, coarse_bins, coarse_blocks),
            || make(NetworkKind::Fine, fine_bins, fine_blocks),
        );
        Ok(Skill {
            coarse,
            fine,
            config: config.clone(),
            effects,
            vocabulary,
            demos: summaries,
            contexts,
            ends,
            fine_switch: None,
            fine_resolution: None,
        })
    }

    /// The configuration the skill was learned with.
    pub fn config(&self) -> &SkillConfig {
        &self.config
    }

    /// The effects the skill reproduces, sorted.
    pub fn effects(&self) -> &[String] {
        &self.effects
    }

    /// The source demonstrations' summaries, in learning order.
    pub fn demos(&self) -> &[DemoSummary] {
        &self.demos
    }

    /// The values each conditioning state took in the demonstrations.
    pub fn state_values(&self) -> impl Iterator<Item = (&str, &[String])> {
        self.config.states.iter().map(String::as_str).zip(self.vocabulary.iter().map(Vec::as_slice))
    }

    /// A network.
    pub fn network(&self, kind: NetworkKind) -> &Network {
        match kind {
            NetworkKind::Coarse => &self.coarse,
            NetworkKind::Fine => &self.fine,
        }
    }

    /// The demonstrated final relation for `effect` (mean over its demonstrations).
    pub fn end_relation(&self, effect: &str) -> Option<Vector3<f64>> {
        self.effects.iter().position(|e| e == effect).map(|k| self.ends[k])
    }

    /// Whether what the skill keeps of each demonstration (its relation path, events, path
    /// length, start states) is what these demonstrations give, as learning would compute it:
    /// a cache with the right hashes but edited or corrupted values (a relation of 65536 m, a
    /// shifted path point) is then not used. Summaries compare exactly: the skill file writes
    /// floats so that they read back bit for bit.
    pub fn summaries_follow_from(&self, recorded: &[Demonstration]) -> bool {
        let summary = |demo: &Demonstration, sha256: String| {
            summarise(demo, sha256, &self.config.reference, &self.config.states)
        };
        let mut expected = Vec::with_capacity(recorded.len());
        for demo in recorded {
            let sha256 = demo.sha256();
            expected.push(match &self.config.tool {
                None => summary(demo, sha256),
                Some(tool) => match crate::tool_point::from_tool_point(demo, tool) {
                    Ok(moved) => summary(&moved, sha256),
                    Err(_) => return false,
                },
            });
        }
        let mut cached: Vec<&DemoSummary> = self.demos.iter().collect();
        let mut expected: Vec<&DemoSummary> = expected.iter().collect();
        cached.sort_by(|a, b| a.sha256.cmp(&b.sha256));
        expected.sort_by(|a, b| a.sha256.cmp(&b.sha256));
        // Where a demonstration was read from is not what it holds: the same folder reached by
        // another spelling of its path (a shard started elsewhere, a Ray node) uses the cache.
        let content = |d: &DemoSummary| DemoSummary { origin: String::new(), ..d.clone() };
        cached.len() == expected.len()
            && cached.iter().zip(&expected).all(|(a, b)| content(a) == content(b))
    }

    /// Checks that the skill was learned from exactly these demonstrations (by SHA-256).
    pub fn check_demos(&self, demos: &[Demonstration]) -> Result<(), Error> {
        let mut expected: Vec<String> = self.demos.iter().map(|d| d.sha256.clone()).collect();
        let mut found: Vec<String> = demos.iter().map(Demonstration::sha256).collect();
        expected.sort();
        found.sort();
        if expected == found { Ok(()) } else { Err(Error::DemoHashMismatch { expected, found }) }
    }

    /// The next movement for an observation and the wanted effect: the argmax of each movement
    /// variable given (effect, relation, states), falling back to pooled neighbouring relation
    /// bins, then to the other network. No allocation on the success path.
    pub fn next_movement(&self, observation: &SkillInput, effect: &str) -> Result<Movement, Stall> {
        self.next_movement_with(observation, effect, Fallback::Default)
    }

    /// [`Skill::next_movement`] under a neighbour rule ([`Fallback`]): with `None` a
    /// configuration the demonstrations never visited answers nothing from its neighbours, and
    /// the lookup goes on to the other network, then stalls (the ablation of issue 11); with
    /// `Paper` every answer is the ±1-bin mean (issue 26). Every rule consults the other network
    /// the same way, so that the ablation compares the neighbour rules alone.
    pub fn next_movement_with(
        &self,
        observation: &SkillInput,
        effect: &str,
        fallback: Fallback,
    ) -> Result<Movement, Stall> {
        let (mut assignment, effect_index) = self.assign(observation, effect)?;
        let delta = observation.end_effector - observation.reference;
        let (primary, secondary) = self.networks_for(&delta);
        let n = FIRST_STATE + self.config.states.len();
        assignment[1..4].copy_from_slice(&primary.relation(&delta));
        let seen = primary.saw(&assignment[..n]);
        let found = self
            .infer(primary, &delta, &mut assignment, n, false, fallback)
            .or_else(|| self.infer(secondary, &delta, &mut assignment, n, true, fallback));
        if let Some(mut m) = found {
            m.seen = seen;
            if self.config.clamp_to_end {
                let remaining = (self.ends[effect_index] - delta).norm();
                let length = m.displacement.norm();
                if length > remaining {
                    m.displacement *= remaining / length;
                    m.clamped = true;
                }
            }
            return Ok(m);
        }
        Err(Stall::UnseenRelation { network: primary.kind, relation: primary.relation(&delta) })
    }

    /// Which configuration of which network an observation visits, and whether the
    /// demonstrations did (whatever the neighbour rule makes of it): what a run's coverage
    /// report counts. `Err` when the skill would stall before looking at the relation (an
    /// unknown effect, an unseen state, no data for the states).
    pub fn visit(&self, observation: &SkillInput, effect: &str) -> Result<Visit, Stall> {
        let (mut assignment, _) = self.assign(observation, effect)?;
        let delta = observation.end_effector - observation.reference;
        let (primary, _) = self.networks_for(&delta);
        let n = FIRST_STATE + self.config.states.len();
        assignment[1..4].copy_from_slice(&primary.relation(&delta));
        let mut configuration = 0u64;
        for (value, variable) in assignment[..n].iter().zip(&primary.parents) {
            configuration = configuration * variable.card() as u64 + u64::from(*value);
        }
        Ok(Visit { network: primary.kind, configuration, seen: primary.saw(&assignment[..n]) })
    }

    /// The network Δ selects (fine within `fine_within`), then the other.
    fn networks_for(&self, delta: &Vector3<f64>) -> (&Network, &Network) {
        if delta.norm() < self.config.fine_within {
            (&self.fine, &self.coarse)
        } else {
            (&self.coarse, &self.fine)
        }
    }

    /// The parent assignment of the effect and the high-level states (the relation left at 0),
    /// and the effect's index; a stall when the skill has no data for them.
    fn assign(&self, observation: &SkillInput, effect: &str) -> Result<([u16; 16], usize), Stall> {
        let Some(effect_index) = self.effects.iter().position(|e| e == effect) else {
            return Err(Stall::UnknownEffect { effect: effect.to_owned() });
        };
        let mut assignment = [0u16; 16];
        assignment[0] = effect_index as u16;
        let mut context = effect_index;
        for (k, (name, values)) in self.config.states.iter().zip(&self.vocabulary).enumerate() {
            let value = match observation.states.get(name) {
                Some(v) => v.as_str(),
                None if name == GRIPPER_STATE => gripper_value(observation.openness),
                None => return Err(Stall::MissingState { state: name.clone() }),
            };
            let Some(index) = values.iter().position(|v| v == value) else {
                return Err(Stall::UnseenState { state: name.clone(), value: value.to_owned() });
            };
            assignment[FIRST_STATE + k] = index as u16;
            context = context * values.len() + index;
        }
        if !self.contexts.get(context).copied().unwrap_or(false) {
            return Err(self.no_data(effect, observation));
        }
        Ok((assignment, effect_index))
    }

    #[inline]
    fn infer(
        &self,
        network: &Network,
        delta: &Vector3<f64>,
        assignment: &mut [u16; 16],
        n: usize,
        switched: bool,
        fallback_rule: Fallback,
    ) -> Option<Movement> {
        let relation = network.relation(delta);
        assignment[1..4].copy_from_slice(&relation);
        let mut values = [0u16; 4];
        let mut fallback: Option<u16> = None;
        for (child, value) in values.iter_mut().enumerate() {
            let lookup = match fallback_rule {
                Fallback::Paper => network.lookup_paper(child, &assignment[..n]),
                Fallback::Default | Fallback::None => network.lookup(child, &assignment[..n]),
            };
            match lookup {
                Lookup::Exact(v) => *value = v,
                Lookup::Pooled(..) if fallback_rule == Fallback::None => return None,
                Lookup::Pooled(v, r) => {
                    *value = v;
                    fallback = Some(fallback.map_or(r, |f| f.max(r)));
                }
                Lookup::Unseen => return None,
            }
        }
        let bins = [values[0], values[1], values[2]];
        Some(Movement {
            displacement: network.bins.decode_movement(bins),
            openness: if values[3] == 1 { 100.0 } else { 0.0 },
            network: network.kind,
            fallback,
            switched,
            bins,
            clamped: false,
            seen: false,
        })
    }

    fn no_data(&self, effect: &str, observation: &SkillInput) -> Stall {
        let states = self
            .config
            .states
            .iter()
            .map(|name| {
                let value = observation
                    .states
                    .get(name)
                    .cloned()
                    .unwrap_or_else(|| gripper_value(observation.openness).to_owned());
                (name.clone(), value)
            })
            .collect();
        Stall::NoDataForStates { effect: effect.to_owned(), states }
    }
}

pub(crate) fn end_relations(effects: &[String], demos: &[DemoSummary]) -> Vec<Vector3<f64>> {
    effects
        .iter()
        .map(|effect| {
            let ends: Vec<Vector3<f64>> = demos
                .iter()
                .filter(|d| d.effect == *effect)
                .map(DemoSummary::end_relation)
                .collect();
            ends.iter().sum::<Vector3<f64>>() / ends.len().max(1) as f64
        })
        .collect()
}

fn summarise(
    demo: &Demonstration,
    sha256: String,
    reference: &str,
    states: &[String],
) -> DemoSummary {
    let n = demo.samples.len();
    let keep = n.min(200);
    let relation_path = (0..keep)
        .map(|k| {
            let index = if keep > 1 { k * (n - 1) / (keep - 1) } else { 0 };
            let s = &demo.samples[index];
            s.end_effector - s.objects.get(reference).copied().unwrap_or_else(Vector3::zeros)
        })
        .collect();
    let path = demo.end_effector_path();
    DemoSummary {
        sha256,
        effect: demo.effect.clone(),
        origin: demo.origin().to_owned(),
        relation_path,
        path_length: path.windows(2).map(|w| (w[1] - w[0]).norm()).sum(),
        start_states: states
            .iter()
            .filter_map(|name| demo.samples[0].states.get(name).map(|v| (name.clone(), v.clone())))
            .collect(),
        start_openness: demo.samples[0].openness,
        events: demo_events(demo, reference, states),
    }
}

/// The variables of a network with these bins, effects and states.
pub(crate) fn variables(
    bins: &Bins,
    effects: &[String],
    states: &[String],
    vocabulary: &[Vec<String>],
) -> (Vec<Variable>, [Variable; 4]) {
    let mut parents = vec![
        Variable { name: "effect".to_owned(), values: effects.to_vec() },
        Variable::numbered("distance", "d", bins.distance_count),
        Variable::numbered("orientation", "o", bins.orientation_count),
        Variable::numbered("inclination", "i", bins.inclination_count),
    ];
    for (name, values) in states.iter().zip(vocabulary) {
        parents.push(Variable { name: name.clone(), values: values.clone() });
    }
    let children = [
        Variable::numbered(CHILD_NAMES[0], "d", bins.move_distance_count),
        Variable::numbered(CHILD_NAMES[1], "o", bins.orientation_count),
        Variable::numbered(CHILD_NAMES[2], "i", bins.inclination_count),
        Variable { name: CHILD_NAMES[3].to_owned(), values: vec!["closed".into(), "open".into()] },
    ];
    (parents, children)
}

fn network(
    kind: NetworkKind,
    bins: Bins,
    blocks: Blocks,
    effects: &[String],
    states: &[String],
    vocabulary: &[Vec<String>],
    config: &SkillConfig,
) -> Network {
    let (parents, children) = variables(&bins, effects, states, vocabulary);
    let cards: Vec<usize> = parents.iter().map(Variable::card).collect();
    let child_cards: [usize; 4] = std::array::from_fn(|c| children[c].card());
    let sets = structure::parent_sets(&blocks, &cards, child_cards, config.structure, config.score);
    let cpds = std::array::from_fn(|c| {
        let mut cpd = Cpd::new(sets[c].clone(), &cards, child_cards[c]);
        cpd.count(&blocks, c);
        cpd
    });
    let mut network = Network { kind, bins, parents, children, cpds, blocks: blocks.len() };
    network.prepare(config.neighbours, config.clear_margin, config.prior);
    network
}
