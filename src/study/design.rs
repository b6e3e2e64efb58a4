//! Designer tools (`fairway rudder`, `fairway manoeuvre`): the rudder-area
//! rules and the standard manoeuvres of `docs/models.md` §2, with every input
//! echoed next to its result. Field names are the JSON contract.

use serde::Serialize;

use crate::model::domain::{self, Bounds};
use crate::model::manoeuvring::manoeuvre::{
    ManoeuvreShip, TurningCircle, ZigZag, default_indices, turning_circle, zigzag,
};
use crate::model::manoeuvring::nomoto::{FirstOrder, norrbin_p};
use crate::model::manoeuvring::path_following::{Autopilot, Bend, steady_rudder_rad, track_bend};
use crate::model::manoeuvring::rudder::{
    Hull, NkInputs, dnv, murahashi_yamada_stability, murahashi_yamada_turning, nk,
};
use crate::model::manoeuvring::steering::{RULE_TIME_S, rule_rate_deg_per_s};
use crate::model::regression::{ADVANCE, TACTICAL_DIAMETER, TRANSFER, TURNING_RADIUS};
use crate::model::traffic::speed::regression_speed_kn;
use crate::model::units::{kn_to_mps, lambda_from_lpp};

/// Flow-straightening coefficient `γ` of eq. 2 when none is given. The
/// paper gives no value; 0.5 is an assumption, reported with every result.
pub const DEFAULT_GAMMA: f64 = 0.5;

/// Murahashi–Yamada results.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MurahashiYamada {
    /// Course-stability requirement, eq. 2; `None` when eq. 2 gives no
    /// positive area (the hull is course-stable with any rudder).
    pub stability: Option<f64>,
    /// Turning requirement, eq. 3.
    pub turning: f64,
    /// The larger of the two.
    pub required: f64,
    /// `γ` used in eq. 2.
    pub gamma: f64,
}

/// `fairway rudder`: `A_R / (L d)` by each rule.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RudderReport {
    /// The hull.
    pub hull: Hull,
    /// `p = B C_B / d`.
    pub p: f64,
    /// `k = 2 d / L`.
    pub k: f64,
    /// DNV 1964, eq. 1.
    pub dnv: f64,
    /// Murahashi–Yamada, eq. 2–3.
    pub murahashi_yamada: MurahashiYamada,
    /// NK proposal inputs, when given.
    pub nk_inputs: Option<NkInputs>,
    /// NK proposal at the rule's 28 s, eq. 4–7 (absent without its inputs,
    /// or when no area allows 28 s).
    pub nk: Option<f64>,
}

impl RudderReport {
    /// Evaluates every rule.
    pub fn new(hull: Hull, gamma: f64, nk_inputs: Option<NkInputs>) -> Self {
        let stability = Some(murahashi_yamada_stability(&hull, gamma)).filter(|a| *a > 0.0);
        let turning = murahashi_yamada_turning(&hull);
        Self {
            p: hull.p(),
            k: hull.k(),
            dnv: dnv(&hull),
            murahashi_yamada: MurahashiYamada {
                stability,
                turning,
                required: stability.unwrap_or(0.0).max(turning),
                gamma,
            },
            nk: nk_inputs.as_ref().and_then(|i| nk(&hull, i, RULE_TIME_S)),
            nk_inputs,
            hull,
        }
    }
}

/// Fujii's Table 2 values for the same ship, to compare with.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Table2Turning {
    /// Advance `D_A`, m.
    pub advance_m: f64,
    /// Transfer `D_t`, m.
    pub transfer_m: f64,
    /// Tactical diameter `D_T`, m.
    pub tactical_diameter_m: f64,
    /// Steady turning radius `D_p`, m.
    pub turning_radius_m: f64,
}

/// `fairway manoeuvre`: turning circle and zig-zag of one ship.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ManoeuvreReport {
    /// Length, m.
    pub lpp_m: f64,
    /// Speed, kn.
    pub speed_kn: f64,
    /// `K′`.
    pub k_prime: f64,
    /// `T′`.
    pub t_prime: f64,
    /// Where `K′`, `T′` came from.
    pub indices_source: &'static str,
    /// `K`, 1/s.
    pub k_per_s: f64,
    /// `T`, s.
    pub t_s: f64,
    /// Norrbin's P (eq. 8).
    pub norrbin_p: f64,
    /// Steering-gear rate, °/s.
    pub rudder_rate_deg_per_s: f64,
    /// The turning circle (its fields inline in the JSON).
    #[serde(flatten)]
    pub turning: TurningCircle,
    /// 10°/10° zig-zag.
    pub zigzag: ZigZag,
    /// Fujii's Table 2 turning values for this length (medians).
    pub table2: Table2Turning,
    /// The autopilot following a bend, if one was asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bend: Option<BendReport>,
}

/// The ship's autopilot following a lane through one bend
/// (`docs/models.md` §2.7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BendReport {
    /// The lane's radius, m.
    pub radius_m: f64,
    /// Its turn, degrees (positive to port).
    pub turn_deg: f64,
    /// The steady rudder of that radius, `L / (K′ ρ)`, degrees.
    pub steady_rudder_deg: f64,
    /// The lag distance `V T` (the wheel-over point ahead), m.
    pub lag_distance_m: f64,
    /// Farthest the bow strays to port of the lane, m.
    pub port_m: f64,
    /// Farthest it strays to starboard, m.
    pub starboard_m: f64,
    /// Width the bow's track sweeps about the lane, m.
    pub swept_m: f64,
    /// Largest heading off the lane's tangent, degrees.
    pub max_heading_deg: f64,
    /// Largest rudder angle, degrees.
    pub max_rudder_deg: f64,
    /// Whether the rudder went hard over: tighter than the ship can steer
    /// with rudder to spare.
    pub hard_over: bool,
    /// Whether the ship came back onto its lane.
    pub settled: bool,
}

impl BendReport {
    /// `model` at `speed_mps` through a bend of `radius_m` turning by
    /// `turn_deg`, under the engine's autopilot.
    pub fn new(
        model: &FirstOrder,
        speed_mps: f64,
        radius_m: f64,
        turn_deg: f64,
    ) -> Result<Self, DesignError> {
        let radius_m = within("--bend-radius-m", radius_m, domain::BEND_RADIUS_M)?;
        let turn_deg = within("--turn-deg", turn_deg, domain::BEND_TURN_DEG)?;
        if turn_deg == 0.0 {
            return Err(DesignError::OutsideModel(
                "--turn-deg 0 is a straight lane, not a bend: give the bend's turn (positive to \
                 port, negative to starboard)"
                    .to_string(),
            ));
        }
        let pilot = Autopilot::standard();
        let steady_rudder_deg = steady_rudder_rad(model, speed_mps, radius_m).to_degrees();
        let limit_deg = pilot.max_rudder_rad.to_degrees();
        if steady_rudder_deg > limit_deg {
            // ρ = V / (K δ_max): the tightest lane the rudder can hold.
            let tightest_m = speed_mps / (model.k_per_s * pilot.max_rudder_rad);
            return Err(DesignError::OutsideModel(format!(
                "a lane of radius {radius_m} m needs a steady rudder of {steady_rudder_deg:.1}° \
                 (V/(K ρ)), past the rudder's limit of {limit_deg:.0}°: the tightest lane this \
                 ship can hold is {:.1} m; give a larger --bend-radius-m",
                (tightest_m * 10.0).ceil() / 10.0
            )));
        }
        let bend = Bend {
            radius_m,
            turn_rad: turn_deg.to_radians(),
        };
        let t = track_bend(model, speed_mps, &bend, &pilot);
        Ok(Self {
            radius_m,
            turn_deg,
            steady_rudder_deg,
            lag_distance_m: speed_mps * model.t_s,
            port_m: t.port_m,
            starboard_m: t.starboard_m,
            swept_m: t.swept_m(),
            max_heading_deg: t.max_heading_rad.to_degrees(),
            max_rudder_deg: t.max_rudder_rad.to_degrees(),
            hard_over: t.hard_over,
            settled: t.settled,
        })
    }
}

/// Why a manoeuvre cannot be simulated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    /// An input lies outside its range.
    #[error("{name} {message}")]
    OutOfRange {
        /// Which input.
        name: &'static str,
        /// The range and the value.
        message: String,
    },
    /// The model gives a result that is not a positive length for these
    /// inputs: they lie outside the range where it means something.
    #[error("{0}")]
    OutsideModel(String),
    /// Only one of K′ and T′ was given.
    #[error("give both --k-prime and --t-prime, or neither (for the Table 2 fit)")]
    HalfIndices,
    /// Some but not all of the NK proposal's inputs were given.
    #[error(
        "the NK rule needs all of --speed-kn, --propeller-diameter, --rudder-height and --aspect-ratio"
    )]
    PartialNk,
}

/// The NK proposal's inputs: all four, or none.
///
/// ```
/// use fairway::study::design::{DesignError, nk_inputs};
/// assert_eq!(nk_inputs(None, None, None, None), Ok(None));
/// assert_eq!(nk_inputs(Some(14.0), None, None, None), Err(DesignError::PartialNk));
/// assert!(nk_inputs(Some(14.0), Some(4.0), Some(5.0), Some(1.5)).unwrap().is_some());
/// ```
pub fn nk_inputs(
    speed_kn: Option<f64>,
    propeller_diameter_m: Option<f64>,
    rudder_height_m: Option<f64>,
    aspect_ratio: Option<f64>,
) -> Result<Option<NkInputs>, DesignError> {
    match (
        speed_kn,
        propeller_diameter_m,
        rudder_height_m,
        aspect_ratio,
    ) {
        (Some(speed_kn), Some(d), Some(h), Some(aspect)) => Ok(Some(NkInputs {
            speed_kn: within("--speed-kn", speed_kn, domain::SPEED_KN)?,
            propeller_diameter_m: within("--propeller-diameter", d, domain::PROPELLER_DIAMETER_M)?,
            rudder_height_m: within("--rudder-height", h, domain::RUDDER_HEIGHT_M)?,
            aspect_ratio: within("--aspect-ratio", aspect, domain::ASPECT_RATIO)?,
        })),
        (None, None, None, None) => Ok(None),
        _ => Err(DesignError::PartialNk),
    }
}

/// `(K′, T′)` given together, or neither (the Table 2 fit).
pub fn indices(
    k_prime: Option<f64>,
    t_prime: Option<f64>,
) -> Result<Option<(f64, f64)>, DesignError> {
    match (k_prime, t_prime) {
        (Some(k), Some(t)) => Ok(Some((k, t))),
        (None, None) => Ok(None),
        _ => Err(DesignError::HalfIndices),
    }
}

/// `value` if it lies in `bounds`, else an error naming the flag.
pub fn within(name: &'static str, value: f64, bounds: Bounds) -> Result<f64, DesignError> {
    bounds
        .check(value)
        .map_err(|message| DesignError::OutOfRange { name, message })
}

impl ManoeuvreReport {
    /// Simulates the turning circle at `rudder_deg` and a 10°/10° zig-zag;
    /// and, given `(radius_m, turn_deg)`, the autopilot following a bend.
    pub fn new(
        lpp_m: f64,
        indices: Option<(f64, f64)>,
        speed_kn: Option<f64>,
        rudder_deg: f64,
        bend: Option<(f64, f64)>,
    ) -> Result<Self, DesignError> {
        within("--lpp", lpp_m, domain::LPP_M)?;
        within("--rudder-deg", rudder_deg, domain::RUDDER_DEG)?;
        let speed_kn = within(
            "--speed-kn",
            speed_kn.unwrap_or_else(|| regression_speed_kn(lpp_m)),
            domain::SPEED_KN,
        )?;
        let ((k_prime, t_prime), indices_source) = match indices {
            Some((k, t)) => (
                (
                    within("--k-prime", k, domain::K_PRIME)?,
                    within("--t-prime", t, domain::T_PRIME)?,
                ),
                "given",
            ),
            None => (
                default_indices(lpp_m),
                "fitted to Fujii Table 2: D_A, D_t, D_T at 35°, the largest log error made least (eq. 4 speed); D_p not fitted",
            ),
        };
        let ship = ManoeuvreShip {
            lpp_m,
            speed_mps: kn_to_mps(speed_kn),
            k_prime,
            t_prime,
            rudder_rate_deg_per_s: rule_rate_deg_per_s(),
        };
        let model = ship.model();
        let lambda = lambda_from_lpp(lpp_m);
        let turning = turning_circle(&ship, rudder_deg);
        let zigzag = zigzag(&ship, 10.0, 10.0);
        for (what, value) in [
            ("advance", turning.advance_m),
            ("transfer", turning.transfer_m),
            ("tactical diameter", turning.tactical_diameter_m),
            ("steady radius", turning.steady_radius_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(DesignError::OutsideModel(format!(
                    "the K–T model gives a {what} of {value} m for K′ {k_prime}, T′ {t_prime} at \
                     {speed_kn} kn: these inputs lie outside the range where it is meaningful"
                )));
            }
        }
        let overshoots = [zigzag.first_overshoot_deg, zigzag.second_overshoot_deg];
        if overshoots.iter().any(|o| !o.is_finite()) {
            return Err(DesignError::OutsideModel(format!(
                "the 10°/10° zig-zag does not complete for K′ {k_prime}, T′ {t_prime} at {speed_kn} kn"
            )));
        }
        Ok(Self {
            lpp_m,
            speed_kn,
            k_prime,
            t_prime,
            indices_source,
            k_per_s: model.k_per_s,
            t_s: model.t_s,
            norrbin_p: norrbin_p(k_prime, t_prime),
            rudder_rate_deg_per_s: ship.rudder_rate_deg_per_s,
            turning,
            zigzag,
            table2: Table2Turning {
                advance_m: ADVANCE.median(lambda),
                transfer_m: TRANSFER.median(lambda),
                tactical_diameter_m: TACTICAL_DIAMETER.median(lambda),
                turning_radius_m: TURNING_RADIUS.median(lambda),
            },
            bend: bend
                .map(|(radius_m, turn_deg)| {
                    BendReport::new(&model, ship.speed_mps, radius_m, turn_deg)
                })
                .transpose()?,
        })
    }
}

/// Checks a hull's inputs against their ranges ([`crate::model::domain`]),
/// and its proportions `L/B` and `B/d` against those of the displacement
/// hulls the rules were made for (`docs/models.md` §2.4).
///
/// ```
/// use fairway::study::design::hull;
/// assert!(hull(140.0, 20.0, 8.0, 0.7).is_ok());
/// assert_eq!(
///     hull(1.0, 100.0, 50.0, 0.7).unwrap_err().to_string(),
///     "--lpp / --beam must be from 3 to 12, got 0.01 (L 1 m, B 100 m): the rudder rules were \
///      made for displacement hulls of these proportions"
/// );
/// ```
pub fn hull(lpp_m: f64, beam_m: f64, draught_m: f64, cb: f64) -> Result<Hull, DesignError> {
    let hull = Hull {
        lpp_m: within("--lpp", lpp_m, domain::LPP_M)?,
        beam_m: within("--beam", beam_m, domain::BEAM_M)?,
        draught_m: within("--draught", draught_m, domain::DRAUGHT_M)?,
        cb: within("--cb", cb, domain::BLOCK_COEFFICIENT)?,
    };
    let ratio = |name: &'static str, value: f64, bounds: Bounds, what: String| {
        bounds
            .check(value)
            .map(|_| ())
            .map_err(|message| DesignError::OutOfRange {
                name,
                message: format!(
                    "{message} ({what}): the rudder rules were made for displacement hulls of \
                     these proportions"
                ),
            })
    };
    ratio(
        "--lpp / --beam",
        lpp_m / beam_m,
        domain::LENGTH_OVER_BEAM,
        format!("L {lpp_m} m, B {beam_m} m"),
    )?;
    ratio(
        "--beam / --draught",
        beam_m / draught_m,
        domain::BEAM_OVER_DRAUGHT,
        format!("B {beam_m} m, d {draught_m} m"),
    )?;
    Ok(hull)
}
