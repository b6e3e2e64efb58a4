//! Rudder-area rules (`docs/models.md` §2.4, Nomoto–Motora eq. 1–10). Each returns
//! the rudder-area ratio `A_R / (L d)`.
//!
//! # References
//! Nomoto and Motora (`docs/models.md` References 2), §2.4.

/// A ship's main particulars for the rudder rules.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Hull {
    /// Length `L`, m.
    pub lpp_m: f64,
    /// Breadth `B`, m.
    pub beam_m: f64,
    /// Full-load draught `d`, m.
    pub draught_m: f64,
    /// Block coefficient `C_B`.
    pub cb: f64,
}

impl Hull {
    /// `p = B C_B / d` (Murahashi–Yamada).
    pub fn p(&self) -> f64 {
        self.beam_m * self.cb / self.draught_m
    }

    /// `k = 2 d / L` (Murahashi–Yamada).
    pub fn k(&self) -> f64 {
        2.0 * self.draught_m / self.lpp_m
    }
}

/// DNV 1964, eq. 1: `A_R/(L d) = (1 + 25 (B/L)²) / 100`.
///
/// ```
/// use fairway::model::manoeuvring::rudder::{Hull, dnv};
/// // B/L = 1/7: (1 + 25/49)/100 = 0.0151020.
/// let h = Hull { lpp_m: 140.0, beam_m: 20.0, draught_m: 8.0, cb: 0.7 };
/// assert!((dnv(&h) - 0.015_102_0).abs() < 1e-7);
/// ```
pub fn dnv(h: &Hull) -> f64 {
    (1.0 + 25.0 * (h.beam_m / h.lpp_m).powi(2)) / 100.0
}

/// Murahashi–Yamada course stability, eq. 2:
/// `(0.002 − (1.07 p − 2.29) k²) / ((4.82 + 2.08 p) k γ)`.
pub fn murahashi_yamada_stability(h: &Hull, gamma: f64) -> f64 {
    let (p, k) = (h.p(), h.k());
    (0.002 - (1.07 * p - 2.29) * k * k) / ((4.82 + 2.08 * p) * k * gamma)
}

/// Murahashi–Yamada turning (60° within 3 lengths), eq. 3:
/// `(0.1335 − 0.0121 p) k / (1 − 0.0363 p)`.
pub fn murahashi_yamada_turning(h: &Hull) -> f64 {
    let (p, k) = (h.p(), h.k());
    (0.1335 - 0.0121 * p) * k / (1.0 - 0.0363 * p)
}

/// Rudder and propeller data the NK proposal needs.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct NkInputs {
    /// Service speed `V`, kn.
    pub speed_kn: f64,
    /// Propeller diameter `D`, m.
    pub propeller_diameter_m: f64,
    /// Mean height of the movable rudder `h`, m.
    pub rudder_height_m: f64,
    /// Rudder aspect ratio `Λ` (mean height / mean chord).
    pub aspect_ratio: f64,
}

/// Effective area factor of eq. 5: `A_e / A_R = (0.6 + 0.4 D/h) / (0.45 + 0.675/Λ)`.
pub fn effective_area_factor(nk: &NkInputs) -> f64 {
    (0.6 + 0.4 * nk.propeller_diameter_m / nk.rudder_height_m) / (0.45 + 0.675 / nk.aspect_ratio)
}

/// `R/L` of eq. 6 and 7 for an effective area ratio `ae_over_ld = A_e/(L d)`:
/// the larger of `3.0 (B/d + 5)(L d/A_e) 10⁻³` and
/// `4.2 (L/(B C_B))² (3 B/d − 1)(L d/A_e) 10⁻⁵`.
pub fn turning_radius_ratio(h: &Hull, ae_over_ld: f64) -> f64 {
    let b_d = h.beam_m / h.draught_m;
    let eq6 = 3.0 * (b_d + 5.0) / ae_over_ld * 1e-3;
    let eq7 = 4.2 * (h.lpp_m / (h.beam_m * h.cb)).powi(2) * (3.0 * b_d - 1.0) / ae_over_ld * 1e-5;
    eq6.max(eq7)
}

/// Allowed steering time (s) of eq. 4 for an effective area ratio
/// `A_e/(L d)`: `7.22 (L/V) {1 − (L d/A_e)(B C_B/L)/(13.3 − R/L)}`, V in kn
/// (reconstructed form, `docs/models.md` §2.4).
pub fn nk_steering_time_s(h: &Hull, speed_kn: f64, ae_over_ld: f64) -> f64 {
    let r_over_l = turning_radius_ratio(h, ae_over_ld);
    7.22 * (h.lpp_m / speed_kn)
        * (1.0 - (1.0 / ae_over_ld) * (h.beam_m * h.cb / h.lpp_m) / (13.3 - r_over_l))
}

/// Eq. 9: the `A_e/(L d)` that allows steering time `t_s` when eq. 6 governs:
/// `(1/13.3) {(B C_B/L)/(1 − t/(7.22 L/V)) + 0.003 (B/d + 5)}`.
pub fn nk_eq9_ae_over_ld(h: &Hull, speed_kn: f64, t_s: f64) -> f64 {
    let scale = 1.0 - t_s / (7.22 * h.lpp_m / speed_kn);
    (h.beam_m * h.cb / h.lpp_m / scale + 0.003 * (h.beam_m / h.draught_m + 5.0)) / 13.3
}

/// The NK proposal's rudder-area ratio `A_R/(L d)` for the rule's steering
/// time `t_s` (28 s): eq. 4 solved for `A_e` (by bisection, whichever of
/// eq. 6 or 7 governs), then eq. 5 from `A_e` to `A_R`. `None` when no area
/// allows `t_s` (`7.22 L/V ≤ t_s`: the ship is too short or too fast), or
/// only an effective area above the hull's lateral plane (`A_e/(L d) > 1`)
/// would.
pub fn nk(h: &Hull, nk: &NkInputs, t_s: f64) -> Option<f64> {
    let time = |ae: f64| nk_steering_time_s(h, nk.speed_kn, ae);
    // Eq. 4 holds for R/L < 13.3, i.e. above A_e/(L d) = (R/L · A_e/(L d))/13.3;
    // there the allowed time rises from −∞ towards 7.22 L/V.
    let singular = turning_radius_ratio(h, 1.0) / 13.3;
    let (mut lo, mut hi) = (singular * (1.0 + 1e-12), 1.0_f64.max(2.0 * singular));
    if time(hi) < t_s || time(lo) > t_s {
        return None;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if time(mid) < t_s {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi) / effective_area_factor(nk))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_slender_full_ship_takes_its_radius_from_eq_7_by_hand() {
        // L 200, B 20, d 10, C_B 0.5, A_e/(L d) = 0.02: eq. 6 gives
        // 3 · (2 + 5) / 0.02 · 1e-3 = 1.05; eq. 7 gives
        // 4.2 · (200 / 10)² · (3 · 2 − 1) / 0.02 · 1e-5 = 4.2, the larger.
        let h = Hull {
            lpp_m: 200.0,
            beam_m: 20.0,
            draught_m: 10.0,
            cb: 0.5,
        };
        assert!((turning_radius_ratio(&h, 0.02) - 4.2).abs() < 1e-12);
    }

    fn tanker() -> Hull {
        // L/B = 6.5, B/d = 2.7, C_B = 0.8 (the paper's large-tanker range).
        Hull {
            lpp_m: 300.0,
            beam_m: 300.0 / 6.5,
            draught_m: 300.0 / 6.5 / 2.7,
            cb: 0.8,
        }
    }

    #[test]
    fn murahashi_yamada_by_hand() {
        // L = 100, B = 15, d = 6, C_B = 0.7: p = 1.75, k = 0.12.
        // Stability, γ = 0.5: (0.002 − (1.8725 − 2.29)·0.0144)/((4.82 + 3.64)·0.12·0.5)
        //   = (0.002 + 0.006012)/0.5076 = 0.0157840.
        // Turning: (0.1335 − 0.021175)·0.12/(1 − 0.063525) = 0.0143934.
        let h = Hull {
            lpp_m: 100.0,
            beam_m: 15.0,
            draught_m: 6.0,
            cb: 0.7,
        };
        assert!((murahashi_yamada_stability(&h, 0.5) - 0.015_784_0).abs() < 1e-6);
        assert!((murahashi_yamada_turning(&h) - 0.014_393_4).abs() < 1e-6);
    }

    #[test]
    fn nk_recovers_eq9_when_eq6_governs() {
        // Eq. 9 is eq. 4 with eq. 6 substituted: solving eq. 4 numerically
        // must give eq. 9's area when eq. 6 is the larger R/L.
        // A full tanker (L/B 5.5, B/d 3, C_B 0.8), where eq. 6 governs as
        // the paper says it does for very large ships.
        let h = Hull {
            lpp_m: 300.0,
            beam_m: 300.0 / 5.5,
            draught_m: 300.0 / 5.5 / 3.0,
            cb: 0.8,
        };
        let speed_kn = 15.0;
        let ae9 = nk_eq9_ae_over_ld(&h, speed_kn, 28.0);
        let b_d: f64 = h.beam_m / h.draught_m;
        let eq6 = 3.0 * (b_d + 5.0) / ae9 * 1e-3;
        assert!(
            (turning_radius_ratio(&h, ae9) - eq6).abs() < 1e-12,
            "eq. 6 governs here"
        );
        assert!((nk_steering_time_s(&h, speed_kn, ae9) - 28.0).abs() < 1e-9);
        let inputs = NkInputs {
            speed_kn,
            propeller_diameter_m: 8.0,
            rudder_height_m: 10.0,
            aspect_ratio: 1.6,
        };
        let ar = nk(&h, &inputs, 28.0).unwrap();
        assert!((ar * effective_area_factor(&inputs) - ae9).abs() < 1e-9);
    }

    #[test]
    fn the_effective_area_factor_by_hand() {
        // Eq. 5: D = 8 m, h = 10 m, Λ = 1.6: (0.6 + 0.4·0.8)/(0.45 +
        // 0.675/1.6) = 0.92/0.871875 = 1.055197.
        let inputs = NkInputs {
            speed_kn: 15.0,
            propeller_diameter_m: 8.0,
            rudder_height_m: 10.0,
            aspect_ratio: 1.6,
        };
        assert!((effective_area_factor(&inputs) - 1.055_197).abs() < 1e-6);
    }

    #[test]
    fn nk_refuses_a_rudder_larger_than_the_lateral_plane() {
        // L = 100, B = 15, d = 6, C_B = 0.7 at 25.65 kn: 7.22 L/V = 28.148 s,
        // just above the 28 s rule. B C_B/L = 0.105 and R/L = 0.0248 at
        // A_e/(L d) = 1, so eq. 4 allows 28.148 (1 − 0.105/13.275) = 27.925
        // s there: only an area about 1.5 times the lateral plane would do.
        let h = Hull {
            lpp_m: 100.0,
            beam_m: 15.0,
            draught_m: 6.0,
            cb: 0.7,
        };
        let speed_kn = 25.65;
        assert!((nk_steering_time_s(&h, speed_kn, 1.0) - 27.925).abs() < 1e-3);
        assert!(nk_steering_time_s(&h, speed_kn, 2.0) > 28.0);
        let inputs = NkInputs {
            speed_kn,
            propeller_diameter_m: 3.0,
            rudder_height_m: 4.0,
            aspect_ratio: 1.6,
        };
        assert_eq!(nk(&h, &inputs, 28.0), None);
        // A little slower, 27.5 s is allowed by a real rudder.
        assert!(nk(&h, &inputs, 27.5).is_some_and(|a| a > 0.0 && a < 1.0));
    }

    #[test]
    fn dnv_gives_the_largest_area_for_large_tankers() {
        // docs/models.md §2.4: for L/B 5.5–7, B/d 2.4–3, C_B 0.8, DNV is largest.
        let h = tanker();
        let dnv = dnv(&h);
        assert!(dnv > murahashi_yamada_turning(&h), "{dnv}");
        let inputs = NkInputs {
            speed_kn: 15.0,
            propeller_diameter_m: 8.0,
            rudder_height_m: 10.0,
            aspect_ratio: 1.5,
        };
        let nk = nk(&h, &inputs, 28.0).expect("NK applies to a 300 m tanker");
        assert!(dnv > nk, "DNV {dnv} vs NK {nk}");
    }
}
