//! A gate line: bow crossings, with times interpolated within the step.

use serde::Serialize;

use crate::model::stats::{mean, sample_sd};
use crate::model::units::SECONDS_PER_HOUR;

/// One bow crossing a gate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct Crossing {
    /// Crossing time, s, interpolated within the step.
    pub t_s: f64,
    /// The ship.
    pub ship_id: u64,
    /// Lateral position, m.
    pub y_m: f64,
    /// Ship length, m.
    pub lpp_m: f64,
    /// Speed over the step, kn.
    pub speed_kn: f64,
}

/// When a bow moving from `x0_m` at `t0_s` to `x1_m` one step `dt_s` later
/// crosses `gate_x_m`, if it does (`x0 < gate ≤ x1`).
///
/// ```
/// use fairway::sim::measure::gate::crossing_time_s;
/// assert_eq!(crossing_time_s(90.0, 110.0, 100.0, 10.0, 2.0), Some(11.0));
/// assert_eq!(crossing_time_s(100.0, 110.0, 100.0, 10.0, 2.0), None);
/// ```
pub fn crossing_time_s(x0_m: f64, x1_m: f64, gate_x_m: f64, t0_s: f64, dt_s: f64) -> Option<f64> {
    (x0_m < gate_x_m && gate_x_m <= x1_m).then(|| t0_s + dt_s * (gate_x_m - x0_m) / (x1_m - x0_m))
}

/// Flow and headways at a gate over a window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GateFlow {
    /// Crossings inside the window.
    pub crossings: u64,
    /// Crossings per hour of window.
    pub flow_ships_per_h: f64,
    /// Mean time headway between successive crossings, s (NaN if < 2).
    pub headway_mean_s: f64,
    /// Coefficient of variation of the time headways (NaN if < 3).
    pub headway_cv: f64,
}

/// Flow over `[start_s, end_s]` from crossings sorted by time.
pub fn gate_flow(crossings: &[Crossing], start_s: f64, end_s: f64) -> GateFlow {
    let times: Vec<f64> = crossings
        .iter()
        .map(|c| c.t_s)
        .filter(|t| (start_s..=end_s).contains(t))
        .collect();
    let gaps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let mean_s = mean(&gaps);
    GateFlow {
        crossings: times.len() as u64,
        flow_ships_per_h: times.len() as f64 * SECONDS_PER_HOUR / (end_s - start_s),
        headway_mean_s: mean_s,
        headway_cv: sample_sd(&gaps, mean_s) / mean_s,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flow_counts_the_window_only() {
        let c = |t_s| Crossing {
            t_s,
            ship_id: 0,
            y_m: 0.0,
            lpp_m: 25.0,
            speed_kn: 8.0,
        };
        let crossings: Vec<Crossing> = [10.0, 100.0, 200.0, 300.0, 3700.0].map(c).to_vec();
        // Window [50, 3650]: 3 crossings in an hour, headways 100 s exactly.
        let flow = gate_flow(&crossings, 50.0, 3650.0);
        assert_eq!(flow.crossings, 3);
        assert!((flow.flow_ships_per_h - 3.0).abs() < 1e-12);
        assert!((flow.headway_mean_s - 100.0).abs() < 1e-12);
        assert_eq!(flow.headway_cv, 0.0);
    }
}
