//! One run's state and its step: move, leave, enter, audit, measure.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use self::warm_start::lattice_rows;
use super::demand::Queue;
use super::entry::{EntryPlanner, LatticeSlots, NearShip};
use super::grid::Grid;
use super::kinematic::{Hold, MotionParams, sort_front_to_back};
use super::ship_list::ShipList;
use super::steered::{Around, safe_entry_speed_mps};
use super::{audit, kinematic, plane, steered};
use crate::blocking::rule::CrosswiseArea;
use crate::fleet::factory::ShipFactory;
use crate::fleet::ship::Ship;
use crate::model::traffic::lanes::lane_count;
use crate::model::units::{kn_to_mps, mps_to_kn};
use crate::scenario::{Direction, Dynamics, EntryBand, EntryPolicy, InitialState, Scenario};
use crate::sim::measure::encounters::{self, Encounter, StepPath};
use crate::sim::measure::gate::{Crossing, crossing_time_s};
use crate::sim::measure::region::RegionSums;
use crate::sim::measure::relative::{self, RelativePosition};
use crate::sim::measure::sections::{QUEUED_SPEED_FRACTION, SectionSums, Sections};
use crate::sim::measure::series::{IntervalSums, interval_of};
use crate::sim::measure::ships::{QueueSamples, Records, ShipCrossing, ShipRecord};
use crate::sim::measure::stalls::StallWatch;

/// Stream numbers of the three generators (`docs/simulator.md` §6).
pub mod streams {
    /// Poisson arrivals.
    pub const ARRIVALS: u64 = 0;
    /// Ship particulars.
    pub const PARTICULARS: u64 = 1;
    /// Behaviour (random entry positions).
    pub const BEHAVIOUR: u64 = 2;
    /// Poisson ferry departures, the first crossing's (the next crossing
    /// takes the next stream).
    pub const FERRIES: u64 = 16;
}

/// Counters kept over the whole run.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct Counters {
    /// Ships that crossed the entrance.
    pub entered: u64,
    /// Ships that left at the end.
    pub exited: u64,
    /// Ordered pairs found with a bow inside another's area, summed over steps.
    pub intrusions: u64,
    /// Ship-steps with a bow outside its bank clearance.
    pub clearance_violations: u64,
    /// Steps at which `entered ≠ exited + present` (must stay 0).
    pub conservation_failures: u64,
    /// Ship-steps simulated (ship-updates).
    pub ship_updates: u64,
    /// Steps in the window that ended with an empty queue.
    pub empty_queue_steps_in_window: u64,
    /// Nomoto moves cut back to keep the rule in the plane, on a fairway
    /// that bends (`docs/simulator.md` §7.7).
    pub cutbacks: u64,
    /// Those of them that slowed the ship by more than a step of its
    /// braking: stops harder than it can make.
    pub hard_stops: u64,
}

/// The state of one run.
#[derive(Debug, Clone)]
pub struct Simulation {
    scenario: Scenario,
    factory: ShipFactory,
    motion: MotionParams,
    ships: ShipList,
    grid: Grid,
    queue: Queue,
    planner: EntryPlanner,
    arrivals_rng: ChaCha8Rng,
    particulars_rng: ChaCha8Rng,
    behaviour_rng: ChaCha8Rng,
    step_index: u64,
    counters: Counters,
    crossings: Vec<Crossing>,
    /// Crossing times at the gates after the first (`Scenario::gates_m`).
    other_gate_times_s: Vec<Vec<f64>>,
    region: RegionSums,
    relative: Vec<RelativePosition>,
    next_relative_s: f64,
    records: Records,
    queue_samples: QueueSamples,
    series: Vec<IntervalSums>,
    stalls: StallWatch,
    sections: Sections,
    /// The sections' sums, interval by interval (`sections.count` each).
    section_cells: Vec<SectionSums>,
    /// The line across the bottleneck, m, on a fairway that has one.
    bottleneck_m: Option<f64>,
    /// Its crossing times, s.
    bottleneck_times_s: Vec<f64>,
    /// The moves of the last step, front to back at its end.
    paths: Vec<StepPath>,
    /// Every overtaking so far, in this simulation's own frame.
    overtakings: Vec<Encounter>,
    /// The end of the last step at which a one-way section held ships.
    last_held_s: Option<f64>,
}

/// The chainage of `scenario`'s bottleneck line, m (`None` on a straight
/// fairway of one width, whose section's theory is then not worked out
/// again for nothing).
fn bottleneck_m(scenario: &Scenario) -> Option<f64> {
    if scenario.waterway.is_uniform_straight() {
        return None;
    }
    let sections = scenario.section_theories();
    scenario
        .bottleneck(&sections)
        .map(|(chainage_m, _)| chainage_m)
}

/// Interval `k`'s cells of `cells`, `count` a row, the rows up to it made.
fn interval_cells(cells: &mut Vec<SectionSums>, count: usize, k: usize) -> &mut [SectionSums] {
    if cells.len() < (k + 1) * count {
        cells.resize((k + 1) * count, SectionSums::default());
    }
    &mut cells[k * count..(k + 1) * count]
}

/// The generator of `stream` under `seed`.
pub fn stream(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    rng
}

fn planner_for(scenario: &Scenario) -> EntryPlanner {
    let width_m = scenario.entrance_width_m();
    let area = scenario.reference.area;
    let b_m = scenario.reference.bank_clearance_m;
    let mut lanes_y_m = Vec::new();
    let mut lattice = None;
    match scenario.entry.policy {
        EntryPolicy::Lanes => {
            let spacing_m = scenario.entry.lane_spacing_m.unwrap_or(area.s_m);
            let lanes = lane_count(width_m, b_m, spacing_m).unwrap_or(1);
            // Centre the set of lanes between the bank clearances.
            let spare_m = (width_m - 2.0 * b_m - f64::from(lanes - 1) * spacing_m).max(0.0);
            lanes_y_m = (0..lanes)
                .map(|k| b_m + spare_m / 2.0 + f64::from(k) * spacing_m)
                .collect();
        }
        EntryPolicy::Lattice => {
            let (rows_y_m, pitch_m) = lattice_rows(scenario);
            let period_s = pitch_m / kn_to_mps(scenario.reference.speed_kn);
            lattice = Some(LatticeSlots::new(rows_y_m, period_s));
        }
        EntryPolicy::Earliest | EntryPolicy::Random => {}
    }
    EntryPlanner::new(scenario.entry.policy, width_m, lanes_y_m, lattice)
}

impl Simulation {
    /// A fresh run of `scenario` at time 0 with an empty fairway.
    pub fn new(scenario: &Scenario) -> Self {
        let factory = scenario.factory();
        let (max_r_m, max_s_m, max_speed_mps) = factory.extremes();
        let waterway = &scenario.waterway;
        let reach_factor = match waterway.centreline().bend_radius_m() {
            // A little over R / (R − W/2), the most a chainage or offset
            // difference exceeds the plane distance it stands for.
            Some(r_m) => 1.05 * r_m / (r_m - 0.5 * waterway.width().max_m()),
            None => 1.0,
        };
        let motion = MotionParams {
            dt_s: scenario.time.dt_s,
            lateral_speed_mps: scenario.lateral_speed_mps,
            max_r_m,
            max_s_m,
            max_speed_mps,
            path: (!waterway.is_uniform_straight()).then(|| std::sync::Arc::new(waterway.clone())),
            reach_factor,
            holds: Vec::new(),
            crossing_areas: Vec::new(),
        };
        let grid = if waterway.is_uniform_straight() {
            Grid::new(
                scenario.fairway.length_m,
                scenario.fairway.width_m,
                max_r_m,
                max_s_m,
            )
        } else {
            // y = n + w(0)/2 runs over w(0)/2 ± (widest)/2.
            let widest_m = waterway.width().max_m();
            Grid::new(
                waterway.length_m(),
                widest_m,
                max_r_m * reach_factor,
                max_s_m * reach_factor,
            )
            .from_y_m(0.5 * (waterway.width().at_m(0.0) - widest_m))
        };
        let mut arrivals_rng = stream(scenario.seed, streams::ARRIVALS);
        let queue = Queue::new(scenario.demand.clone(), &mut arrivals_rng);
        let mut sim = Self {
            grid,
            planner: planner_for(scenario),
            scenario: scenario.clone(),
            factory,
            motion,
            ships: ShipList::default(),
            queue,
            arrivals_rng,
            particulars_rng: stream(scenario.seed, streams::PARTICULARS),
            behaviour_rng: stream(scenario.seed, streams::BEHAVIOUR),
            step_index: 0,
            counters: Counters::default(),
            crossings: Vec::new(),
            other_gate_times_s: vec![Vec::new(); scenario.gates_m.len().saturating_sub(1)],
            region: RegionSums::default(),
            relative: Vec::new(),
            stalls: StallWatch::new(
                scenario.measure.stall_after_s,
                scenario.time.dt_s,
                scenario.first_reach_s(),
            ),
            next_relative_s: scenario.measure.window_start_s,
            records: Records::default(),
            queue_samples: QueueSamples::default(),
            series: Vec::new(),
            sections: Sections::new(scenario.measure.section_m, scenario.fairway.length_m),
            section_cells: Vec::new(),
            bottleneck_m: bottleneck_m(scenario),
            bottleneck_times_s: Vec::new(),
            paths: Vec::new(),
            overtakings: Vec::new(),
            last_held_s: None,
        };
        if scenario.time.initial == InitialState::Lattice {
            sim.warm_start();
        }
        sim
    }

    /// Simulated time, s.
    pub fn time_s(&self) -> f64 {
        self.step_index as f64 * self.scenario.time.dt_s
    }

    /// Ships in the fairway, front to back.
    pub fn ships(&self) -> &[Ship] {
        &self.ships
    }

    /// The run's counters.
    pub fn counters(&self) -> &Counters {
        &self.counters
    }

    /// Gate crossings so far, in time order.
    pub fn crossings(&self) -> &[Crossing] {
        &self.crossings
    }

    /// Crossing times at the gates after the first, in time order per gate.
    pub fn other_gate_times_s(&self) -> &[Vec<f64>] {
        &self.other_gate_times_s
    }

    /// Region sums over the window so far.
    pub fn region(&self) -> &RegionSums {
        &self.region
    }

    /// Relative-position samples so far.
    pub fn relative_positions(&self) -> &[RelativePosition] {
        &self.relative
    }

    /// The stalls seen so far (ships that made no progress).
    pub fn stall_watch(&self) -> &StallWatch {
        &self.stalls
    }

    /// The record of every ship that has entered, in order of entry.
    pub fn records(&self) -> &[ShipRecord] {
        self.records.rows()
    }

    /// Every gate crossing of every ship, step by step.
    pub fn gate_crossings(&self) -> &[ShipCrossing] {
        self.records.crossings()
    }

    /// When each ship still waiting at the entrance arrived, head first.
    pub fn queued_arrivals_s(&self) -> impl Iterator<Item = f64> + '_ {
        self.queue.arrivals_s()
    }

    /// What each interval of the time series has gathered so far.
    pub fn series(&self) -> &[IntervalSums] {
        &self.series
    }

    /// The sections of the time series per section.
    pub fn sections(&self) -> &Sections {
        &self.sections
    }

    /// What each section has gathered in each interval so far, interval by
    /// interval (`sections().count` each).
    pub fn section_cells(&self) -> &[SectionSums] {
        &self.section_cells
    }

    /// Holds the ships behind each line of `holds` there from the next step
    /// on (and lets every other ship go).
    pub fn set_holds(&mut self, holds: &[Hold]) {
        self.motion.holds.clear();
        self.motion.holds.extend_from_slice(holds);
    }

    /// The areas of the ferries crossing the fairway now, in this stream's
    /// frame, which its bows keep out of until the next call.
    pub fn set_crossing_areas(&mut self, areas: &[CrosswiseArea]) {
        self.motion.crossing_areas.clear();
        self.motion.crossing_areas.extend_from_slice(areas);
    }

    /// The moves of the last step: every ship present at its start, front
    /// to back at its end, in this simulation's own frame (ships that
    /// entered in it are not among them).
    pub fn last_paths(&self) -> &[StepPath] {
        &self.paths
    }

    /// Every overtaking so far, in time order, in this simulation's own
    /// frame (its direction labelled `down`).
    pub fn overtakings(&self) -> &[Encounter] {
        &self.overtakings
    }

    /// The line across the bottleneck and the times bows crossed it, on a
    /// fairway that has one.
    pub fn bottleneck_crossings(&self) -> Option<(f64, &[f64])> {
        self.bottleneck_m
            .map(|x_m| (x_m, self.bottleneck_times_s.as_slice()))
    }

    /// The entrance queue sampled at the step ends of the window so far.
    pub fn queue_samples(&self) -> &QueueSamples {
        &self.queue_samples
    }

    /// The scenario being run.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// Largest `r` and `s` of the fleet, m.
    pub fn max_area_m(&self) -> (f64, f64) {
        (self.motion.max_r_m, self.motion.max_s_m)
    }

    /// Advances the run by one time step.
    pub fn step(&mut self) {
        let dt_s = self.scenario.time.dt_s;
        let t0_s = self.time_s();
        let t1_s = t0_s + dt_s;
        self.move_ships(t0_s);
        self.remove_exited();
        self.enter_ships(t0_s, t1_s);
        self.step_index += 1;
        self.grid.rebuild(&self.ships);
        self.audit();
        self.measure(t1_s);
    }

    fn move_ships(&mut self, t0_s: f64) {
        let dt_s = self.motion.dt_s;
        let gate_x_m = self.scenario.measure.gate_x_m;
        let length_m = self.scenario.fairway.length_m;
        let steered = self.scenario.dynamics == Dynamics::Nomoto;
        // Whether the new positions are still front to back, checked pair by
        // pair as the ships move: the sort below would then change nothing.
        let mut in_order = true;
        let mut ahead_x1_m = f64::INFINITY;
        let mut around = if steered {
            Around::of(&self.ships, dt_s)
        } else {
            Around::default()
        };
        // The time series' region sample of this step, taken as the ships
        // move (one pass over them fewer); the ships that leave and those
        // that enter are settled after.
        let spec = self.scenario.measure;
        let mut sample = RegionSums::default();
        let sections = self.sections;
        let k = interval_of(t0_s + dt_s, spec.interval_s);
        let cells = interval_cells(&mut self.section_cells, sections.count, k);
        // The ships present as one slice, borrowed once: through the list's
        // `deref` at each use, the slice would be made again for every ship.
        let ships: &mut [Ship] = &mut self.ships;
        self.paths.clear();
        for idx in 0..ships.len() {
            let x0_m = ships[idx].x_m;
            // The new bow position, for the grid and the gates.
            let (x1_m, y1_m) = if steered {
                let m = steered::next_move(ships, &self.grid, &self.motion, idx, &around);
                self.counters.hard_stops += u64::from(m.hard_stop);
                self.counters.cutbacks += u64::from(m.cut_back);
                let ship = &mut ships[idx];
                ship.x_m += m.chosen.advance_m;
                ship.y_m = m.chosen.y_m;
                ship.speed_mps = m.chosen.speed_mps;
                ship.steering = m.chosen.steering;
                around.include(ship, dt_s);
                (ship.x_m, m.chosen.y_m)
            } else {
                let chosen = kinematic::next_move(ships, &self.grid, &self.motion, idx);
                let x1_m = x0_m + chosen.advance_m;
                let ship = &mut ships[idx];
                ship.x_m = x1_m;
                ship.y_m = chosen.y_m;
                ship.speed_mps = chosen.advance_m / dt_s;
                (x1_m, chosen.y_m)
            };
            self.grid.update(idx, x1_m, y1_m);
            let ship = &ships[idx];
            self.paths.push(StepPath {
                id: ship.id,
                x0_m,
                x1_m,
                offset_m: self.scenario.waterway.offset_m(y1_m),
                lpp_m: ship.lpp_m,
                breadth_m: ship.breadth_m,
                speed_mps: ship.speed_mps,
                loa_m: ship.loa_m,
                desired_speed_mps: ship.desired_speed_mps,
            });
            let queued = ship.speed_mps < QUEUED_SPEED_FRACTION * ship.desired_speed_mps;
            sections.add_path(cells, x0_m, x1_m, dt_s, queued);
            // Ships past the end leave before the step's sample.
            if spec.in_region(x1_m) && x1_m < length_m {
                sample.add_ship(ship);
            }
            in_order &= ahead_x1_m >= x1_m;
            ahead_x1_m = x1_m;
            for (k, &g_m) in self.scenario.gates_m.iter().skip(1).enumerate() {
                if let Some(t_s) = crossing_time_s(x0_m, x1_m, g_m, t0_s, dt_s) {
                    self.other_gate_times_s[k].push(t_s);
                    self.records.crossing(ships[idx].id, g_m, t_s);
                }
            }
            if let Some(t_s) = crossing_time_s(x0_m, x1_m, length_m, t0_s, dt_s) {
                self.records.exit(ships[idx].id, t_s);
            }
            if let Some(t_s) = self
                .bottleneck_m
                .and_then(|b_m| crossing_time_s(x0_m, x1_m, b_m, t0_s, dt_s))
            {
                self.bottleneck_times_s.push(t_s);
            }
            if let Some(t_s) = crossing_time_s(x0_m, x1_m, gate_x_m, t0_s, dt_s) {
                let ship = &ships[idx];
                self.records.gate(ship.id, t_s);
                self.records.crossing(ship.id, gate_x_m, t_s);
                self.crossings.push(Crossing {
                    t_s,
                    ship_id: ship.id,
                    y_m: y1_m,
                    lpp_m: ship.lpp_m,
                    speed_kn: mps_to_kn(ship.speed_mps),
                });
            }
        }
        self.counters.ship_updates += self.ships.len() as u64;
        self.interval_mut(t0_s + dt_s).region.add(&sample);
        if !in_order {
            encounters::overtakings(
                (t0_s, dt_s),
                Direction::Down,
                (&mut self.paths, length_m),
                &mut self.overtakings,
            );
            sort_front_to_back(&mut self.ships);
        }
    }

    fn remove_exited(&mut self) {
        let length_m = self.scenario.fairway.length_m;
        let gone = self.ships.iter().take_while(|s| s.x_m >= length_m).count();
        self.ships.remove_front(gone);
        self.counters.exited += gone as u64;
    }

    fn near_entrance(&self) -> Vec<NearShip> {
        let reach_m = self.motion.max_r_m + 2.0 * self.motion.max_speed_mps * self.motion.dt_s;
        self.ships
            .iter()
            .rev()
            .take_while(|s| s.x_m <= reach_m)
            .map(|s| NearShip {
                area: s.area(),
                speed_mps: s.speed_mps,
            })
            .collect()
    }

    fn enter_ships(&mut self, t0_s: f64, t1_s: f64) {
        let mut near = self.near_entrance();
        let around = if self.scenario.dynamics == Dynamics::Nomoto {
            Around::of(&self.ships, self.motion.dt_s)
        } else {
            Around::default()
        };
        loop {
            self.queue.fill(
                t1_s,
                &self.factory,
                &mut self.arrivals_rng,
                &mut self.particulars_rng,
            );
            let Some(&(available_s, queued)) = self.queue.head() else {
                break;
            };
            let head = self.bound_for_the_narrowest(queued);
            let Some(placed) = self.planner.try_enter(
                &head,
                &near,
                available_s,
                (t0_s, t1_s),
                &mut self.behaviour_rng,
            ) else {
                break;
            };
            // The crossing time is `t1 − x / v`, which rounding may put an
            // ulp before the ship arrived or the step began; the records
            // never have a ship enter before either.
            let entered_s = placed.crossed_s.max(available_s.max(t0_s));
            let mut ship = Ship {
                x_m: placed.x_m,
                y_m: placed.y_m,
                speed_mps: placed.x_m / (t1_s - placed.crossed_s).max(f64::MIN_POSITIVE),
                entered_s,
                ..head
            };
            if self.scenario.dynamics == Dynamics::Nomoto {
                // Enter no faster than the ship could still stop behind
                // every ship ahead, whichever brakes as hard as it can; not
                // at all where a turned area ahead may reach its bow.
                let Some(safe_mps) =
                    safe_entry_speed_mps(&self.ships, &ship, &self.motion, &around)
                else {
                    break;
                };
                ship.speed_mps = ship.speed_mps.min(safe_mps);
            }
            self.queue.pop();
            self.records.enter(ShipRecord {
                id: ship.id,
                lpp_m: ship.lpp_m,
                speed_kn: mps_to_kn(ship.desired_speed_mps),
                arrival_s: if self.scenario.demand.is_saturated() {
                    f64::NAN
                } else {
                    available_s
                },
                entered_s,
                gate_s: f64::NAN,
                exit_s: f64::NAN,
            });
            let spec = self.scenario.measure;
            if spec.in_region(ship.x_m) {
                self.interval_mut(t1_s).region.add_ship(&ship);
            }
            // Its path from the entrance, at its speed of entry.
            let k = interval_of(t1_s, spec.interval_s);
            let cells = interval_cells(&mut self.section_cells, self.sections.count, k);
            let queued = ship.speed_mps < QUEUED_SPEED_FRACTION * ship.desired_speed_mps;
            self.sections
                .add_path(cells, 0.0, ship.x_m, t1_s - entered_s, queued);
            let at = self.ships.partition_point(|s| s.x_m >= ship.x_m);
            self.ships.insert(at, ship);
            near.push(NearShip {
                area: ship.area(),
                speed_mps: ship.speed_mps,
            });
            self.counters.entered += 1;
        }
    }

    /// `ship` with its band at the entrance narrowed to the `y` from which
    /// it can sail the whole fairway inside its band
    /// (`docs/simulator.md` §7.4): where the entrance is wider than a
    /// narrowing ahead, ships enter in the water that leads through it
    /// (`entry.band = "through"`, the default).
    fn bound_for_the_narrowest(&self, mut ship: Ship) -> Ship {
        let Some(path) = self.motion.path.as_deref() else {
            return ship;
        };
        if self.scenario.entry.band == EntryBand::Entrance {
            return ship;
        }
        let (lo, hi) = path.band_ahead_y_m(0.0, path.length_m(), ship.bank_clearance_m);
        let (lo, hi) = (lo.max(ship.y_min_m), hi.min(ship.y_max_m));
        if lo <= hi {
            ship.y_min_m = lo;
            ship.y_max_m = hi;
            ship.y_m = ship.y_m.clamp(lo, hi);
        }
        ship
    }

    fn audit(&mut self) {
        match self.motion.path.as_deref() {
            Some(path) if path.has_bends() && self.scenario.dynamics == Dynamics::Nomoto => {
                self.counters.intrusions +=
                    plane::count_plane_intrusions(&self.grid, &self.ships, path);
            }
            _ => {
                self.counters.intrusions +=
                    audit::count_intrusions(&self.grid, &self.ships, self.scenario.dynamics)
            }
        }
        self.counters.clearance_violations += match self.motion.path.as_deref() {
            Some(path) => audit::count_band_violations(&self.ships, path),
            None => audit::count_clearance_violations(&self.ships),
        };
        let present = self.ships.len() as u64;
        if self.counters.entered != self.counters.exited + present {
            self.counters.conservation_failures += 1;
        }
    }

    /// The time-series interval of the step that ends at `t1_s`.
    fn interval_mut(&mut self, t1_s: f64) -> &mut IntervalSums {
        let k = interval_of(t1_s, self.scenario.measure.interval_s);
        if self.series.len() <= k {
            self.series.resize(k + 1, IntervalSums::default());
        }
        &mut self.series[k]
    }

    fn measure(&mut self, t1_s: f64) {
        // Ships held at a one-way section wait their turn: the flow has
        // stopped there by rule, not by a lock, and a stall is looked for
        // only a stall's time after a ship last waited at a line, as after
        // the last crossing. A line nobody waits at explains no stop.
        let waiting = self.motion.holds.iter().any(|h| {
            self.ships
                .iter()
                .any(|s| s.lpp_m >= h.min_lpp_m && (h.line_m - s.x_m).abs() <= 1e-6)
        });
        if waiting {
            self.last_held_s = Some(t1_s);
        }
        let last_crossing_s = match (self.crossings.last().map(|c| c.t_s), self.last_held_s) {
            (Some(c_s), Some(h_s)) => Some(c_s.max(h_s)),
            (c, h) => c.or(h),
        };
        self.stalls.observe(t1_s, &self.ships, last_crossing_s);
        let spec = self.scenario.measure;
        let waiting = self.queue.len();
        let interval = self.interval_mut(t1_s);
        interval.region.samples += 1;
        interval.queue.sample(waiting);
        interval.queue_end = waiting as u64;
        if !spec.in_window(t1_s) {
            return;
        }
        self.region
            .sample(&self.ships, spec.region_x0_m, spec.region_x1_m);
        if self.queue.is_empty() {
            self.counters.empty_queue_steps_in_window += 1;
        }
        self.queue_samples.sample(self.queue.len());
        if t1_s + 1e-9 >= self.next_relative_s {
            relative::sample(&self.ships, t1_s, &mut self.relative);
            self.next_relative_s += spec.relative_sample_s;
        }
    }
}

mod warm_start;
