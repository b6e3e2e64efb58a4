//! Traffic in lanes (`docs/models.md` §1.10, Fujii Appendix IV).
//!
//! Each ship keeps a lane `s` wide and a bow-to-bow headway `r`. The density
//! is `1/(r s)`, which is `√3/2` of eq. 7. Lane centres lie at least `b` from
//! each bank and `s` apart, so a fairway holds `⌊(W − 2b)/s⌋ + 1` lanes.
//!
//! # References
//! Fujii (`docs/models.md` References 1), §1.10, Appendix IV.

use crate::model::traffic::blocking::BlockingArea;

/// Relative slack on the lane count, so that `W − 2b` equal to a whole number
/// of lane widths is not lost to rounding.
const LANE_COUNT_REL_TOL: f64 = 1e-9;

/// Lanes in one fairway, and the traffic they carry per metre.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LanePacking {
    /// Number of lanes.
    pub lanes: u32,
    /// Ships per metre of fairway length: `lanes / r`.
    pub ships_per_m: f64,
    /// Packing number `ρ r s`, with `ρ` per unit of the whole width `W`.
    pub packing_rs: f64,
}

/// The number of lanes `s` apart whose centres keep `bank_clearance_m` from
/// each bank: `⌊(W − 2b)/s⌋ + 1`, or `None` when `W < 2b`.
///
/// ```
/// // W = 250, b = 55.39, s = 110.77: (250 − 110.78)/110.77 = 1.257 → 2 lanes.
/// assert_eq!(fairway::model::traffic::lanes::lane_count(250.0, 55.39, 110.77), Some(2));
/// ```
pub fn lane_count(width_m: f64, bank_clearance_m: f64, s_m: f64) -> Option<u32> {
    let bow_band_m = width_m - 2.0 * bank_clearance_m;
    if bow_band_m < 0.0 {
        return None;
    }
    let spare = (bow_band_m / s_m * (1.0 + LANE_COUNT_REL_TOL)).floor();
    // Saturate: a fairway of 2^32 lanes is far outside any use.
    Some((spare.min(f64::from(u32::MAX - 1)) as u32) + 1)
}

/// Lane packing of a fairway, Appendix IV; `None` when `W < 2b`.
pub fn lane_packing(
    width_m: f64,
    bank_clearance_m: f64,
    area: &BlockingArea,
) -> Option<LanePacking> {
    let lanes = lane_count(width_m, bank_clearance_m, area.s_m)?;
    let ships_per_m = f64::from(lanes) / area.r_m;
    Some(LanePacking {
        lanes,
        ships_per_m,
        packing_rs: ships_per_m * area.r_s_m2() / width_m,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_number_of_lanes_is_kept() {
        // W = 3 s with b = s/2: (3s − s)/s = 2 → 3 lanes, even with rounding.
        let s_m = 0.55 * 201.42;
        assert_eq!(lane_count(3.0 * s_m, s_m / 2.0, s_m), Some(3));
        assert_eq!(lane_count(3.0 * s_m - 1e-3, s_m / 2.0, s_m), Some(2));
    }

    #[test]
    fn wide_lanes_tend_to_packing_number_one() {
        // 1000 lanes: ρ r s = (1000/r)·r s/(1000 s) = 1.
        let area = BlockingArea {
            r_m: 200.0,
            s_m: 110.0,
        };
        let p = lane_packing(1000.0 * 110.0, 55.0, &area).unwrap();
        assert_eq!(p.lanes, 1000);
        assert!((p.packing_rs - 1.0).abs() < 1e-12);
    }

    #[test]
    fn no_lane_when_banks_leave_no_room() {
        assert_eq!(lane_count(100.0, 50.1, 30.0), None);
        assert_eq!(lane_count(100.0, 50.0, 30.0), Some(1));
    }
}
