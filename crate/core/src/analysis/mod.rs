//! Linear analysis of the full vehicle about straight running: state-space linearisation, modes,
//! handling FRFs, frequency-domain ride and the steering column's compliance steer; closed-form
//! half-car and quarter-car references.

pub mod column_compliance;
pub mod equivalent_damping;
pub mod frf;
pub(crate) mod half_car;
pub mod handling_frf;
pub mod linearise;
pub(crate) mod modal;
pub mod modes;
pub(crate) mod quadrature;
pub mod quarter_car;
pub(crate) mod ride_nodes;
pub mod ride_spectrum;

#[cfg(test)]
mod acceptance_tests;
#[cfg(test)]
mod linearise_tests;

/// Test fixture: the default car linearised about straight running at 80 km/h, and its dampers'
/// small-amplitude equivalent coefficients (the A(c) the linear evaluation uses is `lin.a(&c)`).
#[cfg(test)]
fn default_car_at_80_kmh() -> (linearise::LinearModel, [f64; 4]) {
    let mut veh = crate::vehicle::Vehicle::for_straight_running(&crate::vehicle::default::default_vehicle()).unwrap();
    let lin = linearise::linearise(&mut veh, 80.0 / 3.6).unwrap();
    let c = std::array::from_fn(|i| equivalent_damping::equivalent_coefficient(&veh.corners[i].damper, 0.0));
    (lin, c)
}
