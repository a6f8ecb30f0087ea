//! The characteristic curves of a `.tir` tyre, for checking an imported file against its
//! supplier's plots: pure lateral force Fy(α) at κ = 0 and pure longitudinal force Fx(κ) at
//! α = 0, γ = 0, at 0.5, 1 and 1.5 × the scaled nominal load FNOMIN·LFZO, steady state, on a
//! left wheel, in the ISO-W axes of docs/tyre.md (α > 0 gives Fy < 0).

use crate::tyre::magic_formula::MagicFormula;
use crate::tyre::{resolve_tir, TyreForceModel, TyreInput};
use crate::{OlleyError, Result};
use serde::Serialize;

/// Load multiples of the scaled nominal load the curves are drawn at.
pub const LOAD_FACTORS: [f64; 3] = [0.5, 1.0, 1.5];
/// Slip-angle range of Fy(α) (rad, ±15°).
pub const ALPHA_MAX: f64 = 15.0 * std::f64::consts::PI / 180.0;
/// Slip-ratio range of Fx(κ).
pub const KAPPA_MAX: f64 = 0.3;
/// Forward speed of the evaluation (m/s); enters only the rolling-resistance moment.
const SPEED: f64 = 20.0;

/// Fy(α) and Fx(κ) at each of `LOAD_FACTORS`: `fy_n[i][j]` is the lateral force (N) at load
/// `fz_n[i]` and slip angle `alpha_rad[j]`, `fx_n[i][j]` the longitudinal force at `kappa[j]`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TyreCurves {
    pub fz_n: Vec<f64>,
    pub alpha_rad: Vec<f64>,
    pub fy_n: Vec<Vec<f64>>,
    pub kappa: Vec<f64>,
    pub fx_n: Vec<Vec<f64>>,
    /// The model's warnings for the file (missing coefficients, unknown keys, …).
    pub warnings: Vec<String>,
}

/// The curves of the `.tir` text `tir` (or `builtin:<name>`) with `points` (≥ 3, odd rounds up)
/// samples per curve over α ∈ [−`ALPHA_MAX`, +`ALPHA_MAX`] and κ ∈ [−`KAPPA_MAX`,
/// +`KAPPA_MAX`], at the file's INFLPRES unless `pressure` (Pa) is given. A file the reader
/// refuses is its `Parse` error.
pub fn tyre_curves(tir: &str, pressure: Option<f64>, points: usize) -> Result<TyreCurves> {
    let mut model = MagicFormula::from_tir_text(resolve_tir(tir)?)?;
    if let Some(p) = pressure {
        model = model.with_pressure(p)?;
    }
    if points < 3 {
        return Err(OlleyError::invalid_argument("tyre curves need at least 3 points"));
    }
    // An odd count puts a sample at zero slip.
    let n = points | 1;
    let grid = |max: f64| -> Vec<f64> { (0..n).map(|i| max * (2.0 * i as f64 / (n - 1) as f64 - 1.0)).collect() };
    let (alpha, kappa) = (grid(ALPHA_MAX), grid(KAPPA_MAX));
    let fz: Vec<f64> = LOAD_FACTORS.iter().map(|k| k * model.nominal_load()).collect();
    let at = |fz: f64, kappa: f64, alpha: f64| model.forces(&TyreInput { fz, kappa, alpha, gamma: 0.0, vx: SPEED });
    let fy = fz.iter().map(|&f| alpha.iter().map(|&a| at(f, 0.0, a).fy).collect()).collect();
    let fx = fz.iter().map(|&f| kappa.iter().map(|&k| at(f, k, 0.0).fx).collect()).collect();
    Ok(TyreCurves { fz_n: fz, alpha_rad: alpha, fy_n: fy, kappa, fx_n: fx, warnings: model.warnings().to_vec() })
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    const MF62: &str = include_str!("../tyre/magic_formula/testdata/teasit_fsae_mf62_left.tir");
    /// Symmetric (no force at zero slip), so the zero-slip samples are exactly zero.
    const PAC2002: &str = include_str!("../tyre/magic_formula/testdata/chrono_pac2002_205_55r16_symmetric.tir");

    #[test]
    fn curves_are_the_models_forces_at_the_three_loads() {
        let c = tyre_curves(PAC2002, None, 40).unwrap();
        // 40 rounds up to 41 samples; the loads are 0.5, 1 and 1.5 × FNOMIN = 4000 N.
        assert_eq!((c.alpha_rad.len(), c.kappa.len()), (41, 41));
        assert_eq!(c.fz_n, vec![2000.0, 4000.0, 6000.0]);
        assert_eq!((c.alpha_rad[0], c.alpha_rad[20], c.alpha_rad[40]), (-ALPHA_MAX, 0.0, ALPHA_MAX));
        let m = MagicFormula::from_tir_text(PAC2002).unwrap();
        for (i, &fz) in c.fz_n.iter().enumerate() {
            for j in [0, 7, 20, 33, 40] {
                let a = c.alpha_rad[j];
                assert_eq!(c.fy_n[i][j], m.forces(&TyreInput { fz, kappa: 0.0, alpha: a, gamma: 0.0, vx: 20.0 }).fy);
                let k = c.kappa[j];
                assert_eq!(c.fx_n[i][j], m.forces(&TyreInput { fz, kappa: k, alpha: 0.0, gamma: 0.0, vx: 20.0 }).fx);
            }
            // ISO-W signs: α > 0 pushes to −y, driving slip pushes forward; the symmetric file
            // is zero at zero slip.
            assert!(c.fy_n[i][40] < 0.0 && c.fy_n[i][0] > 0.0 && c.fy_n[i][20] == 0.0);
            assert!(c.fx_n[i][40] > 0.0 && c.fx_n[i][0] < 0.0 && c.fx_n[i][20] == 0.0);
        }
        // More load, more peak force.
        let peak = |v: &Vec<f64>| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(peak(&c.fy_n[0]) < peak(&c.fy_n[1]) && peak(&c.fy_n[1]) < peak(&c.fy_n[2]));
    }

    #[test]
    fn a_published_mf62_file_gives_finite_curves_and_its_warnings() {
        let c = tyre_curves(MF62, Some(90e3), 11).unwrap();
        assert!(c.fy_n.iter().chain(&c.fx_n).flatten().all(|x| x.is_finite()));
        assert!(c.warnings.iter().any(|w| w.contains("FZMAX")), "{:?}", c.warnings);
        assert!(tyre_curves("[MODEL]\nFITTYP = 7\n", None, 11).unwrap_err().to_string().contains("FITTYP"));
        assert!(tyre_curves(MF62, Some(-1.0), 11).is_err());
        assert!(tyre_curves(MF62, None, 2).is_err());
    }
}
