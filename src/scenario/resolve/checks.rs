//! The cross-field checks, after every key has passed alone: sizes, the
//! path, two-way halves, the measurement layout and the step.

use toml::Spanned;

use crate::model::domain;
use crate::model::traffic::blocking::BlockingArea;
use crate::model::units::SECONDS_PER_HOUR;
use crate::scenario::file::ScenarioFile;
use crate::scenario::{
    DemandModel, Dynamics, EntryBand, EntryPolicy, InitialState, Scenario, ScenarioError,
};

use super::Ctx;
use super::fairway::{theory_width_m, width_span};

/// Cross-field checks of size, after every key has passed alone: the
/// fastest ship, the ships the fairway holds, the lanes, the arrivals.
pub(super) fn check_size(
    scenario: &Scenario,
    file: &ScenarioFile,
    ctx: &Ctx,
) -> Result<(), ScenarioError> {
    let (_, _, max_speed_mps) = scenario.factory().extremes();
    let max_speed_kn = crate::model::units::mps_to_kn(max_speed_mps);
    if max_speed_kn > domain::SPEED_KN.max {
        let span = file
            .fleet
            .speed
            .as_ref()
            .map_or_else(|| file.fleet.length.span(), Spanned::span);
        return Err(ctx.err(
            span,
            "fleet.speed",
            format!(
                "the fastest ship would sail at {max_speed_kn:.0} kn (its residual at +3 SD); \
                 at most {} kn: use a smaller residual_sd or shorter ships",
                domain::SPEED_KN.max
            ),
        ));
    }
    let ships = scenario.ships_at_close_packing();
    if ships > domain::MAX_SHIPS_PRESENT {
        let (key, span) = match &file.fairway.length_m {
            Some(v) => ("fairway.length_m", v.span()),
            None => ("fairway.width_m", width_span(file)),
        };
        return Err(ctx.err(
            span,
            key,
            format!(
                "the fairway holds about {ships:.2e} ships at close packing (W L ρ_max); \
                 at most {:.0e}: use a shorter or narrower fairway",
                domain::MAX_SHIPS_PRESENT
            ),
        ));
    }
    if scenario.entry.policy == EntryPolicy::Lanes {
        let spacing_m = scenario
            .entry
            .lane_spacing_m
            .unwrap_or(scenario.reference.area.s_m);
        let lanes = scenario.fairway.width_m / spacing_m;
        if lanes > domain::MAX_LANES {
            let span = file
                .entry
                .lane_spacing_m
                .as_ref()
                .map_or_else(|| width_span(file), Spanned::span);
            return Err(ctx.err(
                span,
                "entry.lane_spacing_m",
                format!(
                    "{lanes:.0} lanes of {spacing_m} m across {} m; at most {:.0}",
                    scenario.fairway.width_m,
                    domain::MAX_LANES
                ),
            ));
        }
    }
    if scenario.time.initial == InitialState::Empty {
        let reach_s = scenario.first_reach_s();
        if scenario.measure.window_end_s <= reach_s {
            return Err(ctx.err(
                file.time.measure_h.span(),
                "time.measure_h",
                format!(
                    "the window closes at {:.0} s, before the first ship can reach the gate at \
                     {:.0} m (about {reach_s:.0} s at the fastest desired speed): nothing would \
                     be measured; lengthen time.warmup_h or time.measure_h, or move \
                     measure.gate_x_m",
                    scenario.measure.window_end_s, scenario.measure.gate_x_m
                ),
            ));
        }
    }
    let arrivals = match &scenario.demand {
        DemandModel::Saturated => None,
        DemandModel::Poisson { ships_per_h } => {
            // The up direction's rate counts too on a two-way fairway.
            let rate_per_h = if scenario.traffic.is_one_way() {
                *ships_per_h
            } else {
                ships_per_h * (1.0 + scenario.traffic.up_demand_ratio)
            };
            Some(rate_per_h * scenario.measure.window_end_s / SECONDS_PER_HOUR)
        }
        DemandModel::Profile { rates } => Some(rates.arrivals(scenario.measure.window_end_s)),
        // Counted as it was read.
        DemandModel::Schedule { .. } => None,
    };
    if let Some(arrivals) = arrivals
        && arrivals > domain::MAX_ARRIVALS
    {
        let span = file.demand.as_ref().map_or(0..0, Spanned::span);
        let key = if matches!(scenario.demand, DemandModel::Profile { .. }) {
            "demand.rates"
        } else {
            "demand.ships_per_h"
        };
        return Err(ctx.err(
            span,
            key,
            format!(
                "{arrivals:.2e} arrivals over the run; at most {:.0e}: lower the demand or \
                 shorten the run",
                domain::MAX_ARRIVALS
            ),
        ));
    }
    Ok(())
}

/// Straight entrance leg a bending fairway needs, in the fleet's largest
/// `r` (times the engine's reach factor): entering ships are placed by the
/// curvilinear rule, exact only on a straight leg.
pub const STRAIGHT_ENTRANCE_IN_R: f64 = 2.0;

/// What the engine does not do on a fairway that narrows or bends: bends
/// the fleet cannot steer, Nomoto ships that would have to merge, and the
/// strip lattice (laid out for one width); and every ship must fit the
/// narrowest band.
pub(super) fn check_path(
    scenario: &Scenario,
    file: &ScenarioFile,
    ctx: &Ctx,
) -> Result<(), ScenarioError> {
    let waterway = &scenario.waterway;
    if waterway.is_uniform_straight() {
        return Ok(());
    }
    let path_span = || {
        let f = &file.fairway;
        f.centreline_m
            .as_ref()
            .map(Spanned::span)
            .or_else(|| f.centreline_geojson.as_ref().map(Spanned::span))
            .or_else(|| f.width_profile.as_ref().map(Spanned::span))
            .unwrap_or(0..0)
    };
    if scenario.dynamics == Dynamics::Nomoto {
        if !waterway.width().is_constant() && scenario.entry.band == EntryBand::Entrance {
            return Err(ctx.err(
                path_span(),
                "entry.band",
                "the Nomoto dynamics have no merging: on a fairway that narrows their ships \
                 enter where the water leads through (entry.band = \"through\"), or use \
                 \"kinematic\"",
            ));
        }
        check_steerable(scenario, file, ctx)?;
    }
    if scenario.time.initial == InitialState::Lattice
        || scenario.entry.policy == EntryPolicy::Lattice
    {
        return Err(ctx.err(
            path_span(),
            if scenario.time.initial == InitialState::Lattice {
                "time.initial"
            } else {
                "entry.policy"
            },
            "the strip lattice is laid out for a straight fairway of one width; use another \
             entry policy and an empty start on a fairway that bends or narrows",
        ));
    }
    let (max_r_m, _, _) = scenario.factory().extremes();
    let corners = waterway.centreline().corners();
    // Ships enter at chainage 0, and on a two-way fairway also at the end.
    let mut entrances = Vec::new();
    if let Some(first) = corners.first() {
        entrances.push(("first", "the entrance", first.point, first.start_m));
    }
    if let (Some(last), false) = (corners.last(), scenario.traffic.is_one_way()) {
        entrances.push((
            "last",
            "the up entrance (the far end)",
            last.point,
            waterway.length_m() - last.end_m,
        ));
    }
    for (which, entrance, point, leg_m) in entrances {
        let r_m = waterway
            .centreline()
            .bend_radius_m()
            .expect("a corner has a radius");
        let needed_m =
            STRAIGHT_ENTRANCE_IN_R * max_r_m * r_m / (r_m - 0.5 * waterway.width().max_m());
        if leg_m < needed_m {
            return Err(ctx.err(
                path_span(),
                "fairway.centreline_m",
                format!(
                    "the {which} bend (corner {point}) is {leg_m:.1} m from {entrance}; ships \
                     enter on a straight leg of at least {needed_m:.1} m ({STRAIGHT_ENTRANCE_IN_R} \
                     times the largest blocking area r = {max_r_m:.1} m, widened for the bend)"
                ),
            ));
        }
    }
    let (narrow_at_m, narrow_m) = waterway.width().narrowest();
    let (clearance_m, sag_m) = largest_clearance_m(scenario);
    if 2.0 * (clearance_m + sag_m) >= narrow_m {
        return Err(ctx.err(
            path_span(),
            "fairway.width_profile",
            format!(
                "the fleet's largest ship needs {:.1} m of width (a bank clearance of {clearance_m:.1} m \
                 each side{}), more than the {narrow_m} m at chainage {narrow_at_m} m",
                2.0 * (clearance_m + sag_m),
                if sag_m > 0.0 { format!(" and {sag_m:.2} m swept in the bends") } else { String::new() }
            ),
        ));
    }
    Ok(())
}

/// Two-way: each half, from its bank to the divider, must hold the fleet's
/// largest ship where the fairway is narrowest, and the reference ship's
/// theory.
pub(super) fn check_two_way(
    scenario: &Scenario,
    file: &ScenarioFile,
    ctx: &Ctx,
) -> Result<(), ScenarioError> {
    if scenario.traffic.is_one_way() {
        return Ok(());
    }
    let t = &file.traffic;
    let (span, key) = match (&t.passing_distance_m, &t.separation_m) {
        (Some(p), _) if scenario.traffic.passing_distance_m >= scenario.traffic.separation_m => {
            (p.span(), "traffic.passing_distance_m")
        }
        (_, Some(s)) => (s.span(), "traffic.separation_m"),
        _ => (
            t.directions.as_ref().map_or(0..0, Spanned::span),
            "traffic.directions",
        ),
    };
    let half = scenario.down_half();
    let (narrow_at_m, lane_m) = half.narrowest_lane();
    let narrow_m = scenario.waterway.width().at_m(narrow_at_m);
    let (clearance_m, sag_m) = largest_clearance_m(scenario);
    let needed_m = 2.0 * (clearance_m + sag_m);
    if lane_m <= needed_m {
        let one_way = scenario
            .one_way
            .iter()
            .find(|s| s.from_m <= narrow_at_m && narrow_at_m <= s.to_m);
        let remedy = match one_way {
            Some(s) if scenario.dynamics == Dynamics::Nomoto => format!(
                ": under the Nomoto dynamics, which have no merging, each direction keeps its \
                 half in the one-way section from {} m to {} m too; use behaviour.dynamics = \
                 \"kinematic\" to sail it over its whole width",
                s.from_m, s.to_m
            ),
            Some(s) if !s.is_one_lane() => format!(
                ": the one-way section from {} m to {} m sets min_lpp_m = {} m, so smaller ships \
                 meet there and each direction keeps its half; without min_lpp_m every ship \
                 takes turns and sails its whole width",
                s.from_m, s.to_m, s.min_lpp_m
            ),
            // On a one-lane section's end: ships must be back in their half.
            Some(s) => format!(
                ": ships are back in their half at the ends of the one-way section from {} m to \
                 {} m, so start and end it where each half holds them",
                s.from_m, s.to_m
            ),
            None if scenario.waterway.width().is_constant() => String::new(),
            None => " (for two-way traffic): widen it, or declare the stretch one-way with \
                     [[traffic.one_way]], where the directions take turns and each sails the \
                     whole width"
                .to_string(),
        };
        return Err(ctx.err(
            span,
            key,
            format!(
                "a separation of {} m and a passing distance of {} m leave each direction \
                 {lane_m:.1} m of the {narrow_m} m {}; the fleet's largest ship needs \
                 {needed_m:.1} m{remedy}",
                scenario.traffic.separation_m,
                scenario.traffic.passing_distance_m,
                if scenario.waterway.width().is_constant() {
                    "fairway".to_string()
                } else {
                    format!("at chainage {narrow_at_m} m")
                }
            ),
        ));
    }
    let mut fairway = scenario.fairway;
    fairway.width_m = theory_width_m(&half, scenario.reference.lpp_m);
    scenario
        .reference
        .theories(&scenario.fleet, &fairway, &scenario.blocking)
        .map_err(|e| ctx.err(span, key, format!("in each direction's half: {e}")))?;
    Ok(())
}

/// The widest clearance, m, a ship of the fleet keeps from a bank: its
/// `s/2` (or the given clearance) with the wind's widening; and the
/// sagitta its hull sweeps in the bends, m.
pub(super) fn largest_clearance_m(scenario: &Scenario) -> (f64, f64) {
    let (_, max_s_m, _) = scenario.factory().extremes();
    let clearance_m = scenario
        .fairway
        .bank_clearance_m
        .map_or(max_s_m / 2.0, |b| {
            b + (max_s_m - scenario.reference.area.s_m).max(0.0) / 2.0
        });
    let loa_m = crate::model::traffic::loa::loa_from_lpp(scenario.fleet.length.max_lpp_m());
    let sag_m = if scenario.waterway.has_bends() {
        scenario
            .waterway
            .bend_sagitta_m(loa_m)
            .unwrap_or(f64::INFINITY)
    } else {
        0.0
    };
    (clearance_m, sag_m)
}

/// Under the Nomoto dynamics every bend must be one the autopilot steers
/// every ship through with rudder to spare (`docs/simulator.md` §7.7): at
/// the corners of the fleet's (length, speed) box, on the inner bank's
/// radius, the rudder never goes hard over and the ship comes back onto
/// its lane.
pub(super) fn check_steerable(
    scenario: &Scenario,
    file: &ScenarioFile,
    ctx: &Ctx,
) -> Result<(), ScenarioError> {
    let factory = scenario.factory();
    let worst = factory.worst_tracking();
    if !worst.hard_over && worst.settled {
        return Ok(());
    }
    let span = file
        .fairway
        .bend_radius_m
        .as_ref()
        .map_or(0..0, Spanned::span);
    let radius_m = scenario.waterway.inner_bank_radius_m().unwrap_or(f64::NAN);
    let longest = factory.length.max_lpp_m();
    Err(ctx.err(
        span,
        "fairway.bend_radius_m",
        format!(
            "a bend of inner-bank radius {radius_m:.1} m is tighter than the fleet's ships can \
             steer under the Nomoto dynamics: following it, the autopilot {} (Lpp up to \
             {longest} m, K′ {:.3}, T′ {:.3}); use a larger bend_radius_m or \
             dynamics = \"kinematic\"",
            if worst.hard_over {
                format!(
                    "puts the rudder hard over ({:.0}°)",
                    crate::model::manoeuvring::manoeuvre::TURNING_RUDDER_DEG
                )
            } else {
                "does not bring the ship back onto its lane".to_string()
            },
            scenario.nomoto_indices.0,
            scenario.nomoto_indices.1,
        ),
    ))
}

/// The measurement sees blocking areas only if the fairway holds one
/// before and one after each gate: within `r` of the entrance ships are
/// placed by the entry, not kept apart by a leader, and within `r` of the
/// exit a ship's leader has already left (`fairway.length_m = 20` with 25 m
/// ships once gave 1800 ships/h and a packing of 8.9). Likewise the region
/// must be at least one area long. `r` is the reference ship's.
pub(super) fn check_layout(
    scenario: &Scenario,
    file: &ScenarioFile,
    ctx: &Ctx,
) -> Result<(), ScenarioError> {
    let r_m = scenario.reference.area.r_m;
    let length_m = scenario.fairway.length_m;
    let m = &file.measure;
    let length_span = || file.fairway.length_m.as_ref().map_or(0..0, Spanned::span);
    if length_m < 2.0 * r_m {
        return Err(ctx.err(
            length_span(),
            "fairway.length_m",
            format!(
                "a fairway of {length_m} m cannot hold a blocking area (r {r_m:.1} m) before and \
                 after its gate: give fairway.length_m of at least {:.0} m (2 r)",
                (2.0 * r_m).ceil()
            ),
        ));
    }
    let gates: Vec<f64> = if scenario.gates_m.is_empty() {
        vec![scenario.measure.gate_x_m]
    } else {
        scenario.gates_m.clone()
    };
    if let Some(&gate_m) = gates.iter().find(|&&g| g < r_m || length_m - g < r_m) {
        let (key, span) = match (&m.gate_x_m, &m.gate_chainage_m) {
            (Some(v), _) => ("measure.gate_x_m", v.span()),
            (None, Some(v)) => ("measure.gate_chainage_m", v.span()),
            (None, None) => ("fairway.length_m", length_span()),
        };
        return Err(ctx.err(
            span,
            key,
            format!(
                "the gate at {gate_m} m lies within one blocking area (r {r_m:.1} m) of an end of \
                 the {length_m} m fairway (fairway.length_m): place every gate from {:.0} m to \
                 {:.0} m",
                r_m.ceil(),
                (length_m - r_m).floor()
            ),
        ));
    }
    let region_m = scenario.measure.region_x1_m - scenario.measure.region_x0_m;
    if region_m < r_m {
        let (key, span) = match (&m.region_x_m, &m.region_chainage_m) {
            (Some(v), _) => ("measure.region_x_m", v.span()),
            (None, Some(v)) => ("measure.region_chainage_m", v.span()),
            (None, None) => ("fairway.length_m", length_span()),
        };
        return Err(ctx.err(
            span,
            key,
            format!(
                "the region is {region_m} m long, shorter than one blocking area (r {r_m:.1} m): \
                 give a region at least {:.0} m long",
                r_m.ceil()
            ),
        ));
    }
    Ok(())
}

/// The cross-field check of the step: one step is shorter than half the
/// smallest blocking area.
pub(super) fn check_fit(
    scenario: &Scenario,
    file: &ScenarioFile,
    ctx: &Ctx,
) -> Result<(), ScenarioError> {
    let factory = scenario.factory();
    let (_, _, max_speed_mps) = factory.extremes();
    let shortest = scenario.fleet.length.min_lpp_m();
    let smallest_r_m = BlockingArea::new(
        shortest,
        scenario.fleet.speed.min_kn(shortest),
        &scenario.blocking,
    )
    .r_m
    .min(
        BlockingArea::new(
            shortest,
            scenario.fleet.speed.max_kn(shortest),
            &scenario.blocking,
        )
        .r_m,
    );
    let step_m = max_speed_mps * scenario.time.dt_s;
    if step_m > smallest_r_m / 2.0 {
        return Err(ctx.err(
            file.time.dt_s.span(),
            "time.dt_s",
            format!(
                "a step of {:.1} m at the fastest speed is more than half the smallest blocking \
                 area ({smallest_r_m:.1} m); use a dt_s below {:.2} s",
                step_m,
                scenario.time.dt_s * smallest_r_m / (2.0 * step_m)
            ),
        ));
    }
    Ok(())
}

/// One-way sections: the kinematic dynamics (a ship must be able to stop
/// at the near end when the other direction gets the section), and room
/// at both ends of the fairway for ships to wait in: two of the fleet's
/// largest areas between each end and the section.
pub(super) fn check_one_way(
    scenario: &Scenario,
    file: &ScenarioFile,
    ctx: &Ctx,
) -> Result<(), ScenarioError> {
    let Some(list) = &file.traffic.one_way else {
        return Ok(());
    };
    if scenario.time.initial == InitialState::Lattice {
        return Err(ctx.err(
            list.span(),
            "traffic.one_way",
            "one-way sections start empty, and the lattice warm start fills the whole fairway \
             with both directions: use time.initial = \"empty\"",
        ));
    }
    let (max_r_m, _, _) = scenario.factory().extremes();
    let room_m = 2.0 * max_r_m;
    let length_m = scenario.fairway.length_m;
    for (section, w) in scenario.one_way.iter().zip(list.get_ref()) {
        if section.from_m < room_m {
            return Err(ctx.err(
                w.from_m.span(),
                "traffic.one_way.from_m",
                format!(
                    "leaves {} m before the section for down ships to wait in; they need at \
                     least {room_m:.1} m (two of the fleet's largest areas, r = {max_r_m:.1} m)",
                    section.from_m
                ),
            ));
        }
        if length_m - section.to_m < room_m {
            return Err(ctx.err(
                w.to_m.span(),
                "traffic.one_way.to_m",
                format!(
                    "leaves {} m after the section for up ships to wait in; they need at least \
                     {room_m:.1} m (two of the fleet's largest areas, r = {max_r_m:.1} m)",
                    length_m - section.to_m
                ),
            ));
        }
    }
    Ok(())
}
