//! The terminal report of `fairway observe`.

use std::fmt::Write;

use crate::observe::analysis::Analysis;

/// The pairs, the estimate with its intervals, the effort and the warnings.
pub fn render(a: &Analysis) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} follower–leader pairs over {:.2} h",
        a.pairs.len(),
        a.effort.observed_h
    );
    if let Some(e) = &a.estimate {
        let _ = writeln!(
            out,
            "  r = {:.1} m (95 % bootstrap {:.1}–{:.1})",
            e.r_m.estimate, e.r_m.ci_low, e.r_m.ci_high
        );
        let _ = writeln!(
            out,
            "  s = {:.1} m (95 % bootstrap {:.1}–{:.1})",
            e.s_m.estimate, e.s_m.ci_low, e.s_m.ci_high
        );
    }
    let e = &a.effort;
    let _ = writeln!(
        out,
        "  effort: {:.1} pair samples per hour; 100 in {:.2} h, 300 in {:.2} h, 500 in {:.2} h",
        e.pairs_per_h, e.hours_for_100, e.hours_for_300, e.hours_for_500
    );
    for w in &a.warnings {
        let _ = writeln!(out, "warning: {w}");
    }
    out
}
