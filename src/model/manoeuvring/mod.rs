//! Nomoto and Motora's manoeuvrability applied to ship design
//! (`docs/models.md` §2): the K–T response models, rudder-area rules, the
//! steering-gear rate, turning circles and zig-zags, the safe speed of a
//! braking follower, and the smallest safe headway of a leader–follower
//! pair.
//!
//! # References
//! K. Nomoto and S. Motora, manoeuvrability applied to ship design (see
//! `docs/models.md`, References).

pub mod avoidance;
pub mod manoeuvre;
pub mod nomoto;
pub mod path_following;
pub mod rudder;
pub mod safe_speed;
pub mod steering;
