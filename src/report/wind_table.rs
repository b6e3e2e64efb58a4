//! The table and CSV of `fairway wind`.

use std::fmt::Write;

use crate::model::wind::{Coefficients, Method, ShipType};

/// The coefficients of `ship` by `method` as a table.
pub fn render(ship: ShipType, method: Method, values: &[Coefficients]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{} ({method:?}):", ship.key());
    let _ = writeln!(
        out,
        "{:>9} {:>9} {:>9} {:>9}",
        "angle_deg", "C_X", "C_Y", "C_N"
    );
    for v in values {
        let _ = writeln!(
            out,
            "{:>9.1} {:>9.4} {:>9.4} {:>9.4}",
            v.angle_deg, v.cx, v.cy, v.cn
        );
    }
    out
}

/// The coefficients as CSV, with a header.
pub fn csv_text(values: &[Coefficients]) -> Result<String, csv::Error> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for v in values {
        w.serialize(v)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| csv::Error::from(e.into_error()))?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}
