//! The vehicle: its file format (`spec`), the embedded default car ([`default`]), and the
//! nonlinear full-vehicle model built from it ([`model`], [`equations`], `equilibrium`,
//! `integrate`).

pub(crate) mod corner;
pub mod default;
pub(crate) mod energy;
pub mod equations;
pub(crate) mod equilibrium;
pub(crate) mod expansion;
pub(crate) mod ideal;
pub(crate) mod integrate;
pub mod model;
pub(crate) mod observe;
pub(crate) mod parts;
pub(crate) mod spd;
pub(crate) mod spec;
pub(crate) mod steering;
pub(crate) mod stops;
pub mod validate;
pub(crate) mod wheel_hop;

pub use equations::{Frame, Inputs};
pub use model::{State, Vehicle, NX};
pub use parts::Parts;
pub use spec::*;
