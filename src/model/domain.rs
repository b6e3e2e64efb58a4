//! The domain of every input: the range of each quantity a user can give
//! (a scenario key or a command-line flag), and the limits on the work of
//! one run, so that memory and time stay within what a laptop holds and
//! the formulas are used where they mean something. Outside a range, the
//! caller's error names the key and the range; nothing is allocated first.
//!
//! The ranges are wide on purpose: they exclude typos (`1e12` metres) and
//! values where a regression or a formula breaks down (a 1 mm ship, a
//! rudder of 0.001°), not unusual but real cases. `docs/guide.md` lists them.

use std::fmt;

/// A closed range `[min, max]` (or half-open `(min, max]`) of one quantity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Lower end.
    pub min: f64,
    /// Whether the lower end itself is excluded.
    pub min_open: bool,
    /// Upper end (included).
    pub max: f64,
    /// Unit, for messages (empty when none).
    pub unit: &'static str,
}

impl Bounds {
    /// `[min, max]`.
    pub const fn closed(min: f64, max: f64, unit: &'static str) -> Self {
        Self {
            min,
            min_open: false,
            max,
            unit,
        }
    }

    /// `(min, max]`.
    pub const fn above(min: f64, max: f64, unit: &'static str) -> Self {
        Self {
            min,
            min_open: true,
            max,
            unit,
        }
    }

    /// Whether `value` is a finite number in range.
    pub fn contains(&self, value: f64) -> bool {
        let low_ok = if self.min_open {
            value > self.min
        } else {
            value >= self.min
        };
        value.is_finite() && low_ok && value <= self.max
    }

    /// `value` if in range, else a message that names the range.
    ///
    /// ```
    /// use fairway::model::domain::LPP_M;
    /// assert_eq!(LPP_M.check(25.0), Ok(25.0));
    /// assert_eq!(
    ///     LPP_M.check(1e-300).unwrap_err(),
    ///     "must be from 1 to 500 m, got 1e-300"
    /// );
    /// ```
    pub fn check(&self, value: f64) -> Result<f64, String> {
        if self.contains(value) {
            Ok(value)
        } else {
            Err(format!("must be {self}, got {}", readable(value)))
        }
    }
}

/// A number as a person writes it: plain for ordinary magnitudes, with an
/// exponent for tiny and huge ones (`1e-300`, not 300 zeros).
pub fn readable(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 || !value.is_finite() || (1e-4..1e6).contains(&magnitude) {
        value.to_string()
    } else {
        format!("{value:e}")
    }
}

impl fmt::Display for Bounds {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        if self.min_open {
            write!(f, "above {} and at most {}{unit}", self.min, self.max)
        } else {
            write!(f, "from {} to {}{unit}", self.min, self.max)
        }
    }
}

/// Ship length between perpendiculars (a 1 m model to the largest ships).
pub const LPP_M: Bounds = Bounds::closed(1.0, 500.0, "m");
/// `λ = log10 Lpp` of a length distribution: the same range as [`LPP_M`].
pub const LAMBDA: Bounds = Bounds::closed(0.0, 2.698_970_004_336_019, "");
/// Navigable fairway width (up to a wide strait).
pub const WIDTH_M: Bounds = Bounds::above(0.0, 100_000.0, "m");
/// Fairway width in units of the reference `s`.
pub const WIDTH_OVER_S: Bounds = Bounds::above(0.0, 10_000.0, "");
/// Fairway length.
pub const FAIRWAY_LENGTH_M: Bounds = Bounds::above(0.0, 1_000_000.0, "m");
/// Radius of the arcs that round a centreline's corners.
pub const BEND_RADIUS_M: Bounds = Bounds::above(0.0, 1_000_000.0, "m");
/// The turn of one bend (`fairway manoeuvre --turn-deg`), either way.
pub const BEND_TURN_DEG: Bounds = Bounds::closed(-179.0, 179.0, "°");
/// A two-way fairway's separation zone between its two halves.
pub const SEPARATION_M: Bounds = Bounds::closed(0.0, 100_000.0, "m");
/// The up direction's Poisson demand over the down direction's.
pub const UP_DEMAND_RATIO: Bounds = Bounds::above(0.0, 100.0, "");
/// A one-way section's green time.
pub const GREEN_S: Bounds = Bounds::closed(10.0, 86_400.0, "s");
/// The one-way sections of a fairway.
pub const MAX_ONE_WAY_SECTIONS: usize = 8;
/// Crossings of ferries on one fairway.
pub const MAX_CROSSINGS: usize = 4;
/// Between one ferry's departures and the next.
pub const FERRY_HEADWAY_S: Bounds = Bounds::closed(10.0, 86_400.0, "s");
/// Ferry departures an hour, Poisson.
pub const FERRY_SHIPS_PER_H: Bounds = Bounds::above(0.0, 360.0, "ships/h");
/// Departures in one crossing's timetable.
pub const MAX_FERRY_DEPARTURES: usize = 1_000_000;
/// A two-way fairway's least lateral distance between opposing hulls.
pub const PASSING_DISTANCE_M: Bounds = Bounds::closed(0.0, 100_000.0, "m");
/// Bow clearance from a bank.
pub const BANK_CLEARANCE_M: Bounds = Bounds::closed(0.0, 50_000.0, "m");
/// A ship's speed through the water.
pub const SPEED_KN: Bounds = Bounds::closed(0.5, 60.0, "kn");
/// SD of the log10 speed residual (Fujii's is 0.063).
pub const SPEED_RESIDUAL_SD: Bounds = Bounds::closed(0.0, 0.2, "");
/// Speed exponent `k = ∂log r/∂σ`.
pub const SPEED_EXPONENT: Bounds = Bounds::closed(-5.0, 5.0, "");
/// `s/r` of the blocking area.
pub const S_OVER_R: Bounds = Bounds::closed(0.05, 5.0, "");
/// Factor on the blocking area.
pub const R_SCALE: Bounds = Bounds::closed(0.05, 20.0, "");
/// Lane spacing of the `lanes` entry policy.
pub const LANE_SPACING_M: Bounds = Bounds::closed(1.0, 100_000.0, "m");
/// Largest lateral speed.
pub const LATERAL_SPEED_MPS: Bounds = Bounds::closed(0.0, 20.0, "m/s");
/// Time step.
pub const DT_S: Bounds = Bounds::above(0.0, 3_600.0, "s");
/// Warm-up.
pub const WARMUP_H: Bounds = Bounds::closed(0.0, 10_000.0, "h");
/// Measurement window.
pub const MEASURE_H: Bounds = Bounds::above(0.0, 10_000.0, "h");
/// Interval between relative-position samples.
pub const RELATIVE_SAMPLE_S: Bounds = Bounds::closed(0.1, 1_000_000.0, "s");
/// Step of the sample grid of AIS tracks.
pub const AIS_SAMPLE_S: Bounds = Bounds::closed(1.0, 3600.0, "s");
/// Longest gap between AIS reports interpolated across.
pub const AIS_MAX_GAP_S: Bounds = Bounds::closed(1.0, 86_400.0, "s");
/// Lowest speed over ground of the AIS reports kept (0 keeps all).
pub const AIS_MIN_SOG_KN: Bounds = Bounds::closed(0.0, 60.0, "kn");
/// Interval between the samples of a replay.
pub const REPLAY_INTERVAL_S: Bounds = Bounds::closed(1.0, 86_400.0, "s");
/// Interval of the time series.
pub const INTERVAL_S: Bounds = Bounds::closed(1.0, 1_000_000.0, "s");
/// The time without progress after which a ship has stopped.
pub const STALL_AFTER_S: Bounds = Bounds::closed(10.0, 1_000_000.0, "s");
/// Most intervals of a run's time series.
pub const MAX_INTERVALS: f64 = 100_000.0;
/// Length of a section of the time series per section.
pub const SECTION_M: Bounds = Bounds::closed(1.0, 1_000_000.0, "m");
/// Most sections of the time series per section.
pub const MAX_SECTIONS: f64 = 1_000.0;
/// Most cells (sections × intervals) of the time series per section.
pub const MAX_SECTION_CELLS: f64 = 2_000_000.0;
/// Poisson demand.
pub const DEMAND_SHIPS_PER_H: Bounds = Bounds::above(0.0, 10_000.0, "ships/h");
/// A piece of a rate profile (0: no arrivals then).
pub const PROFILE_SHIPS_PER_H: Bounds = Bounds::closed(0.0, 10_000.0, "ships/h");
/// Most pieces of a rate profile.
pub const MAX_RATE_PIECES: usize = 10_000;
/// Largest arrival schedule read, bytes.
pub const MAX_SCHEDULE_BYTES: u64 = 256 * 1024 * 1024;
/// True wind speed (a hurricane is 33 m/s).
pub const WIND_SPEED_MPS: Bounds = Bounds::closed(0.0, 100.0, "m/s");
/// An angle in degrees.
pub const ANGLE_DEG: Bounds = Bounds::closed(-360.0, 360.0, "°");
/// Turning-circle rudder angle.
pub const RUDDER_DEG: Bounds = Bounds::closed(1.0, 45.0, "°");
/// Non-dimensional K–T gain `K′`.
pub const K_PRIME: Bounds = Bounds::closed(0.05, 10.0, "");
/// Non-dimensional K–T lag `T′`.
pub const T_PRIME: Bounds = Bounds::closed(0.05, 20.0, "");
/// Moulded breadth.
pub const BEAM_M: Bounds = Bounds::closed(0.2, 100.0, "m");
/// Draught.
pub const DRAUGHT_M: Bounds = Bounds::closed(0.1, 50.0, "m");
/// Length over breadth `L/B` of a hull for the rudder rules: from a tug
/// (about 3) to the most slender merchant ships (about 10). The rules give
/// no range of their own; the paper compares them on tankers of
/// `L/B` 5.5–7 (`docs/models.md` §2.4).
pub const LENGTH_OVER_BEAM: Bounds = Bounds::closed(3.0, 12.0, "");
/// Breadth over draught `B/d` of a hull for the rudder rules: from deep
/// hulls (about 2) to shallow-draught coasters and barges (about 5); the
/// paper's tankers have `B/d` 2.4–3.
pub const BEAM_OVER_DRAUGHT: Bounds = Bounds::closed(1.5, 6.0, "");
/// Block coefficient `C_B`.
pub const BLOCK_COEFFICIENT: Bounds = Bounds::closed(0.3, 1.0, "");
/// Flow-straightening coefficient `γ` of Murahashi–Yamada eq. 2.
pub const GAMMA: Bounds = Bounds::closed(0.05, 2.0, "");
/// Propeller diameter.
pub const PROPELLER_DIAMETER_M: Bounds = Bounds::closed(0.05, 20.0, "m");
/// Mean height of the movable rudder.
pub const RUDDER_HEIGHT_M: Bounds = Bounds::closed(0.05, 30.0, "m");
/// Rudder aspect ratio `Λ`.
pub const ASPECT_RATIO: Bounds = Bounds::closed(0.2, 10.0, "");

/// Most ships one run may hold at once (at close packing `W L ρ_max`):
/// about 300 MB.
pub const MAX_SHIPS_PRESENT: f64 = 1e6;
/// Most ship-updates (ships present × steps) a run may take without being
/// asked to go on: about half an hour on one core.
pub const MAX_SHIP_UPDATES: f64 = 2e10;
/// Most Poisson arrivals one run may draw (its queue can hold them all).
pub const MAX_ARRIVALS: f64 = 2e6;
/// Most lanes of the `lanes` entry policy.
pub const MAX_LANES: f64 = 10_000.0;
/// Most replicates of a sweep.
pub const MAX_REPLICATES: u32 = 10_000;
/// Most tasks (grid points × replicates) of a sweep.
pub const MAX_TASKS: u64 = 1_000_000;
/// Most leader–follower pairs per length of `fairway headway`.
pub const MAX_HEADWAY_SAMPLES: usize = 1_000_000;
/// Most cases (lengths × widths) of one `fairway capacity`.
pub const MAX_CASES: usize = 100_000;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_written_plainly_unless_tiny_or_huge() {
        assert_eq!(readable(250.0), "250");
        assert_eq!(readable(0.0), "0");
        assert_eq!(readable(-0.5), "-0.5");
        assert_eq!(readable(1e-300), "1e-300");
        assert_eq!(readable(2.5e12), "2.5e12");
        assert_eq!(readable(f64::INFINITY), "inf");
        assert_eq!(readable(f64::NAN), "NaN");
    }

    #[test]
    fn ends_are_kept_or_excluded_as_declared() {
        assert!(LPP_M.contains(1.0) && LPP_M.contains(500.0));
        assert!(!LPP_M.contains(0.999) && !LPP_M.contains(500.001));
        assert!(!WIDTH_M.contains(0.0) && WIDTH_M.contains(1e-9));
        assert!(!WIDTH_M.contains(f64::NAN) && !WIDTH_M.contains(f64::INFINITY));
        assert_eq!(
            WIDTH_M.check(1e12).unwrap_err(),
            "must be above 0 and at most 100000 m, got 1e12"
        );
        assert!((10f64.powf(LAMBDA.max) - LPP_M.max).abs() < 1e-9);
    }
}
