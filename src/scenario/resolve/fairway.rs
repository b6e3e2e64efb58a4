//! The fairway: its width, length and shape (a straight one, a centreline
//! of legs and arcs, or a GeoJSON line), its width profile, and `[traffic]`.

use std::ops::Range;

use toml::Spanned;

use crate::geometry::centreline::{Centreline, CentrelineError};
use crate::geometry::waterway::Waterway;
use crate::geometry::width::WidthProfile;
use crate::model::domain;
use crate::model::traffic::blocking::{BlockingArea, BlockingParams};
use crate::model::units::lambda_from_lpp;
use crate::scenario::file::{ControllerKind, DemandFile, ScenarioFile};
use crate::scenario::{
    Controller, Directions, FairwaySpec, FleetSpec, OneWaySection, PathSpec, ScenarioError,
    TrafficSpec,
};

use super::Ctx;

/// Default fairway length, in largest blocking areas `r`.
pub const DEFAULT_LENGTH_IN_R: f64 = 25.0;

/// The span to point at for fairway errors: the width key, or the table.
pub(super) fn width_span(file: &ScenarioFile) -> Range<usize> {
    let f = &file.fairway;
    f.width_m
        .as_ref()
        .map(Spanned::span)
        .or_else(|| f.width_over_s.as_ref().map(Spanned::span))
        .or_else(|| f.width_profile.as_ref().map(Spanned::span))
        .unwrap_or(0..0)
}

/// The fairway's numbers, its shape, and the path keys as given.
pub(super) struct ResolvedFairway {
    pub(super) spec: FairwaySpec,
    pub(super) waterway: Waterway,
    pub(super) path: Option<PathSpec>,
}

pub(super) fn fairway(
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

/// The centreline of `centreline_geojson` (a side file the loader read),
/// projected, with the key's span.
pub(super) fn geojson_centreline(
    f: &crate::scenario::file::FairwayFile,
    ctx: &Ctx,
) -> Result<Option<(crate::scenario::spec::GeoJsonSource, Range<usize>)>, ScenarioError> {
    let Some(v) = &f.centreline_geojson else {
        return Ok(None);
    };
    let key = "fairway.centreline_geojson";
    let fail = |message: String| ctx.err(v.span(), key, message);
    let (shown, bytes) = ctx.files.get(v.get_ref()).map_err(fail)?;
    let text = std::str::from_utf8(bytes).map_err(|_| {
        fail(format!(
            "cannot read {shown}: stream did not contain valid UTF-8"
        ))
    })?;
    let projection =
        crate::geometry::lonlat::project(text).map_err(|e| fail(format!("{shown} {e}")))?;
    Ok(Some((
        crate::scenario::spec::GeoJsonSource {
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
    let (_, narrowest_m) = waterway.narrowest_lane();
    narrowest_m - 2.0 * waterway.bend_sagitta_m(loa_m).unwrap_or(narrowest_m)
}

/// `[traffic]`: each distance within its range, and only with two-way.
pub(super) fn traffic(file: &ScenarioFile, ctx: &Ctx) -> Result<TrafficSpec, ScenarioError> {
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
        up_demand_ratio: match &t.up_demand_ratio {
            None => 1.0,
            Some(v) => {
                if !matches!(
                    file.demand.as_ref().map(Spanned::get_ref),
                    Some(DemandFile::Poisson { .. })
                ) {
                    return Err(ctx.err(
                        v.span(),
                        "traffic.up_demand_ratio",
                        "applies to Poisson demand only (demand.kind = \"poisson\")",
                    ));
                }
                let ratio = distance(
                    &t.up_demand_ratio,
                    "traffic.up_demand_ratio",
                    domain::UP_DEMAND_RATIO,
                )?;
                if let Some(DemandFile::Poisson { ships_per_h }) =
                    file.demand.as_ref().map(Spanned::get_ref)
                {
                    let up_per_h = ships_per_h * ratio;
                    domain::DEMAND_SHIPS_PER_H.check(up_per_h).map_err(|m| {
                        ctx.err(
                            v.span(),
                            "traffic.up_demand_ratio",
                            format!("gives the up direction {up_per_h} ships/h: {m}"),
                        )
                    })?;
                }
                ratio
            }
        },
    })
}

/// Every bend must be one the fleet can steer: the inner bank's radius at
/// least the steady turning radius `D_p` of Table 2 for the longest ship.
pub(super) fn check_bends(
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

/// `[[traffic.one_way]]`: two-way only; each stretch inside the fairway
/// (`length_m`), in order, apart from the others, with the keys of its
/// controller and no other's.
pub(super) fn one_way_sections(
    file: &ScenarioFile,
    ctx: &Ctx,
    directions: Directions,
    length_m: f64,
) -> Result<Vec<OneWaySection>, ScenarioError> {
    let Some(list) = &file.traffic.one_way else {
        return Ok(Vec::new());
    };
    let key = "traffic.one_way";
    if directions == Directions::OneWay {
        return Err(ctx.err(
            list.span(),
            key,
            "one-way sections are for two-way traffic; set traffic.directions = \"two-way\"",
        ));
    }
    if list.get_ref().len() > domain::MAX_ONE_WAY_SECTIONS {
        return Err(ctx.err(
            list.span(),
            key,
            format!("at most {} one-way sections", domain::MAX_ONE_WAY_SECTIONS),
        ));
    }
    let mut sections: Vec<OneWaySection> = Vec::new();
    for w in list.get_ref() {
        let from_m = ctx.within(
            &w.from_m,
            "traffic.one_way.from_m",
            domain::FAIRWAY_LENGTH_M,
        )?;
        let to_m = ctx.within(&w.to_m, "traffic.one_way.to_m", domain::FAIRWAY_LENGTH_M)?;
        if to_m <= from_m || to_m > length_m {
            return Err(ctx.err(
                w.to_m.span(),
                "traffic.one_way.to_m",
                format!("must lie after from_m = {from_m} m and within the fairway's {length_m} m"),
            ));
        }
        if let Some(before) = sections.last().filter(|b| b.to_m >= from_m) {
            return Err(ctx.err(
                w.from_m.span(),
                "traffic.one_way.from_m",
                format!(
                    "the one-way sections must be in order and apart: this one starts at {from_m} m, \
                     the one before ends at {} m",
                    before.to_m
                ),
            ));
        }
        let green = |v: &Option<Spanned<f64>>,
                     name: &str,
                     needed: bool|
         -> Result<Option<f64>, ScenarioError> {
            let full = format!("traffic.one_way.{name}");
            match v {
                Some(v) if !needed => Err(ctx.err(
                    v.span(),
                    &full,
                    format!("not a key of the {:?} controller", w.controller.get_ref())
                        .to_lowercase(),
                )),
                Some(v) => ctx.within(v, &full, domain::GREEN_S).map(Some),
                None if needed => Err(ctx.err(
                    w.controller.span(),
                    &full,
                    format!("the {:?} controller needs {name}", w.controller.get_ref())
                        .to_lowercase(),
                )),
                None => Ok(None),
            }
        };
        let fixed = *w.controller.get_ref() == ControllerKind::Fixed;
        let green_s = green(&w.green_s, "green_s", fixed)?;
        let min_green_s = green(&w.min_green_s, "min_green_s", !fixed)?;
        let max_green_s = green(&w.max_green_s, "max_green_s", !fixed)?;
        let controller = match (green_s, min_green_s, max_green_s) {
            (Some(green_s), _, _) => Controller::Fixed { green_s },
            (_, Some(min_green_s), Some(max_green_s)) => {
                if max_green_s < min_green_s {
                    return Err(ctx.err(
                        w.max_green_s.as_ref().map_or(0..0, Spanned::span),
                        "traffic.one_way.max_green_s",
                        format!("must be at least min_green_s = {min_green_s} s"),
                    ));
                }
                Controller::Demand {
                    min_green_s,
                    max_green_s,
                }
            }
            _ => unreachable!("each controller's keys were required above"),
        };
        let min_lpp_m = w
            .min_lpp_m
            .as_ref()
            .map(|v| ctx.within(v, "traffic.one_way.min_lpp_m", domain::LPP_M))
            .transpose()?
            .unwrap_or(0.0);
        sections.push(OneWaySection {
            from_m,
            to_m,
            controller,
            min_lpp_m,
        });
    }
    Ok(sections)
}
