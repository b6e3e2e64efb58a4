//! The terminal table of `fairway headway`.

use std::fmt::Write;

use crate::study::headway::HeadwayRow;

/// The safe headways of each length next to eq. 14, eq. 15 and `r`.
pub fn render(rows: &[HeadwayRow], samples: usize) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Smallest safe headway (bow to bow), {samples} leader–follower pairs per length with Table 2 scatter"
    );
    let _ = writeln!(
        out,
        "{:>7} | {:>8} {:>14} | {:>8} {:>14} | {:>22} | {:>7} {:>7}",
        "Lpp_m",
        "eq14_m",
        "turn 50/97.7%",
        "eq15_m",
        "stop 50/97.7%",
        "governing 50/95/97.7%",
        "r_m",
        "r/97.7%"
    );
    for r in rows {
        let _ = writeln!(
            out,
            "{:>7.1} | {:>8.1} {:>6.1}/{:<7.1} | {:>8.1} {:>6.1}/{:<7.1} | {:>6.1}/{:>6.1}/{:<8.1} | {:>7.1} {:>7.2}",
            r.lpp_m,
            r.eq14_turn_m,
            r.turn.q50_m,
            r.turn.q977_m,
            r.eq15_stop_m,
            r.stop.q50_m,
            r.stop.q977_m,
            r.governing.q50_m,
            r.governing.q95_m,
            r.governing.q977_m,
            r.r_m,
            r.r_over_q977
        );
    }
    out
}
