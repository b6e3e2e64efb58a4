//! The Japanese technical-standard formula for wind forces (`docs/models.md`
//! §3.4, Hughes / Iwai, eq. 4–18).
//!
//! # References
//! Ueda et al. (`docs/models.md` References 3), §3.4.

use super::{Coefficients, fold};

/// Ship classes of the technical-standard formula.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StandardClass {
    /// Eq. 5.
    Cargo,
    /// Eq. 6.
    Passenger,
    /// Eq. 7.
    Tanker,
}

/// `C_w(θ)`, eq. 5–7.
pub fn standard_cw(class: StandardClass, angle_deg: f64) -> f64 {
    let t = angle_deg.to_radians();
    let [c0, c2, c4, c6] = match class {
        StandardClass::Cargo => [1.325, 0.050, 0.350, 0.175],
        StandardClass::Passenger => [1.142, 0.142, 0.367, 0.133],
        StandardClass::Tanker => [1.200, 0.083, 0.250, 0.177],
    };
    c0 - c2 * (2.0 * t).cos() - c4 * (4.0 * t).cos() - c6 * (6.0 * t).cos()
}

/// Direction `φ` (degrees) of the resultant, Iwai's eq. 11 for
/// `0 ≤ θ ≤ 90°` and mirrored about 90° (`φ(θ) = 180° − φ(180° − θ)`).
pub fn standard_phi_deg(angle_deg: f64) -> f64 {
    let iwai = |a: f64| {
        let u = 1.0 - a / 90.0;
        (1.0 - 0.15 * u - 0.80 * u * u) * 90.0
    };
    if angle_deg <= 90.0 {
        iwai(angle_deg)
    } else {
        180.0 - iwai(180.0 - angle_deg)
    }
}

/// The technical-standard coefficients (eq. 4–7, 11, 14–18) for a ship of
/// class `class` with `A_L / A_T = lateral_over_transverse`.
///
/// ```
/// use fairway::model::wind::{StandardClass, standard};
/// // Cargo, beam wind: C_w = 1.325 + 0.050 − 0.350 + 0.175 = 1.2, φ = 90°:
/// // C_Y = 1.2, C_X = 0, C_N = 1.2 (0.5 − 0.291 − 0.207) = 0.0024.
/// let c = standard(StandardClass::Cargo, 4.0, 90.0);
/// assert!((c.cy - 1.2).abs() < 1e-12 && c.cx.abs() < 1e-12);
/// assert!((c.cn - 0.0024).abs() < 1e-12);
/// ```
pub fn standard(
    class: StandardClass,
    lateral_over_transverse: f64,
    angle_deg: f64,
) -> Coefficients {
    let (a, sign) = fold(angle_deg);
    let t = a.to_radians();
    let phi = standard_phi_deg(a).to_radians();
    let (at, al) = (1.0, lateral_over_transverse);
    let projected = standard_cw(class, a) * (at * t.cos().powi(2) + al * t.sin().powi(2));
    let point = 0.291 + 0.0023 * a;
    Coefficients {
        angle_deg,
        cx: projected * phi.cos() / at,
        cy: sign * projected * phi.sin() / al,
        cn: sign * projected * phi.sin() * (0.5 - point) / al,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cargo_coefficient_by_hand() {
        // Eq. 5: 1.325 − 0.050 cos 2θ − 0.350 cos 4θ − 0.175 cos 6θ.
        // θ = 0: 1.325 − 0.575 = 0.75; θ = 30°: 1.325 − 0.025 + 0.175 +
        // 0.175 = 1.65; θ = 90°: 1.325 + 0.050 − 0.350 + 0.175 = 1.2.
        for (angle_deg, cw) in [(0.0, 0.75), (30.0, 1.65), (90.0, 1.2)] {
            let got = standard_cw(StandardClass::Cargo, angle_deg);
            assert!((got - cw).abs() < 1e-12, "{angle_deg}: {got}");
        }
    }

    #[test]
    fn iwai_direction_by_hand() {
        // θ = 45°: u = 0.5, φ = (1 − 0.075 − 0.2) · 90 = 65.25°; mirrored
        // about 90° at 135°: 114.75°.
        assert!((standard_phi_deg(45.0) - 65.25).abs() < 1e-12);
        assert!((standard_phi_deg(135.0) - 114.75).abs() < 1e-12);
    }

    #[test]
    fn coefficients_above_one_by_hand() {
        // Cargo at 45°, A_L/A_T = 3: C_w = 1.325 + 0.350 = 1.675 (cos 2θ and
        // cos 6θ vanish), projected C_w (cos² + 3 sin²) = 1.675 · 2 = 3.35;
        // φ = 65.25°: C_X = 3.35 cos φ = 1.40251, C_Y = 3.35 sin φ / 3 =
        // 1.01409.
        let c = standard(StandardClass::Cargo, 3.0, 45.0);
        assert!((c.cx - 1.402_510).abs() < 1e-6, "{}", c.cx);
        assert!((c.cy - 1.014_093).abs() < 1e-6, "{}", c.cy);
    }

    #[test]
    fn the_formula_weighs_the_areas_by_cos_and_sin_squared() {
        // At 60°, cos² = 0.25 and sin² = 0.75: the projected area for
        // A_L/A_T = 2 is 0.25 + 1.5 = 1.75, for 4 it is 3.25; C_X · A_T
        // scales with it, all else equal.
        let (a, b) = (
            standard(StandardClass::Cargo, 2.0, 60.0),
            standard(StandardClass::Cargo, 4.0, 60.0),
        );
        assert!(
            (a.cx / b.cx - 1.75 / 3.25).abs() < 1e-12,
            "{} {}",
            a.cx,
            b.cx
        );
        // The centre of pressure at 0.291 + 0.0023 · 60 = 0.429 of the
        // length: C_N / C_Y = 0.5 − 0.429 = 0.071.
        assert!((a.cn / a.cy - 0.071).abs() < 1e-12);
    }
}
