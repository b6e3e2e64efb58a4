//! The terminal reports of `fairway observe` and `fairway fit`.

use std::fmt::Write;

use crate::observe::analysis::Analysis;
use crate::observe::estimate::Estimator;
use crate::observe::fit::FleetFit;

/// The pairs, the estimate with its intervals, the effort and the warnings.
pub fn render(a: &Analysis) -> String {
    let mut out = String::new();
    if let (Some(read), Some(used), Some(ships)) = (a.reports_read, a.reports_used, a.ships) {
        let _ = writeln!(out, "{read} reports read, {used} used, of {ships} ships");
    }
    let _ = writeln!(
        out,
        "{} follower–leader pairs over {:.2} h",
        a.pairs.len(),
        a.effort.observed_h
    );
    if let Some(e) = &a.estimate {
        let how = match a.estimator {
            Estimator::Hole => "most likely hole; 95 % profile likelihood",
            Estimator::Peaks => "line of maximum density; 95 % bootstrap",
        };
        let _ = writeln!(
            out,
            "  r = {:.1} m ({how} {:.1}–{:.1})",
            e.r_m.estimate, e.r_m.ci_low, e.r_m.ci_high
        );
        let _ = writeln!(
            out,
            "  s = {:.1} m ({how} {:.1}–{:.1})",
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

/// The fitted speed law beside eq. 4, the speeds at three lengths, the
/// length histogram and the `[fleet]` block.
pub fn render_fit(f: &FleetFit) -> String {
    let mut out = String::new();
    let r = &f.speed_regression;
    let _ = writeln!(
        out,
        "log10 V[kn] = a λ + b over {} ships (λ = log10 Lpp):",
        f.ships
    );
    let _ = writeln!(
        out,
        "  fitted: a = {:.4} (95 % {:.4}–{:.4}), b = {:.4}, residual SD {:.4}",
        r.slope, r.slope_ci_low, r.slope_ci_high, r.intercept, r.sd
    );
    let _ = writeln!(
        out,
        "  eq. 4:  a = {:.3}, b = {:.3}, residual SD {:.3} ({} ships, Table 2)",
        f.eq4.slope, f.eq4.intercept, f.eq4.sd, f.eq4.n
    );
    for (label, s) in ["10th", "50th", "90th"].iter().zip(&f.speeds) {
        let _ = writeln!(
            out,
            "  {label} percentile length {:.1} m: {:.2} kn fitted, {:.2} kn by eq. 4 ({:.2}×)",
            s.lpp_m,
            s.fitted_kn,
            s.eq4_kn,
            s.fitted_kn / s.eq4_kn
        );
    }
    let _ = writeln!(out, "lengths (Lpp, m): ships");
    for (w, n) in f.lpp_edges_m.windows(2).zip(&f.counts) {
        let _ = writeln!(out, "  {:7.1}–{:7.1}: {n}", w[0], w[1]);
    }
    for w in &f.warnings {
        let _ = writeln!(out, "warning: {w}");
    }
    let _ = write!(out, "\n{}", f.fleet_toml);
    out
}
