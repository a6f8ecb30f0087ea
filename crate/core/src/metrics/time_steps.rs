//! The integration step of each time-mode manoeuvre, chosen from the car's fastest motions.
//!
//! Classical RK4 resolves a motion with eigenvalue λ accurately only while |λ|·h is well inside
//! its stability region (which reaches −2.785 on the real axis). The fastest motions of the
//! model are not the wheel hop (|λ| ≈ 80 1/s on the default car) but the overdamped tyre /
//! driveline modes of the wheel spins on their longitudinal slip stiffness (|λ| ≈ 390 1/s at
//! 80 km/h; about C_κ·R²/(I_w·u), so they are faster at lower speed). They are read from the
//! straight-running linearisation at each manoeuvre's speed with every damper at its steepest
//! slope, and each step is a fixed multiple of 1/|λ|max:
//!
//! * the handling manoeuvres (pulse steer, lane change) have low-frequency inputs; their
//!   metrics stay within 0.2 % of a 0.1 ms run up to |λ|·h ≈ 1.9 and drift by 0.3–1.8 % at 2.3
//!   (docs/vehicle.md, time integration): h = [`HANDLING_RATE_STEP`]/|λ|max;
//! * the road run drives those modes with the road's whole band, and the longitudinal seat
//!   acceleration follows them: it stays within 0.12 % at |λ|·h ≈ 1.55 and is 12–17 % off at
//!   1.93, so h = [`RIDE_RATE_STEP`]/|λ|max. The road's band itself (up to n₂·v = 79 Hz at
//!   100 km/h) is no tighter bound: at 100 km/h a 5 ms step (2π·n₂·v·h = 2.5, |λ|·h = 1.55)
//!   keeps every ride metric within 0.3 %.
//!
//! `EvalOptions::time_step` bounds every step from above (5 ms by default, the most it accepts).
//! No step falls below [`MIN_STEP`]: a car whose fastest motion would need less (a very light
//! unsprung mass) meets the wheel-hop guard there ([`Vehicle::check_time_step`]) and gets its
//! invalid-design reason, at bounded cost. Every step depends only on the car and the options,
//! never on timing, and is rounded down to a whole number of [`STEP_QUANTUM`]: the results are
//! the same on every platform and thread count.

use super::evaluate::EvalOptions;
use super::time_metrics::DLC_SPEED;
use crate::analysis::linearise::linearise;
use crate::vehicle::wheel_hop::steepest_damper_slope;
use crate::vehicle::Vehicle;
use crate::{OlleyError, Result};

/// |λ|max·h of the handling manoeuvres.
pub const HANDLING_RATE_STEP: f64 = 1.9;
/// |λ|max·h of the road run.
pub const RIDE_RATE_STEP: f64 = 1.6;
/// Largest accepted `EvalOptions::time_step` (s), also its default.
pub const MAX_STEP: f64 = 5e-3;
/// Smallest step a fast motion can ask for (s).
pub const MIN_STEP: f64 = 5e-4;
/// Every step chosen from the eigenvalues is a whole number of these (s).
pub const STEP_QUANTUM: f64 = 1e-5;

/// The integration step of each integrated manoeuvre (s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeSteps {
    /// ISO 7401 pulse steer.
    pub pulse: f64,
    /// ISO 3888-1 double lane change.
    pub lane_change: f64,
    /// Road run (ride).
    pub ride: f64,
}

impl TimeSteps {
    /// The same step `dt` for every manoeuvre.
    pub fn uniform(dt: f64) -> Self {
        TimeSteps { pulse: dt, lane_change: dt, ride: dt }
    }

    /// The steps the time mode takes for `veh` under `opts`.
    pub fn for_vehicle(veh: &mut Vehicle, opts: &EvalOptions) -> Result<Self> {
        let max = opts.time_step;
        if !(max > 0.0 && max <= MAX_STEP) {
            return Err(OlleyError::validation(
                "time_step",
                format!("time step must be in (0, {} ms], got {max} s", MAX_STEP * 1e3),
            ));
        }
        let run = fastest_rate(veh, opts.speed)?;
        let dlc = if opts.double_lane_change { fastest_rate(veh, DLC_SPEED)? } else { run };
        // Whole multiples of STEP_QUANTUM: a last-bit difference in an eigenvalue between
        // platforms cannot change a step (it would only at an exact multiple).
        let step = |limit: f64| max.min(((limit / STEP_QUANTUM).floor() * STEP_QUANTUM).max(MIN_STEP));
        Ok(TimeSteps {
            pulse: step(HANDLING_RATE_STEP / run),
            lane_change: step(HANDLING_RATE_STEP / dlc),
            ride: step(RIDE_RATE_STEP / run),
        })
    }
}

/// The largest eigenvalue magnitude (1/s) of the straight-running linearisation at `speed`
/// (m/s), every damper at its steepest slope.
pub fn fastest_rate(veh: &mut Vehicle, speed: f64) -> Result<f64> {
    let lin = linearise(veh, speed)?;
    let c: [f64; 4] = std::array::from_fn(|i| steepest_damper_slope(veh, i));
    let rate = lin.a(&c).complex_eigenvalues().iter().map(|&l| crate::math::cabs(l)).fold(0.0, f64::max);
    if !(rate.is_finite() && rate > 0.0) {
        return Err(OlleyError::invalid_design(format!("straight running at {speed} m/s has no finite motion")));
    }
    Ok(rate)
}
