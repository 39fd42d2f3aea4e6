//! The greedy fit of Φ to one demonstration (Perrin & Schlehuber-Caissier 2016, §4).

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use super::radius_search::RadiusSearch;
use super::{Diffeomorphism, FitConfig, SourceTiming};
use crate::Error;

/// How well a fit matched the demonstration (in the demonstration's own units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitReport {
    /// Translations in Φ, including the final one sending Φ(0) to 0.
    pub translations: usize,
    /// Whether the largest residual ended within [`FitConfig::tolerance`] (normalised units);
    /// false when K translations were not enough.
    pub reached_tolerance: bool,
    /// The largest ‖Φ(x_i) − ξ_i‖ over the demonstration.
    pub max_residual: f64,
    /// The root mean square of ‖Φ(x_i) − ξ_i‖.
    pub rms_residual: f64,
}

impl<const D: usize> Diffeomorphism<D> {
    /// Fits Φ to a demonstration `points` (ξ_0 … ξ_N, ending at the goal), with optional time
    /// stamps `times` (one per point, non-decreasing) that time the straight-line source.
    ///
    /// Preprocessing: y_i = (ξ_i − ξ_N)/s with s the largest per-dimension standard deviation;
    /// source points x_i = τ_i y_0 with τ_i the normalised time-to-go (from `times` when given,
    /// else per [`FitConfig::untimed`]). Then at most K greedy translations, each centred on the
    /// currently worst-matched point z_m with v = β(y_m − z_m) and ρ minimising the mean squared
    /// residual over [0, μ ρ_max(v)] (golden section), and a last translation sending Φ(0) to 0
    /// exactly.
    ///
    /// # Errors
    /// Fewer than two distinct points (this includes zero spread), a NaN or infinite point or
    /// time, times of the wrong count, going backwards or all equal, a demonstration whose start
    /// is its goal, or a [`FitConfig`] parameter out of range.
    pub fn fit(
        points: &[SVector<f64, D>],
        times: Option<&[f64]>,
        config: &FitConfig,
    ) -> Result<Self, Error> {
        config.validate()?;
        let (goal, scale) = normalisation(points)?;
        let targets: Vec<SVector<f64, D>> = points.iter().map(|p| (p - goal) / scale).collect();
        let start = targets[0];
        if start.norm() == 0.0 {
            return Err(Error::DiffeomorphismStartAtGoal { points: points.len() });
        }
        let taus = time_to_go(&targets, times, config.untimed)?;
        let mut images: Vec<SVector<f64, D>> = taus.iter().map(|&tau| start * tau).collect();

        let mut search = RadiusSearch::new(targets.len(), config);
        let mut translations = Vec::with_capacity(config.iterations + 1);
        for iteration in 0..config.iterations {
            let (worst, residual) = largest_residual(&images, &targets);
            if residual <= config.tolerance {
                break;
            }
            let centre = images[worst];
            let vector = (targets[worst] - centre) * config.beta_at(iteration);
            let Some(translation) = search.best_translation(centre, vector, &images, &targets)
            else {
                break;
            };
            images.iter_mut().for_each(|z| *z = translation.apply(z));
            translations.push(translation);
        }

        // The last translation: centred on Φ(0), moving it by −Φ(0), so that k = exp(0) = 1
        // there and Φ(0) = Φ(0) − Φ(0) = 0 exactly; its radius is searched like the others.
        let origin_image = translations.iter().fold(SVector::<f64, D>::zeros(), |x, t| t.apply(&x));
        if origin_image != SVector::<f64, D>::zeros()
            && let Some(translation) =
                search.best_translation(origin_image, -origin_image, &images, &targets)
        {
            images.iter_mut().for_each(|z| *z = translation.apply(z));
            translations.push(translation);
        }

        let squared: Vec<f64> =
            images.iter().zip(&targets).map(|(z, y)| (z - y).norm_squared()).collect();
        let max_squared = squared.iter().copied().fold(0.0, f64::max);
        let report = FitReport {
            translations: translations.len(),
            reached_tolerance: max_squared.sqrt() <= config.tolerance,
            max_residual: max_squared.sqrt() * scale,
            rms_residual: (squared.iter().sum::<f64>() / squared.len() as f64).sqrt() * scale,
        };
        Ok(Self { translations, goal, scale, gain: config.gain, start, report })
    }
}

/// The goal (last point) and scale (largest per-dimension population standard deviation),
/// after checking the points are finite and at least two are distinct.
fn normalisation<const D: usize>(
    points: &[SVector<f64, D>],
) -> Result<(SVector<f64, D>, f64), Error> {
    if let Some(index) = points.iter().position(|p| !p.iter().all(|x| x.is_finite())) {
        return Err(Error::DiffeomorphismNotFinite { what: "point", index });
    }
    let (Some(first), Some(goal)) = (points.first(), points.last()) else {
        return Err(Error::DiffeomorphismTooFewPoints { points: 0, distinct: 0 });
    };
    if points.iter().all(|p| p == first) {
        return Err(Error::DiffeomorphismTooFewPoints { points: points.len(), distinct: 1 });
    }
    let count = points.len() as f64;
    let mean = points.iter().sum::<SVector<f64, D>>() / count;
    let variance =
        points.iter().map(|p| (p - mean).component_mul(&(p - mean))).sum::<SVector<f64, D>>()
            / count;
    let scale = variance.max().sqrt();
    if !(scale > 0.0 && scale.is_finite()) {
        // Distinct points whose spread underflows or overflows.
        return Err(Error::DiffeomorphismTooFewPoints { points: points.len(), distinct: 1 });
    }
    Ok((*goal, scale))
}

/// The normalised time-to-go τ_i ∈ [0, 1] of each point (1 at the start, 0 at the goal).
fn time_to_go<const D: usize>(
    targets: &[SVector<f64, D>],
    times: Option<&[f64]>,
    untimed: SourceTiming,
) -> Result<Vec<f64>, Error> {
    let last = targets.len() - 1;
    if let Some(times) = times {
        if times.len() != targets.len() {
            return Err(Error::DiffeomorphismTimes {
                index: times.len().min(targets.len()),
                reason: format!("{} time stamps for {} points", times.len(), targets.len()),
            });
        }
        if let Some(index) = times.iter().position(|t| !t.is_finite()) {
            return Err(Error::DiffeomorphismNotFinite { what: "time", index });
        }
        if let Some(index) = times.windows(2).position(|w| w[1] < w[0]) {
            return Err(Error::DiffeomorphismTimes {
                index: index + 1,
                reason: format!(
                    "time {} is before its predecessor {}",
                    times[index + 1],
                    times[index]
                ),
            });
        }
        let span = times[last] - times[0];
        if span.is_nan() || span <= 0.0 {
            return Err(Error::DiffeomorphismTimes {
                index: last,
                reason: "all time stamps are equal".to_owned(),
            });
        }
        return Ok(times.iter().map(|t| (times[last] - t) / span).collect());
    }
    Ok(match untimed {
        SourceTiming::Uniform => (0..=last).map(|i| (last - i) as f64 / last as f64).collect(),
        SourceTiming::ArcLength => {
            let mut travelled = Vec::with_capacity(targets.len());
            let mut length = 0.0;
            travelled.push(0.0);
            for pair in targets.windows(2) {
                length += (pair[1] - pair[0]).norm();
                travelled.push(length);
            }
            // length > 0: at least two points are distinct.
            travelled.iter().map(|l| (length - l) / length).collect()
        }
    })
}

/// The index and length of the largest residual ‖z_i − y_i‖.
fn largest_residual<const D: usize>(
    images: &[SVector<f64, D>],
    targets: &[SVector<f64, D>],
) -> (usize, f64) {
    let (index, squared) = images
        .iter()
        .zip(targets)
        .map(|(z, y)| (z - y).norm_squared())
        .enumerate()
        .fold((0, 0.0), |best, (i, r)| if r > best.1 { (i, r) } else { best });
    (index, squared.sqrt())
}
