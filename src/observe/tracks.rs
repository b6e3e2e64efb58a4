//! Track CSV input and pairing.
//!
//! # Format
//! A header and one row per ship and time: `t_s, ship_id, x_m, y_m,
//! heading_deg, lpp_m, speed_kn`, in a local metric frame (`x`, `y` in m;
//! heading in degrees from `+x` towards `+y`, which is the ship's port side).
//! Rows of one time share the exact same `t_s`. Extra columns are ignored.
//!
//! # Pairing
//! At each time, a follower's leader is the nearest ship (by distance
//! between bows) in whose bow frame the follower's bow lies behind
//! (`ξ < 0`) within the paper's window: up to 20 follower lengths behind and
//! 10 to each side (`docs/models.md` §1.5).

use super::{ObserveError, Pair};
use crate::model::domain;
use crate::model::frame::Heading;
use crate::sim::measure::relative::{BowPose, nearest_leader, window_diagonal_lpp};

/// One track point.
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize)]
pub struct TrackPoint {
    /// Time, s.
    pub t_s: f64,
    /// Ship id.
    pub ship_id: u64,
    /// Bow x, m.
    pub x_m: f64,
    /// Bow y, m.
    pub y_m: f64,
    /// Heading, degrees from +x towards +y.
    pub heading_deg: f64,
    /// Length, m.
    pub lpp_m: f64,
    /// Speed, kn.
    pub speed_kn: f64,
}

/// The speed of a ship in a track: stopped (0) up to the fastest ship a
/// run may have.
pub const TRACK_SPEED_KN: domain::Bounds = domain::Bounds::closed(0.0, domain::SPEED_KN.max, "kn");

/// Parses a track CSV, naming the line of the first malformed row; every
/// length lies in [`domain::LPP_M`] and every speed in [`TRACK_SPEED_KN`].
pub fn parse_tracks(source_name: &str, text: &str) -> Result<Vec<TrackPoint>, ObserveError> {
    let malformed = |line: u64, message: String| ObserveError::Malformed {
        source_name: source_name.to_string(),
        line,
        message,
    };
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| malformed(1, e.to_string()))?
        .clone();
    for column in [
        "t_s",
        "ship_id",
        "x_m",
        "y_m",
        "heading_deg",
        "lpp_m",
        "speed_kn",
    ] {
        if !header.iter().any(|h| h == column) {
            return Err(malformed(1, format!("missing column `{column}`")));
        }
    }
    let mut points = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            malformed(line, e.to_string())
        })?;
        let line = record.position().map_or(0, |p| p.line());
        let point: TrackPoint = record
            .deserialize(Some(&header))
            .map_err(|e| malformed(line, format!("{e}")))?;
        let finite = [
            point.t_s,
            point.x_m,
            point.y_m,
            point.heading_deg,
            point.speed_kn,
        ]
        .iter()
        .all(|v| v.is_finite());
        if !(finite && point.lpp_m.is_finite() && point.lpp_m > 0.0) {
            return Err(malformed(
                line,
                "every value must be finite and lpp_m > 0".into(),
            ));
        }
        domain::LPP_M
            .check(point.lpp_m)
            .map_err(|m| malformed(line, format!("lpp_m {m}")))?;
        TRACK_SPEED_KN
            .check(point.speed_kn)
            .map_err(|m| malformed(line, format!("speed_kn {m}")))?;
        points.push(point);
    }
    Ok(points)
}

/// Pairs from a run's `relative_positions.csv` (already in the leader's
/// frame), naming the line of a malformed row.
pub fn parse_relative_positions(source_name: &str, text: &str) -> Result<Vec<Pair>, ObserveError> {
    #[derive(serde::Deserialize)]
    struct Row {
        t_s: f64,
        xi_m: f64,
        eta_m: f64,
        follower_lpp_m: f64,
        leader_lpp_m: f64,
    }
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| ObserveError::Malformed {
            source_name: source_name.to_string(),
            line: 1,
            message: e.to_string(),
        })?
        .clone();
    let mut out = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| ObserveError::Malformed {
            source_name: source_name.to_string(),
            line: e.position().map_or(0, |p| p.line()),
            message: e.to_string(),
        })?;
        let row: Row = record
            .deserialize(Some(&header))
            .map_err(|e| ObserveError::Malformed {
                source_name: source_name.to_string(),
                line: record.position().map_or(0, |p| p.line()),
                message: e.to_string(),
            })?;
        out.push(Pair {
            xi_m: row.xi_m,
            eta_m: row.eta_m,
            follower_lpp_m: row.follower_lpp_m,
            leader_lpp_m: row.leader_lpp_m,
            follower_speed_kn: f64::NAN,
            leader_speed_kn: f64::NAN,
            t_s: row.t_s,
        });
    }
    Ok(out)
}

fn pose(p: &TrackPoint) -> BowPose {
    BowPose {
        x_m: p.x_m,
        y_m: p.y_m,
        heading: Heading::from_rad(p.heading_deg.to_radians()),
        lpp_m: p.lpp_m,
    }
}

/// The pair of `follower` behind `leader` at `(ξ, η)` in the leader's frame.
fn pair_of(follower: &TrackPoint, leader: &TrackPoint, xi_m: f64, eta_m: f64) -> Pair {
    Pair {
        xi_m,
        eta_m,
        follower_lpp_m: follower.lpp_m,
        leader_lpp_m: leader.lpp_m,
        follower_speed_kn: follower.speed_kn,
        leader_speed_kn: leader.speed_kn,
        t_s: follower.t_s,
    }
}

/// Every follower–leader pair in `points`: at each sample time, each ship
/// with its nearest leader ([`nearest_leader`]).
pub fn pairs(points: &[TrackPoint]) -> Vec<Pair> {
    let mut sorted: Vec<&TrackPoint> = points.iter().collect();
    sorted.sort_by(|a, b| a.t_s.total_cmp(&b.t_s).then(a.ship_id.cmp(&b.ship_id)));
    let mut out = Vec::new();
    let mut by_x: Vec<usize> = Vec::new();
    let mut near: Vec<usize> = Vec::new();
    let diagonal_lpp = window_diagonal_lpp();
    for group in sorted.chunk_by(|a, b| a.t_s == b.t_s) {
        // Broad phase on x, then y. The candidates keep the group's order,
        // so that ties go as a scan of the whole group would send them.
        let poses: Vec<BowPose> = group.iter().map(|p| pose(p)).collect();
        by_x.clear();
        by_x.extend(0..group.len());
        by_x.sort_by(|&a, &b| group[a].x_m.total_cmp(&group[b].x_m));
        let xs: Vec<f64> = by_x.iter().map(|&i| group[i].x_m).collect();
        for (f, follower) in group.iter().enumerate() {
            let reach_m = diagonal_lpp * follower.lpp_m + 1e-6;
            let from = xs.partition_point(|&x| x < follower.x_m - reach_m);
            let to = xs.partition_point(|&x| x <= follower.x_m + reach_m);
            near.clear();
            near.extend(
                by_x[from..to]
                    .iter()
                    .copied()
                    .filter(|&i| (group[i].y_m - follower.y_m).abs() <= reach_m),
            );
            near.sort_unstable();
            let candidates = near
                .iter()
                .filter(|&&i| group[i].ship_id != follower.ship_id)
                .map(|&i| (group[i], poses[i]));
            if let Some((leader, xi_m, eta_m)) = nearest_leader(&poses[f], candidates) {
                out.push(pair_of(follower, leader, xi_m, eta_m));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_written_tracks_give_known_pairs() {
        // Leader 1 at (1000, 0) heading 90° (towards +y); ship 2 at (980, −150):
        // relative (dx, dy) = (−20, −150) → ξ = −150, η = 20 in the leader's frame.
        // Ship 3 is 2000 m ahead of ship 1, beyond the 20-length (500 m) window,
        // so ship 1 has no leader, nor has ship 3: one pair in all.
        let text = "t_s,ship_id,x_m,y_m,heading_deg,lpp_m,speed_kn\n\
                    0,1,1000,0,90,25,8\n\
                    0,2,980,-150,90,25,8\n\
                    0,3,1000,2000,90,25,8\n";
        let points = parse_tracks("t.csv", text).unwrap();
        let p = pairs(&points);
        assert_eq!(p.len(), 1, "{p:?}");
        let behind_1 = p
            .iter()
            .find(|q| (q.xi_m + 150.0).abs() < 1e-9)
            .expect("2 behind 1");
        assert!((behind_1.eta_m - 20.0).abs() < 1e-9);
    }

    /// Every follower against every ship of its time: what [`pairs`] must
    /// find through its broad phase.
    fn pairs_by_scan(points: &[TrackPoint]) -> Vec<Pair> {
        let mut sorted: Vec<&TrackPoint> = points.iter().collect();
        sorted.sort_by(|a, b| a.t_s.total_cmp(&b.t_s).then(a.ship_id.cmp(&b.ship_id)));
        let mut out = Vec::new();
        for group in sorted.chunk_by(|a, b| a.t_s == b.t_s) {
            for follower in group {
                let candidates = group
                    .iter()
                    .filter(|l| l.ship_id != follower.ship_id)
                    .map(|l| (*l, pose(l)));
                if let Some((leader, xi_m, eta_m)) = nearest_leader(&pose(follower), candidates) {
                    out.push(pair_of(follower, leader, xi_m, eta_m));
                }
            }
        }
        out
    }

    #[test]
    fn the_broad_phase_finds_the_pairs_a_scan_of_every_ship_finds() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut points = Vec::new();
        for t in 0..20 {
            for id in 0..150u64 {
                points.push(TrackPoint {
                    t_s: f64::from(t) * 30.0,
                    ship_id: id,
                    x_m: rng.random_range(0.0..3000.0),
                    y_m: rng.random_range(0.0..1500.0),
                    heading_deg: rng.random_range(-20.0..20.0),
                    // Some on a lattice of 10 m, so that ties in distance occur.
                    lpp_m: if id % 3 == 0 {
                        25.0
                    } else {
                        rng.random_range(10.0..80.0)
                    },
                    speed_kn: 8.0,
                });
                if id % 5 == 0 {
                    let p = points.last_mut().unwrap();
                    p.x_m = (p.x_m / 10.0).round() * 10.0;
                    p.y_m = (p.y_m / 10.0).round() * 10.0;
                    p.heading_deg = 0.0;
                }
            }
        }
        let fast = pairs(&points);
        assert!(fast.len() > 1000, "{}", fast.len());
        assert_eq!(fast, pairs_by_scan(&points));
    }

    #[test]
    fn malformed_rows_are_named_by_line() {
        let text =
            "t_s,ship_id,x_m,y_m,heading_deg,lpp_m,speed_kn\n0,1,0,0,0,25,8\n0,2,abc,0,0,25,8\n";
        let e = parse_tracks("t.csv", text).unwrap_err();
        assert!(e.to_string().starts_with("t.csv:3:"), "{e}");
        let e = parse_tracks("t.csv", "t_s,ship_id\n0,1\n").unwrap_err();
        assert!(e.to_string().contains("missing column `x_m`"), "{e}");
        let e = parse_tracks(
            "t.csv",
            "t_s,ship_id,x_m,y_m,heading_deg,lpp_m,speed_kn\n0,1,0,0,0,-25,8\n",
        )
        .unwrap_err();
        assert!(e.to_string().starts_with("t.csv:2:"), "{e}");
    }

    #[test]
    fn impossible_speeds_and_lengths_are_refused_by_line() {
        let row = |lpp: &str, speed: &str| {
            format!(
                "t_s,ship_id,x_m,y_m,heading_deg,lpp_m,speed_kn\n0,1,0,0,0,25,8\n1,1,4,0,0,{lpp},{speed}\n"
            )
        };
        for (lpp, speed, needle) in [
            ("25", "-5", "speed_kn must be from 0 to 60 kn, got -5"),
            ("25", "1e6", "speed_kn must be from 0 to 60 kn, got 1e6"),
            ("1e6", "8", "lpp_m must be from 1 to 500 m, got 1e6"),
            ("0.5", "8", "lpp_m must be from 1 to 500 m, got 0.5"),
        ] {
            let e = parse_tracks("t.csv", &row(lpp, speed))
                .unwrap_err()
                .to_string();
            assert!(e.starts_with("t.csv:3:") && e.contains(needle), "{e}");
        }
        // A stopped ship and the fastest allowed are tracks like any other.
        assert_eq!(parse_tracks("t.csv", &row("500", "0")).unwrap().len(), 2);
        assert_eq!(parse_tracks("t.csv", &row("1", "60")).unwrap().len(), 2);
    }
}
