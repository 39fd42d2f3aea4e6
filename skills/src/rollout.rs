//! A closed-loop rollout of a skill over a free-space point model (no simulator): the end-effector
//! moves by exactly the inferred displacement, the reference object stays where it is unless a
//! perturbation moves it. For tests and `planner skill eval`.

use std::collections::BTreeMap;

use nalgebra::Vector3;

use crate::{Error, Movement, Observation, Skill, Stall};

/// A perturbation applied before the move of step `at` (0-based).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Perturbation {
    /// The reference object is displaced by this vector.
    MoveReference { at: usize, by: Vector3<f64> },
    /// The end-effector is displaced by this vector.
    DisplaceEndEffector { at: usize, by: Vector3<f64> },
    /// The end-effector ignores the inferred moves for `steps` steps.
    Hold { at: usize, steps: usize },
}

/// Parameters of a rollout.
#[derive(Debug, Clone, PartialEq)]
pub struct RolloutConfig {
    /// The rollout succeeds when ‖Δ − Δ_end‖ is at most this, metres (0.01).
    pub tolerance: f64,
    /// The most inferred moves (60).
    pub max_moves: usize,
    /// The high-level states observed at every step.
    pub states: BTreeMap<String, String>,
    /// The gripper openness at the start (100, open).
    pub openness: f64,
    /// Perturbations, applied in order.
    pub perturbations: Vec<Perturbation>,
}

impl Default for RolloutConfig {
    fn default() -> Self {
        Self {
            tolerance: 0.01,
            max_moves: 60,
            states: BTreeMap::new(),
            openness: 100.0,
            perturbations: Vec::new(),
        }
    }
}

/// How a rollout ended.
#[derive(Debug, Clone, PartialEq)]
pub enum RolloutEnd {
    /// The relation reached the demonstrated end within the tolerance.
    Reached,
    /// The move limit was hit first.
    MoveLimit,
    /// The skill stalled.
    Stalled(Stall),
}

/// The record of a rollout.
#[derive(Debug, Clone, PartialEq)]
pub struct RolloutReport {
    /// End-effector positions, from the start (one more than the steps taken).
    pub path: Vec<Vector3<f64>>,
    /// The reference object's position at each entry of `path`.
    pub reference: Vec<Vector3<f64>>,
    /// The inferred moves.
    pub moves: Vec<Movement>,
    /// How it ended.
    pub end: RolloutEnd,
    /// ‖Δ − Δ_end‖ at the end, metres.
    pub final_error: f64,
    /// The demonstrated final relation Δ_end.
    pub target: Vector3<f64>,
}

impl RolloutReport {
    /// Whether the rollout reached the demonstrated end.
    pub fn succeeded(&self) -> bool {
        self.end == RolloutEnd::Reached
    }

    /// The end-effector path length, metres.
    pub fn path_length(&self) -> f64 {
        self.path.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
    }

    /// The relation Δ = end-effector − reference along the path.
    pub fn relation_path(&self) -> Vec<Vector3<f64>> {
        self.path.iter().zip(&self.reference).map(|(p, r)| p - r).collect()
    }

    /// Moves answered with the neighbour fallback.
    pub fn fallback_moves(&self) -> usize {
        self.moves.iter().filter(|m| m.fallback.is_some() || m.switched).count()
    }
}

/// Runs `skill` for `effect` from the end-effector at `start` with the reference object at
/// `reference`, until the relation reaches the demonstrated end, the move limit, or a stall.
///
/// # Errors
/// The skill has no demonstration of `effect`, or the tolerance is not a finite number > 0.
pub fn rollout(
    skill: &Skill,
    start: Vector3<f64>,
    reference: Vector3<f64>,
    effect: &str,
    config: &RolloutConfig,
) -> Result<RolloutReport, Error> {
    if !(config.tolerance > 0.0 && config.tolerance.is_finite()) {
        return Err(Error::Config {
            reason: format!("rollout tolerance {}, expected a length > 0", config.tolerance),
        });
    }
    let Some(target) = skill.end_relation(effect) else {
        return Err(Error::Config {
            reason: format!("the skill has no demonstration of `{effect}`"),
        });
    };
    let mut observation = Observation {
        end_effector: start,
        reference,
        openness: config.openness,
        states: config.states.clone(),
    };
    let mut path = vec![start];
    let mut references = vec![reference];
    let mut moves = Vec::new();
    let mut held = 0usize;
    let error = |o: &Observation| (o.end_effector - o.reference - target).norm();
    let end = loop {
        if error(&observation) <= config.tolerance {
            break RolloutEnd::Reached;
        }
        let step = moves.len();
        if step >= config.max_moves {
            break RolloutEnd::MoveLimit;
        }
        for p in &config.perturbations {
            match *p {
                Perturbation::MoveReference { at, by } if at == step => observation.reference += by,
                Perturbation::DisplaceEndEffector { at, by } if at == step => {
                    observation.end_effector += by;
                }
                Perturbation::Hold { at, steps } if at == step => held = steps,
                _ => {}
            }
        }
        match skill.next_movement(&observation, effect) {
            Ok(m) => {
                if held > 0 {
                    held -= 1;
                } else {
                    observation.end_effector += m.displacement;
                }
                observation.openness = m.openness;
                moves.push(m);
            }
            Err(stall) => break RolloutEnd::Stalled(stall),
        }
        path.push(observation.end_effector);
        references.push(observation.reference);
    };
    let final_error = error(&observation);
    Ok(RolloutReport { path, reference: references, moves, end, final_error, target })
}
