//! One corner's geometry in body axes at a wheel travel and rack travel: the kinematics of the
//! left-side solver, mirrored for a right corner, shifted to the sprung-CG origin, with the
//! second derivative of the wheel-centre path the equations of motion need
//! ([`crate::suspension::CornerKinematics::state_with_curvature`]).

use super::model::Corner;
use crate::suspension::CornerState;
use crate::Result;
use nalgebra::Vector3;

/// What the equations of motion read from one corner.
#[derive(Clone, Copy, Debug, Default)]
pub struct CornerGeometry {
    /// Wheel centre relative to the sprung CG (m) and d/dz, d²/dz².
    pub wc: Vector3<f64>,
    pub dwc: Vector3<f64>,
    pub ddwc: Vector3<f64>,
    /// Tyre force point relative to the sprung CG (m): contact-patch x, y; wheel-centre z minus
    /// the design loaded radius. And d/dz (x, y parts carry anti-dive and roll-centre jacking).
    pub p: Vector3<f64>,
    pub dp: Vector3<f64>,
    /// Road-wheel steer about body z (rad, + left).
    pub steer: f64,
    /// Wheel lean relative to the body (rad, + top towards +y).
    pub lean: f64,
    pub spring_length: f64,
    pub spring_ratio: f64,
    pub damper_ratio: f64,
    pub arb_displacement: f64,
    pub arb_ratio: f64,
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

fn mirror(v: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v.x, -v.y, v.z)
}

/// The state of a corner's kinematics at travel `z` and body rack travel `rack` (m, + towards +y).
/// Kinematics take the contract's rack travel s (towards −y, see
/// [`crate::suspension::characteristics`]): s = −rack for a left corner; the mirror image of the
/// rack seen by a mirrored right corner moves the other way, so s = +rack there.
fn state(c: &Corner, z: f64, rack: f64) -> Result<(CornerState, [f64; 3])> {
    c.kin.state_with_curvature(z, if c.mirrored { rack } else { -rack })
}

/// The geometry of corner `c` at wheel travel `z` (m) and rack travel `rack` (m, body +y).
pub fn geometry(c: &Corner, z: f64, rack: f64) -> Result<CornerGeometry> {
    let (s, curvature) = state(c, z, rack)?;
    let ddwc = v3(curvature);
    let mut wc = v3(s.wheel_centre);
    let mut dwc = v3(s.d_wheel_centre);
    let mut dd = ddwc;
    let mut p = Vector3::new(s.contact_patch[0], s.contact_patch[1], s.wheel_centre[2] - c.design_wheel_centre_z);
    let mut dp = Vector3::new(s.d_contact_patch[0], s.d_contact_patch[1], s.d_wheel_centre[2]);
    let (steer, lean) = if c.mirrored {
        wc = mirror(wc);
        dwc = mirror(dwc);
        dd = mirror(dd);
        p = mirror(p);
        dp = mirror(dp);
        (-s.steer, -s.camber)
    } else {
        (s.steer, s.camber)
    };
    Ok(CornerGeometry {
        wc: wc - c.origin,
        dwc,
        ddwc: dd,
        p: p - c.origin,
        dp,
        steer,
        lean,
        spring_length: s.spring_length,
        spring_ratio: s.spring_ratio,
        damper_ratio: s.damper_ratio,
        arb_displacement: s.arb_displacement,
        arb_ratio: s.arb_ratio,
    })
}
