//! Numerical linearisation of the full vehicle about steady straight running:
//! ẋ = A·x + B·u, y = C·x + D·u on the 25 states that are not ignorable (earth X, Y and yaw
//! angle drop out on flat ground). Inputs u: steering-wheel angle, the four road heights and
//! the four road height rates. Dampers are linearised with zero coefficient and added back
//! exactly: a linear damper c on corner i adds c·Aᵢ to A (its force enters the generalised
//! forces linearly), and y depends on ẋ only through accelerations, so C gains Gd·c·Aᵢ.
//!
//! The differences run with every tyre replaced by its first-order expansion about the
//! linearisation point ([`crate::tyre::TyreTangent`]): the perturbed tyre inputs are within O(h)
//! of it, so the columns agree with differences of the model itself to O(h²), and the tyre
//! model, most of a state derivative's cost, runs ten times per tyre and pass instead of twice
//! per column. A corner's geometry is looked up again only where its travel or the rack moves.

use crate::vehicle::equations::{Frame, Inputs};
use crate::vehicle::equilibrium::running_states;
use crate::vehicle::expansion::{DerivativeEval, Expansion};
use crate::vehicle::model::{ix, DamperLaw, State, Vehicle, NX};
use crate::vehicle::observe::out::NY;
use crate::Result;
use nalgebra::DMatrix;

/// Input columns.
pub mod input {
    pub const STEER: usize = 0;
    pub const ROAD: usize = 1;
    pub const ROAD_RATE: usize = 5;
    pub const NU: usize = 9;
}

/// The linear model about an equilibrium, with damper contributions kept separate.
pub struct LinearModel {
    /// Full-state indices of the reduced states.
    pub states: Vec<usize>,
    /// Equilibrium state.
    pub x0: State,
    pub speed: f64,
    /// Damper-free system.
    pub a0: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c0: DMatrix<f64>,
    pub d: DMatrix<f64>,
    /// ∂A/∂cᵢ per corner damper coefficient (N·s/m along the damper).
    pub a_damper: [DMatrix<f64>; 4],
    /// ∂y/∂ẋ (reduced states).
    pub gd: DMatrix<f64>,
}

fn eval(veh: &Vehicle, x: &State, inp: &Inputs) -> Result<(State, Frame)> {
    let mut dx = [0.0; NX];
    let frame = veh.derivatives(x, inp, &mut dx)?;
    Ok((dx, frame))
}

/// [`eval`] reusing (or, at the first call, filling) the expansion `e` about one state.
fn eval_about(veh: &Vehicle, x: &State, inp: &Inputs, e: &mut Expansion) -> Result<(State, Frame)> {
    let mut dx = [0.0; NX];
    let frame = veh.derivatives_with(x, inp, &mut dx, &mut DerivativeEval::About(e))?;
    Ok((dx, frame))
}

fn to_inputs(speed: f64, u: &[f64; input::NU]) -> Inputs {
    let mut inp = Inputs { speed, steer: u[input::STEER], ..Inputs::default() };
    inp.road.copy_from_slice(&u[input::ROAD..input::ROAD + 4]);
    inp.road_rate.copy_from_slice(&u[input::ROAD_RATE..input::ROAD_RATE + 4]);
    inp
}

/// Relative finite-difference step for a state or input.
fn step(v: f64) -> f64 {
    1e-6 * (1.0 + v.abs())
}

impl LinearModel {
    /// A with linear damper coefficients `c` per corner.
    pub fn a(&self, c: &[f64; 4]) -> DMatrix<f64> {
        let mut a = self.a0.clone();
        for i in 0..4 {
            a += c[i] * &self.a_damper[i];
        }
        a
    }

    /// C with linear damper coefficients `c` per corner.
    pub fn c(&self, c: &[f64; 4]) -> DMatrix<f64> {
        let mut cm = self.c0.clone();
        for i in 0..4 {
            cm += c[i] * crate::math::matmul(&self.gd, &self.a_damper[i]);
        }
        cm
    }
}

/// Linearises `veh` (its dampers ignored) about straight running at `speed` (m/s).
pub fn linearise(veh: &mut Vehicle, speed: f64) -> Result<LinearModel> {
    let law = veh.damper_law;
    veh.damper_law = DamperLaw::Linear([0.0; 4]);
    let r = linearise_undamped(veh, speed);
    veh.damper_law = law;
    r
}

/// Central-difference Jacobian of the running-state derivatives and of the outputs (`c0`) at `x0`.
fn state_jacobian(
    veh: &Vehicle,
    x0: &State,
    inp0: &Inputs,
    states: &[usize],
    c0: &mut DMatrix<f64>,
    about: &mut Expansion,
) -> Result<DMatrix<f64>> {
    let n = states.len();
    let mut a0 = DMatrix::zeros(n, n);
    for (col, &s) in states.iter().enumerate() {
        let h = step(x0[s]);
        let (mut xp, mut xm) = (*x0, *x0);
        xp[s] += h;
        xm[s] -= h;
        let (dp, fp) = eval_about(veh, &xp, inp0, about)?;
        let (dm, fm) = eval_about(veh, &xm, inp0, about)?;
        for (row, &r) in states.iter().enumerate() {
            a0[(row, col)] = (dp[r] - dm[r]) / (2.0 * h);
        }
        let (yp, ym) = (veh.observe(&xp, &fp), veh.observe(&xm, &fm));
        for k in 0..NY {
            c0[(k, col)] = (yp[k] - ym[k]) / (2.0 * h);
        }
    }
    Ok(a0)
}

/// Forward-difference Jacobian of the running-state derivatives at `x0`: half the cost of
/// [`state_jacobian`], accurate enough to drive a chord iteration.
fn chord_jacobian(veh: &Vehicle, x0: &State, inp0: &Inputs, states: &[usize]) -> Result<DMatrix<f64>> {
    let n = states.len();
    let mut about = Expansion::default();
    let (d0, _) = eval_about(veh, x0, inp0, &mut about)?;
    let mut j = DMatrix::zeros(n, n);
    for (col, &s) in states.iter().enumerate() {
        let h = step(x0[s]);
        let mut xp = *x0;
        xp[s] += h;
        let (dp, _) = eval_about(veh, &xp, inp0, &mut about)?;
        for (row, &r) in states.iter().enumerate() {
            j[(row, col)] = (dp[r] - d0[r]) / h;
        }
    }
    Ok(j)
}

/// Steady straight running at `speed` by chord (simplified Newton) iteration: the Jacobian of
/// the design state, factorised once, serves every step (the running state is a few mm and
/// mrad from the design state, so the iteration contracts fast). Falls back to
/// [`Vehicle::running_equilibrium`]'s full Newton if the chord stalls.
fn running_equilibrium(veh: &Vehicle, speed: f64, states: &[usize]) -> Result<State> {
    let inp = to_inputs(speed, &[0.0; input::NU]);
    let mut x = veh.design_state(speed);
    let Some(lu) = chord_jacobian(veh, &x, &inp, states).ok().map(|j| j.lu()) else {
        return veh.running_equilibrium(speed);
    };
    for _ in 0..CHORD_ITERATIONS {
        let Ok((dx, _)) = eval(veh, &x, &inp) else { break };
        let r = nalgebra::DVector::from_iterator(states.len(), states.iter().map(|&s| dx[s]));
        let rmax = r.amax();
        if !rmax.is_finite() {
            break;
        }
        if rmax < 1e-9 {
            return Ok(x);
        }
        let Some(step) = lu.solve(&(-r)) else { break };
        if rmax < 1e-6 && step.amax() < 1e-12 {
            return Ok(x);
        }
        let scale = (0.05 / step.amax()).min(1.0);
        for (k, &s) in states.iter().enumerate() {
            x[s] += scale * step[k];
        }
    }
    veh.running_equilibrium(speed)
}

/// Chord steps before falling back to full Newton.
const CHORD_ITERATIONS: usize = 30;

fn linearise_undamped(veh: &Vehicle, speed: f64) -> Result<LinearModel> {
    let states = running_states();
    let n = states.len();
    let x0 = running_equilibrium(veh, speed, &states)?;
    let u0 = [0.0; input::NU];
    let inp0 = to_inputs(speed, &u0);
    // The expansions are taken here, at the linearisation point itself.
    let mut about = Expansion::default();
    let (_, frame0) = eval_about(veh, &x0, &inp0, &mut about)?;
    let mut c0 = DMatrix::zeros(NY, n);
    let a0 = state_jacobian(veh, &x0, &inp0, &states, &mut c0, &mut about)?;
    let mut b = DMatrix::zeros(n, input::NU);
    let mut d = DMatrix::zeros(NY, input::NU);
    for col in 0..input::NU {
        let h = 1e-6;
        let (mut up, mut um) = (u0, u0);
        up[col] += h;
        um[col] -= h;
        let (ip, im) = (to_inputs(speed, &up), to_inputs(speed, &um));
        let (dp, fp) = eval_about(veh, &x0, &ip, &mut about)?;
        let (dm, fm) = eval_about(veh, &x0, &im, &mut about)?;
        let (yp, ym) = (veh.observe(&x0, &fp), veh.observe(&x0, &fm));
        for (row, &r) in states.iter().enumerate() {
            b[(row, col)] = (dp[r] - dm[r]) / (2.0 * h);
        }
        for k in 0..NY {
            d[(k, col)] = (yp[k] - ym[k]) / (2.0 * h);
        }
    }
    // ∂y/∂ẋ: y depends on ẋ only through the generalised accelerations in the frame.
    let mut gd = DMatrix::zeros(NY, n);
    let accel_state = |g: usize| if g < 6 { ix::VEL + g } else { ix::TRAVEL_RATE + g - 6 };
    for g in 0..10 {
        let s = accel_state(g);
        let Some(col) = states.iter().position(|&k| k == s) else { continue };
        let (mut fp, mut fm) = (frame0, frame0);
        fp.accel[g] += 1.0;
        fm.accel[g] -= 1.0;
        let (yp, ym) = (veh.observe(&x0, &fp), veh.observe(&x0, &fm));
        for k in 0..NY {
            gd[(k, col)] = (yp[k] - ym[k]) / 2.0;
        }
    }
    let a_damper = damper_columns(veh, &x0, &inp0, &states)?;
    Ok(LinearModel { states, x0, speed, a0, b, c0, d, a_damper, gd })
}

/// ∂A/∂cᵢ: a linear damper adds −c·rᵢ²·żᵢ to generalised force i; its accelerations are
/// M⁻¹ times that, entering the generalised-speed rows in the column of żᵢ.
fn damper_columns(veh: &Vehicle, x0: &State, inp: &Inputs, states: &[usize]) -> Result<[DMatrix<f64>; 4]> {
    let asm = veh.assemble(x0, inp)?;
    let minv = asm.mass.try_inverse().ok_or_else(|| crate::OlleyError::invalid_design("singular mass matrix"))?;
    let n = states.len();
    let row_of = |g: usize| {
        let s = if g < 6 { ix::VEL + g } else { ix::TRAVEL_RATE + g - 6 };
        states.iter().position(|&k| k == s)
    };
    let mut out: [DMatrix<f64>; 4] = std::array::from_fn(|_| DMatrix::zeros(n, n));
    for i in 0..4 {
        let r = asm.geo[i].damper_ratio;
        let Some(col) = states.iter().position(|&k| k == ix::TRAVEL_RATE + i) else { continue };
        for g in 0..10 {
            if let Some(row) = row_of(g) {
                out[i][(row, col)] = -r * r * minv[(g, 6 + i)];
            }
        }
    }
    Ok(out)
}
