//! The blocking rule (`docs/simulator.md` §2): no ship's bow may lie inside
//! another ship's rear blocking area.
//!
//! [`rule`] is the exact analytic test used in the hot loop (aligned half
//! ellipses on a straight fairway); [`shapes`] builds the same areas, and the
//! hulls, as `parry2d` shapes, against which the analytic test is checked.
//! The size of each area comes from [`crate::model::traffic::blocking`] (eq. 5, 6).

pub mod rule;
pub mod shapes;
