//! Fujii's speed–length regression fitted to a user's own traffic, and the
//! `[fleet]` block that simulates that traffic (`docs/models.md` §1.2).
//!
//! Each ship counts once: its median speed over ground while under way
//! against its `Lpp`. The fit is ordinary least squares of `log10 V` (kn)
//! on `λ = log10 Lpp`, as Fujii's eq. 4; the slope's 95 % interval is
//! Student's, with `n − 2` degrees of freedom.

use serde::Serialize;

use super::resample::ShipSummary;
use crate::model::domain;
use crate::model::regression::FULL_LOAD_SPEED;
use crate::model::stats::t975;
use crate::model::units::lambda_from_lpp;

/// Fewest ships a fit needs.
pub const MIN_SHIPS: usize = 3;
/// Width of the length histogram's bins in `λ` (a factor 1.26 in length).
pub const LAMBDA_BIN: f64 = 0.1;

/// `log10 V = intercept + slope λ`, fitted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedRegression {
    /// `∂ log10 V / ∂λ`.
    pub slope: f64,
    /// `log10 V` (kn) at `λ = 0`.
    pub intercept: f64,
    /// Residual SD, log10 units (`n − 2` degrees of freedom).
    pub sd: f64,
    /// Ships.
    pub n: usize,
    /// Lower end of the slope's 95 % interval.
    pub slope_ci_low: f64,
    /// Upper end.
    pub slope_ci_high: f64,
}

/// Fujii's eq. 4 beside the fit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Eq4 {
    /// 0.288.
    pub slope: f64,
    /// 0.520.
    pub intercept: f64,
    /// 0.063.
    pub sd: f64,
    /// Ships in Fujii's fit.
    pub n: u32,
}

/// The speed of a length by both laws.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedAt {
    /// `Lpp`, m.
    pub lpp_m: f64,
    /// The fitted median, kn.
    pub fitted_kn: f64,
    /// Eq. 4's, kn.
    pub eq4_kn: f64,
}

/// What `fairway fit` found: the JSON of `fairway fit --json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FleetFit {
    /// The regression.
    pub speed_regression: SpeedRegression,
    /// Eq. 4 (Table 2's full-load speed).
    pub eq4: Eq4,
    /// Ships fitted.
    pub ships: usize,
    /// Both laws at the 10th, 50th and 90th percentile of the lengths.
    pub speeds: Vec<SpeedAt>,
    /// The length histogram: bin edges (m) and ships per bin.
    pub lpp_edges_m: Vec<f64>,
    /// Ships per bin.
    pub counts: Vec<u64>,
    /// Notes.
    pub warnings: Vec<String>,
    /// The `[fleet]` block, as TOML text.
    pub fleet_toml: String,
}

/// Why no fit can be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    /// Too few ships with a length and a speed.
    #[error("{0} ships with a length and a speed: a fit needs at least {MIN_SHIPS}")]
    TooFew(usize),
    /// All ships have one length.
    #[error("every ship has the same length: the slope cannot be fitted")]
    OneLength,
}

/// Fits the ships' speeds and lengths; `source` names them in the block.
pub fn fit(ships: &[ShipSummary], source: &str) -> Result<FleetFit, FitError> {
    let usable: Vec<(f64, f64)> = ships
        .iter()
        .filter(|s| {
            s.speed_kn > 0.0 && s.speed_kn.is_finite() && domain::LPP_M.check(s.lpp_m).is_ok()
        })
        .map(|s| (lambda_from_lpp(s.lpp_m), s.speed_kn.log10()))
        .collect();
    let n = usable.len();
    if n < MIN_SHIPS {
        return Err(FitError::TooFew(n));
    }
    let nf = n as f64;
    let mean_x = usable.iter().map(|p| p.0).sum::<f64>() / nf;
    let mean_y = usable.iter().map(|p| p.1).sum::<f64>() / nf;
    let sxx: f64 = usable.iter().map(|p| (p.0 - mean_x).powi(2)).sum();
    let sxy: f64 = usable.iter().map(|p| (p.0 - mean_x) * (p.1 - mean_y)).sum();
    if sxx <= 0.0 {
        return Err(FitError::OneLength);
    }
    let slope = sxy / sxx;
    let intercept = mean_y - slope * mean_x;
    let sse: f64 = usable
        .iter()
        .map(|p| (p.1 - intercept - slope * p.0).powi(2))
        .sum();
    let sd = (sse / (nf - 2.0)).sqrt();
    let half = t975((n - 2) as u64) * sd / sxx.sqrt();
    let regression = SpeedRegression {
        slope,
        intercept,
        sd,
        n,
        slope_ci_low: slope - half,
        slope_ci_high: slope + half,
    };
    let mut lambdas: Vec<f64> = usable.iter().map(|p| p.0).collect();
    lambdas.sort_by(f64::total_cmp);
    let (lo, hi) = (lambdas[0], lambdas[n - 1]);
    let first = (lo / LAMBDA_BIN).floor() as i64;
    let last = (hi / LAMBDA_BIN).floor() as i64 + 1;
    let edges_lambda: Vec<f64> = (first..=last).map(|k| k as f64 * LAMBDA_BIN).collect();
    let mut counts = vec![0u64; edges_lambda.len() - 1];
    for &l in &lambdas {
        let bin = (((l / LAMBDA_BIN).floor() as i64) - first).clamp(0, counts.len() as i64 - 1);
        counts[bin as usize] += 1;
    }
    // The edges in metres, kept inside the lengths a scenario allows.
    let lpp_edges_m: Vec<f64> = edges_lambda
        .iter()
        .map(|l| 10f64.powf(*l).clamp(domain::LPP_M.min, domain::LPP_M.max))
        .collect();
    let mut warnings = Vec::new();
    let sd_in_block = sd.min(domain::SPEED_RESIDUAL_SD.max);
    if sd > domain::SPEED_RESIDUAL_SD.max {
        warnings.push(format!(
            "the residual SD {sd:.3} exceeds the {} a scenario allows; the block uses {}",
            domain::SPEED_RESIDUAL_SD.max,
            domain::SPEED_RESIDUAL_SD.max
        ));
    }
    if n < 30 {
        warnings.push(format!("only {n} ships: the slope's interval is wide"));
    }
    let at = |q: f64| {
        let lpp_m = 10f64.powf(lambdas[((q * nf) as usize).min(n - 1)]);
        SpeedAt {
            lpp_m,
            fitted_kn: 10f64.powf(intercept + slope * lambda_from_lpp(lpp_m)),
            eq4_kn: FULL_LOAD_SPEED.median(lambda_from_lpp(lpp_m)),
        }
    };
    let list = |v: &[String]| v.join(", ");
    let fleet_toml = format!(
        "# Fitted by `fairway fit` to {n} ships of {source}:\n\
         # log10 V[kn] = {intercept:.4} + {slope:.4} λ, residual SD {sd:.4} (eq. 4: 0.520 + 0.288 λ, 0.063).\n\
         [fleet]\n\
         length = {{ kind = \"histogram\", lpp_edges_m = [{}], weights = [{}] }}\n\
         speed = {{ kind = \"fitted\", intercept = {intercept:.6}, slope = {slope:.6}, residual_sd = {sd_in_block:.6} }}\n",
        list(
            &lpp_edges_m
                .iter()
                .map(|e| format!("{e:.3}"))
                .collect::<Vec<_>>()
        ),
        list(&counts.iter().map(|c| c.to_string()).collect::<Vec<_>>()),
    );
    Ok(FleetFit {
        speed_regression: regression,
        eq4: Eq4 {
            slope: FULL_LOAD_SPEED.slope,
            intercept: FULL_LOAD_SPEED.intercept,
            sd: FULL_LOAD_SPEED.sd_log10,
            n: FULL_LOAD_SPEED.ships_n,
        },
        ships: n,
        speeds: vec![at(0.1), at(0.5), at(0.9)],
        lpp_edges_m,
        counts,
        warnings,
        fleet_toml,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::observe::ais::ShipType;

    fn ship(lpp_m: f64, speed_kn: f64) -> ShipSummary {
        ShipSummary {
            mmsi: 1,
            loa_m: lpp_m,
            lpp_m,
            ship_type: ShipType::Cargo,
            speed_kn,
            reports: 10,
        }
    }

    #[test]
    fn the_regression_by_hand() {
        // λ = 1, 2, 2.5 (10, 100, 316.23 m) with log10 V = 0.5, 0.9, 0.95:
        // Sxx = 7/6, Sxy = 11/30, slope 0.314286, intercept 0.207143;
        // residuals −0.021429, 0.064286, −0.042857, SD (1 degree of
        // freedom) 0.080178; the slope's half interval
        // t(1) · SD / √Sxx = 12.706 · 0.080178 / 1.080123 = 0.943176.
        let ships = [
            ship(10.0, 10f64.powf(0.5)),
            ship(100.0, 10f64.powf(0.9)),
            ship(10f64.powf(2.5), 10f64.powf(0.95)),
        ];
        let f = fit(&ships, "t").unwrap();
        let r = f.speed_regression;
        assert!((r.slope - 0.314_286).abs() < 1e-6, "{r:?}");
        assert!((r.intercept - 0.207_143).abs() < 1e-6, "{r:?}");
        assert!((r.sd - 0.080_178).abs() < 1e-6, "{r:?}");
        assert!(
            (r.slope_ci_high - r.slope - 0.943_176).abs() < 1e-5,
            "{r:?}"
        );
        assert!((r.slope - r.slope_ci_low - 0.943_176).abs() < 1e-5, "{r:?}");
        assert_eq!(r.n, 3);
        // Bins of 0.1 in λ from 1.0 to 2.6: 16 bins, one ship in the first,
        // the eleventh and the sixteenth.
        assert_eq!(f.counts.len(), 16);
        assert_eq!((f.counts[0], f.counts[10], f.counts[15]), (1, 1, 1));
        assert_eq!(f.counts.iter().sum::<u64>(), 3);
        assert!((f.lpp_edges_m[0] - 10.0).abs() < 1e-9);
        assert!(
            f.fleet_toml
                .contains("speed = { kind = \"fitted\", intercept = 0.207143, slope = 0.314286")
        );
        // The median length is the second, λ = 2: 10^(0.207143 + 0.628571)
        // = 10^0.835714 = 6.8504 kn fitted, 10^(0.520 + 0.576) = 12.4738 kn
        // by eq. 4.
        let median = f.speeds[1];
        assert!((median.lpp_m - 100.0).abs() < 1e-9, "{median:?}");
        assert!((median.fitted_kn - 6.8504).abs() < 1e-3, "{median:?}");
        assert!((median.eq4_kn - 12.4738).abs() < 1e-3, "{median:?}");
        assert_eq!(fit(&ships[..2], "t").unwrap_err(), FitError::TooFew(2));
        let same = [ship(50.0, 10.0), ship(50.0, 11.0), ship(50.0, 12.0)];
        assert_eq!(fit(&same, "t").unwrap_err(), FitError::OneLength);
    }
}
