//! Linear analysis of the full vehicle about straight running: state-space linearisation, modes,
//! handling FRFs and frequency-domain ride.

pub mod equivalent_damping;
pub mod frf;
pub mod handling_frf;
pub mod linearise;
pub mod modes;
pub mod quadrature;
pub mod ride_spectrum;
