//! Instance generator for the classic domains under `domains/`.
//!
//! ```text
//! cargo run -p planner --example generate -- <domain> <size> [--count K] [--seed S] -o DIR
//! ```
//!
//! Writes `DIR/domain.pddl` and `K` problems `DIR/p01.pddl ...` of growing size, the last of size
//! `size` (blocks, balls, packages or portables), sizes spread evenly from `size / K`. Domains:
//! blocksworld, gripper, logistics, transport (action costs), briefcase (ADL). Same seed, same
//! files, byte for byte.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const DOMAINS: [(&str, &str); 5] = [
    ("blocksworld", include_str!("../../domains/blocksworld/domain.pddl")),
    ("gripper", include_str!("../../domains/gripper/domain.pddl")),
    ("logistics", include_str!("../../domains/logistics/domain.pddl")),
    ("transport", include_str!("../../domains/transport/domain.pddl")),
    ("briefcase", include_str!("../../domains/briefcase/domain.pddl")),
];

const USAGE: &str = "usage: generate <blocksworld|gripper|logistics|transport|briefcase> <size> [--count K] [--seed S] -o DIR";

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
    s.push_str(")\n  (:goal (and");
    for g in goals {
        let _ = write!(s, "\n    {g}");
    }
    s.push_str(")))\n");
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
    s.push_str(")\n  (:goal (and");
    for g in goals {
        let _ = write!(s, "\n    {g}");
    }
    s.push_str("))\n  (:metric minimize (total-cost)))\n");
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
