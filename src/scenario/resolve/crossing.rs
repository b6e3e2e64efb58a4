//! `[[traffic.crossing]]`: ferries crossing the fairway
//! (`docs/simulator.md` §7.9), each entry checked by key, and the checks
//! that need the rest of the scenario (room around the crossing, a
//! straight reach, the dynamics).

use toml::Spanned;

use crate::model::domain;
use crate::model::traffic::blocking::BlockingArea;
use crate::scenario::file::{CrossingFile, ScenarioFile};
use crate::scenario::{Crossing, CrossingPriority, FerrySchedule, FerrySide, Scenario};

use super::Ctx;
use crate::scenario::ScenarioError;

/// The crossings of `file`, each key within its bounds and one schedule
/// each.
pub(super) fn crossings(file: &ScenarioFile, ctx: &Ctx) -> Result<Vec<Crossing>, ScenarioError> {
    let Some(list) = &file.traffic.crossing else {
        return Ok(Vec::new());
    };
    if list.get_ref().len() > domain::MAX_CROSSINGS {
        return Err(ctx.err(
            list.span(),
            "traffic.crossing",
            format!("at most {} crossings", domain::MAX_CROSSINGS),
        ));
    }
    list.get_ref().iter().map(|c| crossing(c, ctx)).collect()
}

fn crossing(c: &CrossingFile, ctx: &Ctx) -> Result<Crossing, ScenarioError> {
    let key = |name: &str| format!("traffic.crossing.{name}");
    let chainage_m = ctx.within(&c.chainage_m, &key("chainage_m"), domain::FAIRWAY_LENGTH_M)?;
    let lpp_m = ctx.within(&c.lpp_m, &key("lpp_m"), domain::LPP_M)?;
    let speed_kn = ctx.within(&c.speed_kn, &key("speed_kn"), domain::SPEED_KN)?;
    let given: Vec<&str> = [
        (c.headway_s.is_some(), "headway_s"),
        (c.ships_per_h.is_some(), "ships_per_h"),
        (c.file.is_some(), "file"),
    ]
    .into_iter()
    .filter_map(|(on, name)| on.then_some(name))
    .collect();
    if given.len() != 1 {
        return Err(ctx.err(
            c.chainage_m.span(),
            "traffic.crossing",
            format!(
                "give the departures one way: headway_s, ships_per_h or a timetable file \
                 (given: {})",
                if given.is_empty() {
                    "none".to_string()
                } else {
                    given.join(", ")
                }
            ),
        ));
    }
    let schedule = if let Some(h) = &c.headway_s {
        FerrySchedule::Headway {
            headway_s: ctx.within(h, &key("headway_s"), domain::FERRY_HEADWAY_S)?,
        }
    } else if let Some(q) = &c.ships_per_h {
        FerrySchedule::Poisson {
            ships_per_h: ctx.within(q, &key("ships_per_h"), domain::FERRY_SHIPS_PER_H)?,
        }
    } else {
        let name: &Spanned<String> = c.file.as_ref().expect("one of the three was given");
        FerrySchedule::Timetable {
            departures_s: ctx
                .files
                .get(name.get_ref())
                .and_then(|(shown, bytes)| timetable(shown, bytes))
                .map_err(|message| ctx.err(name.span(), &key("file"), message))?,
        }
    };
    Ok(Crossing {
        chainage_m,
        lpp_m,
        speed_kn,
        schedule,
        from: c
            .from
            .as_ref()
            .map_or(FerrySide::Alternate, |f| *f.get_ref()),
        priority: c
            .priority
            .as_ref()
            .map_or(CrossingPriority::GiveWay, |p| *p.get_ref()),
    })
}

/// The departure times of a timetable read from `shown`: a CSV file with
/// a `t_s` column, times from the start of the run in order. An error
/// names the file and the line.
///
/// ```ignore
/// t_s
/// 900
/// 1800
/// ```
fn timetable(shown: &str, bytes: &[u8]) -> Result<Vec<f64>, String> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(bytes);
    let headers = reader
        .headers()
        .map_err(|e| format!("{shown}:1: {e}"))?
        .clone();
    let Some(at) = headers.iter().position(|h| h == "t_s") else {
        return Err(format!(
            "{shown}:1: needs a column t_s (departure times, s)"
        ));
    };
    let mut times: Vec<f64> = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            format!("{shown}:{line}: {e}")
        })?;
        let line = record.position().map_or(0, |p| p.line());
        let text = record.get(at).unwrap_or("");
        let t_s = crate::model::units::parse_finite(text)
            .map_err(|_| format!("{shown}:{line}: `t_s`: not a finite number: {text:?}"))?;
        if t_s < 0.0 {
            return Err(format!("{shown}:{line}: `t_s`: negative: {t_s}"));
        }
        if times.last().is_some_and(|&last| t_s < last) {
            return Err(format!(
                "{shown}:{line}: `t_s`: {t_s} s comes before the line above's; sort the file"
            ));
        }
        if times.len() >= domain::MAX_FERRY_DEPARTURES {
            return Err(format!(
                "{shown}:{line}: more than {} departures",
                domain::MAX_FERRY_DEPARTURES
            ));
        }
        times.push(t_s);
    }
    if times.is_empty() {
        return Err(format!("{shown}: no departures"));
    }
    Ok(times)
}

/// The ferry's blocking area (eq. 5, 6 at its length and speed, as every
/// ship's; in a wind widened by its swept width as every ship's is, on the
/// worse of its two courses across), its LOA and breadth (Table 2 and 3
/// medians), m.
pub fn ferry_dimensions(c: &Crossing, scenario: &Scenario) -> (BlockingArea, f64, f64) {
    let mut area = BlockingArea::new(c.lpp_m, c.speed_kn, &scenario.blocking);
    let ship = crate::fleet::particulars::ShipParticulars::median(c.lpp_m);
    if let Some(wind) = scenario.wind {
        let speed_mps = crate::model::units::kn_to_mps(c.speed_kn);
        // The wind's direction off the ferry's course, heading to port or
        // to starboard of the fairway's axis.
        area.s_m += [-90.0, 90.0]
            .map(|turn_deg| {
                let across = crate::model::wind::drift::SteadyWind {
                    from_deg: (wind.from_deg - turn_deg + 540.0).rem_euclid(360.0) - 180.0,
                    ..wind
                };
                crate::model::wind::drift::wind_effect(&across, &ship.hull(), speed_mps)
                    .extra_width_m
            })
            .into_iter()
            .fold(0.0, f64::max);
    }
    (area, ship.loa_m, ship.breadth_m)
}

/// The checks of the crossings against the rest of the scenario: the
/// ferry's area holds its hull; the kinematic dynamics; room for the main
/// ships to wait before the crossing's band (two of the fleet's largest
/// areas and the ferry's half-width `s` from each end); the band on a
/// straight reach; no one-way section across it.
pub(super) fn check_crossings(
    scenario: &Scenario,
    file: &ScenarioFile,
    ctx: &Ctx,
) -> Result<(), ScenarioError> {
    let Some(list) = &file.traffic.crossing else {
        return Ok(());
    };
    let (max_r_m, _, _) = scenario.factory().extremes();
    let length_m = scenario.fairway.length_m;
    for (c, w) in scenario.crossings.iter().zip(list.get_ref()) {
        let (area, _, _) = ferry_dimensions(c, scenario);
        area.check_holds_hull(c.lpp_m)
            .map_err(|e| ctx.err(w.lpp_m.span(), "traffic.crossing.lpp_m", e))?;
        let room_m = area.s_m + 2.0 * max_r_m;
        if c.chainage_m < room_m || length_m - c.chainage_m < room_m {
            return Err(ctx.err(
                w.chainage_m.span(),
                "traffic.crossing.chainage_m",
                format!(
                    "lies {:.1} m from the nearer end of the {length_m} m fairway; main ships \
                     need {room_m:.1} m on each side to wait in (the ferry's s = {:.1} m and two \
                     of the fleet's largest areas, r = {max_r_m:.1} m)",
                    c.chainage_m.min(length_m - c.chainage_m),
                    area.s_m
                ),
            ));
        }
        let (a_m, b_m) = (c.chainage_m - area.s_m, c.chainage_m + area.s_m);
        if scenario.waterway.centreline().max_curvature_per_m(a_m, b_m) > 0.0 {
            return Err(ctx.err(
                w.chainage_m.span(),
                "traffic.crossing.chainage_m",
                format!(
                    "the ferry's area spans {a_m:.1}–{b_m:.1} m along the fairway, which reaches \
                     into a bend; put the crossing on a straight reach"
                ),
            ));
        }
        if let Some(s) = scenario
            .one_way
            .iter()
            .find(|s| s.from_m < b_m + max_r_m && a_m - max_r_m < s.to_m)
        {
            return Err(ctx.err(
                w.chainage_m.span(),
                "traffic.crossing.chainage_m",
                format!(
                    "the crossing's band ({a_m:.1}–{b_m:.1} m, and the fleet's largest r) \
                     overlaps the one-way section from {} m to {} m; keep them apart",
                    s.from_m, s.to_m
                ),
            ));
        }
    }
    Ok(())
}
