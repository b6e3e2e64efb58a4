//! The analytic blocking test for aligned areas (heading 0, `docs/simulator.md`
//! §2).
//!
//! Ship `j`'s area, in its bow frame (`ξ` ahead, `η` to port), is
//! `{ ξ ≤ 0, (ξ/r_j)² + (η/s_j)² < 1 }`. On a straight fairway every ship
//! heads along `+x`, so the frame is a translation and the test is a few
//! multiplications: this is the fast path that `docs/simulator.md` allows, and
//! `tests/it/blocking_vs_parry.rs` checks it against the parry query.

use crate::model::frame::Heading;

/// Along-track gap (m) kept inside every bound: behind the edge of an area,
/// and behind the bow of a ship that may not be drawn level with (the area
/// includes the line `ξ = 0`). A bow placed exactly on a boundary could fall
/// inside by rounding; this margin keeps it out.
pub const BOUNDARY_MARGIN_M: f64 = 1e-6;

/// The blocking area of a ship crossing the fairway (a ferry,
/// `docs/simulator.md` §7.9), its bow at `(x_m, y_m)` and heading across:
/// `{ behind the bow along its course, (Δy/r)² + (Δx/s)² < 1 }`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrosswiseArea {
    /// Bow position along the fairway, m.
    pub x_m: f64,
    /// Bow position across the fairway, m.
    pub y_m: f64,
    /// Semi-axis along its course (across the fairway), m.
    pub r_m: f64,
    /// Semi-axis across its course (along the fairway), m.
    pub s_m: f64,
    /// Whether it heads towards `+y`.
    pub towards_plus_y: bool,
}

impl CrosswiseArea {
    /// Whether `(x_m, y_m)` lies inside this area.
    ///
    /// ```
    /// use fairway::blocking::rule::CrosswiseArea;
    /// let a = CrosswiseArea { x_m: 0.0, y_m: 100.0, r_m: 50.0, s_m: 20.0, towards_plus_y: true };
    /// assert!(a.contains(10.0, 80.0));   // (−20/50)² + (10/20)² = 0.41
    /// assert!(!a.contains(10.0, 101.0)); // ahead of the bow
    /// assert!(!a.contains(18.0, 70.0));  // (−30/50)² + (18/20)² = 1.17
    /// assert!(!a.contains(0.0, 50.0));   // on the edge: (−50/50)² = 1
    /// // Heading −y, at x = 100: behind its bow is +y.
    /// let b = CrosswiseArea { x_m: 100.0, towards_plus_y: false, ..a };
    /// assert!(b.contains(110.0, 120.0) && !b.contains(110.0, 80.0));
    /// ```
    pub fn contains(&self, x_m: f64, y_m: f64) -> bool {
        let eta = y_m - self.y_m;
        let behind = if self.towards_plus_y {
            eta <= 0.0
        } else {
            eta >= 0.0
        };
        behind && (eta / self.r_m).powi(2) + ((x_m - self.x_m) / self.s_m).powi(2) < 1.0
    }

    /// Whether some point of the box `x ∈ [x_lo_m, x_hi_m]`,
    /// `y ∈ [y_lo_m, y_hi_m]` lies inside this area: its point nearest the
    /// bow, on the side behind it, does. For a box of one point it is
    /// [`CrosswiseArea::contains`].
    ///
    /// ```
    /// use fairway::blocking::rule::CrosswiseArea;
    /// let a = CrosswiseArea { x_m: 0.0, y_m: 100.0, r_m: 50.0, s_m: 20.0, towards_plus_y: true };
    /// // Reaches from 30 to 10 m before x = 0 at y = 70: (−30/50)² + (−10/20)² = 0.61.
    /// assert!(a.meets_box(-30.0, -10.0, 60.0, 70.0));
    /// // All of it ahead of the bow, or too far along the fairway.
    /// assert!(!a.meets_box(-10.0, 10.0, 101.0, 140.0));
    /// assert!(!a.meets_box(-60.0, -21.0, 90.0, 110.0));
    /// // Too far across (60 m behind the bow), a box of one point inside,
    /// // and one on the edge.
    /// assert!(!a.meets_box(-5.0, 5.0, 0.0, 40.0));
    /// assert!(a.meets_box(10.0, 10.0, 80.0, 80.0));
    /// assert!(!a.meets_box(0.0, 0.0, 50.0, 50.0));
    /// // Off the origin along the fairway.
    /// let b = CrosswiseArea { x_m: 100.0, ..a };
    /// assert!(b.meets_box(105.0, 115.0, 85.0, 95.0) && !b.meets_box(-15.0, -5.0, 85.0, 95.0));
    /// ```
    pub fn meets_box(&self, x_lo_m: f64, x_hi_m: f64, y_lo_m: f64, y_hi_m: f64) -> bool {
        let (y_lo_m, y_hi_m) = if self.towards_plus_y {
            (y_lo_m, y_hi_m.min(self.y_m))
        } else {
            (y_lo_m.max(self.y_m), y_hi_m)
        };
        if y_lo_m > y_hi_m {
            return false;
        }
        let eta = self.y_m.clamp(y_lo_m, y_hi_m) - self.y_m;
        let x_m = self.x_m.clamp(x_lo_m, x_hi_m);
        (eta / self.r_m).powi(2) + ((x_m - self.x_m) / self.s_m).powi(2) < 1.0
    }

    /// The largest chainage a bow at `y_m`, now at `x_bow_m` and sailing
    /// along `+x` with an area of half-width `own_s_m`, may reach keeping
    /// the rule with this area's ship:
    ///
    /// - out of this area: [`BOUNDARY_MARGIN_M`] short of its edge at `y_m`,
    ///   `s √(1 − (Δy/r)²)` before its centre line, where `y_m` meets it;
    /// - not past the crossing ship's bow where its own area would take it
    ///   in (`|Δy| < own s`): the margin short of the bow's chainage.
    ///
    /// `f64::INFINITY` where neither binds (the bow is past both). A bow
    /// inside the area is held where it is or behind (it may not move
    /// further in).
    ///
    /// ```
    /// use fairway::blocking::rule::{BOUNDARY_MARGIN_M, CrosswiseArea};
    /// let a = CrosswiseArea { x_m: 500.0, y_m: 100.0, r_m: 50.0, s_m: 20.0, towards_plus_y: false };
    /// // 30 m behind the bow across: the edge 20 √(1 − 0.36) = 16 m before x = 500.
    /// let b = a.max_bow_x_m(400.0, 130.0, 10.0);
    /// assert!((b - (484.0 - BOUNDARY_MARGIN_M)).abs() < 1e-9);
    /// // Ahead of its bow, 10 m across: it may not draw past the bow with an
    /// // area 12 m wide, but may with one 8 m wide.
    /// assert_eq!(a.max_bow_x_m(400.0, 90.0, 12.0), 500.0 - BOUNDARY_MARGIN_M);
    /// assert_eq!(a.max_bow_x_m(400.0, 90.0, 8.0), f64::INFINITY);
    /// assert_eq!(a.max_bow_x_m(400.0, 90.0, 10.0), f64::INFINITY); // |Δy| = s: clear
    /// // Past it along the fairway: free; inside it: held behind its edge.
    /// assert_eq!(a.max_bow_x_m(517.0, 130.0, 10.0), f64::INFINITY);
    /// assert!((a.max_bow_x_m(490.0, 130.0, 1.0) - (484.0 - BOUNDARY_MARGIN_M)).abs() < 1e-9);
    /// // Heading +y, its area is below its bow.
    /// let up = CrosswiseArea { towards_plus_y: true, ..a };
    /// assert!((up.max_bow_x_m(400.0, 70.0, 1.0) - (484.0 - BOUNDARY_MARGIN_M)).abs() < 1e-9);
    /// assert_eq!(up.max_bow_x_m(400.0, 130.0, 1.0), f64::INFINITY);
    /// ```
    pub fn max_bow_x_m(&self, x_bow_m: f64, y_m: f64, own_s_m: f64) -> f64 {
        let eta = y_m - self.y_m;
        let mut bound_m = f64::INFINITY;
        if eta.abs() < own_s_m && x_bow_m <= self.x_m {
            bound_m = self.x_m - BOUNDARY_MARGIN_M;
        }
        let behind = if self.towards_plus_y {
            eta <= 0.0
        } else {
            eta >= 0.0
        };
        if !behind || eta.abs() >= self.r_m {
            return bound_m;
        }
        let half_chord_m = self.s_m * (1.0 - (eta / self.r_m).powi(2)).sqrt();
        if x_bow_m >= self.x_m + half_chord_m {
            return bound_m;
        }
        bound_m.min(self.x_m - half_chord_m - BOUNDARY_MARGIN_M)
    }
}

/// A ship's blocking area placed at its bow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedArea {
    /// Bow position along the fairway, m.
    pub x_m: f64,
    /// Bow position across the fairway, m.
    pub y_m: f64,
    /// Semi-axis along the course, m.
    pub r_m: f64,
    /// Semi-axis across the course, m.
    pub s_m: f64,
}

impl PlacedArea {
    /// Whether the point `(x_m, y_m)` lies inside this area.
    ///
    /// ```
    /// use fairway::blocking::rule::PlacedArea;
    /// let area = PlacedArea { x_m: 100.0, y_m: 0.0, r_m: 50.0, s_m: 20.0 };
    /// assert!(area.contains(70.0, 5.0));   // (−30/50)² + (5/20)² = 0.4225 < 1
    /// assert!(!area.contains(60.0, 15.0)); // (−40/50)² + (15/20)² = 1.2025
    /// assert!(!area.contains(101.0, 0.0)); // ahead of the bow
    /// ```
    pub fn contains(&self, x_m: f64, y_m: f64) -> bool {
        // Ahead of the bow, by comparing the positions themselves (as
        // `ξ > 0` is, exactly): where the caller has already compared them,
        // as the audit has, the compiler drops this test.
        if x_m > self.x_m {
            return false;
        }
        let xi = x_m - self.x_m;
        let eta = y_m - self.y_m;
        // A point at least a semi-axis off is outside, and needs no
        // division: |ξ| ≥ r gives |ξ|/r ≥ 1 exactly (division rounds
        // monotonically and r/r = 1), so the sum below would be ≥ 1 too.
        if -xi >= self.r_m || eta.abs() >= self.s_m {
            return false;
        }
        (xi / self.r_m).powi(2) + (eta / self.s_m).powi(2) < 1.0
    }

    /// Whether `(x_m, y_m)` lies inside this area turned by its ship's
    /// `heading` (the bow frame of [`crate::model::frame`]). Heading 0 is
    /// [`PlacedArea::contains`].
    ///
    /// ```
    /// use fairway::blocking::rule::PlacedArea;
    /// use fairway::model::frame::Heading;
    /// let area = PlacedArea { x_m: 0.0, y_m: 0.0, r_m: 100.0, s_m: 10.0 };
    /// // Heading 90°: the area now lies along −y.
    /// let north = Heading { cos: 0.0, sin: 1.0 };
    /// assert!(area.contains_turned(0.0, -50.0, north));
    /// assert!(!area.contains_turned(-50.0, 0.0, north));
    /// ```
    pub fn contains_turned(&self, x_m: f64, y_m: f64, heading: Heading) -> bool {
        let (xi, eta) = heading.to_bow_frame(x_m - self.x_m, y_m - self.y_m);
        xi <= 0.0 && (xi / self.r_m).powi(2) + (eta / self.s_m).powi(2) < 1.0
    }

    /// Depth of the area behind the bow at lateral offset `eta_m`:
    /// `r √(1 − (η/s)²)`, or `None` where `|η| ≥ s`.
    pub fn depth_at_m(&self, eta_m: f64) -> Option<f64> {
        let u = eta_m / self.s_m;
        (u.abs() < 1.0).then(|| self.depth_of_m(u))
    }

    /// `r √(1 − u²)` at `u = η/s`: the depth where `|u| < 1` (NaN where
    /// `|u| > 1`).
    #[inline(always)]
    fn depth_of_m(&self, u: f64) -> f64 {
        self.r_m * (1.0 - u * u).sqrt()
    }

    /// Largest bow position `x` that a ship with across-course semi-axis
    /// `own_s_m`, sailing at `y_m` behind this one, may reach without either
    /// bow entering the other's area. `f64::INFINITY` when this ship does not
    /// constrain it.
    ///
    /// - If `|η| < s` of this area: the follower's bow must stay behind the
    ///   area's edge, `x ≤ x_j − r_j √(1 − (η/s_j)²)`.
    /// - If `|η| < own_s_m`: the follower may not draw level, or this bow
    ///   would be inside the follower's own area: `x ≤ x_j − margin`.
    ///
    /// Both bounds keep [`BOUNDARY_MARGIN_M`] inside. The edge bound is
    /// never above the level bound (the depth is not negative, and each
    /// subtraction rounds monotonically), so where both apply the edge
    /// bound is the bound, and no minimum is taken.
    ///
    /// ```
    /// use fairway::blocking::rule::PlacedArea;
    /// let leader = PlacedArea { x_m: 500.0, y_m: 0.0, r_m: 200.0, s_m: 110.0 };
    /// // Straight behind: the follower stops r behind the leader's bow.
    /// assert!((leader.max_follower_bow_x_m(0.0, 110.0) - 300.0).abs() < 1e-5);
    /// // Beside it, beyond both s: no constraint.
    /// assert_eq!(leader.max_follower_bow_x_m(120.0, 110.0), f64::INFINITY);
    /// ```
    pub fn max_follower_bow_x_m(&self, y_m: f64, own_s_m: f64) -> f64 {
        self.edge_or_level_bound_m(y_m - self.y_m, own_s_m)
    }

    /// The bound at `η = eta_m` across: behind the edge where `|η/s| < 1`,
    /// else level with the bow where `|η| < own_s_m`, else none.
    #[inline(always)]
    fn edge_or_level_bound_m(&self, eta_m: f64, own_s_m: f64) -> f64 {
        let u = eta_m / self.s_m;
        if u.abs() < 1.0 {
            self.edge_bound_m(u)
        } else if eta_m.abs() < own_s_m {
            self.level_bound_m()
        } else {
            f64::INFINITY
        }
    }

    /// The bound behind this area's edge at `u = η/s` (`|u| < 1`).
    #[inline(always)]
    fn edge_bound_m(&self, u: f64) -> f64 {
        self.x_m - self.depth_of_m(u) - BOUNDARY_MARGIN_M
    }

    /// The bound of a follower that may not draw level with this bow.
    #[inline(always)]
    fn level_bound_m(&self) -> f64 {
        self.x_m - BOUNDARY_MARGIN_M
    }
}

impl PlacedArea {
    /// A lower bound on [`PlacedArea::max_follower_bow_x_m`] over every
    /// place and heading the two ships may take: the follower's bow at
    /// least `offset_m` across from this bow, this area turned by an angle
    /// that moves none of its points further than `spread_m`
    /// ([`turn_spread_m`]), the follower's own by one that moves none of
    /// its points further than `own_spread_m`. With both spreads 0 it is
    /// [`PlacedArea::max_follower_bow_x_m`] at `|η| = offset_m`, bit for bit.
    ///
    /// A turned area lies within `spread_m` of the area unturned, so a
    /// bow `offset_m` across lies at least `offset_m − spread_m` across
    /// from some point of it: behind that point's edge, and `spread_m`
    /// further back. The follower's own area, turned, reaches at most
    /// `own_spread_m` ahead of its bow and `own_s_m + own_spread_m` across.
    ///
    /// ```
    /// use fairway::blocking::rule::PlacedArea;
    /// let leader = PlacedArea { x_m: 500.0, y_m: 0.0, r_m: 200.0, s_m: 100.0 };
    /// // 60 m across, spread 10 m: behind the edge 50 m across,
    /// // 500 − 200 √(1 − 0.25) − 10 = 316.795 m (less the margin).
    /// let b = leader.max_follower_bow_x_swept_m(60.0, 50.0, 10.0, 0.0);
    /// assert!((b - 316.795).abs() < 1e-3);
    /// assert_eq!(leader.max_follower_bow_x_swept_m(60.0, 50.0, 0.0, 0.0),
    ///            leader.max_follower_bow_x_m(60.0, 50.0));
    /// ```
    pub fn max_follower_bow_x_swept_m(
        &self,
        offset_m: f64,
        own_s_m: f64,
        spread_m: f64,
        own_spread_m: f64,
    ) -> f64 {
        let mut bound = f64::INFINITY;
        if let Some(depth_m) = self.depth_at_m((offset_m - spread_m).max(0.0)) {
            bound = self.x_m - depth_m - spread_m - BOUNDARY_MARGIN_M;
        }
        if offset_m < own_s_m + own_spread_m {
            bound = bound.min(self.x_m - own_spread_m - BOUNDARY_MARGIN_M);
        }
        bound
    }
}

/// How far turning an area with semi-axes `r_m`, `s_m` about its bow by at
/// most `heading_rad` moves any of its points: `2 sin(|ψ|/2) max(r, s)`,
/// the chord of the turn at the farthest point (0 for no turn).
///
/// ```
/// // A 200 m area turned by 0.1 rad: 2 sin(0.05) × 200 = 19.992 m.
/// let d = fairway::blocking::rule::turn_spread_m(200.0, 80.0, 0.1);
/// assert!((d - 19.9917).abs() < 1e-4);
/// assert_eq!(fairway::blocking::rule::turn_spread_m(200.0, 80.0, 0.0), 0.0);
/// ```
pub fn turn_spread_m(r_m: f64, s_m: f64, heading_rad: f64) -> f64 {
    2.0 * (0.5 * heading_rad.abs()).sin() * r_m.max(s_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ellipse_itself_is_outside_the_area() {
        // The area is the open half ellipse: a bow exactly r behind, or
        // exactly s abreast, keeps the rule (the closest packing touches).
        let a = PlacedArea {
            x_m: 100.0,
            y_m: 50.0,
            r_m: 8.0,
            s_m: 4.0,
        };
        for heading in [Heading::ALONG_X, Heading::from_rad(0.0)] {
            assert!(!a.contains_turned(92.0, 50.0, heading));
            assert!(!a.contains_turned(100.0, 54.0, heading));
            assert!(a.contains_turned(92.5, 50.0, heading));
        }
        assert!(!a.contains(92.0, 50.0) && !a.contains(100.0, 46.0));
        assert!(a.contains(100.0, 46.5));
        // Off the axes too: 3 m behind and 4 m abreast on a circle of 5 m,
        // (3/5)² + (4/5)² is 1.0 in floating point, on the ellipse.
        let circle = PlacedArea {
            x_m: 0.0,
            y_m: 0.0,
            r_m: 5.0,
            s_m: 5.0,
        };
        assert!(!circle.contains(-3.0, 4.0) && !circle.contains(-3.0, -4.0));
        assert!(circle.contains(-3.0, 3.9));
    }

    #[test]
    fn a_follower_exactly_its_own_s_abreast_may_draw_level() {
        // The leader's bow would lie on the follower's own ellipse, not in
        // it: no constraint. A hair closer, the follower must stay behind.
        let leader = PlacedArea {
            x_m: 500.0,
            y_m: 0.0,
            r_m: 200.0,
            s_m: 100.0,
        };
        assert_eq!(leader.max_follower_bow_x_m(110.0, 110.0), f64::INFINITY);
        assert_eq!(
            leader.max_follower_bow_x_m(109.0, 110.0),
            500.0 - BOUNDARY_MARGIN_M
        );
    }

    #[test]
    fn the_line_through_the_bow_belongs_to_the_area() {
        // ξ = 0, |η| < s is inside: two ships abreast must be s apart (§1.5).
        let a = PlacedArea {
            x_m: 0.0,
            y_m: 0.0,
            r_m: 10.0,
            s_m: 5.0,
        };
        assert!(a.contains(0.0, 4.9));
        assert!(!a.contains(0.0, 5.0));
    }

    #[test]
    fn depth_by_hand() {
        // η = 0.6 s: r √(1 − 0.36) = 0.8 r.
        let a = PlacedArea {
            x_m: 0.0,
            y_m: 0.0,
            r_m: 100.0,
            s_m: 50.0,
        };
        assert!((a.depth_at_m(30.0).unwrap() - 80.0).abs() < 1e-12);
        assert_eq!(a.depth_at_m(50.0), None);
    }

    #[test]
    fn follower_bound_keeps_the_bow_out() {
        let a = PlacedArea {
            x_m: 400.0,
            y_m: 10.0,
            r_m: 100.0,
            s_m: 50.0,
        };
        for y_m in [-60.0, -20.0, 10.0, 35.0, 59.0] {
            let bound = a.max_follower_bow_x_m(y_m, 55.0);
            if bound.is_finite() {
                assert!(!a.contains(bound, y_m), "y {y_m}: bound {bound} inside");
                assert!(a.contains(bound + 1e-3, y_m) || bound + 1e-3 > a.x_m);
            }
        }
    }

    /// The two limits of [`PlacedArea::max_follower_bow_x_m`] as its doc
    /// states them, case by case, from the depth.
    fn bound_case_by_case(a: &PlacedArea, y_m: f64, own_s_m: f64) -> f64 {
        let eta_m = y_m - a.y_m;
        let mut bound = f64::INFINITY;
        if let Some(depth_m) = a.depth_at_m(eta_m) {
            bound = a.x_m - depth_m - BOUNDARY_MARGIN_M;
        }
        if eta_m.abs() < own_s_m {
            bound = bound.min(a.x_m - BOUNDARY_MARGIN_M);
        }
        bound
    }

    proptest::proptest! {
        #[test]
        fn the_follower_bound_is_the_bound_case_by_case(
            x_m in -1e4f64..1e4,
            y_m in -1e3f64..1e3,
            r_m in 1f64..2e3,
            s_m in 1f64..1e3,
            own_s_m in 0f64..1e3,
            // Across as a fraction of either semi-axis, the edges exactly
            // among them.
            fraction in proptest::prop_oneof![
                proptest::sample::select(vec![0.0, 0.5, 1.0 - 1e-16, 1.0, 1.0 + 1e-15, 2.0]),
                -2.5f64..2.5,
            ],
            of_own in proptest::bool::ANY,
            side in proptest::sample::select(vec![-1.0, 1.0]),
        ) {
            let a = PlacedArea { x_m, y_m, r_m, s_m };
            let across_m = side * fraction * if of_own { own_s_m } else { s_m };
            let follower_y_m = y_m + across_m;
            let expected = bound_case_by_case(&a, follower_y_m, own_s_m).to_bits();
            let bound = a.max_follower_bow_x_m(follower_y_m, own_s_m);
            proptest::prop_assert_eq!(bound.to_bits(), expected);
        }
    }

    #[test]
    fn larger_follower_may_not_draw_level() {
        // Leader s = 50, follower s = 80, 60 m apart across: outside the
        // leader's area, but the leader's bow would enter the follower's.
        let a = PlacedArea {
            x_m: 400.0,
            y_m: 0.0,
            r_m: 100.0,
            s_m: 50.0,
        };
        assert_eq!(
            a.max_follower_bow_x_m(60.0, 80.0),
            400.0 - BOUNDARY_MARGIN_M
        );
        assert_eq!(a.max_follower_bow_x_m(60.0, 50.0), f64::INFINITY);
    }
}
