//! Pins the grounded task of every committed PDDL problem (and of the ADL cases below) to a
//! digest of its facts, operators, initial state and goal, in their order: a refactoring of the
//! grounder must give byte-identical tasks, since fact and operator ids decide the search's tie
//! breaking and so the plans the README reports.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use planner::{Task, error::Source, ground::ground, parse::parse_pddl};

/// FNV-1a, 64 bits: stable across Rust versions, unlike `DefaultHasher`.
fn fnv1a(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}

/// The task as text: every fact, operator (name, args, literals, effects, cost), the initial
/// facts, the goal, the goal operators and the static atoms, each in the task's own order.
fn listing(task: &Task) -> String {
    let mut out = String::new();
    for (i, atom) in task.atoms().iter().enumerate() {
        let _ = writeln!(out, "fact {i} {atom}");
    }
    for op in task.operators() {
        let _ = writeln!(
            out,
            "op {} pre {:?} {:?} add {:?} del {:?} cost {}",
            op.label(),
            op.pre.pos,
            op.pre.neg,
            op.add,
            op.del,
            op.cost
        );
        for c in &op.conditional {
            let _ = writeln!(
                out,
                "  when {:?} {:?} add {:?} del {:?}",
                c.condition.pos, c.condition.neg, c.add, c.del
            );
        }
    }
    let init: Vec<_> = task.initial_state().facts().collect();
    let _ = writeln!(out, "init {init:?}");
    let _ = writeln!(out, "goal {:?} {:?}", task.goal().pos, task.goal().neg);
    let _ = writeln!(out, "goal ops {:?}", task.goal_operators());
    let _ = writeln!(out, "unit {} unreachable {}", task.is_unit_cost(), task.goal_unreachable());
    for atom in task.static_atoms() {
        let _ = writeln!(out, "static {atom}");
    }
    out
}

fn digest_of_files(domain: &Path, problem: &Path) -> u64 {
    let (d, p) = planner::load(problem, Some(domain)).expect("loads");
    let (task, _) = ground(&d, &p).expect("grounds");
    fnv1a(&listing(&task))
}

fn domains_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../domains")
}

#[test]
fn committed_problems_ground_to_the_pinned_tasks() {
    let expected: &[(&str, &str, u64)] = &[
        ("blocksworld", "p01.pddl", 0x586fa083e08ac588),
        ("blocksworld", "p02.pddl", 0xbcde0072b3b617a1),
        ("blocksworld", "p03.pddl", 0xea987047733a692a),
        ("blocksworld", "p04.pddl", 0xd35eacece6002cfe),
        ("blocksworld", "p05.pddl", 0x75a85f7941e3b9e0),
        ("briefcase", "p01.pddl", 0xc2fe54c4458cbd35),
        ("briefcase", "p02.pddl", 0x08ec84f4d07f5caa),
        ("briefcase", "p03.pddl", 0x020341fd62a639a4),
        ("briefcase", "p04.pddl", 0x50084e7d48963a27),
        ("briefcase", "p05.pddl", 0xc96467c1ade7c347),
        ("gripper", "p01.pddl", 0x1f4f5c1cdfceaba0),
        ("gripper", "p02.pddl", 0x8d560e778c252f4a),
        ("gripper", "p03.pddl", 0xb18ea569a12875fd),
        ("gripper", "p04.pddl", 0x62f6c4ba30842861),
        ("gripper", "p05.pddl", 0xbb16463d17a1afca),
        ("logistics", "p01.pddl", 0x35e23b00c89ee003),
        ("logistics", "p02.pddl", 0x0c78a9307b27f17f),
        ("logistics", "p03.pddl", 0xf7c72a1b81f4379a),
        ("logistics", "p04.pddl", 0x0ab0bfbaa6f99a3a),
        ("logistics", "p05.pddl", 0xba5fa322089c2a80),
        ("transport", "p01.pddl", 0x0acc0d0846442d96),
        ("transport", "p02.pddl", 0x5a802a5d90f502ad),
        ("transport", "p03.pddl", 0x93a089742e64a935),
        ("transport", "p04.pddl", 0xae7696f9cb952a83),
        ("transport", "p05.pddl", 0x56823c221b377d6b),
        ("kitchen", "cold_to_pan.pddl", 0x2ccdffdf29ded2e5),
        ("kitchen", "croissant_in_pan.pddl", 0xa820e3e75dceb90a),
        ("kitchen", "heat_croissant.pddl", 0x1aafaa991457753d),
        ("kitchen", "stove_on.pddl", 0xa56ecb974c17673e),
        ("maze", "maze1.pddl", 0xa2ac9d06eac0afbd),
        ("maze", "maze2.pddl", 0x157acd1d8d44060a),
    ];
    let mut got = Vec::new();
    for (dir, problem, _) in expected {
        let d = domains_dir().join(dir);
        got.push((*dir, *problem, digest_of_files(&d.join("domain.pddl"), &d.join(problem))));
    }
    let listing: String =
        got.iter().map(|(d, p, h)| format!("        (\"{d}\", \"{p}\", {h:#018x}),\n")).collect();
    for ((dir, problem, want), (_, _, have)) in expected.iter().zip(&got) {
        assert_eq!(want, have, "{dir}/{problem} grounds differently; all digests:\n{listing}");
    }
}

/// ADL constructs in one domain: disjunctive and existential preconditions, universal and
/// conditional effects, equality, constants, and a goal compiled into the goal action.
const ADL_DOMAIN: &str = "
(define (domain lights)
  (:requirements :adl :action-costs)
  (:types room lamp)
  (:constants hall - room)
  (:predicates (connected ?a ?b - room) (at ?r - room) (in ?l - lamp ?r - room) (on ?l - lamp)
               (bright ?r - room) (visited ?r - room) (broken ?l - lamp))
  (:functions (total-cost) - number (effort ?r - room) - number)
  (:action walk
    :parameters (?from ?to - room)
    :precondition (and (at ?from) (not (= ?from ?to))
                       (or (connected ?from ?to) (= ?from hall)))
    :effect (and (not (at ?from)) (at ?to) (visited ?to) (increase (total-cost) (effort ?to))))
  (:action switch-all
    :parameters (?r - room)
    :precondition (and (at ?r) (exists (?l - lamp) (in ?l ?r)))
    :effect (and (forall (?l - lamp) (when (and (in ?l ?r) (not (broken ?l))) (on ?l)))
                 (increase (total-cost) 2)))
  (:action break
    :parameters (?l - lamp ?r - room)
    :precondition (and (at ?r) (in ?l ?r) (on ?l))
    :effect (and (broken ?l) (not (on ?l)) (increase (total-cost) 1)))
  (:action declare-bright
    :parameters (?r - room)
    :precondition (forall (?l - lamp) (imply (in ?l ?r) (on ?l)))
    :effect (and (bright ?r) (increase (total-cost) 1))))";

const ADL_PROBLEM: &str = "
(define (problem p) (:domain lights)
  (:objects a b c - room l1 l2 l3 - lamp)
  (:init (at hall) (connected a b) (connected b a) (connected b c) (connected c b)
         (in l1 b) (in l2 b) (in l3 c) (= (total-cost) 0)
         (= (effort hall) 1) (= (effort a) 2) (= (effort b) 3) (= (effort c) 4))
  (:goal (and (or (bright b) (exists (?r - room) (and (visited ?r) (not (= ?r a)))))
              (forall (?l - lamp) (imply (in ?l c) (on ?l)))))
  (:metric minimize (total-cost)))";

#[test]
fn adl_task_grounds_to_the_pinned_task() {
    let d = parse_pddl(&Source::new("d.pddl", ADL_DOMAIN)).expect("parses").domain.expect("domain");
    let p =
        parse_pddl(&Source::new("p.pddl", ADL_PROBLEM)).expect("parses").problem.expect("problem");
    let (task, _) = ground(&d, &p).expect("grounds");
    let text = listing(&task);
    assert_eq!(fnv1a(&text), 0xb876_c7a6_02ff_8281, "{text}");
}
