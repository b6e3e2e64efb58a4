//! What serde reads from a scenario file. Unknown keys are errors; numbers
//! that validation checks keep their spans so errors can point at them.

use serde::Deserialize;
use toml::Spanned;

use super::EntryPolicy;
use super::ParticularsMode;

/// A seed: any `u64`. TOML integers stop at `i64::MAX`, so a larger seed
/// may also be written as a string of digits (which is what `--set
/// seed=18446744073709551615` gives).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Seed(pub u64);

impl<'de> Deserialize<'de> for Seed {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visitor;
        const EXPECTED: &str = "a whole number from 0 to 18446744073709551615";
        impl serde::de::Visitor<'_> for Visitor {
            type Value = Seed;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(EXPECTED)
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Seed, E> {
                Ok(Seed(v))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Seed, E> {
                u64::try_from(v)
                    .map(Seed)
                    .map_err(|_| E::custom(format!("must be {EXPECTED}, got {v}")))
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Seed, E> {
                v.trim()
                    .parse()
                    .map(Seed)
                    .map_err(|_| E::custom(format!("must be {EXPECTED}, got `{v}`")))
            }
        }
        deserializer.deserialize_any(Visitor)
    }
}

/// A scenario file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Scenario name.
    pub name: Spanned<String>,
    /// Master seed.
    pub seed: Spanned<Seed>,
    /// `[fairway]`.
    pub fairway: FairwayFile,
    /// `[fleet]`.
    pub fleet: FleetFile,
    /// `[blocking]`.
    #[serde(default)]
    pub blocking: BlockingFile,
    /// `[demand]`; default saturated.
    #[serde(default)]
    pub demand: Option<Spanned<DemandFile>>,
    /// `[entry]`.
    #[serde(default)]
    pub entry: EntryFile,
    /// `[behaviour]`.
    #[serde(default)]
    pub behaviour: BehaviourFile,
    /// `[traffic]`: one or two directions.
    #[serde(default)]
    pub traffic: TrafficFile,
    /// `[time]`.
    pub time: TimeFile,
    /// `[measure]`.
    #[serde(default)]
    pub measure: MeasureFile,
    /// `[sweep]`, read by `fairway sweep`; a single run ignores it.
    pub sweep: Option<SweepFile>,
    /// `[wind]`: a steady wind over the fairway.
    pub wind: Option<WindFile>,
}

/// `[wind]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindFile {
    /// True wind speed, m/s.
    pub speed_mps: Spanned<f64>,
    /// Direction the wind comes from, degrees from the fairway axis (0: from
    /// ahead of the ships, 90: from the `y = W` bank).
    pub from_deg: Spanned<f64>,
    /// Ship type of Table 6 for every ship's windage (default `cargo-midship-loaded`).
    pub ship_type: Option<Spanned<String>>,
    /// Coefficient method (default `ueda-absmax`).
    pub method: Option<crate::model::wind::Method>,
}

/// `[sweep]`: replicates and axes of a Monte Carlo study.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// Replicates per grid point.
    pub replicates: Spanned<u32>,
    /// `[sweep.axes]`: dotted scenario key → list of values, in file order.
    pub axes: Spanned<toml::Table>,
}

/// `[fairway]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FairwayFile {
    /// Navigable width, m (or give `width_over_s`).
    pub width_m: Option<Spanned<f64>>,
    /// Navigable width in units of the reference ship's `s`.
    pub width_over_s: Option<Spanned<f64>>,
    /// Length, m; default 25 times the largest `r` of the fleet.
    pub length_m: Option<Spanned<f64>>,
    /// Bow clearance from each bank, m; default each ship's `s/2`.
    pub bank_clearance_m: Option<Spanned<f64>>,
    /// Centreline corners `[[x, y], …]`, m, in a local metric frame (x east,
    /// y north); default a straight line `length_m` long.
    pub centreline_m: Option<Spanned<Vec<[f64; 2]>>>,
    /// A GeoJSON file (relative to the scenario's folder) holding the
    /// centreline as a WGS84 LineString, instead of `centreline_m`.
    pub centreline_geojson: Option<Spanned<String>>,
    /// Radius of the arcs that round the centreline's corners, m.
    pub bend_radius_m: Option<Spanned<f64>>,
    /// `[[chainage_m, width_m], …]`, linear between (instead of `width_m`).
    pub width_profile: Option<Spanned<Vec<[f64; 2]>>>,
}

/// `[fleet]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FleetFile {
    /// `length = { kind = …, … }`.
    pub length: Spanned<LengthFile>,
    /// `speed = { kind = …, … }`; default the regression with SD 0.063.
    pub speed: Option<Spanned<SpeedFile>>,
    /// `"median"` or `"sampled"` (default) breadth, LOA and the rest.
    pub particulars: Option<ParticularsMode>,
}

/// `[fleet] length`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum LengthFile {
    /// `{ kind = "fixed", lpp_m = 25.0 }`.
    Fixed {
        /// Length, m.
        lpp_m: f64,
    },
    /// `{ kind = "lambda_uniform", lambda_min = 1.2, lambda_max = 1.8 }`.
    LambdaUniform {
        /// Lower end of λ.
        lambda_min: f64,
        /// Upper end of λ.
        lambda_max: f64,
    },
    /// `{ kind = "lambda_normal", lambda_mean = 1.5, lambda_sd = 0.15 }`,
    /// cut at ±3 SD unless `lambda_min`/`lambda_max` are given.
    LambdaNormal {
        /// Mean of λ.
        lambda_mean: f64,
        /// SD of λ.
        lambda_sd: f64,
        /// Lower cut.
        lambda_min: Option<f64>,
        /// Upper cut.
        lambda_max: Option<f64>,
    },
    /// `{ kind = "histogram", lpp_edges_m = [10, 20, 40], weights = [3, 1] }`.
    Histogram {
        /// Bin edges, m.
        lpp_edges_m: Vec<f64>,
        /// Bin weights.
        weights: Vec<f64>,
    },
}

/// `[fleet] speed`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SpeedFile {
    /// `{ kind = "regression", residual_sd = 0.063 }`.
    Regression {
        /// Residual SD, log10 units; default 0.063.
        residual_sd: Option<f64>,
    },
    /// `{ kind = "fixed", speed_kn = 8.0 }`.
    Fixed {
        /// Group speed, kn.
        speed_kn: f64,
    },
    /// `{ kind = "fitted", intercept = 0.52, slope = 0.288, residual_sd = 0.063 }`:
    /// `log10 V[kn] = intercept + slope λ`, as `fairway fit` writes it.
    Fitted {
        /// `log10 V` at `λ = 0`.
        intercept: f64,
        /// `∂ log10 V / ∂λ`.
        slope: f64,
        /// Residual SD, log10 units.
        residual_sd: f64,
    },
}

/// `[blocking]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BlockingFile {
    /// `∂ log r / ∂σ`; default 0.
    pub speed_exponent: Option<Spanned<f64>>,
    /// `s / r`; default 0.55 (eq. 5).
    pub s_over_r: Option<Spanned<f64>>,
    /// Factor on `r` and `s`; default 1.
    pub r_scale: Option<Spanned<f64>>,
}

/// `[demand]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum DemandFile {
    /// The queue never empties.
    Saturated {},
    /// Poisson arrivals.
    Poisson {
        /// Rate, ships/h.
        ships_per_h: f64,
    },
    /// Arrivals from a CSV file beside the scenario: columns `arrival_s`,
    /// `lpp_m` and, optionally, `speed_kn`.
    Schedule {
        /// The file, relative to the scenario's folder.
        file: String,
    },
    /// Poisson arrivals at a piecewise-constant rate.
    Profile {
        /// `[from_h, ships_per_h]` pairs: each rate holds from its hour to
        /// the next one's, the last to the end; the first hour is 0.
        rates: Vec<[f64; 2]>,
    },
}

/// `[entry]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EntryFile {
    /// `"earliest"` (default), `"random"`, `"lanes"` or `"lattice"`.
    pub policy: Option<EntryPolicy>,
    /// Lane spacing for `lanes`, m; default `s` of the reference ship.
    pub lane_spacing_m: Option<Spanned<f64>>,
    /// `"through"` (default) or `"entrance"`: where across the entrance
    /// ships may enter.
    pub band: Option<super::EntryBand>,
}

/// `[behaviour]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BehaviourFile {
    /// Largest lateral speed, m/s; 0 (default) turns overtaking off.
    pub lateral_speed_mps: Option<Spanned<f64>>,
    /// `"kinematic"` (default) or `"nomoto"`.
    pub dynamics: Option<super::Dynamics>,
}

/// `[traffic]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrafficFile {
    /// `"one-way"` (default) or `"two-way"`.
    pub directions: Option<Spanned<super::Directions>>,
    /// Two-way: the separation zone between the halves, m (default 0).
    pub separation_m: Option<Spanned<f64>>,
    /// Two-way: the least lateral distance between opposing hulls, m
    /// (default 0).
    pub passing_distance_m: Option<Spanned<f64>>,
    /// Two-way under Poisson demand: the up direction's rate over the down
    /// direction's (default 1).
    pub up_demand_ratio: Option<Spanned<f64>>,
    /// Two-way: `[[traffic.one_way]]`, the stretches where the directions
    /// take turns.
    pub one_way: Option<Spanned<Vec<OneWayFile>>>,
    /// `[[traffic.crossing]]`, ferries crossing the fairway.
    pub crossing: Option<Spanned<Vec<CrossingFile>>>,
}

/// `[[traffic.crossing]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrossingFile {
    /// Where the ferries cross, m of chainage.
    pub chainage_m: Spanned<f64>,
    /// The ferry's `Lpp`, m.
    pub lpp_m: Spanned<f64>,
    /// Its speed, kn.
    pub speed_kn: Spanned<f64>,
    /// One departure every this, s.
    pub headway_s: Option<Spanned<f64>>,
    /// Or Poisson departures at this rate, per hour.
    pub ships_per_h: Option<Spanned<f64>>,
    /// Or a timetable: a CSV file with a `t_s` column, beside the scenario.
    pub file: Option<Spanned<String>>,
    /// `"port"`, `"starboard"` or `"alternate"` (default).
    pub from: Option<Spanned<super::FerrySide>>,
    /// `"give_way"` (default) or `"stand_on"`.
    pub priority: Option<Spanned<super::CrossingPriority>>,
}

/// How a one-way section's turns are given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    /// A fixed green time per direction.
    Fixed,
    /// The longer queue served, within a least and a most green time.
    Demand,
}

/// `[[traffic.one_way]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OneWayFile {
    /// Where the stretch starts, m of chainage.
    pub from_m: Spanned<f64>,
    /// Where it ends, m.
    pub to_m: Spanned<f64>,
    /// `"fixed"` or `"demand"`.
    pub controller: Spanned<ControllerKind>,
    /// `fixed`: green time per direction, s.
    pub green_s: Option<Spanned<f64>>,
    /// `demand`: least green time, s.
    pub min_green_s: Option<Spanned<f64>>,
    /// `demand`: most green time while the other direction waits, s.
    pub max_green_s: Option<Spanned<f64>>,
    /// The length from which ships may not meet in it, m (default: every
    /// ship).
    pub min_lpp_m: Option<Spanned<f64>>,
}

/// `[time]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeFile {
    /// Time step, s.
    pub dt_s: Spanned<f64>,
    /// Warm-up, h.
    pub warmup_h: Spanned<f64>,
    /// Measurement window, h.
    pub measure_h: Spanned<f64>,
    /// `"empty"` (default) or `"lattice"`: how the fairway starts.
    pub initial: Option<super::InitialState>,
}

/// `[measure]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasureFile {
    /// Gate position, m; default mid-fairway.
    pub gate_x_m: Option<Spanned<f64>>,
    /// Gates by chainage along the centreline, m: one number or a list
    /// (instead of `gate_x_m`; the first gate's flow is the run's flow).
    pub gate_chainage_m: Option<Spanned<GateChainages>>,
    /// Density region `[s0, s1]` by chainage, m (the same as `region_x_m`).
    pub region_chainage_m: Option<Spanned<[f64; 2]>>,
    /// Density region `[x0, x1]`, m; default the middle half.
    pub region_x_m: Option<Spanned<[f64; 2]>>,
    /// Interval between relative-position samples, s; default 60.
    pub relative_sample_s: Option<Spanned<f64>>,
    /// Interval of the time series, s; default 300.
    pub interval_s: Option<Spanned<f64>>,
    /// A ship that advances less than a hundredth of its desired speed for
    /// this long has stopped (a stall), s; default 300.
    pub stall_after_s: Option<Spanned<f64>>,
    /// Length of the sections of the time series per section, m; default
    /// a twentieth of the fairway.
    pub section_m: Option<Spanned<f64>>,
}

/// `gate_chainage_m`: one gate or several.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum GateChainages {
    /// One gate.
    One(f64),
    /// Several gates, in any order.
    Many(Vec<f64>),
}
