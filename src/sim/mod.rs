//! The simulation: the saturated-flow [`engine`], the [`measure`]ments it
//! takes as it steps, and a whole [`run`] with its summary beside the
//! theory.

pub mod engine;
pub mod measure;
pub mod run;
