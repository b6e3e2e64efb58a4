//! Wind-force coefficients (`docs/models.md` §3, Ueda et al. after Isherwood).
//!
//! # Sign convention
//! Ship frame: `x` forward, `y` to starboard, yaw positive bow to starboard.
//! `θ` is the relative wind direction off the bow, 0° head wind, 90° wind
//! from starboard, 180° from astern; `−θ` is the same wind from port. The
//! tabulated coefficients are for `0 ≤ θ ≤ 180°` and follow the paper:
//! `C_X > 0` for head winds (a force aft, `R_X = −½ρU²A_T C_X` along `x`),
//! `C_Y > 0` pushes the ship to leeward (away from the wind side), `C_N` is
//! the yaw moment about midship. For a wind from port, `C_X(−θ) = C_X(θ)`,
//! `C_Y(−θ) = −C_Y(θ)`, `C_N(−θ) = −C_N(θ)` by symmetry.
//!
//! # References
//! S. Ueda et al., Technical Note PHRI No. 760 (1993), eq. 1–3, 20–26 and
//! 4–18, Tables 3–6 and 11–16; R. M. Isherwood, RINA 1972 (`docs/models.md`
//! §3, References).
//!
//! This module holds the ship types, the choice of method and the loads;
//! one module per method: [`isherwood`] (the regression with its SE term),
//! [`ueda`] (the Fourier sets), [`standard`] (the technical standard);
//! [`tables`] holds their coefficient tables and [`drift`] the steady drift
//! a crosswind causes and the wider path the hull then sweeps.

pub mod drift;
pub mod isherwood;
mod loads;
pub mod standard;
pub mod tables;
pub mod ueda;

pub use isherwood::{SeTerm, isherwood};
use loads::fold;
pub use loads::{
    AIR_DENSITY_KG_M3, Coefficients, Method, ShipParameters, ShipType, coefficients, loads,
};
pub use standard::{StandardClass, standard, standard_cw, standard_phi_deg};
pub use ueda::{UedaSet, ueda};
