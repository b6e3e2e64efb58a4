//! The papers' models as pure functions, one folder per paper: Fujii's
//! traffic capacity ([`traffic`], `docs/models.md` §1), Nomoto and Motora's
//! manoeuvring ([`manoeuvring`], §2) and Ueda's and Isherwood's wind forces
//! ([`wind`], §3). [`units`], the Table 2 [`regression`]s, the bow
//! [`frame`], the [`domain`] of every input and Student's t ([`stats`]) are
//! shared by all three.
//!
//! One module per concept, each citing its equation. No state, no I/O.

pub mod domain;
pub mod frame;
pub mod manoeuvring;
pub mod regression;
pub mod stats;
pub mod traffic;
pub mod units;
pub mod wind;
