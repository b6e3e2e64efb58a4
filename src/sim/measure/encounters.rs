//! Meetings and overtakings as events (`docs/simulator.md` §5, "Meetings and overtakings"): two
//! opposing bows coming abeam, and a bow passing another ship's bow of the
//! same direction, each at the time and chainage interpolated within the
//! step, with the hull-to-hull distance across; and their summary over the
//! window beside eq. M1–M3 of `docs/models.md` §5.

use serde::{Deserialize, Serialize};

use crate::geometry::waterway::Section;
use crate::model::stats::{mean, sample_sd};
use crate::model::traffic::encounters::{head_on_probability, meetings_per_h, overtakings_per_h};
use crate::model::units::{SECONDS_PER_HOUR, kn_to_mps, mps_to_kn};
use crate::scenario::Direction;
use crate::sim::measure::ships::nearest_rank;

/// One ship's move over a step, in the fairway's frame: its bow's chainage
/// at the step's start and end (in the fairway's own direction, also for
/// ships that sail it the other way) and its offset at the end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepPath {
    /// The ship (its id within its direction).
    pub id: u64,
    /// Bow chainage at the step's start, m.
    pub x0_m: f64,
    /// Bow chainage at its end, m.
    pub x1_m: f64,
    /// Bow offset to port of the centreline at its end, m.
    pub offset_m: f64,
    /// `Lpp`, m.
    pub lpp_m: f64,
    /// Breadth, m.
    pub breadth_m: f64,
    /// Speed over the step, m/s.
    pub speed_mps: f64,
    /// LOA, m.
    pub loa_m: f64,
    /// Desired speed, m/s.
    pub desired_speed_mps: f64,
}

impl StepPath {
    /// The same move seen from the other end of a fairway `length_m` long:
    /// chainage `L − x`, offset `−n`.
    pub fn mirrored(self, length_m: f64) -> Self {
        Self {
            x0_m: length_m - self.x0_m,
            x1_m: length_m - self.x1_m,
            offset_m: -self.offset_m,
            ..self
        }
    }
}

/// What happened between two ships.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EncounterKind {
    /// Opposing bows came abeam.
    Meeting,
    /// A bow passed the bow of a ship of its own direction.
    Overtaking,
}

/// A meeting or an overtaking: one row of `meetings.csv`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Encounter {
    /// `meeting` or `overtaking`.
    pub kind: EncounterKind,
    /// When, s, interpolated within the step.
    pub t_s: f64,
    /// Where, m of the fairway's chainage (from its `down` entrance).
    pub chainage_m: f64,
    /// The first ship's direction: the `down` ship of a meeting, the
    /// overtaking ship of an overtaking.
    pub direction_a: Direction,
    /// Its id within its direction.
    pub ship_a: u64,
    /// Its `Lpp`, m.
    pub lpp_a_m: f64,
    /// Its speed, kn.
    pub speed_a_kn: f64,
    /// Its bow's offset to port of the centreline (seen sailing `down`), m.
    pub offset_a_m: f64,
    /// The second ship's direction: the `up` ship, or the one overtaken.
    pub direction_b: Direction,
    /// Its id within its direction.
    pub ship_b: u64,
    /// Its `Lpp`, m.
    pub lpp_b_m: f64,
    /// Its speed, kn.
    pub speed_b_kn: f64,
    /// Its bow's offset, m.
    pub offset_b_m: f64,
    /// Hull to hull across, m: the offsets' distance less the two half
    /// breadths.
    pub passing_m: f64,
    /// Mean breadth of the two, m.
    pub breadth_mean_m: f64,
}

/// The encounter of `a` and `b` at the fraction `tau` of the step from
/// `t0_s` (`dt_s` long), where `a`'s bow was then.
fn encounter(
    kind: EncounterKind,
    (direction_a, a): (Direction, &StepPath),
    (direction_b, b): (Direction, &StepPath),
    (t0_s, dt_s, tau): (f64, f64, f64),
) -> Encounter {
    Encounter {
        kind,
        t_s: t0_s + tau * dt_s,
        chainage_m: a.x0_m + tau * (a.x1_m - a.x0_m),
        direction_a,
        ship_a: a.id,
        lpp_a_m: a.lpp_m,
        speed_a_kn: mps_to_kn(a.speed_mps),
        offset_a_m: a.offset_m,
        direction_b,
        ship_b: b.id,
        lpp_b_m: b.lpp_m,
        speed_b_kn: mps_to_kn(b.speed_mps),
        offset_b_m: b.offset_m,
        passing_m: (a.offset_m - b.offset_m).abs() - 0.5 * (a.breadth_m + b.breadth_m),
        breadth_mean_m: 0.5 * (a.breadth_m + b.breadth_m),
    }
}

/// The step's meetings between the `down` ships and the `up` ships, both
/// in the fairway's frame (`up` mirrored, sailing towards lower chainage):
/// a pair meets when the down bow, behind the up bow at the step's start,
/// is abeam of it or past it at its end. `up` is sorted here by its start
/// chainage; `up_step_m` bounds how far an up bow moves in a step.
pub fn meetings(
    (t0_s, dt_s): (f64, f64),
    down: &[StepPath],
    up: &mut [StepPath],
    up_step_m: f64,
    out: &mut Vec<Encounter>,
) {
    up.sort_by(|a, b| a.x0_m.total_cmp(&b.x0_m));
    for d in down {
        // An up bow it meets started ahead of it (x0 > d.x0) and ended
        // level or behind (x1 ≤ d.x1), so started at most a step ahead
        // of that.
        let from = up.partition_point(|u| u.x0_m <= d.x0_m);
        let to = up.partition_point(|u| u.x0_m <= d.x1_m + up_step_m);
        for u in &up[from..to.max(from)] {
            let gap0_m = d.x0_m - u.x0_m;
            let gap1_m = d.x1_m - u.x1_m;
            if gap0_m < 0.0 && gap1_m >= 0.0 {
                let tau = -gap0_m / (gap1_m - gap0_m);
                out.push(encounter(
                    EncounterKind::Meeting,
                    (Direction::Down, d),
                    (Direction::Up, u),
                    (t0_s, dt_s, tau),
                ));
            }
        }
    }
}

/// The step's overtakings in one stream of `direction`: `paths` in the
/// stream's own frame, front to back at the step's start; a ship
/// overtakes each ship ahead of it then whose bow it is ahead of at the
/// end. Every pair whose order changed counts once: `paths` are put in
/// their order at the end by an insertion sort, each swap an overtaking
/// (linear when few change, and without allocating). The events are in
/// the stream's frame; [`Encounter::mirrored`] turns those of an `up`
/// stream to the fairway's. A bow passing another past the end of the
/// fairway, `length_m` long, is no overtaking in it: both have left.
pub fn overtakings(
    (t0_s, dt_s): (f64, f64),
    direction: Direction,
    (paths, length_m): (&mut [StepPath], f64),
    out: &mut Vec<Encounter>,
) {
    for i in 1..paths.len() {
        let mut j = i;
        while j > 0 && paths[j - 1].x1_m < paths[j].x1_m {
            let (ahead, behind) = (&paths[j - 1], &paths[j]);
            let gap0_m = behind.x0_m - ahead.x0_m;
            let gap1_m = behind.x1_m - ahead.x1_m;
            let tau = -gap0_m / (gap1_m - gap0_m);
            let e = encounter(
                EncounterKind::Overtaking,
                (direction, behind),
                (direction, ahead),
                (t0_s, dt_s, tau.clamp(0.0, 1.0)),
            );
            if e.chainage_m <= length_m {
                out.push(e);
            }
            paths.swap(j - 1, j);
            j -= 1;
        }
    }
}

impl Encounter {
    /// The event seen from the other end of a fairway `length_m` long.
    pub fn mirrored(self, length_m: f64) -> Self {
        Self {
            chainage_m: length_m - self.chainage_m,
            offset_a_m: -self.offset_a_m,
            offset_b_m: -self.offset_b_m,
            ..self
        }
    }
}

/// The events of one kind in a section of the fairway, over the window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SectionCount {
    /// Where the section starts, m.
    pub start_m: f64,
    /// Where it ends, m.
    pub end_m: f64,
    /// Its least width, m.
    pub width_m: f64,
    /// Its bend radius, m (`null`: straight).
    pub bend_radius_m: Option<f64>,
    /// Events in it in the window.
    pub count: u64,
}

/// The meetings or the overtakings of a run over its window and region,
/// beside the rate eq. M1 or M2 expects from the measured flows and
/// speeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EncounterSummary {
    /// Events in the window whose chainage lies in the density region.
    pub count: u64,
    /// Those per hour of window.
    pub per_h: f64,
    /// The rate eq. M1 (meetings) or M2 (overtakings) gives on the
    /// region's length from the run's measured flows and speeds, per hour.
    pub theory_per_h: f64,
    /// The smallest hull-to-hull distance across among them, m (`null`:
    /// none).
    pub min_passing_m: Option<f64>,
    /// The 5 % quantile of those distances, m.
    pub passing_p05_m: Option<f64>,
    /// Their median, m.
    pub passing_median_m: Option<f64>,
    /// For meetings, IWRAP's geometric head-on candidates per hour (eq.
    /// M3 times M1) for the lateral distributions of the ships that met;
    /// `null` for overtakings or without meetings.
    pub head_on_candidates_per_h: Option<f64>,
    /// The count in each section of the fairway.
    pub by_section: Vec<SectionCount>,
}

/// What the theory of a summary needs of the run, per stream.
#[derive(Debug, Clone, PartialEq)]
pub struct StreamFlow {
    /// The gate's flow in the window, ships/h.
    pub flow_ships_per_h: f64,
    /// The region's space-mean speed, kn.
    pub space_mean_speed_kn: f64,
    /// The desired speeds of the ships that crossed the gate in the
    /// window, kn: the speeds they would sail freely at.
    pub gate_speeds_kn: Vec<f64>,
}

/// The window and region events are counted over, and the sections.
#[derive(Debug, Clone, Copy)]
pub struct Counted<'a> {
    /// The window, s.
    pub window_s: (f64, f64),
    /// The density region, m of the fairway's chainage.
    pub region_m: (f64, f64),
    /// The fairway's sections.
    pub sections: &'a [Section],
}

impl Counted<'_> {
    fn holds(&self, e: &Encounter) -> bool {
        (self.window_s.0..=self.window_s.1).contains(&e.t_s)
            && (self.region_m.0..=self.region_m.1).contains(&e.chainage_m)
    }

    fn window_h(&self) -> f64 {
        (self.window_s.1 - self.window_s.0) / SECONDS_PER_HOUR
    }

    fn region_km(&self) -> f64 {
        (self.region_m.1 - self.region_m.0) / 1000.0
    }
}

/// A speed in km/h.
fn kmh(speed_kn: f64) -> f64 {
    kn_to_mps(speed_kn) * 3.6
}

/// The summary of the events of `kind` among `events` over `counted`,
/// beside `theory_per_h`.
fn summary(
    kind: EncounterKind,
    events: &[Encounter],
    counted: Counted,
    theory_per_h: f64,
) -> EncounterSummary {
    let inside: Vec<&Encounter> = events
        .iter()
        .filter(|e| e.kind == kind && counted.holds(e))
        .collect();
    let mut passing: Vec<f64> = inside.iter().map(|e| e.passing_m).collect();
    passing.sort_by(f64::total_cmp);
    let quantile = |q: f64| (!passing.is_empty()).then(|| nearest_rank(&passing, q));
    let mut by_section: Vec<SectionCount> = counted
        .sections
        .iter()
        .map(|s| SectionCount {
            start_m: s.start_m,
            end_m: s.end_m,
            width_m: s.width_m,
            bend_radius_m: s.bend_radius_m,
            count: 0,
        })
        .collect();
    for e in &inside {
        // A section holds its start; the last one its end too.
        let k = by_section.partition_point(|s| s.start_m <= e.chainage_m);
        if let Some(s) = by_section.get_mut(k.saturating_sub(1)) {
            s.count += 1;
        }
    }
    EncounterSummary {
        count: inside.len() as u64,
        per_h: inside.len() as f64 / counted.window_h(),
        theory_per_h,
        min_passing_m: passing.first().copied(),
        passing_p05_m: quantile(0.05),
        passing_median_m: quantile(0.5),
        head_on_candidates_per_h: None,
        by_section,
    }
}

/// The meetings of a run over `counted`, beside eq. M1 from the two
/// streams' flows and space-mean speeds (none on a one-way fairway), and
/// IWRAP's head-on candidates for the offsets of the ships that met.
pub fn meeting_summary(
    events: &[Encounter],
    counted: Counted,
    streams: &[StreamFlow],
) -> EncounterSummary {
    let theory_per_h = match streams {
        [down, up] => meetings_per_h(
            down.flow_ships_per_h,
            kmh(down.space_mean_speed_kn),
            up.flow_ships_per_h,
            kmh(up.space_mean_speed_kn),
            counted.region_km(),
        ),
        _ => 0.0,
    };
    let mut s = summary(EncounterKind::Meeting, events, counted, theory_per_h);
    let met: Vec<&Encounter> = events
        .iter()
        .filter(|e| e.kind == EncounterKind::Meeting && counted.holds(e))
        .collect();
    if !met.is_empty() {
        let spread = |offsets: Vec<f64>| {
            let m = mean(&offsets);
            let sd = if offsets.len() > 1 {
                sample_sd(&offsets, m)
            } else {
                0.0
            };
            (m, sd)
        };
        let down = spread(met.iter().map(|e| e.offset_a_m).collect());
        let up = spread(met.iter().map(|e| e.offset_b_m).collect());
        let breadth_m = mean(&met.iter().map(|e| e.breadth_mean_m).collect::<Vec<_>>());
        let p = head_on_probability(down, up, (breadth_m, breadth_m));
        s.head_on_candidates_per_h = Some(p * theory_per_h);
    }
    s
}

/// The overtakings of a run over `counted`, beside eq. M2 summed over its
/// streams from the desired speeds of the ships that crossed the gate.
pub fn overtaking_summary(
    events: &[Encounter],
    counted: Counted,
    streams: &[StreamFlow],
) -> EncounterSummary {
    let theory_per_h = streams
        .iter()
        .map(|s| {
            let speeds_kmh: Vec<f64> = s.gate_speeds_kn.iter().map(|&v| kmh(v)).collect();
            overtakings_per_h(&speeds_kmh, counted.region_km(), counted.window_h())
        })
        .sum();
    summary(EncounterKind::Overtaking, events, counted, theory_per_h)
}

#[cfg(test)]
mod tests;
