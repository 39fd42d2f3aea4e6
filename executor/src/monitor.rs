//! The planner's view of observed facts: grounding them into a state, checking a plan step's
//! preconditions and effects, simulating the rest of a plan, and planning from them.

use std::collections::BTreeSet;
use std::time::Duration;

use planner::{
    Domain, Plan, Problem, Task,
    ast::{Atom, Condition, Term},
    limits::Limits,
    plan::SearchOutcome,
    search::SearchConfig,
    task::{GroundAtom, State},
};

use crate::facts::{Fact, FactSet, format_facts};

/// Why the monitor has no answer for the observed facts.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MonitorError {
    /// The domain and problem could not be grounded again from the observed facts.
    #[error("grounding the observed facts failed")]
    Ground(#[source] Box<planner::Error>),
    /// The observed facts are not a state of the grounded task.
    #[error("the observed facts are not a state of the task: {0:?}")]
    State(planner::task::StateMismatch),
    /// The search ended without a plan (unsolvable, incomplete, out of time or memory).
    #[error("no plan from the observed facts ({})", .0.name())]
    NoPlan(SearchOutcome),
    /// A step's preconditions do not hold in the observed facts.
    #[error("{}", not_applicable(.step, .failing))]
    NotApplicable {
        /// The step.
        step: Step,
        /// The failing literals, `(not …)` for a negative one; empty when only static
        /// preconditions fail.
        failing: Vec<String>,
        /// Whether the step's static preconditions fail (no operator of that name and
        /// arguments in the task).
        statics: bool,
    },
    /// A step that names no action of the domain, with another number of arguments than the
    /// action's, or an object the problem does not have.
    #[error("{step} is no step of this task: {why}")]
    UnknownStep {
        /// The step.
        step: Step,
        /// What it names that the domain or problem does not have.
        why: String,
    },
    /// Simulating the rest of the plan ends in a state without the goal.
    #[error("the rest of the plan would not reach the goal from {}", format_facts(.facts))]
    GoalNotReached {
        /// The facts the rest of the plan ends in.
        facts: FactSet,
    },
}

fn not_applicable(step: &Step, failing: &[String]) -> String {
    if failing.is_empty() {
        format!("{step} is not applicable: its static preconditions do not hold")
    } else {
        format!("precondition of {step} does not hold: {}", failing.join(" "))
    }
}

/// One plan step as the executor carries it: the planner's ground action by name, which stays
/// valid when the monitor grounds the task again (operator ids do not).
pub type Step = planner::ground_action::GroundAction;

/// What a step changes when applied in a given state.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub(crate) struct Effects {
    pub add: Vec<Fact>,
    pub del: Vec<Fact>,
}

impl Effects {
    /// Whether every effect is observed.
    pub(crate) fn hold_in(&self, facts: &FactSet) -> bool {
        self.add.iter().all(|f| facts.contains(f)) && !self.del.iter().any(|f| facts.contains(f))
    }

    /// `facts` with the effects applied.
    pub(crate) fn applied_to(&self, facts: &FactSet) -> FactSet {
        let mut out = facts.clone();
        for f in &self.del {
            out.remove(f);
        }
        out.extend(self.add.iter().cloned());
        out
    }

    /// The effects not yet observed, for messages.
    pub(crate) fn missing(&self, facts: &FactSet) -> String {
        let add = self.add.iter().filter(|f| !facts.contains(*f)).map(ToString::to_string);
        let del = self.del.iter().filter(|f| facts.contains(*f)).map(|f| format!("(not {f})"));
        add.chain(del).collect::<Vec<_>>().join(" ")
    }
}

/// A step the executor will not take again in one state: its skill found no data for the
/// high-level states of that state (a grasp of a still-cold croissant out of the pan), and the
/// same state would give the same answer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Ban {
    pub step: Step,
    pub facts: FactSet,
    /// The step cannot be done in these facts whatever the skill knows (its object is beyond the
    /// arm's reach): a replan never falls back to it.
    pub hard: bool,
}

/// Grounds observed facts: keeps a task whose static atoms match them, grounding again (from the
/// observed facts) when the world changed something the domain treats as static (a pan moved to
/// another stove).
#[derive(Debug, Clone)]
pub(crate) struct Monitor {
    domain: Domain,
    problem: Problem,
    task: Task,
    search: SearchConfig,
    timeout: Duration,
}

impl Monitor {
    pub(crate) fn new(domain: Domain, problem: Problem, task: Task, search: SearchConfig) -> Self {
        Self { domain, problem, task, search, timeout: Duration::from_secs(20) }
    }

    /// A task whose statics are those of `facts`, and the state of `facts` in it.
    fn ground(&self, facts: &FactSet) -> Result<(std::borrow::Cow<'_, Task>, State), MonitorError> {
        let statics_match = {
            let observed: BTreeSet<&GroundAtom> =
                facts.iter().filter(|a| self.task.fact_of(a).is_none()).collect();
            observed.len() == self.task.static_atoms().len()
                && observed.iter().all(|a| self.task.static_atoms().contains(*a))
        };
        if statics_match {
            let mut state = State::empty(self.task.num_facts());
            for a in facts {
                if let Some(f) = self.task.fact_of(a) {
                    state.set(f, true);
                }
            }
            return Ok((std::borrow::Cow::Borrowed(&self.task), state));
        }
        let atoms: Vec<GroundAtom> = facts.iter().cloned().collect();
        let (task, _) = planner::ground::ground_with_init(&self.domain, &self.problem, &atoms)
            .map_err(|e| MonitorError::Ground(Box::new(e)))?;
        let state = task.initial_state().clone();
        Ok((std::borrow::Cow::Owned(task), state))
    }

    /// Whether the goal holds in the observed facts.
    pub(crate) fn goal_holds(&self, facts: &FactSet) -> bool {
        self.ground(facts).is_ok_and(|(task, state)| task.is_goal(&state))
    }

    /// The step's effects if it is applicable in `facts`, else why not (the failing literals).
    pub(crate) fn check_step(&self, facts: &FactSet, step: &Step) -> Result<Effects, MonitorError> {
        let (task, state) = self.ground(facts)?;
        match task.find_applicable(&state, &step.name, &step.args) {
            Some(op) => {
                let atoms = task.step_atoms(&state, op);
                Ok(Effects { add: atoms.add, del: atoms.del })
            }
            None => Err(match task.find_operator(&step.name, &step.args) {
                Some(op) => {
                    let atoms = task.step_atoms(&state, op);
                    let missing = atoms
                        .pre_pos
                        .iter()
                        .filter(|a| task.fact_of(a).is_none_or(|f| !state.contains(f)))
                        .map(ToString::to_string);
                    let present = atoms
                        .pre_neg
                        .iter()
                        .filter(|a| task.fact_of(a).is_some_and(|f| state.contains(f)))
                        .map(|a| format!("(not {a})"));
                    MonitorError::NotApplicable {
                        step: step.clone(),
                        failing: missing.chain(present).collect(),
                        statics: false,
                    }
                }
                None => match self.unknown_in(step) {
                    Some(why) => MonitorError::UnknownStep { step: step.clone(), why },
                    None => MonitorError::NotApplicable {
                        step: step.clone(),
                        failing: Vec::new(),
                        statics: true,
                    },
                },
            }),
        }
    }

    /// What `step` names that the domain or problem does not have, if anything: without an
    /// operator in the task, that, not its static preconditions, is what the user needs to hear.
    fn unknown_in(&self, step: &Step) -> Option<String> {
        let Some(action) =
            self.domain.actions.iter().find(|a| a.name.eq_ignore_ascii_case(&step.name))
        else {
            return Some(format!("the domain has no action `{}`", step.name));
        };
        if action.parameters.len() != step.args.len() {
            let n = action.parameters.len();
            let plural = if n == 1 { "" } else { "s" };
            return Some(format!(
                "`{}` takes {n} argument{plural}, not {}",
                step.name,
                step.args.len()
            ));
        }
        let known = |arg: &String| {
            self.problem
                .objects
                .iter()
                .chain(&self.domain.constants)
                .any(|o| o.name.eq_ignore_ascii_case(arg))
        };
        step.args
            .iter()
            .find(|arg| !known(arg))
            .map(|arg| format!("`{arg}` is no object of the problem"))
    }

    /// Simulates `rest` from `facts`; `Err` says which step would fail (or that the goal would
    /// not hold at the end, when `goal` is set).
    pub(crate) fn check_rest(
        &self,
        facts: &FactSet,
        rest: &[Step],
        goal: bool,
    ) -> Result<(), MonitorError> {
        let mut facts = facts.clone();
        for step in rest {
            let effects = self.check_step(&facts, step)?;
            facts = effects.applied_to(&facts);
        }
        if goal && !self.goal_holds(&facts) {
            return Err(MonitorError::GoalNotReached { facts });
        }
        Ok(())
    }

    /// A plan from the observed facts to the goal in which no banned step is taken in the state
    /// it was banned in; `Err` when there is none (then plan without the bans, if any are left
    /// worth trying).
    ///
    /// The bans become preconditions: each banned action schema gets
    /// `(not (and (= ?p arg) … <the banned state's fluent atoms, true or negated>))`, and the
    /// problem is grounded again from the observed facts.
    pub(crate) fn plan_avoiding(
        &self,
        facts: &FactSet,
        bans: &[Ban],
    ) -> Result<Plan, MonitorError> {
        if bans.is_empty() {
            return self.plan(facts);
        }
        let mut domain = self.domain.clone();
        for ban in bans {
            let Some(action) = domain.actions.iter_mut().find(|a| a.name == ban.step.name) else {
                continue;
            };
            let mut parts: Vec<Condition> = action
                .parameters
                .iter()
                .zip(&ban.step.args)
                .map(|(p, arg)| Condition::Equals {
                    left: Term::Variable(p.name.clone()),
                    right: Term::Constant(arg.clone()),
                    span: Default::default(),
                })
                .collect();
            for fluent in self.task.atoms() {
                let atom = Condition::Atom(Atom::new(
                    fluent.predicate.clone(),
                    fluent.args.iter().map(|a| Term::Constant(a.clone())).collect(),
                ));
                parts.push(if ban.facts.contains(fluent) {
                    atom
                } else {
                    Condition::Not(Box::new(atom))
                });
            }
            let banned = Condition::Not(Box::new(Condition::And(parts)));
            let original = std::mem::replace(&mut action.precondition, Condition::True);
            action.precondition = match original {
                Condition::True => Condition::And(vec![banned]),
                other => Condition::And(vec![other, banned]),
            };
        }
        let atoms: Vec<GroundAtom> = facts.iter().cloned().collect();
        let (task, _) = planner::ground::ground_with_init(&domain, &self.problem, &atoms)
            .map_err(|e| MonitorError::Ground(Box::new(e)))?;
        self.search(&task)
    }

    /// A plan from the observed facts to the goal.
    pub(crate) fn plan(&self, facts: &FactSet) -> Result<Plan, MonitorError> {
        let (task, _) = self.ground(facts)?;
        let task = match task {
            std::borrow::Cow::Borrowed(t) => {
                let atoms: Vec<GroundAtom> = facts.iter().cloned().collect();
                t.with_initial_atoms(&atoms).map_err(MonitorError::State)?
            }
            std::borrow::Cow::Owned(t) => t,
        };
        self.search(&task)
    }

    fn search(&self, task: &Task) -> Result<Plan, MonitorError> {
        let limits = Limits::new().with_timeout(self.timeout);
        let result = planner::search::search(task, &self.search, &limits);
        match result.outcome {
            SearchOutcome::Solved(plan) => Ok(plan),
            other => Err(MonitorError::NoPlan(other)),
        }
    }

    /// What `steps` cost in the problem's task, or `None` when one of them is no action of it
    /// (a forced plan is checked as it runs, not trusted).
    pub(crate) fn cost_of(&self, steps: &[Step]) -> Option<u64> {
        steps
            .iter()
            .map(|s| {
                self.task.find_operator(&s.name, &s.args).map(|op| self.task.operator(op).cost)
            })
            .sum()
    }

    /// Whether the problem's actions all cost one.
    pub(crate) fn is_unit_cost(&self) -> bool {
        self.task.is_unit_cost()
    }
}
