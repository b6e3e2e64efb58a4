//! The shape of a waterway (`docs/simulator.md` §7): the centreline with its
//! bends, the width along it, the banks as `parry2d` polylines, and the
//! extra width a hull sweeps in a bend. Pure geometry in a local metric
//! frame (x east, y north); a layer above the model, below the blocking
//! rule.

pub mod banks;
pub mod bend;
pub mod centreline;
pub mod lonlat;
pub mod waterway;
pub mod width;
