//! Validation and resolution: [`ScenarioFile`] → [`Scenario`]. Every check
//! names the file, line, column and key; nothing runs on error.

use std::ops::Range;

use toml::Spanned;

use super::file::{DemandFile, LengthFile, ScenarioFile, SpeedFile};
use super::{
    DemandModel, Dynamics, EntryPolicy, EntrySpec, FairwaySpec, FleetSpec, MeasureSpec,
    ParticularsMode, ReferenceShip, Scenario, ScenarioError, TimeSpec,
};
use crate::fleet::length::LengthDistribution;
use crate::fleet::speed::SpeedModel;
use crate::model::traffic::blocking::{BlockingArea, BlockingParams, S_OVER_R};
use crate::model::traffic::speed::SPEED_RESIDUAL_SD_LOG10;
use crate::model::units::SECONDS_PER_HOUR;
use crate::model::wind::drift::SteadyWind;

/// Largest number of steps a run may take; more is almost surely a typo.
pub const MAX_STEPS: f64 = 1e9;

/// Default interval between relative-position samples, s.
pub const DEFAULT_RELATIVE_SAMPLE_S: f64 = 60.0;

/// Where errors are reported: the source's name and text.
struct Ctx<'a> {
    source_name: &'a str,
    text: &'a str,
}

impl Ctx<'_> {
    fn err(&self, span: Range<usize>, key: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError::at(self.source_name, self.text, span, Some(key), message)
    }

    fn positive(&self, value: &Spanned<f64>, key: &str) -> Result<f64, ScenarioError> {
        let v = *value.get_ref();
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(value.span(), key, format!("must be a number > 0, got {v}")))
        }
    }

    fn non_negative(&self, value: &Spanned<f64>, key: &str) -> Result<f64, ScenarioError> {
        let v = *value.get_ref();
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(value.span(), key, format!("must be a number ≥ 0, got {v}")))
        }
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
    let fairway = fairway(file, ctx, &fleet, &blocking)?;
    let time = time(file, ctx)?;
    let measure = measure(file, ctx, &fairway, &time)?;
    let demand = demand(file, ctx)?;
    let entry = EntrySpec {
        policy: file.entry.policy.unwrap_or(EntryPolicy::Earliest),
        lane_spacing_m: file
            .entry
            .lane_spacing_m
            .as_ref()
            .map(|v| ctx.positive(v, "entry.lane_spacing_m"))
            .transpose()?,
    };
    let lateral_speed_mps = file
        .behaviour
        .lateral_speed_mps
        .as_ref()
        .map(|v| ctx.non_negative(v, "behaviour.lateral_speed_mps"))
        .transpose()?
        .unwrap_or(0.0);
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
                } else {
                    "fairway.width_over_s"
                };
                ctx.err(width_span(file), key, e.to_string())
            })?;
    let scenario = Scenario {
        name,
        seed: *file.seed.get_ref(),
        fairway,
        measure,
        fleet,
        blocking,
        demand,
        entry,
        lateral_speed_mps,
        dynamics,
        wind,
        time,
        reference,
        theory,
        possible_theory,
    };
    check_fit(&scenario, file, ctx)?;
    Ok(scenario)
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
        .unwrap_or(0..0)
}

fn fairway(
    file: &ScenarioFile,
    ctx: &Ctx,
    fleet: &FleetSpec,
    blocking: &BlockingParams,
) -> Result<FairwaySpec, ScenarioError> {
    let f = &file.fairway;
    let lpp_m = fleet.length.reference_lpp_m();
    let speed_kn = fleet
        .speed
        .group_speed_kn()
        .unwrap_or_else(|| crate::model::traffic::speed::regression_speed_kn(lpp_m));
    let reference = BlockingArea::new(lpp_m, speed_kn, blocking);
    let width_m = match (&f.width_m, &f.width_over_s) {
        (Some(w), None) => ctx.positive(w, "fairway.width_m")?,
        (None, Some(ratio)) => ctx.positive(ratio, "fairway.width_over_s")? * reference.s_m,
        (Some(w), Some(_)) => {
            return Err(ctx.err(
                w.span(),
                "fairway.width_m",
                "give either width_m or width_over_s, not both",
            ));
        }
        (None, None) => {
            return Err(ctx.err(
                0..0,
                "fairway",
                "missing the width: give width_m (m) or width_over_s (in units of s)",
            ));
        }
    };
    let longest = fleet.length.max_lpp_m();
    let largest_r_m = BlockingArea::new(longest, fleet.speed.min_kn(longest), blocking)
        .r_m
        .max(BlockingArea::new(longest, fleet.speed.max_kn(longest), blocking).r_m);
    Ok(FairwaySpec {
        width_m,
        length_m: match &f.length_m {
            Some(v) => ctx.positive(v, "fairway.length_m")?,
            None => DEFAULT_LENGTH_IN_R * largest_r_m,
        },
        bank_clearance_m: file
            .fairway
            .bank_clearance_m
            .as_ref()
            .map(|v| ctx.non_negative(v, "fairway.bank_clearance_m"))
            .transpose()?,
    })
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
    length
        .validate()
        .map_err(|e| ctx.err(file.fleet.length.span(), "fleet.length", e.to_string()))?;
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
            };
            model
                .validate()
                .map_err(|e| ctx.err(spanned.span(), "fleet.speed", e.to_string()))?;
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
        Some(v) if !v.get_ref().is_finite() => {
            return Err(ctx.err(
                v.span(),
                "blocking.speed_exponent",
                format!("must be a finite number, got {}", v.get_ref()),
            ));
        }
        Some(v) => *v.get_ref(),
        None => 0.0,
    };
    Ok(BlockingParams {
        speed_exponent,
        s_over_r: file
            .blocking
            .s_over_r
            .as_ref()
            .map(|v| ctx.positive(v, "blocking.s_over_r"))
            .transpose()?
            .unwrap_or(S_OVER_R),
        r_log10_offset: 0.0,
        r_scale: file
            .blocking
            .r_scale
            .as_ref()
            .map(|v| ctx.positive(v, "blocking.r_scale"))
            .transpose()?
            .unwrap_or(1.0),
    })
}

fn wind(file: &ScenarioFile, ctx: &Ctx) -> Result<Option<SteadyWind>, ScenarioError> {
    let Some(w) = &file.wind else {
        return Ok(None);
    };
    let from = *w.from_deg.get_ref();
    if !from.is_finite() {
        return Err(ctx.err(
            w.from_deg.span(),
            "wind.from_deg",
            format!("must be a finite angle, got {from}"),
        ));
    }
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
        speed_mps: ctx.non_negative(&w.speed_mps, "wind.speed_mps")?,
        from_deg: from,
        ship_type,
        method: w.method.unwrap_or(crate::model::wind::Method::UedaAbsmax),
    }))
}

fn demand(file: &ScenarioFile, ctx: &Ctx) -> Result<DemandModel, ScenarioError> {
    match &file.demand {
        None => Ok(DemandModel::Saturated),
        Some(spanned) => match spanned.get_ref() {
            DemandFile::Saturated => Ok(DemandModel::Saturated),
            DemandFile::Poisson { ships_per_h }
                if ships_per_h.is_finite() && *ships_per_h > 0.0 =>
            {
                Ok(DemandModel::Poisson {
                    ships_per_h: *ships_per_h,
                })
            }
            DemandFile::Poisson { ships_per_h } => Err(ctx.err(
                spanned.span(),
                "demand.ships_per_h",
                format!("must be a number > 0, got {ships_per_h}"),
            )),
        },
    }
}

fn time(file: &ScenarioFile, ctx: &Ctx) -> Result<TimeSpec, ScenarioError> {
    let t = &file.time;
    let spec = TimeSpec {
        dt_s: ctx.positive(&t.dt_s, "time.dt_s")?,
        warmup_h: ctx.non_negative(&t.warmup_h, "time.warmup_h")?,
        measure_h: ctx.positive(&t.measure_h, "time.measure_h")?,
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
) -> Result<MeasureSpec, ScenarioError> {
    let m = &file.measure;
    let length_m = fairway.length_m;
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
        None => length_m / 2.0,
    };
    let (region_x0_m, region_x1_m) = match &m.region_x_m {
        Some(v) => {
            let [x0, x1] = *v.get_ref();
            if !(x0.is_finite() && x1.is_finite() && 0.0 <= x0 && x0 < x1 && x1 <= length_m) {
                return Err(ctx.err(
                    v.span(),
                    "measure.region_x_m",
                    format!("must be [x0, x1] with 0 ≤ x0 < x1 ≤ {length_m}, got [{x0}, {x1}]"),
                ));
            }
            (x0, x1)
        }
        None => (length_m / 4.0, 3.0 * length_m / 4.0),
    };
    let window_start_s = time.warmup_h * SECONDS_PER_HOUR;
    Ok(MeasureSpec {
        gate_x_m,
        region_x0_m,
        region_x1_m,
        window_start_s,
        window_end_s: window_start_s + time.measure_h * SECONDS_PER_HOUR,
        relative_sample_s: m
            .relative_sample_s
            .as_ref()
            .map(|v| ctx.positive(v, "measure.relative_sample_s"))
            .transpose()?
            .unwrap_or(DEFAULT_RELATIVE_SAMPLE_S),
    })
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
