//! Property tests of the finite-width packing (Appendix III) against its
//! proven bounds and against eq. 10 .

use fairway::model::traffic::blocking::BlockingArea;
use fairway::model::traffic::packing::rho_max_per_m2;
use fairway::model::traffic::strip::strip_packing;
use fairway::model::traffic::theory::{CapacityCase, CapacityTheory, least_bank_clearance_m};
use fairway::model::units::lambda_from_lpp;
use proptest::prelude::*;

fn theory(lpp_m: f64, width_m: f64, bank_clearance_m: Option<f64>) -> CapacityTheory {
    CapacityTheory::evaluate(&CapacityCase {
        bank_clearance_m,
        ..CapacityCase::new(lpp_m, width_m)
    })
    .expect("valid case")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Widening a fairway never lowers its strip capacity.
    #[test]
    fn strip_capacity_never_decreases_with_width(
        lpp_m in 10.0f64..250.0,
        width_over_s in 1.0f64..40.0,
        extra_over_s in 0.0f64..3.0,
    ) {
        let s_m = BlockingArea::fujii(lpp_m).s_m;
        let narrow = theory(lpp_m, width_over_s * s_m, None);
        let wide = theory(lpp_m, (width_over_s + extra_over_s) * s_m, None);
        prop_assert!(wide.strip.ships_per_h >= narrow.strip.ships_per_h,
            "{} m → {} ships/h but {} m → {} ships/h",
            narrow.width_m, narrow.strip.ships_per_h, wide.width_m, wide.strip.ships_per_h);
    }

    /// The same with a bank clearance given in metres.
    #[test]
    fn strip_capacity_never_falls_with_width_at_fixed_clearance(
        lpp_m in 10.0f64..250.0,
        clearance_over_s in 0.0f64..1.0,
        band_over_s in 0.0f64..20.0,
        extra_over_s in 0.0f64..3.0,
    ) {
        let s_m = BlockingArea::fujii(lpp_m).s_m;
        let b_m = least_bank_clearance_m(lpp_m) + clearance_over_s * s_m;
        let narrow = theory(lpp_m, 2.0 * b_m + band_over_s * s_m + 1e-9, Some(b_m));
        let wide = theory(lpp_m, narrow.width_m + extra_over_s * s_m, Some(b_m));
        prop_assert!(wide.strip.ships_per_h >= narrow.strip.ships_per_h);
    }

    /// Never more than the hexagonal value plus the edge allowance
    /// (Oler's inequality: ρ_max (W − 2b) + 1/r per metre), never less than
    /// the hexagonal rows that fit (ρ_max (W − 2b)), and never less than lanes.
    #[test]
    fn strip_lies_between_its_proven_bounds(
        lpp_m in 10.0f64..250.0,
        clearance_over_s in 0.0f64..1.0,
        band_over_s in 0.0f64..60.0,
    ) {
        let area = BlockingArea::fujii(lpp_m);
        // The packing's bounds hold for any clearance, from 0.
        let b_m = clearance_over_s * area.s_m;
        let band_m = band_over_s * area.s_m;
        let width_m = 2.0 * b_m + band_m;
        prop_assume!(width_m > 0.0);
        let p = strip_packing(width_m, b_m, &area).expect("room for one row");
        let hex = rho_max_per_m2(&area) * band_m;
        let edge_allowance = 1.0 / area.r_m;
        let tol = 1e-12 * (hex + edge_allowance);
        prop_assert!(p.ships_per_m <= hex + edge_allowance + tol,
            "{} > {} + {}", p.ships_per_m, hex, edge_allowance);
        prop_assert!(p.ships_per_m >= hex - tol, "{} < {}", p.ships_per_m, hex);
        // The capacity's, for a clearance a run accepts: at least the
        // hull's half breadth.
        let b_m = least_bank_clearance_m(lpp_m) + b_m;
        let t = theory(lpp_m, 2.0 * b_m + band_m, Some(b_m));
        prop_assert!(t.strip.ships_per_h >= t.lanes.ships_per_h * (1.0 - 1e-12));
        prop_assert!(t.strip.ships_per_h <= t.strip.upper_bound_ships_per_h * (1.0 + 1e-12));
    }

    /// For wide fairways the strip capacity tends to eq. 10. With the default
    /// clearance b = s/2 the bounds above give 1 − s/W ≤ strip/eq. 8 ≤ 1, and
    /// eq. 8 differs from eq. 10 by −0.000253 − 0.002 λ in log10 (worked out
    /// by hand in `model::capacity`), so
    /// |log10(strip/eq. 10) − (−0.000253 − 0.002 λ)| ≤ −log10(1 − s/W).
    #[test]
    fn strip_tends_to_eq10_for_wide_fairways(
        lpp_m in 10.0f64..250.0,
        width_over_s in 50.0f64..5000.0,
    ) {
        let s_m = BlockingArea::fujii(lpp_m).s_m;
        // Within the domain of widths (at most 100 km).
        let width_m = (width_over_s * s_m).min(fairway::model::domain::WIDTH_M.max);
        let width_over_s = width_m / s_m;
        let t = theory(lpp_m, width_m, None);
        let rounding = -0.000_253 - 0.002 * lambda_from_lpp(lpp_m);
        let gap = (t.strip.ships_per_h / t.eq10.ships_per_h).log10() - rounding;
        let allowed = -(1.0 - 1.0 / width_over_s).log10() + 1e-6;
        prop_assert!(gap.abs() <= allowed, "gap {gap} > {allowed} at W/s = {width_over_s}");
    }
}
