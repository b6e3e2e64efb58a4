//! From AIS reports to tracks on a common time grid (`docs/simulator.md`
//! §8.2).
//!
//! 1. Each row is read as it streams past, dropped if it is malformed, has
//!    no position or heading, is not a ship, lies outside `--area` or is
//!    slower than `--min-sog-kn`; otherwise kept, 40 bytes a report.
//! 2. Each ship's reports are sorted by time. Repeated times, isolated
//!    spikes and jumps further than [`MAX_SPEED_KN`] allows (plus
//!    [`POSITION_NOISE_M`]) are dropped; a jump also ends the track there.
//!    Ships without a length, of a type not asked for, or outside the
//!    length class are dropped whole.
//! 3. Each track is interpolated linearly (position, speed; heading on the
//!    circle) at the multiples of `--sample-s`, never across a gap longer
//!    than `--max-gap-s`, and projected into a local metric frame about the
//!    area's centroid (else the reports' mean position) by the azimuthal
//!    equidistant projection. The bow lies `A` ahead of the antenna where
//!    the file gives `A` (DMA), else half the length (the antenna taken
//!    amidships). `Lpp` comes from the length overall by Table 3.

use std::collections::{BTreeMap, HashMap};
use std::io::Read;

use geo::{Centroid, Contains};

use super::ais::{Columns, Drop, Format, Report, ShipType};
use super::tracks::TrackPoint;
use super::{Class, ObserveError};
use crate::geometry::lonlat::LocalFrame;
use crate::model::traffic::loa::lpp_from_loa;
use crate::model::units::MPS_PER_KN;

/// The fastest a ship is taken to sail between two reports, kn.
pub const MAX_SPEED_KN: f64 = 60.0;
/// Position noise allowed on top of [`MAX_SPEED_KN`], m.
pub const POSITION_NOISE_M: f64 = 100.0;
/// Most reports kept (after the filters on rows): 40 bytes each, 2 GB.
pub const MAX_REPORTS: usize = 50_000_000;

/// How AIS reports are filtered and sampled.
#[derive(Debug, Clone, PartialEq)]
pub struct AisOptions {
    /// The sample grid's step, s.
    pub sample_s: f64,
    /// Longest gap between two reports interpolated across, s.
    pub max_gap_s: f64,
    /// Keep only reports inside this area (lon/lat).
    pub area: Option<geo::MultiPolygon<f64>>,
    /// Keep only reports at or above this speed over ground, kn.
    pub min_sog_kn: f64,
    /// Keep only ships whose `Lpp` lies in this class, m.
    pub lpp_class: Option<Class>,
    /// Keep only ships of these types.
    pub ship_types: Option<Vec<ShipType>>,
}

impl Default for AisOptions {
    /// Samples every 30 s, gaps up to 180 s (the longest interval at which
    /// a ship under way reports), ships from 2 kn (under way, not moored).
    fn default() -> Self {
        Self {
            sample_s: 30.0,
            max_gap_s: 180.0,
            area: None,
            min_sog_kn: 2.0,
            lpp_class: None,
            ship_types: None,
        }
    }
}

/// One ship as used.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ShipSummary {
    /// MMSI.
    pub mmsi: u64,
    /// Length overall, m (as reported).
    pub loa_m: f64,
    /// Length between perpendiculars, m (Table 3).
    pub lpp_m: f64,
    /// Its type.
    pub ship_type: ShipType,
    /// Median speed over ground of its reports used, kn.
    pub speed_kn: f64,
    /// Its reports used.
    pub reports: u64,
}

/// What reading an AIS file found.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AisSummary {
    /// The archive.
    pub format: Format,
    /// Data rows read.
    pub reports_read: u64,
    /// Reports in the tracks used.
    pub reports_used: u64,
    /// Rows and reports dropped, by reason.
    pub dropped: BTreeMap<Drop, u64>,
    /// The first line dropped for each reason.
    pub first_line: BTreeMap<Drop, u64>,
    /// The local frame.
    pub frame: Option<LocalFrame>,
    /// The ships used, by MMSI.
    pub ships: Vec<ShipSummary>,
    /// Track samples made.
    pub samples: u64,
    /// The farthest sample from the frame's origin, m.
    pub max_extent_m: f64,
}

impl AisSummary {
    fn drop(&mut self, reason: Drop, line: u64, count: u64) {
        *self.dropped.entry(reason).or_default() += count;
        self.first_line.entry(reason).or_insert(line);
    }

    /// One warning per reason for dropping, naming its first line.
    pub fn warnings(&self, source_name: &str) -> Vec<String> {
        self.dropped
            .iter()
            .map(|(reason, n)| {
                format!(
                    "{source_name}:{}: {n} report{} dropped: {} (this line is the first)",
                    self.first_line[reason],
                    if *n == 1 { "" } else { "s" },
                    reason.describe()
                )
            })
            .collect()
    }
}

/// A kept report: time, position, speed, heading and line (40 bytes).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Fix {
    t_s: i64,
    lon_deg: f64,
    lat_deg: f64,
    sog_kn: f32,
    heading_deg: f32,
    line: u64,
}

#[derive(Debug, Default)]
struct Ship {
    fixes: Vec<Fix>,
    loa_m: f64,
    to_bow_m: f64,
    ship_type: Option<ShipType>,
}

/// Distance between two positions on a sphere of the mean earth radius, m:
/// enough to tell a jump.
fn rough_distance_m(a: &Fix, b: &Fix) -> f64 {
    const EARTH_RADIUS_M: f64 = 6_371_008.8;
    let (p1, p2) = (a.lat_deg.to_radians(), b.lat_deg.to_radians());
    let dp = p2 - p1;
    let dl = (b.lon_deg - a.lon_deg).to_radians();
    let h = (dp / 2.0).sin().powi(2) + p1.cos() * p2.cos() * (dl / 2.0).sin().powi(2);
    2.0 * EARTH_RADIUS_M * h.sqrt().min(1.0).asin()
}

/// Whether `b` lies further from `a` than a ship could have sailed.
fn jumps(a: &Fix, b: &Fix) -> bool {
    let dt_s = (b.t_s - a.t_s).abs() as f64;
    rough_distance_m(a, b) > MAX_SPEED_KN * MPS_PER_KN * dt_s + POSITION_NOISE_M
}

/// `a + f (b − a)` of two headings, on the shorter arc, degrees in [0, 360).
fn lerp_heading_deg(a: f64, b: f64, f: f64) -> f64 {
    let d = (b - a + 540.0).rem_euclid(360.0) - 180.0;
    (a + f * d).rem_euclid(360.0)
}

/// Reads AIS rows from `reader` (the header first), calling `progress`
/// every so many rows, and returns the tracks on the sample grid.
pub fn read_ais(
    source_name: &str,
    reader: impl Read,
    options: &AisOptions,
    progress: &mut dyn FnMut(u64),
) -> Result<(Vec<TrackPoint>, AisSummary), ObserveError> {
    let malformed = |line: u64, message: String| ObserveError::Malformed {
        source_name: source_name.to_string(),
        line,
        message,
    };
    let mut csv = csv::ReaderBuilder::new().flexible(true).from_reader(reader);
    let header = csv.headers().map_err(|e| malformed(1, e.to_string()))?;
    let columns = Columns::from_header(&header.iter().collect::<Vec<_>>())
        .map_err(|message| malformed(1, message))?;
    let mut summary = AisSummary {
        format: columns.format,
        reports_read: 0,
        reports_used: 0,
        dropped: BTreeMap::new(),
        first_line: BTreeMap::new(),
        frame: None,
        ships: Vec::new(),
        samples: 0,
        max_extent_m: 0.0,
    };
    let mut ships: HashMap<u64, Ship> = HashMap::new();
    let mut kept = 0usize;
    let (mut sum_lon, mut sum_lat) = (0.0, 0.0);
    let mut record = csv::StringRecord::new();
    loop {
        let line = csv.position().line();
        match csv.read_record(&mut record) {
            Ok(false) => break,
            Ok(true) => {}
            Err(e) if matches!(e.kind(), csv::ErrorKind::Io(_)) => {
                return Err(ObserveError::Io {
                    path: source_name.to_string(),
                    message: e.to_string(),
                });
            }
            Err(_) => {
                summary.reports_read += 1;
                summary.drop(Drop::Malformed, line, 1);
                continue;
            }
        }
        summary.reports_read += 1;
        if summary.reports_read.is_multiple_of(1 << 16) {
            progress(summary.reports_read);
        }
        let report: Report = match columns.report(&record) {
            Ok(r) => r,
            Err(reason) => {
                summary.drop(reason, line, 1);
                continue;
            }
        };
        if let Some(area) = &options.area
            && !area.contains(&geo::Point::new(report.lon_deg, report.lat_deg))
        {
            summary.drop(Drop::OutsideArea, line, 1);
            continue;
        }
        if options.min_sog_kn > 0.0
            && (report.sog_kn.is_nan() || report.sog_kn < options.min_sog_kn)
        {
            summary.drop(Drop::Slow, line, 1);
            continue;
        }
        if kept >= MAX_REPORTS {
            return Err(malformed(
                line,
                format!(
                    "more than {MAX_REPORTS} reports pass the filters; keep one waterway with --area"
                ),
            ));
        }
        kept += 1;
        sum_lon += report.lon_deg;
        sum_lat += report.lat_deg;
        let ship = ships.entry(report.mmsi).or_insert_with(|| Ship {
            loa_m: f64::NAN,
            to_bow_m: f64::NAN,
            ..Ship::default()
        });
        if report.loa_m.is_finite() {
            ship.loa_m = report.loa_m;
        }
        if report.to_bow_m.is_finite() {
            ship.to_bow_m = report.to_bow_m;
        }
        if report.ship_type != ShipType::Unknown || ship.ship_type.is_none() {
            ship.ship_type = Some(report.ship_type);
        }
        ship.fixes.push(Fix {
            t_s: report.t_s,
            lon_deg: report.lon_deg,
            lat_deg: report.lat_deg,
            sog_kn: report.sog_kn as f32,
            heading_deg: report.heading_deg as f32,
            line,
        });
    }
    progress(summary.reports_read);
    if kept == 0 {
        return Ok((Vec::new(), summary));
    }
    let frame = match options.area.as_ref().and_then(|a| a.centroid()) {
        Some(c) => LocalFrame::new(c.x(), c.y()),
        None => LocalFrame::new(sum_lon / kept as f64, sum_lat / kept as f64),
    };
    summary.frame = Some(frame);
    let mut by_mmsi: Vec<(u64, Ship)> = ships.into_iter().collect();
    by_mmsi.sort_by_key(|(mmsi, _)| *mmsi);
    let mut points = Vec::new();
    for (mmsi, ship) in by_mmsi {
        track(mmsi, ship, options, &frame, &mut summary, &mut points);
    }
    summary.samples = points.len() as u64;
    Ok((points, summary))
}

/// The clean track of one ship, sampled and projected into `points`.
fn track(
    mmsi: u64,
    mut ship: Ship,
    options: &AisOptions,
    frame: &LocalFrame,
    summary: &mut AisSummary,
    points: &mut Vec<TrackPoint>,
) {
    let first_line = ship.fixes.iter().map(|f| f.line).min().unwrap_or(0);
    let all = ship.fixes.len() as u64;
    if !ship.loa_m.is_finite() {
        summary.drop(Drop::NoLength, first_line, all);
        return;
    }
    let lpp_m = lpp_from_loa(ship.loa_m);
    if options.lpp_class.is_some_and(|c| !c.contains(lpp_m)) {
        summary.drop(Drop::LppClass, first_line, all);
        return;
    }
    let ship_type = ship.ship_type.unwrap_or(ShipType::Unknown);
    if let Some(types) = &options.ship_types
        && !types.contains(&ship_type)
    {
        summary.drop(Drop::ShipType, first_line, all);
        return;
    }
    ship.fixes.sort_by_key(|f| (f.t_s, f.line));
    let mut fixes: Vec<Fix> = Vec::with_capacity(ship.fixes.len());
    for f in ship.fixes {
        if fixes.last().is_some_and(|last: &Fix| last.t_s == f.t_s) {
            summary.drop(Drop::Repeat, f.line, 1);
        } else {
            fixes.push(f);
        }
    }
    // Isolated spikes: far from both neighbours, which agree with each other.
    let spike = |i: usize| {
        i > 0
            && i + 1 < fixes.len()
            && jumps(&fixes[i - 1], &fixes[i])
            && jumps(&fixes[i], &fixes[i + 1])
            && !jumps(&fixes[i - 1], &fixes[i + 1])
    };
    let spikes: Vec<bool> = (0..fixes.len()).map(spike).collect();
    let mut segments: Vec<Vec<Fix>> = vec![Vec::new()];
    for (f, is_spike) in fixes.iter().zip(spikes) {
        if is_spike {
            summary.drop(Drop::Jump, f.line, 1);
            continue;
        }
        let segment = segments.last_mut().expect("one segment");
        match segment.last() {
            Some(last) if jumps(last, f) => {
                summary.drop(Drop::Jump, f.line, 1);
                segments.push(vec![*f]);
            }
            _ => segment.push(*f),
        }
    }
    let used: u64 = segments.iter().map(|s| s.len() as u64).sum();
    if used == 0 {
        return;
    }
    summary.reports_used += used;
    let mut speeds: Vec<f32> = segments
        .iter()
        .flatten()
        .map(|f| f.sog_kn)
        .filter(|s| s.is_finite())
        .collect();
    speeds.sort_by(f32::total_cmp);
    summary.ships.push(ShipSummary {
        mmsi,
        loa_m: ship.loa_m,
        lpp_m,
        ship_type,
        speed_kn: speeds
            .get(speeds.len() / 2)
            .map_or(f64::NAN, |s| f64::from(*s)),
        reports: used,
    });
    let to_bow_m = if ship.to_bow_m.is_finite() {
        ship.to_bow_m
    } else {
        0.5 * ship.loa_m
    };
    let step = options.sample_s;
    for segment in &segments {
        let bridged = |i: usize| {
            segment
                .get(i + 1)
                .is_some_and(|b| (b.t_s - segment[i].t_s) as f64 <= options.max_gap_s)
        };
        for i in 0..segment.len().saturating_sub(1) {
            let (a, b) = (segment[i], segment[i + 1]);
            if !bridged(i) {
                continue;
            }
            let dt_s = (b.t_s - a.t_s) as f64;
            // A grid time at `b` belongs to the next interval, unless none
            // follows.
            let closes = !bridged(i + 1);
            let mut k = (a.t_s as f64 / step).ceil();
            loop {
                let t_s = k * step;
                if t_s > b.t_s as f64 || (t_s == b.t_s as f64 && !closes) {
                    break;
                }
                let f = (t_s - a.t_s as f64) / dt_s;
                let lon = a.lon_deg + f * (b.lon_deg - a.lon_deg);
                let lat = a.lat_deg + f * (b.lat_deg - a.lat_deg);
                let sog = f64::from(a.sog_kn) + f * f64::from(b.sog_kn - a.sog_kn);
                let heading =
                    lerp_heading_deg(f64::from(a.heading_deg), f64::from(b.heading_deg), f);
                let p = frame.to_local(lon, lat);
                summary.max_extent_m = summary.max_extent_m.max(p.xy_m[0].hypot(p.xy_m[1]));
                // Clockwise from the frame's north, then from +x towards +y.
                let bearing = (heading + p.rotation_deg).to_radians();
                points.push(TrackPoint {
                    t_s,
                    ship_id: mmsi,
                    x_m: p.xy_m[0] + to_bow_m * bearing.sin(),
                    y_m: p.xy_m[1] + to_bow_m * bearing.cos(),
                    heading_deg: (90.0 - (heading + p.rotation_deg)).rem_euclid(360.0),
                    lpp_m,
                    speed_kn: sog,
                });
                k += 1.0;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_are_interpolated_on_the_shorter_arc() {
        assert_eq!(lerp_heading_deg(350.0, 10.0, 0.5), 0.0);
        assert_eq!(lerp_heading_deg(10.0, 350.0, 0.25), 5.0);
        assert_eq!(lerp_heading_deg(90.0, 180.0, 0.5), 135.0);
    }

    #[test]
    fn a_jump_is_judged_against_sixty_knots_and_the_noise() {
        let fix = |t_s: i64, lat_deg: f64| Fix {
            t_s,
            lon_deg: 0.0,
            lat_deg,
            sog_kn: 10.0,
            heading_deg: 0.0,
            line: 2,
        };
        // 0.01° of latitude ≈ 1 112 m; in 30 s a ship at 60 kn sails 926 m,
        // with the noise 1 026 m: a jump. In 40 s (1 335 m): not.
        assert!(jumps(&fix(0, 0.0), &fix(30, 0.01)));
        assert!(!jumps(&fix(0, 0.0), &fix(40, 0.01)));
        assert!((rough_distance_m(&fix(0, 0.0), &fix(0, 0.01)) - 1111.95).abs() < 0.1);
    }
}
