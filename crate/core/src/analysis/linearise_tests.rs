//! The linear model's A, B, C, D against central differences of the vehicle's own state
//! derivative (the tyre model itself, not its expansion) at the same equilibrium.

use super::linearise::{input, linearise, LinearModel};
use crate::vehicle::default::default_vehicle;
use crate::vehicle::equations::Inputs;
use crate::vehicle::model::{DamperLaw, Vehicle, NX};
use crate::vehicle::observe::out::NY;
use crate::vehicle::spec::Stop;
use nalgebra::DMatrix;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// (A, B, C, D) by central differences of `Vehicle::derivatives` and `Vehicle::observe` about
/// `lin.x0` with the dampers off, at steps `step`·(1 + |v|) for states and `step` for inputs. At
/// the linearisation's own step the two differ only by the tyre expansion; other steps move a
/// few spin-acceleration entries of B by up to 0.6 % of their (tiny) size in either method, the
/// model's own rounding and curvature at those steps, so the check keeps the step.
fn reference(veh: &mut Vehicle, lin: &LinearModel, step: f64) -> [DMatrix<f64>; 4] {
    let law = veh.damper_law;
    veh.damper_law = DamperLaw::Linear([0.0; 4]);
    let n = lin.states.len();
    let eval = |x: &[f64; NX], u: &[f64; input::NU]| {
        let mut inp = Inputs { speed: lin.speed, steer: u[input::STEER], ..Inputs::default() };
        inp.road.copy_from_slice(&u[input::ROAD..input::ROAD + 4]);
        inp.road_rate.copy_from_slice(&u[input::ROAD_RATE..input::ROAD_RATE + 4]);
        let mut dx = [0.0; NX];
        let frame = veh.derivatives(x, &inp, &mut dx).unwrap();
        (dx, veh.observe(x, &frame))
    };
    let (mut a, mut c) = (DMatrix::zeros(n, n), DMatrix::zeros(NY, n));
    let (mut b, mut d) = (DMatrix::zeros(n, input::NU), DMatrix::zeros(NY, input::NU));
    let u0 = [0.0; input::NU];
    for (col, &s) in lin.states.iter().enumerate() {
        let h = step * (1.0 + lin.x0[s].abs());
        let (mut xp, mut xm) = (lin.x0, lin.x0);
        xp[s] += h;
        xm[s] -= h;
        let ((dp, yp), (dm, ym)) = (eval(&xp, &u0), eval(&xm, &u0));
        for (row, &r) in lin.states.iter().enumerate() {
            a[(row, col)] = (dp[r] - dm[r]) / (2.0 * h);
        }
        for k in 0..NY {
            c[(k, col)] = (yp[k] - ym[k]) / (2.0 * h);
        }
    }
    for col in 0..input::NU {
        let h = step;
        let (mut up, mut um) = (u0, u0);
        up[col] += h;
        um[col] -= h;
        let ((dp, yp), (dm, ym)) = (eval(&lin.x0, &up), eval(&lin.x0, &um));
        for (row, &r) in lin.states.iter().enumerate() {
            b[(row, col)] = (dp[r] - dm[r]) / (2.0 * h);
        }
        for k in 0..NY {
            d[(k, col)] = (yp[k] - ym[k]) / (2.0 * h);
        }
    }
    veh.damper_law = law;
    [a, b, c, d]
}

/// Largest entrywise deviation of each of A, B, C, D from the reference, per row relative to
/// that row's largest reference entry (rows mix units: accelerations, angles, forces).
fn deviations(veh: &mut Vehicle, speed: f64) -> [f64; 4] {
    let lin = linearise(veh, speed).unwrap();
    let r = reference(veh, &lin, 1e-6);
    let ours = [&lin.a0, &lin.b, &lin.c0, &lin.d];
    std::array::from_fn(|m| {
        let (x, y) = (ours[m], &r[m]);
        let mut worst: f64 = 0.0;
        for i in 0..y.nrows() {
            let scale = y.row(i).amax().max(1e-12);
            for j in 0..y.ncols() {
                worst = worst.max((x[(i, j)] - y[(i, j)]).abs() / scale);
            }
        }
        worst
    })
}

#[test]
#[cfg_attr(target_arch = "wasm32", ignore = "a few hundred state derivatives; covered natively")]
fn default_car_matches_central_differences() {
    let mut veh = Vehicle::for_straight_running(&default_vehicle()).unwrap();
    let dev = deviations(&mut veh, 80.0 / 3.6);
    assert!(dev.iter().all(|&d| d < 1e-6), "A, B, C, D: {dev:?}");
}

#[test]
#[cfg_attr(target_arch = "wasm32", ignore = "a few hundred state derivatives; covered natively")]
fn car_on_its_stops_with_another_tyre_pressure_matches_central_differences() {
    // Bump stops already in contact at design, rebound stops 5 mm away, and the tyres at 1.6 bar:
    // the stops' quadratic law and another Magic Formula operating point in the linearisation.
    let mut spec = default_vehicle();
    spec.front.wheel.tyre.inflation_pressure = Some(1.6e5);
    spec.rear.wheel.tyre.inflation_pressure = Some(1.6e5);
    let mut veh = Vehicle::for_straight_running(&spec).unwrap();
    for c in veh.corners.iter_mut() {
        c.bump_stop = Stop { clearance: -0.004, rate: 50e3, progression: 0.010 };
        c.rebound_stop = Stop { clearance: 0.005, rate: 100e3, progression: 0.005 };
    }
    let dev = deviations(&mut veh, 100.0 / 3.6);
    assert!(dev.iter().all(|&d| d < 1e-6), "A, B, C, D: {dev:?}");
}
