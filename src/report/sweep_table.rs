//! The terminal table of a sweep: each grid point's mean flow with its 95 %
//! CI, next to eq. 10 and the strip packing.

use std::fmt::Write;

use super::number::fixed;
use crate::sweep::shard::Status;
use crate::sweep::summary::GridSummary;

/// Renders the grid points of a sweep whose axes are `axis_keys`.
/// A column of hard stops (summed over the replicates) is added when any
/// run had one (`docs/simulator.md` §7.7), and one of the replicates whose
/// ships stalled in the window when any did (§5 "Stalls").
pub fn render(axis_keys: &[String], rows: &[GridSummary]) -> String {
    let mut out = String::new();
    let hard = rows.iter().any(|r| r.hard_stops > 0);
    let stalls = rows.iter().any(|r| r.stalled_runs > 0);
    for key in axis_keys {
        let label = key.rsplit('.').next().unwrap_or(key);
        let _ = write!(out, "{label:>14} ");
    }
    let _ = writeln!(
        out,
        "{:>3} {:>7} {:>8} {:>20} {:>9} {:>9} {:>7} {:>7} {:>7}",
        "n", "Lpp_m", "W/s", "flow/h (95% CI)", "eq10/h", "strip/h", "÷eq10", "÷strip", "ρrs"
    );
    if hard {
        out.pop();
        let _ = writeln!(out, " {:>10}", "hard stops");
    }
    if stalls {
        out.pop();
        let _ = writeln!(out, " {:>7}", "stalled");
    }
    let mean = |row: &GridSummary, name: &str| row.estimate(name).map_or(f64::NAN, |e| e.mean);
    for row in rows {
        for cell in &row.axis_values {
            let _ = write!(out, "{cell:>14} ");
        }
        let flow = row
            .estimate("flow_ships_per_h")
            .expect("a summarised metric");
        let ci = format!(
            "{} ({}–{})",
            fixed(flow.mean, 1),
            fixed(flow.ci95_low, 1),
            fixed(flow.ci95_high, 1)
        );
        let _ = writeln!(
            out,
            "{:>3} {:>7.1} {:>8.2} {:>20} {:>9.1} {:>9.1} {:>7} {:>7} {:>7}",
            row.n(),
            row.first.reference_lpp_m,
            row.first.width_over_s,
            ci,
            row.first.eq10_ships_per_h,
            row.first.strip_ships_per_h,
            fixed(mean(row, "ratio_to_eq10"), 3),
            fixed(mean(row, "ratio_to_strip"), 3),
            fixed(mean(row, "packing_rs"), 3)
        );
        if hard {
            out.pop();
            let _ = writeln!(out, " {:>10}", row.hard_stops);
        }
        if stalls {
            out.pop();
            let _ = writeln!(out, " {:>7}", format!("{}/{}", row.stalled_runs, row.n()));
        }
    }
    out
}

/// The report of `fairway sweep status` for the folder `dir`.
pub fn render_status(dir: &str, status: &Status) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{dir}: {} shards", status.shards);
    let _ = writeln!(out, "  complete:   {:?}", status.complete);
    let _ = writeln!(out, "  missing:    {:?}", status.missing);
    for (index, why) in &status.mismatched {
        let _ = writeln!(out, "  mismatched: {index}: {why}");
    }
    if let Some(problem) = &status.tasks_problem {
        let _ = writeln!(out, "  tasks:      {problem}");
    }
    if status.is_complete() {
        let _ = writeln!(out, "all shards complete: run `fairway sweep merge {dir}`");
    } else {
        let list = status.resubmit_list();
        if list.is_empty() {
            let _ = writeln!(
                out,
                "not mergeable: rerun every shard into a fresh --out folder"
            );
        } else {
            let _ = writeln!(out, "resubmit with --array={list}");
        }
    }
    out
}
