//! From AIS reports to tracks on a common time grid, and their pairs
//! (`docs/simulator.md` §8.2).
//!
//! 1. Each row is read as it streams past, dropped if it is malformed, has
//!    no position or heading, is not a ship, lies outside `--area`, has no
//!    speed when `--min-sog-kn` asks for one or is slower, or comes from a
//!    ship that has not given its length by then, is outside the length
//!    class or of a type not asked for; otherwise kept, 40 bytes a report.
//! 2. Each ship's reports are put in order of time. Repeated times and
//!    isolated spikes (further from both neighbours than [`MAX_SPEED_KN`]
//!    and [`POSITION_NOISE_M`] allow, the neighbours agreeing, the next
//!    within the longest gap) are dropped; any other such jump breaks the
//!    track there.
//! 3. Each track is interpolated linearly (position, speed; heading on the
//!    circle) at the multiples of `--sample-s`, never across a gap longer
//!    than `--max-gap-s`, and projected into a local metric frame about the
//!    area's centroid (else the first report kept) by the azimuthal
//!    equidistant projection. The bow lies `A` ahead of the antenna where
//!    the file gives `A` (DMA), else half the length (the antenna taken
//!    amidships). `Lpp` comes from the length overall by Table 3.
//! 4. The samples of each grid time are paired once no report to come can
//!    change them.
//!
//! A file in time order (to within `--max-gap-s`) is cleaned and paired as
//! it streams past: memory holds the last few minutes of reports, each
//! ship's speed histogram and the pairs. A report out of order by more
//! starts the reading again with every report kept to the end: the same
//! result, in memory that grows with the file.

use std::collections::BTreeMap;
use std::sync::atomic::Ordering;

use geo::{Centroid, Contains};

use super::ais::{Columns, Drop, Format, Report, ShipType};
use super::source::Source;
use super::tracks::{TrackPoint, pairs};
use super::{Class, ObserveError, Pair};
use crate::geometry::lonlat::LocalFrame;
use crate::model::traffic::loa::lpp_from_loa;
use crate::model::units::MPS_PER_KN;

/// The fastest a ship is taken to sail between two reports, kn.
pub const MAX_SPEED_KN: f64 = 60.0;
/// Position noise allowed on top of [`MAX_SPEED_KN`], m.
pub const POSITION_NOISE_M: f64 = 100.0;
/// Most reports kept (after the filters on rows) from a file not in time
/// order: 40 bytes each, 2 GB.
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
    /// Median speed over ground of its reports used, kn (the centre of its
    /// 0.1 kn bin).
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
    /// Jumps (not spikes) after which a track starts again.
    pub track_breaks: u64,
    /// Whether the file was read as a stream (in time order), not kept
    /// whole.
    pub streamed: bool,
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

/// Speeds over ground in bins of 0.1 kn up to [`MAX_SPEED_KN`]: a ship's
/// median in bounded memory.
#[derive(Debug, Clone, Default)]
struct SpeedHistogram {
    counts: Vec<u32>,
    n: u64,
}

impl SpeedHistogram {
    const BIN_KN: f64 = 0.1;

    fn add(&mut self, sog_kn: f32) {
        if !sog_kn.is_finite() {
            return;
        }
        let bins = (MAX_SPEED_KN / Self::BIN_KN) as usize;
        if self.counts.is_empty() {
            self.counts = vec![0; bins];
        }
        let bin = ((f64::from(sog_kn) / Self::BIN_KN) as usize).min(bins - 1);
        self.counts[bin] += 1;
        self.n += 1;
    }

    /// The centre of the bin holding the median, kn (NaN when empty).
    fn median_kn(&self) -> f64 {
        let mut seen = 0;
        for (bin, &c) in self.counts.iter().enumerate() {
            seen += u64::from(c);
            if 2 * seen > self.n {
                return (bin as f64 + 0.5) * Self::BIN_KN;
            }
        }
        f64::NAN
    }
}

/// One ship while its rows stream past.
#[derive(Debug)]
struct Ship {
    loa_m: f64,
    to_bow_m: f64,
    ship_type: ShipType,
    /// Fixes not yet cleaned, in order of time (then line).
    pending: Vec<Fix>,
    /// The cleaner: the fix before the held one, the held one (waiting for
    /// its successor to tell whether it is a spike), the last one kept.
    before: Option<Fix>,
    held: Option<Fix>,
    kept: Option<Fix>,
    /// Whether the interval that ended at `kept` was sampled.
    bridged: bool,
    speeds: SpeedHistogram,
    used: u64,
}

impl Ship {
    fn new() -> Self {
        Self {
            loa_m: f64::NAN,
            to_bow_m: f64::NAN,
            ship_type: ShipType::Unknown,
            pending: Vec::new(),
            before: None,
            held: None,
            kept: None,
            bridged: false,
            speeds: SpeedHistogram::default(),
            used: 0,
        }
    }
}

/// Where the ships' samples go, and what is counted on the way.
struct Sink<'a> {
    options: &'a AisOptions,
    frame: LocalFrame,
    summary: AisSummary,
    /// Samples by grid time (the index `k` of `k · sample_s`).
    samples: BTreeMap<i64, Vec<TrackPoint>>,
    /// Pairs of the grid times settled so far.
    pairs: Vec<Pair>,
}

impl Sink<'_> {
    /// The samples at the grid times in `[a, b]` (`from_a`) or `(a, b]`.
    fn sample(&mut self, mmsi: u64, ship: &Ship, a: &Fix, b: &Fix, from_a: bool) {
        let step = self.options.sample_s;
        let dt_s = (b.t_s - a.t_s) as f64;
        let lpp_m = lpp_from_loa(ship.loa_m);
        let to_bow_m = if ship.to_bow_m.is_finite() {
            ship.to_bow_m
        } else {
            0.5 * ship.loa_m
        };
        let mut k = (a.t_s as f64 / step).ceil() as i64;
        loop {
            let t_s = k as f64 * step;
            if t_s > b.t_s as f64 {
                break;
            }
            if t_s == a.t_s as f64 && !from_a {
                k += 1;
                continue;
            }
            let f = (t_s - a.t_s as f64) / dt_s;
            let lon = a.lon_deg + f * (b.lon_deg - a.lon_deg);
            let lat = a.lat_deg + f * (b.lat_deg - a.lat_deg);
            let sog = f64::from(a.sog_kn) + f * f64::from(b.sog_kn - a.sog_kn);
            let heading = lerp_heading_deg(f64::from(a.heading_deg), f64::from(b.heading_deg), f);
            let p = self.frame.to_local(lon, lat);
            self.summary.max_extent_m = self.summary.max_extent_m.max(p.xy_m[0].hypot(p.xy_m[1]));
            // Clockwise from the frame's north, then from +x towards +y.
            let bearing = (heading + p.rotation_deg).to_radians();
            self.samples.entry(k).or_default().push(TrackPoint {
                t_s,
                ship_id: mmsi,
                x_m: p.xy_m[0] + to_bow_m * bearing.sin(),
                y_m: p.xy_m[1] + to_bow_m * bearing.cos(),
                heading_deg: (90.0 - (heading + p.rotation_deg)).rem_euclid(360.0),
                lpp_m,
                speed_kn: sog,
            });
            self.summary.samples += 1;
            k += 1;
        }
    }

    /// A clean fix `b` of `ship`: sampled from the one kept before, unless
    /// the gap is too long or the track broke.
    fn keep(&mut self, mmsi: u64, ship: &mut Ship, b: Fix, broke: bool) {
        ship.used += 1;
        ship.speeds.add(b.sog_kn);
        match ship.kept {
            Some(a) if !broke && ((b.t_s - a.t_s) as f64) <= self.options.max_gap_s => {
                let from_a = !ship.bridged;
                self.sample(mmsi, ship, &a, &b, from_a);
                ship.bridged = true;
            }
            _ => ship.bridged = false,
        }
        ship.kept = Some(b);
    }

    /// Decides the held fix of `ship` now that its successor `next` is
    /// known (`None`: none within the longest gap): a spike is dropped, a
    /// jump from the last fix kept breaks the track.
    fn decide(&mut self, mmsi: u64, ship: &mut Ship, next: Option<&Fix>) {
        let Some(h) = ship.held.take() else {
            return;
        };
        let next = next.filter(|n| ((n.t_s - h.t_s) as f64) <= self.options.max_gap_s);
        let spike = match (ship.before, next) {
            (Some(p), Some(n)) => jumps(&p, &h) && jumps(&h, n) && !jumps(&p, n),
            _ => false,
        };
        ship.before = Some(h);
        if spike {
            self.summary.drop(Drop::Jump, h.line, 1);
            return;
        }
        let broke = ship.kept.is_some_and(|k| jumps(&k, &h));
        if broke {
            self.summary.track_breaks += 1;
        }
        self.keep(mmsi, ship, h, broke);
    }

    /// Cleans `ship`'s pending fixes before `until_s`, and decides its held
    /// fix if no successor can come within the longest gap.
    fn advance(&mut self, mmsi: u64, ship: &mut Ship, until_s: f64) {
        let ready = ship.pending.partition_point(|f| (f.t_s as f64) < until_s);
        // By index, without a copy of the ready fixes: this runs for every
        // ship at every grid step.
        for i in 0..ready {
            let f = ship.pending[i];
            if ship.held.is_some_and(|h| h.t_s == f.t_s) {
                self.summary.drop(Drop::Repeat, f.line, 1);
                continue;
            }
            self.decide(mmsi, ship, Some(&f));
            ship.held = Some(f);
        }
        ship.pending.drain(..ready);
        if ship
            .held
            .is_some_and(|h| h.t_s as f64 + self.options.max_gap_s < until_s)
        {
            self.decide(mmsi, ship, None);
        }
    }
}

/// Cleans every ship's fixes before `until_s` and pairs the grid times no
/// fix to come can change: a sample at `t` comes from a fix at most one
/// gap after `t`, decided at most one gap after that.
fn settle(ships: &mut BTreeMap<u64, Ship>, sink: &mut Sink, until_s: f64) {
    for (&mmsi, ship) in ships.iter_mut() {
        sink.advance(mmsi, ship, until_s);
    }
    let step = sink.options.sample_s;
    let horizon_s = until_s - 2.0 * sink.options.max_gap_s;
    while let Some(entry) = sink.samples.first_entry() {
        if (*entry.key() as f64) * step >= horizon_s {
            break;
        }
        let group = entry.remove();
        sink.pairs.extend(pairs(&group));
    }
}

/// Reads AIS rows from the source `open` gives (the header first), calling
/// `progress(bytes_read, file_bytes)` every so many rows, and returns the
/// tracks' pairs.
///
/// Rows are cleaned and paired as they stream past when the file is in
/// time order (to within `--max-gap-s`; both archives' daily files are):
/// memory then holds only the reports of the last few minutes and each
/// ship's speed histogram. A report older than that starts the reading
/// again, keeping every report until the end, which gives the same result.
pub fn read_ais(
    source_name: &str,
    open: &mut dyn FnMut() -> Result<Source, ObserveError>,
    options: &AisOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<(Vec<Pair>, AisSummary), ObserveError> {
    match read_pass(source_name, open()?, options, true, progress)? {
        Some(done) => Ok(done),
        None => Ok(read_pass(source_name, open()?, options, false, progress)?
            .expect("a pass that keeps every report always ends")),
    }
}

/// One pass over the file: streaming (`None` if the file turns out not to
/// be in time order), or keeping every report to the end.
fn read_pass(
    source_name: &str,
    source: Source,
    options: &AisOptions,
    streaming: bool,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<Option<(Vec<Pair>, AisSummary)>, ObserveError> {
    let malformed = |line: u64, message: String| ObserveError::Malformed {
        source_name: source_name.to_string(),
        line,
        message,
    };
    let (bytes_read, file_bytes) = (source.bytes_read.clone(), source.file_bytes);
    let mut csv = csv::ReaderBuilder::new()
        .flexible(true)
        .from_reader(source.reader);
    let header = csv.headers().map_err(|e| malformed(1, e.to_string()))?;
    let columns = Columns::from_header(&header.iter().collect::<Vec<_>>())
        .map_err(|message| malformed(1, message))?;
    let mut sink = Sink {
        options,
        // Set from the area, or the first report kept.
        frame: LocalFrame::new(0.0, 0.0),
        summary: AisSummary {
            format: columns.format,
            reports_read: 0,
            reports_used: 0,
            dropped: BTreeMap::new(),
            first_line: BTreeMap::new(),
            track_breaks: 0,
            frame: None,
            ships: Vec::new(),
            samples: 0,
            max_extent_m: 0.0,
            streamed: streaming,
        },
        samples: BTreeMap::new(),
        pairs: Vec::new(),
    };
    let mut ships: BTreeMap<u64, Ship> = BTreeMap::new();
    let mut kept = 0usize;
    let mut latest_s = f64::NEG_INFINITY;
    let mut cleaned_until_s = f64::NEG_INFINITY;
    let mut record = csv::StringRecord::new();
    loop {
        let summary = &mut sink.summary;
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
            progress(bytes_read.load(Ordering::Relaxed), file_bytes);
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
        if options.min_sog_kn > 0.0 {
            let reason = if report.sog_kn.is_nan() {
                Some(Drop::NoSpeed)
            } else {
                (report.sog_kn < options.min_sog_kn).then_some(Drop::Slow)
            };
            if let Some(reason) = reason {
                summary.drop(reason, line, 1);
                continue;
            }
        }
        // What the ship has said of itself so far, on this row or before.
        let ship = ships.entry(report.mmsi).or_insert_with(Ship::new);
        if report.loa_m.is_finite() {
            ship.loa_m = report.loa_m;
        }
        if report.to_bow_m.is_finite() {
            ship.to_bow_m = report.to_bow_m;
        }
        if report.ship_type != ShipType::Unknown {
            ship.ship_type = report.ship_type;
        }
        let refused = if !ship.loa_m.is_finite() {
            Some(Drop::NoLength)
        } else if options
            .lpp_class
            .is_some_and(|c| !c.contains(lpp_from_loa(ship.loa_m)))
        {
            Some(Drop::LppClass)
        } else if options
            .ship_types
            .as_ref()
            .is_some_and(|types| !types.contains(&ship.ship_type))
        {
            Some(Drop::ShipType)
        } else {
            None
        };
        if let Some(reason) = refused {
            summary.drop(reason, line, 1);
            continue;
        }
        let t_s = report.t_s as f64;
        if streaming && t_s < cleaned_until_s {
            // Out of time order by more than the slack: start again.
            return Ok(None);
        }
        if kept >= MAX_REPORTS && !streaming {
            return Err(malformed(
                line,
                format!(
                    "more than {MAX_REPORTS} reports pass the filters and the file is not in \
                     time order; sort it by time, or keep one waterway with --area"
                ),
            ));
        }
        if kept == 0 {
            sink.frame = match options.area.as_ref().and_then(|a| a.centroid()) {
                Some(c) => LocalFrame::new(c.x(), c.y()),
                None => LocalFrame::new(report.lon_deg, report.lat_deg),
            };
            summary.frame = Some(sink.frame);
        }
        kept += 1;
        let fix = Fix {
            t_s: report.t_s,
            lon_deg: report.lon_deg,
            lat_deg: report.lat_deg,
            sog_kn: report.sog_kn as f32,
            heading_deg: report.heading_deg as f32,
            line,
        };
        let at = ship
            .pending
            .partition_point(|f| (f.t_s, f.line) <= (fix.t_s, fix.line));
        ship.pending.insert(at, fix);
        latest_s = latest_s.max(t_s);
        // Every grid step, clean what no report to come can change (up to
        // the longest gap out of order) and pair what is settled.
        if streaming && latest_s - options.max_gap_s >= cleaned_until_s + options.sample_s {
            cleaned_until_s = latest_s - options.max_gap_s;
            settle(&mut ships, &mut sink, cleaned_until_s);
        }
    }
    progress(bytes_read.load(Ordering::Relaxed), file_bytes);
    settle(&mut ships, &mut sink, f64::INFINITY);
    let Sink {
        mut summary, pairs, ..
    } = sink;
    for (mmsi, ship) in ships {
        if ship.used == 0 {
            continue;
        }
        summary.reports_used += ship.used;
        summary.ships.push(ShipSummary {
            mmsi,
            loa_m: ship.loa_m,
            lpp_m: lpp_from_loa(ship.loa_m),
            ship_type: ship.ship_type,
            speed_kn: ship.speeds.median_kn(),
            reports: ship.used,
        });
    }
    Ok(Some((pairs, summary)))
}

#[cfg(test)]
mod tests;
