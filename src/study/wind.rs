//! Wind-force coefficients over a range of angles, for `fairway wind`: one
//! method's curve, the four methods side by side for the plot, and the
//! angle list of the command line.

use crate::model::units::parse_finite;
use crate::model::wind::{
    Coefficients, Method, SeTerm, ShipType, UedaSet, isherwood, standard, ueda,
};

/// Most angles one table may hold.
pub const MAX_ANGLES: usize = 100_000;

/// The coefficients of `ship` by `method` at each of `angles_deg`, with
/// Isherwood's regression taking the SE term `se`.
pub fn curve(ship: ShipType, method: Method, se: SeTerm, angles_deg: &[f64]) -> Vec<Coefficients> {
    let p = ship.parameters();
    angles_deg
        .iter()
        .map(|&a| match method {
            Method::Isherwood => isherwood(&p, a, se),
            Method::UedaAbsmax => ueda(ship, UedaSet::AbsMax, a),
            Method::UedaSe0 => ueda(ship, UedaSet::Se0, a),
            Method::Standard => standard(ship.standard_class(), p.lateral_over_transverse(), a),
        })
        .collect()
}

/// Every method's curve over 0–180° in 1° steps, labelled, for the plot.
pub fn all_methods(ship: ShipType, se: SeTerm) -> Vec<(String, Vec<Coefficients>)> {
    let grid: Vec<f64> = (0..=180).map(f64::from).collect();
    [
        (
            Method::Isherwood,
            format!("Isherwood (SE {se:?})").to_lowercase(),
        ),
        (Method::UedaAbsmax, "Ueda absolute-max".to_string()),
        (Method::UedaSe0, "Ueda SE = 0".to_string()),
        (Method::Standard, "technical standard".to_string()),
    ]
    .into_iter()
    .map(|(m, label)| (label, curve(ship, m, se, &grid)))
    .collect()
}

/// Angles from `START:END:STEP` or a comma-separated list, degrees, each
/// within ±360°, at most [`MAX_ANGLES`] of them.
///
/// ```
/// use fairway::study::wind::parse_angles;
/// assert_eq!(parse_angles("0:30:10"), Ok(vec![0.0, 10.0, 20.0, 30.0]));
/// assert_eq!(parse_angles("5, 175"), Ok(vec![5.0, 175.0]));
/// assert!(parse_angles("0:180:0").is_err());
/// assert!(parse_angles("0:180:1e-9").is_err());
/// assert_eq!(
///     parse_angles("0:1:0.00001").unwrap_err(),
///     "`0:1:0.00001`: 100001 angles; at most 100000 (use a larger STEP)"
/// );
/// ```
pub fn parse_angles(text: &str) -> Result<Vec<f64>, String> {
    let number = parse_finite;
    let parts: Vec<&str> = text.split(':').collect();
    let values = if let [start, end, step] = parts[..] {
        let (start, end, step) = (number(start)?, number(end)?, number(step)?);
        if step <= 0.0 || end < start {
            return Err(format!("`{text}`: need START ≤ END and STEP > 0"));
        }
        let n = ((end - start) / step + 1e-9).floor();
        // START, START + STEP, …, START + n STEP: n + 1 angles.
        if n + 1.0 > MAX_ANGLES as f64 {
            return Err(format!(
                "`{text}`: {:.0} angles; at most {MAX_ANGLES} (use a larger STEP)",
                n + 1.0
            ));
        }
        (0..=n as usize).map(|k| start + step * k as f64).collect()
    } else {
        text.split(',').map(number).collect::<Result<Vec<_>, _>>()?
    };
    if values.iter().any(|a| !(-360.0..=360.0).contains(a)) {
        return Err(format!("`{text}`: angles must lie within ±360°"));
    }
    if values.len() > MAX_ANGLES {
        return Err(format!("`{text}`: at most {MAX_ANGLES} angles"));
    }
    Ok(values)
}
