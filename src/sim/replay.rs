//! Samples of a run for its replay (`fairway run --replay`): every ship's
//! place in the plane, heading and speed, every `interval_s`.

use crate::fleet::ship::Ship;
use crate::geometry::waterway::Waterway;
use crate::model::units::mps_to_kn;

/// [`ReplayShip::direction`] of a crossing ferry.
pub const FERRY: u8 = 2;

/// One ship at one sample time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReplayShip {
    /// 0 for `down` (a one-way fairway's direction), 1 for `up`,
    /// [`FERRY`] for a crossing ferry.
    pub direction: u8,
    /// The ship's id (per direction).
    pub id: u64,
    /// Bow in the plane, m.
    pub xy_m: [f64; 2],
    /// Heading in the plane, rad (counter-clockwise from `+x`).
    pub heading_rad: f64,
    /// Speed, kn.
    pub speed_kn: f64,
    /// `Lpp`, m.
    pub lpp_m: f64,
    /// LOA, m.
    pub loa_m: f64,
    /// Breadth, m.
    pub breadth_m: f64,
    /// Blocking-area semi-axes, m.
    pub r_m: f64,
    /// Across.
    pub s_m: f64,
}

/// One sample time.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayFrame {
    /// Run time, s.
    pub t_s: f64,
    /// Every ship present, both directions.
    pub ships: Vec<ReplayShip>,
}

impl ReplayShip {
    /// `ship` of `direction` on `waterway` (its own direction's).
    pub fn of(ship: &Ship, direction: u8, waterway: &Waterway) -> Self {
        let (xy_m, tangent) = waterway.plane(ship.x_m, ship.y_m);
        Self {
            direction,
            id: ship.id,
            xy_m,
            heading_rad: tangent.sin.atan2(tangent.cos) + ship.steering.heading_rad,
            speed_kn: mps_to_kn(ship.speed_mps),
            lpp_m: ship.lpp_m,
            loa_m: ship.loa_m,
            breadth_m: ship.breadth_m,
            r_m: ship.r_m,
            s_m: ship.s_m,
        }
    }
}
