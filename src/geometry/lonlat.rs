//! A centreline from GeoJSON (`docs/simulator.md` §7.1): a `LineString`
//! (or a `Feature` holding one) in WGS84 longitude and latitude (a third
//! number in a position, an altitude, is ignored), projected to the local
//! metric frame by the azimuthal equidistant projection about
//! its first point, on the WGS84 ellipsoid (Karney's geodesics, through
//! the `geo` crate).
//!
//! The projection keeps every distance from the first point and every
//! azimuth from it exactly; other distances shrink or stretch by about
//! `(d/R)²` for an extent `d` on an earth of radius `R`, 1e-5 over 20 km.
//! Each leg's projected length is compared with its geodesic length, and a
//! line whose worst leg is off by more than [`MAX_LENGTH_ERROR`] is refused.

use geo::{Distance, Geodesic, Point};
use geographiclib_rs::{DirectGeodesic, InverseGeodesic};
use geojson::{GeoJson, GeometryValue};

/// Largest relative error of a leg's length the projection may make.
pub const MAX_LENGTH_ERROR: f64 = 1e-3;
/// Largest GeoJSON file read, bytes.
pub const MAX_BYTES: u64 = 16 << 20;

/// What is wrong with a GeoJSON centreline.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LonLatError {
    /// Not GeoJSON at all.
    #[error("is not GeoJSON: {0}")]
    NotGeoJson(String),
    /// GeoJSON, but no LineString.
    #[error("holds a {0}, not a LineString (or a Feature holding one)")]
    NotALineString(String),
    /// A LineString without coordinates.
    #[error("has a LineString with no coordinates")]
    NoCoordinates,
    /// A position that is not two or three finite numbers.
    #[error("{0}")]
    Position(BadPosition),
    /// A position that is not longitude and latitude.
    #[error(
        "position {0} is ({1}, {2}), not longitude and latitude in degrees (−180 to 180, −90 to 90): \
         give WGS84 lon/lat, not projected metres"
    )]
    NotLonLat(usize, f64, f64),
    /// An extent too large for a local frame.
    #[error(
        "spans too far for a local metric frame: the projection changes the length of leg {0} by \
         {1:.3} %, more than {pct} %",
        pct = MAX_LENGTH_ERROR * 100.0
    )]
    TooLarge(usize, f64),
}

/// A GeoJSON position that is not `[longitude, latitude]`, optionally
/// followed by an altitude. Positions are checked before `geojson` turns
/// them into `geo` coordinates, which indexes the second number unchecked.
#[derive(Debug, Clone, PartialEq)]
pub struct BadPosition {
    /// The geometry it is in: `LineString`, `Polygon`, …
    pub geometry: &'static str,
    /// Its indices in the geometry's `coordinates`: `[1]` for the second
    /// position of a LineString, `[0, 3]` for the fourth of a Polygon's
    /// outer ring.
    pub at: Vec<usize>,
    /// Its numbers.
    pub numbers: Vec<f64>,
}

impl std::fmt::Display for BadPosition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = self.numbers.len();
        if (2..=3).contains(&n) {
            write!(f, "has a position that is not finite")?;
        } else {
            write!(
                f,
                "has a position of {n} number{}",
                if n == 1 { "" } else { "s" }
            )?;
        }
        let at: String = self.at.iter().map(|i| format!("[{i}]")).collect();
        let numbers: Vec<String> = self.numbers.iter().map(f64::to_string).collect();
        write!(
            f,
            " at coordinates{at} of its {} ([{}]); a position is [longitude, latitude], optionally \
             followed by an altitude (ignored)",
            self.geometry,
            numbers.join(", ")
        )
    }
}

/// The first position of `value` that is not two or three finite numbers:
/// a third, the altitude, is allowed by RFC 7946 and ignored here (a
/// fairway lies at the sea's surface).
fn check_positions(value: &GeometryValue) -> Result<(), BadPosition> {
    let geometry = kind(value);
    let check = |at: &[usize], p: &geojson::Position| {
        let numbers = p.as_slice();
        if (2..=3).contains(&numbers.len()) && numbers.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(BadPosition {
                geometry,
                at: at.to_vec(),
                numbers: numbers.to_vec(),
            })
        }
    };
    let line = |at: &[usize], line: &[geojson::Position]| {
        line.iter().enumerate().try_for_each(|(i, p)| {
            let mut at = at.to_vec();
            at.push(i);
            check(&at, p)
        })
    };
    let rings = |at: &[usize], rings: &[Vec<geojson::Position>]| {
        rings.iter().enumerate().try_for_each(|(r, ring)| {
            let mut at = at.to_vec();
            at.push(r);
            line(&at, ring)
        })
    };
    match value {
        GeometryValue::Point { coordinates } => check(&[], coordinates),
        GeometryValue::MultiPoint { coordinates } | GeometryValue::LineString { coordinates } => {
            line(&[], coordinates)
        }
        GeometryValue::MultiLineString { coordinates } | GeometryValue::Polygon { coordinates } => {
            rings(&[], coordinates)
        }
        GeometryValue::MultiPolygon { coordinates } => coordinates
            .iter()
            .enumerate()
            .try_for_each(|(p, polygon)| rings(&[p], polygon)),
        GeometryValue::GeometryCollection { geometries } => geometries
            .iter()
            .try_for_each(|g| check_positions(&g.value)),
    }
}

/// A projected centreline.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Projected {
    /// The points in the local frame, m (x east, y north, the first at 0).
    pub points_m: Vec<[f64; 2]>,
    /// Longitude and latitude of the origin, degrees.
    pub origin_lon_lat: [f64; 2],
    /// Sum of the legs' geodesic lengths, m.
    pub geodesic_length_m: f64,
    /// The largest relative error of a leg's length.
    pub max_length_error: f64,
}

/// The LineString of a GeoJSON text, projected.
///
/// ```
/// use fairway::geometry::lonlat::project;
/// // 0.1° of latitude north from the equator: 11 057.4 m on WGS84.
/// let p = project(r#"{"type": "LineString", "coordinates": [[0.0, 0.0], [0.0, 0.1]]}"#)?;
/// assert!((p.points_m[1][1] - 11_057.43).abs() < 0.01 && p.points_m[1][0].abs() < 1e-6);
/// # Ok::<(), fairway::geometry::lonlat::LonLatError>(())
/// ```
pub fn project(text: &str) -> Result<Projected, LonLatError> {
    let json: GeoJson = text
        .parse()
        .map_err(|e: geojson::Error| LonLatError::NotGeoJson(e.to_string()))?;
    let value = match json {
        GeoJson::Geometry(g) => g.value,
        GeoJson::Feature(f) => match f.geometry {
            Some(g) => g.value,
            None => {
                return Err(LonLatError::NotALineString(
                    "Feature without a geometry".into(),
                ));
            }
        },
        GeoJson::FeatureCollection(_) => {
            return Err(LonLatError::NotALineString("FeatureCollection".into()));
        }
    };
    let GeometryValue::LineString { .. } = &value else {
        return Err(LonLatError::NotALineString(kind(&value).into()));
    };
    check_positions(&value).map_err(LonLatError::Position)?;
    let line = geo::LineString::<f64>::try_from(&value)
        .map_err(|e| LonLatError::NotGeoJson(e.to_string()))?;
    if line.0.is_empty() {
        return Err(LonLatError::NoCoordinates);
    }
    let points: Vec<Point<f64>> = line.points().collect();
    for (i, p) in points.iter().enumerate() {
        if !(p.x().is_finite() && p.y().is_finite() && p.x().abs() <= 180.0 && p.y().abs() <= 90.0)
        {
            return Err(LonLatError::NotLonLat(i, p.x(), p.y()));
        }
    }
    let origin = points[0];
    let frame = LocalFrame::new(origin.x(), origin.y());
    let points_m: Vec<[f64; 2]> = points
        .iter()
        .map(|p| frame.to_local(p.x(), p.y()).xy_m)
        .collect();
    let mut geodesic_length_m = 0.0;
    let mut max_length_error: f64 = 0.0;
    for (i, w) in points.windows(2).enumerate() {
        let true_m = Geodesic.distance(w[0], w[1]);
        geodesic_length_m += true_m;
        let (a, b) = (points_m[i], points_m[i + 1]);
        let plane_m = (b[0] - a[0]).hypot(b[1] - a[1]);
        if true_m > 0.0 {
            let error = (plane_m / true_m - 1.0).abs();
            if error > MAX_LENGTH_ERROR {
                return Err(LonLatError::TooLarge(i, error * 100.0));
            }
            max_length_error = max_length_error.max(error);
        }
    }
    Ok(Projected {
        points_m,
        origin_lon_lat: [origin.x(), origin.y()],
        geodesic_length_m,
        max_length_error,
    })
}

/// The azimuthal equidistant projection about one origin, on the WGS84
/// ellipsoid (Karney's geodesics): `x` east and `y` north of the origin, m.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LocalFrame {
    /// Longitude of the origin, degrees.
    pub origin_lon_deg: f64,
    /// Latitude of the origin, degrees.
    pub origin_lat_deg: f64,
}

/// A point in a [`LocalFrame`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalPoint {
    /// `[x, y]`, m.
    pub xy_m: [f64; 2],
    /// What turns a true bearing at the point into one in the frame
    /// (degrees, clockwise from the frame's `+y`): the geodesic from the
    /// origin has azimuth `azi1` at the origin, and so that direction in the
    /// frame, and `azi2` at the point, so a bearing `θ` at the point lies at
    /// about `θ + (azi1 − azi2)` in the frame (exactly along that geodesic).
    pub rotation_deg: f64,
}

impl LocalFrame {
    /// The frame about `(lon, lat)`, degrees.
    pub fn new(origin_lon_deg: f64, origin_lat_deg: f64) -> Self {
        Self {
            origin_lon_deg,
            origin_lat_deg,
        }
    }

    /// `(lon, lat)` (degrees) in the frame.
    ///
    /// ```
    /// use fairway::geometry::lonlat::LocalFrame;
    /// // 0.1° north of the equator: 11 057.4 m on WGS84, and north is +y.
    /// let p = LocalFrame::new(0.0, 0.0).to_local(0.0, 0.1);
    /// assert!((p.xy_m[1] - 11_057.43).abs() < 0.01 && p.xy_m[0].abs() < 1e-6);
    /// assert!(p.rotation_deg.abs() < 1e-9);
    /// ```
    pub fn to_local(&self, lon_deg: f64, lat_deg: f64) -> LocalPoint {
        let g = geographiclib_rs::Geodesic::wgs84();
        let (d, azi1, azi2, _): (f64, f64, f64, f64) =
            g.inverse(self.origin_lat_deg, self.origin_lon_deg, lat_deg, lon_deg);
        if d == 0.0 {
            return LocalPoint {
                xy_m: [0.0, 0.0],
                rotation_deg: 0.0,
            };
        }
        // As `geo`'s bearing: in [0, 360).
        let azimuth = ((azi1 + 360.0) % 360.0).to_radians();
        LocalPoint {
            xy_m: [d * azimuth.sin(), d * azimuth.cos()],
            rotation_deg: azi1 - azi2,
        }
    }

    /// The longitude and latitude (degrees) of `[x, y]` in the frame: the
    /// inverse of [`LocalFrame::to_local`].
    ///
    /// ```
    /// use fairway::geometry::lonlat::LocalFrame;
    /// let frame = LocalFrame::new(12.0, 55.0);
    /// let (lon, lat) = frame.to_lon_lat([3000.0, -4000.0]);
    /// let back = frame.to_local(lon, lat).xy_m;
    /// assert!((back[0] - 3000.0).abs() < 1e-6 && (back[1] + 4000.0).abs() < 1e-6);
    /// ```
    pub fn to_lon_lat(&self, [x_m, y_m]: [f64; 2]) -> (f64, f64) {
        let d = x_m.hypot(y_m);
        if d == 0.0 {
            return (self.origin_lon_deg, self.origin_lat_deg);
        }
        let azimuth_deg = x_m.atan2(y_m).to_degrees();
        let g = geographiclib_rs::Geodesic::wgs84();
        let (lat, lon): (f64, f64) =
            g.direct(self.origin_lat_deg, self.origin_lon_deg, azimuth_deg, d);
        (lon, lat)
    }
}

/// Why a GeoJSON area cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AreaError {
    /// Not GeoJSON, or not a polygon.
    #[error("{0}")]
    Shape(String),
    /// A position that is not two or three finite numbers.
    #[error("{0}")]
    Position(BadPosition),
}

/// The `Polygon` or `MultiPolygon` of a GeoJSON text (bare, in a
/// `Feature`, or the first feature of a `FeatureCollection`), in lon/lat
/// (an altitude after them ignored).
///
/// ```
/// use fairway::geometry::lonlat::read_area;
/// use geo::Contains;
/// let area = read_area(r#"{"type": "Polygon", "coordinates": [[[0,0],[1,0],[1,1],[0,1],[0,0]]]}"#)?;
/// assert!(area.contains(&geo::Point::new(0.5, 0.5)));
/// assert!(!area.contains(&geo::Point::new(1.5, 0.5)));
/// # Ok::<(), fairway::geometry::lonlat::AreaError>(())
/// ```
pub fn read_area(text: &str) -> Result<geo::MultiPolygon<f64>, AreaError> {
    let json: GeoJson = text
        .parse()
        .map_err(|e: geojson::Error| AreaError::Shape(format!("is not GeoJSON: {e}")))?;
    let value = match json {
        GeoJson::Geometry(g) => Some(g.value),
        GeoJson::Feature(f) => f.geometry.map(|g| g.value),
        GeoJson::FeatureCollection(c) => c
            .features
            .into_iter()
            .next()
            .and_then(|f| f.geometry.map(|g| g.value)),
    };
    let Some(value) = value else {
        return Err(AreaError::Shape("holds no geometry".into()));
    };
    if matches!(
        value,
        GeometryValue::Polygon { .. } | GeometryValue::MultiPolygon { .. }
    ) {
        check_positions(&value).map_err(AreaError::Position)?;
    }
    let area = match &value {
        GeometryValue::Polygon { .. } => geo::Polygon::<f64>::try_from(&value)
            .map(|p| geo::MultiPolygon(vec![p]))
            .map_err(|e| AreaError::Shape(e.to_string()))?,
        GeometryValue::MultiPolygon { .. } => geo::MultiPolygon::<f64>::try_from(&value)
            .map_err(|e| AreaError::Shape(e.to_string()))?,
        other => {
            return Err(AreaError::Shape(format!(
                "holds a {}, not a Polygon or MultiPolygon",
                kind(other)
            )));
        }
    };
    let lon_lat = |c: &geo::Coord<f64>| c.x.abs() <= 180.0 && c.y.abs() <= 90.0;
    use geo::CoordsIter;
    if area.coords_count() < 4 || !area.coords_iter().all(|c| lon_lat(&c)) {
        return Err(AreaError::Shape(
            "needs a ring of at least 3 positions in lon/lat degrees".into(),
        ));
    }
    Ok(area)
}

fn kind(value: &GeometryValue) -> &'static str {
    match value {
        GeometryValue::Point { .. } => "Point",
        GeometryValue::MultiPoint { .. } => "MultiPoint",
        GeometryValue::LineString { .. } => "LineString",
        GeometryValue::MultiLineString { .. } => "MultiLineString",
        GeometryValue::Polygon { .. } => "Polygon",
        GeometryValue::MultiPolygon { .. } => "MultiPolygon",
        GeometryValue::GeometryCollection { .. } => "GeometryCollection",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_leg_east_along_the_equator_keeps_its_length() {
        // 0.1° of longitude on the equator: a · 0.1 · π/180 = 11 131.95 m
        // (a = 6 378 137 m), east of the origin.
        let p = project(
            r#"{"type": "Feature", "properties": {}, "geometry":
               {"type": "LineString", "coordinates": [[10.0, 0.0], [10.1, 0.0]]}}"#,
        )
        .unwrap();
        let expected = 6_378_137.0 * 0.1f64.to_radians();
        assert!(
            (p.points_m[1][0] - expected).abs() < 1e-3,
            "{:?}",
            p.points_m
        );
        assert!(p.points_m[1][1].abs() < 1e-6);
        assert!((p.geodesic_length_m - expected).abs() < 1e-3);
        assert_eq!(p.origin_lon_lat, [10.0, 0.0]);
    }

    #[test]
    fn a_bent_approach_at_55_north_is_kept_to_a_millionth() {
        // Three points about 10 km apart at 55° N: the legs not from the
        // origin are distorted by about (d/R)², far below 0.1 %.
        let p = project(
            r#"{"type": "LineString", "coordinates": [[12.0, 55.0], [12.15, 55.02], [12.25, 55.1]]}"#,
        )
        .unwrap();
        assert!(p.max_length_error < 1e-5, "{}", p.max_length_error);
        assert_eq!(p.points_m.len(), 3);
        assert!(p.points_m[1][0] > 9000.0 && p.points_m[1][0] < 10_000.0);
    }

    #[test]
    fn bad_geojson_says_what_it_is() {
        assert!(matches!(
            project("not json"),
            Err(LonLatError::NotGeoJson(_))
        ));
        assert_eq!(
            project(r#"{"type": "Point", "coordinates": [1.0, 2.0]}"#),
            Err(LonLatError::NotALineString("Point".into()))
        );
        assert_eq!(
            project(r#"{"type": "FeatureCollection", "features": []}"#),
            Err(LonLatError::NotALineString("FeatureCollection".into()))
        );
        assert_eq!(
            project(r#"{"type": "LineString", "coordinates": []}"#),
            Err(LonLatError::NoCoordinates)
        );
        assert_eq!(
            project(
                r#"{"type": "LineString", "coordinates": [[500000.0, 6100000.0], [500100.0, 6100000.0]]}"#
            ),
            Err(LonLatError::NotLonLat(0, 500000.0, 6100000.0))
        );
        // From the equator to 60° N: far too long for a local frame.
        assert!(matches!(
            project(
                r#"{"type": "LineString", "coordinates": [[0.0, 0.0], [0.0, 60.0], [60.0, 60.0]]}"#
            ),
            Err(LonLatError::TooLarge(1, _))
        ));
    }

    /// What a position of the wrong count of numbers is told as: where it
    /// is, its numbers, and what a position is.
    const A_POSITION_IS: &str =
        "a position is [longitude, latitude], optionally followed by an altitude (ignored)";

    #[test]
    fn a_one_number_centreline_position_is_refused_with_its_index() {
        let err = project(r#"{"type": "LineString", "coordinates": [[-30.0, 40.0], [-29.93]]}"#)
            .unwrap_err();
        assert_eq!(
            err.to_string(),
            format!(
                "has a position of 1 number at coordinates[1] of its LineString ([-29.93]); \
                 {A_POSITION_IS}"
            )
        );
        let err = project(
            r#"{"type": "Feature", "properties": {}, "geometry":
               {"type": "LineString", "coordinates": [[-30.0, 40.0], [-29.9, 40.0], []]}}"#,
        )
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            format!(
                "has a position of 0 numbers at coordinates[2] of its LineString ([]); \
                 {A_POSITION_IS}"
            )
        );
    }

    #[test]
    fn a_centreline_altitude_is_ignored_a_fourth_number_refused() {
        let flat =
            project(r#"{"type": "LineString", "coordinates": [[-30.0, 40.0], [-29.93, 40.0]]}"#)
                .unwrap();
        let high = project(
            r#"{"type": "LineString", "coordinates": [[-30.0, 40.0, 12.5], [-29.93, 40.0, -3.0]]}"#,
        )
        .unwrap();
        assert_eq!(high, flat);
        let err = project(
            r#"{"type": "LineString", "coordinates": [[-30.0, 40.0, 1.0, 2.0], [-29.93, 40.0]]}"#,
        )
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            format!(
                "has a position of 4 numbers at coordinates[0] of its LineString ([-30, 40, 1, 2]); \
                 {A_POSITION_IS}"
            )
        );
    }

    #[test]
    fn a_one_number_area_position_is_refused_with_ring_and_index() {
        let err = read_area(
            r#"{"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1], [0, 1], [0, 0]]]}"#,
        )
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            format!(
                "has a position of 1 number at coordinates[0][2] of its Polygon ([1]); \
                 {A_POSITION_IS}"
            )
        );
        let err = read_area(
            r#"{"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
               "geometry": {"type": "MultiPolygon", "coordinates": [
                 [[[0, 0], [1, 0], [1, 1], [0, 0]]],
                 [[[5, 5], [6, 5], [6, 6], [5, 5]], [[5.2, 5.1], [5.8]]]]}}]}"#,
        )
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            format!(
                "has a position of 1 number at coordinates[1][1][1] of its MultiPolygon ([5.8]); \
                 {A_POSITION_IS}"
            )
        );
    }

    #[test]
    fn a_position_that_is_not_finite_is_refused() {
        // JSON has no such numbers, but a geometry built in code may.
        let value = GeometryValue::MultiPolygon {
            coordinates: vec![vec![vec![
                geojson::Position::from([0.0, 0.0]),
                geojson::Position::from([f64::NAN, 1.0]),
            ]]],
        };
        let err = check_positions(&value).unwrap_err();
        assert_eq!(err.at, [0, 0, 1]);
        assert_eq!(
            err.to_string(),
            format!(
                "has a position that is not finite at coordinates[0][0][1] of its MultiPolygon \
                 ([NaN, 1]); {A_POSITION_IS}"
            )
        );
    }

    #[test]
    fn an_area_altitude_is_ignored() {
        use geo::Contains;
        let area = read_area(
            r#"{"type": "Polygon", "coordinates": [[[0, 0, 5], [1, 0, 5], [1, 1, 5], [0, 1, 5], [0, 0, 5]]]}"#,
        )
        .unwrap();
        assert!(area.contains(&geo::Point::new(0.5, 0.5)));
        assert!(!area.contains(&geo::Point::new(1.5, 0.5)));
    }
}
