//! A tyre model's first-order expansion about one operating point: forces and moments at the
//! point and the Jacobian of (Fx, Fy, Mz) with respect to the five inputs (Fz, κ, α, γ, Vx), by
//! central differences of the model. The linearisation of the vehicle differentiates the state
//! derivative about one state; in a small perturbation of that state each tyre's inputs move
//! by O(h), so replacing the model by its expansion changes the differenced derivative by
//! O(h²) (chain rule), while one expansion costs ten model calls instead of two per column.

use super::{TyreForceModel, TyreForces, TyreInput};

/// Number of tyre inputs in the expansion.
const NI: usize = 5;

/// The first-order expansion of a tyre model about `at`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TyreTangent {
    /// The operating point.
    pub at: TyreInput,
    /// The model's forces and moments there.
    pub forces: TyreForces,
    /// ∂(Fx, Fy, Mz)/∂(Fz, κ, α, γ, Vx).
    pub jacobian: [[f64; NI]; 3],
}

fn inputs(t: &TyreInput) -> [f64; NI] {
    [t.fz, t.kappa, t.alpha, t.gamma, t.vx]
}

fn input_of(v: &[f64; NI]) -> TyreInput {
    TyreInput { fz: v[0], kappa: v[1], alpha: v[2], gamma: v[3], vx: v[4] }
}

fn outputs(f: &TyreForces) -> [f64; 3] {
    [f.fx, f.fy, f.mz]
}

impl TyreTangent {
    /// The expansion of `model` about `at`: steps 1e-6·(1 + |input|), as the vehicle's own
    /// linearisation takes.
    pub fn of(model: &dyn TyreForceModel, at: &TyreInput) -> Self {
        let forces = model.forces(at);
        let v0 = inputs(at);
        let mut jacobian = [[0.0; NI]; 3];
        for k in 0..NI {
            let h = 1e-6 * (1.0 + v0[k].abs());
            let (mut vp, mut vm) = (v0, v0);
            vp[k] += h;
            vm[k] -= h;
            let (fp, fm) = (outputs(&model.forces(&input_of(&vp))), outputs(&model.forces(&input_of(&vm))));
            for (r, row) in jacobian.iter_mut().enumerate() {
                row[k] = (fp[r] - fm[r]) / (2.0 * h);
            }
        }
        TyreTangent { at: *at, forces, jacobian }
    }

    /// Fx, Fy and Mz of the expansion at `input` (Mx, My held at the operating point's: the
    /// vehicle model does not use them); exactly the model's forces at the operating point.
    pub fn forces(&self, input: &TyreInput) -> TyreForces {
        let (v, v0) = (inputs(input), inputs(&self.at));
        let mut out = outputs(&self.forces);
        for (r, o) in out.iter_mut().enumerate() {
            for k in 0..NI {
                *o += self.jacobian[r][k] * (v[k] - v0[k]);
            }
        }
        TyreForces { fx: out[0], fy: out[1], mz: out[2], ..self.forces }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tyre::{magic_formula, LinearTyre};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn a_linear_tyre_is_its_own_expansion() {
        // Fy = −Cα·α + Cγ·γ and Fx = Cκ·κ for the linear tyre: the Jacobian is those constants.
        let t = LinearTyre::new(6e4, 8e4, 2e3, 0.4).unwrap();
        let at = TyreInput { fz: 3500.0, kappa: 0.01, alpha: -0.02, gamma: 0.01, vx: 20.0 };
        let tan = TyreTangent::of(&t, &at);
        let far = TyreInput { fz: 3400.0, kappa: -0.02, alpha: 0.03, gamma: -0.02, vx: 25.0 };
        let (a, b) = (tan.forces(&far), t.forces(&far));
        for (x, y) in [(a.fx, b.fx), (a.fy, b.fy), (a.mz, b.mz)] {
            assert!((x - y).abs() <= 1e-6 * (1.0 + y.abs()), "{x} vs {y}");
        }
        assert_eq!(tan.forces(&at), t.forces(&at));
    }

    #[test]
    fn magic_formula_expansion_is_second_order_accurate() {
        let mf = magic_formula("builtin:mf61_205_55r16").unwrap();
        let at = TyreInput { fz: 3800.0, kappa: 0.002, alpha: 0.01, gamma: -0.01, vx: 22.0 };
        let tan = TyreTangent::of(&mf, &at);
        assert_eq!(tan.forces(&at), mf.forces(&at));
        // Error of a first-order expansion falls 4× when the offset halves.
        let err = |s: f64| {
            let d = TyreInput { fz: at.fz + 50.0 * s, kappa: at.kappa + 1e-3 * s, alpha: at.alpha - 2e-3 * s, ..at };
            (tan.forces(&d).fy - mf.forces(&d).fy).abs()
        };
        let (e1, e2) = (err(1.0), err(0.5));
        assert!(e1 > 0.0 && (e1 / e2 - 4.0).abs() < 0.5, "{e1} {e2}");
    }
}
