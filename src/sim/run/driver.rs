//! Driving a run: the simulations of its directions stepped to the end of
//! the window, sampled for the replay, then summed up.

use std::time::Instant;

use crate::fleet::ship::Ship;
use crate::model::traffic::theory::CapacityTheory;
use crate::scenario::{Direction, Scenario};
use crate::sim::measure::encounters::Encounter;
use crate::sim::measure::gate::Crossing;
use crate::sim::measure::relative::RelativePosition;
use crate::sim::measure::sections::SectionIntervalRow;
use crate::sim::measure::series::{GateIntervalRow, IntervalRow};
use crate::sim::measure::ships::{GateCrossing, ShipRecord};
use crate::sim::replay::ReplayFrame;

use super::alternation::{Alternation, OneWaySummary, Turn};
use super::crossing::{FerryLine, FerryRecord};
use super::finish::{finish, stall_warning};
use super::summary::RunSummary;
use super::two_way::both_directions;
use super::world::World;

/// Everything a run produces.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The summary.
    pub summary: RunSummary,
    /// The full theory of the reference case.
    pub theory: CapacityTheory,
    /// Gate crossings, in time order.
    pub crossings: Vec<Crossing>,
    /// Every meeting and overtaking of the run, in time order, in the
    /// fairway's frame (`meetings.csv`).
    pub encounters: Vec<Encounter>,
    /// Every turn of every one-way section, section by section (for the
    /// replay).
    pub turns: Vec<Turn>,
    /// Every ferry's crossing, crossing by crossing, in order of departure
    /// (`crossings.csv`).
    pub ferry_crossings: Vec<FerryRecord>,
    /// The ferries crossing at the end, in the plane (for the snapshot).
    pub final_ferries: Vec<crate::sim::replay::ReplayShip>,
    /// Relative positions sampled in the window.
    pub relative_positions: Vec<RelativePosition>,
    /// Ships in the fairway at the end, front to back (on a two-way
    /// fairway, in `directions`).
    pub final_ships: Vec<Ship>,
    /// Every ship that entered, in order of entry (on a two-way fairway,
    /// in `directions`).
    pub ships: Vec<ShipRecord>,
    /// The time series, interval by interval (on a two-way fairway, both
    /// directions', down first).
    pub timeseries: Vec<IntervalRow>,
    /// Every gate's crossings by interval, gate by gate (two-way: both
    /// directions', down first).
    pub timeseries_gates: Vec<GateIntervalRow>,
    /// Every section's flow, density, speed and queue by interval (two-way:
    /// both directions', down first, in the fairway's chainage).
    pub timeseries_sections: Vec<SectionIntervalRow>,
    /// Every ship's crossing of every gate, in time order (two-way: both
    /// directions', merged in time).
    pub gate_crossings: Vec<GateCrossing>,
    /// On a two-way fairway, each direction's run.
    pub directions: Vec<DirectionOutput>,
}

/// One direction's run on a two-way fairway.
#[derive(Debug, Clone)]
pub struct DirectionOutput {
    /// The direction.
    pub direction: Direction,
    /// Its one-way scenario ([`Scenario::direction`]).
    pub scenario: Scenario,
    /// Its gate crossings, in time order.
    pub crossings: Vec<Crossing>,
    /// Its ships at the end, in its own coordinates.
    pub final_ships: Vec<Ship>,
    /// Every ship that entered in this direction, in order of entry.
    pub ships: Vec<ShipRecord>,
}

/// Runs `scenario` to the end of its window. `progress(done, total)` is
/// called every few hundred steps. A two-way fairway runs its two
/// directions side by side, step by step.
pub fn run(scenario: &Scenario, progress: &mut dyn FnMut(u64, u64)) -> RunOutput {
    run_with_replay(scenario, None, progress).0
}

/// [`run`], with every ship sampled every `replay_interval_s` (from the
/// first step end at or after each multiple) for the replay.
pub fn run_with_replay(
    scenario: &Scenario,
    replay_interval_s: Option<f64>,
    progress: &mut dyn FnMut(u64, u64),
) -> (RunOutput, Vec<ReplayFrame>) {
    run_until(scenario, replay_interval_s, progress, &|| false)
        .expect("a run that is never stopped ends")
}

/// [`run_with_replay`], asking `stop` every few hundred steps whether to
/// give up (an interrupt from a caller, such as Ctrl-C in Python): `None`
/// when it did, with nothing kept.
pub fn run_until(
    scenario: &Scenario,
    replay_interval_s: Option<f64>,
    progress: &mut dyn FnMut(u64, u64),
    stop: &dyn Fn() -> bool,
) -> Option<(RunOutput, Vec<ReplayFrame>)> {
    let started = Instant::now();
    let mut world = World::new(scenario);
    let steps = scenario.steps();
    let mut frames = Vec::new();
    let mut next_frame_s = 0.0;
    for step in 0..steps {
        world.step();
        if let Some(interval_s) = replay_interval_s {
            let t_s = world.time_s();
            if t_s + 1e-9 >= next_frame_s {
                frames.push(world.frame());
                while next_frame_s <= t_s + 1e-9 {
                    next_frame_s += interval_s;
                }
            }
        }
        if step % 256 == 255 {
            progress(step + 1, steps);
            if stop() {
                return None;
            }
        }
    }
    let baseline = (!scenario.crossings.is_empty()).then(|| without_crossings(scenario));
    let final_ferries: Vec<_> = world
        .ferries
        .iter()
        .filter_map(|f| f.replay_ship(&world.directions[0].1.waterway))
        .collect();
    let ferries = std::mem::take(&mut world.ferries);
    let mut out = run_finished(scenario, world, steps, started, progress);
    with_ferries(scenario, &mut out, &ferries, baseline);
    out.final_ferries = final_ferries;
    Some((out, frames))
}

/// The main flow of `scenario` run again without its crossings, ships/h,
/// and whether it was saturated: the same ships, so that what the
/// crossings cost is their difference.
fn without_crossings(scenario: &Scenario) -> (f64, bool) {
    let plain = Scenario {
        crossings: Vec::new(),
        ..scenario.clone()
    };
    let s = run(&plain, &mut |_, _| {}).summary;
    (s.flow_ships_per_h, s.saturated)
}

/// `out` with the ferries' records and summaries, the main flow beside
/// eq. G3 from `baseline` (the flow without the crossings, and whether it
/// was saturated: eq. G3 is a capacity).
fn with_ferries(
    scenario: &Scenario,
    out: &mut RunOutput,
    ferries: &[FerryLine],
    baseline: Option<(f64, bool)>,
) {
    let saturated_per_h = scenario.theory.strip.ships_per_h;
    for f in ferries {
        out.ferry_crossings.extend_from_slice(f.records());
        let mut summary = f.summary(saturated_per_h);
        if let Some((without_per_h, saturated)) = baseline {
            summary.main_flow_without_ships_per_h = Some(without_per_h);
            if saturated && summary.priority == crate::scenario::CrossingPriority::StandOn {
                summary.theory_main_flow_ships_per_h = f.flow_left_per_h(without_per_h, &summary);
            }
        }
        if summary.intrusions > 0 {
            out.summary.warnings.push(format!(
                "crossing at {:.0} m: {} intrusions between ferries and main ships",
                summary.chainage_m, summary.intrusions
            ));
        }
        out.summary.intrusions += summary.intrusions;
        out.summary.ferries.push(summary);
    }
}

/// The output of the finished `world` of `scenario`.
fn run_finished(
    scenario: &Scenario,
    world: World,
    steps: u64,
    started: Instant,
    progress: &mut dyn FnMut(u64, u64),
) -> RunOutput {
    let World {
        directions,
        streams: sims,
        sections,
        meetings,
        ..
    } = world;
    progress(steps, steps);
    let wall_s = started.elapsed().as_secs_f64();
    if scenario.traffic.is_one_way() {
        return finish(&sims[0], Direction::Down, steps, wall_s);
    }
    let mut outs: Vec<RunOutput> = sims
        .iter()
        .zip(&directions)
        .map(|(s, (direction, _))| finish(s, *direction, steps, wall_s))
        .collect();
    let up = outs.pop().expect("two directions");
    let down = outs.pop().expect("two directions");
    let saturated_per_h = [0, 1].map(|k| directions[k].1.theory.strip.ships_per_h);
    let one_way: Vec<OneWaySummary> = sections
        .iter()
        .map(|a| a.summary(scenario, saturated_per_h))
        .collect();
    let partial: Vec<String> = one_way
        .iter()
        .filter(|o| o.cycles.contains(&0))
        .map(|o| {
            format!(
                "one-way {:.0}–{:.0} m: the window holds no whole cycle of a direction's turns \
                 (green and clearance), so its flow is measured over a window that cuts a green: \
                 lengthen time.measure_h or shorten the greens",
                o.from_m, o.to_m
            )
        })
        .collect();
    let run_end_s = steps as f64 * scenario.time.dt_s;
    let mut out = both_directions(
        scenario,
        [(&directions[0].1, down), (&directions[1].1, up)],
        (meetings, one_way),
    );
    out.summary.warnings.extend(partial);
    // A clearance that never ends is a lock of the fairway: a stall.
    let spec = scenario.measure;
    for stall in sections.iter().flat_map(Alternation::stalls) {
        out.summary.warnings.push(format!(
            "{}; the one-way section's clearance did not end: its ships did not leave it",
            stall_warning(stall, &spec)
        ));
        out.summary.stalled |= stall.overlaps(spec.window_start_s, spec.window_end_s);
        out.summary.stalls.push(*stall);
    }
    RunOutput {
        turns: sections
            .iter()
            .enumerate()
            .flat_map(|(k, a)| a.turns(k, run_end_s))
            .collect(),
        ..out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::resolve::parse;

    /// A 2 km by 500 m saturated fairway of 25 m ships, 1 h at 6 s steps
    /// (600 steps) from empty, with `traffic` as its `[traffic]` table.
    fn scenario(traffic: &str) -> Scenario {
        let text = format!(
            r#"name = "driver"
seed = 7

[fairway]
width_m = 500.0
length_m = 2000.0

[traffic]
{traffic}

[fleet]
length = {{ kind = "fixed", lpp_m = 25.0 }}

[time]
dt_s = 6.0
warmup_h = 0.0
measure_h = 1.0
"#
        );
        parse("driver.toml", &text).unwrap()
    }

    #[test]
    fn progress_is_reported_every_256_steps_and_at_the_end() {
        let mut calls = Vec::new();
        let out = run(&scenario(""), &mut |done, total| calls.push((done, total)));
        assert_eq!(calls, vec![(256, 600), (512, 600), (600, 600)]);
        assert_eq!(out.summary.steps, 600);
    }

    #[test]
    fn replay_frames_fall_at_the_first_step_end_after_each_multiple() {
        // Every 50 s at 6 s steps: the multiples 0, 50, 100, 150, 200, 250,
        // 300 s are first reached at the step ends 6, 54, 102, 150, 204,
        // 252, 300 s; 3 600 s is a multiple and a step end, the 73rd.
        let s = scenario("");
        let (out, frames) = run_with_replay(&s, Some(50.0), &mut |_, _| {});
        let times: Vec<f64> = frames.iter().map(|f| f.t_s).collect();
        assert_eq!(times[..7], [6.0, 54.0, 102.0, 150.0, 204.0, 252.0, 300.0]);
        assert_eq!((times.len(), times.last().copied()), (73, Some(3600.0)));
        // The last frame holds the ships present at the end.
        let last: Vec<u64> = frames[72].ships.iter().map(|r| r.id).collect();
        let present: Vec<u64> = out.final_ships.iter().map(|s| s.id).collect();
        assert_eq!(last, present);
        assert!(!present.is_empty());
    }

    #[test]
    fn each_direction_of_a_two_way_run_is_its_own_one_way_run() {
        // The two directions share the clock and nothing else: each one's
        // crossings are those of its one-way scenario run alone.
        let s = scenario("directions = \"two-way\"");
        let (out, frames) = run_with_replay(&s, Some(600.0), &mut |_, _| {});
        assert_eq!(out.directions.len(), 2);
        for (d, (direction, alone)) in s.directions().iter().enumerate() {
            let by_itself = run(alone, &mut |_, _| {});
            let mine = &out.directions[d];
            assert_eq!(mine.direction, *direction);
            assert_eq!(mine.crossings, by_itself.crossings, "{direction:?}");
            assert!(!mine.crossings.is_empty());
            // Every frame holds that direction's ships under its number.
            let counted = frames[frames.len() - 1]
                .ships
                .iter()
                .filter(|r| r.direction as usize == d)
                .count();
            assert_eq!(counted, by_itself.final_ships.len(), "{direction:?}");
        }
    }
}
