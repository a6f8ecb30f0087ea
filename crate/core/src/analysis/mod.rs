//! Linear analysis of the full vehicle about straight running: state-space linearisation, modes,
//! handling FRFs and frequency-domain ride (issue: full-vehicle model).

pub mod half_car;
pub mod quarter_car;
