//! One simulation run, start to finish, and its summary (`docs/simulator.md` §5):
//! every measured capacity is reported next to its theory.

use std::time::Instant;

use serde::Serialize;

use crate::fleet::ship::Ship;
use crate::model::traffic::packing::HEX_PACKING_NUMBER;
use crate::model::traffic::theory::{CapacityTheory, bank_overhang_warning};
use crate::model::units::M2_PER_KM2;
use crate::scenario::{DemandModel, Direction, Scenario, SectionTheory};
use crate::sim::engine::{Counters, Simulation};
use crate::sim::measure::gate::{Crossing, gate_flow};
use crate::sim::measure::relative::RelativePosition;
use crate::sim::measure::series::{
    GateIntervalRow, IntervalRow, gate_interval_rows, interval_rows,
};
use crate::sim::measure::ships::{GateCrossing, LevelOfService, QueueTheory, ShipRecord};
use crate::sim::replay::{ReplayFrame, ReplayShip};

/// The theory printed beside a run (`docs/simulator.md` §5 "Theory alongside").
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TheoryAlongside {
    /// Length of the reference ship the theory is evaluated for, m.
    pub reference_lpp_m: f64,
    /// Eq. 10 (with eq. 11 for a fixed group speed), ships/h.
    pub eq10_ships_per_h: f64,
    /// Low end of the ±0.14 band, ships/h.
    pub eq10_low_ships_per_h: f64,
    /// High end of the ±0.14 band, ships/h.
    pub eq10_high_ships_per_h: f64,
    /// Densest staggered strip packing (Appendix III), ships/h.
    pub strip_ships_per_h: f64,
    /// Its rows.
    pub strip_rows: u32,
    /// Its packing number `ρ r s`.
    pub strip_packing_rs: f64,
    /// Oler's upper bound for any arrangement, ships/h.
    pub strip_upper_bound_ships_per_h: f64,
    /// Lanes (Appendix IV), ships/h.
    pub lanes_ships_per_h: f64,
    /// Number of lanes.
    pub lanes: u32,
    /// Hexagonal packing number `2/√3`.
    pub hex_packing_rs: f64,
}

impl TheoryAlongside {
    /// The theory of a two-way fairway from that of each of its two equal
    /// halves: twice the capacities, rows and lanes; the same packing.
    pub fn both_directions(&self) -> Self {
        Self {
            eq10_ships_per_h: 2.0 * self.eq10_ships_per_h,
            eq10_low_ships_per_h: 2.0 * self.eq10_low_ships_per_h,
            eq10_high_ships_per_h: 2.0 * self.eq10_high_ships_per_h,
            strip_ships_per_h: 2.0 * self.strip_ships_per_h,
            strip_rows: 2 * self.strip_rows,
            strip_upper_bound_ships_per_h: 2.0 * self.strip_upper_bound_ships_per_h,
            lanes_ships_per_h: 2.0 * self.lanes_ships_per_h,
            lanes: 2 * self.lanes,
            ..*self
        }
    }
}

impl From<&CapacityTheory> for TheoryAlongside {
    fn from(t: &CapacityTheory) -> Self {
        Self {
            reference_lpp_m: t.lpp_m,
            eq10_ships_per_h: t.eq10.ships_per_h,
            eq10_low_ships_per_h: t.eq10.low_ships_per_h,
            eq10_high_ships_per_h: t.eq10.high_ships_per_h,
            strip_ships_per_h: t.strip.ships_per_h,
            strip_rows: t.strip.rows,
            strip_packing_rs: t.strip.packing_rs,
            strip_upper_bound_ships_per_h: t.strip.upper_bound_ships_per_h,
            lanes_ships_per_h: t.lanes.ships_per_h,
            lanes: t.lanes.lanes,
            hex_packing_rs: t.hex.packing_rs,
        }
    }
}

/// The wind's effect on the reference ship, and the theory in that wind.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WindSummary {
    /// Relative wind, drift and swept width of the reference ship.
    pub reference: crate::model::wind::drift::WindEffect,
    /// `s` of the reference ship widened by its extra swept width, m.
    pub s_in_wind_m: f64,
    /// Strip packing with the widened area (possible capacity), ships/h.
    pub possible_strip_ships_per_h: f64,
    /// Lanes with the widened area, ships/h.
    pub possible_lanes_ships_per_h: f64,
    /// Measured flow over the possible strip capacity.
    pub ratio_to_possible_strip: f64,
}

/// The summary of one run: `summary.json`, and what `--json` prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSummary {
    /// Scenario name.
    pub name: String,
    /// Seed.
    pub seed: u64,
    /// Bows crossing the gate per hour of window.
    pub flow_ships_per_h: f64,
    /// Crossings in the window.
    pub crossings: u64,
    /// Mean time headway at the gate, s.
    pub headway_mean_s: f64,
    /// Coefficient of variation of the time headways.
    pub headway_cv: f64,
    /// Mean bow density in the region, per km².
    pub density_per_km2: f64,
    /// Packing number in the region: `Σ r_i s_i` of the bows inside per
    /// unit area, each ship's own area (`ρ r s` for ships of one size).
    pub packing_rs: f64,
    /// `ρ r s` with the reference ship's `r` and `s`, the form eq. 7 bounds
    /// (`ρ_max ≈ 1.15/(r s)`). For a fleet of one size it equals
    /// `packing_rs`; for mixed lengths `packing_rs` may exceed the
    /// hexagonal limit, which is that of one size.
    pub packing_reference_rs: f64,
    /// Space-mean speed in the region, kn.
    pub space_mean_speed_kn: f64,
    /// `flow / (density · W · speed)`: 1 when `q = k v` holds.
    pub flow_over_kv: f64,
    /// Whether the queue stayed non-empty through the window. A flow measured
    /// without saturation is not a capacity.
    pub saturated: bool,
    /// Ships that entered.
    pub ships_entered: u64,
    /// Ships that left at the end.
    pub ships_exited: u64,
    /// Ships in the fairway at the end.
    pub ships_present: u64,
    /// Intrusions into blocking areas, summed over steps (0 in the
    /// kinematic model).
    pub intrusions: u64,
    /// Ship-steps with a bow outside its bank clearance.
    pub clearance_violations: u64,
    /// Steps at which ships were not conserved.
    pub conservation_failures: u64,
    /// The same case in theory.
    pub theory: TheoryAlongside,
    /// Measured flow over eq. 10.
    pub ratio_to_eq10: f64,
    /// Measured flow over the strip packing.
    pub ratio_to_strip: f64,
    /// Measured flow over lanes.
    pub ratio_to_lanes: f64,
    /// Measured packing over the strip optimum's packing.
    pub packing_over_strip: f64,
    /// The wind on the reference ship and the possible capacity in it, if
    /// there is a wind.
    pub wind: Option<WindSummary>,
    /// Relative-position samples kept (at most `relative::MAX_SAMPLES`).
    pub relative_samples: u64,
    /// Notes on how to read this run; empty when none apply.
    pub warnings: Vec<String>,
    /// No ship crossed the gate in the window: the run measured nothing
    /// (the command then exits with code 3).
    pub measured_nothing: bool,
    /// Steps simulated.
    pub steps: u64,
    /// Ship-updates (ship-steps) simulated.
    pub ship_updates: u64,
    /// Length along the centreline, m (for a GeoJSON centreline, the sum
    /// of its legs' geodesic lengths to within the projection's error).
    pub fairway_length_m: f64,
    /// The section of least strip capacity, on a fairway that bends or
    /// narrows (null on a straight fairway of one width). Every key of the
    /// summary is written in every run, null or empty where it does not
    /// apply, so that a script that reads one run reads them all.
    pub bottleneck: Option<Bottleneck>,
    /// The autopilot in the bends and the plane rule's cut-backs, under the
    /// Nomoto dynamics on a fairway that bends (null otherwise).
    pub steering_in_bends: Option<BendSteering>,
    /// The theory of every section: one on a straight fairway of one width.
    pub sections: Vec<crate::scenario::SectionTheory>,
    /// Every gate, with its flow and the theory where it stands (at least
    /// the gate at `measure.gate_x_m`); on a two-way fairway for each
    /// direction and for both.
    pub gates: Vec<GateSummary>,
    /// On a two-way fairway, each direction's own summary, with the theory
    /// at its half's width (the fields above are then the totals, beside
    /// the theory of both halves); empty on a one-way fairway.
    pub directions: Vec<DirectionSummary>,
    /// Waits and queue at the entrance with the M/D/k wait beside them,
    /// under Poisson demand (null under saturated demand, and at the top
    /// of a two-way run, whose directions each have their own).
    pub level_of_service: Option<LevelOfService>,
    /// Wall-clock time of the simulation, s (the only field that is not
    /// reproducible).
    pub wall_s: f64,
}

/// One direction of a two-way run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DirectionSummary {
    /// `"down"` (with increasing chainage, in the starboard half) or `"up"`.
    pub direction: &'static str,
    /// Width of its half at the entrance, from its bank to the divider, m.
    pub lane_width_m: f64,
    /// Its run, as a one-way run of its half: chainages, gates and region
    /// are its own, from its entrance (the fairway's far end for `"up"`).
    pub summary: RunSummary,
}

/// One gate of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GateSummary {
    /// Chainage, m.
    pub chainage_m: f64,
    /// The ships counted: `"down"`, `"up"` or `"both"` (a one-way fairway's
    /// one direction is `"down"`).
    pub direction: &'static str,
    /// Crossings per hour of window.
    pub flow_ships_per_h: f64,
    /// Crossings in the window.
    pub crossings: u64,
    /// Strip packing of the section the gate stands in, ships/h.
    pub theory_ships_per_h: f64,
}

/// Where a fairway that bends or narrows carries least.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Bottleneck {
    /// Chainage where the section is narrowest, m.
    pub chainage_m: f64,
    /// Its usable width, m.
    pub width_m: f64,
    /// Its strip packing capacity, ships/h.
    pub strip_ships_per_h: f64,
}

/// Everything a run produces.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The summary.
    pub summary: RunSummary,
    /// The full theory of the reference case.
    pub theory: CapacityTheory,
    /// Gate crossings, in time order.
    pub crossings: Vec<Crossing>,
    /// Relative positions sampled in the window.
    pub relative_positions: Vec<RelativePosition>,
    /// Ships in the fairway at the end, front to back (on a two-way
    /// fairway, in `directions`).
    pub final_ships: Vec<Ship>,
    /// Every ship that entered, in order of entry (on a two-way fairway,
    /// in `directions`).
    pub ships: Vec<ShipRecord>,
    /// The time series, interval by interval (on a two-way fairway, both
    /// directions', down first).
    pub timeseries: Vec<IntervalRow>,
    /// Every gate's crossings by interval, gate by gate (two-way: both
    /// directions', down first).
    pub timeseries_gates: Vec<GateIntervalRow>,
    /// Every ship's crossing of every gate, in time order (two-way: both
    /// directions', merged in time).
    pub gate_crossings: Vec<GateCrossing>,
    /// On a two-way fairway, each direction's run.
    pub directions: Vec<DirectionOutput>,
}

/// One direction's run on a two-way fairway.
#[derive(Debug, Clone)]
pub struct DirectionOutput {
    /// The direction.
    pub direction: Direction,
    /// Its one-way scenario ([`Scenario::direction`]).
    pub scenario: Scenario,
    /// Its gate crossings, in time order.
    pub crossings: Vec<Crossing>,
    /// Its ships at the end, in its own coordinates.
    pub final_ships: Vec<Ship>,
    /// Every ship that entered in this direction, in order of entry.
    pub ships: Vec<ShipRecord>,
}

/// Runs `scenario` to the end of its window. `progress(done, total)` is
/// called every few hundred steps. A two-way fairway runs its two
/// directions side by side, step by step.
pub fn run(scenario: &Scenario, progress: &mut dyn FnMut(u64, u64)) -> RunOutput {
    run_with_replay(scenario, None, progress).0
}

/// [`run`], with every ship sampled every `replay_interval_s` (from the
/// first step end at or after each multiple) for the replay.
pub fn run_with_replay(
    scenario: &Scenario,
    replay_interval_s: Option<f64>,
    progress: &mut dyn FnMut(u64, u64),
) -> (RunOutput, Vec<ReplayFrame>) {
    let started = Instant::now();
    let directions = scenario.directions();
    let mut sims: Vec<Simulation> = directions.iter().map(|(_, s)| Simulation::new(s)).collect();
    let steps = scenario.steps();
    let mut frames = Vec::new();
    let mut next_frame_s = 0.0;
    for step in 0..steps {
        for sim in &mut sims {
            sim.step();
        }
        if let Some(interval_s) = replay_interval_s {
            let t_s = sims[0].time_s();
            if t_s + 1e-9 >= next_frame_s {
                frames.push(ReplayFrame {
                    t_s,
                    ships: sims
                        .iter()
                        .enumerate()
                        .flat_map(|(d, sim)| {
                            let waterway = &sim.scenario().waterway;
                            // Ships past the end have left at the step.
                            sim.ships()
                                .iter()
                                .map(move |s| ReplayShip::of(s, d as u8, waterway))
                        })
                        .collect(),
                });
                while next_frame_s <= t_s + 1e-9 {
                    next_frame_s += interval_s;
                }
            }
        }
        if step % 256 == 255 {
            progress(step + 1, steps);
        }
    }
    (
        run_finished(scenario, &sims, &directions, steps, started, progress),
        frames,
    )
}

/// The output of the finished simulations `sims` of `directions`.
fn run_finished(
    scenario: &Scenario,
    sims: &[Simulation],
    directions: &[(Direction, Scenario)],
    steps: u64,
    started: Instant,
    progress: &mut dyn FnMut(u64, u64),
) -> RunOutput {
    progress(steps, steps);
    let wall_s = started.elapsed().as_secs_f64();
    if scenario.traffic.is_one_way() {
        return finish(&sims[0], Direction::Down, steps, wall_s);
    }
    let mut outs: Vec<RunOutput> = sims
        .iter()
        .zip(directions)
        .map(|(s, (direction, _))| finish(s, *direction, steps, wall_s))
        .collect();
    let up = outs.pop().expect("two directions");
    let down = outs.pop().expect("two directions");
    both_directions(scenario, [(&directions[0].1, down), (&directions[1].1, up)])
}

/// The waits and queue of `sim`'s window under random demand, beside the
/// M/D/k queue of its lanes (`docs/models.md` §4) when the rate is
/// constant.
fn level_of_service(sim: &Simulation) -> Option<LevelOfService> {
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
fn region_area_m2(scenario: &Scenario) -> (f64, f64) {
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

/// The run of a two-way fairway from its two directions' runs: totals at
/// the fairway's own gates and region, beside the theory of both halves.
fn both_directions(whole: &Scenario, parts: [(&Scenario, RunOutput); 2]) -> RunOutput {
    let [(down_scenario, down), (up_scenario, up)] = parts;
    let spec = whole.measure;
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
    let kv_ships_per_h = density_per_km2 / 1e6
        * whole_width_m
        * crate::model::units::kn_to_mps(space_mean_speed_kn)
        * 3600.0;
    let theory = d.theory.both_directions();
    let mut warnings = Vec::new();
    for (direction, s) in [(Direction::Down, d), (Direction::Up, u)] {
        let label = direction.label();
        warnings.extend(s.warnings.iter().map(|w| format!("{label}: {w}")));
    }
    let l_m = whole.fairway.length_m;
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
        measured_nothing: d.measured_nothing || u.measured_nothing,
        steps: d.steps,
        ship_updates: d.ship_updates + u.ship_updates,
        fairway_length_m: d.fairway_length_m,
        bottleneck: d.bottleneck.map(|b| Bottleneck {
            width_m: 2.0 * b.width_m,
            strip_ships_per_h: 2.0 * b.strip_ships_per_h,
            ..b
        }),
        steering_in_bends: BendSteering::both(d.steering_in_bends, u.steering_in_bends),
        sections: d
            .sections
            .iter()
            .map(SectionTheory::both_directions)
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
        relative_positions,
        final_ships: Vec::new(),
        ships: Vec::new(),
        timeseries: [down.timeseries, up.timeseries].concat(),
        gate_crossings: in_time_order([down.gate_crossings, up.gate_crossings].concat()),
        timeseries_gates: [down.timeseries_gates, up.timeseries_gates].concat(),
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

/// Under the Nomoto dynamics on a fairway that bends
/// (`docs/simulator.md` §7.7): how far the autopilot lets ships stray in
/// the bends, which their areas and clearances hold, and how often the
/// plane rule cut a move back.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BendSteering {
    /// The reference ship's swept width about its lane in the worst bend
    /// (on the inner bank's radius), m: added to its area's `s`.
    pub reference_swept_m: f64,
    /// Its farthest stray to either side, m: added to its clearance.
    pub reference_offset_m: f64,
    /// The same sweep at the corners of the fleet's (length, speed) box,
    /// the largest any ship has, m.
    pub largest_swept_m: f64,
    /// Largest rudder the reference ship's autopilot takes in a bend, °.
    pub reference_max_rudder_deg: f64,
    /// Moves the plane rule cut back.
    pub cutbacks: u64,
    /// Those that slowed a ship by more than a step of its braking.
    pub hard_stops: u64,
}

impl BendSteering {
    /// For `scenario` with the run's `counters`; `None` unless it steers
    /// through bends.
    fn of(scenario: &Scenario, counters: &Counters) -> Option<Self> {
        let factory = scenario.factory();
        if factory.steered_bends.is_empty() {
            return None;
        }
        let speed_mps = crate::model::units::kn_to_mps(scenario.reference.speed_kn);
        let reference = factory.tracking(
            &factory.response(scenario.reference.lpp_m, speed_mps),
            speed_mps,
        );
        Some(Self {
            reference_swept_m: reference.swept_m(),
            reference_offset_m: reference.max_offset_m(),
            largest_swept_m: factory.worst_tracking().swept_m(),
            reference_max_rudder_deg: reference.max_rudder_rad.to_degrees(),
            cutbacks: counters.cutbacks,
            hard_stops: counters.hard_stops,
        })
    }

    /// Both directions of a two-way run: the larger sweeps, the cut-backs
    /// summed.
    fn both(d: Option<Self>, u: Option<Self>) -> Option<Self> {
        match (d, u) {
            (Some(d), Some(u)) => Some(Self {
                reference_swept_m: d.reference_swept_m.max(u.reference_swept_m),
                reference_offset_m: d.reference_offset_m.max(u.reference_offset_m),
                largest_swept_m: d.largest_swept_m.max(u.largest_swept_m),
                reference_max_rudder_deg: d
                    .reference_max_rudder_deg
                    .max(u.reference_max_rudder_deg),
                cutbacks: d.cutbacks + u.cutbacks,
                hard_stops: d.hard_stops + u.hard_stops,
            }),
            (d, u) => d.or(u),
        }
    }
}

fn wind_summary(scenario: &Scenario, flow: f64) -> Option<WindSummary> {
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
fn run_warnings(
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

/// The gates of a run: the first from its crossings, the others from their
/// times; each beside the strip capacity of its section.
fn gate_summaries(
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
                (n as f64 * 3600.0 / spec.window_s(), n)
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

/// The run of one simulation.
fn finish(sim: &Simulation, direction: Direction, steps: u64, wall_s: f64) -> RunOutput {
    let scenario = sim.scenario();
    let theory = scenario.theory.clone();
    let spec = scenario.measure;
    let gate = gate_flow(sim.crossings(), spec.window_start_s, spec.window_end_s);
    let (region_area_m2, region_width_m) = region_area_m2(scenario);
    let region = sim.region().stats(region_area_m2);
    let counters = *sim.counters();
    let alongside = TheoryAlongside::from(&theory);
    let sections = scenario.section_theories();
    let flow = gate.flow_ships_per_h;
    let saturated = counters.empty_queue_steps_in_window == 0;
    let kv_ships_per_h = region.density_per_km2 / 1e6
        * region_width_m
        * crate::model::units::kn_to_mps(region.space_mean_speed_kn)
        * 3600.0;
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
        bottleneck: sections
            .iter()
            .filter(|_| !scenario.waterway.is_uniform_straight())
            .min_by(|a, b| a.strip_ships_per_h.total_cmp(&b.strip_ships_per_h))
            .map(|s| Bottleneck {
                // Where the section is narrowest: one of its ends.
                chainage_m: if scenario.waterway.width().at_m(s.end_m)
                    < scenario.waterway.width().at_m(s.start_m)
                {
                    s.end_m
                } else {
                    s.start_m
                },
                width_m: s.usable_width_m,
                strip_ships_per_h: s.strip_ships_per_h,
            }),
        steering_in_bends: BendSteering::of(scenario, &counters),
        gates: gate_summaries(scenario, sim, &sections, flow, gate.crossings),
        sections,
        directions: Vec::new(),
        relative_samples: sim.relative_positions().len() as u64,
        warnings,
        measured_nothing: gate.crossings == 0,
        steps,
        ship_updates: counters.ship_updates,
        level_of_service,
        wall_s,
    };
    RunOutput {
        summary,
        theory,
        crossings: sim.crossings().to_vec(),
        relative_positions: sim.relative_positions().to_vec(),
        final_ships: sim.ships().to_vec(),
        ships: sim.records().to_vec(),
        timeseries: interval_rows(
            direction.label(),
            sim.series(),
            sim.crossings().iter().map(|c| c.t_s),
            region_area_m2,
            spec.interval_s,
            steps as f64 * scenario.time.dt_s,
            (spec.window_start_s, spec.window_end_s),
            !scenario.demand.is_saturated(),
        ),
        timeseries_gates: gates_by_interval(sim, direction, steps as f64 * scenario.time.dt_s),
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
fn gates_by_interval(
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
fn in_time_order(mut crossings: Vec<GateCrossing>) -> Vec<GateCrossing> {
    crossings.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    crossings
}
