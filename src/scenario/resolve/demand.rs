//! Demand: saturated, Poisson, a rate profile, or an arrival schedule
//! read from its CSV file.

use crate::model::domain;
use crate::model::units::SECONDS_PER_HOUR;
use crate::scenario::file::{DemandFile, ScenarioFile};
use crate::scenario::{
    DemandModel, FleetSpec, RateProfile, ScenarioError, Schedule, ScheduledArrival,
};

use super::Ctx;

pub(super) fn demand(
    file: &ScenarioFile,
    ctx: &Ctx,
    fleet: &FleetSpec,
) -> Result<DemandModel, ScenarioError> {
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
            DemandFile::Schedule { file: name } => ctx
                .files
                .get(name)
                .and_then(|(shown, bytes)| schedule(shown, bytes, fleet))
                .map(|arrivals| DemandModel::Schedule {
                    schedule: Schedule {
                        file: name.clone(),
                        ships: arrivals.len(),
                        arrivals: std::sync::Arc::new(arrivals),
                    },
                })
                .map_err(|message| ctx.err(spanned.span(), "demand.file", message)),
        },
    }
}

/// The arrivals of the schedule read from `shown`: a CSV file with a header,
/// columns `arrival_s` and `lpp_m` and optionally `speed_kn` (no others),
/// at most [`domain::MAX_SCHEDULE_BYTES`] and [`domain::MAX_ARRIVALS`]
/// rows. Arrival times are finite, at least 0 and in order (an unsorted
/// list is refused, not sorted: a list out of order is more often a wrong
/// column than a shuffled file); lengths and speeds lie within the fleet's
/// (the engine's neighbour queries reach as far as its largest ship). An
/// error names the file, the line and the column.
pub(super) fn schedule(
    shown: &str,
    bytes: &[u8],
    fleet: &FleetSpec,
) -> Result<Vec<ScheduledArrival>, String> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(bytes);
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
pub(super) fn rate_profile(pairs: &[[f64; 2]]) -> Result<RateProfile, String> {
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
