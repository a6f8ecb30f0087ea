//! The full-vehicle model: parameters built from a [`super::VehicleSpec`] and the state layout.
//!
//! Degrees of freedom (17 + 4 tyre lag states, 28 first-order states): the sprung body's six
//! (position of its CG in earth axes, ZYX Euler angles roll φ, pitch θ, yaw ψ; velocity and angular
//! velocity in body axes), four wheel travels along their kinematic paths (bump +), four wheel
//! spins and four lagged tyre slip angles (first-order relaxation). The body reference point is
//! the sprung CG; body axes are parallel to the vehicle-file axes at design. Each unsprung corner
//! is a point mass on its wheel-centre path ρ(z) (from [`CornerKinematics`]) plus a spin inertia.

use super::spec::{AntiRollBar, PiecewiseDamper, Stop};
use super::steering::RackCompliance;
use crate::suspension::{AxleCompliance, CornerKinematics};
use crate::tyre::TyreForceModel;
use nalgebra::{Matrix3, Vector3};

/// Number of first-order states.
pub const NX: usize = 28;
/// A state vector.
pub type State = [f64; NX];

/// Offsets into the state vector.
pub mod ix {
    /// CG position in earth axes X, Y, Z (m).
    pub const POS: usize = 0;
    /// Euler angles roll, pitch, yaw (rad).
    pub const EUL: usize = 3;
    /// CG velocity in body axes u, v, w (m/s).
    pub const VEL: usize = 6;
    /// Angular velocity in body axes p, q, r (rad/s).
    pub const OMEGA: usize = 9;
    /// Wheel travel per corner (m, bump +), FL FR RL RR.
    pub const TRAVEL: usize = 12;
    /// Wheel travel rate per corner (m/s).
    pub const TRAVEL_RATE: usize = 16;
    /// Wheel spin rate per corner (rad/s).
    pub const SPIN: usize = 20;
    /// Lagged slip angle per corner (rad, positive = wheel points left of its velocity).
    pub const SLIP: usize = 24;
}

/// Corner order everywhere: front left, front right, rear left, rear right.
pub const CORNER_NAMES: [&str; 4] = ["fl", "fr", "rl", "rr"];

/// How the dampers act: the piecewise law of the spec, or linear coefficients per corner (N·s/m
/// along the damper) for linear analysis and statistical linearisation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DamperLaw {
    Piecewise,
    Linear([f64; 4]),
}

/// Signs that map Olley's physical slip conventions onto a tyre model's inputs (probed once from
/// the model itself, so any sign convention of the tyre code is honoured).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TyreSigns {
    /// Multiplies the physical slip angle (positive = wheel points left of its velocity).
    pub alpha: f64,
    /// Multiplies the physical lean (positive = wheel top towards +y).
    pub gamma: f64,
    /// Multiplies the model's aligning moment so that it is negative (turning the wheel right,
    /// towards its velocity) for a positive physical slip angle.
    pub mz: f64,
}

/// One corner: its kinematics, tyre and force elements.
pub struct Corner {
    pub kin: Box<dyn CornerKinematics>,
    /// True for a right corner evaluated by mirroring a left-side kinematics (y → −y, rack → −rack).
    pub mirrored: bool,
    pub compliance: AxleCompliance,
    pub tyre: Box<dyn TyreForceModel>,
    pub signs: TyreSigns,
    pub mass: f64,
    pub spin_inertia: f64,
    pub spring_rate: f64,
    /// Free length (m), solved from static equilibrium so the car sits at design height.
    pub spring_free_length: f64,
    pub spring_design_length: f64,
    pub bump_stop: Stop,
    pub rebound_stop: Stop,
    pub damper: PiecewiseDamper,
    pub tyre_kz: f64,
    pub tyre_cz: f64,
    pub unloaded_radius: f64,
    /// Static tyre deflection (m) at design under the static corner load.
    pub static_deflection: f64,
    /// Static vertical tyre load (N).
    pub static_load: f64,
    /// Wheel-centre height above ground at design (m): the design loaded radius.
    pub design_wheel_centre_z: f64,
    /// Design wheel centre in vehicle-file coordinates (m).
    pub design_wheel_centre: Vector3<f64>,
    pub driven: bool,
    /// Body-frame offset: spec coordinates minus the sprung CG.
    pub origin: Vector3<f64>,
}

/// The assembled full vehicle.
pub struct Vehicle {
    pub corners: [Corner; 4],
    pub body_mass: f64,
    /// Sprung inertia about its CG (kg·m², body axes).
    pub inertia: Matrix3<f64>,
    /// Sprung CG in vehicle-file coordinates (m).
    pub cg: Vector3<f64>,
    pub total_mass: f64,
    /// Whole-vehicle CG relative to the sprung CG at design (m).
    pub total_cg: Vector3<f64>,
    /// Driver's seat point relative to the sprung CG (m).
    pub seat: Vector3<f64>,
    /// Front, rear.
    pub arb: [AntiRollBar; 2],
    pub rack_gain: f64,
    pub rack_limit: f64,
    /// Steering-system compliance; `None`: a rigid column.
    pub steering_compliance: Option<RackCompliance>,
    pub speed_gain: f64,
    /// Tyre horizontal forces on/off (off for free-vibration energy checks at standstill).
    pub ground_forces: bool,
    pub damper_law: DamperLaw,
    pub g: f64,
    pub wheelbase: f64,
    pub tracks: (f64, f64),
    /// Overall body width (m): sizes the ISO 3888-1 course.
    pub body_width: f64,
}

/// Standard gravity (m/s²).
pub const G: f64 = 9.80665;
/// Speed below which slip quantities are computed with this floor on |vx| (m/s).
pub const SLIP_SPEED_FLOOR: f64 = 1.0;
/// Floor on the tyre relaxation length (m): keeps the compliance-steer loop causal when a tyre
/// model has no lag (the lag time is then below a millisecond at road speeds).
pub const RELAXATION_FLOOR: f64 = 0.005;

impl Corner {
    /// Design wheel centre relative to the sprung CG (m).
    pub fn design_position(&self) -> Vector3<f64> {
        self.design_wheel_centre - self.origin
    }
}

impl Vehicle {
    /// Design state at rest (or rolling at `speed` m/s straight ahead): every travel zero.
    pub fn design_state(&self, speed: f64) -> State {
        let mut x = [0.0; NX];
        x[ix::POS + 2] = self.cg.z;
        x[ix::VEL] = speed;
        for (i, c) in self.corners.iter().enumerate() {
            x[ix::SPIN + i] = speed / (c.unloaded_radius - c.static_deflection);
        }
        x
    }

    /// Wheelbase between the front and rear contact patches at design (m): the length of the
    /// steady-turn kinematics L/R (differs from the wheel-centre wheelbase by the trails).
    pub fn contact_wheelbase(&self) -> crate::Result<f64> {
        let x = |i: usize| super::corner::geometry(&self.corners[i], 0.0, 0.0).map(|g| g.p.x);
        Ok(0.5 * (x(0)? + x(1)?) - 0.5 * (x(2)? + x(3)?))
    }

    /// Overall steering ratio at straight ahead: steering-wheel angle per mean front road-wheel
    /// angle (−), from the kinematics by central difference.
    pub fn steering_ratio(&self) -> crate::Result<f64> {
        let h = 1e-3;
        let mut d = 0.0;
        for i in 0..2 {
            let p = super::corner::geometry(&self.corners[i], 0.0, -self.rack_gain * h)?;
            let m = super::corner::geometry(&self.corners[i], 0.0, self.rack_gain * h)?;
            d += 0.5 * (p.steer - m.steer) / (2.0 * h);
        }
        if !(d.abs() > 1e-9) {
            return Err(crate::OlleyError::invalid_design("steering wheel does not steer the front wheels"));
        }
        Ok(1.0 / d)
    }
}
