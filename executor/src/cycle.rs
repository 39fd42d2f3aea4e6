//! One perception-action cycle: observe the world, abstract it into facts, value the skill's
//! high-level states, infer the movement (with the rim guard under it) and step the world.
//!
//! [`infer`] is the inference half the run loop and [`ActionCycle`] share; [`ActionCycle`] runs
//! the whole cycle by hand, for benchmarks and custom loops, without the run's bookkeeping
//! (progress and time-outs, gripper completion, rest-of-plan checks, observers).

use std::collections::BTreeMap;

use nalgebra::Vector3;
use sim::{Command, World};
use skills::{Movement, Skill, Stall};

use crate::binding::{Binding, BindingKind};
use crate::error::{Error, Result};
use crate::executor::Executor;
use crate::facts::FactSet;
use crate::monitor::Step;
use crate::snapshot::Snapshot;
use crate::world_view::WorldView;

/// A movement as the executor commands it.
#[derive(Debug, Clone)]
pub(crate) struct Inferred {
    pub movement: Movement,
    /// The displacement to command: the skill's, or the rim guard's replacement.
    pub displacement: Vector3<f64>,
    pub guarded: bool,
}

/// What one inference reads besides the skill and its binding.
pub(crate) struct InferInput<'a> {
    pub args: &'a [String],
    pub effect: &'a str,
    pub reference: Vector3<f64>,
    pub facts: &'a FactSet,
    pub snapshot: &'a Snapshot,
    pub robot: &'a sim::Robot,
    pub time_step: f64,
}

/// The skill's next movement for the observed world; `states` is a reused buffer.
pub(crate) fn infer(
    skill: &Skill,
    binding: &Binding,
    input: &InferInput<'_>,
    states: &mut BTreeMap<String, String>,
) -> std::result::Result<Inferred, Stall> {
    let snapshot = input.snapshot;
    binding.states_into(input.args, input.facts, snapshot, states);
    let observation = skills::Observation {
        end_effector: snapshot.end_effector,
        reference: input.reference,
        openness: snapshot.openness,
        states: std::mem::take(states),
    };
    let answer = skill.next_movement(&observation, input.effect);
    *states = observation.states;
    let movement = answer?;
    let max_step = input.robot.speed_limit * input.time_step;
    let guarded = crate::guard::keep_clear_of_rims(
        snapshot,
        input.robot.radius,
        max_step,
        input.reference,
        movement.displacement,
    );
    Ok(Inferred {
        displacement: guarded.unwrap_or(movement.displacement),
        guarded: guarded.is_some(),
        movement,
    })
}

/// The perception-action cycle of one plan step, stepped by hand ([`Executor::action_cycle`]).
#[derive(Debug, Clone)]
pub struct ActionCycle<'a> {
    exec: &'a Executor,
    binding: &'a Binding,
    skill: &'a Skill,
    step: Step,
    reference: String,
    effect: String,
    world: World,
    view: WorldView,
    bits: Vec<bool>,
    facts: FactSet,
    states: BTreeMap<String, String>,
}

impl Executor {
    /// The cycle of plan step `step` (`(grasp croissant dish)`) in a fresh world built from the
    /// scene (`seed` seeds its sensor noise). The step must be bound to a skill and applicable
    /// in the observed facts.
    pub fn action_cycle(&self, step: &str, seed: u64) -> Result<ActionCycle<'_>> {
        let parsed = Step::parse(step)
            .ok_or_else(|| Error::step(step, "not a plan step `(action arg …)`"))?;
        let binding = self
            .bindings
            .get(&parsed.name)
            .ok_or_else(|| Error::step(&parsed, "names no bound action"))?;
        let BindingKind::Skill { skill, .. } = &binding.kind else {
            return Err(Error::step(&parsed, "is a `wait` action: no skill moves"));
        };
        // Every skill a binding names is loaded with the executor.
        let skill = self
            .skills
            .get(skill)
            .ok_or_else(|| Error::step(&parsed, format!("its skill `{skill}` is not loaded")))?;
        let (Some(reference), Some(effect)) =
            (binding.reference(&parsed.args).map(str::to_string), binding.effect(&parsed.args))
        else {
            return Err(Error::step(&parsed, "lacks its reference argument"));
        };
        let mut world = World::new(&self.scene, seed);
        let view = WorldView::new(&mut world);
        if view.snapshot().object(&reference).is_none() {
            return Err(Error::step(
                &parsed,
                format!("the reference object `{reference}` is not in the scene"),
            ));
        }
        let mut bits = Vec::new();
        self.perception.evaluate(view.snapshot(), &mut bits);
        let facts = self.perception.facts_of(&bits);
        self.monitor.check_step(&facts, &parsed)?;
        world.set_phase(Some(&parsed.name));
        Ok(ActionCycle {
            exec: self,
            binding,
            skill,
            step: parsed,
            reference,
            effect,
            world,
            view,
            bits,
            facts,
            states: BTreeMap::new(),
        })
    }
}

impl ActionCycle<'_> {
    /// One cycle: observe (fresh sensor noise), abstract into facts, value the high-level
    /// states, infer the movement and step the world with it. Returns the commanded
    /// displacement, or why the skill inferred none (the world is not stepped then).
    pub fn cycle(&mut self) -> std::result::Result<Vector3<f64>, Stall> {
        let snapshot = self.view.refresh(&mut self.world);
        if self.exec.perception.evaluate(snapshot, &mut self.bits) {
            self.facts = self.exec.perception.facts_of(&self.bits);
        }
        let reference = snapshot.object(&self.reference).map_or(Vector3::zeros(), |o| o.position);
        let input = InferInput {
            args: &self.step.args,
            effect: &self.effect,
            reference,
            facts: &self.facts,
            snapshot,
            robot: self.exec.scene.robot(),
            time_step: self.world.time_step(),
        };
        let inferred = infer(self.skill, self.binding, &input, &mut self.states)?;
        self.world.step(&Command::new(inferred.displacement, inferred.movement.openness));
        Ok(inferred.displacement)
    }

    /// The facts observed at the last cycle.
    pub fn facts(&self) -> &FactSet {
        &self.facts
    }

    /// Simulated seconds since the world was built.
    pub fn time(&self) -> f64 {
        self.world.time()
    }
}
