//! AIS position reports as the two open archives publish them
//! (`docs/simulator.md` §8.2): the US MarineCadastre daily CSVs and the
//! Danish Maritime Authority's. The format is told by the header; columns
//! are found by name in any order, case and punctuation ignored
//! (`BaseDateTime`, `base_date_time` and `# Timestamp` all work).
//!
//! A row becomes a [`Report`] or is dropped for a [`Drop`] reason, which
//! the caller counts and reports by line. Nothing here decides which ships
//! to keep: that needs every row of a ship ([`super::resample`]).

use crate::model::units::parse_finite;

/// The archive a file comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Format {
    /// US MarineCadastre (BOEM/NOAA): `MMSI, BaseDateTime, LAT, LON, SOG,
    /// COG, Heading, …, VesselType, …, Length, …`; times ISO 8601 in UTC;
    /// courses from 204.8° up written 409.6° low ([`decode_course_deg`]).
    MarineCadastre,
    /// Danish Maritime Authority: `# Timestamp` (dd/mm/yyyy HH:MM:SS),
    /// `Type of mobile, MMSI, Latitude, Longitude, …, SOG, COG, Heading, …,
    /// Ship type, …, Length, …` and, in newer files, `A` (antenna to bow);
    /// courses from 0 to 360° as sent.
    Dma,
}

/// Where each needed column is in a row.
#[derive(Debug, Clone, PartialEq)]
pub struct Columns {
    /// The archive.
    pub format: Format,
    time: usize,
    mmsi: usize,
    lat: usize,
    lon: usize,
    sog: Option<usize>,
    cog: Option<usize>,
    heading: Option<usize>,
    length: Option<usize>,
    ship_type: Option<usize>,
    mobile: Option<usize>,
    to_bow: Option<usize>,
    to_stern: Option<usize>,
}

/// A header name without case, spaces or punctuation: `# Timestamp` →
/// `timestamp`, `base_date_time` → `basedatetime`.
fn normalise(name: &str) -> String {
    name.chars()
        .filter(char::is_ascii_alphanumeric)
        .map(|c| c.to_ascii_lowercase())
        .collect()
}

impl Columns {
    /// The columns of a header, or why it is not an AIS file this reads.
    ///
    /// ```
    /// use fairway::observe::ais::{Columns, Format};
    /// let mc = Columns::from_header(&["MMSI", "BaseDateTime", "LAT", "LON", "SOG", "COG", "Heading", "Length"])?;
    /// assert_eq!(mc.format, Format::MarineCadastre);
    /// let dma = Columns::from_header(&["# Timestamp", "Type of mobile", "MMSI", "Latitude", "Longitude"])?;
    /// assert_eq!(dma.format, Format::Dma);
    /// assert!(Columns::from_header(&["t_s", "x_m"]).is_err());
    /// # Ok::<(), String>(())
    /// ```
    pub fn from_header<S: AsRef<str>>(header: &[S]) -> Result<Self, String> {
        let names: Vec<String> = header.iter().map(|h| normalise(h.as_ref())).collect();
        let find = |options: &[&str]| {
            options
                .iter()
                .find_map(|o| names.iter().position(|n| n == o))
        };
        let format = if find(&["basedatetime"]).is_some() {
            Format::MarineCadastre
        } else if find(&["timestamp"]).is_some() {
            Format::Dma
        } else {
            return Err(
                "is neither a MarineCadastre AIS file (no `BaseDateTime` column) nor a DMA one \
                 (no `# Timestamp` column), nor a track CSV (`t_s`, `ship_id`, …)"
                    .into(),
            );
        };
        let need = |options: &[&str], label: &str| {
            find(options).ok_or_else(|| format!("has no `{label}` column"))
        };
        Ok(Self {
            format,
            time: need(&["basedatetime", "timestamp"], "time")?,
            mmsi: need(&["mmsi"], "MMSI")?,
            lat: need(&["lat", "latitude"], "latitude")?,
            lon: need(&["lon", "longitude"], "longitude")?,
            sog: find(&["sog"]),
            cog: find(&["cog"]),
            heading: find(&["heading"]),
            length: find(&["length"]),
            ship_type: find(&["vesseltype", "shiptype"]),
            mobile: find(&["typeofmobile", "transceiverclass"]),
            to_bow: find(&["a"]),
            to_stern: find(&["b"]),
        })
    }
}

/// A ship's kind, from MarineCadastre's numeric `VesselType` (the ITU
/// codes) or DMA's `Ship type` text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ShipType {
    /// Codes 70–79, `Cargo`.
    Cargo,
    /// Codes 80–89, `Tanker`.
    Tanker,
    /// Codes 60–69, `Passenger`.
    Passenger,
    /// Code 30, `Fishing`.
    Fishing,
    /// Codes 31, 32, 52, `Tug`, `Towing`.
    Tug,
    /// Codes 36, 37, `Sailing`, `Pleasure`.
    Pleasure,
    /// Code 40–49, `HSC`.
    HighSpeed,
    /// Everything else that is known.
    Other,
    /// No type given.
    Unknown,
}

impl ShipType {
    /// Every kind, with its name on the command line.
    pub const NAMES: [(&'static str, ShipType); 9] = [
        ("cargo", ShipType::Cargo),
        ("tanker", ShipType::Tanker),
        ("passenger", ShipType::Passenger),
        ("fishing", ShipType::Fishing),
        ("tug", ShipType::Tug),
        ("pleasure", ShipType::Pleasure),
        ("high_speed", ShipType::HighSpeed),
        ("other", ShipType::Other),
        ("unknown", ShipType::Unknown),
    ];

    /// The kind of a type field.
    ///
    /// ```
    /// use fairway::observe::ais::ShipType;
    /// assert_eq!(ShipType::parse("71"), ShipType::Cargo);
    /// assert_eq!(ShipType::parse("Tanker"), ShipType::Tanker);
    /// assert_eq!(ShipType::parse("Towing long/wide"), ShipType::Tug);
    /// assert_eq!(ShipType::parse(""), ShipType::Unknown);
    /// assert_eq!(ShipType::parse("Undefined"), ShipType::Unknown);
    /// ```
    pub fn parse(field: &str) -> Self {
        let field = field.trim();
        if let Ok(code) = field.parse::<u32>() {
            return match code {
                0 => Self::Unknown,
                30 => Self::Fishing,
                31 | 32 | 52 => Self::Tug,
                36 | 37 => Self::Pleasure,
                40..=49 => Self::HighSpeed,
                60..=69 => Self::Passenger,
                70..=79 => Self::Cargo,
                80..=89 => Self::Tanker,
                _ => Self::Other,
            };
        }
        // Without allocating: this runs on every row.
        let is = |name: &str| field.eq_ignore_ascii_case(name);
        let towing = field
            .get(..6)
            .is_some_and(|head| head.eq_ignore_ascii_case("towing"));
        if field.is_empty() || is("undefined") {
            Self::Unknown
        } else if is("cargo") {
            Self::Cargo
        } else if is("tanker") {
            Self::Tanker
        } else if is("passenger") {
            Self::Passenger
        } else if is("fishing") {
            Self::Fishing
        } else if is("tug") || towing {
            Self::Tug
        } else if is("sailing") || is("pleasure") {
            Self::Pleasure
        } else if is("hsc") {
            Self::HighSpeed
        } else {
            Self::Other
        }
    }
}

impl std::str::FromStr for ShipType {
    type Err = String;

    /// A name of [`ShipType::NAMES`].
    fn from_str(text: &str) -> Result<Self, String> {
        Self::NAMES
            .iter()
            .find(|(name, _)| *name == text)
            .map(|(_, t)| *t)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::NAMES.iter().map(|(n, _)| *n).collect();
                format!("`{text}` is not a ship type ({})", names.join(", "))
            })
    }
}

/// One position report, as kept.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Report {
    /// MMSI.
    pub mmsi: u64,
    /// Unix time, s.
    pub t_s: i64,
    /// Longitude, degrees.
    pub lon_deg: f64,
    /// Latitude, degrees.
    pub lat_deg: f64,
    /// Speed over ground, kn (NaN: not available).
    pub sog_kn: f64,
    /// Course over ground, degrees clockwise from north, decoded
    /// ([`decode_course_deg`]; NaN: not available).
    pub course_deg: f64,
    /// The bow's direction, degrees clockwise from north: `Heading`, or
    /// the course where the heading is 511 (not available).
    pub heading_deg: f64,
    /// Overall length, m (NaN: not given).
    pub loa_m: f64,
    /// Antenna to bow, m (NaN: not given).
    pub to_bow_m: f64,
    /// The kind of ship.
    pub ship_type: ShipType,
}

/// Why a row is not used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Drop {
    /// A field that cannot be read (a time, an MMSI, a number), or a row
    /// with too few fields.
    Malformed,
    /// Latitude or longitude missing or out of range (AIS sends 91 and 181
    /// for "not available").
    BadPosition,
    /// Not a ship: a base station, an aid to navigation, a SAR transponder.
    NotAShip,
    /// Neither a heading (511: not available) nor a course (360).
    NoHeading,
    /// Outside `--area`.
    OutsideArea,
    /// No speed over ground (an empty field, or 102.3: not available) when
    /// `--min-sog-kn` asks for one.
    NoSpeed,
    /// Below `--min-sog-kn`.
    Slow,
    /// An isolated spike: further from both neighbouring reports than the
    /// ship could have sailed, while they agree with each other.
    Jump,
    /// A second report of a ship at the same second.
    Repeat,
    /// The ship never gave its length.
    NoLength,
    /// The ship's type is not in `--ship-type`.
    ShipType,
    /// The ship's length is outside `--lpp-class`.
    LppClass,
}

impl Drop {
    /// What the reason means, for the warnings.
    pub fn describe(self) -> &'static str {
        match self {
            Drop::Malformed => "malformed",
            Drop::BadPosition => "no valid position",
            Drop::NotAShip => "not a ship (base station, aid to navigation)",
            Drop::NoHeading => "neither heading nor course",
            Drop::OutsideArea => "outside the area",
            Drop::NoSpeed => "speed over ground not available (empty or 102.3)",
            Drop::Slow => "below the minimum speed",
            Drop::Jump => "a position spike",
            Drop::Repeat => "a repeated time",
            Drop::NoLength => "a ship without length",
            Drop::ShipType => "a ship type not asked for",
            Drop::LppClass => "a length outside the class",
        }
    }
}

/// Days since 1970-01-01 of a proleptic Gregorian date (Hinnant's
/// `days_from_civil`).
fn days_from_civil(year: i64, month: i64, day: i64) -> i64 {
    let y = if month <= 2 { year - 1 } else { year };
    let era = y.div_euclid(400);
    let yoe = y - era * 400;
    let mp = (month + 9) % 12;
    let doy = (153 * mp + 2) / 5 + day - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146_097 + doe - 719_468
}

fn number(text: &str) -> Option<i64> {
    text.parse().ok()
}

/// Seconds since the Unix epoch of `YYYY-MM-DD[T ]HH:MM:SS[.fff][Z]`
/// (MarineCadastre) or `DD/MM/YYYY HH:MM:SS` (DMA), in UTC; fractions of a
/// second are cut.
///
/// ```
/// use fairway::observe::ais::parse_time_s;
/// assert_eq!(parse_time_s("1970-01-02T00:00:01"), Some(86_401));
/// assert_eq!(parse_time_s("2023-01-01 00:00:00"), Some(1_672_531_200));
/// assert_eq!(parse_time_s("01/01/2023 00:00:00"), Some(1_672_531_200));
/// assert_eq!(parse_time_s("2023-02-30T00:00:00"), None);
/// assert_eq!(parse_time_s("yesterday"), None);
/// ```
pub fn parse_time_s(text: &str) -> Option<i64> {
    let text = text.trim().trim_end_matches('Z');
    let (date, time) = text.split_once(['T', ' '])?;
    let (year, month, day) = if date.contains('/') {
        let mut p = date.split('/');
        let (d, m, y) = (p.next()?, p.next()?, p.next()?);
        (number(y)?, number(m)?, number(d)?)
    } else {
        let mut p = date.split('-');
        let (y, m, d) = (p.next()?, p.next()?, p.next()?);
        (number(y)?, number(m)?, number(d)?)
    };
    let time = time.split('.').next()?;
    let mut p = time.split(':');
    let (h, mi, s) = (number(p.next()?)?, number(p.next()?)?, number(p.next()?)?);
    let leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    let month_days = [
        31,
        if leap { 29 } else { 28 },
        31,
        30,
        31,
        30,
        31,
        31,
        30,
        31,
        30,
        31,
    ];
    let valid = (1..=12).contains(&month)
        && (1..=month_days[(month - 1).clamp(0, 11) as usize]).contains(&day)
        && (0..24).contains(&h)
        && (0..60).contains(&mi)
        && (0..=60).contains(&s);
    valid.then(|| days_from_civil(year, month, day) * 86_400 + h * 3600 + mi * 60 + s)
}

/// The course over ground of a `COG` field of `format`, degrees (not yet
/// checked for "not available").
///
/// AIS sends the course as 12 bits of tenths of a degree (3600: not
/// available). MarineCadastre writes the field as if it were signed, so a
/// value from 2048 up appears 4096 tenths low: −204.8 to −0.1 stand for
/// 204.8° to 409.5°, and "not available" is −49.6. Adding 409.6° undoes
/// it; on real traffic the courses so decoded agree with the headings to a
/// median of 2°. DMA documents no such encoding: its negative values are
/// left as they are, and so are not courses.
///
/// ```
/// use fairway::observe::ais::{Format, decode_course_deg};
/// assert_eq!(decode_course_deg(Format::MarineCadastre, -159.8), 249.8);
/// assert_eq!(decode_course_deg(Format::MarineCadastre, -49.6), 360.0);
/// assert_eq!(decode_course_deg(Format::MarineCadastre, 141.3), 141.3);
/// assert_eq!(decode_course_deg(Format::Dma, -159.8), -159.8);
/// ```
pub fn decode_course_deg(format: Format, cog: f64) -> f64 {
    if format == Format::MarineCadastre && (-204.8..0.0).contains(&cog) {
        // To the field's tenth: half the sums are off in the last bit
        // (−49.7 + 409.6 is 359.90000000000003 in binary).
        ((cog + 409.6) * 10.0).round() / 10.0
    } else {
        cog
    }
}

/// A number field, or `None` when empty or unreadable.
fn field_f64(row: &csv::StringRecord, at: Option<usize>) -> Option<f64> {
    let text = row.get(at?)?.trim();
    if text.is_empty() {
        return None;
    }
    parse_finite(text).ok()
}

impl Columns {
    /// The report of one row, or why it is dropped (before any filter).
    pub fn report(&self, row: &csv::StringRecord) -> Result<Report, Drop> {
        if let Some(text) = self.mobile.and_then(|i| row.get(i)) {
            let kind = text.trim();
            let ship = ["", "a", "b", "class a", "class b"]
                .iter()
                .any(|k| kind.eq_ignore_ascii_case(k));
            if !ship {
                return Err(Drop::NotAShip);
            }
        }
        let t_s = row
            .get(self.time)
            .and_then(parse_time_s)
            .ok_or(Drop::Malformed)?;
        let mmsi = row
            .get(self.mmsi)
            .and_then(|m| m.trim().parse::<u64>().ok())
            .ok_or(Drop::Malformed)?;
        let lat = field_f64(row, Some(self.lat)).ok_or(Drop::BadPosition)?;
        let lon = field_f64(row, Some(self.lon)).ok_or(Drop::BadPosition)?;
        if !(lat.abs() <= 90.0 && lon.abs() <= 180.0) {
            return Err(Drop::BadPosition);
        }
        // 102.3 kn is "not available".
        let sog_kn = field_f64(row, self.sog)
            .filter(|v| (0.0..102.2).contains(v))
            .unwrap_or(f64::NAN);
        let heading = field_f64(row, self.heading).filter(|h| (0.0..360.0).contains(h));
        let course = field_f64(row, self.cog)
            .map(|c| decode_course_deg(self.format, c))
            .filter(|c| (0.0..360.0).contains(c));
        let heading_deg = heading.or(course).ok_or(Drop::NoHeading)?;
        let to_bow = field_f64(row, self.to_bow).filter(|v| *v > 0.0);
        let to_stern = field_f64(row, self.to_stern).filter(|v| *v > 0.0);
        let loa_m = field_f64(row, self.length)
            .filter(|v| *v > 0.0)
            .or(to_bow.zip(to_stern).map(|(a, b)| a + b))
            .unwrap_or(f64::NAN);
        Ok(Report {
            mmsi,
            t_s,
            lon_deg: lon,
            lat_deg: lat,
            sog_kn,
            course_deg: course.unwrap_or(f64::NAN),
            heading_deg,
            loa_m,
            to_bow_m: to_bow.unwrap_or(f64::NAN),
            ship_type: self
                .ship_type
                .and_then(|i| row.get(i))
                .map_or(ShipType::Unknown, ShipType::parse),
        })
    }
}

#[cfg(test)]
mod tests;
