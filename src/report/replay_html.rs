//! `replay.html`: one self-contained page that replays a run on a canvas
//! (the script and the data inline, nothing fetched): banks, the bank
//! clearance, gates, every
//! ship's hull and blocking area coloured by length, speed or direction
//! (on a two-way fairway the divider drawn, each meeting marked where it
//! happens, and each one-way section's ends showing who has it), with play
//! and pause, speeds from 1× to 1000×, a time slider, the clock, each
//! gate's crossings and flow so far, and zoom and pan.

use std::fmt::Write;

use crate::geometry::banks::Banks;
use crate::scenario::Direction;
use crate::scenario::Scenario;
use crate::sim::measure::encounters::{Encounter, EncounterKind};
use crate::sim::measure::ships::GateCrossing;
use crate::sim::replay::ReplayFrame;
use crate::sim::run::Turn;

/// The page's script.
const SCRIPT: &str = include_str!("replay.js");
/// The default size budget of a page, bytes.
pub const DEFAULT_BUDGET_BYTES: usize = 20 << 20;
/// About the bytes one ship takes in one sample.
const BYTES_PER_SHIP_SAMPLE: usize = 40;

/// A page and what was given up to keep it within its budget.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayPage {
    /// The HTML.
    pub html: String,
    /// Samples kept.
    pub frames: usize,
    /// Every how many samples one was kept (1: all).
    pub thinned_by: usize,
    /// Notes for the user.
    pub warnings: Vec<String>,
}

/// At most this many meetings are marked on a page.
const MAX_MEETINGS: usize = 50_000;

/// The page's data between the streams of a two-way run, as JSON members:
/// the dividers, the meetings (time and place in the plane, 0.1 m, the
/// first [`MAX_MEETINGS`]) and each one-way section's end lines and turns
/// (`[from, to, state]`, state 0 down green, 1 up green, 2 clearing).
fn between_streams(scenario: &Scenario, encounters: &[Encounter], turns: &[Turn]) -> String {
    let waterway = &scenario.waterway;
    let centreline = waterway.centreline();
    let length_m = waterway.length_m();
    let dividers: Vec<String> = if scenario.traffic.is_one_way() {
        Vec::new()
    } else {
        let d_m = scenario.traffic.divider_m();
        let sides: &[f64] = if d_m > 0.0 { &[-1.0, 1.0] } else { &[0.0] };
        // Not across a one-way section sailed over its whole width.
        let stretches = scenario.down_half().divider_stretches_m();
        sides
            .iter()
            .flat_map(|side| {
                stretches.iter().map(move |&[a, b]| {
                    let points = (400.0 * (b - a) / length_m).ceil().max(1.0);
                    let line: Vec<[f64; 2]> = (0..=points as u32)
                        .map(|k| centreline.to_plane(a + (b - a) * k as f64 / points, side * d_m))
                        .collect();
                    polyline(&line)
                })
            })
            .collect()
    };
    let meetings: Vec<String> = encounters
        .iter()
        .filter(|e| e.kind == EncounterKind::Meeting)
        .take(MAX_MEETINGS)
        .map(|e| {
            let [x, y] = centreline.to_plane(e.chainage_m, 0.5 * (e.offset_a_m + e.offset_b_m));
            format!("[{:.1},{:.0},{:.0}]", e.t_s, x * 10.0, y * 10.0)
        })
        .collect();
    let sections: Vec<String> = scenario
        .one_way
        .iter()
        .enumerate()
        .map(|(k, section)| {
            let end = |s_m: f64| {
                let half_m = 0.5 * waterway.width().at_m(s_m);
                polyline(&[
                    centreline.to_plane(s_m, -half_m),
                    centreline.to_plane(s_m, half_m),
                ])
            };
            let states: Vec<String> = turns
                .iter()
                .filter(|t| t.section == k)
                .map(|t| {
                    let state = match t.green {
                        Some(Direction::Down) => 0,
                        Some(Direction::Up) => 1,
                        None => 2,
                    };
                    format!("[{:.1},{:.1},{state}]", t.from_s, t.to_s)
                })
                .collect();
            format!(
                r#"{{"label":"one-way {:.0}–{:.0} m","from":{},"to":{},"turns":[{}]}}"#,
                section.from_m,
                section.to_m,
                end(section.from_m),
                end(section.to_m),
                states.join(",")
            )
        })
        .collect();
    format!(
        r#""two_way":{},"dividers":[{}],"meetings":[{}],"one_way":[{}]"#,
        !scenario.traffic.is_one_way(),
        dividers.join(","),
        meetings.join(","),
        sections.join(",")
    )
}

fn polyline(points: &[[f64; 2]]) -> String {
    let inner: Vec<String> = points
        .iter()
        .map(|p| format!("[{:.1},{:.1}]", p[0], p[1]))
        .collect();
    format!("[{}]", inner.join(","))
}

/// The page of `frames` (sampled every `interval_s`) of a run of
/// `scenario` with its gate crossings, within `budget_bytes`: above it,
/// only every k-th sample is kept, and a warning says so.
pub fn render_replay(
    scenario: &Scenario,
    frames: &[ReplayFrame],
    crossings: &[GateCrossing],
    (encounters, turns): (&[Encounter], &[Turn]),
    interval_s: f64,
    budget_bytes: usize,
) -> ReplayPage {
    let waterway = &scenario.waterway;
    let between = between_streams(scenario, encounters, turns);
    let banks = Banks::new(waterway.centreline(), waterway.width());
    let length_m = waterway.length_m();
    // Gates: every (direction, chainage) that was crossed, or the gate.
    let mut keys: Vec<(String, f64)> = crossings
        .iter()
        .map(|c| (c.direction.clone(), c.gate_m))
        .collect();
    keys.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
    keys.dedup();
    if keys.is_empty() {
        keys.push(("down".into(), scenario.measure.gate_x_m));
    }
    let gates: Vec<String> = keys
        .iter()
        .map(|(direction, gate_m)| {
            // An up-bound gate's chainage is in its own, reversed frame.
            let s_m = if direction == "up" {
                length_m - gate_m
            } else {
                *gate_m
            };
            let half_m = 0.5 * waterway.width().at_m(s_m);
            let line = [
                waterway.centreline().to_plane(s_m, -half_m),
                waterway.centreline().to_plane(s_m, half_m),
            ];
            let mut times: Vec<f64> = crossings
                .iter()
                .filter(|c| &c.direction == direction && c.gate_m == *gate_m)
                .map(|c| c.t_s)
                .collect();
            times.sort_by(f64::total_cmp);
            let times: Vec<String> = times.iter().map(|t| format!("{t:.3}")).collect();
            format!(
                r#"{{"label":"{direction}, x = {gate_m:.0} m","line":{},"times_s":[{}]}}"#,
                polyline(&line),
                times.join(",")
            )
        })
        .collect();
    // The bank clearance: where a bow keeps its distance from each bank.
    let clearance_m = scenario.reference.bank_clearance_m;
    let stations = 400usize;
    let clearance: Vec<String> = [-1.0, 1.0]
        .iter()
        .map(|side| {
            let line: Vec<[f64; 2]> = (0..=stations)
                .map(|k| {
                    let s_m = length_m * k as f64 / stations as f64;
                    let n_m = side * (0.5 * waterway.width().at_m(s_m) - clearance_m).max(0.0);
                    waterway.centreline().to_plane(s_m, n_m)
                })
                .collect();
            polyline(&line)
        })
        .collect();
    let ship_samples: usize = frames.iter().map(|f| f.ships.len()).sum();
    let estimate = ship_samples * BYTES_PER_SHIP_SAMPLE;
    let thinned_by = estimate.div_ceil(budget_bytes.max(1)).max(1);
    let mut warnings = Vec::new();
    if thinned_by > 1 {
        warnings.push(format!(
            "replay: {ship_samples} ship samples would take about {:.0} MB, more than the {:.0} MB \
             budget; every {thinned_by}th sample is kept (one every {:.0} s)",
            estimate as f64 / 1e6,
            budget_bytes as f64 / 1e6,
            interval_s * thinned_by as f64
        ));
    }
    let mut statics = std::collections::BTreeMap::new();
    let (mut lpp_lo, mut lpp_hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut v_lo, mut v_hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut frames_json = String::from("[");
    let kept: Vec<&ReplayFrame> = frames.iter().step_by(thinned_by).collect();
    for (i, frame) in kept.iter().enumerate() {
        if i > 0 {
            frames_json.push(',');
        }
        let _ = write!(frames_json, "[{:.3},[", frame.t_s);
        for (j, s) in frame.ships.iter().enumerate() {
            if j > 0 {
                frames_json.push(',');
            }
            let _ = write!(
                frames_json,
                "[{},{},{:.0},{:.0},{:.0},{:.0}]",
                s.direction,
                s.id,
                s.xy_m[0] * 10.0,
                s.xy_m[1] * 10.0,
                s.heading_rad * 1000.0,
                s.speed_kn * 10.0
            );
            statics.entry((s.direction, s.id)).or_insert_with(|| {
                format!(
                    "[{:.1},{:.1},{:.1},{:.1},{:.1}]",
                    s.lpp_m, s.loa_m, s.breadth_m, s.r_m, s.s_m
                )
            });
            (lpp_lo, lpp_hi) = (lpp_lo.min(s.lpp_m), lpp_hi.max(s.lpp_m));
            (v_lo, v_hi) = (v_lo.min(s.speed_kn), v_hi.max(s.speed_kn));
        }
        frames_json.push_str("]]");
    }
    frames_json.push(']');
    let ships_json: Vec<String> = statics
        .iter()
        .map(|((d, id), spec)| format!(r#""{d}:{id}":{spec}"#))
        .collect();
    let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
    let title = format!(
        "fairway replay: {}, {} samples every {:.0} s",
        scenario.name,
        kept.len(),
        interval_s * thinned_by as f64
    )
    .replace(['<', '>', '"', '\\'], "");
    let data = format!(
        r#"{{"title":"{title}","window_s":[{:.3},{:.3}],"banks":[{},{}],"clearance":[{}],"gates":[{}],"ships":{{{}}},"lpp_range_m":[{:.1},{:.1}],"speed_range_kn":[{:.1},{:.1}],{between},"frames":{}}}"#,
        scenario.measure.window_start_s,
        scenario.measure.window_end_s,
        polyline(&banks.port_m),
        polyline(&banks.starboard_m),
        clearance.join(","),
        gates.join(","),
        ships_json.join(","),
        finite(lpp_lo),
        finite(lpp_hi),
        finite(v_lo),
        finite(v_hi),
        frames_json
    );
    let html = format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<style>
  body {{ margin: 0; font: 13px sans-serif; color: #2c3e50; background: #f4f1ea; overflow: hidden; }}
  #controls {{ padding: 6px 10px; display: flex; flex-wrap: wrap; gap: 10px; align-items: center; }}
  #slider {{ width: 320px; }}
  .gate {{ margin-right: 12px; }}
  canvas {{ display: block; cursor: grab; }}
</style>
</head>
<body>
<div id="controls">
  <b id="title"></b>
  <button id="play">Play</button>
  <label>speed <select id="speed"><option>1</option><option>10</option><option selected>100</option><option>1000</option></select>×</label>
  <input id="slider" type="range" min="0" max="0" value="0">
  <span>t = <b id="clock">0:00:00</b> (<span id="time">0</span> s)</span>
  <span>ships <b id="ships">0</b></span>
  <label>colour by <select id="colour"><option value="length">length</option><option value="speed">speed</option><option value="direction">direction</option></select></label>
  <button id="fit">fit view</button>
  <span id="gates"></span>
  <span id="meetings"></span>
  <span id="one-way"></span>
</div>
<canvas id="view"></canvas>
<script>window.REPLAY = {};</script>
<script>{}</script>
</body>
</html>
"#,
        data.replace("</", "<\\/"),
        SCRIPT
    );
    ReplayPage {
        html,
        frames: kept.len(),
        thinned_by,
        warnings,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{DEFAULT_SCENARIO_TOML, resolve};
    use crate::sim::replay::ReplayShip;

    fn frames(n: usize, ships: usize) -> Vec<ReplayFrame> {
        (0..n)
            .map(|k| ReplayFrame {
                t_s: 10.0 * k as f64,
                ships: (0..ships)
                    .map(|id| ReplayShip {
                        direction: 0,
                        id: id as u64,
                        xy_m: [100.0 * id as f64, 50.0],
                        heading_rad: 0.0,
                        speed_kn: 8.0,
                        lpp_m: 25.0,
                        loa_m: 27.0,
                        breadth_m: 5.0,
                        r_m: 201.4,
                        s_m: 110.8,
                    })
                    .collect(),
            })
            .collect()
    }

    #[test]
    fn a_page_over_its_budget_keeps_every_kth_sample_and_says_so() {
        let scenario = resolve::parse("t", DEFAULT_SCENARIO_TOML).unwrap();
        let all = render_replay(
            &scenario,
            &frames(100, 50),
            &[],
            (&[], &[]),
            10.0,
            DEFAULT_BUDGET_BYTES,
        );
        assert_eq!((all.frames, all.thinned_by), (100, 1));
        assert!(all.warnings.is_empty());
        // 100 · 50 samples at 40 B are 200 000 B: a budget of 50 000 B keeps
        // every 4th, 25 samples, one every 40 s.
        let thin = render_replay(&scenario, &frames(100, 50), &[], (&[], &[]), 10.0, 50_000);
        assert_eq!((thin.frames, thin.thinned_by), (25, 4));
        assert!(
            thin.warnings[0].contains("every 4th sample is kept (one every 40 s)"),
            "{:?}",
            thin.warnings
        );
        // The title counts the samples kept and their interval.
        assert!(
            all.html
                .contains("<title>fairway replay: keihin-canal, 100 samples every 10 s</title>"),
            "{}",
            &all.html[..400]
        );
        assert!(
            thin.html
                .contains("<title>fairway replay: keihin-canal, 25 samples every 40 s</title>")
        );
        // The samples' part of the page (beyond one without samples) shrinks
        // with them, 25 kept of 100: to a quarter, plus the ships' table
        // both keep.
        let base = render_replay(&scenario, &[], &[], (&[], &[]), 10.0, DEFAULT_BUDGET_BYTES)
            .html
            .len();
        let (thin_part, all_part) = (thin.html.len() - base, all.html.len() - base);
        assert!(thin_part * 3 < all_part, "{thin_part} against {all_part}");
        // Self-contained: the script inline, nothing fetched.
        assert!(
            all.html
                .contains("window.replay = { seek, state, view, errors };")
        );
        assert!(!all.html.contains("src=") && !all.html.contains("http"));
    }
}
