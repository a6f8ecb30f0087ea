//! Tyre models: Pacejka Magic Formula from `.tir` property files, and a linear tyre.
//!
//! Sign conventions follow ISO 8855 / the MF-Tyre manual in the tyre's own axes: slip angle α
//! positive when the wheel points left of its velocity gives negative Fy … see each model's docs.

use serde::{Deserialize, Serialize};

/// What a tyre model needs at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TyreInput {
    /// Vertical load (N, ≥ 0; 0 means lifted off).
    pub fz: f64,
    /// Longitudinal slip ratio κ (−).
    pub kappa: f64,
    /// Slip angle α (rad).
    pub alpha: f64,
    /// Inclination (camber) angle γ relative to the road (rad).
    pub gamma: f64,
    /// Forward speed of the wheel centre (m/s).
    pub vx: f64,
}

/// Steady-state tyre forces and moments in the tyre's contact-patch axes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TyreForces {
    pub fx: f64,
    pub fy: f64,
    /// Aligning moment (N·m).
    pub mz: f64,
}

/// Anything that turns slip into force.
pub trait TyreForceModel: Send + Sync {
    /// Steady-state forces for the given input (combined slip where the model has it).
    fn forces(&self, input: &TyreInput) -> TyreForces;
    /// Lateral relaxation length (m) at load `fz`; 0 means no lag.
    fn relaxation_length(&self, fz: f64) -> f64;
    /// Cornering stiffness dFy/dα at α = 0 (N/rad) at load `fz` and zero camber.
    fn cornering_stiffness(&self, fz: f64) -> f64;
}
