//! One observation analysis, as `fairway observe` runs it: pairs read from
//! a run's `relative_positions.csv` or from a track CSV, filtered by class,
//! the blocking area estimated back, the effort, and the warnings.

use std::path::Path;

use serde::Serialize;

use super::estimate::{AreaEstimate, estimate};
use super::tracks::{pairs, parse_relative_positions, parse_tracks};
use super::{Class, Effort, ObserveError, Pair, effort, filter};

/// What one analysis found: the JSON of `fairway observe --json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Analysis {
    /// Pairs kept.
    #[serde(serialize_with = "count")]
    pub pairs: Vec<Pair>,
    /// The estimate, when there are enough pairs near the boundary.
    #[serde(skip)]
    pub estimate: Option<AreaEstimate>,
    /// `r`, m, with its interval.
    pub r_m: Option<super::estimate::Interval>,
    /// `s`, m, with its interval.
    pub s_m: Option<super::estimate::Interval>,
    /// Peaks of the density profile, m.
    pub peaks_m: Option<Vec<(f64, f64)>>,
    /// Observation effort.
    pub effort: Effort,
    /// The length class, if any.
    pub lpp_class: Option<Class>,
    /// The speed class, if any.
    pub speed_class: Option<Class>,
    /// Notes on how to read the estimate.
    pub warnings: Vec<String>,
}

fn count<S: serde::Serializer>(pairs: &[Pair], serializer: S) -> Result<S::Ok, S::Error> {
    serializer.serialize_u64(pairs.len() as u64)
}

/// Why an analysis could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The input could not be read or parsed.
    #[error(transparent)]
    Read(#[from] ObserveError),
    /// No pair is left.
    #[error("{0}: no follower–leader pairs (in the classes given)")]
    NoPairs(String),
}

/// The pairs of `input`: a run's output folder (its
/// `relative_positions.csv`) or a track CSV.
pub fn read_pairs(input: &Path) -> Result<Vec<Pair>, ObserveError> {
    let read = |path: &Path| {
        std::fs::read_to_string(path).map_err(|e| ObserveError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })
    };
    if input.is_dir() {
        let path = input.join("relative_positions.csv");
        parse_relative_positions(&path.display().to_string(), &read(&path)?)
    } else {
        Ok(pairs(&parse_tracks(
            &input.display().to_string(),
            &read(input)?,
        )?))
    }
}

/// Analyses `input`, keeping the pairs in the classes given, with bootstrap
/// seed `seed`.
pub fn analyse(
    input: &Path,
    lpp_class: Option<Class>,
    speed_class: Option<Class>,
    seed: u64,
) -> Result<Analysis, AnalysisError> {
    let pairs = filter(&read_pairs(input)?, lpp_class, speed_class);
    if pairs.is_empty() {
        return Err(AnalysisError::NoPairs(input.display().to_string()));
    }
    let estimate = estimate(&pairs, seed);
    let mut warnings: Vec<String> = estimate
        .as_ref()
        .map(|e| e.warnings.clone())
        .unwrap_or_default();
    if estimate.is_none() {
        warnings.push(format!(
            "{} pairs: too few near the boundary to estimate r and s (the paper needs about 100, this method about 1000)",
            pairs.len()
        ));
    }
    Ok(Analysis {
        effort: effort(&pairs),
        r_m: estimate.as_ref().map(|e| e.r_m),
        s_m: estimate.as_ref().map(|e| e.s_m),
        peaks_m: estimate.as_ref().map(|e| e.peaks_m.clone()),
        estimate,
        pairs,
        lpp_class,
        speed_class,
        warnings,
    })
}

impl Analysis {
    /// The median leader length, m: the scale of the density map.
    pub fn median_leader_lpp_m(&self) -> f64 {
        let mut l: Vec<f64> = self.pairs.iter().map(|p| p.leader_lpp_m).collect();
        l.sort_by(f64::total_cmp);
        l[l.len() / 2]
    }

    /// The fitted half ellipse in leader lengths, `(r/L, s/L)`, if any.
    pub fn ellipse_in_lengths(&self) -> Option<(f64, f64)> {
        let scale = self.median_leader_lpp_m();
        self.estimate
            .as_ref()
            .map(|e| (e.r_m.estimate / scale, e.s_m.estimate / scale))
    }
}
