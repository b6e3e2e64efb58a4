//! Steady drift in a crosswind: the drift angle at which the
//! hull's lateral force balances the wind's side force, and the wider path
//! the ship then sweeps.
//!
//! # The hull model
//! Linear sway damping of Clarke, Gedling & Hine (1983, "The application of
//! manoeuvring criteria in hull design using linear theory", Trans. RINA
//! 125): `Y′_v = −π (d/L)² (1 + 0.40 C_B B/d)`, non-dimensional on
//! `½ ρ_w L² V`. A ship sailing at `V` with drift `β` feels
//! `Y = ½ ρ_w L² V² |Y′_v| β` (small `β`). The side force of the wind is
//! `½ ρ_a U_r² A_L |C_Y(θ_r)|` (`docs/models.md` §3.1) at the relative wind speed
//! `U_r` and angle `θ_r`. Balance gives `β`. The rudder and the wind yaw
//! moment are not modelled (the ship is assumed to hold its course).
//!
//! # The swept width
//! A ship of length `L` and breadth `B` crabbing at `β` sweeps
//! `w = L sin β + B cos β`. Its blocking area's across-course semi-axis grows
//! by the extra width `w − B` (so two crabbing ships abreast keep the
//! clearance two straight ships have), and its bow keeps `(w − B)/2` more
//! from each bank.
//!
//! # References
//! Ueda et al. (`docs/models.md` References 3), §3.1; Clarke, Gedling and
//! Hine (1983), as cited above.

/// Sea-water density `ρ_w`, kg/m³.
pub const WATER_DENSITY_KG_M3: f64 = 1025.0;

/// Largest drift angle the linear model is used for, rad (30°).
pub const MAX_DRIFT_RAD: f64 = std::f64::consts::FRAC_PI_6;

/// The relative wind on a ship sailing at `ship_speed_mps` along its
/// heading, for a true wind of `wind_speed_mps` coming from `from_deg`
/// (measured from the bow, towards port). Returns `(U_r m/s, θ_r deg)`,
/// `θ_r` off the bow in `[0, 180]` (the side does not matter for drift).
///
/// ```
/// use fairway::model::wind::drift::relative_wind;
/// // A 10 m/s head wind on a ship at 5 m/s: 15 m/s from ahead.
/// let (u, theta) = relative_wind(10.0, 0.0, 5.0);
/// assert!((u - 15.0).abs() < 1e-12 && theta.abs() < 1e-9);
/// ```
pub fn relative_wind(wind_speed_mps: f64, from_deg: f64, ship_speed_mps: f64) -> (f64, f64) {
    let from = from_deg.to_radians();
    // The air moves towards −(cos, sin) of where it comes from; relative to
    // the ship it also moves back at the ship's speed.
    let (ax, ay) = (
        -wind_speed_mps * from.cos() - ship_speed_mps,
        -wind_speed_mps * from.sin(),
    );
    let speed = ax.hypot(ay);
    let theta = if speed == 0.0 {
        0.0
    } else {
        (-ay).atan2(-ax).to_degrees().abs()
    };
    (speed, theta)
}

/// `|Y′_v|` of Clarke et al.: `π (d/L)² (1 + 0.40 C_B B/d)`.
pub fn sway_derivative(lpp_m: f64, beam_m: f64, draught_m: f64, cb: f64) -> f64 {
    std::f64::consts::PI * (draught_m / lpp_m).powi(2) * (1.0 + 0.40 * cb * beam_m / draught_m)
}

/// Steady drift angle (rad) for a wind side force `side_force_n` on a hull
/// at `speed_mps`, capped at [`MAX_DRIFT_RAD`].
pub fn drift_angle_rad(side_force_n: f64, lpp_m: f64, speed_mps: f64, sway_derivative: f64) -> f64 {
    let damping =
        0.5 * WATER_DENSITY_KG_M3 * lpp_m * lpp_m * speed_mps * speed_mps * sway_derivative;
    if damping <= 0.0 {
        return MAX_DRIFT_RAD;
    }
    (side_force_n.abs() / damping).min(MAX_DRIFT_RAD)
}

/// Width swept by a hull `loa_m × beam_m` crabbing at `drift_rad`:
/// `L sin β + B cos β`.
///
/// ```
/// // 100 × 15 m at 5°: 100·0.087156 + 15·0.996195 = 23.659 m.
/// let w = fairway::model::wind::drift::swept_width_m(100.0, 15.0, 5f64.to_radians());
/// assert!((w - 23.659).abs() < 1e-3);
/// ```
pub fn swept_width_m(loa_m: f64, beam_m: f64, drift_rad: f64) -> f64 {
    loa_m * drift_rad.sin() + beam_m * drift_rad.cos()
}

/// A steady wind over the fairway.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SteadyWind {
    /// True wind speed, m/s.
    pub speed_mps: f64,
    /// Direction it comes from, degrees from the fairway axis towards `+y`.
    pub from_deg: f64,
    /// Windage type of every ship (Table 6).
    pub ship_type: crate::model::wind::ShipType,
    /// Coefficient method.
    pub method: crate::model::wind::Method,
}

/// How a steady wind changes one ship .
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct WindEffect {
    /// Relative wind speed, m/s.
    pub relative_speed_mps: f64,
    /// Relative wind angle off the bow, degrees.
    pub relative_angle_deg: f64,
    /// Steady drift angle, degrees.
    pub drift_deg: f64,
    /// Width swept by the hull, m.
    pub swept_width_m: f64,
    /// Extra swept width over the breadth, m: added to `s`; half of it to the
    /// bank clearance.
    pub extra_width_m: f64,
    /// Whether the drift reached [`MAX_DRIFT_RAD`], the largest angle the
    /// linear model is used for: the ship would drift more, and sweep more.
    pub drift_capped: bool,
}

/// Draught as a fraction of moulded depth, for the hull model (an
/// assumption: Table 2 gives depth, not draught).
pub const DRAUGHT_OVER_DEPTH: f64 = 0.75;
/// Block coefficient assumed for the hull model.
pub const BLOCK_COEFFICIENT: f64 = 0.7;

/// The main dimensions of a hull, as the drift model needs them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HullDimensions {
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Length overall, m.
    pub loa_m: f64,
    /// Moulded breadth, m.
    pub breadth_m: f64,
    /// Moulded depth, m.
    pub depth_m: f64,
}

/// The wind's effect on a hull of the given dimensions at `speed_mps`.
pub fn wind_effect(wind: &SteadyWind, p: &HullDimensions, speed_mps: f64) -> WindEffect {
    use crate::model::wind::{AIR_DENSITY_KG_M3, coefficients};
    let (u_r, theta_r) = relative_wind(wind.speed_mps, wind.from_deg, speed_mps);
    let cy = coefficients(wind.ship_type, wind.method, theta_r).cy.abs();
    let lateral_area_m2 = wind.ship_type.parameters().lateral_area_ratio * p.loa_m * p.loa_m / 2.0;
    let side_force_n = 0.5 * AIR_DENSITY_KG_M3 * u_r * u_r * lateral_area_m2 * cy;
    let draught_m = DRAUGHT_OVER_DEPTH * p.depth_m;
    let yv = sway_derivative(p.lpp_m, p.breadth_m, draught_m, BLOCK_COEFFICIENT);
    let drift = drift_angle_rad(side_force_n, p.lpp_m, speed_mps, yv);
    let swept = swept_width_m(p.loa_m, p.breadth_m, drift);
    WindEffect {
        relative_speed_mps: u_r,
        relative_angle_deg: theta_r,
        drift_deg: drift.to_degrees(),
        swept_width_m: swept,
        extra_width_m: swept - p.breadth_m,
        drift_capped: drift >= MAX_DRIFT_RAD,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_relative_wind_adds_the_ships_own_speed_by_hand() {
        // 10 m/s on a ship at 5 m/s. From ahead: 15 m/s at 0°. From astern:
        // 5 m/s at 180°. From 60° off the bow: the air moves by
        // (−10 cos 60° − 5, −10 sin 60°) = (−10, −8.6603) relative to the
        // ship, 13.2288 m/s from atan2(8.6603, 10) = 40.893° off the bow.
        let (u, theta) = relative_wind(10.0, 0.0, 5.0);
        assert!(
            (u - 15.0).abs() < 1e-12 && theta.abs() < 1e-9,
            "{u} {theta}"
        );
        let (u, theta) = relative_wind(10.0, 180.0, 5.0);
        assert!(
            (u - 5.0).abs() < 1e-12 && (theta - 180.0).abs() < 1e-9,
            "{u} {theta}"
        );
        let (u, theta) = relative_wind(10.0, 60.0, 5.0);
        assert!((u - 13.228_757).abs() < 1e-6, "{u}");
        assert!((theta - 40.893_395).abs() < 1e-6, "{theta}");
    }

    #[test]
    fn a_beam_wind_widens_a_cargo_ship_by_hand_worked_numbers() {
        // Wind 15 m/s from the beam on a ship at 5 m/s: relative wind
        // √(15² + 5²) = 15.8114 m/s at atan2(15, 5) = 71.565° off the bow,
        // where Ueda's absolute-max C_Y of a loaded cargo ship (engine
        // amidships) is 0.879847. A_L = 0.111 · 105²/2 = 611.89 m²; side
        // force ½ · 1.206 · 15.8114² · 611.89 · 0.879847 = 81 158.9 N.
        // Hull 100 m (LOA 105 m), B 16 m, d = 0.75 · 8 = 6 m, C_B 0.7:
        // |Y′_v| = π (6/100)² (1 + 0.40 · 0.7 · 16/6) = 0.0197543; drift
        // β = 81 158.9 / (½ · 1025 · 100² · 5² · 0.0197543) = 0.0320656 rad
        // = 1.83722°; swept 105 sin β + 16 cos β = 19.3581 m, 3.3581 m more
        // than the breadth.
        let wind = SteadyWind {
            speed_mps: 15.0,
            from_deg: 90.0,
            ship_type: crate::model::wind::ShipType::CargoMidshipLoaded,
            method: crate::model::wind::Method::UedaAbsmax,
        };
        let hull = HullDimensions {
            lpp_m: 100.0,
            loa_m: 105.0,
            breadth_m: 16.0,
            depth_m: 8.0,
        };
        let e = wind_effect(&wind, &hull, 5.0);
        assert!((e.relative_speed_mps - 15.811_388).abs() < 1e-6);
        assert!((e.relative_angle_deg - 71.565_051).abs() < 1e-6);
        assert!((e.drift_deg - 1.837_225).abs() < 1e-5, "{}", e.drift_deg);
        assert!(
            (e.swept_width_m - 19.358_09).abs() < 1e-4,
            "{}",
            e.swept_width_m
        );
        assert!((e.extra_width_m - 3.358_09).abs() < 1e-4);
    }

    #[test]
    fn no_wind_no_drift_and_more_wind_more_drift() {
        let yv = sway_derivative(100.0, 15.0, 6.0, 0.7);
        assert_eq!(drift_angle_rad(0.0, 100.0, 6.0, yv), 0.0);
        let force = |u: f64| 0.5 * 1.206 * u * u * 800.0 * 0.9;
        let (a, b) = (
            drift_angle_rad(force(10.0), 100.0, 6.0, yv),
            drift_angle_rad(force(20.0), 100.0, 6.0, yv),
        );
        assert!(b > a && a > 0.0);
        // Linear in the force: four times the force, four times the angle (uncapped).
        assert!((b / a - 4.0).abs() < 1e-12);
    }

    #[test]
    fn balance_by_hand() {
        // L = 100, B = 15, d = 6, C_B = 0.7: |Y′_v| = π·0.0036·(1 + 0.4·0.7·2.5) = 0.019226.
        // V = 6 m/s: damping = 0.5·1025·10⁴·36·0.019226 = 3.5472e6 N/rad; F = 1e5 N → β = 0.028191.
        let yv = sway_derivative(100.0, 15.0, 6.0, 0.7);
        assert!((yv - 0.019_226).abs() < 1e-6);
        assert!((drift_angle_rad(1e5, 100.0, 6.0, yv) - 0.028_191).abs() < 1e-5);
    }

    #[test]
    fn beam_wind_comes_from_forward_of_the_beam() {
        // 10 m/s from port-beam on a ship at 5 m/s: U_r = √125, θ_r = atan2(10, 5) = 63.43°.
        let (u, theta) = relative_wind(10.0, 90.0, 5.0);
        assert!((u - 125f64.sqrt()).abs() < 1e-12);
        assert!((theta - 63.434_95).abs() < 1e-4);
        // The other side gives the same relative angle off the bow.
        assert!((relative_wind(10.0, -90.0, 5.0).1 - theta).abs() < 1e-9);
    }
}
