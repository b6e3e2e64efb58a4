//! A waterway as the engine sees it (`docs/simulator.md` §7): chainage `x`
//! along the centreline and a lateral coordinate `y = n + w(0)/2`, the
//! offset to port of the centreline shifted so that the starboard bank at
//! the entrance is `y = 0`. On a straight fairway of one width these are
//! the coordinates the engine has always used (`y` from one bank).
//!
//! A ship's **band** is the set of `y` its bow may take: its bank clearance
//! `c` from each bank, in the plane. On a fairway with bends `c` holds the
//! hull's sagitta ([`super::bend`]) on the inner bank's radius, on both
//! sides and all along, so that no ship has to shift across to enter a bend.
//!
//! On a two-way fairway each direction sails its **starboard half**
//! ([`Waterway::starboard_half`]): the water from its starboard bank to a
//! divider line `d` to starboard of the centreline, `d` half the
//! separation zone plus half the passing distance. The divider is kept like
//! a bank (the same clearance `c`), so that opposing hulls, each at least
//! `c` from its divider, pass at least `2d` apart. The other direction's
//! half is the starboard half of the [reversed](Waterway::reversed)
//! waterway.
//!
//! A one-way section of a two-way fairway, where the directions take turns,
//! is one lane: there a direction's half is the **whole width**
//! ([`Waterway::with_whole_width`]). The band is then not nested along the
//! way (the whole width of a narrow stretch need not lie inside the half
//! before it), so a ship looks ahead only as far as the band stays
//! non-empty ([`Waterway::band_ahead_y_m`]): it crosses the divider once its
//! hull is in the stretch, and is back in its half before its bow leaves it.

use super::bend::hull_sagitta_m;
use super::centreline::Centreline;
use super::width::WidthProfile;
use crate::model::frame::Heading;

/// Along-track gap kept between a bow and the place where its band would
/// no longer hold it, m (as the blocking rule's boundary margin).
pub const BANK_MARGIN_M: f64 = 1e-6;

/// A centreline with its width.
#[derive(Debug, Clone, PartialEq)]
pub struct Waterway {
    centreline: Centreline,
    width: WidthProfile,
    entrance_half_m: f64,
    /// Offset of the divider to starboard of the centreline, m, when this
    /// is one direction's half of a two-way fairway.
    divider_m: Option<f64>,
    /// Stretches `[from, to]` of chainage, m, in order and apart, where one
    /// direction's half is the whole width (a one-way section).
    whole_width_m: Vec<[f64; 2]>,
}

/// What a ship sees of the band ahead.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lookahead {
    /// The nearest `y` of the band over the stretch it needs to shift
    /// across, when its own `y` is outside it.
    pub merge_y_m: Option<f64>,
    /// The `y` it may move to by its own lateral moves: its `y` and the
    /// band ahead (it does not move away from where it has to go).
    pub keep_y_m: (f64, f64),
}

/// A stretch of the waterway with one width trend and no change of
/// curvature: the unit of the section-by-section theory.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Section {
    /// Chainage where it starts, m.
    pub start_m: f64,
    /// Chainage where it ends, m.
    pub end_m: f64,
    /// Least width on it, m.
    pub width_m: f64,
    /// Bend radius on it, m (`None`: straight).
    pub bend_radius_m: Option<f64>,
}

impl Waterway {
    /// A straight fairway `length_m` long and `width_m` wide.
    pub fn straight(length_m: f64, width_m: f64) -> Self {
        Self::new(
            Centreline::straight(length_m),
            WidthProfile::constant(width_m),
        )
    }

    /// The waterway of a centreline and a width profile.
    pub fn new(centreline: Centreline, width: WidthProfile) -> Self {
        let entrance_half_m = 0.5 * width.at_m(0.0);
        Self {
            centreline,
            width,
            entrance_half_m,
            divider_m: None,
            whole_width_m: Vec::new(),
        }
    }

    /// The starboard half of this waterway, to a divider `divider_m` to
    /// starboard of the centreline: one direction's water on a two-way
    /// fairway.
    pub fn starboard_half(&self, divider_m: f64) -> Self {
        Self {
            divider_m: Some(divider_m),
            ..self.clone()
        }
    }

    /// This half with the whole width to sail on the stretches
    /// `stretches_m` (`[from, to]`, m, in order and apart): the one-way
    /// sections, where the directions take turns.
    pub fn with_whole_width(&self, stretches_m: &[[f64; 2]]) -> Self {
        Self {
            whole_width_m: stretches_m.to_vec(),
            ..self.clone()
        }
    }

    /// The same waterway sailed the other way (chainage `L − s`, offset
    /// `−n`), keeping its divider and its whole-width stretches: the
    /// starboard half of the reversed waterway is the port half of this one.
    pub fn reversed(&self) -> Self {
        let l_m = self.length_m();
        Self {
            divider_m: self.divider_m,
            whole_width_m: self
                .whole_width_m
                .iter()
                .rev()
                .map(|&[a, b]| [l_m - b, l_m - a])
                .collect(),
            ..Self::new(self.centreline.reversed(), self.width.reversed(l_m))
        }
    }

    /// The stretches where one direction's half is the whole width, m.
    pub fn whole_width_m(&self) -> &[[f64; 2]] {
        &self.whole_width_m
    }

    /// The stretches `[from, to]` of chainage where the divider is a bank:
    /// the whole length but the whole-width stretches.
    pub fn divider_stretches_m(&self) -> Vec<[f64; 2]> {
        let mut out = Vec::new();
        let mut from_m = 0.0;
        for &[a, b] in &self.whole_width_m {
            if a > from_m {
                out.push([from_m, a]);
            }
            from_m = b;
        }
        if self.length_m() > from_m {
            out.push([from_m, self.length_m()]);
        }
        out
    }

    /// Whether all of `[from_m, to_m]` lies in one whole-width stretch.
    pub fn is_whole_width(&self, from_m: f64, to_m: f64) -> bool {
        self.whole_width_m
            .iter()
            .any(|&[a, b]| a <= from_m && to_m <= b)
    }

    /// The divider's offset that binds on `[from_m, to_m]`: none without a
    /// divider or inside a whole-width stretch.
    #[inline]
    fn divider_on_m(&self, from_m: f64, to_m: f64) -> Option<f64> {
        if self.whole_width_m.is_empty() {
            return self.divider_m;
        }
        self.divider_m
            .filter(|_| !self.is_whole_width(from_m, to_m))
    }

    /// The divider's offset to starboard, m, on one direction's half.
    pub fn divider_m(&self) -> Option<f64> {
        self.divider_m
    }

    /// The width of the water a ship sails at chainage `x_m`, m: the whole
    /// width, or on one direction's half, from its bank to the divider.
    /// On a whole-width stretch, its ends included, the whole width.
    pub fn lane_width_m(&self, x_m: f64) -> f64 {
        self.lane_of(self.width.at_m(x_m), self.divider_on_m(x_m, x_m))
    }

    /// The lane of a width `width_m` with the divider `divider_m` binding.
    fn lane_of(&self, width_m: f64, divider_m: Option<f64>) -> f64 {
        match divider_m {
            None => width_m,
            Some(d_m) => 0.5 * width_m - d_m,
        }
    }

    /// The boundaries of the whole-width stretches strictly inside
    /// `(from_m, to_m)`, in order.
    fn whole_width_cuts(&self, from_m: f64, to_m: f64) -> impl Iterator<Item = f64> + '_ {
        self.whole_width_m
            .iter()
            .flatten()
            .copied()
            .filter(move |&c| c > from_m && c < to_m)
    }

    /// The narrowest lane anywhere and the first chainage where it holds,
    /// m: on the profile's points and the ends of the whole-width stretches
    /// (a lane is linear in the width between them), the half's lane on
    /// those ends, where a ship must be back in its half.
    pub fn narrowest_lane(&self) -> (f64, f64) {
        let l_m = self.length_m();
        let mut at: Vec<f64> = self.width.points().iter().map(|p| p[0]).collect();
        at.extend(self.whole_width_m.iter().flatten());
        at.extend([0.0, l_m]);
        at.retain(|x| (0.0..=l_m).contains(x));
        at.sort_by(f64::total_cmp);
        at.dedup();
        let mut best = (at[0], f64::INFINITY);
        for &x_m in &at {
            let inside = self.whole_width_m.iter().any(|&[a, b]| a < x_m && x_m < b);
            let divider_m = self.divider_m.filter(|_| !inside);
            let lane_m = self.lane_of(self.width.at_m(x_m), divider_m);
            if lane_m < best.1 {
                best = (x_m, lane_m);
            }
        }
        best
    }

    /// The centreline.
    pub fn centreline(&self) -> &Centreline {
        &self.centreline
    }

    /// The width profile.
    pub fn width(&self) -> &WidthProfile {
        &self.width
    }

    /// Length along the centreline, m.
    pub fn length_m(&self) -> f64 {
        self.centreline.length_m()
    }

    /// Whether this is a straight fairway of one width, where the engine's
    /// curvilinear coordinates are the plane's and nothing varies along it.
    pub fn is_uniform_straight(&self) -> bool {
        self.centreline.is_straight() && self.width.is_constant() && self.whole_width_m.is_empty()
    }

    /// Whether the centreline bends.
    pub fn has_bends(&self) -> bool {
        !self.centreline.is_straight()
    }

    /// Lateral offset to port of the centreline of the engine's `y_m`, m.
    pub fn offset_m(&self, y_m: f64) -> f64 {
        y_m - self.entrance_half_m
    }

    /// The engine's `y` of the lateral offset `offset_m` to port of the
    /// centreline, m: the inverse of [`Waterway::offset_m`].
    pub fn y_of_offset_m(&self, offset_m: f64) -> f64 {
        offset_m + self.entrance_half_m
    }

    /// Plane position of the engine's place `(x_m, y_m)`, with the tangent
    /// heading there: the frame a bow's blocking area is turned to.
    pub fn plane(&self, x_m: f64, y_m: f64) -> ([f64; 2], Heading) {
        self.plane_turned(x_m, y_m, 0.0)
    }

    /// Plane position of `(x_m, y_m)`, with the heading `heading_rad` off
    /// the tangent there (a ship's own, under the Nomoto dynamics).
    pub fn plane_turned(&self, x_m: f64, y_m: f64, heading_rad: f64) -> ([f64; 2], Heading) {
        let at = self.centreline.at(x_m);
        (
            at.offset(self.offset_m(y_m)),
            Heading::from_rad(at.heading_rad + heading_rad),
        )
    }

    /// The clear half width on `[from_m, to_m]`: on a straight fairway the
    /// exact distance to the bank polylines; in a bend, where the banks
    /// are concentric arcs, the offset across.
    fn clear_half_m(&self, from_m: f64, to_m: f64, clearance_m: f64) -> f64 {
        if self.width.is_constant() {
            0.5 * self.width.points()[0][1] - clearance_m
        } else {
            self.width.min_clear_half_width_m(from_m, to_m, clearance_m)
        }
    }

    /// The radius of the tightest path a ship may sail in this waterway's
    /// bends, m: the inner bank's. `None` without bends.
    pub fn inner_bank_radius_m(&self) -> Option<f64> {
        self.centreline
            .bend_radius_m()
            .map(|r_m| r_m - 0.5 * self.width.max_m())
    }

    /// The sagitta a hull `loa_m` long sweeps in this waterway's bends, m,
    /// on the radius of the inner bank (the largest it can be): 0 without
    /// bends, `None` where the hull is too long for the bend.
    pub fn bend_sagitta_m(&self, loa_m: f64) -> Option<f64> {
        match self.inner_bank_radius_m() {
            Some(r_m) => hull_sagitta_m(loa_m, r_m),
            None => Some(0.0),
        }
    }

    /// The band of `y` for a bow anywhere on `[from_m, to_m]` of a ship with
    /// bank clearance `clearance_m` (which on a fairway with bends already
    /// holds its hull's sagitta, added by the ship factory): the
    /// intersection of its bands there. Empty (`lo > hi`) where it fits
    /// nowhere.
    pub fn band_y_m(&self, from_m: f64, to_m: f64, clearance_m: f64) -> (f64, f64) {
        let half_m = self.clear_half_m(from_m, to_m, clearance_m);
        let hi_m = match self.divider_on_m(from_m, to_m) {
            // The divider is straight along the centreline: one offset.
            Some(d_m) => -d_m - clearance_m,
            None => half_m,
        };
        (self.entrance_half_m - half_m, self.entrance_half_m + hi_m)
    }

    /// The band of `y` for a bow on `[from_m, to_m]` that leads through it:
    /// [`Waterway::band_y_m`] where the band is nested along the way (it
    /// always is without whole-width stretches). Where the band past an end
    /// of a whole-width stretch lies apart from the band before it (a narrow
    /// one-way stretch holds none of the half before it), the band is the
    /// part of the one before nearest the one past, as wide as that one: the
    /// ship sails there, to shift across once it may, and looks no further.
    #[inline]
    pub fn band_ahead_y_m(&self, from_m: f64, to_m: f64, clearance_m: f64) -> (f64, f64) {
        if self.whole_width_m.is_empty() {
            return self.band_y_m(from_m, to_m, clearance_m);
        }
        self.band_across_ends_y_m(from_m, to_m, clearance_m)
    }

    /// [`Waterway::band_ahead_y_m`] across the ends of whole-width
    /// stretches. Out of line: most waterways have none.
    #[cold]
    #[inline(never)]
    fn band_across_ends_y_m(&self, from_m: f64, to_m: f64, clearance_m: f64) -> (f64, f64) {
        let mut start_m = from_m;
        let mut band = self.band_y_m(from_m, from_m, clearance_m);
        for end_m in self.whole_width_cuts(from_m, to_m).chain([to_m]) {
            let piece = self.band_y_m(start_m, end_m, clearance_m);
            let next = (band.0.max(piece.0), band.1.min(piece.1));
            if next.0 > next.1 && band.0 <= band.1 {
                let wide_m = (piece.1 - piece.0).max(0.0);
                return if piece.0 > band.1 {
                    (band.0.max(band.1 - wide_m), band.1)
                } else {
                    (band.0, band.1.min(band.0 + wide_m))
                };
            }
            band = next;
            start_m = end_m;
        }
        band
    }

    /// The largest bow chainage, from `x_m` up to `x_m + reach_m`, that a
    /// ship at `y_m` may reach without its bow leaving its band;
    /// `f64::INFINITY` if it stays inside all the way. [`BANK_MARGIN_M`]
    /// is kept inside.
    ///
    /// A bow across the divider in a whole-width stretch stops at the
    /// stretch's end.
    pub fn bank_bound_m(&self, x_m: f64, y_m: f64, clearance_m: f64, reach_m: f64) -> f64 {
        let banks_m = if self.width.is_constant() {
            f64::INFINITY
        } else {
            let n_m = self.offset_m(y_m);
            match self
                .width
                .first_closer_than_m(x_m, x_m + reach_m, n_m.abs(), clearance_m)
            {
                Some(s_m) => s_m - BANK_MARGIN_M,
                None => f64::INFINITY,
            }
        };
        if self.whole_width_m.is_empty() {
            return banks_m;
        }
        banks_m.min(self.divider_bound_m(x_m, y_m, clearance_m, reach_m))
    }

    /// Where a bow at `(x_m, y_m)` would cross back over the divider into
    /// water where it binds, up to `x_m + reach_m`, less [`BANK_MARGIN_M`];
    /// `f64::INFINITY` if it does not.
    #[cold]
    fn divider_bound_m(&self, x_m: f64, y_m: f64, clearance_m: f64, reach_m: f64) -> f64 {
        let Some(d_m) = self.divider_m else {
            return f64::INFINITY;
        };
        // As the band's upper end is reckoned, to the bit.
        if y_m <= self.entrance_half_m + (-d_m - clearance_m) {
            return f64::INFINITY;
        }
        match self
            .whole_width_m
            .iter()
            .find(|&&[a, b]| a <= x_m && x_m <= b)
        {
            Some(&[_, b]) if b <= x_m + reach_m => b - BANK_MARGIN_M,
            _ => f64::INFINITY,
        }
    }

    /// Where a ship at `(x_m, y_m)` may sail and must merge to, looking
    /// ahead (sailing `speed_mps`, shifting at `lateral_speed_mps`, with
    /// `lead_m` to spare; rows `row_spacing_m` apart in a narrower band
    /// ahead): see [`Lookahead`].
    #[allow(clippy::too_many_arguments)]
    pub fn lookahead(
        &self,
        x_m: f64,
        y_m: f64,
        clearance_m: f64,
        speed_mps: f64,
        lateral_speed_mps: f64,
        lead_m: f64,
        row_spacing_m: f64,
    ) -> Lookahead {
        let ahead_m = |shift_m: f64| lead_m + 1.5 * speed_mps * shift_m / lateral_speed_mps;
        // The farthest look-ahead any shift could need, then the one this
        // shift needs.
        let far = self.band_ahead_y_m(x_m, x_m + ahead_m(self.width.max_m()), clearance_m);
        let shift_m = (far.0 - y_m).max(y_m - far.1).max(0.0);
        let near = self.band_ahead_y_m(x_m, x_m + ahead_m(shift_m), clearance_m);
        let here = self.band_y_m(x_m, x_m, clearance_m);
        let merge_y_m = if near.0 > near.1 {
            Some(0.5 * (near.0 + near.1))
        } else if near.1 - near.0 < here.1 - here.0 - 1e-9 && (y_m < near.0 || y_m > near.1) {
            // The band narrows ahead and this ship is outside it: make for
            // the nearest of the rows `s` apart (or more, spread evenly)
            // that it holds, so that ships from across the wide part form
            // the narrow part's rows. A ship inside it already sails where
            // it leads.
            let rows = ((near.1 - near.0) / row_spacing_m).floor() + 1.0;
            let pitch_m = if rows > 1.0 {
                (near.1 - near.0) / (rows - 1.0)
            } else {
                0.0
            };
            let row_y_m = if rows > 1.0 {
                near.0 + ((y_m - near.0) / pitch_m).round().clamp(0.0, rows - 1.0) * pitch_m
            } else {
                0.5 * (near.0 + near.1)
            };
            ((row_y_m - y_m).abs() > 1e-9).then_some(row_y_m)
        } else {
            (y_m < near.0 || y_m > near.1).then(|| y_m.clamp(near.0, near.1))
        };
        // Never away from the far band, nor from the near one.
        let keep = if merge_y_m.is_some() { near } else { far };
        Lookahead {
            merge_y_m,
            keep_y_m: (keep.0.min(y_m), keep.1.max(y_m)),
        }
    }

    /// The sections: split at every point of the width profile and at both
    /// ends of every arc; each with its least lane width.
    pub fn sections(&self) -> Vec<Section> {
        let mut cuts: Vec<f64> = vec![0.0, self.length_m()];
        cuts.extend(self.width.points().iter().map(|p| p[0]));
        cuts.extend(self.whole_width_m.iter().flatten());
        for c in self.centreline.corners() {
            cuts.push(c.start_m);
            cuts.push(c.end_m);
        }
        cuts.retain(|&s| (0.0..=self.length_m()).contains(&s));
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        cuts.windows(2)
            .filter(|w| w[1] > w[0])
            .map(|w| {
                let bend = self.centreline.max_curvature_per_m(w[0], w[1]) > 0.0;
                Section {
                    start_m: w[0],
                    end_m: w[1],
                    width_m: self.lane_of(
                        self.width.min_between_m(w[0], w[1]),
                        self.divider_on_m(w[0], w[1]),
                    ),
                    bend_radius_m: if bend {
                        self.centreline.bend_radius_m()
                    } else {
                        None
                    },
                }
            })
            .collect()
    }

    /// Water area between chainages `x0_m` and `x1_m`, m² (the lane width
    /// integrated along the centreline; exact for a linear profile).
    pub fn area_m2(&self, x0_m: f64, x1_m: f64) -> f64 {
        let mut knots = vec![x0_m];
        knots.extend(
            self.width
                .points()
                .iter()
                .map(|p| p[0])
                .filter(|&s| s > x0_m && s < x1_m),
        );
        knots.extend(self.whole_width_cuts(x0_m, x1_m));
        knots.sort_by(f64::total_cmp);
        knots.push(x1_m);
        knots
            .windows(2)
            .map(|w| {
                let divider_m = self.divider_on_m(w[0], w[1]);
                let lane_m = |x_m| self.lane_of(self.width.at_m(x_m), divider_m);
                0.5 * (lane_m(w[0]) + lane_m(w[1])) * (w[1] - w[0])
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn narrowing() -> Waterway {
        let c = Centreline::straight(9000.0);
        let w =
            WidthProfile::new(&[[0.0, 1000.0], [3000.0, 1000.0], [3500.0, 250.0]], 9000.0).unwrap();
        Waterway::new(c, w)
    }

    #[test]
    fn a_straight_fairway_keeps_the_old_coordinates() {
        let w = Waterway::straight(5000.0, 250.0);
        assert!(w.is_uniform_straight());
        assert_eq!(w.plane(100.0, 30.0).0, [100.0, 30.0 - 125.0]);
        assert_eq!(w.band_y_m(0.0, 5000.0, 20.0), (20.0, 230.0));
        assert_eq!(w.bank_bound_m(10.0, 20.0, 20.0, 100.0), f64::INFINITY);
        assert_eq!(w.area_m2(1000.0, 2000.0), 250_000.0);
    }

    #[test]
    fn a_ship_off_the_narrow_band_stops_where_it_would_leave_it() {
        let w = narrowing();
        // y = 100: 400 m to starboard of the centreline. The taper's side
        // slopes 0.75, so 10 m from the bank take 12.5 m across: the bow
        // must stop where w/2 = 412.5, at 3000 + 87.5/0.75.
        let b = w.bank_bound_m(2900.0, 100.0, 10.0, 500.0);
        assert!((b - (3000.0 + 87.5 / 0.75)).abs() < 2e-6, "{b}");
        // On the centreline it passes.
        assert_eq!(w.bank_bound_m(2900.0, 500.0, 10.0, 500.0), f64::INFINITY);
        // The band over the narrow part, clear of the taper's foot: 500 ± (125 − 10).
        assert_eq!(w.band_y_m(3550.0, 4000.0, 10.0), (385.0, 615.0));
        // 3000 m at 1000, 500 m of taper at 625 on average, 5500 m at 250.
        assert!((w.area_m2(0.0, 9000.0) - (3.0e6 + 312_500.0 + 1_375_000.0)).abs() < 1e-6);
        let s = w.sections();
        assert_eq!(s.len(), 3);
        assert_eq!(
            (s[1].start_m, s[1].end_m, s[1].width_m),
            (3000.0, 3500.0, 250.0)
        );
    }

    #[test]
    fn a_bend_sweeps_the_hull_sagitta_on_the_inner_banks_radius() {
        // Turn to port with R = 1000 m, 200 m wide: inner bank radius
        // 900 m; a 100 m hull sweeps 50²/(900 + √(900² − 50²)) = 1.38996 m.
        let c =
            Centreline::new(&[[0.0, 0.0], [3000.0, 0.0], [3000.0, 3000.0]], Some(1000.0)).unwrap();
        let w = Waterway::new(c, WidthProfile::constant(200.0));
        assert_eq!(w.inner_bank_radius_m(), Some(900.0));
        let sag = w.bend_sagitta_m(100.0).unwrap();
        assert!((sag - 2500.0 / (900.0 + (900f64 * 900.0 - 2500.0).sqrt())).abs() < 1e-12);
        assert!((sag - 1.389_96).abs() < 1e-5);
        assert_eq!(
            Waterway::straight(10.0, 5.0).bend_sagitta_m(100.0),
            Some(0.0)
        );
        // Plane frame in the arc: tangent heading and the offset to port.
        let corner = w.centreline().corners()[0];
        let mid = 0.5 * (corner.start_m + corner.end_m);
        let (p, h) = w.plane(mid, 100.0 + 50.0);
        let at = w.centreline().at(mid);
        assert!((p[0] - (at.x_m - 50.0 * h.sin)).abs() < 1e-9);
        assert!((p[1] - (at.y_m + 50.0 * h.cos)).abs() < 1e-9);
        assert!((h.sin - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
        // A bend alone narrows no band and holds no bow.
        assert_eq!(
            w.band_y_m(corner.start_m, corner.end_m, 10.0),
            (10.0, 190.0)
        );
        assert_eq!(
            w.bank_bound_m(corner.start_m, 189.0, 10.0, 200.0),
            f64::INFINITY
        );
    }

    #[test]
    fn a_direction_keeps_its_starboard_half_clear_of_the_divider() {
        // 500 m wide, a 40 m separation and 60 m passing distance: the
        // divider is 50 m to starboard; each direction has 250 − 50 = 200 m.
        let half = Waterway::straight(5000.0, 500.0).starboard_half(50.0);
        assert_eq!(half.lane_width_m(100.0), 200.0);
        // From its bank (y = 0) to 250 − 50 = 200, less 20 m each side.
        assert_eq!(half.band_y_m(0.0, 5000.0, 20.0), (20.0, 180.0));
        assert_eq!(half.area_m2(1000.0, 2000.0), 200_000.0);
        // On the narrowing: the 250 m part leaves 125 − 50 = 75 m.
        let w = narrowing().starboard_half(50.0);
        let s = w.sections();
        assert_eq!(
            s.iter().map(|s| s.width_m).collect::<Vec<_>>(),
            [450.0, 75.0, 75.0]
        );
        // Centre of the entrance y = 500: band up to 500 − 50 − 10.
        assert_eq!(w.band_y_m(3550.0, 4000.0, 10.0), (385.0, 440.0));
    }

    #[test]
    fn a_one_way_stretch_is_the_whole_width_and_its_ends_are_the_half() {
        // 500 m wide, narrowing to 150 m over 3500–4500 inside a one-way
        // stretch 3000–5000; divider on the centreline, 55 m clearance.
        let width = WidthProfile::new(
            &[
                [0.0, 500.0],
                [3000.0, 500.0],
                [3500.0, 150.0],
                [4500.0, 150.0],
                [5000.0, 500.0],
            ],
            8000.0,
        )
        .unwrap();
        let w = Waterway::new(Centreline::straight(8000.0), width)
            .starboard_half(0.0)
            .with_whole_width(&[[3000.0, 5000.0]]);
        assert!(!w.is_uniform_straight());
        assert_eq!(
            (w.lane_width_m(2000.0), w.lane_width_m(4000.0)),
            (250.0, 150.0)
        );
        // The half's 250 m on the stretch's end, where ships are back in it.
        assert_eq!(w.narrowest_lane(), (3500.0, 150.0));
        // In the narrow part the band is 250 ± (75 − 55); before it, the half.
        assert_eq!(w.band_y_m(3600.0, 4400.0, 55.0), (230.0, 270.0));
        assert_eq!(w.band_y_m(2000.0, 2500.0, 55.0), (55.0, 195.0));
        // Across the stretch's start the band past it holds none of the
        // one before: the part of the half next to the divider, 40 m wide.
        assert_eq!(w.band_ahead_y_m(2000.0, 4000.0, 55.0), (155.0, 195.0));
        // And from inside, the part of the narrow band next to the half.
        assert_eq!(w.band_ahead_y_m(3600.0, 6000.0, 55.0), (230.0, 270.0));
        // Nested bands are cut nowhere; on the taper out, where the band
        // still holds none of the half, the band of the taper is kept.
        assert_eq!(
            w.band_ahead_y_m(4900.0, 6000.0, 55.0),
            w.band_y_m(4900.0, 6000.0, 55.0)
        );
        let taper = w.band_y_m(4600.0, 5000.0, 55.0);
        assert!(taper.0 > 195.0);
        assert_eq!(w.band_ahead_y_m(4600.0, 6000.0, 55.0), taper);
        // A bow across the divider stops at the stretch's end; one in its
        // half, or outside the stretch, does not.
        assert_eq!(
            w.bank_bound_m(4990.0, 260.0, 55.0, 50.0),
            5000.0 - BANK_MARGIN_M
        );
        assert_eq!(w.bank_bound_m(4990.0, 195.0, 55.0, 50.0), f64::INFINITY);
        assert_eq!(w.bank_bound_m(4900.0, 260.0, 55.0, 50.0), f64::INFINITY);
        // The area: 3000 m at 250, the stretch at its whole width (two
        // tapers at 325 on average, 1000 m at 150), 3000 m at 250.
        let area = w.area_m2(0.0, 8000.0);
        assert!(
            (area - (750_000.0 + 325_000.0 + 150_000.0 + 750_000.0)).abs() < 1e-6,
            "{area}"
        );
        let s = w.sections();
        assert_eq!(
            s.iter().map(|s| s.width_m).collect::<Vec<_>>(),
            [250.0, 150.0, 150.0, 150.0, 250.0]
        );
        assert_eq!(w.divider_stretches_m(), [[0.0, 3000.0], [5000.0, 8000.0]]);
        // Stretches at the ends leave no empty piece of divider.
        let ends = w.with_whole_width(&[[0.0, 1000.0], [7000.0, 8000.0]]);
        assert_eq!(ends.divider_stretches_m(), [[1000.0, 7000.0]]);
        // The reversed half keeps its divider: 250 m of its own lane.
        assert_eq!(w.reversed().lane_width_m(1000.0), 250.0);
        // Past the stretch a bow is free whatever the stretch ahead of it.
        assert_eq!(w.bank_bound_m(5100.0, 260.0, 55.0, 1000.0), f64::INFINITY);
    }

    #[test]
    fn a_one_way_stretch_binds_at_its_ends_and_off_a_divider_to_starboard() {
        // 400 m wide, 300 m at the stretch's ends, 200 m inside it; the
        // divider 20 m to starboard. At an end the half is 150 − 20 = 130 m,
        // less than the 180 m outside and the 200 m of the whole width
        // inside.
        let width = WidthProfile::new(
            &[
                [0.0, 400.0],
                [2800.0, 400.0],
                [3000.0, 300.0],
                [3200.0, 200.0],
                [4800.0, 200.0],
                [5000.0, 300.0],
                [5200.0, 400.0],
            ],
            8000.0,
        )
        .unwrap();
        let w = Waterway::new(Centreline::straight(8000.0), width)
            .starboard_half(20.0)
            .with_whole_width(&[[3000.0, 5000.0]]);
        assert_eq!(w.narrowest_lane(), (3000.0, 130.0));
        assert_eq!(w.lane_width_m(4000.0), 200.0);
        // The divider's edge for a 30 m clearance: y = 200 − 20 − 30 = 150.
        // A bow beyond it stops at the stretch's end; one on it does not.
        assert_eq!(
            w.bank_bound_m(4990.0, 150.5, 30.0, 50.0),
            5000.0 - BANK_MARGIN_M
        );
        assert_eq!(w.bank_bound_m(4990.0, 150.0, 30.0, 50.0), f64::INFINITY);
        // Sailed the other way, the stretches are mirrored, in order.
        let r = w
            .with_whole_width(&[[1000.0, 2000.0], [3000.0, 4500.0]])
            .reversed();
        assert_eq!(r.whole_width_m(), [[3500.0, 5000.0], [6000.0, 7000.0]]);
        assert!(r.is_whole_width(3500.0, 5000.0) && !r.is_whole_width(3400.0, 4000.0));
    }

    #[test]
    fn the_reversed_waterway_is_the_same_water_sailed_backwards() {
        let c = Centreline::new(
            &[
                [0.0, 0.0],
                [3000.0, 0.0],
                [3000.0, 3000.0],
                [6000.0, 3000.0],
            ],
            Some(1000.0),
        )
        .unwrap();
        let width = WidthProfile::new(
            &[[0.0, 300.0], [2000.0, 300.0], [2500.0, 200.0]],
            c.length_m(),
        )
        .unwrap();
        let w = Waterway::new(c, width);
        let r = w.reversed();
        let l = w.length_m();
        assert!((r.length_m() - l).abs() < 1e-9);
        for s_m in [0.0, 1234.5, 2500.0, 3300.0, 4000.0, l] {
            for n_m in [-80.0, 0.0, 45.0] {
                // Place (s, n) here is (L − s, −n) there, headed the other way.
                let (p, h) = w.plane(s_m, n_m + 150.0);
                let y_r = -n_m + 0.5 * r.width().at_m(0.0);
                let (q, g) = r.plane(l - s_m, y_r);
                assert!(
                    (p[0] - q[0]).abs() < 1e-6 && (p[1] - q[1]).abs() < 1e-6,
                    "{s_m} {n_m}"
                );
                assert!((h.cos + g.cos).abs() < 1e-9 && (h.sin + g.sin).abs() < 1e-9);
                assert!((w.width().at_m(s_m) - r.width().at_m(l - s_m)).abs() < 1e-9);
            }
        }
        // Corner 1 of four points is corner 2 the other way, turning to port.
        let (a, b) = (w.centreline().corners(), r.centreline().corners());
        assert_eq!((a[0].point, b[1].point), (1, 2));
        assert!(a[0].turn_rad > 0.0 && b[1].turn_rad < 0.0);
        assert!((b[1].start_m - (l - a[0].end_m)).abs() < 1e-9);
        assert_eq!(r.reversed().width(), w.width());
    }
}
