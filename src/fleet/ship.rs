//! A ship as the engine holds it: SI units, static particulars and its
//! current state (`docs/simulator.md` §1).

use crate::blocking::rule::PlacedArea;

/// One ship in the fairway (or waiting at the entrance).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Ship {
    /// Unique id, in order of creation.
    pub id: u64,
    /// Bow position along the fairway, m (0 = entrance).
    pub x_m: f64,
    /// Bow position across the fairway, m (0 = one bank, `W` = the other).
    pub y_m: f64,
    /// Current speed, m/s.
    pub speed_mps: f64,
    /// Desired speed `V0`, m/s.
    pub desired_speed_mps: f64,
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Length overall, m.
    pub loa_m: f64,
    /// Breadth, m.
    pub breadth_m: f64,
    /// Blocking-area semi-axis along the course, m.
    pub r_m: f64,
    /// Blocking-area semi-axis across the course, m.
    pub s_m: f64,
    /// Lowest bow position across the fairway that the bank clearance (and
    /// the hull) allow, m.
    pub y_min_m: f64,
    /// Highest such position, m.
    pub y_max_m: f64,
    /// The bow's clearance from each bank (with at least half the breadth),
    /// m: what the band keeps on a fairway that narrows or bends.
    pub bank_clearance_m: f64,
    /// Where a ship whose `y` lies outside the band ahead (a narrowing, or
    /// the inner side of a bend) is heading to merge: the nearest `y` of
    /// that band. Ships behind keep out of its area at every `y` on its way
    /// there, so that the merge finds room (`docs/simulator.md` §7.4).
    /// `None` otherwise.
    pub merge_y_m: Option<f64>,
    /// When the bow crossed the entrance line, s.
    pub entered_s: f64,
    /// Steering state (used by the Nomoto dynamics; zero otherwise).
    pub steering: Steering,
}

/// A ship's heading, yaw and rudder, and its manoeuvring constants.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Steering {
    /// Heading off the fairway axis, rad (positive towards +y).
    pub heading_rad: f64,
    /// Yaw rate, rad/s.
    pub yaw_rate_per_s: f64,
    /// Rudder angle, rad.
    pub rudder_rad: f64,
    /// K–T gain `K`, 1/s.
    pub k_per_s: f64,
    /// K–T lag `T`, s.
    pub t_s: f64,
    /// Largest deceleration (and acceleration), `V0² / (2 D_stop)`, m/s².
    pub decel_mps2: f64,
    /// Lowest `y` the bow reaches on the ship's escape (rudder to bring the
    /// heading back to 0, braking), relative to its `y` now, m (≤ 0).
    pub escape_lo_m: f64,
    /// Highest such `y`, relative to its `y` now, m (≥ 0).
    pub escape_hi_m: f64,
    /// Largest `|heading|` on the escape, now included, rad.
    pub escape_heading_rad: f64,
}

impl Ship {
    /// The ship's blocking area at its bow.
    pub fn area(&self) -> PlacedArea {
        PlacedArea {
            x_m: self.x_m,
            y_m: self.y_m,
            r_m: self.r_m,
            s_m: self.s_m,
        }
    }

    /// The ship's heading, for its bow frame.
    pub fn heading(&self) -> crate::model::frame::Heading {
        crate::model::frame::Heading::from_rad(self.steering.heading_rad)
    }

    /// `y` clamped into the ship's allowed band.
    pub fn clamp_y_m(&self, y_m: f64) -> f64 {
        y_m.clamp(self.y_min_m, self.y_max_m)
    }
}

#[cfg(test)]
impl Ship {
    /// A 25 m ship for the engine's unit tests: bow at `(x_m, 100 m)`, area
    /// 200 × 100 m, band 50–150 m, `K` 0.1 /s, `T` 10 s, braking 0.5 m/s².
    pub(crate) fn for_tests(id: u64, x_m: f64, speed_mps: f64) -> Ship {
        Ship {
            id,
            x_m,
            y_m: 100.0,
            speed_mps,
            desired_speed_mps: 5.0,
            lpp_m: 25.0,
            loa_m: 26.0,
            breadth_m: 5.0,
            r_m: 200.0,
            s_m: 100.0,
            y_min_m: 50.0,
            y_max_m: 150.0,
            bank_clearance_m: 0.0,
            merge_y_m: None,
            entered_s: 0.0,
            steering: Steering {
                k_per_s: 0.1,
                t_s: 10.0,
                decel_mps2: 0.5,
                ..Steering::default()
            },
        }
    }
}
