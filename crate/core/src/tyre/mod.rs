//! Tyre models: Pacejka Magic Formula from `.tir` property files, and a linear tyre.
//!
//! Sign conventions (both models; ISO 8855 / TYDEX W-axes of the tyre, as MF-Tyre files use):
//! x along the wheel heading in the road plane, y left, z up; forces act on the tyre.
//! - κ = −(Vx − Ω·Re)/|Vx|: driving → κ > 0 → Fx > 0.
//! - α = atan(Vsy/|Vx|), Vsy the contact point's lateral velocity in tyre axes. A wheel pointing
//!   to the LEFT of its path has α < 0 and Fy > 0; Fy ≈ −C_α·α for small α.
//! - γ (inclination) > 0 when the top of the wheel leans to the right (−y); camber thrust pushes
//!   towards the lean, so γ > 0 → Fy < 0. On a car: left wheel γ = −camber, right wheel
//!   γ = +camber (camber < 0 = top inboard).
//! - Mz about +z; the aligning moment turns the wheel towards its path (α > 0 → Mz > 0).
//! - Mx about +x (overturning), My about +y (rolling resistance: negative when rolling forward).
//!
//! [`from_spec`] builds the model named in the vehicle file. Details: docs/tyre.md.

use crate::{OlleyError, Result};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

pub(crate) mod linear;
pub mod magic_formula;
pub(crate) mod spec;
pub mod tangent;
pub(crate) mod tir;

pub use spec::{TyreModel, TyreSpec};

pub use linear::LinearTyre;
pub use magic_formula::MagicFormula;
pub use tangent::TyreTangent;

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
    /// Overturning moment (N·m).
    pub mx: f64,
    /// Rolling-resistance moment (N·m).
    pub my: f64,
}

/// The side of the car a wheel is on (ISO 8855: left = +y).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WheelSide {
    Left,
    Right,
}

/// Anything that turns slip into force.
pub trait TyreForceModel: Send + Sync {
    /// Steady-state forces for the given input (combined slip where the model has it).
    fn forces(&self, input: &TyreInput) -> TyreForces;
    /// Lateral relaxation length (m) at load `fz`; 0 means no lag.
    fn relaxation_length(&self, fz: f64) -> f64;
    /// Cornering stiffness C_α = −∂Fy/∂α at α = 0 (N/rad, positive: Fy ≈ −C_α·α) at load `fz`
    /// and zero camber.
    fn cornering_stiffness(&self, fz: f64) -> f64;
}

/// Tyre property files shipped with Olley, by `builtin:` name.
pub const BUILTIN_TIR: &[(&str, &str)] = &[("mf61_205_55r16", include_str!("../../data/tyres/mf61_205_55r16.tir"))];

/// The text of a `.tir` given as in the vehicle file: `builtin:<name>` or the file's full text.
pub fn resolve_tir(tir: &str) -> Result<&str> {
    match tir.trim().strip_prefix("builtin:") {
        Some(name) => BUILTIN_TIR.iter().find(|(n, _)| *n == name.trim()).map(|(_, t)| *t).ok_or_else(|| {
            let known: Vec<&str> = BUILTIN_TIR.iter().map(|(n, _)| *n).collect();
            OlleyError::validation(
                "tyre.model.tir",
                format!("unknown built-in tyre '{name}' (known: {})", known.join(", ")),
            )
        }),
        None => Ok(tir),
    }
}

/// The Magic Formula tyre of a `tir` string; built-in files are parsed once per process.
pub fn magic_formula(tir: &str) -> Result<MagicFormula> {
    static CACHE: [OnceLock<Result<MagicFormula>>; 1] = [OnceLock::new()];
    let text = resolve_tir(tir)?;
    match BUILTIN_TIR.iter().position(|(_, t)| std::ptr::eq(*t, text)) {
        Some(i) if i < CACHE.len() => CACHE[i].get_or_init(|| MagicFormula::from_tir_text(text)).clone(),
        _ => MagicFormula::from_tir_text(text),
    }
}

/// Builds the tyre force model a vehicle file asks for, for a left wheel (see [`from_spec_on`]).
pub fn from_spec(spec: &TyreSpec) -> Result<Box<dyn TyreForceModel>> {
    from_spec_on(spec, WheelSide::Left)
}

/// Builds the tyre force model a vehicle file asks for, mounted on `side`: a Magic Formula file
/// measured on the other side (TYRESIDE) is mirrored, at the vehicle file's `inflation_pressure`
/// when it gives one (else the file's INFLPRES). The Magic Formula uses its property file's own R0
/// and nominal load in the force equations; the vehicle file's `unloaded_radius`,
/// `vertical_stiffness` and `vertical_damping` are what the vehicle model's vertical tyre uses
/// (they win over the file's UNLOADED_RADIUS and VERTICAL_STIFFNESS).
pub fn from_spec_on(spec: &TyreSpec, side: WheelSide) -> Result<Box<dyn TyreForceModel>> {
    match &spec.model {
        TyreModel::MagicFormula { tir } => {
            let mut mf = magic_formula(tir)?.on_side(side);
            if let Some(p) = spec.inflation_pressure {
                mf = mf.with_pressure(p)?;
            }
            Ok(Box::new(mf))
        }
        TyreModel::Linear { cornering_stiffness, longitudinal_stiffness, camber_stiffness, relaxation_length } => {
            Ok(Box::new(LinearTyre::new(
                *cornering_stiffness,
                *longitudinal_stiffness,
                *camber_stiffness,
                *relaxation_length,
            )?))
        }
    }
}
