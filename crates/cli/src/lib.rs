//! The library behind the `kick` command line: its readers (request flags, parameter files,
//! joint states), its commands and its outputs, so that tests and fuzzers can drive exactly the
//! code the binary runs.
//!
//! Every quantity is in SI units in the support-foot frame (origin on the ground below the support
//! ankle, x forward, y left, z up); angles on the command line are in degrees.

pub mod coverage;
pub mod model;
pub mod output;
pub mod plan;
pub mod plot;
pub mod refusal;
pub mod schema;
pub mod simulate;
mod simulate_text;
pub mod study;
pub mod study_svg;
mod study_text;
pub mod zmp;
