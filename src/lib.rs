//! # fairway
//!
//! Ship traffic capacity of fairways, straits and canals, after Y. Fujii's
//! blocking-area model. The science is restated in `docs/models.md` (the
//! three papers' equations, tables and units) and `docs/simulator.md` (what
//! the simulator's behaviour and measurements mean); the code cites both.
//!
//! ## Layers
//! Dependencies point one way, from the command line down to the pure
//! model; `tests/it/layers.rs` fails on an import from a layer above.
//!
//! | layer | modules | what |
//! |---|---|---|
//! | model | [`model`], [`columns`] | the three papers as pure functions: [`model::traffic`] (Fujii), [`model::manoeuvring`] (Nomoto), [`model::wind`] (Isherwood, Ueda), with shared [`model::units`], [`model::regression`] and [`model::frame`] |
//! | geometry | [`geometry`] | the waterway: centreline with arcs, width profile, `parry2d` banks, the hull's sagitta in a bend |
//! | rule | [`blocking`] | the blocking rule: the analytic half-ellipse test and its `parry2d` reference |
//! | ships | [`fleet`] | lengths, speeds and particulars sampled from Table 2; the ship factory |
//! | scenario | [`scenario`] | a TOML file validated, then resolved once with its reference ship and theory |
//! | simulation | [`sim`] | the saturated-flow engine, its measurements, and a run's summary |
//! | studies | [`study`], [`sweep`], [`observe`] | designer tools, Monte Carlo sweeps and shards, observation analysis |
//! | rendering | [`report`] | tables, SVG and PNG as text or bytes |
//! | files | [`output`] | output folders written atomically |
//!
//! The binary (`src/main.rs`, `src/cli/`) parses arguments and calls these.
//!
//! ## Equation index (`docs/models.md`)
//! | equation | function |
//! |---|---|
//! | §1.2 eq. 4, 4' speed from length | [`model::traffic::speed::regression_speed_kn`], [`model::traffic::speed::eq4_prime_speed_mps`] |
//! | §1.3 Table 2 regressions | [`model::regression::TABLE_2`] |
//! | §1.4 Table 3 LOA → Lpp | [`model::traffic::loa::lpp_from_loa`] |
//! | §1.5 eq. 5, 6 blocking area | [`model::traffic::blocking::BlockingArea`], [`model::traffic::blocking::r_co_m`] |
//! | §1.6 eq. 7 close packing | [`model::traffic::packing::rho_max_per_m2`] |
//! | §1.7 eq. 2, 8 basic capacity | [`model::traffic::capacity::eq2_ships_per_s`] |
//! | §1.7 eq. 9, 10 closed forms | [`model::traffic::capacity::eq9_ships_per_s`], [`model::traffic::capacity::eq10_ships_per_h`] |
//! | §1.8 eq. 11 speed correction | [`model::traffic::capacity::eq11_log10_correction`] |
//! | §1.9 Appendix III strip packing | [`model::traffic::strip::strip_packing`] |
//! | §1.10 Appendix IV lanes | [`model::traffic::lanes::lane_packing`] |
//! | §1.11 eq. 12–15 minimum headway | [`model::traffic::headway`] |
//! | §2.2 K–T models | [`model::manoeuvring::nomoto::FirstOrder`], [`model::manoeuvring::nomoto::SecondOrder`] |
//! | §2.3 Norrbin's P | [`model::manoeuvring::nomoto::norrbin_p`] |
//! | §2.4 rudder-area rules | [`model::manoeuvring::rudder`] |
//! | §2.5 steering speed | [`model::manoeuvring::steering`] |
//! | §3.1 wind loads | [`model::wind::loads`] |
//! | §3.2 Isherwood | [`model::wind::isherwood`] |
//! | §3.3 Ueda | [`model::wind::ueda`] |
//! | §3.4 technical standard | [`model::wind::standard`] |
//!
//! ## Example
//! ```
//! use fairway::model::traffic::theory::{CapacityCase, CapacityTheory};
//! // The Keihin canal: 250 m wide, 25 m ships.
//! let keihin = CapacityTheory::evaluate(&CapacityCase::new(25.0, 250.0))?;
//! // Eq. 10: log10 C = log10 250 + 2.13 − 1.59 log10 25 → 202 ships/h.
//! assert!((keihin.eq10.ships_per_h - 201.94).abs() < 0.01);
//! // Two rows fit between the banks: 154 ships/h, 76 % of eq. 10.
//! assert_eq!(keihin.strip.rows, 2);
//! assert!((keihin.strip.ratio_to_eq10 - 0.762).abs() < 1e-3);
//! # Ok::<(), fairway::model::traffic::theory::TheoryError>(())
//! ```
#![deny(missing_docs)]

pub mod blocking;
pub mod columns;
pub mod fleet;
pub mod geometry;
pub mod model;
pub mod observe;
pub mod output;
pub mod report;
pub mod scenario;
pub mod sim;
pub mod study;
pub mod sweep;
