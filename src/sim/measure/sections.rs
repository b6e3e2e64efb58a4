//! The time series per section (`docs/simulator.md` §5): the fairway cut
//! into sections of `measure.section_m` along its chainage, and in each
//! section and interval the flow, density and space-mean speed by Edie's
//! generalised definitions, and the ships queued there.
//!
//! Edie's definitions take a space–time cell of length `ℓ` and duration
//! `T` and the paths of the bows through it: the flow is the distance the
//! bows travelled in it over `ℓ T`, the density the time they spent in it
//! over `A T` (`A` the cell's water area), and the space-mean speed their
//! ratio. Over a cell a bow crosses at steady speed they give the count of
//! crossings per hour at any line inside, and the mean number of bows
//! present.

use serde::Serialize;

use crate::model::units::{M2_PER_KM2, SECONDS_PER_HOUR, mps_to_kn};

/// A ship moving at less than this fraction of its desired speed is
/// queued: it waits behind the ship ahead, not sails.
pub const QUEUED_SPEED_FRACTION: f64 = 0.5;

/// What one section has gathered in one interval.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SectionSums {
    /// Time bows spent in the section, s (ship-seconds).
    pub time_s: f64,
    /// Distance bows travelled in it, m.
    pub distance_m: f64,
    /// Time queued bows spent in it, s.
    pub queued_s: f64,
}

/// The sections of a fairway of `length_m`: `count` of `section_m`, the
/// last cut at the end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sections {
    /// Length of a section, m.
    pub section_m: f64,
    /// Length of the fairway, m.
    pub length_m: f64,
    /// Number of sections.
    pub count: usize,
    /// `1 / section_m`, per m: the section of a chainage by one product.
    per_section_m: f64,
}

impl Sections {
    /// Sections of `section_m` along a fairway of `length_m`.
    ///
    /// ```
    /// let s = fairway::sim::measure::sections::Sections::new(300.0, 1000.0);
    /// assert_eq!(s.count, 4);
    /// assert_eq!(s.span_m(3), (900.0, 1000.0));
    /// ```
    pub fn new(section_m: f64, length_m: f64) -> Self {
        Self {
            section_m,
            length_m,
            count: ((length_m / section_m).ceil() as usize).max(1),
            per_section_m: 1.0 / section_m,
        }
    }

    /// The section holding chainage `x_m` (the last for `x_m` at or past
    /// the end; a chainage within rounding of a boundary may fall on
    /// either side, and [`Self::add_path`] shares by the sections' spans,
    /// so nothing is lost).
    #[inline(always)]
    pub fn of(&self, x_m: f64) -> usize {
        ((x_m.max(0.0) * self.per_section_m) as usize).min(self.count - 1)
    }

    /// Where section `k` starts and ends, m.
    #[inline(always)]
    pub fn span_m(&self, k: usize) -> (f64, f64) {
        let from_m = k as f64 * self.section_m;
        (from_m, (from_m + self.section_m).min(self.length_m))
    }

    /// Adds a bow's straight path from `x0_m` to `x1_m` over `dt_s` to the
    /// interval's `cells`, each section the share of the path in it (the
    /// part past the end left out: the ship has gone). A bow that did not
    /// move spends the whole time where it is.
    ///
    /// ```
    /// use fairway::sim::measure::sections::{SectionSums, Sections};
    /// // 100 m sections; a bow from 180 m to 230 m in 10 s: 20 m and 4 s
    /// // in the second section, 30 m and 6 s in the third.
    /// let s = Sections::new(100.0, 300.0);
    /// let mut cells = [SectionSums::default(); 3];
    /// s.add_path(&mut cells, 180.0, 230.0, 10.0, false);
    /// assert_eq!((cells[1].distance_m, cells[1].time_s), (20.0, 4.0));
    /// assert_eq!((cells[2].distance_m, cells[2].time_s), (30.0, 6.0));
    /// ```
    #[inline(always)]
    pub fn add_path(
        &self,
        cells: &mut [SectionSums],
        x0_m: f64,
        x1_m: f64,
        dt_s: f64,
        queued: bool,
    ) {
        let queued_share = if queued { 1.0 } else { 0.0 };
        let k1 = self.of(x1_m);
        // Nearly always the whole path lies in the section of its end.
        let (from_m, to_m) = self.span_m(k1);
        if x1_m <= x0_m || (x0_m >= from_m && x1_m <= to_m) {
            let cell = &mut cells[k1];
            cell.time_s += dt_s;
            cell.distance_m += (x1_m - x0_m).max(0.0);
            cell.queued_s += queued_share * dt_s;
            return;
        }
        let k0 = self.of(x0_m).min(k1);
        let per_m_s = dt_s / (x1_m - x0_m);
        for (k, cell) in cells.iter_mut().enumerate().take(k1 + 1).skip(k0) {
            let (from_m, to_m) = self.span_m(k);
            let in_m = x1_m.min(to_m) - x0_m.max(from_m);
            if in_m > 0.0 {
                cell.time_s += in_m * per_m_s;
                cell.distance_m += in_m;
                cell.queued_s += queued_share * in_m * per_m_s;
            }
        }
    }
}

/// One row of `timeseries_sections.csv`: one section in one interval.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct SectionIntervalRow {
    /// `"down"` or `"up"`.
    pub direction: String,
    /// Where the section starts, m of the fairway's chainage (on a two-way
    /// fairway the up ships' sections too).
    pub from_m: f64,
    /// Where it ends, m.
    pub to_m: f64,
    /// Start of the interval, s.
    pub t_start_s: f64,
    /// End of the interval, s.
    pub t_end_s: f64,
    /// Whether the interval lies inside the measurement window.
    pub in_window: bool,
    /// Edie's flow: distance travelled over length × duration, ships/h.
    pub flow_ships_per_h: f64,
    /// Edie's density: time spent over water area × duration, per km².
    pub density_per_km2: f64,
    /// Space-mean speed, kn (empty with no bow there).
    pub space_mean_speed_kn: Option<f64>,
    /// Mean number of ships queued there (below
    /// [`QUEUED_SPEED_FRACTION`] of their desired speed).
    pub queued_mean: f64,
}

/// The rows of one direction: `cells` interval by interval (`sections.count`
/// a row), intervals of `interval_s` up to `run_end_s`, the window
/// `[start, end]`; `area_m2(from, to)` the water of a stretch in the
/// direction's own chainage, and `mirror` to give the up ships' sections
/// in the fairway's chainage.
#[allow(clippy::too_many_arguments)]
pub fn section_rows(
    direction: &str,
    sections: &Sections,
    cells: &[SectionSums],
    interval_s: f64,
    run_end_s: f64,
    (window_start_s, window_end_s): (f64, f64),
    area_m2: &dyn Fn(f64, f64) -> f64,
    mirror: bool,
) -> Vec<SectionIntervalRow> {
    let areas_m2: Vec<f64> = (0..sections.count)
        .map(|k| {
            let (from_m, to_m) = sections.span_m(k);
            area_m2(from_m, to_m)
        })
        .collect();
    cells
        .chunks(sections.count)
        .enumerate()
        .flat_map(|(i, interval)| {
            let t_start_s = i as f64 * interval_s;
            let t_end_s = ((i + 1) as f64 * interval_s).min(run_end_s);
            let duration_s = t_end_s - t_start_s;
            let areas_m2 = &areas_m2;
            interval.iter().enumerate().map(move |(k, c)| {
                let (own_from_m, own_to_m) = sections.span_m(k);
                let (from_m, to_m) = if mirror {
                    (sections.length_m - own_to_m, sections.length_m - own_from_m)
                } else {
                    (own_from_m, own_to_m)
                };
                SectionIntervalRow {
                    direction: direction.to_string(),
                    from_m,
                    to_m,
                    t_start_s,
                    t_end_s,
                    in_window: t_start_s >= window_start_s - 1e-9 && t_end_s <= window_end_s + 1e-9,
                    flow_ships_per_h: c.distance_m / (own_to_m - own_from_m) / duration_s
                        * SECONDS_PER_HOUR,
                    density_per_km2: c.time_s / areas_m2[k] / duration_s * M2_PER_KM2,
                    space_mean_speed_kn: (c.time_s > 0.0)
                        .then(|| mps_to_kn(c.distance_m / c.time_s)),
                    queued_mean: c.queued_s / duration_s,
                }
            })
        })
        .collect()
}

/// The mean number of ships queued in the sections `within` in each
/// interval of `cells` (`count` sections a row), over intervals of
/// `interval_s` up to `run_end_s`.
pub fn queued_in(
    cells: &[SectionSums],
    count: usize,
    within: std::ops::Range<usize>,
    interval_s: f64,
    run_end_s: f64,
) -> Vec<f64> {
    cells
        .chunks(count)
        .enumerate()
        .map(|(i, interval)| {
            let duration_s = ((i + 1) as f64 * interval_s).min(run_end_s) - i as f64 * interval_s;
            interval[within.clone()]
                .iter()
                .map(|c| c.queued_s)
                .sum::<f64>()
                / duration_s
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_path_over_several_sections_is_shared_by_length_and_stops_at_the_end() {
        // 100 m sections of a 250 m fairway: [0,100], [100,200], [200,250].
        // A bow from 50 m to 300 m in 25 s (10 m/s): 50 m in the first,
        // 100 m in the second, 50 m in the last (5 s each 50 m); the 50 m
        // past the end is gone.
        let s = Sections::new(100.0, 250.0);
        assert_eq!(s.count, 3);
        let mut cells = [SectionSums::default(); 3];
        s.add_path(&mut cells, 50.0, 300.0, 25.0, true);
        let got: Vec<(f64, f64, f64)> = cells
            .iter()
            .map(|c| (c.distance_m, c.time_s, c.queued_s))
            .collect();
        assert_eq!(
            got,
            [(50.0, 5.0, 5.0), (100.0, 10.0, 10.0), (50.0, 5.0, 5.0)]
        );
        // A bow standing at 120 m spends the step there, not queued here.
        s.add_path(&mut cells, 120.0, 120.0, 6.0, false);
        assert_eq!((cells[1].time_s, cells[1].queued_s), (16.0, 10.0));
        // Within one section, to the end exactly.
        s.add_path(&mut cells, 210.0, 250.0, 4.0, false);
        assert_eq!((cells[2].distance_m, cells[2].time_s), (90.0, 9.0));
    }

    #[test]
    fn rows_give_edie_flow_density_and_speed_by_hand() {
        // Two 500 m sections 200 m wide (0.1 km² each), intervals of 300 s.
        // Interval 0, section 0: bows travelled 1 500 m in 600 s
        // (two bows present on average, 3 crossings' worth of distance):
        // flow 1 500 / 500 / 300 × 3 600 = 36 ships/h; density 600 / 0.1 km²
        // / 300 = 20 per km²; speed 2.5 m/s = 4.8596 kn; 150 s queued over
        // 300 s = 0.5 ships.
        let s = Sections::new(500.0, 1000.0);
        let mut cells = vec![SectionSums::default(); 4];
        cells[0] = SectionSums {
            time_s: 600.0,
            distance_m: 1500.0,
            queued_s: 150.0,
        };
        // Interval 1 is cut at 450 s: 150 s long.
        cells[3].time_s = 30.0;
        let area = |a: f64, b: f64| (b - a) * 200.0;
        let rows = section_rows(
            "down",
            &s,
            &cells,
            300.0,
            450.0,
            (300.0, 450.0),
            &area,
            false,
        );
        assert_eq!(rows.len(), 4);
        let r = &rows[0];
        assert_eq!(
            (r.from_m, r.to_m, r.t_start_s, r.t_end_s),
            (0.0, 500.0, 0.0, 300.0)
        );
        assert!((r.flow_ships_per_h - 36.0).abs() < 1e-12);
        assert!((r.density_per_km2 - 20.0).abs() < 1e-12);
        assert!((r.space_mean_speed_kn.unwrap() - 4.859611).abs() < 1e-6);
        assert_eq!((r.queued_mean, r.in_window), (0.5, false));
        // A bow standing in section 1 for 30 s of the cut interval.
        let r = &rows[3];
        assert_eq!(
            (r.t_end_s, r.in_window, r.flow_ships_per_h),
            (450.0, true, 0.0)
        );
        assert!((r.density_per_km2 - 30.0 / 0.1 / 150.0).abs() < 1e-12);
        assert_eq!(r.space_mean_speed_kn, Some(0.0));
        assert_eq!(rows[1].space_mean_speed_kn, None);
        // Mirrored for the up ships: their first section is the fairway's last.
        let up = section_rows("up", &s, &cells, 300.0, 450.0, (300.0, 450.0), &area, true);
        assert_eq!((up[0].from_m, up[0].to_m), (500.0, 1000.0));
        assert_eq!(queued_in(&cells, 2, 0..2, 300.0, 450.0), [0.5, 0.0]);
        assert_eq!(queued_in(&cells, 2, 1..2, 300.0, 450.0), [0.0, 0.0]);
    }
}
