//! [`Scenario`]: a validated, resolved scenario, with its reference ship
//! and the theory of its case, so that running it cannot fail; its one-way
//! scenario of each direction on a two-way fairway, and the theory of each
//! section of its fairway.

use serde::Serialize;

use super::resolve;
use super::spec::*;

use crate::fleet::factory::ShipFactory;
use crate::fleet::particulars::{Residuals, ShipParticulars};
use crate::geometry::waterway::Waterway;
use crate::model::manoeuvring::path_following::Bend;
use crate::model::traffic::blocking::{BlockingArea, BlockingParams};
use crate::model::traffic::theory::{CapacityCase, CapacityTheory, TheoryError};
use crate::model::units::kn_to_mps;
use crate::model::wind::drift::{SteadyWind, WindEffect, wind_effect};

/// Added to the seed for the up direction of a two-way fairway, so that
/// its ships are drawn from streams of their own (the golden ratio in 64
/// bits, as in SplitMix64).
pub const UP_SEED_OFFSET: u64 = 0x9E37_79B9_7F4A_7C15;

/// A validated, resolved scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scenario {
    /// Name, used for the default output folder.
    pub name: String,
    /// Master seed.
    pub seed: u64,
    /// The fairway.
    pub fairway: FairwaySpec,
    /// The path keys as given, when the fairway bends or narrows.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub path: Option<PathSpec>,
    /// The fairway's shape: centreline, width and banks.
    #[serde(skip)]
    pub waterway: crate::geometry::waterway::Waterway,
    /// The fleet.
    pub fleet: FleetSpec,
    /// Blocking-area parameters.
    pub blocking: BlockingParams,
    /// Demand at the entrance.
    pub demand: DemandModel,
    /// Entry policy.
    pub entry: EntrySpec,
    /// Largest lateral speed, m/s (0: no overtaking).
    pub lateral_speed_mps: f64,
    /// One direction or two.
    #[serde(skip_serializing_if = "TrafficSpec::is_one_way")]
    pub traffic: TrafficSpec,
    /// On a two-way fairway, the stretches where the directions take turns.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub one_way: Vec<OneWaySection>,
    /// Ferries crossing the fairway.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub crossings: Vec<Crossing>,
    /// Ship dynamics.
    pub dynamics: Dynamics,
    /// A steady wind, if any.
    pub wind: Option<SteadyWind>,
    /// Time stepping.
    pub time: TimeSpec,
    /// Measurement.
    pub measure: MeasureSpec,
    /// Every gate by chainage, when `gate_chainage_m` is given (the first is
    /// `measure.gate_x_m`); empty otherwise.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub gates_m: Vec<f64>,
    /// The reference ship, derived from the fields above.
    #[serde(skip)]
    pub reference: ReferenceShip,
    /// The theory of this case: eq. 10, strip packing, lanes.
    #[serde(skip)]
    pub theory: CapacityTheory,
    /// The theory with the reference area widened by its swept width in the
    /// wind (the *possible* capacity); `None` without wind, or when the
    /// widened ship no longer fits between the banks.
    #[serde(skip)]
    pub possible_theory: Option<CapacityTheory>,
    /// `(K′, T′)` of the ships under the Nomoto dynamics: fitted once, at
    /// resolve, to Fujii's Table 2 at the reference length
    /// ([`crate::model::manoeuvring::manoeuvre::fit_indices`]); unused,
    /// `(0, 1)`, by the kinematic model.
    #[serde(skip)]
    pub nomoto_indices: (f64, f64),
}

/// The theory of one section of a fairway that bends or narrows
/// (`docs/simulator.md` §7.5): strip and lanes at its usable width.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SectionTheory {
    /// Chainage where it starts, m.
    pub start_m: f64,
    /// Chainage where it ends, m.
    pub end_m: f64,
    /// Least width on it, m.
    pub width_m: f64,
    /// Bend radius, m (`None`: straight).
    pub bend_radius_m: Option<f64>,
    /// Width less the reference hull's sagitta from each bank on a fairway
    /// with bends, m.
    pub usable_width_m: f64,
    /// Strip packing at the usable width, ships/h (0 where the reference
    /// ship does not fit).
    pub strip_ships_per_h: f64,
    /// Lanes at the usable width, ships/h (0 where none fits).
    pub lanes_ships_per_h: f64,
}

impl SectionTheory {
    /// The section of a two-way fairway from that of one of its two equal
    /// halves, on the down direction's water `half`: the widths and
    /// capacities of both; on a one-way section sailed over the whole
    /// width, its own, which the directions have in turn.
    pub fn both_directions(&self, half: &Waterway) -> Self {
        if half.is_whole_width(self.start_m, self.end_m) {
            return *self;
        }
        Self {
            width_m: 2.0 * self.width_m,
            usable_width_m: 2.0 * self.usable_width_m,
            strip_ships_per_h: 2.0 * self.strip_ships_per_h,
            lanes_ships_per_h: 2.0 * self.lanes_ships_per_h,
            ..*self
        }
    }
}

/// The reference ship for theory and for `lanes`/`lattice`: the fleet's
/// geometric-mean length at its group speed, with Table 2 medians.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReferenceShip {
    /// Length, m.
    pub lpp_m: f64,
    /// Speed, kn: the fleet's group speed, or eq. 4 at `lpp_m`.
    pub speed_kn: f64,
    /// Its blocking area.
    pub area: BlockingArea,
    /// Its bank clearance, m.
    pub bank_clearance_m: f64,
    /// The wind's effect on it, if there is a wind.
    pub wind: Option<WindEffect>,
}

impl ReferenceShip {
    /// The reference ship of a fleet in a fairway.
    pub fn new(
        fleet: &FleetSpec,
        fairway: &FairwaySpec,
        blocking: &BlockingParams,
        wind: Option<&SteadyWind>,
    ) -> Self {
        let lpp_m = fleet.length.reference_lpp_m();
        let speed_kn = fleet.speed.median_kn(lpp_m);
        let area = BlockingArea::new(lpp_m, speed_kn, blocking);
        Self {
            lpp_m,
            speed_kn,
            area,
            bank_clearance_m: fairway.bank_clearance_m.unwrap_or(area.s_m / 2.0),
            wind: wind.map(|w| {
                wind_effect(
                    w,
                    &ShipParticulars::median(lpp_m).hull(),
                    kn_to_mps(speed_kn),
                )
            }),
        }
    }

    /// The capacity case of this ship in `fairway`: its theory, and with
    /// the wind's extra width, its possible theory.
    pub fn theories(
        &self,
        fleet: &FleetSpec,
        fairway: &FairwaySpec,
        blocking: &BlockingParams,
    ) -> Result<(CapacityTheory, Option<CapacityTheory>), TheoryError> {
        let case = CapacityCase {
            lpp_m: self.lpp_m,
            width_m: fairway.width_m,
            bank_clearance_m: fairway.bank_clearance_m,
            speed_kn: fleet.speed.theory_speed_kn(self.lpp_m),
            blocking: *blocking,
        };
        let theory = CapacityTheory::evaluate(&case)?;
        let possible = self.wind.and_then(|effect| {
            let mut widened = *blocking;
            widened.s_over_r = (self.area.s_m + effect.extra_width_m) / self.area.r_m;
            CapacityTheory::evaluate(&CapacityCase {
                bank_clearance_m: fairway
                    .bank_clearance_m
                    .map(|b| b + effect.extra_width_m / 2.0),
                blocking: widened,
                ..case
            })
            .ok()
        });
        Ok((theory, possible))
    }
}

impl Scenario {
    /// The ship factory of this scenario.
    pub fn factory(&self) -> ShipFactory {
        ShipFactory {
            length: self.fleet.length.clone(),
            speed: self.fleet.speed,
            particulars: match self.fleet.particulars {
                ParticularsMode::Median => Residuals::none(),
                ParticularsMode::Sampled => Residuals::table2(0.0).expect("0 is a valid speed SD"),
            },
            blocking: self.blocking,
            bank_clearance_m: self.fairway.bank_clearance_m,
            width_m: self.entrance_width_m(),
            bend_radius_m: self.waterway.inner_bank_radius_m(),
            wind: self.wind,
            nomoto: self.nomoto_indices,
            steered_bends: self.steered_bends(),
        }
    }

    /// The bends the autopilot steers through under the Nomoto dynamics:
    /// each corner's turn on the inner bank's radius, the tightest lane
    /// (`docs/simulator.md` §7.7); none under the kinematic rule.
    pub fn steered_bends(&self) -> Vec<Bend> {
        let Some(radius_m) = self.waterway.inner_bank_radius_m() else {
            return Vec::new();
        };
        if self.dynamics != Dynamics::Nomoto {
            return Vec::new();
        }
        self.waterway
            .centreline()
            .corners()
            .iter()
            .map(|c| Bend {
                radius_m,
                turn_rad: c.turn_rad,
            })
            .collect()
    }

    /// Ships the fairway holds at close packing, `W L ρ_max` of the
    /// reference ship (eq. 7): the most a run can hold at once.
    pub fn ships_at_close_packing(&self) -> f64 {
        let area_m2 = if self.waterway.is_uniform_straight() {
            self.fairway.width_m * self.fairway.length_m
        } else {
            self.waterway.area_m2(0.0, self.fairway.length_m)
        };
        area_m2 * crate::model::traffic::packing::rho_max_per_m2(&self.reference.area)
    }

    /// The theory of each section, on a fairway that bends or narrows;
    /// empty on a straight fairway of one width.
    pub fn section_theories(&self) -> Vec<SectionTheory> {
        let loa_m = crate::model::traffic::loa::loa_from_lpp(self.reference.lpp_m);
        self.waterway
            .sections()
            .iter()
            .map(|section| {
                // Every ship keeps its hull's sagitta from both banks, all
                // along a fairway with bends.
                let sag_m = self
                    .waterway
                    .bend_sagitta_m(loa_m)
                    .unwrap_or(section.width_m);
                let usable_width_m = section.width_m - 2.0 * sag_m;
                let fairway = FairwaySpec {
                    width_m: usable_width_m,
                    ..self.fairway
                };
                let theory = self
                    .reference
                    .theories(&self.fleet, &fairway, &self.blocking)
                    .ok()
                    .map(|(t, _)| t);
                SectionTheory {
                    start_m: section.start_m,
                    end_m: section.end_m,
                    width_m: section.width_m,
                    bend_radius_m: section.bend_radius_m,
                    usable_width_m,
                    strip_ships_per_h: theory.as_ref().map_or(0.0, |t| t.strip.ships_per_h),
                    lanes_ships_per_h: theory.as_ref().map_or(0.0, |t| t.lanes.ships_per_h),
                }
            })
            .collect()
    }

    /// The bottleneck of a fairway that narrows or bends: of its
    /// `sections`, the one of least strip capacity (the first of equals),
    /// and the chainage where it is narrowest, one of its ends (its start
    /// where it is as wide all along, or its middle when it starts at the
    /// entrance, which no bow crosses). `None` on a straight fairway of
    /// one width.
    pub fn bottleneck<'a>(
        &self,
        sections: &'a [SectionTheory],
    ) -> Option<(f64, &'a SectionTheory)> {
        if self.waterway.is_uniform_straight() {
            return None;
        }
        let s = sections
            .iter()
            .min_by(|a, b| a.strip_ships_per_h.total_cmp(&b.strip_ships_per_h))?;
        let width = self.waterway.width();
        let chainage_m = if width.at_m(s.end_m) < width.at_m(s.start_m) {
            s.end_m
        } else if s.start_m > 0.0 {
            s.start_m
        } else {
            // A section that starts at the entrance: no bow crosses the
            // entrance line (ships are placed past it), so the line is
            // drawn across the middle of the section.
            0.5 * (s.start_m + s.end_m)
        };
        Some((chainage_m, s))
    }

    /// The width of the water ships enter at, m: the fairway's width at
    /// the entrance, or one direction's half of it.
    pub fn entrance_width_m(&self) -> f64 {
        self.waterway.lane_width_m(0.0)
    }

    /// The one-way scenario of `direction` on a two-way fairway
    /// (`docs/simulator.md` §7.6): its starboard half, with the theory at
    /// that half's width; for `Up`, the waterway sailed the other way (gates,
    /// region and wind mirrored) and the seed plus [`UP_SEED_OFFSET`].
    pub fn direction(&self, direction: Direction) -> Scenario {
        let l_m = self.fairway.length_m;
        let mut out = self.clone();
        out.traffic = TrafficSpec::ONE_WAY;
        if direction == Direction::Up {
            if let DemandModel::Poisson { ships_per_h } = &mut out.demand {
                *ships_per_h *= self.traffic.up_demand_ratio;
            }
            out.seed = self.seed.wrapping_add(UP_SEED_OFFSET);
            let m = &mut out.measure;
            m.gate_x_m = l_m - self.measure.gate_x_m;
            (m.region_x0_m, m.region_x1_m) = (
                l_m - self.measure.region_x1_m,
                l_m - self.measure.region_x0_m,
            );
            out.gates_m = self.gates_m.iter().map(|g| l_m - g).collect();
            if let Some(w) = out.wind.as_mut() {
                // The axis turns by 180°: from_deg stays within ±360.
                w.from_deg += if w.from_deg < 0.0 { 180.0 } else { -180.0 };
            }
        }
        out.waterway = match direction {
            Direction::Down => self.down_half(),
            Direction::Up => self.down_half().reversed(),
        };
        out.fairway.width_m = resolve::theory_width_m(&out.waterway, self.reference.lpp_m);
        out.reference =
            ReferenceShip::new(&out.fleet, &out.fairway, &out.blocking, out.wind.as_ref());
        // Checked when the scenario was resolved.
        (out.theory, out.possible_theory) = out
            .reference
            .theories(&out.fleet, &out.fairway, &out.blocking)
            .expect("each direction's half was checked to hold the reference ship");
        out
    }

    /// The down direction's water on a two-way fairway: its starboard
    /// half, and under the kinematic dynamics (whose ships merge) the whole
    /// width on every one-lane one-way section
    /// ([`OneWaySection::is_one_lane`]).
    pub fn down_half(&self) -> Waterway {
        let one_lane: Vec<[f64; 2]> = self
            .one_way
            .iter()
            .filter(|s| s.is_one_lane() && self.dynamics == Dynamics::Kinematic)
            .map(|s| [s.from_m, s.to_m])
            .collect();
        self.waterway
            .starboard_half(self.traffic.divider_m())
            .with_whole_width(&one_lane)
    }

    /// The one-way scenarios this scenario runs: itself, or on a two-way
    /// fairway its two directions.
    pub fn directions(&self) -> Vec<(Direction, Scenario)> {
        if self.traffic.is_one_way() {
            return vec![(Direction::Down, self.clone())];
        }
        [Direction::Down, Direction::Up]
            .into_iter()
            .map(|d| (d, self.direction(d)))
            .collect()
    }

    /// The ship-updates (ships × steps) a run costs at most, to refuse an
    /// accidental hours-long run before it starts.
    pub fn ship_updates_estimate(&self) -> f64 {
        self.ships_at_close_packing().max(1.0) * self.steps() as f64
    }

    /// When the first ship entering an empty fairway can reach the gate, s:
    /// at the fleet's fastest desired speed.
    pub fn first_reach_s(&self) -> f64 {
        let (_, _, max_speed_mps) = self.factory().extremes();
        self.measure.gate_x_m / max_speed_mps
    }

    /// Steps in the whole run (warm-up and window).
    pub fn steps(&self) -> u64 {
        ((self.measure.window_end_s / self.time.dt_s) - 1e-9).ceil() as u64
    }
}
