//! Ueda's Fourier formulas for wind-force coefficients (`docs/models.md`
//! §3.3, eq. 24–26, Tables 11–16).
//!
//! # References
//! Ueda et al. (`docs/models.md` References 3).

use super::tables::{
    UEDA_ABSMAX_CN, UEDA_ABSMAX_CX, UEDA_ABSMAX_CY, UEDA_SE0_CN, UEDA_SE0_CX, UEDA_SE0_CY,
};
use super::{Coefficients, ShipType};

/// Which of Ueda's two Fourier sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum UedaSet {
    /// "Absolute-max" (Tables 11–13), recommended.
    AbsMax,
    /// "SE = 0" (Tables 14–16), the mean.
    Se0,
}

/// Ueda's Fourier formulas (eq. 24–26) for Table 6 type `ship`:
/// `C_X = β0 + Σ βn cos nθ`, `C_Y = Σ βn sin nθ`, `C_N = Σ βn sin nθ`.
///
/// ```
/// use fairway::model::wind::{ShipType, UedaSet, ueda};
/// // Tug, absolute-max, beam wind: C_Y = 1.019 − 0.076 − 0.021 = 0.922 (sin nθ at 90°: 1, 0, −1, 0, 1, 0).
/// let c = ueda(ShipType::Tug, UedaSet::AbsMax, 90.0);
/// assert!((c.cy - 0.922).abs() < 1e-9);
/// ```
pub fn ueda(ship: ShipType, set: UedaSet, angle_deg: f64) -> Coefficients {
    let (x, y, n) = match set {
        UedaSet::AbsMax => (&UEDA_ABSMAX_CX, &UEDA_ABSMAX_CY, &UEDA_ABSMAX_CN),
        UedaSet::Se0 => (&UEDA_SE0_CX, &UEDA_SE0_CY, &UEDA_SE0_CN),
    };
    let row = ship.row();
    let t = angle_deg.to_radians();
    let series =
        |b: &[f64; 7], f: fn(f64) -> f64| (1..7).map(|k| b[k] * f(k as f64 * t)).sum::<f64>();
    Coefficients {
        angle_deg,
        cx: x[row][0] + series(&x[row], f64::cos),
        cy: series(&y[row], f64::sin),
        cn: series(&n[row], f64::sin),
    }
}
