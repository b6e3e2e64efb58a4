//! Validation and resolution: [`ScenarioFile`] → [`Scenario`]. Every check
//! names the file, line, column and key; nothing runs on error.

use std::ops::Range;

use toml::Spanned;

use super::file::{DemandFile, GateChainages, LengthFile, ScenarioFile, SpeedFile};
use super::{
    DemandModel, Directions, Dynamics, EntryPolicy, EntrySpec, FairwaySpec, FleetSpec,
    InitialState, MeasureSpec, ParticularsMode, PathSpec, RateProfile, ReferenceShip, Scenario,
    ScenarioError, Schedule, ScheduledArrival, TimeSpec, TrafficSpec,
};
use crate::fleet::length::LengthDistribution;
use crate::fleet::speed::SpeedModel;
use crate::geometry::centreline::{Centreline, CentrelineError};
use crate::geometry::waterway::Waterway;
use crate::geometry::width::WidthProfile;
use crate::model::domain::{self, Bounds};
use crate::model::manoeuvring::manoeuvre::default_indices;
use crate::model::traffic::blocking::{BlockingArea, BlockingParams, S_OVER_R};
use crate::model::traffic::speed::SPEED_RESIDUAL_SD_LOG10;
use crate::model::units::{SECONDS_PER_HOUR, lambda_from_lpp};
use crate::model::wind::drift::SteadyWind;

/// Largest number of steps a run may take; more is almost surely a typo.
pub const MAX_STEPS: f64 = 1e9;

/// Default interval between relative-position samples, s.
pub const DEFAULT_RELATIVE_SAMPLE_S: f64 = 60.0;

/// Default interval of the time series, s.
pub const DEFAULT_INTERVAL_S: f64 = 300.0;

/// Where errors are reported: the source's name and text.
struct Ctx<'a> {
    source_name: &'a str,
    text: &'a str,
}

impl Ctx<'_> {
    fn err(&self, span: Range<usize>, key: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError::at(self.source_name, self.text, span, Some(key), message)
    }

    /// The value of `key` if it lies in `bounds` ([`crate::model::domain`]).
    fn within(
        &self,
        value: &Spanned<f64>,
        key: &str,
        bounds: Bounds,
    ) -> Result<f64, ScenarioError> {
        bounds
            .check(*value.get_ref())
            .map_err(|message| self.err(value.span(), key, message))
    }
}

/// Parses and validates a scenario from `text`, read from `source_name`.
///
/// ```
/// let scenario = fairway::scenario::resolve::parse(
///     fairway::scenario::DEFAULT_SCENARIO_SOURCE,
///     fairway::scenario::DEFAULT_SCENARIO_TOML,
/// ).unwrap();
/// assert_eq!(scenario.fairway.width_m, 250.0);
/// ```
pub fn parse(source_name: &str, text: &str) -> Result<Scenario, ScenarioError> {
    let file: ScenarioFile =
        toml::from_str(text).map_err(|e| ScenarioError::from_toml(source_name, text, &e))?;
    resolve(&file, &Ctx { source_name, text })
}

fn resolve(file: &ScenarioFile, ctx: &Ctx) -> Result<Scenario, ScenarioError> {
    let name = file.name.get_ref().trim().to_string();
    if name.is_empty() || name.contains(['/', '\\']) || name.starts_with('.') {
        return Err(ctx.err(
            file.name.span(),
            "name",
            "must be a non-empty name without slashes or a leading dot (it names the output folder)",
        ));
    }
    let fleet = fleet(file, ctx)?;
    let blocking = blocking(file, ctx)?;
    check_areas_hold_hulls(&fleet, &blocking, file, ctx)?;
    let ResolvedFairway {
        spec: fairway,
        waterway,
        path,
    } = fairway(file, ctx, &fleet, &blocking)?;
    let time = time(file, ctx)?;
    let (measure, gates_m) = measure(file, ctx, &fairway, &time)?;
    let demand = demand(file, ctx, &fleet)?;
    let entry = EntrySpec {
        policy: file.entry.policy.unwrap_or(EntryPolicy::Earliest),
        lane_spacing_m: file
            .entry
            .lane_spacing_m
            .as_ref()
            .map(|v| ctx.within(v, "entry.lane_spacing_m", domain::LANE_SPACING_M))
            .transpose()?,
    };
    let lateral_speed_mps = file
        .behaviour
        .lateral_speed_mps
        .as_ref()
        .map(|v| ctx.within(v, "behaviour.lateral_speed_mps", domain::LATERAL_SPEED_MPS))
        .transpose()?
        .unwrap_or(if waterway.width().is_constant() {
            0.0
        } else {
            DEFAULT_MERGE_LATERAL_SPEED_MPS
        });
    let dynamics = file.behaviour.dynamics.unwrap_or(Dynamics::Kinematic);
    let wind = wind(file, ctx)?;
    // The reference ship must fit between the banks.
    let reference = ReferenceShip::new(&fleet, &fairway, &blocking, wind.as_ref());
    let (theory, possible_theory) =
        reference
            .theories(&fleet, &fairway, &blocking)
            .map_err(|e| {
                let key = if file.fairway.width_m.is_some() {
                    "fairway.width_m"
                } else if file.fairway.width_profile.is_some() {
                    "fairway.width_profile"
                } else {
                    "fairway.width_over_s"
                };
                ctx.err(width_span(file), key, e.to_string())
            })?;
    let scenario = Scenario {
        name,
        seed: file.seed.get_ref().0,
        fairway,
        path,
        waterway,
        measure,
        gates_m,
        fleet,
        blocking,
        demand,
        entry,
        lateral_speed_mps,
        traffic: traffic(file, ctx)?,
        dynamics,
        wind,
        time,
        reference,
        theory,
        possible_theory,
        nomoto_indices: match dynamics {
            Dynamics::Nomoto => default_indices(reference.lpp_m),
            Dynamics::Kinematic => (0.0, 1.0),
        },
    };
    check_size(&scenario, file, ctx)?;
    check_layout(&scenario, file, ctx)?;
    check_fit(&scenario, file, ctx)?;
    check_path(&scenario, file, ctx)?;
    check_two_way(&scenario, file, ctx)?;
    Ok(scenario)
}

/// Cross-field checks of size, after every key has passed alone: the
/// fastest ship, the ships the fairway holds, the lanes, the arrivals.
fn check_size(scenario: &Scenario, file: &ScenarioFile, ctx: &Ctx) -> Result<(), ScenarioError> {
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
            Some(ships_per_h * scenario.measure.window_end_s / SECONDS_PER_HOUR)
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

/// Lateral speed on a fairway that narrows when `behaviour.lateral_speed_mps`
/// is not given, m/s: without one, a ship outside the narrow band could
/// never merge into it.
pub const DEFAULT_MERGE_LATERAL_SPEED_MPS: f64 = 0.5;

/// Straight entrance leg a bending fairway needs, in the fleet's largest
/// `r` (times the engine's reach factor): entering ships are placed by the
/// curvilinear rule, exact only on a straight leg.
pub const STRAIGHT_ENTRANCE_IN_R: f64 = 2.0;

/// What the engine does not do on a fairway that narrows or bends: the
/// Nomoto dynamics on a fairway that narrows (they have no merging), bends
/// the fleet cannot steer, and the strip lattice (laid out for one width);
/// and every ship must fit the narrowest band.
fn check_path(scenario: &Scenario, file: &ScenarioFile, ctx: &Ctx) -> Result<(), ScenarioError> {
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
        if !waterway.width().is_constant() {
            return Err(ctx.err(
                path_span(),
                "behaviour.dynamics",
                "the Nomoto dynamics run on fairways of one width (straight or bending); use \
                 \"kinematic\" on a fairway that narrows",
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

/// Default fairway length, in largest blocking areas `r`.
pub const DEFAULT_LENGTH_IN_R: f64 = 25.0;

/// The span to point at for fairway errors: the width key, or the table.
fn width_span(file: &ScenarioFile) -> Range<usize> {
    let f = &file.fairway;
    f.width_m
        .as_ref()
        .map(Spanned::span)
        .or_else(|| f.width_over_s.as_ref().map(Spanned::span))
        .or_else(|| f.width_profile.as_ref().map(Spanned::span))
        .unwrap_or(0..0)
}

/// The fairway's numbers, its shape, and the path keys as given.
struct ResolvedFairway {
    spec: FairwaySpec,
    waterway: Waterway,
    path: Option<PathSpec>,
}

fn fairway(
    file: &ScenarioFile,
    ctx: &Ctx,
    fleet: &FleetSpec,
    blocking: &BlockingParams,
) -> Result<ResolvedFairway, ScenarioError> {
    let f = &file.fairway;
    let lpp_m = fleet.length.reference_lpp_m();
    let speed_kn = fleet.speed.median_kn(lpp_m);
    let reference = BlockingArea::new(lpp_m, speed_kn, blocking);
    let width_m = match (&f.width_m, &f.width_over_s, &f.width_profile) {
        (Some(w), None, None) => Some(ctx.within(w, "fairway.width_m", domain::WIDTH_M)?),
        (None, Some(ratio), None) => {
            Some(ctx.within(ratio, "fairway.width_over_s", domain::WIDTH_OVER_S)? * reference.s_m)
        }
        (None, None, Some(_)) => None,
        (None, None, None) => {
            return Err(ctx.err(
                0..0,
                "fairway",
                "missing the width: give width_m (m), width_over_s (in units of s) or \
                 width_profile ([[chainage_m, width_m], …])",
            ));
        }
        _ => {
            return Err(ctx.err(
                width_span(file),
                "fairway.width_m",
                "give one of width_m, width_over_s and width_profile",
            ));
        }
    };
    let longest = fleet.length.max_lpp_m();
    let largest_r_m = BlockingArea::new(longest, fleet.speed.min_kn(longest), blocking)
        .r_m
        .max(BlockingArea::new(longest, fleet.speed.max_kn(longest), blocking).r_m);
    let bend_radius_m = f
        .bend_radius_m
        .as_ref()
        .map(|v| ctx.within(v, "fairway.bend_radius_m", domain::BEND_RADIUS_M))
        .transpose()?;
    let geojson = geojson_centreline(f, ctx)?;
    let given_points = match (&f.centreline_m, &geojson) {
        (Some(points), None) => Some((points.get_ref().clone(), points.span())),
        (None, Some((source, span))) => Some((source.projection.points_m.clone(), span.clone())),
        (None, None) => None,
        (Some(_), Some((_, span))) => {
            return Err(ctx.err(
                span.clone(),
                "fairway.centreline_geojson",
                "give centreline_m or centreline_geojson, not both",
            ));
        }
    };
    let centreline_key = if geojson.is_some() {
        "fairway.centreline_geojson"
    } else {
        "fairway.centreline_m"
    };
    let centreline = match (&given_points, &f.length_m) {
        (Some((points, points_span)), None) => {
            Centreline::new(points, bend_radius_m).map_err(|e| {
                let key = match e {
                    CentrelineError::NoRadius(..) | CentrelineError::ArcDoesNotFit { .. } => {
                        "fairway.bend_radius_m"
                    }
                    _ => centreline_key,
                };
                let span = match (key, &f.bend_radius_m) {
                    ("fairway.bend_radius_m", Some(r)) => r.span(),
                    _ => points_span.clone(),
                };
                ctx.err(span, key, format!("the centreline {e}"))
            })?
        }
        (Some(_), Some(v)) => {
            return Err(ctx.err(
                v.span(),
                "fairway.length_m",
                "give length_m or a centreline, not both (the length is the centreline's)",
            ));
        }
        (None, length) => {
            if let Some(r) = &f.bend_radius_m {
                return Err(ctx.err(
                    r.span(),
                    "fairway.bend_radius_m",
                    "rounds the corners of a centreline, and none is given",
                ));
            }
            Centreline::straight(match length {
                Some(v) => ctx.within(v, "fairway.length_m", domain::FAIRWAY_LENGTH_M)?,
                None => DEFAULT_LENGTH_IN_R * largest_r_m,
            })
        }
    };
    if !domain::FAIRWAY_LENGTH_M.contains(centreline.length_m()) {
        let span = given_points.as_ref().map_or(0..0, |(_, span)| span.clone());
        return Err(ctx.err(
            span,
            centreline_key,
            format!(
                "is {} m long; {}",
                centreline.length_m(),
                domain::FAIRWAY_LENGTH_M
                    .check(centreline.length_m())
                    .unwrap_err()
            ),
        ));
    }
    let width = match (&f.width_profile, width_m) {
        (Some(points), _) => {
            WidthProfile::new(points.get_ref(), centreline.length_m()).map_err(|e| {
                ctx.err(
                    points.span(),
                    "fairway.width_profile",
                    format!("the width profile {e}"),
                )
            })?
        }
        (None, Some(w)) => WidthProfile::constant(w),
        (None, None) => unreachable!("a width is given"),
    };
    let waterway = Waterway::new(centreline, width);
    if let Some((points, _)) = &given_points {
        check_bends(&waterway, points, file, ctx, fleet)?;
    }
    let path = (given_points.is_some() || f.width_profile.is_some()).then(|| PathSpec {
        centreline_m: given_points.as_ref().map(|(points, _)| points.clone()),
        centreline_geojson: geojson.map(|(source, _)| source),
        bend_radius_m,
        width_profile: f.width_profile.as_ref().map(|v| v.get_ref().clone()),
    });
    let width_m = theory_width_m(&waterway, lpp_m);
    Ok(ResolvedFairway {
        spec: FairwaySpec {
            width_m,
            length_m: waterway.length_m(),
            bank_clearance_m: file
                .fairway
                .bank_clearance_m
                .as_ref()
                .map(|v| ctx.within(v, "fairway.bank_clearance_m", domain::BANK_CLEARANCE_M))
                .transpose()?,
        },
        waterway,
        path,
    })
}

/// The centreline of `centreline_geojson`, read from beside the scenario
/// file and projected, with the key's span.
fn geojson_centreline(
    f: &super::file::FairwayFile,
    ctx: &Ctx,
) -> Result<Option<(super::spec::GeoJsonSource, Range<usize>)>, ScenarioError> {
    let Some(v) = &f.centreline_geojson else {
        return Ok(None);
    };
    let key = "fairway.centreline_geojson";
    let folder = std::path::Path::new(ctx.source_name)
        .parent()
        .unwrap_or(std::path::Path::new(""));
    let path = folder.join(v.get_ref());
    let fail = |message: String| ctx.err(v.span(), key, message);
    let size = std::fs::metadata(&path)
        .map_err(|e| fail(format!("cannot read {}: {e}", path.display())))?
        .len();
    if size > crate::geometry::lonlat::MAX_BYTES {
        return Err(fail(format!(
            "{} is {size} bytes; at most {} are read",
            path.display(),
            crate::geometry::lonlat::MAX_BYTES
        )));
    }
    let text = std::fs::read_to_string(&path)
        .map_err(|e| fail(format!("cannot read {}: {e}", path.display())))?;
    let projection = crate::geometry::lonlat::project(&text)
        .map_err(|e| fail(format!("{} {e}", path.display())))?;
    Ok(Some((
        super::spec::GeoJsonSource {
            file: v.get_ref().clone(),
            projection,
        },
        v.span(),
    )))
}

/// The width the theory of a fairway is evaluated at: its width (or one
/// direction's half) on a straight fairway of one width, else the
/// bottleneck's ([`bottleneck_width_m`]).
pub fn theory_width_m(waterway: &Waterway, lpp_m: f64) -> f64 {
    if waterway.is_uniform_straight() {
        waterway.lane_width_m(0.0)
    } else {
        bottleneck_width_m(waterway, lpp_m)
    }
}

/// The width left at the narrowest place: its width, less the reference
/// hull's sagitta from each bank on a fairway with bends (Table 3 LOA of
/// `lpp_m`).
pub fn bottleneck_width_m(waterway: &Waterway, lpp_m: f64) -> f64 {
    let loa_m = crate::model::traffic::loa::loa_from_lpp(lpp_m);
    let (at_m, _) = waterway.width().narrowest();
    let narrowest_m = waterway.lane_width_m(at_m);
    narrowest_m - 2.0 * waterway.bend_sagitta_m(loa_m).unwrap_or(narrowest_m)
}

/// `[traffic]`: each distance within its range, and only with two-way.
fn traffic(file: &ScenarioFile, ctx: &Ctx) -> Result<TrafficSpec, ScenarioError> {
    let t = &file.traffic;
    let directions = t
        .directions
        .as_ref()
        .map_or(Directions::OneWay, |d| *d.get_ref());
    let distance = |v: &Option<Spanned<f64>>, key: &str, bounds| {
        v.as_ref()
            .map(|v| {
                if directions == Directions::OneWay {
                    return Err(ctx.err(
                        v.span(),
                        key,
                        "applies to two-way traffic only; set traffic.directions = \"two-way\"",
                    ));
                }
                ctx.within(v, key, bounds)
            })
            .transpose()
            .map(|v| v.unwrap_or(0.0))
    };
    Ok(TrafficSpec {
        directions,
        separation_m: distance(
            &t.separation_m,
            "traffic.separation_m",
            domain::SEPARATION_M,
        )?,
        passing_distance_m: distance(
            &t.passing_distance_m,
            "traffic.passing_distance_m",
            domain::PASSING_DISTANCE_M,
        )?,
    })
}

/// Two-way: each half, from its bank to the divider, must hold the fleet's
/// largest ship where the fairway is narrowest, and the reference ship's
/// theory.
fn check_two_way(scenario: &Scenario, file: &ScenarioFile, ctx: &Ctx) -> Result<(), ScenarioError> {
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
    let half = scenario
        .waterway
        .starboard_half(scenario.traffic.divider_m());
    let (narrow_at_m, narrow_m) = scenario.waterway.width().narrowest();
    let lane_m = half.lane_width_m(narrow_at_m);
    let (clearance_m, sag_m) = largest_clearance_m(scenario);
    let needed_m = 2.0 * (clearance_m + sag_m);
    if lane_m <= needed_m {
        return Err(ctx.err(
            span,
            key,
            format!(
                "a separation of {} m and a passing distance of {} m leave each direction \
                 {lane_m:.1} m of the {narrow_m} m {}; the fleet's largest ship needs {needed_m:.1} m",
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
fn largest_clearance_m(scenario: &Scenario) -> (f64, f64) {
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
fn check_steerable(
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

/// Every bend must be one the fleet can steer: the inner bank's radius at
/// least the steady turning radius `D_p` of Table 2 for the longest ship.
fn check_bends(
    waterway: &Waterway,
    points: &[[f64; 2]],
    file: &ScenarioFile,
    ctx: &Ctx,
    fleet: &FleetSpec,
) -> Result<(), ScenarioError> {
    let Some(r_m) = waterway.centreline().bend_radius_m() else {
        return Ok(());
    };
    let inner_m = r_m - 0.5 * waterway.width().max_m();
    let longest = fleet.length.max_lpp_m();
    let turning_m = crate::model::regression::TURNING_RADIUS.median(lambda_from_lpp(longest));
    if inner_m < turning_m {
        let corner = waterway.centreline().corners()[0];
        let at = points[corner.point];
        let span = file
            .fairway
            .bend_radius_m
            .as_ref()
            .map_or(0..0, Spanned::span);
        return Err(ctx.err(
            span,
            "fairway.bend_radius_m",
            format!(
                "corner {} at ({}, {}): the inner bank's radius, {r_m} − {}/2 = {inner_m:.1} m, \
                 is tighter than the steady turning radius of the fleet's longest ship \
                 ({turning_m:.1} m at Lpp {longest} m, Table 2): use a larger bend_radius_m",
                corner.point,
                at[0],
                at[1],
                waterway.width().max_m()
            ),
        ));
    }
    Ok(())
}

fn fleet(file: &ScenarioFile, ctx: &Ctx) -> Result<FleetSpec, ScenarioError> {
    let length = match file.fleet.length.get_ref().clone() {
        LengthFile::Fixed { lpp_m } => LengthDistribution::Fixed { lpp_m },
        LengthFile::LambdaUniform {
            lambda_min,
            lambda_max,
        } => LengthDistribution::LambdaUniform {
            lambda_min,
            lambda_max,
        },
        LengthFile::LambdaNormal {
            lambda_mean,
            lambda_sd,
            lambda_min,
            lambda_max,
        } => LengthDistribution::LambdaNormal {
            lambda_mean,
            lambda_sd,
            lambda_min: lambda_min.unwrap_or(lambda_mean - 3.0 * lambda_sd),
            lambda_max: lambda_max.unwrap_or(lambda_mean + 3.0 * lambda_sd),
        },
        LengthFile::Histogram {
            lpp_edges_m,
            weights,
        } => LengthDistribution::Histogram {
            lpp_edges_m,
            weights,
        },
    };
    length.validate().map_err(|e| {
        let key = e.key().map_or_else(
            || "fleet.length".to_string(),
            |k| format!("fleet.length.{k}"),
        );
        ctx.err(file.fleet.length.span(), &key, e.to_string())
    })?;
    let speed = match &file.fleet.speed {
        None => SpeedModel::Regression {
            residual_sd: SPEED_RESIDUAL_SD_LOG10,
        },
        Some(spanned) => {
            let model = match spanned.get_ref() {
                SpeedFile::Regression { residual_sd } => SpeedModel::Regression {
                    residual_sd: residual_sd.unwrap_or(SPEED_RESIDUAL_SD_LOG10),
                },
                SpeedFile::Fixed { speed_kn } => SpeedModel::Fixed {
                    speed_kn: *speed_kn,
                },
                SpeedFile::Fitted {
                    intercept,
                    slope,
                    residual_sd,
                } => SpeedModel::Fitted {
                    intercept: *intercept,
                    slope: *slope,
                    residual_sd: *residual_sd,
                },
            };
            model
                .validate()
                .map_err(|e| ctx.err(spanned.span(), "fleet.speed", e.to_string()))?;
            for lpp_m in [length.min_lpp_m(), length.max_lpp_m()] {
                domain::SPEED_KN
                    .check(model.median_kn(lpp_m))
                    .map_err(|e| {
                        ctx.err(
                            spanned.span(),
                            "fleet.speed",
                            format!("the median speed at the fleet's {lpp_m:.1} m: {e}"),
                        )
                    })?;
            }
            model
        }
    };
    Ok(FleetSpec {
        length,
        speed,
        particulars: file.fleet.particulars.unwrap_or(ParticularsMode::Sampled),
    })
}

fn blocking(file: &ScenarioFile, ctx: &Ctx) -> Result<BlockingParams, ScenarioError> {
    let speed_exponent = match &file.blocking.speed_exponent {
        Some(v) => ctx.within(v, "blocking.speed_exponent", domain::SPEED_EXPONENT)?,
        None => 0.0,
    };
    Ok(BlockingParams {
        speed_exponent,
        s_over_r: file
            .blocking
            .s_over_r
            .as_ref()
            .map(|v| ctx.within(v, "blocking.s_over_r", domain::S_OVER_R))
            .transpose()?
            .unwrap_or(S_OVER_R),
        r_log10_offset: 0.0,
        r_scale: file
            .blocking
            .r_scale
            .as_ref()
            .map(|v| ctx.within(v, "blocking.r_scale", domain::R_SCALE))
            .transpose()?
            .unwrap_or(1.0),
    })
}

fn wind(file: &ScenarioFile, ctx: &Ctx) -> Result<Option<SteadyWind>, ScenarioError> {
    let Some(w) = &file.wind else {
        return Ok(None);
    };
    let from = ctx.within(&w.from_deg, "wind.from_deg", domain::ANGLE_DEG)?;
    let ship_type = match &w.ship_type {
        None => crate::model::wind::ShipType::CargoMidshipLoaded,
        Some(key) => crate::model::wind::ShipType::from_key(key.get_ref()).ok_or_else(|| {
            let keys: Vec<&str> = crate::model::wind::ShipType::ALL
                .iter()
                .map(|t| t.key())
                .collect();
            ctx.err(
                key.span(),
                "wind.ship_type",
                format!(
                    "`{}` is not a ship type; use one of {}",
                    key.get_ref(),
                    keys.join(", ")
                ),
            )
        })?,
    };
    Ok(Some(SteadyWind {
        speed_mps: ctx.within(&w.speed_mps, "wind.speed_mps", domain::WIND_SPEED_MPS)?,
        from_deg: from,
        ship_type,
        method: w.method.unwrap_or(crate::model::wind::Method::UedaAbsmax),
    }))
}

fn demand(file: &ScenarioFile, ctx: &Ctx, fleet: &FleetSpec) -> Result<DemandModel, ScenarioError> {
    match &file.demand {
        None => Ok(DemandModel::Saturated),
        Some(spanned) => match spanned.get_ref() {
            DemandFile::Saturated {} => Ok(DemandModel::Saturated),
            DemandFile::Poisson { ships_per_h } => domain::DEMAND_SHIPS_PER_H
                .check(*ships_per_h)
                .map(|ships_per_h| DemandModel::Poisson { ships_per_h })
                .map_err(|message| ctx.err(spanned.span(), "demand.ships_per_h", message)),
            DemandFile::Profile { rates } => rate_profile(rates)
                .map(|rates| DemandModel::Profile { rates })
                .map_err(|message| ctx.err(spanned.span(), "demand.rates", message)),
            DemandFile::Schedule { file: name } => {
                let folder = std::path::Path::new(ctx.source_name)
                    .parent()
                    .unwrap_or(std::path::Path::new(""));
                schedule(&folder.join(name), fleet)
                    .map(|arrivals| DemandModel::Schedule {
                        schedule: Schedule {
                            file: name.clone(),
                            ships: arrivals.len(),
                            arrivals: std::sync::Arc::new(arrivals),
                        },
                    })
                    .map_err(|message| ctx.err(spanned.span(), "demand.file", message))
            }
        },
    }
}

/// The arrivals of the schedule at `path`: a CSV file with a header,
/// columns `arrival_s` and `lpp_m` and optionally `speed_kn` (no others),
/// at most [`domain::MAX_SCHEDULE_BYTES`] and [`domain::MAX_ARRIVALS`]
/// rows. Arrival times are finite, at least 0 and in order (an unsorted
/// list is refused, not sorted: a list out of order is more often a wrong
/// column than a shuffled file); lengths and speeds lie within the fleet's
/// (the engine's neighbour queries reach as far as its largest ship). An
/// error names the file, the line and the column.
fn schedule(path: &std::path::Path, fleet: &FleetSpec) -> Result<Vec<ScheduledArrival>, String> {
    let shown = path.display();
    let size = std::fs::metadata(path)
        .map_err(|e| format!("cannot read {shown}: {e}"))?
        .len();
    if size > domain::MAX_SCHEDULE_BYTES {
        return Err(format!(
            "{shown} is {size} bytes; at most {} are read",
            domain::MAX_SCHEDULE_BYTES
        ));
    }
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| format!("cannot read {shown}: {e}"))?;
    let headers = reader
        .headers()
        .map_err(|e| format!("{shown}:1: {e}"))?
        .clone();
    let column = |name: &str| headers.iter().position(|h| h == name);
    if let Some(other) = headers
        .iter()
        .find(|h| !["arrival_s", "lpp_m", "speed_kn"].contains(h))
    {
        return Err(format!(
            "{shown}:1: unknown column `{other}`; the columns are arrival_s, lpp_m and, \
             optionally, speed_kn"
        ));
    }
    let (Some(at), Some(len)) = (column("arrival_s"), column("lpp_m")) else {
        return Err(format!("{shown}:1: needs the columns arrival_s and lpp_m"));
    };
    let speed = column("speed_kn");
    let (lpp_lo, lpp_hi) = (fleet.length.min_lpp_m(), fleet.length.max_lpp_m());
    let mut arrivals: Vec<ScheduledArrival> = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            format!("{shown}:{line}: {e}")
        })?;
        let line = record.position().map_or(0, |p| p.line());
        let number = |i: usize, name: &str| -> Result<f64, String> {
            let text = record.get(i).unwrap_or("");
            crate::model::units::parse_finite(text)
                .map_err(|_| format!("{shown}:{line}: `{name}`: not a finite number: {text:?}"))
        };
        let arrival_s = number(at, "arrival_s")?;
        if arrival_s < 0.0 {
            return Err(format!(
                "{shown}:{line}: `arrival_s`: negative: {arrival_s}"
            ));
        }
        if let Some(last) = arrivals.last()
            && arrival_s < last.arrival_s
        {
            return Err(format!(
                "{shown}:{line}: `arrival_s`: {arrival_s} s comes before the line above's {} s; \
                 sort the file by arrival_s",
                last.arrival_s
            ));
        }
        let lpp_m = number(len, "lpp_m")?;
        if !(lpp_lo * (1.0 - 1e-9)..=lpp_hi * (1.0 + 1e-9)).contains(&lpp_m) {
            return Err(format!(
                "{shown}:{line}: `lpp_m`: {lpp_m} m lies outside the fleet's {lpp_lo:.2}–\
                 {lpp_hi:.2} m; set [fleet] length to cover the schedule"
            ));
        }
        let speed_kn = match speed.filter(|&i| !record.get(i).unwrap_or("").is_empty()) {
            Some(i) => {
                let v = number(i, "speed_kn")?;
                let (lo, hi) = (fleet.speed.min_kn(lpp_m), fleet.speed.max_kn(lpp_m));
                if !(lo * (1.0 - 1e-9)..=hi * (1.0 + 1e-9)).contains(&v) {
                    return Err(format!(
                        "{shown}:{line}: `speed_kn`: {v} kn lies outside the fleet's \
                         {lo:.2}–{hi:.2} kn for {lpp_m} m; widen [fleet] speed"
                    ));
                }
                Some(v)
            }
            None => None,
        };
        if arrivals.len() as f64 >= domain::MAX_ARRIVALS {
            return Err(format!(
                "{shown}: more than {:.0e} arrivals",
                domain::MAX_ARRIVALS
            ));
        }
        arrivals.push(ScheduledArrival {
            arrival_s,
            lpp_m,
            speed_kn,
        });
    }
    if arrivals.is_empty() {
        return Err(format!("{shown}: no arrivals"));
    }
    Ok(arrivals)
}

/// A rate profile from `[from_h, ships_per_h]` pairs: at least one and at
/// most [`domain::MAX_RATE_PIECES`], the first from hour 0, the hours
/// increasing, each rate within [`domain::PROFILE_SHIPS_PER_H`] and one of
/// them above 0.
fn rate_profile(pairs: &[[f64; 2]]) -> Result<RateProfile, String> {
    if pairs.is_empty() || pairs.len() > domain::MAX_RATE_PIECES {
        return Err(format!(
            "needs 1 to {} [from_h, ships_per_h] pairs, got {}",
            domain::MAX_RATE_PIECES,
            pairs.len()
        ));
    }
    if pairs[0][0] != 0.0 {
        return Err(format!(
            "the first pair must start at hour 0, got {}",
            pairs[0][0]
        ));
    }
    for (i, pair) in pairs.iter().enumerate() {
        let [from_h, rate] = *pair;
        if !from_h.is_finite() || (i > 0 && from_h <= pairs[i - 1][0]) {
            return Err(format!(
                "pair {} ([{from_h}, {rate}]): the hours must be finite and increase",
                i + 1
            ));
        }
        domain::PROFILE_SHIPS_PER_H
            .check(rate)
            .map_err(|m| format!("pair {} ([{from_h}, {rate}]): the rate {m}", i + 1))?;
    }
    if pairs.iter().all(|p| p[1] == 0.0) {
        return Err("every rate is 0: no ship would arrive".into());
    }
    Ok(RateProfile {
        from_s: pairs.iter().map(|p| p[0] * SECONDS_PER_HOUR).collect(),
        ships_per_h: pairs.iter().map(|p| p[1]).collect(),
    })
}

fn time(file: &ScenarioFile, ctx: &Ctx) -> Result<TimeSpec, ScenarioError> {
    let t = &file.time;
    let spec = TimeSpec {
        dt_s: ctx.within(&t.dt_s, "time.dt_s", domain::DT_S)?,
        warmup_h: ctx.within(&t.warmup_h, "time.warmup_h", domain::WARMUP_H)?,
        measure_h: ctx.within(&t.measure_h, "time.measure_h", domain::MEASURE_H)?,
        initial: t.initial.unwrap_or(super::InitialState::Empty),
    };
    let steps = (spec.warmup_h + spec.measure_h) * SECONDS_PER_HOUR / spec.dt_s;
    if steps > MAX_STEPS {
        return Err(ctx.err(
            t.dt_s.span(),
            "time.dt_s",
            format!("{steps:.3e} steps is more than the limit of {MAX_STEPS:e}; use a larger dt_s or a shorter run"),
        ));
    }
    Ok(spec)
}

fn measure(
    file: &ScenarioFile,
    ctx: &Ctx,
    fairway: &FairwaySpec,
    time: &TimeSpec,
) -> Result<(MeasureSpec, Vec<f64>), ScenarioError> {
    let m = &file.measure;
    let length_m = fairway.length_m;
    if let (Some(_), Some(v)) = (&m.gate_x_m, &m.gate_chainage_m) {
        return Err(ctx.err(
            v.span(),
            "measure.gate_chainage_m",
            "give gate_x_m or gate_chainage_m, not both",
        ));
    }
    if let (Some(_), Some(v)) = (&m.region_x_m, &m.region_chainage_m) {
        return Err(ctx.err(
            v.span(),
            "measure.region_chainage_m",
            "give region_x_m or region_chainage_m, not both",
        ));
    }
    let gate_key = if m.gate_chainage_m.is_some() {
        "measure.gate_chainage_m"
    } else {
        "measure.gate_x_m"
    };
    let mut gates_m = Vec::new();
    if let Some(v) = &m.gate_chainage_m {
        gates_m = match v.get_ref() {
            GateChainages::One(s) => vec![*s],
            GateChainages::Many(list) => list.clone(),
        };
        if gates_m.is_empty() || gates_m.len() > MAX_GATES {
            return Err(ctx.err(
                v.span(),
                gate_key,
                format!("give 1 to {MAX_GATES} gates, got {}", gates_m.len()),
            ));
        }
        if let Some(bad) = gates_m
            .iter()
            .find(|s| !(s.is_finite() && **s > 0.0 && **s < length_m))
        {
            return Err(ctx.err(
                v.span(),
                gate_key,
                format!("must lie inside the fairway, 0 < chainage < {length_m}, got {bad}"),
            ));
        }
    }
    let gate_x_m = match &m.gate_x_m {
        Some(v) if !(v.get_ref().is_finite() && *v.get_ref() > 0.0 && *v.get_ref() < length_m) => {
            return Err(ctx.err(
                v.span(),
                "measure.gate_x_m",
                format!(
                    "must lie inside the fairway, 0 < x < {length_m}, got {}",
                    v.get_ref()
                ),
            ));
        }
        Some(v) => *v.get_ref(),
        None => gates_m.first().copied().unwrap_or(length_m / 2.0),
    };
    let region_key = if m.region_chainage_m.is_some() {
        "measure.region_chainage_m"
    } else {
        "measure.region_x_m"
    };
    let (region_x0_m, region_x1_m) = match m.region_x_m.as_ref().or(m.region_chainage_m.as_ref()) {
        Some(v) => {
            let [x0, x1] = *v.get_ref();
            if !(x0.is_finite() && x1.is_finite() && 0.0 <= x0 && x0 < x1 && x1 <= length_m) {
                return Err(ctx.err(
                    v.span(),
                    region_key,
                    format!("must be [x0, x1] with 0 ≤ x0 < x1 ≤ {length_m}, got [{x0}, {x1}]"),
                ));
            }
            (x0, x1)
        }
        None => (length_m / 4.0, 3.0 * length_m / 4.0),
    };
    let window_start_s = time.warmup_h * SECONDS_PER_HOUR;
    let spec = MeasureSpec {
        gate_x_m,
        region_x0_m,
        region_x1_m,
        window_start_s,
        window_end_s: window_start_s + time.measure_h * SECONDS_PER_HOUR,
        relative_sample_s: m
            .relative_sample_s
            .as_ref()
            .map(|v| ctx.within(v, "measure.relative_sample_s", domain::RELATIVE_SAMPLE_S))
            .transpose()?
            .unwrap_or(DEFAULT_RELATIVE_SAMPLE_S),
        interval_s: match m.interval_s.as_ref() {
            Some(v) => {
                let interval_s = ctx.within(v, "measure.interval_s", domain::INTERVAL_S)?;
                let run_s = (time.warmup_h + time.measure_h) * SECONDS_PER_HOUR;
                if run_s / interval_s > domain::MAX_INTERVALS {
                    return Err(ctx.err(
                        v.span(),
                        "measure.interval_s",
                        format!(
                            "gives {:.0} intervals over the {run_s:.0} s run, more than {}; \
                             use a longer interval",
                            (run_s / interval_s).ceil(),
                            domain::MAX_INTERVALS
                        ),
                    ));
                }
                interval_s
            }
            None => DEFAULT_INTERVAL_S
                .max((time.warmup_h + time.measure_h) * SECONDS_PER_HOUR / domain::MAX_INTERVALS),
        },
    };
    Ok((spec, gates_m))
}

/// Most gates a run may have.
pub const MAX_GATES: usize = 100;

/// Every ship's blocking area holds its own hull
/// ([`BlockingArea::check_holds_hull`]). `r` and `s` over `Lpp` and the
/// breadth are monotone in length and in speed, so the corners of the
/// fleet's (length, speed) box are checked.
fn check_areas_hold_hulls(
    fleet: &FleetSpec,
    blocking: &BlockingParams,
    file: &ScenarioFile,
    ctx: &Ctx,
) -> Result<(), ScenarioError> {
    for lpp_m in [fleet.length.min_lpp_m(), fleet.length.max_lpp_m()] {
        for speed_kn in [fleet.speed.min_kn(lpp_m), fleet.speed.max_kn(lpp_m)] {
            let area = BlockingArea::new(lpp_m, speed_kn, blocking);
            if let Err(why) = area.check_holds_hull(lpp_m) {
                let b = &file.blocking;
                let (key, span) = if blocking.speed_exponent != 0.0 {
                    ("blocking.speed_exponent", b.speed_exponent.as_ref())
                } else if area.r_m < lpp_m && b.r_scale.is_some() {
                    ("blocking.r_scale", b.r_scale.as_ref())
                } else {
                    ("blocking.s_over_r", b.s_over_r.as_ref())
                };
                let span = span.map_or_else(|| file.fleet.length.span(), Spanned::span);
                return Err(ctx.err(
                    span,
                    key,
                    format!("for a ship of {lpp_m:.1} m at {speed_kn:.2} kn, {why}"),
                ));
            }
        }
    }
    Ok(())
}

/// The measurement sees blocking areas only if the fairway holds one
/// before and one after each gate: within `r` of the entrance ships are
/// placed by the entry, not kept apart by a leader, and within `r` of the
/// exit a ship's leader has already left (`fairway.length_m = 20` with 25 m
/// ships once gave 1800 ships/h and a packing of 8.9). Likewise the region
/// must be at least one area long. `r` is the reference ship's.
fn check_layout(scenario: &Scenario, file: &ScenarioFile, ctx: &Ctx) -> Result<(), ScenarioError> {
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
fn check_fit(scenario: &Scenario, file: &ScenarioFile, ctx: &Ctx) -> Result<(), ScenarioError> {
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
