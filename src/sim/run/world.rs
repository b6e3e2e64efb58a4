//! One world holding every stream of a run (`docs/simulator.md` §7.6):
//! each direction's ships on their own route along the waterway, stepped
//! together, so that rules between the streams apply: the meetings of
//! opposing bows are found after each step, and each one-way section's
//! controller holds the direction that does not have it before each step
//! and is brought up to date after it; each crossing's ferries keep main
//! bows out of their areas during the step (a `stand_on` crossing's closed
//! line is a hold too), and leave and move after it.

use crate::scenario::{Direction, Scenario};
use crate::sim::engine::Simulation;
use crate::sim::engine::kinematic::Hold;
use crate::sim::measure::encounters::{self, Encounter, StepPath};
use crate::sim::replay::{ReplayFrame, ReplayShip};

use super::alternation::Alternation;
use super::crossing::FerryLine;
use crate::blocking::rule::CrosswiseArea;

/// The streams of one run and what lies between them.
pub(super) struct World {
    /// The one-way scenario of each stream, with its direction.
    pub(super) directions: Vec<(Direction, Scenario)>,
    /// Each stream's simulation, in the order of `directions`.
    pub(super) streams: Vec<Simulation>,
    /// The one-way sections' controllers.
    pub(super) sections: Vec<Alternation>,
    /// Every meeting so far, in the fairway's frame.
    pub(super) meetings: Vec<Encounter>,
    /// The crossings' ferries.
    pub(super) ferries: Vec<FerryLine>,
    length_m: f64,
    dt_s: f64,
    /// Scratch: the up stream's paths of a step, mirrored.
    up_paths: Vec<StepPath>,
    /// Scratch: the lines a stream is held at.
    holds: Vec<Hold>,
    /// Scratch: the ferries' areas in a stream's frame.
    areas: Vec<CrosswiseArea>,
}

impl World {
    /// The world of `scenario`: its one stream, or one per direction.
    pub(super) fn new(scenario: &Scenario) -> Self {
        let directions = scenario.directions();
        let streams = directions.iter().map(|(_, s)| Simulation::new(s)).collect();
        let length_m = scenario.fairway.length_m;
        Self {
            directions,
            streams,
            sections: scenario
                .one_way
                .iter()
                .map(|s| Alternation::new(*s, length_m, scenario.measure.stall_after_s))
                .collect(),
            meetings: Vec::new(),
            ferries: (0..scenario.crossings.len())
                .map(|k| FerryLine::new(scenario, k))
                .collect(),
            length_m,
            dt_s: scenario.time.dt_s,
            up_paths: Vec::new(),
            holds: Vec::new(),
            areas: Vec::new(),
        }
    }

    /// The run time at the end of the last step, s.
    pub(super) fn time_s(&self) -> f64 {
        self.streams[0].time_s()
    }

    /// One step of every stream: the one-way sections' holds set, the
    /// streams moved, then the meetings found and the sections' controllers
    /// brought up to date.
    pub(super) fn step(&mut self) {
        if !self.sections.is_empty() || !self.ferries.is_empty() {
            for (side, sim) in self.streams.iter_mut().enumerate() {
                self.holds.clear();
                self.holds
                    .extend(self.sections.iter().filter_map(|a| a.hold(side)));
                self.holds
                    .extend(self.ferries.iter().filter_map(|f| f.hold(side)));
                sim.set_holds(&self.holds);
                self.areas.clear();
                let waterway = &sim.scenario().waterway;
                self.areas
                    .extend(self.ferries.iter().filter_map(|f| f.area(side, waterway)));
                sim.set_crossing_areas(&self.areas);
            }
        }
        for sim in &mut self.streams {
            sim.step();
        }
        if !self.ferries.is_empty() {
            let t1_s = self.streams[0].time_s();
            for f in &mut self.ferries {
                f.after_step(t1_s - self.dt_s, t1_s, &self.streams);
            }
        }
        if let [down, up] = self.streams.as_slice() {
            let t0_s = down.time_s() - self.dt_s;
            for a in &mut self.sections {
                a.observe((t0_s, self.dt_s), [down.last_paths(), up.last_paths()]);
            }
            self.up_paths.clear();
            self.up_paths
                .extend(up.last_paths().iter().map(|p| p.mirrored(self.length_m)));
            let up_step_m = self
                .up_paths
                .iter()
                .map(|p| p.x0_m - p.x1_m)
                .fold(0.0, f64::max);
            encounters::meetings(
                (t0_s, self.dt_s),
                down.last_paths(),
                &mut self.up_paths,
                up_step_m,
                &mut self.meetings,
            );
        }
    }

    /// Every ship present now, each stream's in the plane, and the ferries
    /// crossing, for the replay.
    pub(super) fn frame(&self) -> ReplayFrame {
        let waterway = &self.directions[0].1.waterway;
        let ferries = self.ferries.iter().filter_map(|f| f.replay_ship(waterway));
        ReplayFrame {
            t_s: self.time_s(),
            ships: self
                .streams
                .iter()
                .enumerate()
                .flat_map(|(d, sim)| {
                    let waterway = &sim.scenario().waterway;
                    // Ships past the end have left at the step.
                    sim.ships()
                        .iter()
                        .map(move |s| ReplayShip::of(s, d as u8, waterway))
                })
                .chain(ferries)
                .collect(),
        }
    }
}
