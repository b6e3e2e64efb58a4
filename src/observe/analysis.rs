//! One observation analysis, as `fairway observe` runs it: pairs read from
//! a run's `relative_positions.csv` or from a track CSV, filtered by class,
//! the blocking area estimated back, the effort, and the warnings.

use std::io::{BufRead, Read};
use std::path::Path;

use serde::Serialize;

use super::ais::ShipType;
use super::estimate::{AreaEstimate, Estimator, MIN_BIN_PAIRS, estimate};
use super::resample::{AisOptions, AisSummary, ShipSummary, read_ais};
use super::source;
use super::tracks::{TrackPoint, pairs, parse_relative_positions, parse_tracks};
use super::{Class, Effort, ObserveError, Pair, effort, filter};

/// What one analysis found: the JSON of `fairway observe --json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Analysis {
    /// Pairs kept.
    #[serde(serialize_with = "count")]
    pub pairs: Vec<Pair>,
    /// The estimate, when there are enough pairs near the boundary.
    #[serde(skip)]
    pub estimate: Option<AreaEstimate>,
    /// `r`, m, with its interval.
    pub r_m: Option<super::estimate::Interval>,
    /// `s`, m, with its interval.
    pub s_m: Option<super::estimate::Interval>,
    /// Peaks of the density profile, m.
    pub peaks_m: Option<Vec<(f64, f64)>>,
    /// The estimator used.
    pub estimator: Estimator,
    /// Rows read (AIS or tracks; null for a run's folder).
    pub reports_read: Option<u64>,
    /// Rows in the tracks used.
    pub reports_used: Option<u64>,
    /// Ships in the tracks used.
    pub ships: Option<u64>,
    /// Each of them (AIS or tracks).
    #[serde(skip)]
    pub ship_list: Option<Vec<ShipSummary>>,
    /// Observation effort.
    pub effort: Effort,
    /// The length class, if any.
    pub lpp_class: Option<Class>,
    /// The speed class, if any.
    pub speed_class: Option<Class>,
    /// Notes on how to read the estimate.
    pub warnings: Vec<String>,
}

fn count<S: serde::Serializer>(pairs: &[Pair], serializer: S) -> Result<S::Ok, S::Error> {
    serializer.serialize_u64(pairs.len() as u64)
}

/// Why an analysis could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The input could not be read or parsed.
    #[error(transparent)]
    Read(#[from] ObserveError),
    /// No pair is left.
    #[error(
        "{input}: no follower–leader pairs (in the classes given){}",
        notes.iter().map(|n| format!("\n  note: {n}")).collect::<String>()
    )]
    NoPairs {
        /// The input.
        input: String,
        /// What was dropped on reading.
        notes: Vec<String>,
    },
}

/// What an input holds: its pairs and, for AIS, what reading it found.
#[derive(Debug, Clone, PartialEq)]
pub struct Observations {
    /// Follower–leader pairs.
    pub pairs: Vec<Pair>,
    /// Rows read (AIS or tracks; `None` for a run's folder).
    pub reports_read: Option<u64>,
    /// Rows used.
    pub reports_used: Option<u64>,
    /// Each ship's length and speed (AIS or tracks).
    pub ships: Option<Vec<ShipSummary>>,
    /// What reading AIS found.
    pub ais: Option<AisSummary>,
}

/// The observations of `input`: a run's output folder (its
/// `relative_positions.csv`), a track CSV, or an AIS file (MarineCadastre
/// or DMA), each plain, gzip or zstd. `progress(bytes_read, file_bytes)` is
/// called as an AIS file streams past.
pub fn read_observations(
    input: &Path,
    options: &AisOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<Observations, ObserveError> {
    let name = input.display().to_string();
    let io = |e: std::io::Error| ObserveError::Io {
        path: name.clone(),
        message: e.to_string(),
    };
    if input.is_dir() {
        let path = input.join("relative_positions.csv");
        let text = std::fs::read_to_string(&path).map_err(|e| ObserveError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        return Ok(Observations {
            pairs: parse_relative_positions(&path.display().to_string(), &text)?,
            reports_read: None,
            reports_used: None,
            ships: None,
            ais: None,
        });
    }
    let mut source = source::open(input)?;
    let mut header = String::new();
    source.reader.read_line(&mut header).map_err(io)?;
    let columns: Vec<String> = header
        .trim_end()
        .split(',')
        .map(|c| c.trim().to_string())
        .collect();
    let rest = std::io::Cursor::new(header.into_bytes()).chain(source.reader);
    if columns.iter().any(|c| c == "t_s") && columns.iter().any(|c| c == "ship_id") {
        let mut text = String::new();
        let mut rest = rest;
        rest.read_to_string(&mut text).map_err(io)?;
        let points = parse_tracks(&name, &text)?;
        let ships = ships_of_tracks(&points);
        return Ok(Observations {
            pairs: pairs(&points),
            reports_read: Some(points.len() as u64),
            reports_used: Some(points.len() as u64),
            ships: Some(ships),
            ais: None,
        });
    }
    drop(rest);
    let (pairs, summary) = read_ais(&name, &mut || source::open(input), options, progress)?;
    Ok(Observations {
        pairs,
        reports_read: Some(summary.reports_read),
        reports_used: Some(summary.reports_used),
        ships: Some(summary.ships.clone()),
        ais: Some(summary),
    })
}

/// Each ship of a track CSV: its length and median speed.
fn ships_of_tracks(points: &[TrackPoint]) -> Vec<ShipSummary> {
    let mut by_ship: std::collections::BTreeMap<u64, Vec<&TrackPoint>> = Default::default();
    for p in points {
        by_ship.entry(p.ship_id).or_default().push(p);
    }
    by_ship
        .into_iter()
        .map(|(id, rows)| {
            let mut speeds: Vec<f64> = rows.iter().map(|p| p.speed_kn).collect();
            speeds.sort_by(f64::total_cmp);
            let lpp_m = rows[0].lpp_m;
            ShipSummary {
                mmsi: id,
                loa_m: crate::model::traffic::loa::loa_from_lpp(lpp_m),
                lpp_m,
                ship_type: ShipType::Unknown,
                speed_kn: speeds[speeds.len() / 2],
                reports: rows.len() as u64,
            }
        })
        .collect()
}

/// The ships of `input` for a fit: an AIS or track file as
/// [`read_observations`] reads it, or a folder's `ships.csv` (of `fairway
/// observe --out`, or of a run), whose `lpp_m` and `speed_kn` columns are
/// used.
pub fn read_ships(
    input: &Path,
    options: &AisOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<Vec<ShipSummary>, ObserveError> {
    if !input.is_dir() {
        return Ok(read_observations(input, options, progress)?
            .ships
            .unwrap_or_default());
    }
    let path = input.join("ships.csv");
    let name = path.display().to_string();
    let text = std::fs::read_to_string(&path).map_err(|e| ObserveError::Io {
        path: name.clone(),
        message: e.to_string(),
    })?;
    #[derive(serde::Deserialize)]
    struct Row {
        lpp_m: f64,
        speed_kn: f64,
    }
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let mut ships = Vec::new();
    for (i, row) in reader.deserialize::<Row>().enumerate() {
        let row = row.map_err(|e| ObserveError::Malformed {
            source_name: name.clone(),
            line: e.position().map_or(i as u64 + 2, |p| p.line()),
            message: e.to_string(),
        })?;
        ships.push(ShipSummary {
            mmsi: i as u64,
            loa_m: crate::model::traffic::loa::loa_from_lpp(row.lpp_m),
            lpp_m: row.lpp_m,
            ship_type: ShipType::Unknown,
            speed_kn: row.speed_kn,
            reports: 1,
        });
    }
    Ok(ships)
}

/// How one analysis is made.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisOptions {
    /// Keep pairs whose follower and leader lie in this length class.
    pub lpp_class: Option<Class>,
    /// Keep pairs whose follower and leader lie in this speed class.
    pub speed_class: Option<Class>,
    /// The estimator.
    pub estimator: Estimator,
    /// The bootstrap's seed.
    pub seed: u64,
    /// How AIS is read.
    pub ais: AisOptions,
}

/// Analyses `input` ([`read_observations`]).
pub fn analyse(
    input: &Path,
    options: &AnalysisOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<Analysis, AnalysisError> {
    let mut ais = options.ais.clone();
    ais.lpp_class = options.lpp_class;
    let observations = read_observations(input, &ais, progress)?;
    let pairs = filter(&observations.pairs, options.lpp_class, options.speed_class);
    let mut warnings: Vec<String> = observations
        .ais
        .as_ref()
        .map(|a| a.warnings(&input.display().to_string()))
        .unwrap_or_default();
    if pairs.is_empty() {
        return Err(AnalysisError::NoPairs {
            input: input.display().to_string(),
            notes: warnings,
        });
    }
    let estimate = estimate(&pairs, options.estimator, options.seed);
    warnings.extend(
        estimate
            .as_ref()
            .map(|e| e.warnings.clone())
            .unwrap_or_default(),
    );
    if estimate.is_none() {
        warnings.push(format!(
            "{} pairs: too few abreast of or straight behind their leaders to estimate r and s \
             (the hole estimator needs {MIN_BIN_PAIRS} of each; the peaks estimator about 1000 pairs)",
            pairs.len()
        ));
    }
    Ok(Analysis {
        effort: effort(&pairs),
        r_m: estimate.as_ref().map(|e| e.r_m),
        s_m: estimate.as_ref().map(|e| e.s_m),
        peaks_m: estimate.as_ref().map(|e| e.peaks_m.clone()),
        estimator: options.estimator,
        estimate,
        pairs,
        reports_read: observations.reports_read,
        reports_used: observations.reports_used,
        ships: observations.ships.as_ref().map(|s| s.len() as u64),
        ship_list: observations.ships,
        lpp_class: options.lpp_class,
        speed_class: options.speed_class,
        warnings,
    })
}

impl Analysis {
    /// The median leader length, m: the scale of the density map.
    pub fn median_leader_lpp_m(&self) -> f64 {
        let mut l: Vec<f64> = self.pairs.iter().map(|p| p.leader_lpp_m).collect();
        l.sort_by(f64::total_cmp);
        l[l.len() / 2]
    }

    /// The fitted half ellipse in leader lengths, `(r/L, s/L)`, if any.
    pub fn ellipse_in_lengths(&self) -> Option<(f64, f64)> {
        let scale = self.median_leader_lpp_m();
        self.estimate
            .as_ref()
            .map(|e| (e.r_m.estimate / scale, e.s_m.estimate / scale))
    }
}
