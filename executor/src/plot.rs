//! `--plot`: the run seen from above, like the paper's Figures 8–10: the end-effector's path
//! coloured by action, the objects where they started (outlined) and ended (filled), and each
//! perturbation as an orange arrow. The horizontal axis is y reversed (the robot's left on the
//! left, as seen from behind the robot), the vertical axis x (away from the robot up).

use std::collections::BTreeMap;
use std::path::Path;

use plotters::prelude::*;

use crate::error::{Error, Result};
use crate::observer::{RunObserver, RunStart};
use crate::record::{ACTION_COLOURS, object_colour};
use crate::report::PerturbationReport;
use crate::snapshot::{ObjectView, ShapeKind, Snapshot};

/// Collects what the plot needs while the run goes.
#[derive(Debug, Default, Clone)]
pub struct RunTrace {
    /// The plot's title.
    pub title: String,
    /// End-effector positions (x, y) by action index, thinned to 2 mm.
    pub paths: BTreeMap<usize, Vec<(f64, f64)>>,
    /// Action names by index.
    pub action_names: BTreeMap<usize, String>,
    /// The objects at the start.
    pub initial: BTreeMap<String, ObjectView>,
    /// The objects at the end.
    pub last: BTreeMap<String, ObjectView>,
    /// The perturbations, as they happened.
    pub perturbations: Vec<PerturbationReport>,
}

impl RunObserver for RunTrace {
    fn started(&mut self, start: &RunStart<'_>) {
        self.title = start.problem_name.to_string();
        self.initial = start.world.objects.clone();
        self.last = start.world.objects.clone();
    }

    fn step(
        &mut self,
        world: &Snapshot,
        action: usize,
        _: Option<&crate::observer::MovementRecord>,
    ) {
        let p = (world.end_effector.x, world.end_effector.y);
        let path = self.paths.entry(action).or_default();
        if path.last().is_none_or(|q| ((q.0 - p.0).powi(2) + (q.1 - p.1).powi(2)).sqrt() > 0.002) {
            path.push(p);
        }
        self.last.clone_from(&world.objects);
    }

    fn action_started(&mut self, _: f64, index: usize, name: &str) {
        self.action_names.insert(index, name.to_string());
    }

    fn perturbed(&mut self, p: &PerturbationReport) {
        self.perturbations.push(p.clone());
    }
}

fn rgb(c: [f64; 3]) -> RGBColor {
    RGBColor((c[0] * 255.0) as u8, (c[1] * 255.0) as u8, (c[2] * 255.0) as u8)
}

impl RunTrace {
    /// Draws the SVG.
    pub fn plot_svg(&self, path: &Path) -> Result<()> {
        let err = |e: &dyn std::fmt::Display| Error::Plot {
            path: path.to_path_buf(),
            message: e.to_string(),
        };
        // Bounds over objects and paths, square so distances look right.
        let mut xs: Vec<f64> = Vec::new();
        let mut ys: Vec<f64> = Vec::new();
        for o in self.initial.values().chain(self.last.values()) {
            xs.extend([o.position.x - o.radius, o.position.x + o.radius]);
            ys.extend([o.position.y - o.radius, o.position.y + o.radius]);
        }
        for (x, y) in self.paths.values().flatten() {
            xs.push(*x);
            ys.push(*y);
        }
        let lo_hi = |v: &[f64]| {
            let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            if lo.is_finite() { (lo, hi) } else { (-0.5, 0.5) }
        };
        let ((x0, x1), (y0, y1)) = (lo_hi(&xs), lo_hi(&ys));
        let span = (x1 - x0).max(y1 - y0).max(0.1) / 2.0 + 0.05;
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);

        let pending = crate::pending_file::PendingFile::new(path);
        let temporary = pending.path().to_path_buf();
        let root = SVGBackend::new(&temporary, (900, 820)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{} — seen from above", self.title), ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d((cy + span)..(cy - span), (cx - span)..(cx + span))
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc("y (m, the robot's left on the left)")
            .y_desc("x (m, away from the robot)")
            .draw()
            .map_err(|e| err(&e))?;

        // Objects, lowest first so a stove does not hide the pan on it: the start outlined, the
        // end filled.
        let mut objects: Vec<(&String, &ObjectView)> = self.last.iter().collect();
        objects.sort_by(|a, b| {
            (a.1.position.z + a.1.height).total_cmp(&(b.1.position.z + b.1.height))
        });
        for (name, o) in objects {
            let c = object_colour(name, o);
            let fill = RGBColor((c[0] * 255.0) as u8, (c[1] * 255.0) as u8, (c[2] * 255.0) as u8);
            if let Some(start) =
                self.initial.get(name).filter(|s| (s.position - o.position).norm() > 0.005)
            {
                chart
                    .draw_series(std::iter::once(outline(start, fill.stroke_width(1))))
                    .map_err(|e| err(&e))?;
            }
            chart
                .draw_series(std::iter::once(shape(o, fill.mix(0.35).filled())))
                .map_err(|e| err(&e))?;
            chart
                .draw_series(std::iter::once(outline(o, BLACK.stroke_width(1))))
                .map_err(|e| err(&e))?;
            chart
                .draw_series(std::iter::once(Text::new(
                    name.clone(),
                    (o.position.y + o.radius * 0.7, o.position.x + o.radius * 0.7),
                    ("sans-serif", 12),
                )))
                .map_err(|e| err(&e))?;
        }

        // The end-effector's path, one colour per action.
        for (index, points) in &self.paths {
            let colour = rgb(ACTION_COLOURS[index % ACTION_COLOURS.len()]);
            let label = self.action_names.get(index).cloned().unwrap_or_else(|| "start".into());
            chart
                .draw_series(LineSeries::new(
                    points.iter().map(|(x, y)| (*y, *x)),
                    colour.stroke_width(2),
                ))
                .map_err(|e| err(&e))?
                .label(format!("{}. {label}", index + 1))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(3))
                });
            if let Some((x, y)) = points.first() {
                chart
                    .draw_series(std::iter::once(Circle::new((*y, *x), 3, colour.filled())))
                    .map_err(|e| err(&e))?;
            }
        }

        // Perturbations: orange arrows from where the target was to where it went.
        let orange = RGBColor(255, 140, 0);
        for p in &self.perturbations {
            if let (Some(from), Some(to)) = (p.from, p.to) {
                let (a, b) = ((from[1], from[0]), (to[1], to[0]));
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![a, b],
                        orange.stroke_width(3),
                    )))
                    .map_err(|e| err(&e))?;
                let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                let len = (dx * dx + dy * dy).sqrt().max(1e-9);
                let (ux, uy) = (dx / len, dy / len);
                let h = 0.02_f64.min(len * 0.4);
                let left = (b.0 - h * ux - h * 0.5 * uy, b.1 - h * uy + h * 0.5 * ux);
                let right = (b.0 - h * ux + h * 0.5 * uy, b.1 - h * uy - h * 0.5 * ux);
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        vec![b, left, right],
                        orange.filled(),
                    )))
                    .map_err(|e| err(&e))?;
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
        pending.commit().map(drop)
    }
}

/// An object's footprint outline, closed (plotters' `Polygon` is always filled).
fn outline(o: &ObjectView, style: ShapeStyle) -> PathElement<(f64, f64)> {
    let mut points = footprint(o);
    if let Some(first) = points.first().copied() {
        points.push(first);
    }
    PathElement::new(points, style)
}

/// An object's footprint filled.
fn shape(o: &ObjectView, style: ShapeStyle) -> Polygon<(f64, f64)> {
    Polygon::new(footprint(o), style)
}

/// An object's footprint: a rectangle for boxes, a polygonal circle otherwise (in data units,
/// unlike plotters' pixel-radius `Circle`).
fn footprint(o: &ObjectView) -> Vec<(f64, f64)> {
    let (x, y) = (o.position.x, o.position.y);
    if o.kind == ShapeKind::Box {
        let (hx, hy) = (o.size[0] / 2.0, o.size[1] / 2.0);
        vec![(y - hy, x - hx), (y + hy, x - hx), (y + hy, x + hx), (y - hy, x + hx)]
    } else {
        (0..40)
            .map(|i| {
                let a = i as f64 / 40.0 * std::f64::consts::TAU;
                (y + o.radius * a.sin(), x + o.radius * a.cos())
            })
            .collect()
    }
}
