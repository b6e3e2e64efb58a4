//! Length overall to length between perpendiculars (`docs/models.md` §1.4,
//! Fujii Table 3).
//!
//! `Lpp = factor × LOA`, with the factor constant on bands of LOA. The table
//! covers LOA from 10 m to 320 m; outside it the end factors are extended.
//!
//! # References
//! Fujii (`docs/models.md` References 1), §1.4, Table 3.

/// Upper LOA bound (m) of each band of Table 3, and the band's factor.
/// Bands are half-open `[lower, upper)`, the last one closed at 320 m.
pub const TABLE_3: [(f64, f64); 5] = [
    (20.0, 0.90),
    (40.0, 0.90),
    (80.0, 0.92),
    (160.0, 0.93),
    (320.0, 0.95),
];

/// The Table 3 factor `Lpp / LOA` for a ship of overall length `loa_m`.
///
/// ```
/// use fairway::model::traffic::loa::lpp_factor;
/// assert_eq!(lpp_factor(30.0), 0.90);
/// assert_eq!(lpp_factor(100.0), 0.93);
/// ```
pub fn lpp_factor(loa_m: f64) -> f64 {
    TABLE_3
        .iter()
        .find(|(upper_m, _)| loa_m < *upper_m)
        .map_or(TABLE_3[TABLE_3.len() - 1].1, |(_, factor)| *factor)
}

/// `Lpp` (m) from `LOA` (m), Table 3.
pub fn lpp_from_loa(loa_m: f64) -> f64 {
    lpp_factor(loa_m) * loa_m
}

/// `LOA` (m) from `Lpp` (m): the inverse of [`lpp_from_loa`].
///
/// The factor jumps at the band edges, so some `Lpp` values (for example
/// 36.0–36.8 m at LOA 40 m) have no LOA in the table; they map to the band
/// edge, the nearest LOA that the table allows.
///
/// ```
/// use fairway::model::traffic::loa::loa_from_lpp;
/// // 0.93 band: LOA = 93 / 0.93 = 100 m.
/// assert!((loa_from_lpp(93.0) - 100.0).abs() < 1e-9);
/// ```
pub fn loa_from_lpp(lpp_m: f64) -> f64 {
    let mut lower_m = 0.0;
    for (upper_m, factor) in TABLE_3 {
        let loa_m = lpp_m / factor;
        if loa_m < upper_m {
            return loa_m.max(lower_m);
        }
        lower_m = upper_m;
    }
    lpp_m / TABLE_3[TABLE_3.len() - 1].1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loa_from_lpp_by_hand() {
        // Lpp 25 m: 25/0.90 = 27.778 m (the 20–40 m class); Lpp 100 m:
        // 100/0.93 = 107.527 m (80–160 m).
        assert!((loa_from_lpp(25.0) - 27.777_78).abs() < 1e-5);
        assert!((loa_from_lpp(100.0) - 107.526_88).abs() < 1e-5);
        // Beyond the table (LOA above 320 m) the last factor holds:
        // 400/0.95 = 421.053 m.
        assert!((loa_from_lpp(400.0) - 421.052_63).abs() < 1e-5);
    }

    #[test]
    fn factors_by_band() {
        assert_eq!(lpp_factor(15.0), 0.90);
        assert_eq!(lpp_factor(39.9), 0.90);
        assert_eq!(lpp_factor(40.0), 0.92);
        assert_eq!(lpp_factor(159.0), 0.93);
        assert_eq!(lpp_factor(320.0), 0.95);
    }

    #[test]
    fn lpp_from_loa_by_hand() {
        // 25 m LOA → 0.90 × 25 = 22.5 m; 200 m LOA → 0.95 × 200 = 190 m.
        assert!((lpp_from_loa(25.0) - 22.5).abs() < 1e-12);
        assert!((lpp_from_loa(200.0) - 190.0).abs() < 1e-12);
    }

    #[test]
    fn inverse_round_trips_inside_bands() {
        for loa_m in [12.0, 25.0, 50.0, 120.0, 300.0] {
            assert!((loa_from_lpp(lpp_from_loa(loa_m)) - loa_m).abs() < 1e-9);
        }
    }

    #[test]
    fn lpp_in_a_gap_maps_to_the_band_edge() {
        // 0.90 × 40 = 36.0 and 0.92 × 40 = 36.8: Lpp 36.4 has no LOA; edge is 40 m.
        assert!((loa_from_lpp(36.4) - 40.0).abs() < 1e-12);
        // 25 m Lpp sits in the 20–40 m band: 25 / 0.9 = 27.78 m.
        assert!((loa_from_lpp(25.0) - 27.777_777_8).abs() < 1e-6);
    }
}
