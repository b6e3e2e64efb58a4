//! Fujii's navigational traffic capacity of a fairway (`docs/models.md` §1):
//! speed and size from length, the rear blocking area, close packing, the
//! basic capacity and its corrections, the strip packing of narrow fairways,
//! lanes, minimum headways, and [`theory`], every yardstick of one case.
//!
//! # References
//! Y. Fujii, "Ship traffic capacity of a fairway" (see `docs/models.md`,
//! References).

pub mod alternation;
pub mod blocking;
pub mod capacity;
pub mod encounters;
pub mod gap_acceptance;
pub mod headway;
pub mod lanes;
pub mod loa;
pub mod packing;
pub mod queue;
pub mod speed;
pub mod strip;
pub mod theory;
