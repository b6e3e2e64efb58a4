//! The fairway's width along its centreline (`docs/simulator.md` §7): one
//! width, or a profile of `(chainage, width)` points, linear between them
//! and held constant before the first and after the last.

use crate::model::domain;

/// What is wrong with a width profile. Points are numbered from 0.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WidthError {
    /// No points.
    #[error("needs at least one (chainage_m, width_m) point")]
    Empty,
    /// A width outside its range.
    #[error("point {0}: width {1}")]
    Width(usize, String),
    /// A chainage that is not finite or is negative.
    #[error("point {0}: chainage {1} m is not a finite number ≥ 0")]
    Chainage(usize, f64),
    /// A chainage that does not increase.
    #[error("point {0}: chainage {1} m does not increase on the point before ({2} m)")]
    NotIncreasing(usize, f64, f64),
    /// A point beyond the end of the centreline.
    #[error("point {0}: chainage {1} m runs past the centreline, which is {2:.3} m long")]
    PastTheEnd(usize, f64, f64),
}

/// Width along the fairway.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WidthProfile {
    /// `(chainage_m, width_m)`, chainage strictly increasing.
    points: Vec<[f64; 2]>,
}

impl WidthProfile {
    /// One width everywhere.
    pub fn constant(width_m: f64) -> Self {
        Self {
            points: vec![[0.0, width_m]],
        }
    }

    /// A profile through `points`, on a centreline `length_m` long.
    ///
    /// ```
    /// use fairway::geometry::width::WidthProfile;
    /// let w = WidthProfile::new(&[[0.0, 1000.0], [3000.0, 1000.0], [3500.0, 250.0]], 9000.0)?;
    /// assert_eq!(w.at_m(3250.0), 625.0);   // half way down the taper
    /// assert_eq!(w.at_m(8000.0), 250.0);   // held after the last point
    /// assert_eq!(w.min_between_m(0.0, 3100.0), 850.0);
    /// # Ok::<(), fairway::geometry::width::WidthError>(())
    /// ```
    pub fn new(points: &[[f64; 2]], length_m: f64) -> Result<Self, WidthError> {
        if points.is_empty() {
            return Err(WidthError::Empty);
        }
        for (i, &[s_m, w_m]) in points.iter().enumerate() {
            if !s_m.is_finite() || s_m < 0.0 {
                return Err(WidthError::Chainage(i, s_m));
            }
            domain::WIDTH_M
                .check(w_m)
                .map_err(|e| WidthError::Width(i, e))?;
            if i > 0 && s_m <= points[i - 1][0] {
                return Err(WidthError::NotIncreasing(i, s_m, points[i - 1][0]));
            }
            if s_m > length_m {
                return Err(WidthError::PastTheEnd(i, s_m, length_m));
            }
        }
        Ok(Self {
            points: points.to_vec(),
        })
    }

    /// The same profile seen from the other end of a centreline
    /// `length_m` long: the width at `s` is the width here at `L − s`.
    pub fn reversed(&self, length_m: f64) -> Self {
        if self.points.len() == 1 {
            return self.clone();
        }
        Self {
            points: self
                .points
                .iter()
                .rev()
                .map(|&[s_m, w_m]| [length_m - s_m, w_m])
                .collect(),
        }
    }

    /// The profile's points, `(chainage_m, width_m)`.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }

    /// Whether the width is the same everywhere.
    pub fn is_constant(&self) -> bool {
        self.points.iter().all(|p| p[1] == self.points[0][1])
    }

    /// Width at chainage `s_m`, m.
    pub fn at_m(&self, s_m: f64) -> f64 {
        let i = self.points.partition_point(|p| p[0] <= s_m);
        if i == 0 {
            return self.points[0][1];
        }
        if i == self.points.len() {
            return self.points[i - 1][1];
        }
        let ([s0, w0], [s1, w1]) = (self.points[i - 1], self.points[i]);
        w0 + (w1 - w0) * (s_m - s0) / (s1 - s0)
    }

    /// The least width on `[a_m, b_m]`, m (a linear profile has its least
    /// value at an end or at a point of the profile).
    pub fn min_between_m(&self, a_m: f64, b_m: f64) -> f64 {
        self.points
            .iter()
            .filter(|p| p[0] > a_m && p[0] < b_m)
            .map(|p| p[1])
            .fold(self.at_m(a_m).min(self.at_m(b_m)), f64::min)
    }

    /// The greatest width anywhere, m.
    pub fn max_m(&self) -> f64 {
        self.points.iter().map(|p| p[1]).fold(0.0, f64::max)
    }

    /// The least width anywhere and the first chainage where it holds.
    pub fn narrowest(&self) -> (f64, f64) {
        let mut best = (self.points[0][0], self.points[0][1]);
        for p in &self.points {
            if p[1] < best.1 {
                best = (p[0], p[1]);
            }
        }
        best
    }

    /// The largest offset `|n|` from a straight centreline at chainage
    /// `s_m` whose distance to the bank at `± w/2` is at least
    /// `clearance_m`, m. Where the bank slopes (the width changes) this is
    /// less than `w/2 − c`: the bank is nearer along its normal than across
    /// the fairway, by `√(1 + m²)` for a side slope `m`, and round each
    /// point of the profile the bank's corner is nearer still.
    ///
    /// ```
    /// use fairway::geometry::width::WidthProfile;
    /// let w = WidthProfile::new(&[[0.0, 1000.0], [1000.0, 1000.0], [1500.0, 250.0]], 9000.0)?;
    /// // On the taper the side slope is 375/500 = 0.75, so 20 m of clearance
    /// // take 20·√(1 + 0.75²) = 25 m across.
    /// assert!((w.clear_half_width_m(1250.0, 20.0) - (312.5 - 25.0)).abs() < 1e-9);
    /// assert_eq!(w.clear_half_width_m(5000.0, 20.0), 105.0);
    /// # Ok::<(), fairway::geometry::width::WidthError>(())
    /// ```
    pub fn clear_half_width_m(&self, s_m: f64, clearance_m: f64) -> f64 {
        let c = clearance_m;
        let half = |k: usize| 0.5 * self.points[k][1];
        // The profile's points within reach of s, and the segments between
        // them; the ends extend as constants.
        let lo = self.points.partition_point(|p| p[0] < s_m - c);
        let hi = self.points.partition_point(|p| p[0] <= s_m + c);
        let first = lo.saturating_sub(1);
        let last = hi.min(self.points.len() - 1);
        let mut best = 0.5 * self.at_m(s_m) - c;
        if self.points.len() == 1 {
            return best;
        }
        for k in first..=last {
            // The corner of the bank at point k: a circle of radius c.
            let ds = s_m - self.points[k][0];
            if ds.abs() < c {
                best = best.min(half(k) - (c * c - ds * ds).sqrt());
            }
            // The segment from point k to k + 1, offset inwards by c along
            // its normal, where the foot of the point lies on it.
            if k + 1 < self.points.len() {
                let (s0, s1) = (self.points[k][0], self.points[k + 1][0]);
                let (h0, h1) = (half(k), half(k + 1));
                let slope = (h1 - h0) / (s1 - s0);
                let norm = (1.0 + slope * slope).sqrt();
                let n = h0 + slope * (s_m - s0) - c * norm;
                let t = ((s_m - s0) * (s1 - s0) + (n - h0) * (h1 - h0))
                    / ((s1 - s0).powi(2) + (h1 - h0).powi(2));
                if (0.0..=1.0).contains(&t) {
                    best = best.min(n);
                }
            }
        }
        best
    }

    /// The least of [`WidthProfile::clear_half_width_m`] on `[a_m, b_m]`:
    /// it has no minimum between the ends and the profile's points.
    pub fn min_clear_half_width_m(&self, a_m: f64, b_m: f64, clearance_m: f64) -> f64 {
        self.points
            .iter()
            .filter(|p| p[0] > a_m && p[0] < b_m)
            .map(|p| self.clear_half_width_m(p[0], clearance_m))
            .fold(
                self.clear_half_width_m(a_m, clearance_m)
                    .min(self.clear_half_width_m(b_m, clearance_m)),
                f64::min,
            )
    }

    /// The first chainage from `s_m` on (up to `limit_m`) where the clear
    /// half width ([`WidthProfile::clear_half_width_m`]) falls below
    /// `offset_m`, to 1e-9 m, or `None`.
    pub fn first_closer_than_m(
        &self,
        s_m: f64,
        limit_m: f64,
        offset_m: f64,
        clearance_m: f64,
    ) -> Option<f64> {
        let fits = |x: f64| self.clear_half_width_m(x, clearance_m) >= offset_m;
        if !fits(s_m) {
            return Some(s_m);
        }
        // Between these candidates the clear half width has no minimum, so
        // from a place that fits, the first that does not is a single crossing.
        let mut a = s_m;
        let candidates = self
            .points
            .iter()
            .map(|p| p[0])
            .filter(|&x| x > s_m && x < limit_m)
            .chain(std::iter::once(limit_m));
        for b in candidates {
            if !fits(b) {
                let (mut good, mut bad) = (a, b);
                for _ in 0..64 {
                    if bad - good <= 1e-9 {
                        break;
                    }
                    let mid = 0.5 * (good + bad);
                    if fits(mid) {
                        good = mid;
                    } else {
                        bad = mid;
                    }
                }
                return Some(good);
            }
            a = b;
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_profiles_name_the_point() {
        assert_eq!(WidthProfile::new(&[], 10.0), Err(WidthError::Empty));
        assert_eq!(
            WidthProfile::new(&[[0.0, 100.0], [0.0, 50.0]], 10.0),
            Err(WidthError::NotIncreasing(1, 0.0, 0.0))
        );
        assert_eq!(
            WidthProfile::new(&[[0.0, 100.0], [20.0, 50.0]], 10.0),
            Err(WidthError::PastTheEnd(1, 20.0, 10.0))
        );
        assert!(matches!(
            WidthProfile::new(&[[0.0, -1.0]], 10.0),
            Err(WidthError::Width(0, _))
        ));
        assert_eq!(
            WidthProfile::new(&[[-1.0, 5.0]], 10.0),
            Err(WidthError::Chainage(0, -1.0))
        );
    }

    #[test]
    fn a_profile_reports_its_extremes_and_interpolates() {
        let w =
            WidthProfile::new(&[[0.0, 1000.0], [3000.0, 1000.0], [3500.0, 250.0]], 9000.0).unwrap();
        // 1000 → 250 over 500 m: 500 m wide at 3000 + 500·(500/750).
        assert!((w.at_m(3000.0 + 500.0 * 500.0 / 750.0) - 500.0).abs() < 1e-9);
        assert_eq!(w.narrowest(), (3500.0, 250.0));
        assert_eq!(w.max_m(), 1000.0);
        assert!(!w.is_constant() && WidthProfile::constant(3.0).is_constant());
        assert_eq!(w.at_m(0.0), 1000.0);
        assert_eq!(w.min_between_m(3100.0, 3400.0), w.at_m(3400.0));
    }

    #[test]
    fn the_clear_half_width_rounds_the_bank_corners() {
        let w =
            WidthProfile::new(&[[0.0, 1000.0], [1000.0, 1000.0], [1500.0, 250.0]], 9000.0).unwrap();
        let c = 55.0;
        // Upstream of the taper the sloped bank is already nearer than the
        // straight one: at 990 its offset line is 500 + 0.75·10 − 1.25·55.
        let at = w.clear_half_width_m(990.0, c);
        assert!((at - 438.75).abs() < 1e-9, "{at}");
        // Just before the taper's foot (the convex corner at (1500, 125))
        // neither segment's foot is in reach: the corner's circle,
        // 125 − √(55² − 10²).
        let foot = w.clear_half_width_m(1490.0, c);
        assert!(
            (foot - (125.0 - (55f64 * 55.0 - 100.0).sqrt())).abs() < 1e-9,
            "{foot}"
        );
        // Far upstream, the plain 500 − 55.
        assert_eq!(w.clear_half_width_m(500.0, c), 445.0);
        // On the taper, the sloped bank's normal offset: c·1.25 across.
        let mid = w.clear_half_width_m(1250.0, c);
        assert!((mid - (312.5 - 1.25 * c)).abs() < 1e-9);
        // Past the taper's foot at 1500 the bank is straight again at 125;
        // just after it the convex corner is no nearer than the bank.
        assert_eq!(w.clear_half_width_m(1600.0, c), 70.0);
        // Every answer keeps exactly c from the bank polyline: check against
        // the distance to its segments by brute force.
        let bank = [
            [-1e6, 500.0],
            [0.0, 500.0],
            [1000.0, 500.0],
            [1500.0, 125.0],
            [1e6, 125.0],
        ];
        let dist = |s: f64, n: f64| {
            bank.windows(2)
                .map(|seg| {
                    let ([x0, y0], [x1, y1]) = (seg[0], seg[1]);
                    let (dx, dy) = (x1 - x0, y1 - y0);
                    let t = (((s - x0) * dx + (n - y0) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
                    ((s - x0 - t * dx).powi(2) + (n - y0 - t * dy).powi(2)).sqrt()
                })
                .fold(f64::INFINITY, f64::min)
        };
        for k in 0..400 {
            let s = 800.0 + k as f64 * 2.0;
            let n = w.clear_half_width_m(s, c);
            assert!((dist(s, n) - c).abs() < 1e-6, "s {s}: {}", dist(s, n));
        }
        // The first place where an offset of 300 no longer keeps c.
        let x = w.first_closer_than_m(0.0, 2000.0, 300.0, c).unwrap();
        assert!((w.clear_half_width_m(x, c) - 300.0).abs() < 1e-6);
        assert!(x > 1000.0 && x < 1500.0);
        assert_eq!(w.first_closer_than_m(0.0, 900.0, 300.0, c), None);
    }
}
