//! Time and measurement: the step, warm-up and window, the gates, the
//! density region and the sampling intervals.

use crate::model::domain;
use crate::model::units::SECONDS_PER_HOUR;
use crate::scenario::file::{GateChainages, ScenarioFile};
use crate::scenario::{FairwaySpec, MeasureSpec, ScenarioError, TimeSpec};

use super::Ctx;

/// Largest number of steps a run may take; more is almost surely a typo.
pub const MAX_STEPS: f64 = 1e9;

/// Default interval between relative-position samples, s.
pub const DEFAULT_RELATIVE_SAMPLE_S: f64 = 60.0;

/// Default interval of the time series, s.
pub const DEFAULT_INTERVAL_S: f64 = 300.0;

/// Default time without progress after which a ship has stopped, s: five
/// minutes, in which a ship of any length at its desired speed sails
/// several of its areas.
pub const DEFAULT_STALL_AFTER_S: f64 = 300.0;

/// Default number of sections of the time series per section: the
/// fairway in twenty.
pub const DEFAULT_SECTIONS: f64 = 20.0;

pub(super) fn time(file: &ScenarioFile, ctx: &Ctx) -> Result<TimeSpec, ScenarioError> {
    let t = &file.time;
    let spec = TimeSpec {
        dt_s: ctx.within(&t.dt_s, "time.dt_s", domain::DT_S)?,
        warmup_h: ctx.within(&t.warmup_h, "time.warmup_h", domain::WARMUP_H)?,
        measure_h: ctx.within(&t.measure_h, "time.measure_h", domain::MEASURE_H)?,
        initial: t.initial.unwrap_or(crate::scenario::InitialState::Empty),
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

pub(super) fn measure(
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
        stall_after_s: m
            .stall_after_s
            .as_ref()
            .map(|v| ctx.within(v, "measure.stall_after_s", domain::STALL_AFTER_S))
            .transpose()?
            .unwrap_or(DEFAULT_STALL_AFTER_S),
        section_m: length_m / DEFAULT_SECTIONS,
    };
    let spec = MeasureSpec {
        section_m: section_m(m.section_m.as_ref(), &spec, length_m, time, ctx)?,
        ..spec
    };
    Ok((spec, gates_m))
}

/// `measure.section_m`: at most [`domain::MAX_SECTIONS`] sections, and
/// at most [`domain::MAX_SECTION_CELLS`] cells over the run's intervals.
fn section_m(
    given: Option<&toml::Spanned<f64>>,
    spec: &MeasureSpec,
    length_m: f64,
    time: &TimeSpec,
    ctx: &Ctx,
) -> Result<f64, ScenarioError> {
    let Some(v) = given else {
        return Ok(spec.section_m);
    };
    let section_m = ctx.within(v, "measure.section_m", domain::SECTION_M)?;
    let sections = (length_m / section_m).ceil();
    let run_s = (time.warmup_h + time.measure_h) * SECONDS_PER_HOUR;
    let cells = sections * (run_s / spec.interval_s).ceil();
    if sections > domain::MAX_SECTIONS || cells > domain::MAX_SECTION_CELLS {
        return Err(ctx.err(
            v.span(),
            "measure.section_m",
            format!(
                "gives {sections:.0} sections of the {length_m:.0} m fairway and {cells:.0} cells \
                 over the run's intervals, more than {} sections or {} cells; use longer sections",
                domain::MAX_SECTIONS,
                domain::MAX_SECTION_CELLS
            ),
        ));
    }
    Ok(section_m)
}

/// Most gates a run may have.
pub const MAX_GATES: usize = 100;
