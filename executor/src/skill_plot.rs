//! `planner skill plot`: what a skill learned, as SVG. Left, the movement field on a plane
//! through the reference object: at each grid point the movement the skill infers there
//! (projected on the plane), coloured by the network that answered (coarse blue, fine orange),
//! full colour for an exact answer and pale for one pooled from neighbouring relation bins, a
//! grey cross where it has none; over it the demonstrations' relation paths (black) and a few
//! closed-loop rollouts from seeded random starts (green). Right, the coverage: for each
//! network, which (distance, orientation) relation bins the demonstrations visited, shaded by
//! how many inclination bins they saw there.
//!
//! Everything is in relation coordinates: end-effector minus reference object, metres.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use nalgebra::Vector3;
use plotters::prelude::*;
use rand::{Rng, SeedableRng};
use skills::{Skill, network::NetworkKind, rollout::RolloutConfig, skill::SkillInput};

use crate::error::{Error, Result};

/// The plane the field is drawn on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plane {
    /// Seen from above.
    Xy,
    /// Seen from the side (y towards the viewer).
    Xz,
    /// Seen from the front.
    Yz,
}

impl Plane {
    /// The two axes drawn and the one across the plane.
    fn axes(self) -> (usize, usize, usize) {
        match self {
            Plane::Xy => (0, 1, 2),
            Plane::Xz => (0, 2, 1),
            Plane::Yz => (1, 2, 0),
        }
    }
}

/// What to draw.
#[derive(Debug, Clone)]
pub struct SkillPlotConfig {
    /// The plane.
    pub plane: Plane,
    /// Where the plane is along its normal, metres from the reference object.
    pub offset: f64,
    /// The effect the movements aim for; `None` for the skill's first.
    pub effect: Option<String>,
    /// The high-level states the skill is asked in; missing ones come from the first
    /// demonstration of the effect.
    pub states: BTreeMap<String, String>,
    /// Half the side of the square drawn, metres; `None` to fit the demonstrations.
    pub extent: Option<f64>,
    /// Arrows per side of the grid.
    pub grid: usize,
    /// Rollouts from random starts.
    pub rollouts: usize,
    /// Seed of the rollouts' starts.
    pub seed: u64,
}

impl Default for SkillPlotConfig {
    fn default() -> Self {
        Self {
            plane: Plane::Xy,
            offset: 0.0,
            effect: None,
            states: BTreeMap::new(),
            extent: None,
            grid: 21,
            rollouts: 5,
            seed: 0,
        }
    }
}

/// What was drawn, for the command to say (and tests to check against the SVG).
#[derive(Debug, Clone, Default, PartialEq, Eq, serde::Serialize)]
pub struct SkillPlotSummary {
    /// The effect drawn.
    pub effect: String,
    /// The states asked in.
    pub states: BTreeMap<String, String>,
    /// Arrows by network and exactness: `coarse`, `coarse-pooled`, `fine`, `fine-pooled`.
    pub arrows: BTreeMap<String, usize>,
    /// Grid points where the skill inferred nothing.
    pub no_answer: usize,
    /// Demonstrations of the effect drawn.
    pub demonstrations: usize,
    /// Rollouts drawn, and how many reached the effect.
    pub rollouts: usize,
    /// Rollouts that reached the demonstrated end.
    pub rollouts_reached: usize,
    /// Relation bins (distance, orientation) the demonstrations visited, by network.
    pub coverage: BTreeMap<String, usize>,
}

const COARSE: RGBColor = RGBColor(31, 119, 180);
const FINE: RGBColor = RGBColor(255, 127, 14);
const COARSE_POOLED: RGBColor = RGBColor(158, 198, 225);
const FINE_POOLED: RGBColor = RGBColor(255, 199, 148);
const ROLLOUT: RGBColor = RGBColor(44, 160, 44);
const NONE: RGBColor = RGBColor(170, 170, 170);

/// Draws `skill` (read from `name`, for the title) into `path` as SVG.
pub fn plot_skill(
    skill: &Skill,
    name: &str,
    config: &SkillPlotConfig,
    path: &Path,
) -> Result<SkillPlotSummary> {
    let err = |e: &dyn std::fmt::Display| Error::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let effect = match &config.effect {
        Some(e) if skill.effects().contains(e) => e.clone(),
        Some(e) => {
            return Err(Error::skill(
                name,
                skills::Error::UnknownEffect { effect: e.clone(), known: skill.effects().to_vec() },
            ));
        }
        None => skill.effects().first().cloned().unwrap_or_default(),
    };
    let demos: Vec<_> = skill.demos().iter().filter(|d| d.effect == effect).collect();
    let mut states = demos.first().map(|d| d.start_states.clone()).unwrap_or_default();
    states.extend(config.states.clone());
    let openness = demos.first().map_or(100.0, |d| d.start_openness);
    let (a, b, n) = config.plane.axes();
    let extent = config.extent.unwrap_or_else(|| {
        let far = demos
            .iter()
            .flat_map(|d| &d.relation_path)
            .map(|r| r[a].abs().max(r[b].abs()))
            .fold(0.05_f64, f64::max);
        (far * 1.15).min(1.0)
    });
    let point = |u: f64, v: f64| {
        let mut p = Vector3::zeros();
        p[a] = u;
        p[b] = v;
        p[n] = config.offset;
        p
    };
    let mut summary = SkillPlotSummary {
        effect: effect.clone(),
        states: states.clone(),
        demonstrations: demos.len(),
        ..SkillPlotSummary::default()
    };

    let pending = crate::pending_file::PendingFile::new(path);
    let temporary = pending.path().to_path_buf();
    let root = SVGBackend::new(&temporary, (1400, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (left, right) = root.split_horizontally(780);
    let axis = ["x", "y", "z"];
    let mut chart = ChartBuilder::on(&left)
        .caption(
            format!("{name}: {effect}, plane {}{} at {:+.2} m", axis[a], axis[b], config.offset),
            ("sans-serif", 18),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(-extent..extent, -extent..extent)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc(format!("{} relation (m)", axis[a]))
        .y_desc(format!("{} relation (m)", axis[b]))
        .draw()
        .map_err(|e| err(&e))?;

    // The field: one arrow per grid point, scaled so the longest spans a cell.
    let cells = config.grid.max(2);
    let cell = 2.0 * extent / (cells - 1) as f64;
    let mut answers = Vec::new();
    for i in 0..cells {
        for j in 0..cells {
            let (u, v) = (-extent + i as f64 * cell, -extent + j as f64 * cell);
            let observation = SkillInput {
                end_effector: point(u, v),
                reference: Vector3::zeros(),
                openness,
                states: states.clone(),
            };
            answers.push(((u, v), skill.next_movement(&observation, &effect).ok()));
        }
    }
    let longest = answers
        .iter()
        .filter_map(|(_, m)| m.as_ref())
        .map(|m| m.displacement[a].hypot(m.displacement[b]))
        .fold(1e-9_f64, f64::max);
    for ((u, v), movement) in &answers {
        let Some(m) = movement else {
            summary.no_answer += 1;
            let h = cell * 0.12;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(u - h, v - h), (u + h, v + h), (*u, *v), (u - h, v + h), (u + h, v - h)],
                    NONE.stroke_width(1),
                )))
                .map_err(|e| err(&e))?;
            continue;
        };
        let (colour, key) = match (m.network, m.fallback.is_some()) {
            (NetworkKind::Coarse, false) => (COARSE, "coarse"),
            (NetworkKind::Coarse, true) => (COARSE_POOLED, "coarse-pooled"),
            (NetworkKind::Fine, false) => (FINE, "fine"),
            (NetworkKind::Fine, true) => (FINE_POOLED, "fine-pooled"),
        };
        *summary.arrows.entry(key.to_string()).or_default() += 1;
        let scale = 0.9 * cell / longest;
        let (du, dv) = (m.displacement[a] * scale, m.displacement[b] * scale);
        chart
            .draw_series(std::iter::once(arrow((*u, *v), (du, dv), colour)))
            .map_err(|e| err(&e))?;
    }

    // The demonstrations, then the rollouts over them.
    for d in &demos {
        let line: Vec<(f64, f64)> = d.relation_path.iter().map(|r| (r[a], r[b])).collect();
        chart
            .draw_series(std::iter::once(PathElement::new(line, BLACK.stroke_width(2))))
            .map_err(|e| err(&e))?;
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(config.seed);
    let rollout_config =
        RolloutConfig { states: states.clone(), openness, ..RolloutConfig::default() };
    for _ in 0..config.rollouts {
        let start = point(rng.random_range(-extent..extent), rng.random_range(-extent..extent));
        let report =
            skills::rollout::rollout(skill, start, Vector3::zeros(), &effect, &rollout_config)
                .map_err(|e| Error::skill(name, e))?;
        summary.rollouts += 1;
        summary.rollouts_reached += usize::from(report.succeeded());
        let line: Vec<(f64, f64)> = report.relation_path().iter().map(|r| (r[a], r[b])).collect();
        chart
            .draw_series(std::iter::once(PathElement::new(line, ROLLOUT.stroke_width(2))))
            .map_err(|e| err(&e))?;
        chart
            .draw_series(std::iter::once(Circle::new((start[a], start[b]), 4, ROLLOUT.filled())))
            .map_err(|e| err(&e))?;
    }
    // The reference object, and a legend drawn by hand (plotters' needs one series per entry).
    chart
        .draw_series(std::iter::once(Cross::new((0.0, 0.0), 6, BLACK.stroke_width(2))))
        .map_err(|e| err(&e))?;
    let legend = [
        ("coarse network", COARSE),
        ("coarse, pooled from neighbour bins", COARSE_POOLED),
        ("fine network", FINE),
        ("fine, pooled from neighbour bins", FINE_POOLED),
        ("demonstration", BLACK),
        ("rollout from a random start", ROLLOUT),
        ("no answer", NONE),
    ];
    for (k, (label, colour)) in legend.iter().enumerate() {
        let y = 60 + 18 * k as i32;
        left.draw(&Rectangle::new([(90, y - 5), (104, y + 5)], colour.filled()))
            .map_err(|e| err(&e))?;
        left.draw(&Text::new(*label, (110, y - 6), ("sans-serif", 12))).map_err(|e| err(&e))?;
    }

    // Coverage: the relation bins the demonstrations visited, per network.
    let panels = right.split_evenly((2, 1));
    for (panel, kind) in panels.iter().zip([NetworkKind::Coarse, NetworkKind::Fine]) {
        let bins = skill.network(kind).bins();
        let mut seen: BTreeMap<(u16, u16), BTreeSet<u16>> = BTreeMap::new();
        for r in skill.demos().iter().flat_map(|d| &d.relation_path) {
            let [d, o, i] = bins.relation(r);
            seen.entry((d, o)).or_default().insert(i);
        }
        summary.coverage.insert(kind.to_string(), seen.len());
        let (dn, on) = (bins.distance_count as i32, bins.orientation_count as i32);
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!("{kind} network: {} of {} relation bins visited", seen.len(), dn * on),
                ("sans-serif", 15),
            )
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(45)
            .build_cartesian_2d(0..dn, 0..on)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(format!("distance bin ({:.3} m)", bins.distance_bin))
            .y_desc("orientation bin")
            .draw()
            .map_err(|e| err(&e))?;
        let colour = if kind == NetworkKind::Coarse { COARSE } else { FINE };
        let full = bins.inclination_count.max(1) as f64;
        chart
            .draw_series(seen.iter().map(|(&(d, o), inclinations)| {
                let share = 0.25 + 0.75 * inclinations.len() as f64 / full;
                let (d, o) = (i32::from(d), i32::from(o));
                Rectangle::new([(d, o), (d + 1, o + 1)], colour.mix(share).filled())
            }))
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    drop(root);
    pending.commit()?;
    Ok(summary)
}

/// An arrow from `from` by `(du, dv)`, head included, as one path.
fn arrow(from: (f64, f64), (du, dv): (f64, f64), colour: RGBColor) -> PathElement<(f64, f64)> {
    let tip = (from.0 + du, from.1 + dv);
    let (len, h) = ((du * du + dv * dv).sqrt().max(1e-12), 0.3);
    let (ux, uy) = (du / len * len * h, dv / len * len * h);
    let wing = |s: f64| (tip.0 - ux - s * uy * 0.5, tip.1 - uy + s * ux * 0.5);
    PathElement::new(vec![from, tip, wing(1.0), tip, wing(-1.0)], colour.stroke_width(2))
}
