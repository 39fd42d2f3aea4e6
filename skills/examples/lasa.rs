//! The LASA handwriting benchmark for the diffeomorphic dynamical system.
//!
//! ```text
//! cargo run --release -p skills --example lasa -- bench/diffeomorphism/lasa/*.csv
//! cargo run --release -p skills --example lasa -- --waypoints 100 --iterations 150 FILE...
//! cargo run --release -p skills --example lasa -- --skill-settings FILE...
//! cargo run --release -p skills --example lasa -- --svg docs/img/lasa.svg bench/diffeomorphism/lasa/*.csv
//! ```
//!
//! `--skill-settings` fits as a learned skill does (`SkillConfig::default()`: its waypoints per
//! demonstration and its fit, 20 translations at most, stopping at a 1e-3 residual) instead of
//! the benchmark's 100 waypoints and 150 translations; flags after it override it.
//!
//! Each CSV file is one shape: a header `demo,t,x,y`, then one row per sample (demonstration
//! index, time in seconds, position in millimetres; every demonstration ends at the origin).
//! Prints one JSON line per shape:
//!
//! - `fit_ms`: the median time of [`Diffeomorphism::fit`] over `--repeats` fits;
//! - `rmse_mm`, `dtw_mm`: for each demonstration, the rollout of the field from that
//!   demonstration's start against the demonstration. Both curves are resampled to
//!   `COMPARE_SAMPLES` points equidistant in arc length: RMSE pairs the i-th points (a
//!   timing-free reproduction error, since the latent system's speed is not the demonstrator's);
//!   DTW is the dynamic-time-warping cost (Euclidean point distance) divided by the warping
//!   path's length, i.e. the mean distance between aligned points; `mean_demo_rmse_mm_mean` is
//!   the RMSE of the fitted mean demonstration itself against the demos, the floor that fitting
//!   one path for seven demonstrations sets;
//! - `direction_error`: ė = mean |1 − f·ẋ/(‖f‖‖ẋ‖)| over every moving sample of every demo
//!   (ẋ by central differences; samples slower than 1e-3 of the demo's peak speed, as at the
//!   resting start, have no direction and are skipped);
//! - `converged`: the fraction of rollouts from perturbed starts (`--starts` per demo: its start
//!   plus a uniform offset in a disc of `--perturbation` times the shape's span, seeded by
//!   `--seed`) that come within `GOAL_TOLERANCE_MM` of the goal along the exact flow
//!   ([`Diffeomorphism::rollout`]); `converged_rk4` the same when the field is followed by RK4
//!   steps of `ROLLOUT_DT` ([`Diffeomorphism::integrate`]);
//! - `fit_residual_max_mm`, `translations`: the fit's largest residual on its waypoints and Φ's
//!   number of translations.
//!
//! Fitting a shape with 7 demonstrations: the diffeomorphism bends one straight line onto one
//! path, so the example fits the *mean* demonstration (the demos averaged sample by sample at
//! equal normalised time, which LASA's equal-length recordings make well defined), resampled to
//! `--waypoints` points equidistant in arc length and timed by arc length (τ = remaining length),
//! as IS²L places its waypoints. The metrics compare against each of the seven originals.
//!
//! `--svg FILE.svg` also draws every shape in one picture, a panel each: the fitted field's
//! direction on a grid (grey arrows), the seven demonstrations (black), the reproduction from
//! each demonstration's start (blue) and the rollout from each demonstration's first perturbed
//! start (orange), all in millimetres, with the shape's mean RMSE in its title.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use nalgebra::Vector2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use skills::diffeomorphism::{Diffeomorphism, FitConfig};

/// Points both curves are resampled to before RMSE and DTW.
const COMPARE_SAMPLES: usize = 200;
/// A rollout has converged once this close to the goal (mm).
const GOAL_TOLERANCE_MM: f64 = 1.0;
/// Rollout step (seconds of the latent system's time) and step limit (60 s of latent time,
/// more than 10 time constants beyond the slowest start).
const ROLLOUT_DT: f64 = 0.01;
const ROLLOUT_STEPS: usize = 6000;

type Point = Vector2<f64>;

/// One demonstration: time stamps and positions (mm).
struct Demo {
    times: Vec<f64>,
    points: Vec<Point>,
}

/// The command line: flags, then the CSV files.
struct Options {
    waypoints: usize,
    iterations: usize,
    repeats: usize,
    starts: usize,
    perturbation: f64,
    seed: u64,
    timed: bool,
    config: FitConfig,
    svg: Option<PathBuf>,
    files: Vec<PathBuf>,
}

/// What `--svg` draws of one shape.
struct Picture {
    name: String,
    phi: Diffeomorphism<2>,
    demos: Vec<Vec<Point>>,
    reproductions: Vec<Vec<Point>>,
    perturbed: Vec<Vec<Point>>,
    rmse_mm: f64,
}

const USAGE: &str = "usage: lasa [--svg FILE.svg] [--skill-settings] [--waypoints N] [--iterations K] [--repeats R] [--starts M] \
[--perturbation F] [--seed S] [--timed] [--beta B] [--beta-final B] [--mu M] [--rho-cap C] [--regulariser L] \
FILE.csv...";

fn parse_options() -> Result<Options, String> {
    let mut options = Options {
        waypoints: 100,
        iterations: 150,
        repeats: 21,
        starts: 10,
        perturbation: 0.1,
        seed: 1,
        timed: false,
        config: FitConfig::default(),
        svg: None,
        files: Vec::new(),
    };
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value =
            |name: &str| args.next().ok_or_else(|| format!("{name} needs a value\n{USAGE}"));
        let number = |name: &str, text: String| {
            text.parse::<f64>().map_err(|_| format!("{name} {text}: expected a number\n{USAGE}"))
        };
        let count = |name: &str, text: String, least: usize| match text.parse::<usize>() {
            Ok(n) if n >= least => Ok(n),
            _ => Err(format!("{name} {text}: expected an integer ≥ {least}\n{USAGE}")),
        };
        match arg.as_str() {
            "--waypoints" => options.waypoints = count("--waypoints", value("--waypoints")?, 2)?,
            "--iterations" => {
                options.iterations = count("--iterations", value("--iterations")?, 0)?;
            }
            "--repeats" => options.repeats = count("--repeats", value("--repeats")?, 1)?,
            "--starts" => options.starts = count("--starts", value("--starts")?, 0)?,
            "--seed" => {
                let text = value("--seed")?;
                options.seed = text
                    .parse()
                    .map_err(|_| format!("--seed {text}: expected an unsigned integer\n{USAGE}"))?;
            }
            "--perturbation" => {
                let f = number("--perturbation", value("--perturbation")?)?;
                if !(0.0..=10.0).contains(&f) {
                    return Err(format!("--perturbation {f}: expected a fraction in [0, 10]"));
                }
                options.perturbation = f;
            }
            "--timed" => options.timed = true,
            "--svg" => options.svg = Some(PathBuf::from(value("--svg")?)),
            "--skill-settings" => {
                let skill = skills::SkillConfig::default();
                options.waypoints = skill.waypoints;
                options.iterations = skill.fit.iterations;
                options.config = skill.fit;
            }
            "--beta" => options.config.beta = number("--beta", value("--beta")?)?,
            "--beta-final" => {
                options.config.beta_final = Some(number("--beta-final", value("--beta-final")?)?);
            }
            "--mu" => options.config.mu = number("--mu", value("--mu")?)?,
            "--rho-cap" => options.config.rho_cap = Some(number("--rho-cap", value("--rho-cap")?)?),
            "--regulariser" => {
                options.config.regulariser = number("--regulariser", value("--regulariser")?)?;
            }
            "-h" | "--help" => return Err(USAGE.to_owned()),
            flag if flag.starts_with("--") => return Err(format!("unknown flag {flag}\n{USAGE}")),
            file => options.files.push(PathBuf::from(file)),
        }
    }
    if options.files.is_empty() {
        return Err(format!("no CSV file given\n{USAGE}"));
    }
    Ok(options)
}

/// Reads a LASA CSV file into its demonstrations, in demo-index order.
fn read_shape(path: &Path) -> Result<Vec<Demo>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut lines = text.lines().enumerate();
    let header = lines.next().map(|(_, l)| l.trim());
    if header != Some("demo,t,x,y") {
        return Err(format!(
            "{}:1: expected the header `demo,t,x,y`, found `{}`",
            path.display(),
            header.unwrap_or("")
        ));
    }
    let mut demos: BTreeMap<u64, Demo> = BTreeMap::new();
    for (index, line) in lines {
        let line_number = index + 1;
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != 4 {
            return Err(format!(
                "{}:{line_number}: expected 4 fields (demo,t,x,y), found {}",
                path.display(),
                fields.len()
            ));
        }
        let demo: u64 = fields[0].parse().map_err(|_| {
            format!("{}:{line_number}:1: demo `{}` is not an index", path.display(), fields[0])
        })?;
        let mut values = [0.0; 3];
        for (column, (value, name)) in values.iter_mut().zip(["t", "x", "y"]).enumerate() {
            let field = fields[column + 1];
            *value = field.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                format!(
                    "{}:{line_number}: column {} ({name}) `{field}` is not a finite number",
                    path.display(),
                    column + 2
                )
            })?;
        }
        let entry =
            demos.entry(demo).or_insert_with(|| Demo { times: Vec::new(), points: Vec::new() });
        if entry.times.last().is_some_and(|&last| values[0] < last) {
            return Err(format!(
                "{}:{line_number}: demo {demo}: time {} is before its predecessor",
                path.display(),
                values[0]
            ));
        }
        entry.times.push(values[0]);
        entry.points.push(Point::new(values[1], values[2]));
    }
    let demos: Vec<Demo> = demos.into_values().collect();
    if demos.is_empty() {
        return Err(format!("{}: no samples", path.display()));
    }
    if let Some(short) = demos.iter().position(|d| d.points.len() < 2) {
        return Err(format!("{}: demo {short} has fewer than 2 samples", path.display()));
    }
    Ok(demos)
}

/// The mean demonstration: each demo linearly interpolated at `samples` equal normalised
/// times (t − t_0)/(t_N − t_0), then averaged.
fn mean_demo(demos: &[Demo], samples: usize) -> Vec<Point> {
    (0..samples)
        .map(|i| {
            let s = i as f64 / (samples - 1) as f64;
            let sum: Point = demos
                .iter()
                .map(|demo| {
                    let (t0, t1) = (demo.times[0], demo.times[demo.times.len() - 1]);
                    let normalised: Vec<f64> = demo
                        .times
                        .iter()
                        .map(|t| if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 })
                        .collect();
                    interpolate(&normalised, &demo.points, s)
                })
                .sum();
            sum / demos.len() as f64
        })
        .collect()
}

/// The polyline `points` (parametrised by the non-decreasing `params`) at parameter `s`.
fn interpolate(params: &[f64], points: &[Point], s: f64) -> Point {
    let upper = params.partition_point(|&p| p < s).clamp(1, params.len() - 1);
    let (p0, p1) = (params[upper - 1], params[upper]);
    let w = if p1 > p0 { ((s - p0) / (p1 - p0)).clamp(0.0, 1.0) } else { 1.0 };
    points[upper - 1] * (1.0 - w) + points[upper] * w
}

/// `samples` points equidistant along the arc length of the polyline.
fn resample_by_arc_length(points: &[Point], samples: usize) -> Vec<Point> {
    let mut lengths = Vec::with_capacity(points.len());
    let mut total = 0.0;
    lengths.push(0.0);
    for pair in points.windows(2) {
        total += (pair[1] - pair[0]).norm();
        lengths.push(total);
    }
    (0..samples)
        .map(|i| interpolate(&lengths, points, total * i as f64 / (samples - 1) as f64))
        .collect()
}

/// Root mean square distance between paired points.
fn rmse(a: &[Point], b: &[Point]) -> f64 {
    let sum: f64 = a.iter().zip(b).map(|(p, q)| (p - q).norm_squared()).sum();
    (sum / a.len() as f64).sqrt()
}

/// Dynamic time warping with Euclidean point cost; returns the total cost divided by the
/// optimal warping path's length (the mean distance between aligned points).
fn dtw(a: &[Point], b: &[Point]) -> f64 {
    // Each cell holds (cumulative cost, path length); rows rolled to keep O(|b|) memory.
    let m = b.len();
    let mut previous = vec![(f64::INFINITY, 0usize); m + 1];
    let mut current = vec![(f64::INFINITY, 0usize); m + 1];
    previous[0] = (0.0, 0);
    for p in a {
        current[0] = (f64::INFINITY, 0);
        for (j, q) in b.iter().enumerate() {
            let candidates = [previous[j], previous[j + 1], current[j]];
            let best = candidates
                .into_iter()
                .fold((f64::INFINITY, 0), |best, c| if c.0 < best.0 { c } else { best });
            current[j + 1] = (best.0 + (p - q).norm(), best.1 + 1);
        }
        std::mem::swap(&mut previous, &mut current);
    }
    let (cost, length) = previous[m];
    cost / length.max(1) as f64
}

/// ė over every moving sample of every demo.
fn direction_error(phi: &Diffeomorphism<2>, demos: &[Demo]) -> (f64, usize) {
    let mut sum = 0.0;
    let mut count = 0;
    for demo in demos {
        let velocities: Vec<Point> = (1..demo.points.len() - 1)
            .map(|i| {
                let dt = demo.times[i + 1] - demo.times[i - 1];
                (demo.points[i + 1] - demo.points[i - 1]) / dt.max(f64::MIN_POSITIVE)
            })
            .collect();
        let peak = velocities.iter().map(|v| v.norm()).fold(0.0, f64::max);
        for (i, velocity) in velocities.iter().enumerate() {
            if velocity.norm() <= 1e-3 * peak {
                continue;
            }
            if let Some(direction) = phi.direction(&demo.points[i + 1]) {
                sum += (1.0 - direction.dot(&velocity.normalize())).abs();
                count += 1;
            }
        }
    }
    (sum / count.max(1) as f64, count)
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len().max(1) as f64
}

/// Runs the benchmark on one shape and returns its JSON line and what `--svg` draws of it.
fn benchmark(
    path: &Path,
    options: &Options,
    seed: u64,
) -> Result<(serde_json::Value, Picture), String> {
    let demos = read_shape(path)?;
    let samples = demos.iter().map(|d| d.points.len()).max().unwrap_or(2);
    let mean = mean_demo(&demos, samples);
    let config = FitConfig { iterations: options.iterations, ..options.config.clone() };
    // The waypoints and their time stamps (arc length when untimed, else mean normalised time).
    let waypoints = resample_by_arc_length(&mean, options.waypoints);
    let times: Option<Vec<f64>> = options.timed.then(|| arc_length_times(&mean, options.waypoints));
    let fit = || Diffeomorphism::fit(&waypoints, times.as_deref(), &config);
    let name = path
        .file_stem()
        .map_or_else(|| path.display().to_string(), |s| s.to_string_lossy().into_owned());
    let phi = fit().map_err(|e| format!("{}: {e}", path.display()))?;
    let mut fit_times: Vec<f64> = (0..options.repeats)
        .map(|_| {
            let start = Instant::now();
            let result = fit();
            let elapsed = start.elapsed().as_secs_f64() * 1e3;
            std::hint::black_box(result.is_ok());
            elapsed
        })
        .collect();
    let fit_ms = median(&mut fit_times);

    let mut rmse_mm = Vec::with_capacity(demos.len());
    let mut dtw_mm = Vec::with_capacity(demos.len());
    // The same RMSE for the mean demonstration itself: the floor set by fitting one path.
    let mut mean_rmse_mm = Vec::with_capacity(demos.len());
    let mut reproductions_converged = 0;
    let mut reproductions = Vec::with_capacity(demos.len());
    for demo in &demos {
        let rollout = phi
            .rollout(&demo.points[0], ROLLOUT_DT, ROLLOUT_STEPS, GOAL_TOLERANCE_MM * 0.1)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        reproductions_converged += usize::from(rollout.converged);
        let reproduced = resample_by_arc_length(&rollout.points, COMPARE_SAMPLES);
        let demonstrated = resample_by_arc_length(&demo.points, COMPARE_SAMPLES);
        rmse_mm.push(rmse(&reproduced, &demonstrated));
        mean_rmse_mm.push(rmse(&resample_by_arc_length(&mean, COMPARE_SAMPLES), &demonstrated));
        dtw_mm.push(dtw(&reproduced, &demonstrated));
        reproductions.push(rollout.points);
    }
    let (direction_error, direction_samples) = direction_error(&phi, &demos);

    // Perturbed starts: each demo's start plus a uniform offset in a disc.
    let span = {
        let all = demos.iter().flat_map(|d| d.points.iter());
        let (low, high) = all
            .fold((Point::repeat(f64::INFINITY), Point::repeat(f64::NEG_INFINITY)), |(l, h), p| {
                (l.inf(p), h.sup(p))
            });
        (high - low).max()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut converged = 0;
    let mut converged_rk4 = 0;
    let mut total = 0;
    let mut perturbed = Vec::with_capacity(demos.len());
    for demo in &demos {
        for k in 0..options.starts {
            let radius = options.perturbation * span * rng.random::<f64>().sqrt();
            let angle = rng.random::<f64>() * std::f64::consts::TAU;
            let start = demo.points[0] + Point::new(angle.cos(), angle.sin()) * radius;
            let rollout = phi
                .rollout(&start, ROLLOUT_DT, ROLLOUT_STEPS, GOAL_TOLERANCE_MM)
                .map_err(|e| format!("{}: {e}", path.display()))?;
            converged += usize::from(rollout.converged);
            let stepped = phi
                .integrate(&start, ROLLOUT_DT, ROLLOUT_STEPS, GOAL_TOLERANCE_MM)
                .map_err(|e| format!("{}: {e}", path.display()))?;
            converged_rk4 += usize::from(stepped.converged);
            total += 1;
            if k == 0 {
                perturbed.push(rollout.points);
            }
        }
    }

    let round = |x: f64, digits: i32| (x * 10f64.powi(digits)).round() / 10f64.powi(digits);
    let line = serde_json::json!({
        "shape": name,
        "demos": demos.len(),
        "waypoints": options.waypoints,
        "translations": phi.translations().len(),
        "fit_residual_max_mm": round(phi.report().max_residual, 4),
        "fit_ms": round(fit_ms, 3),
        "rmse_mm": rmse_mm.iter().map(|&x| round(x, 2)).collect::<Vec<_>>(),
        "rmse_mm_mean": round(self::mean(&rmse_mm), 2),
        "mean_demo_rmse_mm_mean": round(self::mean(&mean_rmse_mm), 2),
        "dtw_mm": dtw_mm.iter().map(|&x| round(x, 2)).collect::<Vec<_>>(),
        "dtw_mm_mean": round(self::mean(&dtw_mm), 2),
        "reproductions_converged": reproductions_converged,
        "direction_error": round(direction_error, 4),
        "direction_samples": direction_samples,
        "perturbed_starts": total,
        "converged": if total == 0 { 1.0 } else { round(converged as f64 / total as f64, 4) },
        "converged_rk4": if total == 0 { 1.0 } else { round(converged_rk4 as f64 / total as f64, 4) },
    });
    let picture = Picture {
        name,
        rmse_mm: self::mean(&rmse_mm),
        phi,
        demos: demos.into_iter().map(|d| d.points).collect(),
        reproductions,
        perturbed,
    };
    Ok((line, picture))
}

/// Draws `pictures` into one SVG file, a panel per shape, three to a row.
fn draw(path: &Path, pictures: &[Picture]) -> Result<(), String> {
    use plotters::prelude::*;
    const PANEL: u32 = 420;
    const GRID: usize = 14;
    const DRAWN_SAMPLES: usize = 100;
    let field = RGBColor(150, 150, 150);
    let reproduction = RGBColor(31, 119, 180);
    let perturbed = RGBColor(255, 127, 14);
    let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let columns = pictures.len().clamp(1, 3);
    let rows = pictures.len().div_ceil(columns).max(1);
    let size = (PANEL * columns as u32, PANEL * rows as u32 + 30);
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let (legend, body) = root.split_vertically(30);
    let entries = [
        ("field direction", field),
        ("demonstration", BLACK),
        ("reproduction from the demo's start", reproduction),
        ("rollout from a perturbed start", perturbed),
    ];
    for (k, (label, colour)) in entries.iter().enumerate() {
        let x = 20 + 300 * k as i32;
        legend
            .draw(&Rectangle::new([(x, 10), (x + 14, 20)], colour.filled()))
            .map_err(|e| fail(&e))?;
        legend.draw(&Text::new(*label, (x + 20, 8), ("sans-serif", 14))).map_err(|e| fail(&e))?;
    }
    for (panel, picture) in body.split_evenly((rows, columns)).iter().zip(pictures) {
        // A square view of the demonstrations, so the shape is not distorted.
        let all = picture.demos.iter().chain(&picture.reproductions).flatten();
        let (low, high) = all
            .fold((Point::repeat(f64::INFINITY), Point::repeat(f64::NEG_INFINITY)), |(l, h), p| {
                (l.inf(p), h.sup(p))
            });
        let centre = (low + high) / 2.0;
        let half = 0.55 * (high - low).max().max(1.0);
        let (x0, x1, y0, y1) = (centre.x - half, centre.x + half, centre.y - half, centre.y + half);
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!("{}: RMSE {:.2} mm", picture.name, picture.rmse_mm),
                ("sans-serif", 16),
            )
            .margin(10)
            .x_label_area_size(38)
            .y_label_area_size(40)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| fail(&e))?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("x (mm)")
            .y_desc("y (mm)")
            .draw()
            .map_err(|e| fail(&e))?;
        let cell = 2.0 * half / GRID as f64;
        for i in 0..GRID {
            for j in 0..GRID {
                let p = Point::new(x0 + (i as f64 + 0.5) * cell, y0 + (j as f64 + 0.5) * cell);
                let Some(d) = picture.phi.direction(&p) else { continue };
                // One path per arrow, shaft and open head, to keep the file small.
                let (tail, tip) = (p - d * 0.35 * cell, p + d * 0.35 * cell);
                let side = Point::new(-d.y, d.x) * 0.12 * cell;
                let (left, right) = (tip - d * 0.25 * cell + side, tip - d * 0.25 * cell - side);
                let arrow = [tail, tip, left, tip, right].map(|q| (q.x, q.y));
                chart
                    .draw_series([PathElement::new(arrow.to_vec(), field.stroke_width(1))])
                    .map_err(|e| fail(&e))?;
            }
        }
        let curves = [
            (&picture.demos, BLACK),
            (&picture.reproductions, reproduction),
            (&picture.perturbed, perturbed),
        ];
        for (lines, colour) in curves {
            for line in lines {
                // Resampled, as a pixel apart is all the eye can tell: a small file.
                let points: Vec<(f64, f64)> = resample_by_arc_length(line, DRAWN_SAMPLES)
                    .iter()
                    .map(|p| (p.x, p.y))
                    .collect();
                chart
                    .draw_series([PathElement::new(points, colour.stroke_width(2))])
                    .map_err(|e| fail(&e))?;
            }
        }
        chart
            .draw_series([Cross::new((0.0, 0.0), 6, BLACK.stroke_width(2))])
            .map_err(|e| fail(&e))?;
    }
    root.present().map_err(|e| fail(&e))
}

/// The normalised time (the mean demo's samples are equally spaced in it) at each of `samples`
/// points equidistant in arc length: the time stamps of the waypoints under `--timed`.
fn arc_length_times(points: &[Point], samples: usize) -> Vec<f64> {
    let mut lengths = Vec::with_capacity(points.len());
    let mut total = 0.0;
    lengths.push(0.0);
    for pair in points.windows(2) {
        total += (pair[1] - pair[0]).norm();
        lengths.push(total);
    }
    let params: Vec<Point> =
        (0..points.len()).map(|i| Point::new(i as f64 / (points.len() - 1) as f64, 0.0)).collect();
    (0..samples)
        .map(|i| interpolate(&lengths, &params, total * i as f64 / (samples - 1) as f64).x)
        .collect()
}

fn main() -> ExitCode {
    let options = match parse_options() {
        Ok(options) => options,
        Err(message) => {
            eprintln!("{message}");
            return ExitCode::from(2);
        }
    };
    let mut failed = false;
    let mut pictures = Vec::new();
    for (index, file) in options.files.iter().enumerate() {
        match benchmark(file, &options, options.seed.wrapping_add(index as u64)) {
            Ok((line, picture)) => {
                println!("{line}");
                pictures.push(picture);
            }
            Err(message) => {
                eprintln!("error: {message}");
                failed = true;
            }
        }
    }
    if let Some(svg) = options.svg.as_deref().filter(|_| !failed)
        && let Err(message) = draw(svg, &pictures)
    {
        eprintln!("error: {message}");
        failed = true;
    }
    if failed { ExitCode::FAILURE } else { ExitCode::SUCCESS }
}
