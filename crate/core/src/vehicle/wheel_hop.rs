//! The fastest motion of the model, the wheel hop, against the integration time step.
//!
//! Each unsprung mass m on its tyre (vertical rate k_t, damping c_t) and its suspension (spring
//! rate k_s, damper slope c_d, at the wheel through the motion ratios r_s, r_d) is, against the
//! much heavier body, the oscillator m·s² + c·s + k = 0 with k = k_t + k_s·r_s² and
//! c = c_t + c_d·r_d² (the steepest slope of the piecewise damper). The classical RK4 step h is
//! stable only while every eigenvalue λ satisfies λ·h inside its stability region, which contains
//! the left half-disc of radius 2.6 (its boundary meets the real axis at −2.785 and the imaginary
//! axis at ±2√2; Hairer & Wanner, *Solving Ordinary Differential Equations II*, 2nd ed., 1996,
//! sec. IV.2, fig. 2.1). Beyond it the integration blows up, and a blow-up would only surface
//! as some unrelated symptom (a wheel travel outside the kinematic tables), so it is refused
//! up front with the mass that would integrate.
//!
//! Both roots have |λ| ≤ r exactly when m ≥ max(k, c·r − k)/r²: for complex roots |λ|² = k/m,
//! for real roots the polynomial is non-negative at −r with its vertex −c/(2m) to the right of −r.

use super::corner::geometry;
use super::model::{DamperLaw, Vehicle};
use crate::{OlleyError, Result};

/// Largest accepted |λ|·h of the wheel hop: inside the RK4 region's half-disc of radius 2.6.
pub const WHEEL_HOP_STEP_LIMIT: f64 = 2.5;

/// The steepest slope (N·s/m along the damper) of one corner's damper law.
pub fn steepest_damper_slope(veh: &Vehicle, corner: usize) -> f64 {
    let d = &veh.corners[corner].damper;
    match veh.damper_law {
        DamperLaw::Piecewise => d.c1.max(d.c2).max(d.c3).max(d.c4),
        DamperLaw::Linear(l) => l[corner],
    }
}

/// The wheel-hop oscillator of one corner at design: (mass kg, rate N/m, damping N·s/m).
pub fn oscillator(veh: &Vehicle, corner: usize) -> Result<(f64, f64, f64)> {
    let c = &veh.corners[corner];
    let g = geometry(c, 0.0, 0.0)?;
    let slope = steepest_damper_slope(veh, corner);
    let k = c.tyre_kz + c.spring_rate * g.spring_ratio * g.spring_ratio;
    let d = c.tyre_cz + slope * g.damper_ratio * g.damper_ratio;
    Ok((c.mass, k, d))
}

/// Largest eigenvalue magnitude (1/s) of m·s² + c·s + k.
pub fn fastest_rate(m: f64, k: f64, c: f64) -> f64 {
    let disc = c * c - 4.0 * m * k;
    if disc < 0.0 {
        (k / m).sqrt()
    } else {
        (c + disc.sqrt()) / (2.0 * m)
    }
}

/// Smallest mass (kg) whose oscillator with rate `k` and damping `c` has every |λ| ≤ `r`.
pub fn lightest_mass(k: f64, c: f64, r: f64) -> f64 {
    k.max(c * r - k) / (r * r)
}

impl Vehicle {
    /// Refuses a time step `dt` (s) that the wheel hop of some corner would blow up at; the
    /// reason names the axle's `wheel.unsprung_mass` and the lightest mass that integrates.
    pub fn check_time_step(&self, dt: f64) -> Result<()> {
        let r = WHEEL_HOP_STEP_LIMIT / dt;
        for (i, axle) in [(0, "front"), (2, "rear")] {
            for corner in [i, i + 1] {
                let (m, k, c) = oscillator(self, corner)?;
                let rate = fastest_rate(m, k, c);
                if !(rate <= r) {
                    return Err(OlleyError::invalid_design(format!(
                        "{axle}.wheel.unsprung_mass: {m} kg is too light for the {:.3} ms time step: its wheel hop \
                         on {k:.0} N/m and {c:.0} N·s/m at the wheel moves at {rate:.0} 1/s, and the RK4 \
                         integration is stable up to {r:.0} 1/s; use at least {:.2} kg, softer damping or a \
                         shorter time step",
                        dt * 1e3,
                        lightest_mass(k, c, r),
                    )));
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::default::default_vehicle;
    use crate::vehicle::model::ix;
    use crate::vehicle::Inputs;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// Eigenvalues of m·s² + c·s + k by the quadratic formula in complex arithmetic.
    fn roots(m: f64, k: f64, c: f64) -> [f64; 2] {
        let disc = c * c - 4.0 * m * k;
        if disc < 0.0 {
            let re = -c / (2.0 * m);
            let im = (-disc).sqrt() / (2.0 * m);
            [re.hypot(im); 2]
        } else {
            [((-c - disc.sqrt()) / (2.0 * m)).abs(), ((-c + disc.sqrt()) / (2.0 * m)).abs()]
        }
    }

    #[test]
    fn the_lightest_mass_puts_the_fastest_root_on_the_limit() {
        for (k, c) in [(2.2e5, 100.0), (2.2e5, 4000.0), (3e5, 1.0e4), (1e5, 0.0)] {
            let r = 1250.0;
            let m = lightest_mass(k, c, r);
            let fast = roots(m, k, c).into_iter().fold(0.0, f64::max);
            assert!((fast - r).abs() <= 1e-9 * r, "k {k} c {c}: {fast} at the limit mass {m}");
            assert!(roots(1.01 * m, k, c).into_iter().all(|x| x < r));
            assert!(roots(0.99 * m, k, c).into_iter().any(|x| x > r));
            assert!((fastest_rate(m, k, c) - fast).abs() <= 1e-9 * r);
        }
    }

    /// The worst wheel-travel rate (m/s) over 1 s of RK4 steps of `dt` after a 0.1 m/s kick of
    /// the front-left wheel, linear dampers; infinity when the integration fails.
    fn kicked(mass: f64, damping: f64, dt: f64) -> f64 {
        let mut spec = default_vehicle();
        spec.front.wheel.unsprung_mass = mass;
        let mut veh = Vehicle::from_spec(&spec).unwrap();
        veh.damper_law = DamperLaw::Linear([damping; 4]);
        let mut x = veh.static_equilibrium_from(&veh.design_state(0.0)).unwrap();
        x[ix::TRAVEL_RATE] += 0.1;
        let inputs = Inputs::default();
        let mut worst: f64 = 0.0;
        for k in 0..(1.0 / dt) as usize {
            match veh.rk4_step(k as f64 * dt, &x, dt, &mut |_, _| inputs) {
                Ok((next, _)) => x = next,
                Err(_) => return f64::INFINITY,
            }
            worst = worst.max(x[ix::TRAVEL_RATE].abs());
        }
        worst
    }

    /// The limit is the integrator's own. The fast root of an overdamped wheel is nearly c/m, so
    /// below 2.5/2.785 = 0.898 of the lightest accepted mass λ·h leaves RK4's real interval
    /// [−2.785, 0] and a kicked wheel blows up; a quarter above it, the kick dies out.
    #[test]
    fn the_limit_separates_integrating_from_blowing_up() {
        let dt = 2e-3;
        let mut veh = Vehicle::from_spec(&default_vehicle()).unwrap();
        veh.damper_law = DamperLaw::Linear([3000.0; 4]);
        let (_, k, c) = oscillator(&veh, 0).unwrap();
        let m = lightest_mass(k, c, WHEEL_HOP_STEP_LIMIT / dt);
        let stable = kicked(1.25 * m, 3000.0, dt);
        assert!(stable <= 0.2, "{} kg: travel rate grew to {stable} m/s", 1.25 * m);
        let unstable = kicked(0.85 * m, 3000.0, dt);
        assert!(unstable > 10.0, "{} kg: travel rate stayed at {unstable} m/s", 0.85 * m);
    }

    #[test]
    fn a_too_light_wheel_is_refused_naming_the_field() {
        let mut spec = default_vehicle();
        spec.front.wheel.unsprung_mass = 0.05;
        let veh = Vehicle::from_spec(&spec).unwrap();
        assert!(veh.check_time_step(1e-5).is_ok());
        let e = veh.check_time_step(2e-3).unwrap_err().to_string();
        assert!(e.contains("front.wheel.unsprung_mass: 0.05 kg") && e.contains("use at least"), "{e}");
        let default = Vehicle::from_spec(&default_vehicle()).unwrap();
        assert!(default.check_time_step(5e-3).is_ok());
    }
}
