//! The fleet: lengths, speeds and particulars; the blocking area; the wind;
//! and that every ship's area holds its hull.

use toml::Spanned;

use crate::fleet::length::LengthDistribution;
use crate::fleet::speed::SpeedModel;
use crate::model::domain;
use crate::model::traffic::blocking::{BlockingArea, BlockingParams, S_OVER_R};
use crate::model::traffic::speed::SPEED_RESIDUAL_SD_LOG10;
use crate::model::wind::drift::SteadyWind;
use crate::scenario::file::{LengthFile, ScenarioFile, SpeedFile};
use crate::scenario::{FleetSpec, ParticularsMode, ScenarioError};

use super::Ctx;

pub(super) fn fleet(file: &ScenarioFile, ctx: &Ctx) -> Result<FleetSpec, ScenarioError> {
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

pub(super) fn blocking(file: &ScenarioFile, ctx: &Ctx) -> Result<BlockingParams, ScenarioError> {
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

pub(super) fn wind(file: &ScenarioFile, ctx: &Ctx) -> Result<Option<SteadyWind>, ScenarioError> {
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

/// Every ship's blocking area holds its own hull
/// ([`BlockingArea::check_holds_hull`]). `r` and `s` over `Lpp` and the
/// breadth are monotone in length and in speed, so the corners of the
/// fleet's (length, speed) box are checked.
pub(super) fn check_areas_hold_hulls(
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
