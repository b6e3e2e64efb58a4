//! The output of one finished simulation: its gates, region, waits and
//! warnings, beside the theory.

use crate::geometry::waterway::Section;
use crate::model::traffic::packing::HEX_PACKING_NUMBER;
use crate::model::traffic::theory::bank_overhang_warning;
use crate::model::units::{M2_PER_KM2, SECONDS_PER_HOUR};
use crate::scenario::{DemandModel, Direction, MeasureSpec, Scenario};
use crate::sim::engine::Simulation;
use crate::sim::measure::bottleneck::discharge;
use crate::sim::measure::encounters::{Counted, StreamFlow, meeting_summary, overtaking_summary};
use crate::sim::measure::gate::gate_flow;
use crate::sim::measure::region::kv_ships_per_h;
use crate::sim::measure::sections::{queued_in, section_rows};
use crate::sim::measure::series::{GateIntervalRow, gate_interval_rows, interval_rows};
use crate::sim::measure::ships::{GateCrossing, LevelOfService, QueueTheory, ShipRecord};
use crate::sim::measure::stalls::Stall;

use super::driver::RunOutput;
use super::summary::{
    BendSteering, Bottleneck, GateSummary, RunSummary, TheoryAlongside, WindSummary,
};

/// The waits and queue of `sim`'s window under random demand, beside the
/// M/D/k queue of its lanes (`docs/models.md` §4.1) when the rate is
/// constant.
pub(super) fn level_of_service(sim: &Simulation) -> Option<LevelOfService> {
    let scenario = sim.scenario();
    let theory = match &scenario.demand {
        DemandModel::Saturated => return None,
        DemandModel::Poisson { ships_per_h } => Some(*ships_per_h),
        DemandModel::Profile { .. } | DemandModel::Schedule { .. } => None,
    };
    let t = &scenario.theory;
    let spec = scenario.measure;
    Some(LevelOfService::measure(
        sim.records(),
        sim.queued_arrivals_s(),
        sim.queue_samples(),
        (spec.window_start_s, spec.window_end_s),
        scenario.fairway.length_m,
        theory.map(|ships_per_h| QueueTheory::new(ships_per_h, t.lanes.lanes, t.lanes.ships_per_h)),
    ))
}

/// The water area and mean width of `scenario`'s density region.
pub(super) fn region_area_m2(scenario: &Scenario) -> (f64, f64) {
    let spec = scenario.measure;
    let region_length_m = spec.region_x1_m - spec.region_x0_m;
    if scenario.waterway.is_uniform_straight() {
        (
            region_length_m * scenario.fairway.width_m,
            scenario.fairway.width_m,
        )
    } else {
        let area_m2 = scenario
            .waterway
            .area_m2(spec.region_x0_m, spec.region_x1_m);
        (area_m2, area_m2 / region_length_m)
    }
}

pub(super) fn wind_summary(scenario: &Scenario, flow: f64) -> Option<WindSummary> {
    let reference = scenario.reference.wind?;
    let possible = scenario.possible_theory.as_ref()?;
    Some(WindSummary {
        reference,
        s_in_wind_m: possible.s_m,
        possible_strip_ships_per_h: possible.strip.ships_per_h,
        possible_lanes_ships_per_h: possible.lanes.ships_per_h,
        ratio_to_possible_strip: flow / possible.strip.ships_per_h,
    })
}

/// The notes that say how to read a run, and whether it measured nothing.
pub(super) fn run_warnings(
    scenario: &Scenario,
    relative_samples: usize,
    gate: &crate::sim::measure::gate::GateFlow,
    speed_kn: f64,
    saturated: bool,
) -> Vec<String> {
    let mut warnings = Vec::new();
    let window = &scenario.measure;
    if gate.crossings == 0 {
        warnings.push(format!(
            "no ship crossed the gate at {:.0} m between {:.0} s and {:.0} s: nothing was measured",
            window.gate_x_m, window.window_start_s, window.window_end_s
        ));
    }
    if scenario.time.initial == crate::scenario::InitialState::Empty {
        let reach_s = scenario.first_reach_s();
        if window.window_start_s < reach_s {
            warnings.push(format!(
                "the window opens at {:.0} s, before the first ship can reach the gate (about \
                 {reach_s:.0} s): part of it measures the fairway filling up, not its capacity; \
                 lengthen time.warmup_h",
                window.window_start_s
            ));
        }
    }
    if !speed_kn.is_finite() {
        warnings.push(
            "no ship was in the density region during the window: density and speed are undefined"
                .into(),
        );
    }
    if scenario.reference.wind.is_some_and(|w| w.drift_capped) {
        warnings.push(format!(
            "the wind drives the reference ship past the {:.0}° drift up to which the linear sway model is \
             used: its drift is held at that limit, so its swept width \
             and blocking area are too small and the capacity in this wind is too high",
            crate::model::wind::drift::MAX_DRIFT_RAD.to_degrees()
        ));
    }
    if !saturated {
        warnings.push(
            "the entrance queue emptied during the window: the flow follows the demand and is \
             not a capacity"
                .into(),
        );
    }
    if relative_samples >= crate::sim::measure::relative::MAX_SAMPLES {
        warnings.push(format!(
            "relative positions stopped at {relative_samples} samples; raise measure.relative_sample_s"
        ));
    }
    if scenario.time.initial == crate::scenario::InitialState::Lattice {
        let reach_s =
            scenario.measure.gate_x_m / crate::model::units::kn_to_mps(scenario.reference.speed_kn);
        if scenario.measure.window_start_s < reach_s {
            warnings.push(format!(
                "warm start: the window opens at {:.0} s, before ships that entered reach the gate \
                 (about {reach_s:.0} s), so the flow measures the initial lattice, not the entry policy",
                scenario.measure.window_start_s
            ));
        }
    }
    warnings
}

/// What a stall says: where and when ships stopped, and whether that was
/// in the window, whose flow it then makes no capacity.
pub(super) fn stall_warning(s: &Stall, spec: &MeasureSpec) -> String {
    let ships = if s.ships == 1 { "ship" } else { "ships" };
    let when = if s.overlaps(spec.window_start_s, spec.window_end_s) {
        "in the window: the flow measured is that of a locked fairway, not a capacity"
    } else {
        "before the window, which it leaves alone"
    };
    format!(
        "stall: {} {ships} stopped, the foremost at {:.0} m, from {:.0} s to {:.0} s (no progress \
             for measure.stall_after_s = {:.0} s), {when}",
        s.ships, s.chainage_m, s.from_s, s.to_s, spec.stall_after_s
    )
}

/// The gates of a run: the first from its crossings, the others from their
/// times; each beside the strip capacity of its section.
pub(super) fn gate_summaries(
    scenario: &Scenario,
    sim: &Simulation,
    sections: &[crate::scenario::SectionTheory],
    first_flow: f64,
    first_crossings: u64,
) -> Vec<GateSummary> {
    let gates_m: Vec<f64> = if scenario.gates_m.is_empty() {
        vec![scenario.measure.gate_x_m]
    } else {
        scenario.gates_m.clone()
    };
    let spec = scenario.measure;
    let theory_at = |s_m: f64| {
        sections
            .iter()
            .find(|s| s.start_m <= s_m && s_m <= s.end_m)
            .map_or(scenario.theory.strip.ships_per_h, |s| s.strip_ships_per_h)
    };
    gates_m
        .iter()
        .enumerate()
        .map(|(k, &s_m)| {
            let (flow_ships_per_h, crossings) = if k == 0 {
                (first_flow, first_crossings)
            } else {
                let times = &sim.other_gate_times_s()[k - 1];
                let n = times
                    .iter()
                    .filter(|t| (spec.window_start_s..=spec.window_end_s).contains(*t))
                    .count() as u64;
                (n as f64 * SECONDS_PER_HOUR / spec.window_s(), n)
            };
            GateSummary {
                chainage_m: s_m,
                direction: "down",
                flow_ships_per_h,
                crossings,
                theory_ships_per_h: theory_at(s_m),
            }
        })
        .collect()
}

/// The bottleneck of `sim`'s fairway among its `sections`, with the flows
/// at the line across it: the most it carried, and its discharge out of a
/// queue standing upstream, in the fairway or at the entrance.
pub(super) fn bottleneck(
    sim: &Simulation,
    sections: &[crate::scenario::SectionTheory],
    run_end_s: f64,
) -> Option<Bottleneck> {
    let scenario = sim.scenario();
    let (chainage_m, section) = scenario.bottleneck(sections)?;
    let (_, times_s) = sim.bottleneck_crossings()?;
    let cuts = sim.sections();
    // The ships queued in the sections that reach upstream of the line,
    // and those waiting at the entrance (always some under saturated
    // demand).
    let upstream = ((chainage_m / cuts.section_m).ceil() as usize).min(cuts.count);
    let saturated = scenario.demand.is_saturated();
    let queued_upstream: Vec<f64> = queued_in(
        sim.section_cells(),
        cuts.count,
        0..upstream,
        scenario.measure.interval_s,
        run_end_s,
    )
    .into_iter()
    .zip(sim.series())
    .map(|(in_fairway, sums)| {
        let at_entrance = if saturated {
            f64::INFINITY
        } else {
            sums.queue.mean()
        };
        in_fairway + at_entrance
    })
    .collect();
    let spec = scenario.measure;
    let flows = discharge(
        times_s,
        &queued_upstream,
        spec.interval_s,
        run_end_s,
        (spec.window_start_s, spec.window_end_s),
    );
    let one_lane = scenario.waterway.is_whole_width(chainage_m, chainage_m);
    Some(Bottleneck {
        chainage_m,
        width_m: section.usable_width_m,
        strip_ships_per_h: section.strip_ships_per_h,
        max_flow_ships_per_h: flows.max_flow_ships_per_h,
        discharge_ships_per_h: flows.discharge_ships_per_h,
        capacity_drop: flows.capacity_drop.filter(|_| !one_lane),
        queue_intervals: flows.queue_intervals,
        one_lane,
    })
}

/// The window and region of `scenario` over which encounters count, and
/// its `sections`.
pub(super) fn counted<'a>(scenario: &Scenario, sections: &'a [Section]) -> Counted<'a> {
    let spec = scenario.measure;
    Counted {
        window_s: (spec.window_start_s, spec.window_end_s),
        region_m: (spec.region_x0_m, spec.region_x1_m),
        sections,
    }
}

/// What the theory of encounters needs of a stream whose gate gave `flow`
/// (ships/h) over `window_s` at `space_mean_speed_kn`: those, and the
/// desired speeds of its `ships` that crossed the gate in the window.
pub(super) fn stream_flow(
    ships: &[ShipRecord],
    window_s: (f64, f64),
    flow: f64,
    space_mean_speed_kn: f64,
) -> StreamFlow {
    StreamFlow {
        flow_ships_per_h: flow,
        space_mean_speed_kn,
        gate_speeds_kn: ships
            .iter()
            .filter(|r| (window_s.0..=window_s.1).contains(&r.gate_s))
            .map(|r| r.speed_kn)
            .collect(),
    }
}

/// The run of one simulation.
pub(super) fn finish(sim: &Simulation, direction: Direction, steps: u64, wall_s: f64) -> RunOutput {
    let scenario = sim.scenario();
    let run_end_s = steps as f64 * scenario.time.dt_s;
    let theory = scenario.theory.clone();
    let spec = scenario.measure;
    let gate = gate_flow(sim.crossings(), spec.window_start_s, spec.window_end_s);
    let (region_area_m2, region_width_m) = region_area_m2(scenario);
    let region = sim.region().stats(region_area_m2);
    let counters = *sim.counters();
    let alongside = TheoryAlongside::from(&theory);
    let sections = scenario.section_theories();
    let waterway_sections = scenario.waterway.sections();
    let flow = gate.flow_ships_per_h;
    let saturated = counters.empty_queue_steps_in_window == 0;
    let kv_ships_per_h = kv_ships_per_h(
        region.density_per_km2,
        region_width_m,
        region.space_mean_speed_kn,
    );
    let level_of_service = level_of_service(sim);
    let mut warnings = run_warnings(
        scenario,
        sim.relative_positions().len(),
        &gate,
        region.space_mean_speed_kn,
        saturated,
    );
    let packing_rs = region.packing_rs;
    let packing_reference_rs = region.density_per_km2 / M2_PER_KM2 * theory.r_m * theory.s_m;
    let one_size = (packing_rs - packing_reference_rs).abs() <= 1e-9 * packing_rs;
    let bank_clearance_m = scenario.reference.bank_clearance_m;
    if packing_rs > HEX_PACKING_NUMBER && one_size && bank_clearance_m < theory.s_m / 2.0 {
        warnings.push(bank_overhang_warning(
            bank_clearance_m,
            theory.s_m,
            "the measured packing",
            packing_rs,
        ));
    } else if packing_rs > HEX_PACKING_NUMBER && !one_size {
        warnings.push(format!(
            "the fleet of mixed lengths packs Σ rᵢsᵢ/A = {packing_rs:.3}, above the hexagonal \
             limit {HEX_PACKING_NUMBER:.4}, which holds for ships of one size: small ships fit \
             abreast where the reference ship fits one. Compare the limit with ρ·r·s of the \
             reference ship, as eq. 10 does for mixed traffic: {packing_reference_rs:.3} here"
        ));
    }
    if let Some(los) = level_of_service.filter(|l| l.still_queued > 0) {
        warnings.push(format!(
            "{} of the {} ships that arrived in the window were still waiting at its end: the \
             waits leave them out, so they are too low; lengthen time.measure_h or lower the demand",
            los.still_queued, los.arrivals
        ));
    }
    // At the fairway's chainage: the up ships sail a mirrored waterway.
    let length_m = scenario.fairway.length_m;
    let stalls: Vec<Stall> = sim
        .stall_watch()
        .stalls(direction.label())
        .into_iter()
        .map(|s| match direction {
            Direction::Down => s,
            Direction::Up => Stall {
                chainage_m: length_m - s.chainage_m,
                ..s
            },
        })
        .collect();
    warnings.extend(stalls.iter().map(|s| stall_warning(s, &spec)));
    let stalled = stalls
        .iter()
        .any(|s| s.overlaps(spec.window_start_s, spec.window_end_s));
    let summary = RunSummary {
        name: scenario.name.clone(),
        seed: scenario.seed,
        flow_ships_per_h: flow,
        crossings: gate.crossings,
        headway_mean_s: gate.headway_mean_s,
        headway_cv: gate.headway_cv,
        density_per_km2: region.density_per_km2,
        packing_rs,
        packing_reference_rs,
        space_mean_speed_kn: region.space_mean_speed_kn,
        flow_over_kv: flow / kv_ships_per_h,
        saturated,
        ships_entered: counters.entered,
        ships_exited: counters.exited,
        ships_present: sim.ships().len() as u64,
        intrusions: counters.intrusions,
        clearance_violations: counters.clearance_violations,
        conservation_failures: counters.conservation_failures,
        theory: alongside,
        ratio_to_eq10: flow / alongside.eq10_ships_per_h,
        ratio_to_strip: flow / alongside.strip_ships_per_h,
        ratio_to_lanes: flow / alongside.lanes_ships_per_h,
        packing_over_strip: region.packing_rs / alongside.strip_packing_rs,
        wind: wind_summary(scenario, flow),
        fairway_length_m: scenario.fairway.length_m,
        bottleneck: bottleneck(sim, &sections, run_end_s),
        meetings: meeting_summary(&[], counted(scenario, &waterway_sections), &[]),
        one_way: Vec::new(),
        ferries: Vec::new(),
        overtakings: overtaking_summary(
            sim.overtakings(),
            counted(scenario, &waterway_sections),
            &[stream_flow(
                sim.records(),
                (spec.window_start_s, spec.window_end_s),
                flow,
                region.space_mean_speed_kn,
            )],
        ),
        steering_in_bends: BendSteering::of(scenario, &counters),
        gates: gate_summaries(scenario, sim, &sections, flow, gate.crossings),
        sections,
        directions: Vec::new(),
        relative_samples: sim.relative_positions().len() as u64,
        warnings,
        measured_nothing: gate.crossings == 0,
        stalls,
        stalled,
        steps,
        ship_updates: counters.ship_updates,
        level_of_service,
        wall_s,
    };
    RunOutput {
        summary,
        theory,
        crossings: sim.crossings().to_vec(),
        encounters: sim.overtakings().to_vec(),
        turns: Vec::new(),
        ferry_crossings: Vec::new(),
        final_ferries: Vec::new(),
        relative_positions: sim.relative_positions().to_vec(),
        final_ships: sim.ships().to_vec(),
        ships: sim.records().to_vec(),
        timeseries: interval_rows(
            direction.label(),
            sim.series(),
            sim.crossings().iter().map(|c| c.t_s),
            &queued_in(
                sim.section_cells(),
                sim.sections().count,
                0..sim.sections().count,
                spec.interval_s,
                run_end_s,
            ),
            region_area_m2,
            spec.interval_s,
            steps as f64 * scenario.time.dt_s,
            (spec.window_start_s, spec.window_end_s),
            !scenario.demand.is_saturated(),
        ),
        timeseries_gates: gates_by_interval(sim, direction, run_end_s),
        timeseries_sections: section_rows(
            direction.label(),
            sim.sections(),
            sim.section_cells(),
            spec.interval_s,
            run_end_s,
            (spec.window_start_s, spec.window_end_s),
            &|x0_m, x1_m| scenario.waterway.area_m2(x0_m, x1_m),
            direction == Direction::Up,
        ),
        gate_crossings: in_time_order(
            sim.gate_crossings()
                .iter()
                .map(|g| GateCrossing {
                    direction: direction.label().to_string(),
                    id: g.id,
                    gate_m: g.gate_m,
                    t_s: g.t_s,
                })
                .collect(),
        ),
        directions: Vec::new(),
    }
}

/// Every gate's crossings by interval: the first gate's, then the others'
/// in the scenario's order.
pub(super) fn gates_by_interval(
    sim: &Simulation,
    direction: Direction,
    run_end_s: f64,
) -> Vec<GateIntervalRow> {
    let scenario = sim.scenario();
    let spec = scenario.measure;
    let first: Vec<f64> = sim.crossings().iter().map(|c| c.t_s).collect();
    let others = scenario
        .gates_m
        .iter()
        .skip(1)
        .zip(sim.other_gate_times_s());
    std::iter::once((&spec.gate_x_m, &first))
        .chain(others)
        .flat_map(|(&gate_m, times)| {
            gate_interval_rows(
                direction.label(),
                gate_m,
                times.iter().copied(),
                sim.series().len(),
                spec.interval_s,
                run_end_s,
            )
        })
        .collect()
}

/// `crossings` in time order (a stable sort: within a step, front to back).
pub(super) fn in_time_order(mut crossings: Vec<GateCrossing>) -> Vec<GateCrossing> {
    crossings.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    crossings
}
