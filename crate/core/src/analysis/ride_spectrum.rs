//! Ride in the frequency domain: the linear model driven by the ISO 8608 two-track road at the
//! four contact patches (left/right coherence γ, rear = front delayed by τ = L/v), integrated
//! over frequency with Gauss–Legendre on a log grid (no random sampling), ISO 2631-1 weighted
//! at the seat. With the inputs written as u_FL = a, u_FR = γa + √(1−γ²)b, u_Rx = e^(−jωτ)u_Fx
//! (a, b independent with PSD G), an output's PSD is G·(|T_a|² + |T_b|²).
//! Dampers are statistically linearised, iterated on the RMS damper velocities.

use super::equivalent_damping::equivalent_coefficient;
use super::frf::{FrfSolver, C64};
use super::linearise::{input, LinearModel};
use super::quadrature::log_gauss_legendre;
use crate::iso::road::TwoTrack;
use crate::iso::weighting::Weighting;
use crate::math::sin_cos;
use crate::vehicle::observe::out;
use crate::vehicle::spec::PiecewiseDamper;
use crate::vehicle::Vehicle;
use nalgebra::DMatrix;

/// Outputs integrated, in this order.
const ROWS: [usize; 17] = [
    out::SEAT_ACC, out::SEAT_ACC + 1, out::SEAT_ACC + 2,
    out::SPRING, out::SPRING + 1, out::SPRING + 2, out::SPRING + 3,
    out::TYRE_LOAD, out::TYRE_LOAD + 1, out::TYRE_LOAD + 2, out::TYRE_LOAD + 3,
    out::DAMPER_VEL, out::DAMPER_VEL + 1, out::DAMPER_VEL + 2, out::DAMPER_VEL + 3,
    out::AXLE_ACC, out::AXLE_ACC + 1,
];

/// What the ride integration needs besides the model.
#[derive(Clone, Copy, Debug)]
pub struct RideSetup {
    pub road: TwoTrack,
    /// Spatial band (cycles/m).
    pub band: (f64, f64),
    /// Gauss–Legendre panels per octave (5 nodes each).
    pub per_octave: usize,
}

/// RMS results of the ride integration.
#[derive(Clone, Copy, Debug, Default)]
pub struct RideResult {
    /// Weighted RMS seat acceleration x (Wd), y (Wd), z (Wk) (m/s²).
    pub aw: [f64; 3],
    pub spring_rms: [f64; 4],
    pub tyre_load_rms: [f64; 4],
    pub damper_vel_rms: [f64; 4],
    /// Unweighted RMS vertical body acceleration above the front and rear axle (m/s²).
    pub axle_acc_rms: [f64; 2],
    /// Equivalent damper coefficients used (N·s/m).
    pub damper_coeff: [f64; 4],
}

/// Mean-square values of [`ROWS`] for linear damper coefficients `c`.
fn mean_squares(lin: &LinearModel, c: &[f64; 4], veh: &Vehicle, setup: &RideSetup, per_octave: usize) -> [f64; 17] {
    let a = lin.a(c);
    let cm = lin.c(c);
    let csel = DMatrix::from_fn(ROWS.len(), cm.ncols(), |i, j| cm[(ROWS[i], j)]);
    let b0 = lin.b.columns(input::ROAD, 4).into_owned();
    let b1 = lin.b.columns(input::ROAD_RATE, 4).into_owned();
    let d0 = DMatrix::from_fn(ROWS.len(), 4, |i, j| lin.d[(ROWS[i], input::ROAD + j)]);
    let d1 = DMatrix::from_fn(ROWS.len(), 4, |i, j| lin.d[(ROWS[i], input::ROAD_RATE + j)]);
    let solver = FrfSolver::new(&a, b0, b1, &csel, d0, d1);
    let v = lin.speed;
    let tau = veh.wheelbase / v;
    let mut acc = [0.0; 17];
    let mut h = Vec::with_capacity(ROWS.len() * 4);
    for (f, w) in log_gauss_legendre(setup.band.0 * v, setup.band.1 * v, per_octave) {
        solver.eval(f, &mut h);
        let g = setup.road.spectrum.temporal_psd(f, v);
        let gamma = setup.road.coherency(f / v);
        let (s, co) = sin_cos(2.0 * std::f64::consts::PI * f * tau);
        let delay = C64::new(co, -s);
        let indep = (1.0 - gamma * gamma).max(0.0).sqrt();
        let wd = Weighting::Wd.response(f).norm_sqr();
        let wk = Weighting::Wk.response(f).norm_sqr();
        for r in 0..ROWS.len() {
            let hr = &h[r * 4..r * 4 + 4];
            let left = hr[0] + hr[2] * delay;
            let right = hr[1] + hr[3] * delay;
            let ta = left + right * gamma;
            let tb = right * indep;
            let weight = match r {
                0 | 1 => wd,
                2 => wk,
                _ => 1.0,
            };
            acc[r] += w * g * weight * (ta.norm_sqr() + tb.norm_sqr());
        }
    }
    acc
}

/// Ride RMS values with the dampers statistically linearised (iterated to 0.1 % on c_eq).
pub fn ride(lin: &LinearModel, veh: &Vehicle, dampers: &[PiecewiseDamper; 4], setup: &RideSetup) -> RideResult {
    let mut c: [f64; 4] = std::array::from_fn(|i| equivalent_coefficient(&dampers[i], 0.0));
    // Iterate on a coarse grid, then evaluate on the full one.
    for _ in 0..12 {
        let ms = mean_squares(lin, &c, veh, setup, setup.per_octave.div_ceil(2).max(1));
        let next: [f64; 4] = std::array::from_fn(|i| equivalent_coefficient(&dampers[i], ms[11 + i].sqrt()));
        let change = (0..4).map(|i| ((next[i] - c[i]) / c[i].max(1.0)).abs()).fold(0.0, f64::max);
        c = next;
        if change < 1e-3 {
            break;
        }
    }
    let ms = mean_squares(lin, &c, veh, setup, setup.per_octave);
    let rt = |k: usize| ms[k].max(0.0).sqrt();
    RideResult {
        aw: [rt(0), rt(1), rt(2)],
        spring_rms: [rt(3), rt(4), rt(5), rt(6)],
        tyre_load_rms: [rt(7), rt(8), rt(9), rt(10)],
        damper_vel_rms: [rt(11), rt(12), rt(13), rt(14)],
        axle_acc_rms: [rt(15), rt(16)],
        damper_coeff: c,
    }
}
