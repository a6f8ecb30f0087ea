//! Suspension kinematics and compliance from hardpoints: McPherson strut front, trailing arm rear.

pub mod characteristics;

pub use characteristics::{Axle, AxleCompliance, CornerKinematics, CornerState, Side};
