//! The vehicle: its file format ([`spec`]), the embedded default car ([`default`]), and (issue 5)
//! the full-vehicle model built from it.

pub mod default;
pub mod spec;

pub use spec::*;
