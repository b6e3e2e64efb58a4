//! Isherwood's regression of wind-force coefficients (`docs/models.md`
//! §3.2, eq. 20–22, Tables 3–5), with its `± 1.96 SE` term.
//!
//! # References
//! R. M. Isherwood, "Wind resistance of merchant ships", RINA 1972, as
//! restated by Ueda et al. (`docs/models.md` References 3, 4).

use super::tables::{ISHERWOOD_CN, ISHERWOOD_CX, ISHERWOOD_CY};
use super::{Coefficients, ShipParameters, fold};

/// Which of `± 1.96 SE` to add to Isherwood's regression.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum SeTerm {
    /// `+ 1.96 SE`.
    Plus,
    /// `− 1.96 SE`.
    Minus,
    /// No SE term.
    Zero,
    /// Whichever of `± 1.96 SE` gives the larger `|C|` (recommended).
    #[value(name = "absmax")]
    AbsMax,
}

fn with_se(value: f64, se: f64, term: SeTerm) -> f64 {
    let band = 1.96 * se;
    match term {
        SeTerm::Plus => value + band,
        SeTerm::Minus => value - band,
        SeTerm::Zero => value,
        SeTerm::AbsMax => {
            if (value + band).abs() >= (value - band).abs() {
                value + band
            } else {
                value - band
            }
        }
    }
}

/// Isherwood's regression at a tabulated angle row `k` (`θ = 10k°`).
fn isherwood_row(p: &ShipParameters, k: usize, term: SeTerm) -> (f64, f64, f64) {
    let x = [
        1.0,
        p.lateral_area_ratio,
        p.transverse_area_ratio,
        p.loa_over_b,
        p.perimeter_over_loa,
        p.centroid_over_loa,
    ];
    let dot = |c: &[f64]| x.iter().zip(c).map(|(a, b)| a * b).sum::<f64>();
    let a = &ISHERWOOD_CX[k];
    let cx = dot(&a[1..7]) + a[7] * p.masts;
    let cx = with_se(cx, a[8], term);
    // C_Y and C_N have no 0° or 180° rows: they are 0 there.
    let (cy, cn) = if k == 0 || k == 18 {
        (0.0, 0.0)
    } else {
        let b = &ISHERWOOD_CY[k - 1];
        let cy = with_se(dot(&b[1..7]) + b[7] * p.superstructure_ratio, b[8], term);
        let c = &ISHERWOOD_CN[k - 1];
        let cn = with_se(dot(&c[1..7]), c[7], term);
        (cy, cn)
    };
    (cx, cy, cn)
}

/// Isherwood's coefficients (eq. 20–22) for parameters `p` at any angle:
/// evaluated at the tabulated 10° steps and interpolated linearly.
///
/// ```
/// use fairway::model::wind::{ShipType, SeTerm, isherwood};
/// // Ferry, head wind, SE = 0: 2.152 − 5.000·0.192 + 0.243·1.950 − 0.164·7.660 = 0.40961.
/// let c = isherwood(&ShipType::Ferry.parameters(), 0.0, SeTerm::Zero);
/// assert!((c.cx - 0.409_61).abs() < 1e-5);
/// ```
pub fn isherwood(p: &ShipParameters, angle_deg: f64, term: SeTerm) -> Coefficients {
    let (a, sign) = fold(angle_deg);
    let k = ((a / 10.0).floor() as usize).min(17);
    let f = (a - 10.0 * k as f64) / 10.0;
    let (x0, y0, n0) = isherwood_row(p, k, term);
    let (x1, y1, n1) = isherwood_row(p, k + 1, term);
    Coefficients {
        angle_deg,
        cx: x0 + f * (x1 - x0),
        cy: sign * (y0 + f * (y1 - y0)),
        cn: sign * (n0 + f * (n1 - n0)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_absmax_se_term_moves_a_coefficient_away_from_zero() {
        // 1.96 · 0.1 = 0.196: 0.3 becomes 0.496 and −0.5 becomes −0.696
        // (not −0.304); at 0 both are as large, and + is taken.
        assert!((with_se(0.3, 0.1, SeTerm::AbsMax) - 0.496).abs() < 1e-12);
        assert!((with_se(-0.5, 0.1, SeTerm::AbsMax) + 0.696).abs() < 1e-12);
        assert!((with_se(0.0, 0.1, SeTerm::AbsMax) - 0.196).abs() < 1e-12);
        assert!((with_se(-0.5, 0.1, SeTerm::Plus) + 0.304).abs() < 1e-12);
        assert!((with_se(-0.5, 0.1, SeTerm::Minus) + 0.696).abs() < 1e-12);
        assert_eq!(with_se(-0.5, 0.1, SeTerm::Zero), -0.5);
    }
}
