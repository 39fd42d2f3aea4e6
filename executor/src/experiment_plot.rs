//! `planner experiment --plot`: an experiment's outcome as SVG bars, one group per problem
//! (a layout, a maze, a perturbation test) or, for an experiment of one problem, per seed:
//! the success rate (with its 95% Wilson interval), the mean replans per run, and the share of
//! the skills' movements answered by pooling neighbouring relation bins (the fallback).

use std::path::Path;

use plotters::prelude::*;

use crate::error::{Error, Result};
use crate::experiment::{ExperimentSummary, wilson_interval};
use crate::report::RunReport;

/// One bar group: its label and the three measures.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ExperimentBar {
    /// The problem's name, or `seed N`.
    pub label: String,
    /// Runs that reached the goal, as a fraction.
    pub success: f64,
    /// The 95% Wilson interval of `success`.
    pub interval: (f64, f64),
    /// Mean replans per run.
    pub replans: f64,
    /// Movements from pooled neighbour bins over all movements.
    pub fallback_share: f64,
}

fn fallback_share(reports: &[RunReport]) -> f64 {
    let (all, pooled) = reports
        .iter()
        .map(RunReport::movements)
        .fold((0, 0), |(a, p), (all, pooled)| (a + all, p + pooled));
    if all == 0 { 0.0 } else { pooled as f64 / all as f64 }
}

/// The bars of `summaries`: per problem, or per seed when there is one problem.
pub fn experiment_bars(summaries: &[ExperimentSummary]) -> Vec<ExperimentBar> {
    let bar = |label: String, reports: &[RunReport]| {
        let successes = reports.iter().filter(|r| r.goal_reached).count();
        let runs = reports.len();
        ExperimentBar {
            label,
            success: if runs == 0 { 0.0 } else { successes as f64 / runs as f64 },
            interval: wilson_interval(successes, runs),
            replans: if runs == 0 {
                0.0
            } else {
                reports.iter().map(|r| r.replans.len()).sum::<usize>() as f64 / runs as f64
            },
            fallback_share: fallback_share(reports),
        }
    };
    match summaries {
        [one] => one
            .reports
            .iter()
            .map(|r| bar(format!("seed {}", r.seed), std::slice::from_ref(r)))
            .collect(),
        many => many.iter().map(|s| bar(s.name.clone(), &s.reports)).collect(),
    }
}

/// A panel: its caption, the top of its axis, its colour and the value of a bar.
type Measure = (&'static str, f64, RGBColor, fn(&ExperimentBar) -> f64);

const SUCCESS: RGBColor = RGBColor(44, 160, 44);
const REPLANS: RGBColor = RGBColor(31, 119, 180);
const FALLBACK: RGBColor = RGBColor(255, 127, 14);

/// Draws the bars of `summaries` into `path`; returns them.
pub fn plot_experiment(
    title: &str,
    summaries: &[ExperimentSummary],
    path: &Path,
) -> Result<Vec<ExperimentBar>> {
    let err = |e: &dyn std::fmt::Display| Error::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let bars = experiment_bars(summaries);
    let pending = crate::pending_file::PendingFile::new(path);
    let temporary = pending.path().to_path_buf();
    let width = (260 + 40 * bars.len()).clamp(700, 4000) as u32;
    let root = SVGBackend::new(&temporary, (width, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let root = root.titled(title, ("sans-serif", 20)).map_err(|e| err(&e))?;
    let panels = root.split_evenly((3, 1));
    let most_replans = bars.iter().map(|b| b.replans).fold(1.0_f64, f64::max);
    let measures: [Measure; 3] = [
        ("success rate (95% Wilson interval)", 1.0, SUCCESS, |b| b.success),
        ("mean replans per run", most_replans * 1.1, REPLANS, |b| b.replans),
        ("movements from pooled neighbour bins", 1.0, FALLBACK, |b| b.fallback_share),
    ];
    for (panel, (caption, top, colour, value)) in panels.iter().zip(measures) {
        let mut chart = ChartBuilder::on(panel)
            .caption(caption, ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(if bars.len() > 12 { 70 } else { 30 })
            .y_label_area_size(45)
            // A segmented range 0..n has n + 1 segments.
            .build_cartesian_2d((0..bars.len().max(1) - 1).into_segmented(), 0.0..top)
            .map_err(|e| err(&e))?;
        let labels: Vec<String> = bars.iter().map(|b| b.label.clone()).collect();
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(bars.len().min(40))
            .x_label_formatter(&|x| match x {
                SegmentValue::CenterOf(k) => labels.get(*k).cloned().unwrap_or_default(),
                _ => String::new(),
            })
            .draw()
            .map_err(|e| err(&e))?;
        chart
            .draw_series(bars.iter().enumerate().map(|(k, b)| {
                let mut r = Rectangle::new(
                    [(SegmentValue::Exact(k), 0.0), (SegmentValue::Exact(k + 1), value(b))],
                    colour.filled(),
                );
                r.set_margin(0, 0, 6, 6);
                r
            }))
            .map_err(|e| err(&e))?;
        if colour == SUCCESS {
            chart
                .draw_series(bars.iter().enumerate().map(|(k, b)| {
                    let x = SegmentValue::CenterOf(k);
                    PathElement::new(
                        vec![(x.clone(), b.interval.0), (x, b.interval.1)],
                        BLACK.stroke_width(2),
                    )
                }))
                .map_err(|e| err(&e))?;
        }
    }
    root.present().map_err(|e| err(&e))?;
    drop(root);
    pending.commit()?;
    Ok(bars)
}
