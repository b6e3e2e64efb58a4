//! Close packing in a fairway of finite width (`docs/models.md` §1.9, Fujii
//! Appendix III).
//!
//! # The stretched problem
//! Stretch the across-course axis by `r/s`. Each ship becomes a disc of
//! diameter `d = r` around its bow, and bows kept at least `b` from each bank
//! lie in a band of width `h = (W − 2b)·r/s`. The densest fairway traffic is
//! then the densest set of points in that band with all mutual distances at
//! least `d`; its number per metre of fairway, times `V`, is the capacity.
//!
//! # What is computed
//! The best of the **k-row staggered arrangements**: `k` rows spread evenly
//! across the band (row spacing `v = h/(k−1)`), each row with along-track
//! pitch `a = max(d, 2√(d² − v²))`, neighbouring rows offset by `a/2`. Rows
//! two apart are aligned, so they must be at least `d` apart: `2v ≥ d`.
//! Spreading rows as far as the band allows is never worse, because `a`
//! does not grow with `v`. One row (`k = 1`) has density `1/d`.
//!
//! # What is proven and what is not
//! - **Proven upper bound (Oler's inequality).** Any set of points with
//!   mutual distance at least 1 in a convex polygon of area `A` and perimeter
//!   `P` has at most `(2/√3) A + P/2 + 1` points (N. Oler, "An inequality in
//!   the geometry of numbers", Acta Math. 105, 1961). For a long band this
//!   gives a linear density of at most `(2/√3) h/d² + 1/d`: in real terms
//!   `ρ_max (W − 2b) + 1/r` ships per metre, the hexagonal value plus an edge
//!   allowance. [`oler_bound_per_m`] computes it.
//! - **Proven lower bound.** Each staggered arrangement is feasible, so the
//!   result is a density that traffic can reach. It includes `k_hex` rows at
//!   the hexagonal spacing `v = (√3/2) d`, so it is at least `ρ_max (W − 2b)`.
//!   The two bounds differ by `O(1/W)`: the result tends to eq. 7 / eq. 8 for
//!   wide fairways.
//! - **Optimal for one row.** With `h = 0` single file at pitch `d` is optimal.
//! - **Literature, not checked here.** The two-row zigzag is reported optimal
//!   for a range of narrow strips (Z. Füredi, "The densest packing of equal
//!   circles into a parallel strip", Discrete Comput. Geom. 6, 1991). We
//!   could not check the exact range of that theorem here and rely on it for
//!   nothing.
//! - **Conjecture.** That the best k-row staggered arrangement is the densest
//!   packing at every width is *not* proven, and for some intermediate widths
//!   irregular arrangements may beat it. The gap to Oler's bound is reported
//!   with every result so that the reader can see how much is at stake.
//!
//! # References
//! Fujii (`docs/models.md` References 1), §1.9, Appendix III; G. Oler, "An
//! inequality in the geometry of numbers", Acta Math. 105 (1961), for the
//! bound.

use crate::model::traffic::blocking::BlockingArea;
use crate::model::traffic::packing::HEX_PACKING_NUMBER;

/// Relative tolerance for the feasibility test `2v ≥ d`, so that arrangements
/// exactly on the boundary (e.g. `v = d/2`) are not lost to rounding.
const FEASIBILITY_REL_TOL: f64 = 1e-12;

/// One k-row staggered arrangement, in the stretched plane.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StaggeredRows {
    /// Number of rows `k`.
    pub rows: u32,
    /// Spacing `v` between neighbouring rows (stretched m); 0 for one row.
    pub row_spacing: f64,
    /// Along-track pitch `a` within a row (m; along-track is not stretched).
    pub pitch: f64,
}

impl StaggeredRows {
    /// Discs per metre of strip length: `k / a`.
    pub fn linear_density_per_m(&self) -> f64 {
        f64::from(self.rows) / self.pitch
    }
}

/// The `rows`-row arrangement spread across a band of width `band` with disc
/// diameter `disc_diameter`, or `None` when rows two apart would be closer
/// than `d` (or `rows` is 0, or a second row does not fit).
///
/// ```
/// use fairway::model::traffic::strip::staggered;
/// // d = 1, band 0.5: v = 0.5, a = 2√(1 − 0.25) = 1.7321.
/// let two = staggered(2, 0.5, 1.0).unwrap();
/// assert!((two.pitch - 1.732_05).abs() < 1e-5);
/// ```
pub fn staggered(rows: u32, band: f64, disc_diameter: f64) -> Option<StaggeredRows> {
    let d = disc_diameter;
    match rows {
        0 => None,
        1 => Some(StaggeredRows {
            rows,
            row_spacing: 0.0,
            pitch: d,
        }),
        _ => {
            if band <= 0.0 {
                return None;
            }
            let v = band / f64::from(rows - 1);
            if rows >= 3 && 2.0 * v < d * (1.0 - FEASIBILITY_REL_TOL) {
                return None;
            }
            let stagger = 2.0 * (d * d - v * v).max(0.0).sqrt();
            Some(StaggeredRows {
                rows,
                row_spacing: v,
                pitch: d.max(stagger),
            })
        }
    }
}

/// Largest row count for which [`staggered`] can be feasible: `2v ≥ d`
/// means `k − 1 ≤ 2h/d`.
fn max_rows(band: f64, disc_diameter: f64) -> u32 {
    let k_minus_one = (2.0 * band / disc_diameter * (1.0 + FEASIBILITY_REL_TOL)).floor();
    // A fairway 2^31 discs wide is far outside any use; saturate rather than wrap.
    (k_minus_one.min(f64::from(u32::MAX - 1)) as u32) + 1
}

/// The densest k-row staggered arrangement in a band of width `band`
/// (ties go to fewer rows).
///
/// ```
/// use fairway::model::traffic::strip::best_staggered;
/// // Band 0.9 d: two rows (a = 2√(1 − 0.81) = 0.872 → a = d) beat one row.
/// let best = best_staggered(0.9, 1.0);
/// assert_eq!(best.rows, 2);
/// assert!((best.linear_density_per_m() - 2.0).abs() < 1e-12);
/// ```
pub fn best_staggered(band: f64, disc_diameter: f64) -> StaggeredRows {
    let mut best = staggered(1, band, disc_diameter).expect("one row always fits");
    for rows in 2..=max_rows(band, disc_diameter).max(2) {
        if let Some(candidate) = staggered(rows, band, disc_diameter)
            && candidate.linear_density_per_m() > best.linear_density_per_m()
        {
            best = candidate;
        }
    }
    best
}

/// Oler's upper bound on discs per metre in a band of width `band`:
/// `(2/√3) h / d² + 1 / d`.
pub fn oler_bound_per_m(band: f64, disc_diameter: f64) -> f64 {
    HEX_PACKING_NUMBER * band / (disc_diameter * disc_diameter) + 1.0 / disc_diameter
}

/// The densest staggered packing of one fairway, in real coordinates.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StripPacking {
    /// Number of rows of bows.
    pub rows: u32,
    /// Across-track distance between neighbouring rows, m (0 for one row).
    pub row_spacing_m: f64,
    /// Along-track bow-to-bow pitch within a row, m.
    pub pitch_m: f64,
    /// Ships per metre of fairway length.
    pub ships_per_m: f64,
    /// Oler's upper bound on ships per metre of fairway length.
    pub bound_ships_per_m: f64,
    /// Packing number `ρ r s`, with `ρ` per unit of the whole width `W`.
    pub packing_rs: f64,
}

/// The strip packing of a fairway `width_m` wide whose bows keep
/// `bank_clearance_m` from each bank, for ships of one blocking area.
/// `None` when the bank clearances leave no room (`W < 2b`).
///
/// ```
/// use fairway::model::traffic::blocking::BlockingArea;
/// use fairway::model::traffic::strip::strip_packing;
/// // r = 200, s = 100, W = 300, b = 50: h = 200·2 = 400 stretched m = 2 d.
/// // Three rows at v = d, a = d: 3 ships per 200 m.
/// let area = BlockingArea { r_m: 200.0, s_m: 100.0 };
/// let p = strip_packing(300.0, 50.0, &area).unwrap();
/// assert_eq!(p.rows, 3);
/// assert!((p.ships_per_m - 0.015).abs() < 1e-12);
/// ```
pub fn strip_packing(
    width_m: f64,
    bank_clearance_m: f64,
    area: &BlockingArea,
) -> Option<StripPacking> {
    let bow_band_m = width_m - 2.0 * bank_clearance_m;
    if bow_band_m < 0.0 {
        return None;
    }
    let stretch = area.r_m / area.s_m;
    let band = bow_band_m * stretch;
    let best = best_staggered(band, area.r_m);
    let ships_per_m = best.linear_density_per_m();
    Some(StripPacking {
        rows: best.rows,
        row_spacing_m: best.row_spacing / stretch,
        pitch_m: best.pitch,
        ships_per_m,
        bound_ships_per_m: oler_bound_per_m(band, area.r_m),
        packing_rs: ships_per_m * area.r_s_m2() / width_m,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_rows_is_no_arrangement() {
        assert_eq!(staggered(0, 1.0, 1.0), None);
        assert_eq!(staggered(2, 0.0, 1.0), None);
        assert_eq!(staggered(1, 0.0, 1.0).map(|s| s.pitch), Some(1.0));
    }

    #[test]
    fn rows_exactly_on_the_feasibility_boundary_are_kept() {
        // Band 1.5 d: four rows are v = d/2 apart, so rows two apart are
        // exactly d apart (2v = d), pitch √3 d: 4/√3 = 2.3094 per d. Three
        // rows (v = 3d/4, pitch 2√(1 − 9/16) d = 1.3229 d) give only 2.2678.
        let best = best_staggered(1.5, 1.0);
        assert_eq!(best.rows, 4);
        assert!((best.linear_density_per_m() - 4.0 / 3f64.sqrt()).abs() < 1e-12);
        let three = staggered(3, 1.5, 1.0).unwrap();
        assert!(
            (three.linear_density_per_m() - 3.0 / (2.0 * (1.0f64 - 0.5625).sqrt())).abs() < 1e-12
        );
    }

    #[test]
    fn one_row_when_there_is_no_band() {
        let best = best_staggered(0.0, 2.0);
        assert_eq!(best.rows, 1);
        assert_eq!(best.linear_density_per_m(), 0.5);
    }

    #[test]
    fn two_row_zigzag_by_hand() {
        // d = 1, h = 0.6: a = 2√(1 − 0.36) = 1.6, density 2/1.6 = 1.25 per m.
        let best = best_staggered(0.6, 1.0);
        assert_eq!(best.rows, 2);
        assert!((best.pitch - 1.6).abs() < 1e-12);
        assert!((best.linear_density_per_m() - 1.25).abs() < 1e-12);
    }

    #[test]
    fn rows_two_apart_must_clear_a_diameter() {
        // d = 1, h = 0.9: three rows would need v = 0.45 < d/2.
        assert!(staggered(3, 0.9, 1.0).is_none());
        // Exactly v = d/2 is allowed: h = 1, k = 3, a = 2√(0.75) = √3.
        let three = staggered(3, 1.0, 1.0).unwrap();
        assert!((three.pitch - 3f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn compressed_rows_can_beat_hexagonal_spacing() {
        // d = 1, h = 1.6. Hexagonal spacing fits k_hex = floor(1.6/0.866) + 1 = 2
        // rows at a = 1: 2 per m. Three rows at v = 0.8 have a = 2·0.6 = 1.2:
        // 3/1.2 = 2.5 per m, which wins.
        let best = best_staggered(1.6, 1.0);
        assert_eq!(best.rows, 3);
        assert!((best.linear_density_per_m() - 2.5).abs() < 1e-12);
    }

    #[test]
    fn keihin_canal_by_hand() {
        // r = 201.40, s = 110.77, W = 250, b = s/2 = 55.39: h = 139.23/0.55 = 253.14
        // stretched m, h/d = 1.2569. Two rows at v = 253.14 > d → a = d: 2/201.40 per m.
        // Three rows: v = 126.57, a = 2√(201.40² − 126.57²) = 313.32 → 3/313.32 < 2/201.40.
        let area = BlockingArea::fujii(25.0);
        let p = strip_packing(250.0, area.s_m / 2.0, &area).unwrap();
        assert_eq!(p.rows, 2);
        assert!((p.ships_per_m - 2.0 / 201.40).abs() < 1e-6);
        // Row spacing in real metres: W − 2b = 139.23 m.
        assert!((p.row_spacing_m - 139.23).abs() < 0.01);
        // ρ r s = (2/201.40)·22309.5/250 = 0.8862.
        assert!((p.packing_rs - 0.8862).abs() < 1e-3);
    }

    #[test]
    fn oler_bound_by_hand() {
        // d = 1, h = 2: 1.1547·2 + 1 = 3.3094 per m.
        assert!((oler_bound_per_m(2.0, 1.0) - 3.309_401).abs() < 1e-6);
    }

    #[test]
    fn no_room_between_the_banks() {
        let area = BlockingArea {
            r_m: 100.0,
            s_m: 55.0,
        };
        assert!(strip_packing(50.0, 27.6, &area).is_none());
        assert_eq!(strip_packing(55.0, 27.5, &area).unwrap().rows, 1);
    }
}
