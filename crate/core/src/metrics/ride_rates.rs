//! Ride rates and the two-DOF half-car pitch/bounce model (paper section 2, eqs. 2–3 with the
//! square root placed correctly): ω² = (a + c)/2 ± √((a − c)²/4 + b²/K²),
//! a = (K_f + K_r)/m_s, b = (K_r·l_r − K_f·l_f)/m_s, c = (K_f·l_f² + K_r·l_r²)/I_y, K² = I_y/m_s.
//! Ride rate per axle = 2 × (wheel rate k·MR² in series with the tyre rate). The bounce mode is
//! the one whose node lies outside the wheelbase, the pitch mode the one whose node lies inside.

use crate::vehicle::corner::geometry;
use crate::vehicle::Vehicle;
use crate::Result;

/// Half-car results.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfCar {
    /// Ride rates front and rear axle (N/m).
    pub ride_rate: (f64, f64),
    pub dynamic_index: f64,
    pub bounce_hz: f64,
    pub pitch_hz: f64,
}

/// Ride rate (N/m) of one corner: wheel rate k·(dL/dz)² in series with the tyre.
fn corner_ride_rate(veh: &Vehicle, i: usize) -> Result<f64> {
    let c = &veh.corners[i];
    let g = geometry(c, 0.0, 0.0)?;
    let kw = c.spring_rate * g.spring_ratio * g.spring_ratio;
    Ok(kw * c.tyre_kz / (kw + c.tyre_kz))
}

/// The half-car model of `veh` (sprung mass and pitch inertia, axle positions from the sprung CG).
pub fn half_car(veh: &Vehicle) -> Result<HalfCar> {
    let kf = corner_ride_rate(veh, 0)? + corner_ride_rate(veh, 1)?;
    let kr = corner_ride_rate(veh, 2)? + corner_ride_rate(veh, 3)?;
    let lf = veh.corners[0].design_position().x;
    let lr = -veh.corners[2].design_position().x;
    let ms = veh.body_mass;
    let iy = veh.inertia[(1, 1)];
    let k2 = iy / ms;
    let a = (kf + kr) / ms;
    let b = (kr * lr - kf * lf) / ms;
    let c = (kf * lf * lf + kr * lr * lr) / iy;
    let root = ((a - c) * (a - c) / 4.0 + b * b / k2).sqrt();
    let w2 = [(a + c) / 2.0 + root, (a + c) / 2.0 - root];
    let hz = |w: f64| w.max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
    // Node d ahead of the CG: displacement z − d·θ = 0 with θ/z = (a − ω²)·m_s/e, e = −b·m_s.
    let node_inside = |w: f64| {
        let e = -b * ms;
        let den = (a - w) * ms;
        if e.abs() < 1e-12 * (kf + kr) * (lf + lr) {
            return w != a; // uncoupled: the heave mode (ω² = a) is bounce
        }
        if den == 0.0 {
            return true;
        }
        let d = e / den;
        d < lf && d > -lr
    };
    let (bounce, pitch) = if node_inside(w2[0]) && !node_inside(w2[1]) {
        (w2[1], w2[0])
    } else if node_inside(w2[1]) && !node_inside(w2[0]) {
        (w2[0], w2[1])
    } else {
        (w2[1], w2[0])
    };
    Ok(HalfCar { ride_rate: (kf, kr), dynamic_index: k2 / (lf * lr), bounce_hz: hz(bounce), pitch_hz: hz(pitch) })
}
