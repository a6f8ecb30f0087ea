//! Linear analysis of the full vehicle about straight running: state-space linearisation, modes,
//! handling FRFs and frequency-domain ride; closed-form half-car and quarter-car references.

pub mod equivalent_damping;
pub mod frf;
pub mod half_car;
pub mod handling_frf;
pub mod linearise;
pub mod modal;
pub mod modes;
pub mod quadrature;
pub mod quarter_car;
pub mod ride_nodes;
pub mod ride_spectrum;

#[cfg(test)]
mod acceptance_tests;
