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

/// The window's diagonal in follower lengths, widened past rounding: a
/// leader inside the window lies within this many follower lengths of its
/// bow, along and across, whatever the headings (the broad phases of the
/// engine's samples and of observed tracks).
pub fn window_diagonal_lpp() -> f64 {
    WINDOW_BEHIND_LPP.hypot(WINDOW_SIDE_LPP) * (1.0 + 1e-9)
}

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

impl RelativePosition {
    /// The sample at `t_s` of `follower` at `(ξ, η)` in `leader`'s frame.
    fn of(t_s: f64, follower: &Ship, leader: &Ship, (xi_m, eta_m): (f64, f64)) -> Self {
        Self {
            t_s,
            follower_id: follower.id,
            leader_id: leader.id,
            xi_m,
            eta_m,
            follower_lpp_m: follower.lpp_m,
            leader_lpp_m: leader.lpp_m,
        }
    }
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
///
/// A leader inside the window lies within its diagonal of the follower's
/// bow, whatever the headings, so within that much along and across. The
/// ships are put in strips across of the fleet's largest diagonal, each in
/// front-to-back order, and a follower's candidates are the ships ahead of
/// it in order, within its diagonal along, in its own strip and the two
/// beside it: the cost per ship does not grow with the width. They are
/// offered in the order of a scan of all the ships ahead (nearest in the
/// order first), so that of two leaders at the same distance the same one
/// is taken.
pub fn sample(ships: &[Ship], t_s: f64, out: &mut Vec<RelativePosition>) {
    // Each ship's heading turned into its cosine and sine once per sample.
    let poses: Vec<BowPose> = ships.iter().map(pose).collect();
    let diagonal_lpp = WINDOW_BEHIND_LPP.hypot(WINDOW_SIDE_LPP);
    let largest_lpp_m = ships.iter().map(|s| s.lpp_m).fold(0.0, f64::max);
    let strip_m = window_diagonal_lpp() * largest_lpp_m;
    let y0_m = ships.iter().map(|s| s.y_m).fold(f64::INFINITY, f64::min);
    // Each ship's strip (`as usize` saturates: a NaN would put a ship in
    // strip 0, which is only slower).
    let strip_of: Vec<usize> = ships
        .iter()
        .map(|s| ((s.y_m - y0_m) / strip_m) as usize)
        .collect();
    let strips_n = strip_of.iter().max().map_or(0, |&k| k + 1);
    let mut strips: Vec<Vec<usize>> = vec![Vec::new(); strips_n];
    for (i, &k) in strip_of.iter().enumerate() {
        strips[k].push(i);
    }
    let mut candidates: Vec<usize> = Vec::new();
    for (i, follower) in ships.iter().enumerate() {
        if out.len() >= MAX_SAMPLES {
            return;
        }
        let reach_m = diagonal_lpp * follower.lpp_m;
        let own = strip_of[i];
        candidates.clear();
        for strip in &strips[own.saturating_sub(1)..(own + 2).min(strips_n)] {
            // The ships before this one in the order, nearest first.
            let ahead = &strip[..strip.partition_point(|&j| j < i)];
            candidates.extend(
                ahead
                    .iter()
                    .rev()
                    .take_while(|&&j| ships[j].x_m - follower.x_m <= reach_m),
            );
        }
        candidates.sort_unstable_by(|a, b| b.cmp(a));
        let offered = candidates.iter().map(|&j| (&ships[j], poses[j]));
        if let Some((leader, xi_m, eta_m)) = nearest_leader(&poses[i], offered) {
            out.push(RelativePosition::of(t_s, follower, leader, (xi_m, eta_m)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_diagonal_is_twenty_by_ten_lengths() {
        // √(20² + 10²) = 22.360680 follower lengths, widened by 1e-9.
        let d = window_diagonal_lpp();
        assert!((d - 22.360_679_775).abs() < 1e-7, "{d}");
        assert!(d > 20.0_f64.hypot(10.0));
    }
    use proptest::prelude::*;

    /// A 25 m ship with its bow at `(x_m, y_m)`.
    fn ship_at(id: u64, x_m: f64, y_m: f64) -> Ship {
        Ship {
            id,
            x_m,
            y_m,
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
        }
    }

    /// The samples by a scan of every ship ahead: the oracle of the strips.
    fn sample_by_scan(ships: &[Ship], t_s: f64) -> Vec<RelativePosition> {
        let poses: Vec<BowPose> = ships.iter().map(pose).collect();
        let mut out = Vec::new();
        for (i, follower) in ships.iter().enumerate() {
            let reach_m = WINDOW_BEHIND_LPP.hypot(WINDOW_SIDE_LPP) * follower.lpp_m;
            let candidates = ships[..i]
                .iter()
                .zip(&poses[..i])
                .rev()
                .take_while(|(l, _)| l.x_m - follower.x_m <= reach_m)
                .map(|(l, p)| (l, *p));
            if let Some((leader, xi_m, eta_m)) = nearest_leader(&poses[i], candidates) {
                out.push(RelativePosition::of(t_s, follower, leader, (xi_m, eta_m)));
            }
        }
        out
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]
        /// On fairways up to 20 km wide, with mixed lengths, headings and
        /// ships on a lattice (leaders at equal distances), the strips
        /// give the scan's samples exactly, and as many.
        #[test]
        fn strips_across_sample_as_a_scan_of_every_ship_ahead(
            ships in prop::collection::vec(
                (0u32..400, 0u32..400, prop::sample::select(vec![12.5, 25.0, 100.0]),
                 prop::sample::select(vec![0.0, 0.0, 0.3, -1.2, 3.0])),
                1..120,
            ),
            pitch_m in prop::sample::select(vec![5.0, 50.0]),
        ) {
            let mut ships: Vec<Ship> = ships
                .into_iter()
                .enumerate()
                .map(|(k, (i, j, lpp_m, heading_rad))| {
                    let mut ship = ship_at(k as u64, f64::from(i) * pitch_m, f64::from(j) * pitch_m);
                    ship.lpp_m = lpp_m;
                    ship.steering.heading_rad = heading_rad;
                    ship
                })
                .collect();
            ships.sort_by(|a, b| b.x_m.total_cmp(&a.x_m));
            let mut out = Vec::new();
            sample(&ships, 7.0, &mut out);
            let oracle = sample_by_scan(&ships, 7.0);
            prop_assert_eq!(out, oracle);
        }
    }

    #[test]
    fn on_a_wide_lattice_each_follower_takes_the_scans_leader() {
        // 40 rows 100 m apart (4 km, seven strips of 559 m) by 30 ships
        // 200 m apart, odd rows staggered by 100 m: a follower has two
        // leaders at the same distance, ahead and to either side, and
        // takes the one nearer in the order, as the scan does.
        let mut ships: Vec<Ship> = (0..40)
            .flat_map(|row| {
                (0..30).map(move |k| {
                    let stagger_m = if row % 2 == 1 { 100.0 } else { 0.0 };
                    ship_at(
                        row * 30 + k,
                        f64::from(k as u32) * 200.0 + stagger_m,
                        f64::from(row as u32) * 100.0,
                    )
                })
            })
            .collect();
        ships.sort_by(|a, b| b.x_m.total_cmp(&a.x_m));
        let mut out = Vec::new();
        sample(&ships, 1.0, &mut out);
        assert_eq!(out, sample_by_scan(&ships, 1.0));
        // Every ship but the front ones has a leader, most of them one of
        // the two diagonally ahead, √(100² + 100²) = 141 m off, nearer than
        // the one 200 m ahead in its row.
        assert!(out.len() >= 40 * 29, "{}", out.len());
        let diagonal = out.iter().filter(|p| p.eta_m != 0.0).count();
        assert!(diagonal > 1000, "{diagonal}");
    }

    #[test]
    fn samples_are_in_the_leaders_bow_frame_when_it_is_turned() {
        // The leader heads 90° (towards +y) with its bow at (1000, 100); the
        // follower's bow at (980, 40) is 60 m behind it along that heading
        // and 20 m to its port side (−x, for a ship heading +y): ξ = −60,
        // η = +20. In the fairway frame it would have read Δx = −20,
        // Δy = −60.
        let base = ship_at(0, 1000.0, 100.0);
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
