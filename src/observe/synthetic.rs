//! AIS rows written from a simulated fairway, in either archive's format:
//! the closed loop of `fairway observe` on real-format input. The fairway's
//! `+x` points along a compass course from an origin in lon/lat; each ship
//! reports its antenna, taken `A` = half its length overall behind the bow
//! (as [`super::resample`] assumes where a file gives no `A`).

use std::io::Write;

use super::ais::Format;
use crate::fleet::ship::Ship;
use crate::geometry::lonlat::LocalFrame;
use crate::model::units::MPS_PER_KN;

/// Where and how a simulated fairway reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SyntheticAis {
    /// The archive's format.
    pub format: Format,
    /// The frame about the fairway's entrance, on its centreline.
    pub frame: LocalFrame,
    /// The compass course of the fairway's `+x`, degrees.
    pub course_deg: f64,
    /// The fairway's width, m (its `y = w/2` is the centreline).
    pub width_m: f64,
    /// Unix time of the run's `t = 0`, s.
    pub start_unix_s: i64,
    /// Added to a ship's id to make its MMSI.
    pub mmsi_base: u64,
}

/// `YYYY-MM-DD` and `HH:MM:SS` of a Unix time (Hinnant's
/// `civil_from_days`).
fn civil(unix_s: i64) -> ((i64, i64, i64), (i64, i64, i64)) {
    let (days, secs) = (unix_s.div_euclid(86_400), unix_s.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    ((year, month, day), (secs / 3600, secs / 60 % 60, secs % 60))
}

impl SyntheticAis {
    /// The header line of the format.
    pub fn header(&self) -> &'static str {
        match self.format {
            Format::MarineCadastre => {
                "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName,IMO,CallSign,VesselType,Status,Length,Width,Draft,Cargo,TransceiverClass\n"
            }
            Format::Dma => {
                "# Timestamp,Type of mobile,MMSI,Latitude,Longitude,Navigational status,ROT,SOG,COG,Heading,IMO,Callsign,Name,Ship type,Cargo type,Width,Length,Type of position fixing device,Draught,Destination,ETA,Data source type,A,B,C,D\n"
            }
        }
    }

    /// The time field of `unix_s`.
    pub fn time_field(&self, unix_s: i64) -> String {
        let ((y, mo, d), (h, mi, s)) = civil(unix_s);
        match self.format {
            Format::MarineCadastre => format!("{y:04}-{mo:02}-{d:02}T{h:02}:{mi:02}:{s:02}"),
            Format::Dma => format!("{d:02}/{mo:02}/{y:04} {h:02}:{mi:02}:{s:02}"),
        }
    }

    /// The antenna's lon/lat and the compass heading of `ship`.
    pub fn fix(&self, ship: &Ship) -> (f64, f64, f64) {
        let heading_deg =
            (self.course_deg - ship.steering.heading_rad.to_degrees()).rem_euclid(360.0);
        let (u, v) = {
            let c = self.course_deg.to_radians();
            // +x along the course; +y to port of it.
            ([c.sin(), c.cos()], [-c.cos(), c.sin()])
        };
        let h = heading_deg.to_radians();
        let back_m = 0.5 * ship.loa_m;
        let across_m = ship.y_m - 0.5 * self.width_m;
        let e = ship.x_m * u[0] + across_m * v[0] - back_m * h.sin();
        let n = ship.x_m * u[1] + across_m * v[1] - back_m * h.cos();
        let (lon, lat) = self.frame.to_lon_lat([e, n]);
        (lon, lat, heading_deg)
    }

    /// One row per ship at run time `t_s`.
    pub fn write_rows(
        &self,
        ships: &[Ship],
        t_s: f64,
        out: &mut impl Write,
    ) -> std::io::Result<()> {
        let time = self.time_field(self.start_unix_s + t_s.round() as i64);
        for ship in ships {
            let (lon, lat, heading) = self.fix(ship);
            let mmsi = self.mmsi_base + ship.id;
            let sog = ship.speed_mps / MPS_PER_KN;
            let (loa, half, beam) = (ship.loa_m, 0.5 * ship.loa_m, ship.breadth_m);
            match self.format {
                Format::MarineCadastre => writeln!(
                    out,
                    "{mmsi},{time},{lat:.6},{lon:.6},{sog:.2},{heading:.2},{:.0},SIM {id},,,70,0,{loa:.1},{beam:.1},,70,A",
                    heading.round().rem_euclid(360.0),
                    id = ship.id
                )?,
                Format::Dma => writeln!(
                    out,
                    "{time},Class A,{mmsi},{lat:.6},{lon:.6},Under way using engine,0.0,{sog:.2},{heading:.2},{:.0},Unknown,Unknown,SIM {id},Cargo,,{beam:.0},{loa:.1},GPS,,,,AIS,{half:.1},{half:.1},{:.1},{:.1}",
                    heading.round().rem_euclid(360.0),
                    0.5 * beam,
                    0.5 * beam,
                    id = ship.id
                )?,
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::observe::ais::parse_time_s;

    #[test]
    fn civil_dates_read_back_as_their_time() {
        for unix_s in [0, 86_399, 951_782_400, 1_709_164_800, 1_781_510_400 + 3_723] {
            for format in [Format::MarineCadastre, Format::Dma] {
                let w = SyntheticAis {
                    format,
                    frame: LocalFrame::new(0.0, 0.0),
                    course_deg: 0.0,
                    width_m: 0.0,
                    start_unix_s: 0,
                    mmsi_base: 0,
                };
                assert_eq!(parse_time_s(&w.time_field(unix_s)), Some(unix_s));
            }
        }
    }
}
