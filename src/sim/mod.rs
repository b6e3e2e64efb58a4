//! The simulation: the saturated-flow [`engine`], the [`measure`]ments it
//! takes as it steps, and a whole [`run`] with its summary beside the
//! theory, and the [`replay`]'s samples.

pub mod engine;
pub mod measure;
pub mod replay;
pub mod run;
