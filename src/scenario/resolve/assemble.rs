//! The whole resolution: the file parsed, each part resolved in turn
//! (fleet, fairway, time and measurement, demand, behaviour, wind, the
//! reference ship's theory), then the checks across them.

use super::fairway::{ResolvedFairway, width_span};
use super::{checks, demand, fairway, fleet, measure};
use std::ops::Range;

use crate::model::traffic::theory::TheoryError;

use crate::scenario::side_files::SideFiles;

use toml::Spanned;

use crate::model::domain::{self, Bounds};
use crate::model::manoeuvring::manoeuvre::default_indices;
use crate::scenario::file::ScenarioFile;
use crate::scenario::{
    Dynamics, EntryBand, EntryPolicy, EntrySpec, ReferenceShip, Scenario, ScenarioError,
};

/// Where errors are reported: the source's name and text.
pub(super) struct Ctx<'a> {
    source_name: &'a str,
    /// The side files the loader read.
    pub(super) files: &'a SideFiles,
    text: &'a str,
}

impl Ctx<'_> {
    pub(super) fn err(
        &self,
        span: Range<usize>,
        key: &str,
        message: impl Into<String>,
    ) -> ScenarioError {
        ScenarioError::at(self.source_name, self.text, span, Some(key), message)
    }

    /// The value of `key` if it lies in `bounds` ([`crate::model::domain`]).
    pub(super) fn within(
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

/// Parses and validates a scenario from `text`, read from `source_name`,
/// that names no side file (a scenario that does is refused with the file's
/// key: use [`parse_with`]). Pure: it reads nothing.
///
/// ```
/// let scenario = fairway::scenario::resolve::parse(
///     fairway::scenario::DEFAULT_SCENARIO_SOURCE,
///     fairway::scenario::DEFAULT_SCENARIO_TOML,
/// ).unwrap();
/// assert_eq!(scenario.fairway.width_m, 250.0);
/// ```
pub fn parse(source_name: &str, text: &str) -> Result<Scenario, ScenarioError> {
    parse_with(source_name, text, &SideFiles::none())
}

/// Parses and validates a scenario from `text`, read from `source_name`,
/// with the side files `files` it names (read by the loader,
/// [`SideFiles::beside`]). Pure: it reads nothing.
pub fn parse_with(
    source_name: &str,
    text: &str,
    files: &SideFiles,
) -> Result<Scenario, ScenarioError> {
    let file: ScenarioFile =
        toml::from_str(text).map_err(|e| ScenarioError::from_toml(source_name, text, &e))?;
    resolve(
        &file,
        &Ctx {
            source_name,
            files,
            text,
        },
    )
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
    let fleet = fleet::fleet(file, ctx)?;
    let blocking = fleet::blocking(file, ctx)?;
    fleet::check_areas_hold_hulls(&fleet, &blocking, file, ctx)?;
    let ResolvedFairway {
        spec: fairway,
        waterway,
        path,
    } = fairway::fairway(file, ctx, &fleet, &blocking)?;
    let time = measure::time(file, ctx)?;
    let (measure, gates_m) = measure::measure(file, ctx, &fairway, &time)?;
    let demand = demand::demand(file, ctx, &fleet)?;
    let entry = EntrySpec {
        policy: file.entry.policy.unwrap_or(EntryPolicy::Earliest),
        lane_spacing_m: file
            .entry
            .lane_spacing_m
            .as_ref()
            .map(|v| ctx.within(v, "entry.lane_spacing_m", domain::LANE_SPACING_M))
            .transpose()?,
        band: file.entry.band.unwrap_or(EntryBand::Through),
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
    let wind = fleet::wind(file, ctx)?;
    // The reference ship must fit between the banks.
    let reference = ReferenceShip::new(&fleet, &fairway, &blocking, wind.as_ref());
    let (theory, possible_theory) =
        reference
            .theories(&fleet, &fairway, &blocking)
            .map_err(|e| {
                if let (
                    TheoryError::OutOfRange {
                        quantity: "bank_clearance_m",
                        message,
                    },
                    Some(b),
                ) = (&e, &file.fairway.bank_clearance_m)
                {
                    return ctx.err(b.span(), "fairway.bank_clearance_m", message.clone());
                }
                let key = if file.fairway.width_m.is_some() {
                    "fairway.width_m"
                } else if file.fairway.width_profile.is_some() {
                    "fairway.width_profile"
                } else {
                    "fairway.width_over_s"
                };
                ctx.err(width_span(file), key, e.to_string())
            })?;
    let traffic = fairway::traffic(file, ctx)?;
    let length_m_for_one_way = fairway.length_m;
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
        traffic,
        one_way: fairway::one_way_sections(file, ctx, traffic.directions, length_m_for_one_way)?,
        crossings: super::crossing::crossings(file, ctx)?,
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
    checks::check_size(&scenario, file, ctx)?;
    checks::check_layout(&scenario, file, ctx)?;
    checks::check_fit(&scenario, file, ctx)?;
    checks::check_path(&scenario, file, ctx)?;
    checks::check_two_way(&scenario, file, ctx)?;
    checks::check_one_way(&scenario, file, ctx)?;
    super::crossing::check_crossings(&scenario, file, ctx)?;
    Ok(scenario)
}

/// Lateral speed on a fairway that narrows when `behaviour.lateral_speed_mps`
/// is not given, m/s: without one, a ship outside the narrow band could
/// never merge into it.
pub const DEFAULT_MERGE_LATERAL_SPEED_MPS: f64 = 0.5;
