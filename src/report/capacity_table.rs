//! The table printed by `fairway capacity`: each theory side by side, with
//! its ratio to eq. 10.

use std::fmt::Write;

use crate::model::traffic::theory::CapacityTheory;

/// A detailed, labelled report of one case.
pub fn render_case(t: &CapacityTheory) -> String {
    let mut out = String::new();
    let clearance_note = if t.bank_clearance_is_default {
        " (default s/2)"
    } else {
        ""
    };
    let _ = writeln!(
        out,
        "Theoretical capacity: Lpp {:.1} m ships in a fairway {:.1} m wide",
        t.lpp_m, t.width_m
    );
    let _ = writeln!(
        out,
        "  ship           λ = {:.3}, V = {:.2} kn = {:.2} m/s (eq. 4 gives V^co = {:.2} kn)",
        t.lambda, t.speed_kn, t.speed_mps, t.regression_speed_kn
    );
    let _ = writeln!(
        out,
        "  blocking area  r = {:.1} m, s = {:.1} m (eq. 5, 6; r band {:.1}–{:.1} m; speed exponent {})",
        t.r_m, t.s_m, t.r_band_m.low, t.r_band_m.high, t.speed_exponent
    );
    let _ = writeln!(
        out,
        "  fairway        W = {:.1} m = {:.2} s; bank clearance {:.1} m{clearance_note}",
        t.width_m, t.width_over_s, t.bank_clearance_m
    );
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "  {:<30} {:>9} {:>9} {:>7}  arrangement",
        "capacity", "ships/h", "÷ eq. 10", "ρ·r·s"
    );
    let eq10 = t.eq10.ships_per_h;
    let mut row = |label: &str, ships_per_h: f64, packing: &str, arrangement: String| {
        let _ = writeln!(
            out,
            "  {label:<30} {ships_per_h:>9.1} {:>9.3} {packing:>7}  {arrangement}",
            ships_per_h / eq10
        );
    };
    row(
        "eq. 10, wide fairway",
        eq10,
        "-",
        format!(
            "band ±0.14: {:.1}–{:.1} ships/h",
            t.eq10.low_ships_per_h, t.eq10.high_ships_per_h
        ),
    );
    row(
        "eq. 8 from its parts",
        t.eq8_ships_per_h,
        &format!("{:.3}", t.hex.packing_rs),
        "hexagonal over the whole width".to_string(),
    );
    row(
        "strip packing (App. III)",
        t.strip.ships_per_h,
        &format!("{:.3}", t.strip.packing_rs),
        strip_arrangement(t),
    );
    row(
        "strip upper bound (Oler)",
        t.strip.upper_bound_ships_per_h,
        "-",
        "no arrangement can exceed this".to_string(),
    );
    row(
        "lanes (App. IV)",
        t.lanes.ships_per_h,
        &format!("{:.3}", t.lanes.packing_rs),
        format!("{} lane(s) {:.1} m apart, headway r", t.lanes.lanes, t.s_m),
    );
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "  hexagonal density  {:.2} bows per km² (eq. 7)",
        t.hex.density_per_km2
    );
    match &t.min_headway {
        Some(h) => {
            let _ = writeln!(
                out,
                "  minimum headway    turn {:.1} m, stop {:.1} m (eq. 14, 15); r is {:.2}× the larger",
                h.turn_m,
                h.stop_m,
                t.r_m / h.governing_m()
            );
        }
        None => {
            let _ = writeln!(
                out,
                "  minimum headway    none: eq. 14 and 15 are shorter than the ship at this length"
            );
        }
    }
    push_warnings(&mut out, std::slice::from_ref(t));
    out
}

fn strip_arrangement(t: &CapacityTheory) -> String {
    if t.strip.rows == 1 {
        format!("1 row, pitch {:.1} m", t.strip.pitch_m)
    } else {
        format!(
            "{} rows {:.1} m apart, pitch {:.1} m",
            t.strip.rows, t.strip.spacing_m, t.strip.pitch_m
        )
    }
}

/// One line per case, for lists of lengths and widths.
pub fn render_table(cases: &[CapacityTheory]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:>7} {:>8} {:>6} {:>7} {:>7} {:>6} | {:>7} {:>15} | {:>7} {:>4} {:>6} | {:>7} {:>5} {:>6}",
        "Lpp_m",
        "width_m",
        "W/s",
        "r_m",
        "s_m",
        "V_kn",
        "eq10/h",
        "eq10 band",
        "strip/h",
        "rows",
        "÷eq10",
        "lanes/h",
        "lanes",
        "÷eq10"
    );
    for t in cases {
        let band = format!(
            "{:.1}–{:.1}",
            t.eq10.low_ships_per_h, t.eq10.high_ships_per_h
        );
        let _ = writeln!(
            out,
            "{:>7.1} {:>8.1} {:>6.2} {:>7.1} {:>7.1} {:>6.2} | {:>7.1} {:>15} | {:>7.1} {:>4} {:>6.3} | {:>7.1} {:>5} {:>6.3}",
            t.lpp_m,
            t.width_m,
            t.width_over_s,
            t.r_m,
            t.s_m,
            t.speed_kn,
            t.eq10.ships_per_h,
            band,
            t.strip.ships_per_h,
            t.strip.rows,
            t.strip.ratio_to_eq10,
            t.lanes.ships_per_h,
            t.lanes.lanes,
            t.lanes.ratio_to_eq10
        );
    }
    push_warnings(&mut out, cases);
    out
}

fn push_warnings(out: &mut String, cases: &[CapacityTheory]) {
    let mut seen: Vec<&str> = Vec::new();
    for warning in cases.iter().flat_map(|t| &t.warnings) {
        if !seen.contains(&warning.as_str()) {
            seen.push(warning);
            let _ = writeln!(out, "warning: {warning}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::traffic::theory::CapacityCase;

    #[test]
    fn case_report_names_every_theory() {
        let t = CapacityTheory::evaluate(&CapacityCase::new(25.0, 250.0)).unwrap();
        let text = render_case(&t);
        for needle in [
            "eq. 10",
            "strip packing",
            "lanes",
            "Oler",
            "eq. 14, 15",
            "2 rows",
        ] {
            assert!(text.contains(needle), "missing {needle}:\n{text}");
        }
    }

    #[test]
    fn table_has_a_line_per_case() {
        let cases: Vec<_> = [12.5, 25.0, 50.0]
            .iter()
            .map(|&lpp_m| CapacityTheory::evaluate(&CapacityCase::new(lpp_m, 1000.0)).unwrap())
            .collect();
        assert_eq!(render_table(&cases).lines().count(), 4);
    }
}
