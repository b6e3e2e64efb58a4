//! Studies built on the models, outside the traffic simulation: the
//! designer's rudder and manoeuvre reports ([`design`]), the safe-headway
//! Monte Carlo ([`headway`]) and wind-coefficient tables ([`wind`]).

pub mod design;
pub mod headway;
pub mod wind;
