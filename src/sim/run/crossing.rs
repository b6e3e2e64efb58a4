//! Ferries crossing the fairway (`docs/simulator.md` §7.9): one
//! [`FerryLine`] per `[[traffic.crossing]]`, which turns its departures
//! into ferries, lets each leave its bank by its priority, moves it across
//! at its speed keeping the blocking rule with every main ship, and keeps
//! the record of every crossing: its wait, the gap it took, how long it
//! kept main bows from the line.
//!
//! The ferry's frame is the fairway's: chainage `x` and the offset `n` to
//! port of the centreline. A ferry sails along `x = X` from one bank
//! (`n = ∓w/2`) until its hull is clear of the other (its bow its LOA past
//! it), its area behind its bow along its course (`CrosswiseArea`). A main
//! ship of the down stream heads `+x`, one of the up stream `−x`.

use std::collections::VecDeque;

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::blocking::rule::{CrosswiseArea, PlacedArea};
use crate::model::frame::Heading;
use crate::model::traffic::blocking::BlockingArea;
use crate::model::traffic::gap_acceptance::{adams_wait_s, flow_left_per_h, tanner_wait_s};
use crate::model::units::{SECONDS_PER_HOUR, kn_to_mps};
use crate::scenario::{Crossing, CrossingPriority, FerrySchedule, FerrySide, Scenario};
use crate::sim::engine::kinematic::Hold;
use crate::sim::engine::{Simulation, stream, streams};
use crate::sim::measure::ships::nearest_rank;

/// How far past a stand-on crossing's closed line a bow may lie by
/// rounding and still be held there, m.
const HELD_ON_LINE_M: f64 = 1e-6;

/// A main ship as a ferry sees it, in the fairway's frame.
#[derive(Debug, Clone, Copy)]
struct MainShip {
    x_m: f64,
    n_m: f64,
    r_m: f64,
    s_m: f64,
    /// `+1` for the down stream, `−1` for the up one.
    sense: f64,
    speed_mps: f64,
}

impl MainShip {
    /// Where its bow may be `t_s` from now, as a box in the fairway's frame:
    /// anywhere from where it is to where its desired speed takes it, and
    /// across at `lateral_mps` either way within `half_width_m` of the
    /// centreline.
    fn reach(&self, t_s: f64, lateral_mps: f64, half_width_m: f64) -> [f64; 4] {
        let ahead_m = self.x_m + self.sense * self.speed_mps * t_s;
        let across_m = lateral_mps * t_s;
        [
            self.x_m.min(ahead_m),
            self.x_m.max(ahead_m),
            (self.n_m - across_m).max(-half_width_m),
            (self.n_m + across_m).min(half_width_m),
        ]
    }

    /// Whether the point `(x_m, n_m)` lies in this ship's area with its bow
    /// somewhere in `reach` (its bow box): the bow of the box nearest the
    /// point, on the side it lies behind, holds it.
    fn area_reaches(&self, reach: [f64; 4], x_m: f64, n_m: f64) -> bool {
        let [x_lo_m, x_hi_m, n_lo_m, n_hi_m] = reach;
        // The bow nearest the point, at or ahead of it along the course.
        let bow_x_m = if self.sense > 0.0 {
            if x_hi_m < x_m {
                return false;
            }
            x_lo_m.max(x_m)
        } else {
            if x_lo_m > x_m {
                return false;
            }
            x_hi_m.min(x_m)
        };
        let xi = x_m - bow_x_m;
        let eta = n_m - n_m.clamp(n_lo_m, n_hi_m);
        (xi / self.r_m).powi(2) + (eta / self.s_m).powi(2) < 1.0
    }

    /// Whether the point `(x_m, n_m)` lies in this ship's area.
    fn area_holds(&self, x_m: f64, n_m: f64) -> bool {
        let area = PlacedArea {
            x_m: self.x_m,
            y_m: self.n_m,
            r_m: self.r_m,
            s_m: self.s_m,
        };
        if self.sense > 0.0 {
            area.contains(x_m, n_m)
        } else {
            area.contains_turned(
                x_m,
                n_m,
                Heading {
                    cos: -1.0,
                    sin: 0.0,
                },
            )
        }
    }
}

/// A ferry in the fairway.
#[derive(Debug, Clone, Copy)]
struct Ferry {
    record: usize,
    /// `+1` heading to port (from the starboard bank), `−1` to starboard.
    sense: f64,
    /// Bow offset, m.
    n_m: f64,
}

/// A bank of the fairway, looking down it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Bank {
    /// The starboard bank.
    Starboard,
    /// The port bank.
    Port,
}

/// One crossing of one ferry (`crossings.csv`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct FerryRecord {
    /// The crossing (0-based, in the scenario's order).
    pub crossing: usize,
    /// The ferry's number at its crossing, from 0.
    pub id: u64,
    /// The bank it left.
    pub from: Bank,
    /// When it wanted to leave, s.
    pub requested_s: f64,
    /// When it left, s (`NaN` while it waits).
    pub departed_s: f64,
    /// When its hull was clear of the far bank, s (`NaN` until then).
    pub arrived_s: f64,
    /// How long it waited at the bank, s (`NaN` while it waits).
    pub wait_s: f64,
    /// How long it kept main bows from the crossing line, s: from its
    /// departure (a `stand_on` ferry: from the line's closing) to its
    /// arrival.
    pub line_closed_s: f64,
    /// How long it stood still on the way to keep the rule, s.
    pub stopped_s: f64,
    /// Main bows that passed the line while it waited: the gaps it did not
    /// take.
    pub rejected_gaps: u64,
    /// From the last main bow across the line before it left to its
    /// departure, s (`NaN` without one).
    pub lag_before_s: f64,
    /// From its departure to the next main bow across the line, s (`NaN`
    /// without one).
    pub gap_after_s: f64,
    /// The main headway at the line it crossed in, s: the two above added.
    pub headway_s: f64,
}

/// One `[[traffic.crossing]]` over a run, in `summary.json`'s `ferries`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FerrySummary {
    /// Where they cross, m.
    pub chainage_m: f64,
    /// `"give_way"` or `"stand_on"`.
    pub priority: CrossingPriority,
    /// The ferry's `Lpp`, m, speed, kn, and area, m.
    pub lpp_m: f64,
    /// Its speed, kn.
    pub speed_kn: f64,
    /// Its area's semi-axis along its course, m.
    pub r_m: f64,
    /// Its area's semi-axis across, m.
    pub s_m: f64,
    /// Ferries that left in the window.
    pub departures: u64,
    /// Of those, the mean wait at the bank, s.
    pub wait_mean_s: Option<f64>,
    /// The 95 % wait, s.
    pub wait_p95_s: Option<f64>,
    /// The longest, s.
    pub wait_max_s: Option<f64>,
    /// Ferries still at the bank at the end.
    pub waiting_at_end: u64,
    /// `give_way`: the shortest main headway at the line a ferry crossed in
    /// (the critical gap `τ` the geometry implies), s.
    pub critical_gap_s: Option<f64>,
    /// Main bows that passed the line while ferries waited.
    pub gaps_rejected: u64,
    /// Mean time each crossing kept main bows from the line, s.
    pub line_closed_s_mean: Option<f64>,
    /// Seconds ferries stood still on the way to keep the rule, in all.
    pub stopped_s: f64,
    /// Ferry bows in a main ship's area and main bows in a ferry's, summed
    /// over the step ends (0).
    pub intrusions: u64,
    /// Main bows across the line an hour, both directions, in the window.
    pub main_flow_at_line_per_h: f64,
    /// The main stream's least headway at close packing, s: `3600/C`.
    pub min_headway_s: f64,
    /// Eq. G1 at the measured flow at the line and `critical_gap_s`, s.
    pub theory_wait_adams_s: Option<f64>,
    /// Eq. G2 with `min_headway_s` as well, s.
    pub theory_wait_tanner_s: Option<f64>,
    /// The main flow of the same run without the crossing, ships/h.
    pub main_flow_without_ships_per_h: Option<f64>,
    /// `stand_on` on a saturated fairway: eq. G3, that flow (its capacity)
    /// with the line closed `line_closed_s_mean` per ferry, ships/h.
    pub theory_main_flow_ships_per_h: Option<f64>,
}

/// A ship of the fleet's largest area and speed at each stream's entrance
/// (the down stream's, and on a two-way fairway the up stream's), on the
/// centreline: with a lateral reach of the whole width, every ship that may
/// enter during a crossing.
fn entrants(scenario: &Scenario) -> Vec<MainShip> {
    let (r_m, s_m, speed_mps) = scenario.factory().extremes();
    let at = |x_m: f64, sense: f64| MainShip {
        x_m,
        n_m: 0.0,
        r_m,
        s_m,
        sense,
        speed_mps,
    };
    let mut out = vec![at(0.0, 1.0)];
    if !scenario.traffic.is_one_way() {
        out.push(at(scenario.fairway.length_m, -1.0));
    }
    out
}

/// A crossing's ferries over a run.
#[derive(Debug)]
pub(super) struct FerryLine {
    index: usize,
    spec: Crossing,
    area: BlockingArea,
    loa_m: f64,
    breadth_m: f64,
    speed_mps: f64,
    /// The crossing's chainage, m.
    x_m: f64,
    /// Half the width there, m.
    half_width_m: f64,
    length_m: f64,
    dt_s: f64,
    /// `stand_on`: how long before a departure the line closes, s.
    lead_s: f64,
    /// Departures not yet taken, in order: (time, from the starboard bank).
    requests: VecDeque<(f64, bool)>,
    next_request_s: f64,
    timetable_next: usize,
    rng: ChaCha8Rng,
    starboard_next: bool,
    ferry: Option<Ferry>,
    /// `stand_on`: when the line closed for the next ferry.
    closed_since_s: Option<f64>,
    records: Vec<FerryRecord>,
    /// The records waiting for the next main bow across the line.
    awaiting_gap: Vec<usize>,
    /// Every main bow across the line, s, in time order.
    passages_s: Vec<f64>,
    window_s: (f64, f64),
    intrusions: u64,
    /// The main ships' largest lateral speed, m/s.
    lateral_mps: f64,
    /// A ship of the fleet's largest area and speed entering each stream at
    /// any time of a crossing: its reach runs from the entrance, across the
    /// whole width.
    entrants: Vec<MainShip>,
    /// Scratch: the main ships of the step.
    mains: Vec<MainShip>,
}

impl FerryLine {
    /// The ferries of crossing `index` of `scenario`.
    pub(super) fn new(scenario: &Scenario, index: usize) -> Self {
        let spec = scenario.crossings[index].clone();
        let (area, loa_m, breadth_m) = crate::scenario::resolve::ferry_dimensions(&spec, scenario);
        let reference_mps = kn_to_mps(scenario.reference.speed_kn);
        let (max_r_m, _, _) = scenario.factory().extremes();
        let mut line = Self {
            index,
            x_m: spec.chainage_m,
            half_width_m: 0.5 * scenario.waterway.width().at_m(spec.chainage_m),
            length_m: scenario.fairway.length_m,
            dt_s: scenario.time.dt_s,
            // A main bow just past the line when it closes is clear of the
            // ferry's area (2s) and its own area of the ferry's path (s + r).
            lead_s: (area.s_m + area.s_m.max(max_r_m)) / reference_mps,
            requests: VecDeque::new(),
            next_request_s: 0.0,
            timetable_next: 0,
            rng: stream(scenario.seed, streams::FERRIES + index as u64),
            starboard_next: spec.from != FerrySide::Port,
            ferry: None,
            closed_since_s: None,
            records: Vec::new(),
            awaiting_gap: Vec::new(),
            passages_s: Vec::new(),
            window_s: (
                scenario.measure.window_start_s,
                scenario.measure.window_end_s,
            ),
            intrusions: 0,
            lateral_mps: scenario.lateral_speed_mps,
            entrants: entrants(scenario),
            mains: Vec::new(),
            area,
            loa_m,
            breadth_m,
            speed_mps: kn_to_mps(spec.speed_kn),
            spec,
        };
        line.next_request_s = line.first_request_s();
        line
    }

    fn first_request_s(&mut self) -> f64 {
        match &self.spec.schedule {
            FerrySchedule::Headway { headway_s } => *headway_s,
            FerrySchedule::Poisson { ships_per_h } => self.exponential_s(*ships_per_h),
            FerrySchedule::Timetable { departures_s } => {
                departures_s.first().copied().unwrap_or(f64::INFINITY)
            }
        }
    }

    fn exponential_s(&mut self, per_h: f64) -> f64 {
        let u: f64 = self.rng.random();
        -(1.0 - u).ln() * SECONDS_PER_HOUR / per_h
    }

    fn after_request_s(&mut self, t_s: f64) -> f64 {
        match &self.spec.schedule {
            FerrySchedule::Headway { headway_s } => t_s + headway_s,
            FerrySchedule::Poisson { ships_per_h } => t_s + self.exponential_s(*ships_per_h),
            FerrySchedule::Timetable { departures_s } => {
                self.timetable_next += 1;
                departures_s
                    .get(self.timetable_next)
                    .copied()
                    .unwrap_or(f64::INFINITY)
            }
        }
    }

    /// The departures due by `t_s` queued, each from its bank.
    fn take_requests(&mut self, t_s: f64) {
        while self.next_request_s <= t_s {
            let starboard = self.starboard_next;
            if self.spec.from == FerrySide::Alternate {
                self.starboard_next = !self.starboard_next;
            }
            self.requests.push_back((self.next_request_s, starboard));
            self.next_request_s = self.after_request_s(self.next_request_s);
        }
    }

    /// The lines stream `side` (0 down, 1 up) may not pass now: a
    /// `stand_on` ferry's crossing line while it is closed, `s` before it.
    pub(super) fn hold(&self, side: usize) -> Option<Hold> {
        self.closed_since_s?;
        let x_m = if side == 0 {
            self.x_m
        } else {
            self.length_m - self.x_m
        };
        Some(Hold {
            line_m: x_m - self.area.s_m,
            min_lpp_m: 0.0,
        })
    }

    /// The area of the ferry crossing now, in stream `side`'s frame (its
    /// `waterway`), if one is.
    pub(super) fn area(
        &self,
        side: usize,
        waterway: &crate::geometry::waterway::Waterway,
    ) -> Option<CrosswiseArea> {
        let f = self.ferry?;
        let (x_m, n_m, plus) = if side == 0 {
            (self.x_m, f.n_m, f.sense > 0.0)
        } else {
            (self.length_m - self.x_m, -f.n_m, f.sense < 0.0)
        };
        Some(CrosswiseArea {
            x_m,
            y_m: waterway.y_of_offset_m(n_m),
            r_m: self.area.r_m,
            s_m: self.area.s_m,
            towards_plus_y: plus,
        })
    }

    /// The ferry's area with its bow at offset `n_m` heading `sense`.
    fn ferry_area(&self, n_m: f64, sense: f64) -> CrosswiseArea {
        CrosswiseArea {
            x_m: self.x_m,
            y_m: n_m,
            r_m: self.area.r_m,
            s_m: self.area.s_m,
            towards_plus_y: sense > 0.0,
        }
    }

    /// Whether a ferry with its bow at `n_m` heading `sense` keeps the rule
    /// with each of `mains` wherever it may be `t_s` from now (its reach):
    /// no main bow in its area, its bow in no main area.
    fn clear_at(&self, mains: &[MainShip], n_m: f64, sense: f64, t_s: f64) -> bool {
        let area = self.ferry_area(n_m, sense);
        if t_s == 0.0 {
            return mains
                .iter()
                .all(|m| !area.contains(m.x_m, m.n_m) && !m.area_holds(self.x_m, n_m));
        }
        mains.iter().all(|m| {
            let reach = m.reach(t_s, self.lateral_mps, self.half_width_m);
            !area.meets_box(reach[0], reach[1], reach[2], reach[3])
                && !m.area_reaches(reach, self.x_m, n_m)
        })
    }

    /// Where a ferry from the starboard bank (or the port one) starts, where
    /// it ends, and its sense: its bow on its bank, then its LOA past the far
    /// one.
    fn ends_m(&self, starboard: bool) -> (f64, f64, f64) {
        let sense = if starboard { 1.0 } else { -1.0 };
        (
            -sense * self.half_width_m,
            sense * (self.half_width_m + self.loa_m),
            sense,
        )
    }

    /// Whether a ferry leaving now keeps the rule over its whole crossing
    /// with `mains` sailing on at their desired speeds.
    fn path_clear(&self, mains: &[MainShip], starboard: bool) -> bool {
        let (n0_m, n1_m, sense) = self.ends_m(starboard);
        let span_m = (n1_m - n0_m).abs();
        let steps = (span_m / (self.speed_mps * self.dt_s)).ceil() as u64;
        (0..=steps).all(|j| {
            let t_s = j as f64 * self.dt_s;
            let n_m = n0_m + sense * (self.speed_mps * t_s).min(span_m);
            self.clear_at(mains, n_m, sense, t_s)
                && (t_s == 0.0 || self.entrants_clear(n_m, sense, t_s))
        })
    }

    /// Whether ships entering during the crossing keep clear of the ferry
    /// at `n_m` `t_s` from now: their reach runs from the entrance across
    /// the whole width.
    fn entrants_clear(&self, n_m: f64, sense: f64, t_s: f64) -> bool {
        let area = self.ferry_area(n_m, sense);
        let h_m = self.half_width_m;
        self.entrants.iter().all(|m| {
            let [x_lo_m, x_hi_m, _, _] = m.reach(t_s, 0.0, h_m);
            let reach = [x_lo_m, x_hi_m, -h_m, h_m];
            !area.meets_box(x_lo_m, x_hi_m, -h_m, h_m) && !m.area_reaches(reach, self.x_m, n_m)
        })
    }

    /// After a step of the streams from `t0_s` to `t1_s`: main bows across
    /// the line noted, departures taken, the ferry in the fairway moved, the
    /// rule audited.
    pub(super) fn after_step(&mut self, t0_s: f64, t1_s: f64, streams: &[Simulation]) {
        self.note_passages(t0_s, t1_s, streams);
        let mut mains = std::mem::take(&mut self.mains);
        mains.clear();
        for (side, sim) in streams.iter().enumerate() {
            let waterway = &sim.scenario().waterway;
            let up = side == 1;
            mains.extend(sim.ships().iter().map(|s| {
                let n_m = waterway.offset_m(s.y_m);
                MainShip {
                    x_m: if up { self.length_m - s.x_m } else { s.x_m },
                    n_m: if up { -n_m } else { n_m },
                    r_m: s.r_m,
                    s_m: s.s_m,
                    sense: if up { -1.0 } else { 1.0 },
                    speed_mps: s.desired_speed_mps,
                }
            }));
        }
        let stand_on = self.spec.priority == CrossingPriority::StandOn;
        let lead_s = if stand_on { self.lead_s } else { 0.0 };
        self.take_requests(t1_s + lead_s);
        if self.ferry.is_none()
            && let Some(&(requested_s, starboard)) = self.requests.front()
        {
            if stand_on && self.closed_since_s.is_none() {
                // The line closes `lead_s` before the departure.
                self.closed_since_s = Some(t1_s.max(requested_s - lead_s));
            }
            if t1_s >= requested_s && self.departs(&mains, starboard, stand_on) {
                self.requests.pop_front();
                self.depart(requested_s, starboard, t1_s);
            }
        }
        self.move_ferry(&mains, t1_s);
        self.audit(&mains);
        self.mains = mains;
    }

    /// Whether the ferry first in line leaves now: `give_way`, when its
    /// whole crossing keeps clear of every main ship sailing on; `stand_on`,
    /// of those past the closed line (the others are held behind it, clear
    /// of its area).
    fn departs(&self, mains: &[MainShip], starboard: bool, stand_on: bool) -> bool {
        if !stand_on {
            return self.path_clear(mains, starboard);
        }
        // A held bow lies on the line, to rounding (the up stream's line is
        // placed in its own chainage).
        let past: Vec<MainShip> = mains
            .iter()
            .filter(|m| m.sense * (m.x_m - self.x_m) > -self.area.s_m + HELD_ON_LINE_M)
            .copied()
            .collect();
        self.path_clear(&past, starboard)
    }

    fn depart(&mut self, requested_s: f64, starboard: bool, t1_s: f64) {
        let (n0_m, _, sense) = self.ends_m(starboard);
        let from = self.passages_s.partition_point(|&p| p < requested_s);
        self.records.push(FerryRecord {
            crossing: self.index,
            id: self.records.len() as u64,
            from: if starboard {
                Bank::Starboard
            } else {
                Bank::Port
            },
            requested_s,
            departed_s: t1_s,
            arrived_s: f64::NAN,
            wait_s: t1_s - requested_s,
            line_closed_s: f64::NAN,
            stopped_s: 0.0,
            rejected_gaps: (self.passages_s.len() - from) as u64,
            lag_before_s: self.passages_s.last().map_or(f64::NAN, |p| t1_s - p),
            gap_after_s: f64::NAN,
            headway_s: f64::NAN,
        });
        let record = self.records.len() - 1;
        self.awaiting_gap.push(record);
        self.ferry = Some(Ferry {
            record,
            sense,
            n_m: n0_m,
        });
    }

    /// The main bows that crossed the line in the step, in time order; each
    /// ends the gap a ferry left in.
    fn note_passages(&mut self, t0_s: f64, t1_s: f64, streams: &[Simulation]) {
        let dt_s = t1_s - t0_s;
        let first = self.passages_s.len();
        for (side, sim) in streams.iter().enumerate() {
            let x_m = if side == 0 {
                self.x_m
            } else {
                self.length_m - self.x_m
            };
            self.passages_s.extend(
                sim.last_paths()
                    .iter()
                    .filter(|p| p.x0_m < x_m && x_m <= p.x1_m)
                    .map(|p| t0_s + dt_s * (x_m - p.x0_m) / (p.x1_m - p.x0_m)),
            );
        }
        self.passages_s[first..].sort_by(f64::total_cmp);
        if let Some(&next_s) = self.passages_s.get(first) {
            for k in self.awaiting_gap.drain(..) {
                let r = &mut self.records[k];
                r.gap_after_s = next_s - r.departed_s;
                r.headway_s = r.lag_before_s + r.gap_after_s;
            }
        }
    }

    /// The ferry in the fairway one step on, where the rule lets it; past
    /// the far bank by its LOA it has crossed.
    fn move_ferry(&mut self, mains: &[MainShip], t1_s: f64) {
        let Some(mut f) = self.ferry else {
            return;
        };
        let (_, end_m, _) = self.ends_m(f.sense > 0.0);
        let next_m = f.n_m + f.sense * self.speed_mps * self.dt_s;
        let next_m = if f.sense > 0.0 {
            next_m.min(end_m)
        } else {
            next_m.max(end_m)
        };
        let clear = self.clear_at(mains, next_m, f.sense, 0.0);
        let record = &mut self.records[f.record];
        if clear {
            f.n_m = next_m;
        } else {
            record.stopped_s += self.dt_s;
        }
        if f.n_m == end_m {
            record.arrived_s = t1_s;
            let closed_from_s = self.closed_since_s.take().unwrap_or(record.departed_s);
            record.line_closed_s = t1_s - closed_from_s;
            self.ferry = None;
        } else {
            self.ferry = Some(f);
        }
    }

    /// Ferry bows in main areas and main bows in the ferry's, at the step's
    /// end.
    fn audit(&mut self, mains: &[MainShip]) {
        if let Some(f) = self.ferry {
            let area = self.ferry_area(f.n_m, f.sense);
            self.intrusions += mains
                .iter()
                .map(|m| {
                    u64::from(area.contains(m.x_m, m.n_m))
                        + u64::from(m.area_holds(self.x_m, f.n_m))
                })
                .sum::<u64>();
        }
    }

    /// The ferry crossing now, for the replay, on the fairway's `waterway`
    /// (numbered by crossing and ferry).
    pub(super) fn replay_ship(
        &self,
        waterway: &crate::geometry::waterway::Waterway,
    ) -> Option<crate::sim::replay::ReplayShip> {
        let f = self.ferry?;
        let (xy_m, tangent) = waterway.plane(self.x_m, waterway.y_of_offset_m(f.n_m));
        Some(crate::sim::replay::ReplayShip {
            direction: crate::sim::replay::FERRY,
            id: (self.index as u64) << 32 | self.records[f.record].id,
            xy_m,
            heading_rad: tangent.sin.atan2(tangent.cos) + f.sense * std::f64::consts::FRAC_PI_2,
            speed_kn: self.spec.speed_kn,
            lpp_m: self.spec.lpp_m,
            loa_m: self.loa_m,
            breadth_m: self.breadth_m,
            r_m: self.area.r_m,
            s_m: self.area.s_m,
        })
    }

    /// Every crossing's record, in order of departure.
    pub(super) fn records(&self) -> &[FerryRecord] {
        &self.records
    }

    /// The summary over the window, with `saturated_per_h` the main
    /// stream's close-packing flow at the line (both directions).
    pub(super) fn summary(&self, saturated_per_h: f64) -> FerrySummary {
        let (w0_s, w1_s) = self.window_s;
        let in_window: Vec<&FerryRecord> = self
            .records
            .iter()
            .filter(|r| (w0_s..w1_s).contains(&r.departed_s))
            .collect();
        let mut waits: Vec<f64> = in_window.iter().map(|r| r.wait_s).collect();
        waits.sort_by(f64::total_cmp);
        let some = |v: f64| (!waits.is_empty()).then_some(v);
        let closed: Vec<f64> = in_window
            .iter()
            .map(|r| r.line_closed_s)
            .filter(|c| c.is_finite())
            .collect();
        let give_way = self.spec.priority == CrossingPriority::GiveWay;
        let critical_gap_s = in_window
            .iter()
            .map(|r| r.headway_s)
            .filter(|h| h.is_finite())
            .fold(None, |m: Option<f64>, h| Some(m.map_or(h, |m| m.min(h))))
            .filter(|_| give_way);
        let passages = self
            .passages_s
            .iter()
            .filter(|&&p| (w0_s..w1_s).contains(&p))
            .count();
        let q_per_s = passages as f64 / (w1_s - w0_s);
        let min_headway_s = SECONDS_PER_HOUR / saturated_per_h;
        FerrySummary {
            chainage_m: self.x_m,
            priority: self.spec.priority,
            lpp_m: self.spec.lpp_m,
            speed_kn: self.spec.speed_kn,
            r_m: self.area.r_m,
            s_m: self.area.s_m,
            departures: in_window.len() as u64,
            wait_mean_s: some(crate::model::stats::mean(&waits)),
            wait_p95_s: some(nearest_rank(&waits, 0.95)),
            wait_max_s: waits.last().copied(),
            waiting_at_end: self.requests.len() as u64,
            critical_gap_s,
            gaps_rejected: in_window.iter().map(|r| r.rejected_gaps).sum(),
            line_closed_s_mean: (!closed.is_empty()).then(|| crate::model::stats::mean(&closed)),
            stopped_s: self.records.iter().map(|r| r.stopped_s).sum(),
            intrusions: self.intrusions,
            main_flow_at_line_per_h: q_per_s * SECONDS_PER_HOUR,
            min_headway_s,
            theory_wait_adams_s: critical_gap_s.and_then(|tau| adams_wait_s(q_per_s, tau)),
            theory_wait_tanner_s: critical_gap_s
                .and_then(|tau| tanner_wait_s(q_per_s, tau, min_headway_s)),
            main_flow_without_ships_per_h: None,
            theory_main_flow_ships_per_h: None,
        }
    }

    /// Eq. G3: the main flow `without_per_h` (the same run without the
    /// crossing) leaves with these ferries' closures of the line.
    pub(super) fn flow_left_per_h(
        &self,
        without_per_h: f64,
        summary: &FerrySummary,
    ) -> Option<f64> {
        let (w0_s, w1_s) = self.window_s;
        let per_h = summary.departures as f64 * SECONDS_PER_HOUR / (w1_s - w0_s);
        summary
            .line_closed_s_mean
            .map(|closed_s| flow_left_per_h(without_per_h, per_h, closed_s))
    }
}
