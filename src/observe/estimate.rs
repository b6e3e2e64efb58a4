//! Estimating the blocking area back from follower positions.
//!
//! # Method (the line of maximum density, `docs/models.md` §1.5)
//! Positions are scaled by the leader's length.
//! 1. **`s`** from followers nearly abreast (`−0.5 Lpp ≤ ξ < 0`): none may
//!    be closer across than the boundary, so `s` is the 5 % quantile of
//!    their `|η|` (robust to a few intruders or mixed sizes).
//! 2. **The line of maximum density.** Across the course `η` is cut into
//!    bins of 0.5 Lpp; in each bin inside `0.9 s` holding at least
//!    [`MIN_BIN_PAIRS`] pairs, the along-course density of `ξ < 0` is
//!    histogrammed in bins of 0.25 Lpp and its peak taken: where followers
//!    crowd behind the leader. (Beyond `s` followers are not held by this
//!    leader and their peaks say nothing about the boundary.)
//! 3. **`r`** by least squares of the half ellipse through those peaks with
//!    `s` fixed: `ξ² = r² (1 − η²/s²)`.
//!
//! Confidence intervals come from a bootstrap over pairs (seeded).

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use super::Pair;
use super::hole::{hole_in_lengths, hole_with_intervals};

/// Width of the across-course bins, in leader lengths.
pub const ETA_BIN_LPP: f64 = 0.5;
/// Width of the along-course bins, in leader lengths.
pub const XI_BIN_LPP: f64 = 0.25;
/// Fewest pairs an across-course bin needs to give a peak.
pub const MIN_BIN_PAIRS: usize = 10;
/// Bootstrap resamples.
pub const BOOTSTRAP_RESAMPLES: usize = 200;
/// The paper's threshold for a significant estimate (§1.5).
pub const MIN_PAIRS: usize = 100;

/// An estimate with its 95 % interval: bootstrap percentiles for the peaks
/// estimator, the profile likelihood for the hole.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    /// Point estimate.
    pub estimate: f64,
    /// Lower end of the 95 % interval.
    pub ci_low: f64,
    /// Upper end.
    pub ci_high: f64,
}

/// The estimated blocking area, in metres (scaled back by the median
/// leader length).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AreaEstimate {
    /// Pairs used.
    pub pairs: usize,
    /// `r`, m.
    pub r_m: Interval,
    /// `s`, m.
    pub s_m: Interval,
    /// Peaks `(ξ, η)` the ellipse was fitted to, m.
    pub peaks_m: Vec<(f64, f64)>,
    /// Warnings (too few pairs, too few bins).
    pub warnings: Vec<String>,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// `s` in leader lengths: the 5 % quantile of `|η|` of nearly abreast followers.
fn abreast_s(pairs: &[Pair]) -> Option<f64> {
    let mut etas: Vec<f64> = pairs
        .iter()
        .filter(|p| p.xi_m < 0.0 && p.xi_m >= -0.5 * p.leader_lpp_m)
        .map(|p| (p.eta_m / p.leader_lpp_m).abs())
        .collect();
    if etas.len() < MIN_BIN_PAIRS {
        return None;
    }
    etas.sort_by(f64::total_cmp);
    Some(etas[etas.len() / 20])
}

/// Peaks of the along-course density per across-course bin inside
/// `eta_limit` (leader lengths).
fn peaks(pairs: &[Pair], eta_limit: f64) -> Vec<(f64, f64)> {
    use std::collections::BTreeMap;
    let mut columns: BTreeMap<i64, Vec<f64>> = BTreeMap::new();
    for p in pairs.iter().filter(|p| p.xi_m < 0.0) {
        let (xi, eta) = (p.xi_m / p.leader_lpp_m, p.eta_m / p.leader_lpp_m);
        columns
            .entry((eta / ETA_BIN_LPP).floor() as i64)
            .or_default()
            .push(xi);
    }
    columns
        .into_iter()
        .filter(|(k, xs)| {
            let centre = (*k as f64 + 0.5) * ETA_BIN_LPP;
            xs.len() >= MIN_BIN_PAIRS && centre.abs() < eta_limit
        })
        .map(|(k, xs)| {
            let mut hist: BTreeMap<i64, usize> = BTreeMap::new();
            for x in xs {
                *hist.entry((x / XI_BIN_LPP).floor() as i64).or_default() += 1;
            }
            // Ties go to the bin nearest the leader (the boundary).
            let (bin, _) = hist
                .iter()
                .rev()
                .max_by_key(|(_, n)| **n)
                .expect("non-empty");
            (
                (*bin as f64 + 0.5) * XI_BIN_LPP,
                (k as f64 + 0.5) * ETA_BIN_LPP,
            )
        })
        .collect()
}

/// Least-squares `r` of `ξ² = r² (1 − η²/s²)` through `points`.
fn fit_r(points: &[(f64, f64)], s: f64) -> Option<f64> {
    let (mut num, mut den) = (0.0, 0.0);
    for &(xi, eta) in points {
        let w = 1.0 - (eta / s).powi(2);
        num += xi * xi * w;
        den += w * w;
    }
    (points.len() >= 2 && den > 0.0).then(|| (num / den).sqrt())
}

/// `(r, s)` in leader lengths from `pairs`, if the estimate is possible.
pub fn estimate_in_lengths(pairs: &[Pair]) -> Option<(f64, f64)> {
    let s = abreast_s(pairs)?;
    let r = fit_r(&peaks(pairs, 0.9 * s), s)?;
    Some((r, s))
}

/// Estimates `r` and `s` by `estimator` with 95 % intervals: bootstrap
/// percentiles for the peaks (`seed` for the resamples), the profile
/// likelihood for the hole ([`hole_with_intervals`]).
pub fn estimate(pairs: &[Pair], estimator: Estimator, seed: u64) -> Option<AreaEstimate> {
    if pairs.is_empty() {
        return None;
    }
    let scale = median(pairs.iter().map(|p| p.leader_lpp_m).collect());
    let scaled = |(estimate, ci_low, ci_high): (f64, f64, f64)| Interval {
        estimate: estimate * scale,
        ci_low: ci_low * scale,
        ci_high: ci_high * scale,
    };
    let (r, s) = match estimator {
        Estimator::Hole => {
            let (r, s) = hole_with_intervals(pairs)?;
            (scaled(r), scaled(s))
        }
        Estimator::Peaks => {
            let (r, s) = estimate_in_lengths(pairs)?;
            let (r_ci, s_ci) = bootstrap(pairs, seed);
            (scaled((r, r_ci.0, r_ci.1)), scaled((s, s_ci.0, s_ci.1)))
        }
    };
    let mut warnings = Vec::new();
    if pairs.len() < MIN_PAIRS {
        warnings.push(format!(
            "only {} pairs: the paper needs about {MIN_PAIRS} for a significant estimate (300–500 are enough)",
            pairs.len()
        ));
    }
    Some(AreaEstimate {
        pairs: pairs.len(),
        peaks_m: peaks(pairs, 0.9 * s.estimate / scale)
            .into_iter()
            .map(|(x, e)| (x * scale, e * scale))
            .collect(),
        r_m: r,
        s_m: s,
        warnings,
    })
}

/// The 2.5 % and 97.5 % percentiles of the peaks estimate's `r` and `s`
/// (leader lengths) over [`BOOTSTRAP_RESAMPLES`] resamples of the pairs.
fn bootstrap(pairs: &[Pair], seed: u64) -> ((f64, f64), (f64, f64)) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut rs, mut ss) = (Vec::new(), Vec::new());
    for _ in 0..BOOTSTRAP_RESAMPLES {
        let sample: Vec<Pair> = (0..pairs.len())
            .map(|_| pairs[rng.random_range(0..pairs.len())])
            .collect();
        if let Some((r_b, s_b)) = estimate_in_lengths(&sample) {
            rs.push(r_b);
            ss.push(s_b);
        }
    }
    let percentiles = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        let at = |q: f64| {
            v.get(((q * v.len() as f64) as usize).min(v.len().saturating_sub(1)))
                .copied()
                .unwrap_or(f64::NAN)
        };
        (at(0.025), at(0.975))
    };
    (percentiles(rs), percentiles(ss))
}

/// Which estimator of `r` and `s`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Estimator {
    /// The maximum likelihood of a half-ellipse hole in a locally uniform
    /// follower density ([`hole_in_lengths`]).
    #[default]
    Hole,
    /// The line of maximum density (the module's method; about 1000 pairs).
    Peaks,
}

impl Estimator {
    /// `(r, s)` in leader lengths from `pairs`, if the estimate is possible.
    pub fn in_lengths(self, pairs: &[Pair]) -> Option<(f64, f64)> {
        match self {
            Self::Hole => hole_in_lengths(pairs),
            Self::Peaks => estimate_in_lengths(pairs),
        }
    }
}

#[cfg(test)]
mod tests;
