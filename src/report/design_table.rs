//! Text reports of `fairway rudder` and `fairway manoeuvre`.

use std::fmt::Write;

use crate::study::design::{ManoeuvreReport, RudderReport};

/// The rudder-area table.
pub fn render_rudder(r: &RudderReport) -> String {
    let h = &r.hull;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Rudder area A_R/(L d): L {:.1} m, B {:.2} m, d {:.2} m, C_B {:.3} (p = B C_B/d = {:.3}, k = 2d/L = {:.4})",
        h.lpp_m, h.beam_m, h.draught_m, h.cb, r.p, r.k
    );
    let area = |ratio: f64| ratio * h.lpp_m * h.draught_m;
    let mut row = |rule: &str, ratio: Option<f64>, note: String| {
        let _ = match ratio {
            Some(v) => writeln!(
                out,
                "  {rule:<34} {v:>8.5}  A_R = {:>7.2} m²  {note}",
                area(v)
            ),
            None => writeln!(out, "  {rule:<34} {:>8}  {note}", "-"),
        };
    };
    row(
        "DNV 1964 (eq. 1)",
        Some(r.dnv),
        "1 + 25 (B/L)², over 100".into(),
    );
    let my = &r.murahashi_yamada;
    let stability_note = match my.stability {
        Some(_) => format!("γ = {} (assumed unless --gamma)", my.gamma),
        None => format!(
            "none: eq. 2 gives no positive area, the hull is course-stable (γ = {})",
            my.gamma
        ),
    };
    row(
        "Murahashi–Yamada stability (eq. 2)",
        my.stability,
        stability_note,
    );
    row(
        "Murahashi–Yamada turning (eq. 3)",
        Some(my.turning),
        "60° in 3 lengths".into(),
    );
    row(
        "Murahashi–Yamada required",
        Some(my.required),
        "the larger".into(),
    );
    let nk_note = match (&r.nk_inputs, r.nk) {
        (None, _) => {
            "needs --speed-kn, --propeller-diameter, --rudder-height, --aspect-ratio".to_string()
        }
        (Some(i), Some(_)) => format!(
            "28 s steering time at {} kn; D {} m, h {} m, Λ {}",
            i.speed_kn, i.propeller_diameter_m, i.rudder_height_m, i.aspect_ratio
        ),
        (Some(_), None) => "no area allows 28 s: 7.22 L/V is shorter".to_string(),
    };
    row("NK proposal (eq. 4–7)", r.nk, nk_note);
    out
}

/// The manoeuvre report.
pub fn render_manoeuvre(m: &ManoeuvreReport) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Manoeuvres: Lpp {:.1} m at {:.2} kn; K′ {:.3}, T′ {:.3} ({}); K {:.4} /s, T {:.1} s; Norrbin P {:.3}",
        m.lpp_m, m.speed_kn, m.k_prime, m.t_prime, m.indices_source, m.k_per_s, m.t_s, m.norrbin_p
    );
    let _ = writeln!(
        out,
        "  turning circle, {}° rudder at {:.2}°/s      simulated   Fujii Table 2   ratio",
        m.turning.rudder_deg, m.rudder_rate_deg_per_s
    );
    let t = &m.table2;
    for (label, sim, fujii) in [
        ("advance", m.turning.advance_m, t.advance_m),
        ("transfer", m.turning.transfer_m, t.transfer_m),
        (
            "tactical diameter",
            m.turning.tactical_diameter_m,
            t.tactical_diameter_m,
        ),
        (
            "steady radius",
            m.turning.steady_radius_m,
            t.turning_radius_m,
        ),
    ] {
        let _ = writeln!(
            out,
            "    {label:<38} {sim:>9.1} m {fujii:>11.1} m {:>7.3}",
            sim / fujii
        );
    }
    let _ = writeln!(
        out,
        "    analytic steady radius V/(K δ)         {:>9.1} m",
        m.turning.analytic_radius_m
    );
    let z = &m.zigzag;
    let _ = writeln!(
        out,
        "  zig-zag {}°/{}°: first overshoot {:.2}°, second {:.2}°, first reversal at {:.1} s",
        z.rudder_deg,
        z.switch_heading_deg,
        z.first_overshoot_deg,
        z.second_overshoot_deg,
        z.time_to_first_switch_s
    );
    if m.turning.rudder_deg != 35.0 {
        let _ = writeln!(
            out,
            "  (Table 2 values are for full rudder; compare at --rudder-deg 35)"
        );
    }
    if let Some(b) = &m.bend {
        let _ = writeln!(
            out,
            "  bend of radius {:.1} m turning {:.1}°, autopilot with the wheel-over V T = {:.1} m ahead:",
            b.radius_m, b.turn_deg, b.lag_distance_m
        );
        let _ = writeln!(
            out,
            "    off the lane: {:.2} m to port, {:.2} m to starboard; swept width {:.2} m beyond the hull's",
            b.port_m, b.starboard_m, b.swept_m
        );
        let _ = writeln!(
            out,
            "    rudder: steady {:.2}°, largest {:.2}°{}; largest heading off the tangent {:.2}°{}",
            b.steady_rudder_deg,
            b.max_rudder_deg,
            if b.hard_over {
                " (hard over: tighter than it can steer with rudder to spare)"
            } else {
                ""
            },
            b.max_heading_deg,
            if b.settled {
                ""
            } else {
                "; did not come back onto its lane"
            }
        );
    }
    out
}
