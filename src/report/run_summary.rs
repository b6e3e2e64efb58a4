//! The readable summary of a run that goes to the terminal: the measured
//! flow, density and speed, each capacity next to its theory.

use crate::scenario::Controller;
use crate::sim::measure::encounters::EncounterSummary;
use crate::sim::run::OneWaySummary;
use std::fmt::Write;

use super::number::fixed;
use crate::scenario::Scenario;
use crate::sim::measure::ships::LevelOfService;
use crate::sim::run::RunOutput;

/// The terminal summary of one run.
pub fn render_run(scenario: &Scenario, out: &RunOutput) -> String {
    let s = &out.summary;
    let t = &s.theory;
    let mut text = String::new();
    let _ = writeln!(
        text,
        "fairway run: {} (seed {}), {:.2} h simulated in {} steps of {} s; {:.2} s wall, {:.2e} ship-updates/s",
        s.name,
        s.seed,
        scenario.measure.window_end_s / 3600.0,
        s.steps,
        scenario.time.dt_s,
        s.wall_s,
        s.ship_updates as f64 / s.wall_s.max(1e-9)
    );
    let shape = if scenario.waterway.is_uniform_straight() {
        format!(
            "{:.0} m × {:.0} m",
            scenario.fairway.width_m, scenario.fairway.length_m
        )
    } else {
        let w = scenario.waterway.width();
        let bends = scenario.waterway.centreline().corners().len();
        format!(
            "{:.0} m along its centreline, {:.0}–{:.0} m wide, {bends} bend{} (theory at the bottleneck, {:.0} m)",
            scenario.fairway.length_m,
            w.narrowest().1,
            w.max_m(),
            if bends == 1 { "" } else { "s" },
            scenario.fairway.width_m
        )
    };
    let _ = writeln!(
        text,
        "  fairway {shape}, {:?} entry, lateral speed {} m/s, reference ship Lpp {:.1} m",
        scenario.entry.policy, scenario.lateral_speed_mps, t.reference_lpp_m
    );
    if let Some(source) = scenario
        .path
        .as_ref()
        .and_then(|p| p.centreline_geojson.as_ref())
    {
        let p = &source.projection;
        let _ = writeln!(
            text,
            "  centreline from {}: {} points about ({}, {}), azimuthal equidistant; legs within \
             {:.5} % of their geodesic lengths ({:.1} m in all)",
            source.file,
            p.points_m.len(),
            p.origin_lon_lat[0],
            p.origin_lon_lat[1],
            p.max_length_error * 100.0,
            p.geodesic_length_m
        );
    }
    let saturation = if s.saturated {
        "saturated: the queue never emptied"
    } else {
        "NOT saturated: the queue emptied, so this flow is not a capacity"
    };
    let _ = writeln!(
        text,
        "  flow at x = {:.0} m: {:.1} ships/h ({} crossings in {:.2} h; {saturation})",
        scenario.measure.gate_x_m,
        s.flow_ships_per_h,
        s.crossings,
        scenario.measure.window_s() / 3600.0
    );
    let _ = writeln!(
        text,
        "  density {:.2} per km², packing {}, space-mean speed {} kn, q/(k·W·v) {}",
        s.density_per_km2,
        packing_text(s.packing_rs, s.packing_reference_rs),
        fixed(s.space_mean_speed_kn, 2),
        fixed(s.flow_over_kv, 3)
    );
    if !s.directions.is_empty() {
        let t = &scenario.traffic;
        let _ = writeln!(
            text,
            "\n  two-way: each direction keeps to its starboard half, {:.1} m to starboard of the \
             centreline (separation {} m, passing distance {} m)",
            t.divider_m(),
            t.separation_m,
            t.passing_distance_m
        );
        let _ = writeln!(
            text,
            "  {:<9} {:>10} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}  saturated",
            "direction", "half, m", "ships/h", "strip", "÷ strip", "eq. 10", "÷ eq. 10", "per km²"
        );
        for d in &s.directions {
            let ds = &d.summary;
            let _ = writeln!(
                text,
                "  {:<9} {:>10.1} {:>9.1} {:>9.1} {:>9.3} {:>9.1} {:>9.3} {:>9.2}  {}",
                d.direction,
                d.lane_width_m,
                ds.flow_ships_per_h,
                ds.theory.strip_ships_per_h,
                ds.ratio_to_strip,
                ds.theory.eq10_ships_per_h,
                ds.ratio_to_eq10,
                ds.density_per_km2,
                if ds.saturated { "yes" } else { "NO" }
            );
        }
    }
    let _ = writeln!(
        text,
        "\n  {:<32} {:>9} {:>12}",
        if s.directions.is_empty() {
            "theory"
        } else {
            "theory (both halves)"
        },
        "ships/h",
        "measured ÷"
    );
    let mut row = |label: String, value: f64| {
        let _ = writeln!(
            text,
            "  {label:<32} {value:>9.1} {:>12.3}",
            s.flow_ships_per_h / value
        );
    };
    row(
        format!(
            "eq. 10 (band {:.0}–{:.0})",
            t.eq10_low_ships_per_h, t.eq10_high_ships_per_h
        ),
        t.eq10_ships_per_h,
    );
    row(
        format!("strip packing ({} rows)", t.strip_rows),
        t.strip_ships_per_h,
    );
    row(
        "strip upper bound (Oler)".to_string(),
        t.strip_upper_bound_ships_per_h,
    );
    row(format!("lanes ({})", t.lanes), t.lanes_ships_per_h);
    if let Some(w) = &s.wind {
        row(
            "possible strip packing (in wind)".to_string(),
            w.possible_strip_ships_per_h,
        );
        let _ = writeln!(
            text,
            "  wind: relative {:.1} m/s at {:.0}° off the bow; drift {:.2}°{}, swept width {:.1} m, s {:.1} m",
            w.reference.relative_speed_mps,
            w.reference.relative_angle_deg,
            w.reference.drift_deg,
            if w.reference.drift_capped {
                " (capped: the linear model's limit)"
            } else {
                ""
            },
            w.reference.swept_width_m,
            w.s_in_wind_m
        );
    }
    if !scenario.waterway.is_uniform_straight() {
        let _ = writeln!(
            text,
            "\n  {:<24} {:>8} {:>8} {:>9} {:>9} {:>12}",
            "section (chainage, m)", "width", "usable", "strip", "lanes", "measured ÷"
        );
        for sec in &s.sections {
            let bend = sec
                .bend_radius_m
                .map_or(String::new(), |r| format!(" R {r:.0}"));
            let _ = writeln!(
                text,
                "  {:<24} {:>8.1} {:>8.1} {:>9.1} {:>9.1} {:>12.3}",
                format!("{:.0}–{:.0}{bend}", sec.start_m, sec.end_m),
                sec.width_m,
                sec.usable_width_m,
                sec.strip_ships_per_h,
                sec.lanes_ships_per_h,
                s.flow_ships_per_h / sec.strip_ships_per_h
            );
        }
        if let Some(b) = &s.bottleneck {
            let _ = writeln!(
                text,
                "  bottleneck at {:.0} m: {:.1} m usable, strip {:.1} ships/h; the gate measured {:.1}",
                b.chainage_m, b.width_m, b.strip_ships_per_h, s.flow_ships_per_h
            );
        }
        for (direction, b) in per_direction(s, |s| &s.bottleneck) {
            if let Some(b) = b {
                bottleneck_flow_line(&mut text, direction, b);
            }
        }
    }
    let two_way = !s.directions.is_empty();
    for g in s.gates.iter().skip(if two_way { 0 } else { 1 }) {
        let _ = writeln!(
            text,
            "  gate at {:.0} m{}: {:.1} ships/h ({} crossings); strip there {:.1}, measured ÷ {:.3}",
            g.chainage_m,
            if two_way {
                format!(" ({})", g.direction)
            } else {
                String::new()
            },
            g.flow_ships_per_h,
            g.crossings,
            g.theory_ships_per_h,
            g.flow_ships_per_h / g.theory_ships_per_h
        );
    }
    for (direction, los) in per_direction(s, |s| &s.level_of_service) {
        if let Some(los) = los {
            level_of_service_lines(&mut text, direction, los);
        }
    }
    if two_way {
        encounter_line(&mut text, "meetings", &s.meetings, "M1");
    }
    encounter_line(
        &mut text,
        "overtakings",
        &s.overtakings,
        "M2, ships sailing freely",
    );
    for o in &s.one_way {
        one_way_line(&mut text, o, s.saturated);
    }
    for f in &s.ferries {
        ferry_line(&mut text, f, s.flow_ships_per_h);
    }
    let _ = writeln!(
        text,
        "\n  ships entered {}, exited {}, present {}; intrusions {}, clearance violations {}",
        s.ships_entered, s.ships_exited, s.ships_present, s.intrusions, s.clearance_violations
    );
    if let Some(b) = &s.steering_in_bends {
        let _ = writeln!(
            text,
            "  autopilot in the bends (Nomoto): the reference ship sweeps {:.2} m about its lane \
             (strays up to {:.2} m, rudder up to {:.1}°), the fleet's largest {:.2} m; \
             moves cut back by the plane rule {}, of them hard stops (beyond braking) {}",
            b.reference_swept_m,
            b.reference_offset_m,
            b.reference_max_rudder_deg,
            b.largest_swept_m,
            b.cutbacks,
            b.hard_stops
        );
    }
    for warning in out.theory.warnings.iter().chain(&out.summary.warnings) {
        let _ = writeln!(text, "warning: {warning}");
    }
    text
}

/// The meetings or overtakings of the window beside their theory, with
/// the closest passing and, for meetings, IWRAP's head-on candidates.
fn encounter_line(text: &mut String, what: &str, e: &EncounterSummary, eq: &str) {
    // A theory that rounds to 0.0/h has no ratio to show.
    let ratio = if e.theory_per_h >= 0.05 {
        format!(", measured ÷ {:.3}", e.per_h / e.theory_per_h)
    } else {
        String::new()
    };
    let passing = match (e.min_passing_m, e.passing_p05_m, e.passing_median_m) {
        (Some(min), Some(p05), Some(median)) => format!(
            "; hull to hull across at least {min:.1} m (5 % within {p05:.1} m, median {median:.1} m)"
        ),
        _ => String::new(),
    };
    let head_on = e
        .head_on_candidates_per_h
        .map(|h| format!("; IWRAP head-on candidates {h:.3}/h (eq. M3)"))
        .unwrap_or_default();
    let _ = writeln!(
        text,
        "  {what}: {} in the window and region, {:.1}/h; theory {:.1}/h (eq. {eq}){ratio}{passing}{head_on}",
        e.count, e.per_h, e.theory_per_h
    );
}

/// A crossing's ferries: their waits beside eq. G1 and G2, the line's
/// closures, and the main flow `flow_per_h` beside the flow without the
/// crossing and eq. G3.
fn ferry_line(text: &mut String, f: &crate::sim::run::crossing::FerrySummary, flow_per_h: f64) {
    let s = |v: Option<f64>| v.map_or("none".to_string(), |x| format!("{x:.1} s"));
    let priority = match f.priority {
        crate::scenario::CrossingPriority::GiveWay => "give way",
        crate::scenario::CrossingPriority::StandOn => "stand on",
    };
    let gap = match f.critical_gap_s {
        Some(tau) => format!(
            "; critical gap {tau:.1} s, main flow at the line {:.1}/h: Adams (eq. G1) {}, Tanner \
             (eq. G2, least headway {:.1} s) {}",
            f.main_flow_at_line_per_h,
            s(f.theory_wait_adams_s),
            f.min_headway_s,
            s(f.theory_wait_tanner_s)
        ),
        None => String::new(),
    };
    let _ = writeln!(
        text,
        "  ferries at {:.0} m ({priority}, Lpp {:.0} m at {:.1} kn, area r {:.1} s {:.1} m): {} \
         left in the window, {} still waiting at the end; wait mean {}, 95 % {}, longest {}; \
         gaps rejected {}{gap}; line closed {} per crossing",
        f.chainage_m,
        f.lpp_m,
        f.speed_kn,
        f.r_m,
        f.s_m,
        f.departures,
        f.waiting_at_end,
        s(f.wait_mean_s),
        s(f.wait_p95_s),
        s(f.wait_max_s),
        f.gaps_rejected,
        s(f.line_closed_s_mean),
    );
    if let Some(without) = f.main_flow_without_ships_per_h {
        let theory = f.theory_main_flow_ships_per_h.map_or(String::new(), |t| {
            format!(
                "; eq. G3 C (1 − n t_b) {t:.1} (measured ÷ {:.3})",
                flow_per_h / t
            )
        });
        let _ = writeln!(
            text,
            "    main flow {flow_per_h:.1} ships/h with the crossing, {without:.1} without it \
             (÷ {:.3}){theory}",
            flow_per_h / without
        );
    }
}

/// A one-way section's turns and flows beside eq. A1 (a capacity, so
/// the ratio only under saturated demand) and A2.
fn one_way_line(text: &mut String, o: &OneWaySummary, saturated: bool) {
    let pair = |v: [Option<f64>; 2], digits: usize| {
        v.map(|x| x.map_or("none".to_string(), |x| format!("{x:.digits$}")))
            .join(" / ")
    };
    let controller = match o.controller {
        Controller::Fixed { green_s } => format!("fixed, green {green_s:.0} s"),
        Controller::Demand {
            min_green_s,
            max_green_s,
        } => format!("demand, green {min_green_s:.0}–{max_green_s:.0} s"),
    };
    let flows = [o.flow_down_ships_per_h, o.flow_up_ships_per_h];
    let ratios = [0, 1].map(|k| o.theory_ships_per_h[k].map(|t| flows[k] / t));
    let ratio = if saturated {
        format!(" (measured ÷ {})", pair(ratios, 3))
    } else {
        String::new()
    };
    let delay = o
        .wait_mean_s
        .map_or("none".to_string(), |d| format!("{d:.0} s"));
    let webster = o
        .theory_wait_webster_s
        .map_or(String::new(), |w| format!(" (Webster, eq. A2: {w:.0} s)"));
    let _ = writeln!(
        text,
        "  one-way {:.0}–{:.0} m ({controller}): down / up {:.1} / {:.1} ships/h; eq. A1 {}{ratio}; greens {} s, clearances {} s; mean delay {delay}{webster}; opposing \
         ships in it at once: {}",
        o.from_m,
        o.to_m,
        flows[0],
        flows[1],
        pair(o.theory_ships_per_h, 1),
        pair(o.green_s, 0),
        pair(o.clearance_s, 0),
        if o.both_inside_steps == 0 {
            "never".to_string()
        } else {
            format!("at {} step ends", o.both_inside_steps)
        }
    );
}

/// The packing number: `ρ·r·s` for ships of one size; for mixed lengths
/// both `Σ rᵢsᵢ/A` and the reference ship's `ρ·r·s`, which differ.
fn packing_text(own_rs: f64, reference_rs: f64) -> String {
    if (own_rs - reference_rs).abs() <= 1e-9 * own_rs.abs().max(1.0) {
        format!("ρ·r·s {own_rs:.3}")
    } else {
        format!("Σ rᵢsᵢ/A {own_rs:.3} (ρ·r·s of the reference ship {reference_rs:.3})")
    }
}

/// The flows at a bottleneck's line: the most it carried and its
/// discharge out of a standing queue, beside its strip capacity.
fn bottleneck_flow_line(text: &mut String, direction: &str, b: &crate::sim::run::Bottleneck) {
    let label = direction_label(direction);
    let Some(max) = b.max_flow_ships_per_h else {
        return;
    };
    let _ = write!(
        text,
        "  at the bottleneck{label}: most over 15 min {max:.1} ships/h ({:.3} of strip)",
        max / b.strip_ships_per_h
    );
    let _ = match (b.discharge_ships_per_h, b.capacity_drop) {
        (Some(q), None) if b.one_lane => writeln!(
            text,
            "; out of a standing queue {q:.1} ({:.3} of strip, {} intervals), set by the one-way \
             section's turns",
            q / b.strip_ships_per_h,
            b.queue_intervals
        ),
        (Some(q), Some(drop)) => writeln!(
            text,
            "; out of a standing queue {q:.1} ({:.3} of strip, {} intervals): a capacity drop of {:.1} %",
            q / b.strip_ships_per_h,
            b.queue_intervals,
            100.0 * drop
        ),
        _ => writeln!(text, "; no queue stood upstream in the window"),
    };
}

/// `part` of the run's summary `s` (labelled `""`), then of each
/// direction's on a two-way fairway (labelled with the direction).
fn per_direction<'a, T: 'a>(
    s: &'a crate::sim::run::RunSummary,
    part: impl Fn(&'a crate::sim::run::RunSummary) -> &'a T + 'a,
) -> impl Iterator<Item = (&'a str, &'a T)> + 'a {
    std::iter::once(("", part(s))).chain(
        s.directions
            .iter()
            .map(move |d| (d.direction, part(&d.summary))),
    )
}

/// ` (down)` for a direction's line of a two-way run, nothing for the run's.
fn direction_label(direction: &str) -> String {
    if direction.is_empty() {
        String::new()
    } else {
        format!(" ({direction})")
    }
}

/// The waits and queue of a run under Poisson demand, beside the M/D/k
/// wait (`docs/models.md` §4.1).
fn level_of_service_lines(text: &mut String, direction: &str, los: &LevelOfService) {
    let label = direction_label(direction);
    let _ = writeln!(
        text,
        "\n  waits at the entrance{label}: {} ships arrived in the window, {} entered, {} still waiting",
        los.arrivals, los.entered, los.still_queued
    );
    let waits = if los.entered == 0 {
        "no ship that arrived in the window had entered by the end of the run, so there is no \
         wait to report"
            .to_string()
    } else {
        format!(
            "wait mean {:.1} s, median {:.1} s, 95 % {:.1} s, max {:.1} s",
            los.wait_mean_s, los.wait_p50_s, los.wait_p95_s, los.wait_max_s
        )
    };
    let delay = if los.delayed == 0 {
        "no ship that entered in the window left the fairway by the end of the run".to_string()
    } else {
        // A free ship's delay is 0 up to rounding: no "-0.0".
        format!("delay in the fairway {:.1} s", los.delay_mean_s.max(0.0))
    };
    let _ = writeln!(
        text,
        "  {waits}; queue mean {:.2}, max {}; {delay}",
        los.queue_mean, los.queue_max
    );
    let Some(q) = &los.theory else {
        let _ = writeln!(
            text,
            "  theory: none (the arrivals are not a Poisson stream of constant rate)"
        );
        return;
    };
    let theory = if q.wait_mean_s.is_finite() {
        format!("{:.1} s", q.wait_mean_s)
    } else {
        "unbounded (demand at or above the lanes capacity)".to_string()
    };
    let _ = writeln!(
        text,
        "  theory: M/D/{} with {:.1} ships/h on {} lane(s) of {:.1} s service (ρ = {:.3}): mean wait {theory}{}",
        q.lanes,
        q.demand_ships_per_h,
        q.lanes,
        q.service_s,
        q.utilisation,
        if q.lanes == 1 {
            " (exact)"
        } else {
            " (Cosmetatos)"
        }
    );
}
