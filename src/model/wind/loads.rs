//! The ship types and their parameters, the choice of method, the
//! coefficients by method and the loads they give.

use super::{SeTerm, StandardClass, UedaSet, isherwood, standard, ueda};
use crate::model::wind::tables::TABLE_6;

/// Air density `ρ_a`, kg/m³ (0.123 kgf·s²/m⁴).
pub const AIR_DENSITY_KG_M3: f64 = 1.206;

/// The ship types of Table 6, in its row order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShipType {
    /// 1: passenger ship / car ferry.
    Ferry,
    /// 2: general cargo, engine amidships, loaded.
    CargoMidshipLoaded,
    /// 3: general cargo, engine amidships, ballast.
    CargoMidshipBallast,
    /// 4: general cargo, engine aft, loaded.
    CargoAftLoaded,
    /// 5: general cargo, engine aft, ballast.
    CargoAftBallast,
    /// 6: tanker / ore carrier, bridge amidships, loaded.
    TankerMidshipLoaded,
    /// 7: tanker / ore carrier, bridge amidships, ballast.
    TankerMidshipBallast,
    /// 8: tanker / ore carrier, bridge aft, loaded.
    TankerAftLoaded,
    /// 9: tanker / ore carrier, bridge aft, ballast.
    TankerAftBallast,
    /// 10: trawler.
    Trawler,
    /// 11: tug.
    Tug,
}

impl ShipType {
    /// Every type, in Table 6 order.
    pub const ALL: [ShipType; 11] = [
        Self::Ferry,
        Self::CargoMidshipLoaded,
        Self::CargoMidshipBallast,
        Self::CargoAftLoaded,
        Self::CargoAftBallast,
        Self::TankerMidshipLoaded,
        Self::TankerMidshipBallast,
        Self::TankerAftLoaded,
        Self::TankerAftBallast,
        Self::Trawler,
        Self::Tug,
    ];

    /// Row of Table 6 (0-based).
    pub fn row(self) -> usize {
        Self::ALL.iter().position(|t| *t == self).expect("listed")
    }

    /// The CLI key, e.g. `cargo-midship-loaded`.
    pub fn key(self) -> &'static str {
        [
            "ferry",
            "cargo-midship-loaded",
            "cargo-midship-ballast",
            "cargo-aft-loaded",
            "cargo-aft-ballast",
            "tanker-midship-loaded",
            "tanker-midship-ballast",
            "tanker-aft-loaded",
            "tanker-aft-ballast",
            "trawler",
            "tug",
        ][self.row()]
    }

    /// The type with CLI key `key`.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.key() == key)
    }

    /// Isherwood's mean parameters for this type (Table 6).
    pub fn parameters(self) -> ShipParameters {
        let [p1, p2, p3, p4, p5, p6, p7] = TABLE_6[self.row()];
        ShipParameters {
            lateral_area_ratio: p1,
            transverse_area_ratio: p2,
            loa_over_b: p3,
            perimeter_over_loa: p4,
            centroid_over_loa: p5,
            superstructure_ratio: p6,
            masts: p7,
        }
    }

    /// The class of the technical-standard formula (eq. 5–7): ferries are
    /// passenger ships, tankers tankers, and the rest (cargo, trawler, tug)
    /// cargo ships — the last two are our assignment.
    pub fn standard_class(self) -> StandardClass {
        match self {
            Self::Ferry => StandardClass::Passenger,
            Self::TankerMidshipLoaded
            | Self::TankerMidshipBallast
            | Self::TankerAftLoaded
            | Self::TankerAftBallast => StandardClass::Tanker,
            _ => StandardClass::Cargo,
        }
    }
}

/// Isherwood's ship parameters (`docs/models.md` §3.2).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ShipParameters {
    /// `2 A_L / LOA²`.
    pub lateral_area_ratio: f64,
    /// `2 A_T / B²`.
    pub transverse_area_ratio: f64,
    /// `LOA / B`.
    pub loa_over_b: f64,
    /// `S / LOA`.
    pub perimeter_over_loa: f64,
    /// `C / LOA`.
    pub centroid_over_loa: f64,
    /// `A_SS / A_L`.
    pub superstructure_ratio: f64,
    /// `M`, masts or king-posts.
    pub masts: f64,
}

impl ShipParameters {
    /// `A_L / A_T` from the ratios: `(2A_L/LOA²)/(2A_T/B²) · (LOA/B)²`.
    pub fn lateral_over_transverse(&self) -> f64 {
        self.lateral_area_ratio / self.transverse_area_ratio * self.loa_over_b.powi(2)
    }
}

/// Wind-force coefficients at one angle.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Coefficients {
    /// Relative wind angle, degrees.
    pub angle_deg: f64,
    /// Longitudinal coefficient.
    pub cx: f64,
    /// Lateral coefficient.
    pub cy: f64,
    /// Yaw-moment coefficient.
    pub cn: f64,
}

/// Folds any angle to `[0, 180]` and returns the sign for `C_Y`, `C_N`.
pub(super) fn fold(angle_deg: f64) -> (f64, f64) {
    let a = angle_deg.rem_euclid(360.0);
    if a <= 180.0 {
        (a, 1.0)
    } else {
        (360.0 - a, -1.0)
    }
}

/// The four ways to get coefficients, as scenarios and the CLI name them.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, clap::ValueEnum,
)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// Isherwood's regression with the absolute-max SE term.
    Isherwood,
    /// Ueda's absolute-max Fourier set (recommended).
    UedaAbsmax,
    /// Ueda's SE = 0 Fourier set.
    UedaSe0,
    /// The technical-standard formula.
    Standard,
}

/// Coefficients of `ship` by `method` at `angle_deg` (Isherwood with the
/// absolute-max SE term).
pub fn coefficients(ship: ShipType, method: Method, angle_deg: f64) -> Coefficients {
    match method {
        Method::Isherwood => isherwood(&ship.parameters(), angle_deg, SeTerm::AbsMax),
        Method::UedaAbsmax => ueda(ship, UedaSet::AbsMax, angle_deg),
        Method::UedaSe0 => ueda(ship, UedaSet::Se0, angle_deg),
        Method::Standard => standard(
            ship.standard_class(),
            ship.parameters().lateral_over_transverse(),
            angle_deg,
        ),
    }
}

/// Wind loads (N, N, N·m) from coefficients `c` at wind speed `speed_mps`,
/// eq. 1–3: `½ρU² A_T C_X`, `½ρU² A_L C_Y`, `½ρU² A_L L C_N`.
pub fn loads(
    c: &Coefficients,
    speed_mps: f64,
    at_m2: f64,
    al_m2: f64,
    length_m: f64,
) -> (f64, f64, f64) {
    let q = 0.5 * AIR_DENSITY_KG_M3 * speed_mps * speed_mps;
    (
        q * at_m2 * c.cx,
        q * al_m2 * c.cy,
        q * al_m2 * length_m * c.cn,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::wind::standard_phi_deg;

    #[test]
    fn all_three_loads_by_hand() {
        // U = 10 m/s: q = ½ · 1.206 · 100 = 60.3 Pa. X = q A_T C_X =
        // 60.3 · 100 · 0.5 = 3015 N; Y = 60.3 · 500 · 0.8 = 24 120 N;
        // N = 60.3 · 500 · 50 · 0.1 = 150 750 N m.
        let c = Coefficients {
            angle_deg: 30.0,
            cx: 0.5,
            cy: 0.8,
            cn: 0.1,
        };
        let (x, y, n) = loads(&c, 10.0, 100.0, 500.0, 50.0);
        assert!((x - 3015.0).abs() < 1e-9 && (y - 24_120.0).abs() < 1e-9);
        // U = 20 m/s, beam on: q = 241.2 Pa; C_Y = 1 on A_L = 100 m² →
        // 24 120 N, and C_N = 0.1 over L = 30 m → 72 360 N m.
        let beam = Coefficients {
            angle_deg: 90.0,
            cx: 0.0,
            cy: 1.0,
            cn: 0.1,
        };
        let (_, y, n2) = loads(&beam, 20.0, 50.0, 100.0, 30.0);
        assert!((y - 24_120.0).abs() < 1e-9 && (n2 - 72_360.0).abs() < 1e-9);
        assert!((n - 150_750.0).abs() < 1e-6);
    }

    #[test]
    fn side_over_front_area_from_the_table_6_ratios_by_hand() {
        // Ferry: (2A_L/LOA²)/(2A_T/B²)·(LOA/B)² = 0.192/1.95 · 7.66² = 5.77729.
        let ferry = ShipType::Ferry.parameters().lateral_over_transverse();
        assert!((ferry - 5.777_29).abs() < 1e-5, "{ferry}");
        // Cargo, amidships, loaded: 0.111/1.67 · 7.8² = 4.04386.
        let cargo = ShipType::CargoMidshipLoaded
            .parameters()
            .lateral_over_transverse();
        assert!((cargo - 4.043_86).abs() < 1e-5, "{cargo}");
    }

    #[test]
    fn ferries_are_passenger_ships_tankers_tankers_the_rest_cargo() {
        let classes: Vec<StandardClass> =
            ShipType::ALL.iter().map(|t| t.standard_class()).collect();
        use StandardClass::{Cargo, Passenger, Tanker};
        // In the order of Table 6: ferry, four cargo, four tanker, trawler, tug.
        assert_eq!(
            classes,
            [
                Passenger, Cargo, Cargo, Cargo, Cargo, Tanker, Tanker, Tanker, Tanker, Cargo, Cargo
            ]
        );
    }

    #[test]
    fn isherwood_by_hand_at_several_angles() {
        let p = ShipType::CargoMidshipLoaded.parameters();
        // θ = 90°, C_X: A0 + A4 S/L + A6 M = 0.355 − 0.247·1.51 + 0.018·4 = 0.05403.
        let c = isherwood(&p, 90.0, SeTerm::Zero);
        assert!((c.cx - 0.054_03).abs() < 1e-9, "{}", c.cx);
        // C_Y at 90°: B0 + B2 (2A_T/B²) + B5 (C/L) = 0.889 + 0.23046 − 0.3234 = 0.79606.
        assert!((c.cy - 0.796_06).abs() < 1e-9, "{}", c.cy);
        // C_N at 90°: 0.2627 − 0.5080·0.490 = 0.01378.
        assert!((c.cn - 0.013_78).abs() < 1e-9, "{}", c.cn);
        // SE +: C_N + 1.96·0.0141 = 0.041416.
        assert!((isherwood(&p, 90.0, SeTerm::Plus).cn - 0.041_416).abs() < 1e-9);
        // Between rows the coefficients are linear in the angle: at 43° each
        // is 0.7 of the 40° row and 0.3 of the 50° row.
        let (a, b, m) = (
            isherwood(&p, 40.0, SeTerm::Zero),
            isherwood(&p, 50.0, SeTerm::Zero),
            isherwood(&p, 43.0, SeTerm::Zero),
        );
        assert!((m.cx - (0.7 * a.cx + 0.3 * b.cx)).abs() < 1e-12);
        assert!((m.cy - (0.7 * a.cy + 0.3 * b.cy)).abs() < 1e-12);
        assert!((m.cn - (0.7 * a.cn + 0.3 * b.cn)).abs() < 1e-12);
        assert!(a.cy != b.cy && a.cn != b.cn);
    }

    #[test]
    fn both_sides_by_symmetry() {
        for ship in ShipType::ALL {
            let p = ship.parameters();
            for a in [20.0, 75.0, 130.0] {
                let (s, o) = (
                    isherwood(&p, a, SeTerm::AbsMax),
                    isherwood(&p, -a, SeTerm::AbsMax),
                );
                assert_eq!(s.cx, o.cx);
                assert_eq!(s.cy, -o.cy);
                assert_eq!(s.cn, -o.cn);
                let (u, v) = (
                    ueda(ship, UedaSet::AbsMax, a),
                    ueda(ship, UedaSet::AbsMax, -a),
                );
                assert!((u.cx - v.cx).abs() < 1e-12 && (u.cy + v.cy).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn isherwood_se0_reproduces_ueda_se0() {
        // docs/models.md §3.2: with the reconstructed row order, Isherwood at SE = 0
        // reproduces Ueda's SE = 0 fits to an RMS of about 0.02–0.03 in C_X.
        // Stated tolerances, RMS over 10°–170° for every type: C_X < 0.035,
        // C_Y < 0.025, C_N < 0.01 (measured maxima 0.0335, 0.0207, 0.0058).
        for ship in ShipType::ALL {
            let p = ship.parameters();
            let rms = |get: fn(&Coefficients) -> f64| {
                let sq: f64 = (1..18)
                    .map(|k| {
                        let a = 10.0 * k as f64;
                        (get(&isherwood(&p, a, SeTerm::Zero)) - get(&ueda(ship, UedaSet::Se0, a)))
                            .powi(2)
                    })
                    .sum();
                (sq / 17.0).sqrt()
            };
            let (x, y, n) = (rms(|c| c.cx), rms(|c| c.cy), rms(|c| c.cn));
            assert!(
                x < 0.035 && y < 0.025 && n < 0.01,
                "{ship:?}: RMS {x} {y} {n}"
            );
        }
    }

    #[test]
    fn standard_formula_at_head_and_beam_wind() {
        // Head wind: φ = (1 − 0.15 − 0.80)·90° = 4.5°; cargo C_w = 1.325 − 0.05 − 0.35 − 0.175 = 0.75.
        assert!((standard_phi_deg(0.0) - 4.5).abs() < 1e-12);
        let c = standard(StandardClass::Cargo, 4.0, 0.0);
        assert!((c.cx - 0.75 * 4.5f64.to_radians().cos()).abs() < 1e-12);
        assert!((c.cy - 0.75 * 4.5f64.to_radians().sin() / 4.0).abs() < 1e-12);
        // Following wind: C_X negative.
        assert!(standard(StandardClass::Tanker, 4.0, 180.0).cx < 0.0);
    }
}
