//! A two-way run from its two directions' runs: totals at the fairway's own
//! gates and region, beside the theory of both halves.

use crate::scenario::{Direction, Scenario};
use crate::sim::measure::encounters::{Encounter, meeting_summary, overtaking_summary};
use crate::sim::measure::gate::{Crossing, gate_flow};
use crate::sim::measure::region::kv_ships_per_h;

use super::alternation::OneWaySummary;
use super::driver::{DirectionOutput, RunOutput};
use super::finish::{counted, in_time_order, region_area_m2, stream_flow};
use super::summary::{
    BendSteering, Bottleneck, DirectionSummary, GateSummary, RunSummary, WindSummary,
};

/// The run of a two-way fairway from its two directions' runs: totals at
/// the fairway's own gates and region, beside the theory of both halves.
pub(super) fn both_directions(
    whole: &Scenario,
    parts: [(&Scenario, RunOutput); 2],
    (meetings, one_way): (Vec<Encounter>, Vec<OneWaySummary>),
) -> RunOutput {
    let [(down_scenario, down), (up_scenario, up)] = parts;
    let spec = whole.measure;
    let l_m = whole.fairway.length_m;
    // Each direction's overtakings in the fairway's frame, with the
    // meetings, in time order.
    let mut encounters = meetings;
    encounters.extend(down.encounters.iter().copied());
    encounters.extend(up.encounters.iter().map(|e| Encounter {
        direction_a: Direction::Up,
        direction_b: Direction::Up,
        ..e.mirrored(l_m)
    }));
    encounters.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    let window_s = (spec.window_start_s, spec.window_end_s);
    let streams = [&down, &up].map(|o| {
        stream_flow(
            &o.ships,
            window_s,
            o.summary.flow_ships_per_h,
            o.summary.space_mean_speed_kn,
        )
    });
    let sections = whole.waterway.sections();
    let meetings = meeting_summary(&encounters, counted(whole, &sections), &streams);
    let overtakings = overtaking_summary(&encounters, counted(whole, &sections), &streams);
    let mut merged: Vec<Crossing> = down
        .crossings
        .iter()
        .chain(&up.crossings)
        .copied()
        .collect();
    merged.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    let gate = gate_flow(&merged, spec.window_start_s, spec.window_end_s);
    let flow = gate.flow_ships_per_h;
    let (d, u) = (&down.summary, &up.summary);
    // Region totals: bows (density × area) add up over the two halves.
    let (area_d_m2, _) = region_area_m2(down_scenario);
    let (area_u_m2, _) = region_area_m2(up_scenario);
    let (whole_area_m2, whole_width_m) = region_area_m2(whole);
    let bows_d = d.density_per_km2 * area_d_m2;
    let bows_u = u.density_per_km2 * area_u_m2;
    let density_per_km2 = (bows_d + bows_u) / whole_area_m2;
    let packing_rs = (d.packing_rs * area_d_m2 + u.packing_rs * area_u_m2) / whole_area_m2;
    let packing_reference_rs =
        (d.packing_reference_rs * area_d_m2 + u.packing_reference_rs * area_u_m2) / whole_area_m2;
    let weighted = |v: f64, w: f64| if w > 0.0 { v * w } else { 0.0 };
    let space_mean_speed_kn = (weighted(d.space_mean_speed_kn, bows_d)
        + weighted(u.space_mean_speed_kn, bows_u))
        / (bows_d + bows_u);
    let kv_ships_per_h = kv_ships_per_h(density_per_km2, whole_width_m, space_mean_speed_kn);
    let theory = d.theory.both_directions();
    let mut warnings = Vec::new();
    for (direction, s) in [(Direction::Down, d), (Direction::Up, u)] {
        let label = direction.label();
        warnings.extend(s.warnings.iter().map(|w| format!("{label}: {w}")));
    }
    let gates = d
        .gates
        .iter()
        .zip(&u.gates)
        .flat_map(|(gd, gu)| {
            let up_gate = GateSummary {
                chainage_m: l_m - gu.chainage_m,
                direction: Direction::Up.label(),
                ..gu.clone()
            };
            let both = GateSummary {
                chainage_m: gd.chainage_m,
                direction: "both",
                flow_ships_per_h: gd.flow_ships_per_h + gu.flow_ships_per_h,
                crossings: gd.crossings + gu.crossings,
                theory_ships_per_h: gd.theory_ships_per_h + gu.theory_ships_per_h,
            };
            [gd.clone(), up_gate, both]
        })
        .collect();
    let summary = RunSummary {
        name: whole.name.clone(),
        seed: whole.seed,
        flow_ships_per_h: flow,
        crossings: gate.crossings,
        headway_mean_s: gate.headway_mean_s,
        headway_cv: gate.headway_cv,
        density_per_km2,
        packing_rs,
        packing_reference_rs,
        space_mean_speed_kn,
        flow_over_kv: flow / kv_ships_per_h,
        saturated: d.saturated && u.saturated,
        ships_entered: d.ships_entered + u.ships_entered,
        ships_exited: d.ships_exited + u.ships_exited,
        ships_present: d.ships_present + u.ships_present,
        intrusions: d.intrusions + u.intrusions,
        clearance_violations: d.clearance_violations + u.clearance_violations,
        conservation_failures: d.conservation_failures + u.conservation_failures,
        theory,
        ratio_to_eq10: flow / theory.eq10_ships_per_h,
        ratio_to_strip: flow / theory.strip_ships_per_h,
        ratio_to_lanes: flow / theory.lanes_ships_per_h,
        packing_over_strip: packing_rs / theory.strip_packing_rs,
        wind: d.wind.map(|w| WindSummary {
            possible_strip_ships_per_h: 2.0 * w.possible_strip_ships_per_h,
            possible_lanes_ships_per_h: 2.0 * w.possible_lanes_ships_per_h,
            ratio_to_possible_strip: flow / (2.0 * w.possible_strip_ships_per_h),
            ..w
        }),
        relative_samples: d.relative_samples + u.relative_samples,
        warnings,
        // Nothing measured only when neither direction measured anything: one
        // direction's flow is still a flow (its warning says the other's).
        measured_nothing: d.measured_nothing && u.measured_nothing,
        stalls: [d.stalls.as_slice(), &u.stalls].concat(),
        stalled: d.stalled || u.stalled,
        steps: d.steps,
        ship_updates: d.ship_updates + u.ship_updates,
        fairway_length_m: d.fairway_length_m,
        // The two directions' bottleneck lines lie apart: each one's flows
        // there are in its own summary.
        bottleneck: d.bottleneck.map(|b| Bottleneck {
            width_m: if b.one_lane {
                b.width_m
            } else {
                2.0 * b.width_m
            },
            strip_ships_per_h: if b.one_lane {
                b.strip_ships_per_h
            } else {
                2.0 * b.strip_ships_per_h
            },
            max_flow_ships_per_h: None,
            discharge_ships_per_h: None,
            capacity_drop: None,
            queue_intervals: 0,
            ..b
        }),
        meetings,
        overtakings,
        one_way,
        ferries: Vec::new(),
        steering_in_bends: BendSteering::both(d.steering_in_bends, u.steering_in_bends),
        sections: d
            .sections
            .iter()
            .map(|s| s.both_directions(&down_scenario.waterway))
            .collect(),
        gates,
        directions: [
            (Direction::Down, down_scenario, d),
            (Direction::Up, up_scenario, u),
        ]
        .into_iter()
        .map(|(dir, s, summary)| DirectionSummary {
            direction: dir.label(),
            lane_width_m: s.entrance_width_m(),
            summary: summary.clone(),
        })
        .collect(),
        level_of_service: None,
        wall_s: d.wall_s,
    };
    let mut relative_positions = down.relative_positions;
    relative_positions.extend(up.relative_positions);
    RunOutput {
        summary,
        theory: whole.theory.clone(),
        crossings: merged,
        encounters,
        turns: Vec::new(),
        ferry_crossings: Vec::new(),
        final_ferries: Vec::new(),
        relative_positions,
        final_ships: Vec::new(),
        ships: Vec::new(),
        timeseries: [down.timeseries, up.timeseries].concat(),
        gate_crossings: in_time_order([down.gate_crossings, up.gate_crossings].concat()),
        timeseries_gates: [down.timeseries_gates, up.timeseries_gates].concat(),
        timeseries_sections: [down.timeseries_sections, up.timeseries_sections].concat(),
        directions: vec![
            DirectionOutput {
                direction: Direction::Down,
                scenario: down_scenario.clone(),
                crossings: down.crossings,
                final_ships: down.final_ships,
                ships: down.ships,
            },
            DirectionOutput {
                direction: Direction::Up,
                scenario: up_scenario.clone(),
                crossings: up.crossings,
                final_ships: up.final_ships,
                ships: up.ships,
            },
        ],
    }
}
