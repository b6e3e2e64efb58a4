//! The resolved parts of a scenario (`docs/simulator.md` §1–5): what the
//! fairway, the fleet, demand, entry, dynamics, time and measurement are.
//! Every layer above the scenario reads these types; none of them computes.

use serde::Serialize;

use crate::fleet::length::LengthDistribution;
use crate::fleet::speed::SpeedModel;

/// How ships arrive at the entrance queue.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum DemandModel {
    /// The queue never empties: the basic-capacity case.
    Saturated,
    /// Arrivals form a Poisson process.
    Poisson {
        /// Mean arrival rate, ships/h.
        ships_per_h: f64,
    },
    /// Poisson arrivals whose rate is constant between given times: a
    /// morning peak, a tidal window.
    Profile {
        /// The rates.
        rates: RateProfile,
    },
    /// Arrivals read from a CSV file: a real arrival list.
    Schedule {
        /// The list.
        schedule: Schedule,
    },
}

impl DemandModel {
    /// Whether the queue never empties: then no ship has an arrival time
    /// worth the name, nor the queue a length.
    pub fn is_saturated(&self) -> bool {
        matches!(self, DemandModel::Saturated)
    }
}

/// A list of arrivals (`demand.file`), in order of arrival.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Schedule {
    /// The file as given in the scenario.
    pub file: String,
    /// Arrivals in it.
    pub ships: usize,
    /// The arrivals themselves (not written to the manifest).
    #[serde(skip)]
    pub arrivals: std::sync::Arc<Vec<ScheduledArrival>>,
}

/// One ship of a schedule.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ScheduledArrival {
    /// When it arrives at the entrance, s from the start of the run.
    pub arrival_s: f64,
    /// Its length, m.
    pub lpp_m: f64,
    /// Its desired speed, kn; drawn from the fleet's speed model when
    /// the file has none.
    pub speed_kn: Option<f64>,
}

/// A piecewise-constant arrival rate: `ships_per_h[i]` from `from_s[i]`
/// to `from_s[i + 1]`, the last to the end of the run. `from_s[0]` is 0
/// and the times increase; rates are at least 0.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RateProfile {
    /// Start of each piece, s.
    pub from_s: Vec<f64>,
    /// Its rate, ships/h.
    pub ships_per_h: Vec<f64>,
}

impl RateProfile {
    /// The rate at `t_s` and the end of its piece (infinite for the last).
    ///
    /// ```
    /// use fairway::scenario::RateProfile;
    /// let p = RateProfile { from_s: vec![0.0, 3600.0], ships_per_h: vec![60.0, 0.0] };
    /// assert_eq!(p.at(10.0), (60.0, 3600.0));
    /// assert_eq!(p.at(3600.0), (0.0, f64::INFINITY));
    /// ```
    pub fn at(&self, t_s: f64) -> (f64, f64) {
        let i = self.from_s.partition_point(|&s| s <= t_s).saturating_sub(1);
        (
            self.ships_per_h[i],
            self.from_s.get(i + 1).copied().unwrap_or(f64::INFINITY),
        )
    }

    /// Expected arrivals over `[0, end_s]`.
    ///
    /// ```
    /// use fairway::scenario::RateProfile;
    /// let p = RateProfile { from_s: vec![0.0, 3600.0], ships_per_h: vec![60.0, 120.0] };
    /// // 60 in the first hour, then 120/h for half an hour.
    /// assert!((p.arrivals(5400.0) - 120.0).abs() < 1e-9);
    /// ```
    pub fn arrivals(&self, end_s: f64) -> f64 {
        (0..self.from_s.len())
            .map(|i| {
                let to_s = self.from_s.get(i + 1).copied().unwrap_or(end_s).min(end_s);
                (to_s - self.from_s[i]).max(0.0) * self.ships_per_h[i] / 3600.0
            })
            .sum()
    }
}

/// The entry policies of `docs/simulator.md` §4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EntryPolicy {
    /// The first feasible position in time; ties to the position nearest a
    /// bank, then the lower `y` (bottom-left rule).
    Earliest,
    /// A uniform `y` in the ship's band, drawn once; the ship waits until it
    /// is feasible.
    Random,
    /// Fixed lanes `s` apart (Appendix IV); the lane that frees first.
    Lanes,
    /// The slots of the densest strip packing (Appendix III), moving at the
    /// reference speed; the upper reference.
    Lattice,
}

/// Where and when to measure, resolved from the scenario.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeasureSpec {
    /// Gate line `x = gate_x_m`.
    pub gate_x_m: f64,
    /// Density region `[region_x0_m, region_x1_m] × [0, W]`, lower end.
    pub region_x0_m: f64,
    /// Upper end of the density region, m.
    pub region_x1_m: f64,
    /// Start of the measurement window (end of warm-up), s.
    pub window_start_s: f64,
    /// End of the measurement window, s.
    pub window_end_s: f64,
    /// Interval between relative-position samples, s.
    pub relative_sample_s: f64,
    /// Interval of the time series (`timeseries.csv`), s: from the start
    /// of the run, the last one cut at its end.
    pub interval_s: f64,
    /// A ship present that advances less than a hundredth of its desired
    /// speed over this long has stopped (a stall), s.
    pub stall_after_s: f64,
    /// Length of the sections of the time series per section
    /// (`timeseries_sections.csv`), m: from the entrance, the last cut at
    /// the end.
    pub section_m: f64,
}

impl MeasureSpec {
    /// Length of the window, s.
    pub fn window_s(&self) -> f64 {
        self.window_end_s - self.window_start_s
    }

    /// Whether `t_s` lies in the window `[start, end]`.
    pub fn in_window(&self, t_s: f64) -> bool {
        (self.window_start_s..=self.window_end_s).contains(&t_s)
    }

    /// Whether a bow at `x_m` lies in the density region `[x0, x1]`.
    pub fn in_region(&self, x_m: f64) -> bool {
        (self.region_x0_m..=self.region_x1_m).contains(&x_m)
    }
}

/// The fairway (`docs/simulator.md` §1, §7). Its shape is the scenario's
/// [`crate::geometry::waterway::Waterway`]; these are the numbers the
/// theory and the sizes use.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FairwaySpec {
    /// Navigable width `W`, m: the channel's width, or, on a fairway that
    /// narrows or bends, that of its bottleneck (least width, less the
    /// reference hull's sagitta in a bend), where the theory is evaluated.
    pub width_m: f64,
    /// Length `Lf` along the centreline, m; ships leave when the bow passes it.
    pub length_m: f64,
    /// Bow clearance from each bank, m; `None`: each ship's `s/2`.
    pub bank_clearance_m: Option<f64>,
}

/// The path of a fairway that is not a straight channel of one width, as
/// given in the file (`docs/simulator.md` §7). Written to the manifest only
/// when present, so straight scenarios keep their manifests.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PathSpec {
    /// Centreline corners, m (local frame; projected, for GeoJSON).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub centreline_m: Option<Vec<[f64; 2]>>,
    /// The GeoJSON file the centreline came from, and its projection.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub centreline_geojson: Option<GeoJsonSource>,
    /// Radius of the corner arcs, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bend_radius_m: Option<f64>,
    /// `(chainage_m, width_m)` points.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub width_profile: Option<Vec<[f64; 2]>>,
}

/// A centreline read from GeoJSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GeoJsonSource {
    /// The file as given in the scenario.
    pub file: String,
    /// The projection's origin and its error.
    pub projection: crate::geometry::lonlat::Projected,
}

/// Whether particulars other than length and speed scatter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ParticularsMode {
    /// Table 2 medians.
    Median,
    /// Log-normal residuals with each row's SD.
    Sampled,
}

/// The fleet.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FleetSpec {
    /// Length distribution.
    pub length: LengthDistribution,
    /// Desired-speed model.
    pub speed: SpeedModel,
    /// Scatter of breadth, LOA and the rest.
    pub particulars: ParticularsMode,
}

/// Entry policy and its parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EntrySpec {
    /// The policy.
    pub policy: EntryPolicy,
    /// Lane spacing for `lanes`, m; `None`: `s` of the reference ship.
    pub lane_spacing_m: Option<f64>,
    /// Where across the entrance ships may enter.
    pub band: EntryBand,
}

/// Where across the entrance ships may enter (`docs/simulator.md` §7.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EntryBand {
    /// Only where the water leads through the whole fairway: a ship's band
    /// at its narrowest section (ships plan for the narrowest section
    /// ahead).
    Through,
    /// Anywhere across the entrance: a ship outside a narrowing ahead
    /// merges on its way (at the lateral speed; with none it stops there).
    Entrance,
}

/// Time stepping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TimeSpec {
    /// Time step, s.
    pub dt_s: f64,
    /// Warm-up before measuring, h.
    pub warmup_h: f64,
    /// Measurement window, h.
    pub measure_h: f64,
    /// How the fairway starts.
    pub initial: InitialState,
}

/// One direction or two (`docs/simulator.md` §7.6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Directions {
    /// Every ship sails down, with increasing chainage (default).
    OneWay,
    /// Ships sail down in the starboard half and up in the other.
    TwoWay,
}

/// A direction of travel along the centreline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// With increasing chainage.
    Down,
    /// With decreasing chainage.
    Up,
}

impl Direction {
    /// `"down"` or `"up"`, as in `summary.json` and `gates.csv`.
    pub fn label(self) -> &'static str {
        match self {
            Direction::Down => "down",
            Direction::Up => "up",
        }
    }
}

/// The traffic's directions and how far apart the two keep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrafficSpec {
    /// One-way or two-way.
    pub directions: Directions,
    /// Separation zone between the two halves, m.
    pub separation_m: f64,
    /// Least lateral distance between opposing hulls, m.
    pub passing_distance_m: f64,
    /// The up direction's Poisson demand over the down direction's (1:
    /// the same).
    pub up_demand_ratio: f64,
}

impl TrafficSpec {
    /// One-way traffic, as every fairway had before two-way.
    pub const ONE_WAY: TrafficSpec = TrafficSpec {
        directions: Directions::OneWay,
        separation_m: 0.0,
        passing_distance_m: 0.0,
        up_demand_ratio: 1.0,
    };

    /// Whether all ships sail one way (the summary then has no directions).
    pub fn is_one_way(&self) -> bool {
        self.directions == Directions::OneWay
    }

    /// Offset of each direction's divider from the centreline, m: half the
    /// separation plus half the passing distance.
    pub fn divider_m(&self) -> f64 {
        0.5 * (self.separation_m + self.passing_distance_m)
    }
}

/// How a one-way section gives each direction its turn.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Controller {
    /// Each direction `green_s` in turn, each turn followed by the
    /// clearance of the section.
    Fixed {
        /// Green time per direction, s.
        green_s: f64,
    },
    /// The longer queue served, each green at least `min_green_s` and at
    /// most `max_green_s` while the other direction has ships waiting.
    Demand {
        /// Least green time, s.
        min_green_s: f64,
        /// Most green time while the other direction waits, s.
        max_green_s: f64,
    },
}

/// A stretch of a two-way fairway where opposing ships may not meet
/// (`docs/simulator.md` §7.8): the directions take turns, each ship waiting
/// at the stretch's near end while the other direction has it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OneWaySection {
    /// Where it starts, m of the fairway's chainage.
    pub from_m: f64,
    /// Where it ends, m.
    pub to_m: f64,
    /// Its controller.
    pub controller: Controller,
    /// The length from which ships may not meet in it, m (0: every ship);
    /// smaller ships sail through at any time.
    pub min_lpp_m: f64,
}

impl OneWaySection {
    /// Whether it is one lane, each direction sailing its whole width in
    /// turn: when every ship takes turns (`min_lpp_m = 0`). Where smaller
    /// ships may meet, each direction keeps its half.
    pub fn is_one_lane(&self) -> bool {
        self.min_lpp_m == 0.0
    }
}

/// When a crossing's ferries want to leave their bank.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum FerrySchedule {
    /// One every `headway_s`, the first one headway into the run.
    Headway {
        /// Between departures, s.
        headway_s: f64,
    },
    /// Poisson, at `ships_per_h`.
    Poisson {
        /// Departures an hour.
        ships_per_h: f64,
    },
    /// At the times of a timetable.
    Timetable {
        /// Departure times, s from the start of the run, in order.
        departures_s: Vec<f64>,
    },
}

/// Which bank a crossing's ferries leave from, looking down the fairway.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FerrySide {
    /// The port bank, for the starboard one.
    Port,
    /// The starboard bank, for the port one.
    Starboard,
    /// Each bank in turn, the starboard one first.
    Alternate,
}

/// Who gives way at a crossing (`docs/simulator.md` §7.9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CrossingPriority {
    /// The ferry (COLREG Rule 9): it leaves only when its whole crossing
    /// keeps clear of the main flow (default).
    GiveWay,
    /// The main flow: the ferry leaves on time and main ships brake to
    /// keep their bows out of its area.
    StandOn,
}

/// Ferries crossing the fairway at one chainage (`docs/simulator.md`
/// §7.9).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Crossing {
    /// Where they cross, m of the fairway's chainage.
    pub chainage_m: f64,
    /// The ferry's `Lpp`, m.
    pub lpp_m: f64,
    /// Its speed, kn.
    pub speed_kn: f64,
    /// When ferries want to leave.
    pub schedule: FerrySchedule,
    /// From which bank.
    pub from: FerrySide,
    /// Who gives way.
    pub priority: CrossingPriority,
}

/// How ships move (`docs/simulator.md` §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dynamics {
    /// Kinematic: the largest advance the rule allows, lateral shifts at
    /// `lateral_speed_mps`; intrusions are impossible (default).
    Kinematic,
    /// Nomoto: speed changes bounded by the stopping-distance deceleration,
    /// lateral moves by steering through the K–T response; intrusions are a
    /// measured outcome.
    Nomoto,
}

/// How the fairway starts at `t = 0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitialState {
    /// Empty: ships arrive from the entrance (default).
    Empty,
    /// Filled with ships on the slots of the strip packing, a warm start
    /// that shortens the warm-up of long fairways. They count as entered.
    Lattice,
}
