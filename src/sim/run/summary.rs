//! The summary of a run: what it measured, each capacity beside its
//! theory (`docs/simulator.md` §5); the fields are the JSON of
//! `summary.json`.

use crate::sim::measure::encounters::EncounterSummary;
use crate::sim::measure::stalls::Stall;
use serde::Serialize;

use crate::model::traffic::theory::CapacityTheory;
use crate::scenario::Scenario;
use crate::sim::engine::Counters;
use crate::sim::measure::ships::LevelOfService;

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
    /// Ships that stopped in the fairway (`docs/simulator.md` §5
    /// "Stalls"): where, from when to when, how many; empty when none.
    pub stalls: Vec<Stall>,
    /// A stall overlapped the window: the flow measured is that of a
    /// locked fairway, not a capacity (the command then exits with code 3).
    pub stalled: bool,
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
    /// Opposing bows abeam in the window and the density region
    /// (`docs/simulator.md` §5, "Meetings and overtakings"), beside eq. M1 from the measured flows
    /// and speeds; none, and none expected, on a one-way fairway.
    pub meetings: EncounterSummary,
    /// Bows passing bows of their own direction there, beside eq. M2 from
    /// the speeds at the gate.
    pub overtakings: EncounterSummary,
    /// Each one-way section's turns, flows and delays (`docs/simulator.md`
    /// §7.8), beside eq. A1 and A2; empty without one.
    pub one_way: Vec<super::alternation::OneWaySummary>,
    /// Each crossing's ferries (`docs/simulator.md` §7.9): waits beside
    /// eq. G1 and G2, the line's closures, the main flow beside eq. G3;
    /// empty (and left out) without one.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub ferries: Vec<super::crossing::FerrySummary>,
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
    /// The most the line across it carried over 15 minutes of whole
    /// intervals of the time series (`measure.interval_s`; one interval
    /// when longer), ships/h; null when the run is shorter.
    pub max_flow_ships_per_h: Option<f64>,
    /// The mean flow across it in the window's intervals in which a queue
    /// stood upstream (at least one ship queued on average, in the fairway
    /// or at the entrance), ships/h: the discharge out of a standing queue;
    /// null when none stood.
    pub discharge_ships_per_h: Option<f64>,
    /// `1 − discharge / max flow`: the capacity drop; null in a one-way
    /// section, where the directions' turns set the discharge.
    pub capacity_drop: Option<f64>,
    /// The window's intervals in which a queue stood upstream.
    pub queue_intervals: u64,
    /// Whether it lies in a one-way section sailed over the whole width,
    /// which each direction has in turn (its width and strip are the
    /// section's, not each direction's).
    pub one_lane: bool,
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
    pub(super) fn of(scenario: &Scenario, counters: &Counters) -> Option<Self> {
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
    pub(super) fn both(d: Option<Self>, u: Option<Self>) -> Option<Self> {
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
