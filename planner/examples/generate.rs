//! Instance generator for the classic domains under `domains/`.
//!
//! ```text
//! cargo run -p planner --example generate -- <domain> <size> [--count K] [--seed S] -o DIR
//! ```
//!
//! Writes `DIR/domain.pddl` and `K` problems `DIR/p01.pddl ...` of growing size, the last of size
//! `size` (blocks, balls, packages, portables, grid side, passengers or children), sizes spread
//! evenly from `size / K`. Domains: blocksworld, gripper, logistics, transport (action costs),
//! briefcase (ADL), visitall (grid tour), elevators (action costs), childsnack (tight
//! resources). Same seed, same files, byte for byte.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const DOMAINS: [(&str, &str); 8] = [
    ("blocksworld", include_str!("../../domains/blocksworld/domain.pddl")),
    ("gripper", include_str!("../../domains/gripper/domain.pddl")),
    ("logistics", include_str!("../../domains/logistics/domain.pddl")),
    ("transport", include_str!("../../domains/transport/domain.pddl")),
    ("briefcase", include_str!("../../domains/briefcase/domain.pddl")),
    ("visitall", include_str!("../../domains/visitall/domain.pddl")),
    ("elevators", include_str!("../../domains/elevators/domain.pddl")),
    ("childsnack", include_str!("../../domains/childsnack/domain.pddl")),
];

const USAGE: &str = "usage: generate <blocksworld|gripper|logistics|transport|briefcase|visitall|elevators|childsnack> <size> [--count K] [--seed S] -o DIR";

struct Args {
    domain: String,
    size: usize,
    count: usize,
    seed: u64,
    out: PathBuf,
}

fn parse_args() -> Result<Args, String> {
    let mut positional = Vec::new();
    let mut count = 1usize;
    let mut seed = 1u64;
    let mut out = None;
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let mut value = |name: &str| it.next().ok_or(format!("{name} needs a value"));
        match a.as_str() {
            "--count" => {
                count = value("--count")?.parse().map_err(|e| format!("--count: {e}"))?;
            }
            "--seed" => seed = value("--seed")?.parse().map_err(|e| format!("--seed: {e}"))?,
            "-o" | "--output" => out = Some(PathBuf::from(value("-o")?)),
            "-h" | "--help" => return Err(String::new()),
            _ if a.starts_with('-') => return Err(format!("unknown flag {a}")),
            _ => positional.push(a),
        }
    }
    let [domain, size] = positional.as_slice() else {
        return Err("expected a domain and a size".to_owned());
    };
    if !DOMAINS.iter().any(|(d, _)| d == domain) {
        return Err(format!("unknown domain {domain}"));
    }
    let size: usize = size.parse().map_err(|e| format!("size: {e}"))?;
    if size == 0 || count == 0 || count > 99 {
        return Err("size must be positive and count in 1..=99".to_owned());
    }
    let out = out.ok_or("-o DIR is required")?;
    Ok(Args { domain: domain.clone(), size, count, seed, out })
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            if !e.is_empty() {
                eprintln!("error: {e}");
            }
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    if let Err(e) = write_all(&args) {
        eprintln!("error: {e}");
        return ExitCode::from(1);
    }
    ExitCode::SUCCESS
}

fn write_all(args: &Args) -> std::io::Result<()> {
    std::fs::create_dir_all(&args.out)?;
    let domain = DOMAINS.iter().find(|(d, _)| *d == args.domain).map(|(_, t)| *t).unwrap_or("");
    std::fs::write(args.out.join("domain.pddl"), domain)?;
    for i in 1..=args.count {
        let size = (args.size * i).div_ceil(args.count).max(1);
        let mut rng =
            ChaCha8Rng::seed_from_u64(args.seed.wrapping_mul(1000).wrapping_add(i as u64));
        let name = format!("p{i:02}");
        let text = match args.domain.as_str() {
            "blocksworld" => blocksworld(&name, size, &mut rng),
            "gripper" => gripper(&name, size),
            "logistics" => logistics(&name, size, &mut rng),
            "transport" => transport(&name, size, &mut rng),
            "visitall" => visitall(&name, size, &mut rng),
            "elevators" => elevators(&name, size, &mut rng),
            "childsnack" => childsnack(&name, size, &mut rng),
            _ => briefcase(&name, size, &mut rng),
        };
        std::fs::write(args.out.join(format!("{name}.pddl")), text)?;
    }
    Ok(())
}

/// Random towers: each block goes on the table or on top of a random tower.
fn towers(n: usize, rng: &mut ChaCha8Rng) -> Vec<Vec<usize>> {
    let mut order: Vec<usize> = (1..=n).collect();
    order.shuffle(rng);
    let mut towers: Vec<Vec<usize>> = Vec::new();
    for b in order {
        if towers.is_empty() || rng.random_bool(0.3) {
            towers.push(vec![b]);
        } else {
            let t = rng.random_range(0..towers.len());
            towers[t].push(b);
        }
    }
    towers
}

fn blocksworld(name: &str, n: usize, rng: &mut ChaCha8Rng) -> String {
    let init = towers(n, rng);
    let goal = towers(n, rng);
    let mut s =
        format!("(define (problem blocksworld-{name})\n  (:domain blocksworld)\n  (:objects");
    for b in 1..=n {
        let _ = write!(s, " b{b}");
    }
    s.push_str(")\n  (:init\n    (handempty)");
    for t in &init {
        let _ = write!(s, "\n    (ontable b{})", t[0]);
        for w in t.windows(2) {
            let _ = write!(s, "\n    (on b{} b{})", w[1], w[0]);
        }
        let _ = write!(s, "\n    (clear b{})", t[t.len() - 1]);
    }
    s.push_str(")\n  (:goal (and");
    for t in &goal {
        for w in t.windows(2) {
            let _ = write!(s, "\n    (on b{} b{})", w[1], w[0]);
        }
        if t.len() == 1 {
            let _ = write!(s, "\n    (ontable b{})", t[0]);
        }
    }
    s.push_str(")))\n");
    s
}

fn gripper(name: &str, n: usize) -> String {
    let mut s = format!(
        "(define (problem gripper-{name})\n  (:domain gripper)\n  (:objects rooma roomb - room left right - gripper"
    );
    for b in 1..=n {
        let _ = write!(s, " ball{b}");
    }
    s.push_str(" - ball)\n  (:init\n    (at-robby rooma) (free left) (free right)");
    for b in 1..=n {
        let _ = write!(s, "\n    (at ball{b} rooma)");
    }
    s.push_str(")\n  (:goal (and");
    for b in 1..=n {
        let _ = write!(s, "\n    (at ball{b} roomb)");
    }
    s.push_str(")))\n");
    s
}

fn logistics(name: &str, n: usize, rng: &mut ChaCha8Rng) -> String {
    let cities = n.div_ceil(3) + 1;
    let per_city = 3; // one airport, two other locations
    let planes = n.div_ceil(8);
    let loc = |c: usize, l: usize| {
        if l == 0 { format!("apt{c}") } else { format!("pos{c}-{l}") }
    };
    let mut s = format!("(define (problem logistics-{name})\n  (:domain logistics)\n  (:objects");
    for c in 1..=cities {
        let _ = write!(s, "\n    city{c} - city apt{c} - airport truck{c} - truck");
        for l in 1..per_city {
            let _ = write!(s, " {} - location", loc(c, l));
        }
    }
    for a in 1..=planes {
        let _ = write!(s, "\n    plane{a} - airplane");
    }
    for p in 1..=n {
        let _ = write!(s, "\n    pkg{p} - package");
    }
    s.push_str(")\n  (:init");
    for c in 1..=cities {
        for l in 0..per_city {
            let _ = write!(s, "\n    (in-city {} city{c})", loc(c, l));
        }
        let _ = write!(s, "\n    (at truck{c} {})", loc(c, rng.random_range(0..per_city)));
    }
    for a in 1..=planes {
        let _ = write!(s, "\n    (at plane{a} apt{})", rng.random_range(1..=cities));
    }
    let mut goals = Vec::new();
    for p in 1..=n {
        let from = (rng.random_range(1..=cities), rng.random_range(0..per_city));
        let mut to = from;
        while to == from {
            to = (rng.random_range(1..=cities), rng.random_range(0..per_city));
        }
        let _ = write!(s, "\n    (at pkg{p} {})", loc(from.0, from.1));
        goals.push(format!("(at pkg{p} {})", loc(to.0, to.1)));
    }
    goal_and_end(&mut s, &goals, false);
    s
}

fn transport(name: &str, n: usize, rng: &mut ChaCha8Rng) -> String {
    let locations = 4 + n;
    let vehicles = 1 + n / 4;
    let max_cap = 4;
    // Random points on a 100 x 100 map; a random spanning tree plus extra roads; road lengths
    // are the rounded distances (at least 1), in both directions.
    let pts: Vec<(f64, f64)> = (0..locations)
        .map(|_| (rng.random_range(0.0..100.0), rng.random_range(0.0..100.0)))
        .collect();
    let mut roads: Vec<(usize, usize)> = Vec::new();
    for i in 1..locations {
        let j = rng.random_range(0..i);
        roads.push((j, i));
    }
    for _ in 0..locations / 2 {
        let a = rng.random_range(0..locations);
        let b = rng.random_range(0..locations);
        if a != b && !roads.contains(&(a.min(b), a.max(b))) {
            roads.push((a.min(b), a.max(b)));
        }
    }
    let len = |a: usize, b: usize| {
        let (dx, dy) = (pts[a].0 - pts[b].0, pts[a].1 - pts[b].1);
        ((dx * dx + dy * dy).sqrt().round() as u64).max(1)
    };
    let mut s = format!("(define (problem transport-{name})\n  (:domain transport)\n  (:objects");
    for l in 0..locations {
        let _ = write!(s, " city-loc-{l}");
    }
    s.push_str(" - location\n   ");
    for v in 1..=vehicles {
        let _ = write!(s, " truck-{v}");
    }
    s.push_str(" - vehicle\n   ");
    for p in 1..=n {
        let _ = write!(s, " package-{p}");
    }
    s.push_str(" - package\n   ");
    for c in 0..=max_cap {
        let _ = write!(s, " capacity-{c}");
    }
    s.push_str(" - capacity-number)\n  (:init\n    (= (total-cost) 0)");
    for c in 0..max_cap {
        let _ = write!(s, "\n    (capacity-predecessor capacity-{c} capacity-{})", c + 1);
    }
    for &(a, b) in &roads {
        let d = len(a, b);
        let _ = write!(
            s,
            "\n    (road city-loc-{a} city-loc-{b}) (road city-loc-{b} city-loc-{a})\n    (= (road-length city-loc-{a} city-loc-{b}) {d}) (= (road-length city-loc-{b} city-loc-{a}) {d})"
        );
    }
    for v in 1..=vehicles {
        let _ = write!(
            s,
            "\n    (at truck-{v} city-loc-{}) (capacity truck-{v} capacity-{})",
            rng.random_range(0..locations),
            rng.random_range(2..=max_cap)
        );
    }
    let mut goals = Vec::new();
    for p in 1..=n {
        let from = rng.random_range(0..locations);
        let mut to = from;
        while to == from {
            to = rng.random_range(0..locations);
        }
        let _ = write!(s, "\n    (at package-{p} city-loc-{from})");
        goals.push(format!("(at package-{p} city-loc-{to})"));
    }
    goal_and_end(&mut s, &goals, true);
    s
}

fn briefcase(name: &str, n: usize, rng: &mut ChaCha8Rng) -> String {
    let locations = 2 + n / 2;
    let mut s = format!("(define (problem briefcase-{name})\n  (:domain briefcase)\n  (:objects");
    for l in 0..locations {
        let _ = write!(s, " place{l}");
    }
    s.push_str(" - location\n   ");
    for i in 1..=n {
        let _ = write!(s, " item{i}");
    }
    s.push_str(" - portable)\n  (:init\n    (is-at place0)");
    let mut goals = Vec::new();
    for i in 1..=n {
        let from = rng.random_range(0..locations);
        let mut to = from;
        while to == from {
            to = rng.random_range(0..locations);
        }
        let _ = write!(s, "\n    (at item{i} place{from})");
        if rng.random_bool(0.6) {
            let _ = write!(s, " (small item{i})");
        }
        goals.push(format!("(at item{i} place{to})"));
    }
    s.push_str(")\n  (:goal (and");
    for g in goals {
        let _ = write!(s, "\n    {g}");
    }
    s.push_str("\n    (forall (?x - portable) (not (in ?x))))))\n");
    s
}

/// The goal section `(:goal (and ...))` and the end of a problem, with an optional metric.
fn goal_and_end(s: &mut String, goals: &[String], metric: bool) {
    s.push_str(")\n  (:goal (and");
    for g in goals {
        let _ = write!(s, "\n    {g}");
    }
    s.push_str(if metric { "))\n  (:metric minimize (total-cost)))\n" } else { ")))\n" });
}

/// A `side` x `side` grid (at least 2 x 2), the robot on a random cell: visit every cell.
fn visitall(name: &str, side: usize, rng: &mut ChaCha8Rng) -> String {
    let side = side.max(2);
    let cell = |x: usize, y: usize| format!("c{x}-{y}");
    let mut s = format!("(define (problem visitall-{name})\n  (:domain visitall)\n  (:objects");
    for y in 0..side {
        s.push_str("\n   ");
        for x in 0..side {
            let _ = write!(s, " {}", cell(x, y));
        }
    }
    s.push_str(" - cell)\n  (:init");
    let (sx, sy) = (rng.random_range(0..side), rng.random_range(0..side));
    let _ = write!(s, "\n    (robot-at {c}) (visited {c})", c = cell(sx, sy));
    for y in 0..side {
        for x in 0..side {
            if x + 1 < side {
                let (a, b) = (cell(x, y), cell(x + 1, y));
                let _ = write!(s, "\n    (adjacent {a} {b}) (adjacent {b} {a})");
            }
            if y + 1 < side {
                let (a, b) = (cell(x, y), cell(x, y + 1));
                let _ = write!(s, "\n    (adjacent {a} {b}) (adjacent {b} {a})");
            }
        }
    }
    let goals: Vec<String> =
        (0..side).flat_map(|y| (0..side).map(move |x| format!("(visited c{x}-{y})"))).collect();
    goal_and_end(&mut s, &goals, false);
    s
}

/// `n` passengers in a building of `4 + n` floors: slow elevators (capacity 2, cost 4 + 2 per
/// floor) serve zones of 5 consecutive floors sharing their end floors, fast ones (capacity 3,
/// cost 8 + 1 per floor) every even floor.
fn elevators(name: &str, n: usize, rng: &mut ChaCha8Rng) -> String {
    let floors = 4 + n;
    let zone = 4; // floors per zone, plus the first floor of the next zone
    let zones = (floors - 1).div_ceil(zone);
    let fast = 1 + floors / 12;
    let mut lifts: Vec<(String, Vec<usize>, u64, u64, usize)> = Vec::new();
    for z in 0..zones {
        let served: Vec<usize> = (z * zone..=((z + 1) * zone).min(floors - 1)).collect();
        lifts.push((format!("slow{z}"), served, 4, 2, 2));
    }
    for f in 0..fast {
        let served: Vec<usize> = (0..floors).step_by(2).collect();
        lifts.push((format!("fast{f}"), served, 8, 1, 3));
    }
    let mut s = format!("(define (problem elevators-{name})\n  (:domain elevators)\n  (:objects");
    s.push_str("\n   ");
    for f in 0..floors {
        let _ = write!(s, " f{f}");
    }
    s.push_str(" - floor\n    n0 n1 n2 n3 - level\n   ");
    for (lift, ..) in &lifts {
        let _ = write!(s, " {lift}");
    }
    s.push_str(" - elevator\n   ");
    for p in 1..=n {
        let _ = write!(s, " p{p}");
    }
    s.push_str(" - passenger)\n  (:init\n    (= (total-cost) 0)\n    (succ n0 n1) (succ n1 n2) (succ n2 n3)");
    for (lift, served, stop, per_floor, capacity) in &lifts {
        let at = served[rng.random_range(0..served.len())];
        let _ = write!(s, "\n    (lift-at {lift} f{at}) (load {lift} n0)");
        for c in 0..=*capacity {
            let _ = write!(s, " (can-hold {lift} n{c})");
        }
        for &a in served {
            for &b in served {
                if a != b {
                    let cost = stop + per_floor * a.abs_diff(b) as u64;
                    let _ = write!(
                        s,
                        "\n    (connects {lift} f{a} f{b}) (= (travel-cost {lift} f{a} f{b}) {cost})"
                    );
                }
            }
        }
    }
    let mut goals = Vec::new();
    for p in 1..=n {
        let from = rng.random_range(0..floors);
        let mut to = from;
        while to == from {
            to = rng.random_range(0..floors);
        }
        let _ = write!(s, "\n    (at p{p} f{from})");
        goals.push(format!("(at p{p} f{to})"));
    }
    goal_and_end(&mut s, &goals, true);
    s
}

/// `n` children (about a third allergic) at `1 + n / 5` tables, `1 + n / 8` trays, exactly one
/// sandwich, bread and filling per child, and exactly as many gluten-free breads and fillings as
/// allergic children.
fn childsnack(name: &str, n: usize, rng: &mut ChaCha8Rng) -> String {
    let tables = 1 + n / 5;
    let trays = 1 + n / 8;
    let allergic: Vec<bool> = (0..n).map(|_| rng.random_bool(0.35)).collect();
    let gluten_free = allergic.iter().filter(|&&a| a).count();
    let mut s = format!("(define (problem childsnack-{name})\n  (:domain childsnack)\n  (:objects");
    let objects = |s: &mut String, prefix: &str, count: usize, kind: &str| {
        s.push_str("\n   ");
        for i in 1..=count {
            let _ = write!(s, " {prefix}{i}");
        }
        let _ = write!(s, " - {kind}");
    };
    objects(&mut s, "child", n, "child");
    objects(&mut s, "bread", n, "bread");
    objects(&mut s, "filling", n, "filling");
    objects(&mut s, "sandwich", n, "sandwich");
    objects(&mut s, "tray", trays, "tray");
    objects(&mut s, "table", tables, "place");
    s.push_str(")\n  (:init");
    for i in 1..=n {
        let _ = write!(
            s,
            "\n    (bread-in-kitchen bread{i}) (filling-in-kitchen filling{i}) (unmade sandwich{i})"
        );
    }
    // Gluten-free breads and fillings are random ones, so they are not told apart by number.
    let mut breads: Vec<usize> = (1..=n).collect();
    let mut fillings: Vec<usize> = (1..=n).collect();
    breads.shuffle(rng);
    fillings.shuffle(rng);
    for (&b, &f) in breads.iter().zip(&fillings).take(gluten_free) {
        let _ = write!(s, "\n    (gluten-free-bread bread{b}) (gluten-free-filling filling{f})");
    }
    for t in 1..=trays {
        let _ = write!(s, "\n    (tray-at tray{t} kitchen)");
    }
    let mut goals = Vec::new();
    for (i, &a) in allergic.iter().enumerate() {
        let c = i + 1;
        let kind = if a { "allergic" } else { "not-allergic" };
        let table = rng.random_range(1..=tables);
        let _ = write!(s, "\n    ({kind} child{c}) (waiting child{c} table{table})");
        goals.push(format!("(served child{c})"));
    }
    goal_and_end(&mut s, &goals, false);
    s
}
