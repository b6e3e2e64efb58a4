//! The banks as `parry2d` polylines (`docs/simulator.md` §7): the two
//! offset curves at ± half the local width, sampled finely enough that a
//! chord leaves the exact curve by at most [`CHORD_ERROR_M`]. parry keeps a
//! bounding-volume tree over the segments, so a distance query costs a
//! logarithm of their number. The engine's fast path checks a ship's offset
//! against the width in curvilinear coordinates; these polylines are the
//! plane reference it is tested against, and what the snapshot draws.

use super::centreline::Centreline;
use super::width::WidthProfile;
use parry2d::math::{Pose, Vector};
use parry2d::query::PointQuery;
use parry2d::shape::Polyline;

/// Largest distance between a bank polyline and the exact offset curve, m.
pub const CHORD_ERROR_M: f64 = 0.01;

/// The two banks.
#[derive(Clone)]
pub struct Banks {
    /// Plane origin of the f32 polylines (the centreline's start).
    origin: [f64; 2],
    /// Port bank (offset +w/2), plane coordinates.
    pub port_m: Vec<[f64; 2]>,
    /// Starboard bank (offset −w/2), plane coordinates.
    pub starboard_m: Vec<[f64; 2]>,
    port: Polyline,
    starboard: Polyline,
}

impl std::fmt::Debug for Banks {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Banks")
            .field("points", &self.port_m.len())
            .finish()
    }
}

impl Banks {
    /// The banks of a fairway with this centreline and width.
    pub fn new(centreline: &Centreline, width: &WidthProfile) -> Self {
        // Chord error of a step `ds` on radius ρ: ds²/(8ρ). The outer bank
        // of a bend has the largest radius, and a step on the centreline
        // stretches by ρ/R there.
        let step_m = match centreline.bend_radius_m() {
            Some(r_m) => {
                let outer_m = r_m + 0.5 * width.max_m();
                (8.0 * outer_m * CHORD_ERROR_M).sqrt() * r_m / outer_m
            }
            None => centreline.length_m(),
        };
        let mut chainages = centreline.sample(step_m);
        chainages.extend(width.points().iter().map(|p| p[0]));
        chainages.sort_by(f64::total_cmp);
        chainages.dedup();
        let origin = centreline.to_plane(0.0, 0.0);
        let side = |sign: f64| -> Vec<[f64; 2]> {
            chainages
                .iter()
                .map(|&s| centreline.to_plane(s, sign * 0.5 * width.at_m(s)))
                .collect()
        };
        let (port_m, starboard_m) = (side(1.0), side(-1.0));
        let polyline = |points: &[[f64; 2]]| {
            Polyline::new(
                points
                    .iter()
                    .map(|p| Vector::new((p[0] - origin[0]) as f32, (p[1] - origin[1]) as f32))
                    .collect(),
                None,
            )
        };
        Self {
            origin,
            port: polyline(&port_m),
            starboard: polyline(&starboard_m),
            port_m,
            starboard_m,
        }
    }

    /// The least distance from the plane point `p` to either bank, m (f32
    /// precision about the origin: a millimetre at 10 km).
    pub fn distance_m(&self, p: [f64; 2]) -> f64 {
        let q = Vector::new(
            (p[0] - self.origin[0]) as f32,
            (p[1] - self.origin[1]) as f32,
        );
        let id = Pose::identity();
        let port = self.port.distance_to_point(&id, q, false);
        let starboard = self.starboard.distance_to_point(&id, q, false);
        f64::from(port.min(starboard))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_in_a_bend_is_its_offset_from_the_nearer_bank() {
        // R = 1000 m, 400 m wide: the banks are circles of 800 and 1200 m.
        let c =
            Centreline::new(&[[0.0, 0.0], [3000.0, 0.0], [3000.0, 3000.0]], Some(1000.0)).unwrap();
        let w = WidthProfile::constant(400.0);
        let banks = Banks::new(&c, &w);
        let corner = c.corners()[0];
        let mid = 0.5 * (corner.start_m + corner.end_m);
        for n in [-150.0, -30.0, 0.0, 60.0, 190.0] {
            let d = banks.distance_m(c.to_plane(mid, n));
            let exact = 200.0 - f64::abs(n);
            assert!(
                (d - exact).abs() < CHORD_ERROR_M + 2e-3,
                "n {n}: {d} vs {exact}"
            );
        }
        // The bank points lie at ± w/2 from the centreline.
        let p = banks.port_m[banks.port_m.len() / 2];
        assert!((((p[0] - 2000.0).powi(2) + (p[1] - 1000.0).powi(2)).sqrt() - 800.0).abs() < 1e-9);
    }
}
