//! Relative positions (`docs/simulator.md` §5): each follower's bow in the
//! bow frame of its nearest leader, the input to Fujii's Fig. 8 maps.

use serde::Serialize;

use crate::fleet::ship::Ship;
use crate::model::frame::Heading;

/// How far behind (in follower lengths) a leader is looked for; the paper's
/// windows were about 15–20 Lpp behind and 7–10 Lpp to each side (§1.5).
pub const WINDOW_BEHIND_LPP: f64 = 20.0;
/// How far to each side a leader is looked for, in follower lengths.
pub const WINDOW_SIDE_LPP: f64 = 10.0;

/// Most samples a run keeps (about 14 MB); sampling stops there, so memory
/// stays bounded on huge fairways. The run summary says when it stopped.
pub const MAX_SAMPLES: usize = 250_000;

/// One follower–leader sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct RelativePosition {
    /// Sample time, s.
    pub t_s: f64,
    /// Follower id.
    pub follower_id: u64,
    /// Leader id.
    pub leader_id: u64,
    /// Follower bow minus leader bow along the course, m (negative: behind).
    pub xi_m: f64,
    /// Follower bow minus leader bow across the course, m (positive: port).
    pub eta_m: f64,
    /// Follower length, m.
    pub follower_lpp_m: f64,
    /// Leader length, m.
    pub leader_lpp_m: f64,
}

/// A ship as the pairing sees it: bow position, heading and length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BowPose {
    /// Bow x, m.
    pub x_m: f64,
    /// Bow y, m.
    pub y_m: f64,
    /// Heading.
    pub heading: Heading,
    /// Length, m.
    pub lpp_m: f64,
}

/// The follower's nearest leader among `candidates`: the one whose bow
/// frame holds the follower's bow behind it (`ξ < 0`), within
/// [`WINDOW_BEHIND_LPP`] follower lengths behind and [`WINDOW_SIDE_LPP`] to
/// each side, at the least distance (the first of equals, in the order
/// given). Returns the candidate's key and `(ξ, η)`. Used by the engine's
/// samples and by observed tracks alike.
///
/// ```
/// use fairway::model::frame::Heading;
/// use fairway::sim::measure::relative::{BowPose, nearest_leader};
/// let pose = |x_m, y_m, psi: f64| BowPose { x_m, y_m, heading: Heading::from_rad(psi), lpp_m: 25.0 };
/// let follower = pose(0.0, 0.0, 0.0);
/// // A leader 100 m ahead heading +x, and one 50 m ahead heading −x (the
/// // follower is then ahead of it, not behind).
/// let found = nearest_leader(&follower, [(1, pose(100.0, 0.0, 0.0)), (2, pose(50.0, 0.0, std::f64::consts::PI))]);
/// let (key, xi, eta) = found.unwrap();
/// assert_eq!(key, 1);
/// assert_eq!((xi, eta), (-100.0, 0.0));
/// ```
pub fn nearest_leader<K>(
    follower: &BowPose,
    candidates: impl IntoIterator<Item = (K, BowPose)>,
) -> Option<(K, f64, f64)> {
    let reach_m = WINDOW_BEHIND_LPP * follower.lpp_m;
    let side_m = WINDOW_SIDE_LPP * follower.lpp_m;
    candidates
        .into_iter()
        .filter_map(|(key, leader)| {
            let (xi, eta) = leader
                .heading
                .to_bow_frame(follower.x_m - leader.x_m, follower.y_m - leader.y_m);
            let inside = xi < 0.0 && xi >= -reach_m && eta.abs() <= side_m;
            inside.then_some((xi.hypot(eta), key, xi, eta))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, key, xi, eta)| (key, xi, eta))
}

fn pose(ship: &Ship) -> BowPose {
    BowPose {
        x_m: ship.x_m,
        y_m: ship.y_m,
        heading: ship.heading(),
        lpp_m: ship.lpp_m,
    }
}

/// Samples every follower that has a leader ahead within the window, in the
/// leader's bow frame. `ships` must be sorted front to back.
pub fn sample(ships: &[Ship], t_s: f64, out: &mut Vec<RelativePosition>) {
    // Each ship's heading turned into its cosine and sine once per sample.
    let poses: Vec<BowPose> = ships.iter().map(pose).collect();
    for (i, follower) in ships.iter().enumerate() {
        if out.len() >= MAX_SAMPLES {
            return;
        }
        // Broad phase on bow x: a leader inside the window lies within its
        // diagonal, whatever the headings.
        let reach_m = WINDOW_BEHIND_LPP.hypot(WINDOW_SIDE_LPP) * follower.lpp_m;
        let candidates = ships[..i]
            .iter()
            .zip(&poses[..i])
            .rev()
            .take_while(|(l, _)| l.x_m - follower.x_m <= reach_m)
            .map(|(l, p)| (l, *p));
        if let Some((leader, xi_m, eta_m)) = nearest_leader(&poses[i], candidates) {
            out.push(RelativePosition {
                t_s,
                follower_id: follower.id,
                leader_id: leader.id,
                xi_m,
                eta_m,
                follower_lpp_m: follower.lpp_m,
                leader_lpp_m: leader.lpp_m,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_are_in_the_leaders_bow_frame_when_it_is_turned() {
        // The leader heads 90° (towards +y) with its bow at (1000, 100); the
        // follower's bow at (980, 40) is 60 m behind it along that heading
        // and 20 m to its port side (−x, for a ship heading +y): ξ = −60,
        // η = +20. In the fairway frame it would have read Δx = −20,
        // Δy = −60.
        let base = Ship {
            id: 0,
            x_m: 1000.0,
            y_m: 100.0,
            speed_mps: 4.0,
            desired_speed_mps: 4.0,
            lpp_m: 25.0,
            loa_m: 26.0,
            breadth_m: 5.0,
            r_m: 200.0,
            s_m: 100.0,
            y_min_m: 0.0,
            y_max_m: 500.0,
            bank_clearance_m: 0.0,
            merge_y_m: None,
            entered_s: 0.0,
            steering: Default::default(),
        };
        let mut leader = base;
        leader.steering.heading_rad = std::f64::consts::FRAC_PI_2;
        let follower = Ship {
            id: 1,
            x_m: 980.0,
            y_m: 40.0,
            ..base
        };
        let mut out = Vec::new();
        sample(&[leader, follower], 5.0, &mut out);
        assert_eq!(out.len(), 1);
        let p = out[0];
        assert_eq!((p.follower_id, p.leader_id), (1, 0));
        assert!((p.xi_m + 60.0).abs() < 1e-9, "{p:?}");
        assert!((p.eta_m - 20.0).abs() < 1e-9, "{p:?}");
    }
}
