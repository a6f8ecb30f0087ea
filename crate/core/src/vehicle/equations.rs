//! Equations of motion by Kane's method (virtual work with the kinematic-path unsprung masses),
//! which conserves energy exactly without damping (checked in `energy` tests).
//!
//! Generalised speeds u = (v, ω, ż₁…ż₄): body CG velocity and angular velocity in body axes and
//! the wheel-travel rates. A point mass m on its path ρ(z) has velocity v + ω×ρ + ρ′ż = A·u with
//! `A = [I | −[ρ]× | ρ′eᵢ]` and acceleration A·u̇ + b, b = ω×v + ω×(ω×ρ) + 2ω×ρ′ż + ρ″ż².
//! Kane: (M_body + Σ m AᵀA)·u̇ = Σ Aᵀ(F − m b) + Aᵀ_P F_tyre + Q_suspension + body gyroscopic terms.
//! Suspension forces act on the travel coordinate through their motion ratios (virtual work).

use super::corner::CornerGeometry;
use super::expansion::DerivativeEval;
use super::model::{ix, DamperLaw, State, Vehicle, RELAXATION_FLOOR, SLIP_SPEED_FLOOR};
use super::stops;
use crate::math::{atan, sin_cos};
use crate::tyre::TyreInput;
use crate::{OlleyError, Result};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Driver and road inputs at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Steering-wheel angle (rad, + left).
    pub steer: f64,
    /// Road height under each contact patch (m) and its time derivative (m/s).
    pub road: [f64; 4],
    pub road_rate: [f64; 4],
    /// Target forward speed of the speed controller (m/s).
    pub speed: f64,
}

/// How the tyres touch the ground.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// Horizontal tyre forces on (off for free vibration at standstill and statics).
    pub horizontal: bool,
    /// Vertical tyre force allowed to pull (statics from a start above the ground).
    pub bilateral: bool,
}

impl Contact {
    /// Statics: no horizontal forces, bilateral vertical springs.
    pub const STATIC: Contact = Contact { horizontal: false, bilateral: true };
}

/// Everything observable at one instant (for outputs, CSV columns and linear analysis).
#[derive(Clone, Copy, Debug, Default)]
pub struct Frame {
    /// Generalised accelerations u̇ (v̇, ω̇, z̈).
    pub accel: [f64; 10],
    pub fz: [f64; 4],
    pub fy: [f64; 4],
    pub fx: [f64; 4],
    /// Spring deflection from design (m, compression +).
    pub spring_defl: [f64; 4],
    /// Damper extension velocity (m/s).
    pub damper_vel: [f64; 4],
    /// Road-wheel steer angle including compliance (rad).
    pub steer: [f64; 4],
}

pub type Mat10 = SMatrix<f64, 10, 10>;
pub type Vec10 = SVector<f64, 10>;

/// Sines and cosines of the ZYX Euler angles (roll φ, pitch θ, yaw ψ), evaluated once per state
/// and shared by the rotation and the Euler kinematics.
#[derive(Clone, Copy, Debug, Default)]
pub struct EulerTrig {
    pub sf: f64,
    pub cf: f64,
    pub st: f64,
    pub ct: f64,
    pub sp: f64,
    pub cp: f64,
}

impl EulerTrig {
    pub fn of(phi: f64, theta: f64, psi: f64) -> Self {
        let ((sf, cf), (st, ct), (sp, cp)) = (sin_cos(phi), sin_cos(theta), sin_cos(psi));
        EulerTrig { sf, cf, st, ct, sp, cp }
    }

    /// Rotation body → earth R = R_z(ψ)·R_y(θ)·R_x(φ).
    pub fn rotation(&self) -> Matrix3<f64> {
        let EulerTrig { sf, cf, st, ct, sp, cp } = *self;
        Matrix3::new(
            cp * ct,
            cp * st * sf - sp * cf,
            cp * st * cf + sp * sf,
            sp * ct,
            sp * st * sf + cp * cf,
            sp * st * cf - cp * sf,
            -st,
            ct * sf,
            ct * cf,
        )
    }
}

/// Rotation body → earth for ZYX Euler angles (roll φ, pitch θ, yaw ψ).
pub fn rotation(phi: f64, theta: f64, psi: f64) -> Matrix3<f64> {
    EulerTrig::of(phi, theta, psi).rotation()
}

/// Adds a point on a body-fixed path to the equations: its mass `m` at `r` with path tangent
/// `dr` for corner `i` (m = 0 for a force point only) and the force `f` (body axes) on it.
/// With the partial-velocity matrix A = [I | −[r]× | dr·eᵢ] this is mass += m·AᵀA and
/// rhs += Aᵀf, written out by blocks (AᵀA = [[I, −[r]×, dr], [[r]×, (r·r)I − rrᵀ, r×dr],
/// [drᵀ, (r×dr)ᵀ, dr·dr]], Aᵀf = [f; r×f; dr·f]) instead of as 3×10 matrix products.
fn add_path_point(
    mass: &mut Mat10,
    rhs: &mut Vec10,
    m: f64,
    r: &Vector3<f64>,
    dr: &Vector3<f64>,
    i: usize,
    f: &Vector3<f64>,
) {
    let z = 6 + i;
    if m != 0.0 {
        let rr = r.dot(r);
        let rxd = r.cross(dr);
        // −[r]×, the (v, ω) block.
        let neg_skew = [[0.0, r.z, -r.y], [-r.z, 0.0, r.x], [r.y, -r.x, 0.0]];
        for a in 0..3 {
            mass[(a, a)] += m;
            for b in 0..3 {
                mass[(a, 3 + b)] += m * neg_skew[a][b];
                mass[(3 + b, a)] += m * neg_skew[a][b];
                let delta = if a == b { rr } else { 0.0 };
                mass[(3 + a, 3 + b)] += m * (delta - r[a] * r[b]);
            }
            mass[(a, z)] += m * dr[a];
            mass[(z, a)] += m * dr[a];
            mass[(3 + a, z)] += m * rxd[a];
            mass[(z, 3 + a)] += m * rxd[a];
        }
        mass[(z, z)] += m * dr.dot(dr);
    }
    let rxf = r.cross(f);
    for a in 0..3 {
        rhs[a] += f[a];
        rhs[3 + a] += rxf[a];
    }
    rhs[z] += dr.dot(f);
}

/// The rack travel (m, body +y) for a steering-wheel angle, within the rack limit.
pub fn rack_travel(veh: &Vehicle, steer: f64) -> f64 {
    (-veh.rack_gain * steer).clamp(-veh.rack_limit, veh.rack_limit)
}

/// Mass matrix, right-hand side and observables of the generalised speeds at state `x`.
#[derive(Default)]
pub struct Assembly {
    pub mass: Mat10,
    pub rhs: Vec10,
    pub frame: Frame,
    pub geo: [CornerGeometry; 4],
    pub slip_rate: [f64; 4],
    pub spin_accel: [f64; 4],
    /// The Euler angles' sines and cosines and the rotation body → earth at `x`.
    pub trig: EulerTrig,
    pub rot: Matrix3<f64>,
}

impl Vehicle {
    /// Assembles the equations of motion at state `x` under inputs `inp`.
    pub fn assemble(&self, x: &State, inp: &Inputs) -> Result<Assembly> {
        self.assemble_with(x, inp, Contact { horizontal: self.ground_forces, bilateral: false })
    }

    /// [`Vehicle::assemble`] with a given tyre contact model.
    pub fn assemble_with(&self, x: &State, inp: &Inputs, contact: Contact) -> Result<Assembly> {
        let mut asm = Assembly::default();
        self.assemble_into(x, inp, contact, &mut asm, &mut DerivativeEval::Model)?;
        Ok(asm)
    }

    /// [`Vehicle::assemble_with`] into `asm` (every field overwritten): the state derivative
    /// fills its own instead of moving a 2 kB result around.
    fn assemble_into(
        &self,
        x: &State,
        inp: &Inputs,
        contact: Contact,
        asm: &mut Assembly,
        eval: &mut DerivativeEval,
    ) -> Result<()> {
        let Assembly { mass, rhs, frame, geo, slip_rate, spin_accel, trig, rot } = asm;
        let pos = Vector3::new(x[ix::POS], x[ix::POS + 1], x[ix::POS + 2]);
        let (phi, theta, psi) = (x[ix::EUL], x[ix::EUL + 1], x[ix::EUL + 2]);
        let v = Vector3::new(x[ix::VEL], x[ix::VEL + 1], x[ix::VEL + 2]);
        let w = Vector3::new(x[ix::OMEGA], x[ix::OMEGA + 1], x[ix::OMEGA + 2]);
        *trig = EulerTrig::of(phi, theta, psi);
        *rot = trig.rotation();
        let rot = &*rot;
        let g_body = rot.transpose() * Vector3::new(0.0, 0.0, -self.g);
        let rack = rack_travel(self, inp.steer);

        *mass = Mat10::zeros();
        *rhs = Vec10::zeros();
        let mb = self.body_mass;
        for k in 0..3 {
            mass[(k, k)] = mb;
        }
        mass.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia);
        rhs.fixed_rows_mut::<3>(0).copy_from(&(mb * g_body - mb * w.cross(&v)));
        rhs.fixed_rows_mut::<3>(3).copy_from(&(-w.cross(&(self.inertia * w))));

        *frame = Frame::default();
        let drive = self.speed_gain * (inp.speed - v.x);
        let n_driven = self.corners.iter().filter(|c| c.driven).count().max(1) as f64;
        let body = (rot, &pos, &v, &w);
        let mut patch = [Patch::default(); 4];
        let mut first = [TyrePass::default(); 4];
        for (i, c) in self.corners.iter().enumerate() {
            let z = x[ix::TRAVEL + i];
            let zd = x[ix::TRAVEL_RATE + i];
            let cg = eval.geometry(c, i, z, rack)?;
            geo[i] = cg;
            // Unsprung point mass on its path.
            let b = w.cross(&v) + w.cross(&w.cross(&cg.wc)) + 2.0 * zd * w.cross(&cg.dwc) + zd * zd * cg.ddwc;
            add_path_point(mass, rhs, c.mass, &cg.wc, &cg.dwc, i, &(c.mass * (g_body - b)));
            // Suspension forces on the travel coordinate.
            let defl = c.spring_design_length - cg.spring_length;
            let f_spring = c.spring_rate * (c.spring_free_length - cg.spring_length)
                + stops::force(&c.bump_stop, &c.rebound_stop, defl);
            let vd = cg.damper_ratio * zd;
            let f_damper = match self.damper_law {
                DamperLaw::Piecewise => c.damper.force(vd),
                DamperLaw::Linear(k) => k[i] * vd,
            };
            rhs[6 + i] += f_spring * cg.spring_ratio - f_damper * cg.damper_ratio;
            frame.spring_defl[i] = defl;
            frame.damper_vel[i] = vd;
            // Tyre, first pass: at the kinematic steer.
            patch[i] = self.patch(i, x, inp, contact, body, &cg);
            first[i] = self.tyre_pass(i, x, &patch[i], rot, (cg.steer, 0.0), false, eval);
        }
        let rack_defl = self.rack_deflection(rot, &first);
        for (i, c) in self.corners.iter().enumerate() {
            let cg = &geo[i];
            // Second pass: with the compliance steer and camber of the first pass' forces.
            let (mut steer, mut t) = (cg.steer, first[i]);
            if patch[i].loaded() {
                let dlean;
                (steer, dlean) = self.compliance_steer(i, cg.steer, &first[i], rack_defl);
                t = self.tyre_pass(i, x, &patch[i], rot, (steer, dlean), true, eval);
            }
            let f_body = rot.transpose() * t.force_world;
            add_path_point(mass, rhs, 0.0, &cg.p, &cg.dp, i, &f_body);
            let mz_body = rot.transpose() * Vector3::new(0.0, 0.0, t.mz);
            for k in 0..3 {
                rhs[3 + k] += mz_body[k];
            }
            frame.fz[i] = patch[i].fz;
            frame.fy[i] = t.fy;
            frame.fx[i] = t.fx;
            frame.steer[i] = steer;
            let sigma = c.tyre.relaxation_length(patch[i].fz).max(RELAXATION_FLOOR);
            slip_rate[i] = if patch[i].ground { t.vx.abs() / sigma * (t.alpha_kin - x[ix::SLIP + i]) } else { 0.0 };
            let torque = if c.driven { drive / n_driven * patch[i].radius } else { 0.0 };
            spin_accel[i] = (torque - t.fx * patch[i].radius) / c.spin_inertia;
        }
        // Anti-roll bars: V = ½·(k/l²)·(s_L − s_R)².
        for (axle, bar) in self.arb.iter().enumerate() {
            let (l, r) = (2 * axle, 2 * axle + 1);
            let kb = bar.torsional_stiffness / (bar.lever_arm * bar.lever_arm);
            let d = geo[l].arb_displacement - geo[r].arb_displacement;
            rhs[6 + l] -= kb * d * geo[l].arb_ratio;
            rhs[6 + r] += kb * d * geo[r].arb_ratio;
        }
        Ok(())
    }

    /// State derivative ẋ = f(x, inputs); also returns the instant's observables.
    pub fn derivatives(&self, x: &State, inp: &Inputs, dx: &mut State) -> Result<Frame> {
        self.derivatives_with(x, inp, dx, &mut DerivativeEval::Model)
    }

    /// [`Vehicle::derivatives`] with the tyres and corner geometry evaluated as `eval` says.
    pub(crate) fn derivatives_with(
        &self,
        x: &State,
        inp: &Inputs,
        dx: &mut State,
        eval: &mut DerivativeEval,
    ) -> Result<Frame> {
        let mut asm = Assembly::default();
        let contact = Contact { horizontal: self.ground_forces, bilateral: false };
        self.assemble_into(x, inp, contact, &mut asm, eval)?;
        let ud = super::spd::solve(&asm.mass, &asm.rhs).ok_or_else(|| OlleyError::Diverged {
            what: "mass matrix".into(),
            at: 0.0,
            message: "not positive definite".into(),
        })?;
        let v = Vector3::new(x[ix::VEL], x[ix::VEL + 1], x[ix::VEL + 2]);
        let pd = asm.rot * v;
        let (p, q, r) = (x[ix::OMEGA], x[ix::OMEGA + 1], x[ix::OMEGA + 2]);
        let EulerTrig { sf, cf, st, ct, .. } = asm.trig;
        let tt = st / ct;
        dx[ix::POS] = pd.x;
        dx[ix::POS + 1] = pd.y;
        dx[ix::POS + 2] = pd.z;
        dx[ix::EUL] = p + (q * sf + r * cf) * tt;
        dx[ix::EUL + 1] = q * cf - r * sf;
        dx[ix::EUL + 2] = (q * sf + r * cf) / ct;
        for k in 0..6 {
            dx[ix::VEL + k] = ud[k];
        }
        for i in 0..4 {
            dx[ix::TRAVEL + i] = x[ix::TRAVEL_RATE + i];
            dx[ix::TRAVEL_RATE + i] = ud[6 + i];
            dx[ix::SPIN + i] = asm.spin_accel[i];
            dx[ix::SLIP + i] = asm.slip_rate[i];
        }
        for k in 0..10 {
            asm.frame.accel[k] = ud[k];
        }
        if dx.iter().any(|d| !d.is_finite()) {
            return Err(OlleyError::Diverged {
                what: "vehicle model".into(),
                at: 0.0,
                message: "non-finite state derivative".into(),
            });
        }
        Ok(asm.frame)
    }
}

/// Where one tyre meets the road at this instant: what both force passes share.
#[derive(Clone, Copy, Debug, Default)]
struct Patch {
    /// Velocity of the tyre force point (earth axes, m/s).
    vp_world: Vector3<f64>,
    fz: f64,
    /// Loaded radius (m).
    radius: f64,
    /// Wheel lean to the road (rad).
    lean: f64,
    /// Horizontal forces on.
    ground: bool,
}

/// One pass of a tyre's force computation at a given road-wheel steer.
#[derive(Clone, Copy, Debug, Default)]
struct TyrePass {
    force_world: Vector3<f64>,
    mz: f64,
    fy: f64,
    fx: f64,
    /// Kinematic slip angle (rad) and forward speed of the force point in the wheel plane (m/s).
    alpha_kin: f64,
    vx: f64,
}

impl Patch {
    /// The tyre carries horizontal force: on the ground with horizontal forces on.
    fn loaded(&self) -> bool {
        self.ground && self.fz > 0.0
    }
}

impl Vehicle {
    fn patch(
        &self,
        i: usize,
        x: &State,
        inp: &Inputs,
        contact: Contact,
        body: (&Matrix3<f64>, &Vector3<f64>, &Vector3<f64>, &Vector3<f64>),
        cg: &CornerGeometry,
    ) -> Patch {
        let (rot, pos, v, w) = body;
        let c = &self.corners[i];
        let zd = x[ix::TRAVEL_RATE + i];
        let p_world = pos + rot * cg.p;
        let vp_world = rot * (v + w.cross(&cg.p) + zd * cg.dp);
        let defl = inp.road[i] + c.static_deflection - p_world.z;
        let fz = if contact.bilateral {
            c.tyre_kz * defl + c.tyre_cz * (inp.road_rate[i] - vp_world.z)
        } else if defl > 0.0 {
            (c.tyre_kz * defl + c.tyre_cz * (inp.road_rate[i] - vp_world.z)).max(0.0)
        } else {
            0.0
        };
        Patch {
            vp_world,
            fz,
            radius: c.unloaded_radius - defl.max(0.0),
            lean: cg.lean - x[ix::EUL],
            ground: contact.horizontal,
        }
    }

    /// The tyre forces of corner `i` at road-wheel steer and extra lean `(steer, dlean)`; the
    /// lateral force follows the lagged slip state, the heading sets the force directions and
    /// the kinematic slip the lag drives towards (computed only on the `final_pass` of a loaded
    /// tyre: a loaded first pass is always followed by a second one).
    #[allow(clippy::too_many_arguments, reason = "hot path: the per-corner inputs stay in registers")]
    fn tyre_pass(
        &self,
        i: usize,
        x: &State,
        pt: &Patch,
        rot: &Matrix3<f64>,
        (steer, dlean): (f64, f64),
        final_pass: bool,
        eval: &mut DerivativeEval,
    ) -> TyrePass {
        let c = &self.corners[i];
        let (ss, cs) = sin_cos(steer);
        let head = rot * Vector3::new(cs, ss, 0.0);
        let hn = (head.x * head.x + head.y * head.y).sqrt();
        let ef = Vector3::new(head.x / hn, head.y / hn, 0.0);
        let el = Vector3::new(-ef.y, ef.x, 0.0);
        let vx = pt.vp_world.dot(&ef);
        let vy = pt.vp_world.dot(&el);
        let vref = vx.abs().max(SLIP_SPEED_FLOOR);
        let alpha_kin = || atan(-vy / vref);
        if !pt.loaded() {
            return TyrePass {
                force_world: Vector3::new(0.0, 0.0, pt.fz),
                alpha_kin: alpha_kin(),
                vx,
                ..Default::default()
            };
        }
        // Effective rolling radius: the static loaded radius (a real tyre's barely changes
        // with deflection; the instantaneous loaded radius would turn bounce into slip).
        let rolling = c.unloaded_radius - c.static_deflection;
        let kappa = (x[ix::SPIN + i] * rolling - vx) / vref;
        let input = TyreInput {
            fz: pt.fz,
            kappa,
            alpha: c.signs.alpha * x[ix::SLIP + i],
            gamma: c.signs.gamma * (pt.lean + dlean),
            vx,
        };
        let f = eval.forces(c, i, usize::from(final_pass), &input);
        let force_world = ef * f.fx + el * f.fy + Vector3::new(0.0, 0.0, pt.fz);
        // A loaded first pass is always followed by a second one, whose slip the lag uses.
        let alpha_kin = if final_pass { alpha_kin() } else { 0.0 };
        TyrePass { force_world, mz: f.mz * c.signs.mz, fy: f.fy, fx: f.fx, alpha_kin, vx }
    }

    /// Road-wheel steer and extra lean (rad) of corner `i` under the first-pass forces `f` and the
    /// rack deflection `rack_defl` (m): δ = δ_kin − c_δFy·Fy − s·c_δFx·Fx − c_δMz·Mz + (∂δ/∂r)·Δr
    /// (s = −1 on a mirrored corner, rack term on the front only), Δγ = c_γFy·Fy + c_γMz·Mz.
    fn compliance_steer(&self, i: usize, kin_steer: f64, f: &TyrePass, rack_defl: f64) -> (f64, f64) {
        let c = &self.corners[i];
        let k = &c.compliance;
        let side = if c.mirrored { -1.0 } else { 1.0 };
        let mut steer = kin_steer - k.toe_per_fy * f.fy - side * k.toe_per_fx * f.fx - k.toe_per_mz * f.mz;
        if let (Some(rc), true) = (&self.steering_compliance, i < 2) {
            steer += rc.steer(i, rack_defl);
        }
        (steer, k.camber_per_fy * f.fy + k.camber_per_mz * f.mz)
    }

    /// Rack deflection (m, +y) under the first-pass front tyre loads; 0 for a rigid column.
    fn rack_deflection(&self, rot: &Matrix3<f64>, first: &[TyrePass; 4]) -> f64 {
        match &self.steering_compliance {
            Some(rc) => rc.deflection(
                [rot.transpose() * first[0].force_world, rot.transpose() * first[1].force_world],
                [first[0].mz, first[1].mz],
            ),
            None => 0.0,
        }
    }
}
