//! Tests of the Magic Formula against its own closed forms (peak, slope, trail), symmetry,
//! combined-slip bounds and robustness. Expected values are computed here from the coefficients
//! with independent code, never copied from the model's output.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use super::*;
use crate::tyre::{from_spec, resolve_tir, TyreInput};
use crate::tyre::{TyreModel, TyreSpec};

/// A symmetric MF 5.2 / PAC2002 205/55 R16 set (Project Chrono coefficients; header of the file):
/// its closed forms are simple because free rolling gives no force.
pub(super) const PAC2002: &str = include_str!("testdata/chrono_pac2002_205_55r16_symmetric.tir");

fn pac2002() -> MagicFormula {
    MagicFormula::from_tir_text(PAC2002).unwrap()
}

fn tir() -> TirFile {
    TirFile::parse(PAC2002).unwrap()
}

fn f(t: &MagicFormula, fz: f64, kappa: f64, alpha: f64, gamma: f64) -> TyreForces {
    t.forces(&TyreInput { fz, kappa, alpha, gamma, vx: 22.0 })
}

/// Analytic K_y (Pacejka 2006 eq. 4.E25), written out from the file's numbers.
fn ky_analytic(fz: f64, fnomin: f64, pky1: f64, pky2: f64, lfzo: f64, lky: f64) -> f64 {
    let fz0 = fnomin * lfzo;
    pky1 * fz0 * (2.0 * (fz / (pky2 * fz0)).atan()).sin() * lky
}

#[test]
fn pac2002_file_has_passenger_car_magnitudes() {
    let t = pac2002();
    let c = t.cornering_stiffness(4000.0);
    let mu = t.pure_lateral(4000.0, 0.3, 0.0).abs().max(t.pure_lateral(4000.0, 0.15, 0.0).abs()) / 4000.0;
    let sigma = t.relaxation_length(4000.0);
    println!("C_alpha(4 kN) = {c:.0} N/rad, mu_y ~ {mu:.3}, sigma = {sigma:.3} m");
    assert!((60e3..80e3).contains(&c), "{c}");
    assert!((1.0..1.1).contains(&mu), "{mu}");
    assert!((0.4..0.6).contains(&sigma), "{sigma}");
    assert_eq!(t.unloaded_radius(), 0.3165);
    assert_eq!(t.vertical_stiffness(), Some(220e3));
}

#[test]
fn cornering_stiffness_matches_formula_and_finite_difference() {
    let mut file = tir();
    for lky in [1.0, 0.8] {
        file.set_number("SCALING_COEFFICIENTS", "LKY", lky);
        let t = MagicFormula::from_tir(&file).unwrap();
        for fz in [1000.0, 2500.0, 4000.0, 6000.0, 8000.0] {
            let h = 1e-6;
            let fd = (t.pure_lateral(fz, h, 0.0) - t.pure_lateral(fz, -h, 0.0)) / (2.0 * h);
            let k = ky_analytic(fz, 4000.0, -21.92, 2.0012, 1.0, lky);
            assert!((fd - k).abs() < 1e-5 * k.abs(), "fz {fz}: fd {fd} vs {k}");
            assert!((t.cornering_stiffness(fz) + k).abs() < 1e-9 * k.abs());
            // The combined model at κ = 0 has the same slope.
            let fdc = (f(&t, fz, 0.0, h, 0.0).fy - f(&t, fz, 0.0, -h, 0.0).fy) / (2.0 * h);
            assert!((fdc - k).abs() < 1e-5 * k.abs());
        }
    }
}

/// Solves x − E·(x − atan x) = tan(π/(2C)) for x (the MF argument at the peak) by bisection.
fn peak_argument(c: f64, e: f64) -> f64 {
    let target = (std::f64::consts::PI / (2.0 * c)).tan();
    let (mut lo, mut hi) = (0.0f64, 1e3f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid - e * (mid - mid.atan()) < target {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn lateral_peak_is_mu_fz_at_the_predicted_slip_angle() {
    let t = pac2002();
    let c = t.coefficients();
    for fz in [2000.0, 4000.0, 6000.0] {
        let dfz = (fz - 4000.0) / 4000.0;
        let d = (c.pdy1 + c.pdy2 * dfz) * fz;
        let e = c.pey1 + c.pey2 * dfz;
        let b = ky_analytic(fz, 4000.0, c.pky1, c.pky2, 1.0, 1.0) / (c.pcy1 * d);
        let alpha_peak = peak_argument(c.pcy1, e) / b.abs();
        // Golden-section search of |Fy| on (0, 0.5 rad), independent of the formula above.
        let (mut a, mut bb) = (1e-4, 0.5);
        let g = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..200 {
            let (x1, x2) = (bb - g * (bb - a), a + g * (bb - a));
            if t.pure_lateral(fz, x1, 0.0).abs() > t.pure_lateral(fz, x2, 0.0).abs() {
                bb = x2
            } else {
                a = x1
            }
        }
        let found = 0.5 * (a + bb);
        let peak = t.pure_lateral(fz, found, 0.0);
        println!("Fz {fz}: peak {peak:.1} N at {:.4} rad; analytic D {d:.1} at {alpha_peak:.4}", found);
        assert!((peak.abs() - d).abs() < 1e-6 * d, "peak {peak} vs D {d}");
        assert!(peak < 0.0, "positive slip angle gives negative Fy");
        assert!((found - alpha_peak).abs() < 1e-4, "{found} vs {alpha_peak}");
    }
}

#[test]
fn fy_and_mz_are_odd_under_mirroring() {
    let t = pac2002();
    for fz in [1500.0, 4000.0, 7000.0] {
        for alpha in [0.0, 0.003, 0.02, 0.08, 0.3, 1.2] {
            for gamma in [0.0, 0.01, -0.05] {
                for kappa in [0.0, 0.05, -0.3] {
                    let p = f(&t, fz, kappa, alpha, gamma);
                    let m = f(&t, fz, kappa, -alpha, -gamma);
                    let tol = 1e-9 * (1.0 + p.fy.abs());
                    assert!((p.fy + m.fy).abs() < tol, "Fy {fz} {alpha} {gamma} {kappa}: {p:?} {m:?}");
                    assert!((p.mz + m.mz).abs() < 1e-9 * (1.0 + p.mz.abs()), "Mz {p:?} {m:?}");
                    assert!((p.fx - m.fx).abs() < 1e-9 * (1.0 + p.fx.abs()), "Fx {p:?} {m:?}");
                }
            }
        }
        assert_eq!(f(&t, fz, 0.0, 0.0, 0.0), TyreForces::default(), "free rolling gives no force");
    }
}

#[test]
fn combined_slip_never_increases_grip_and_reduces_fy_with_kappa() {
    let t = pac2002();
    for fz in [2000.0, 4000.0, 6500.0] {
        let dfz = (fz - 4000.0) / 4000.0;
        let c = t.coefficients();
        let dy = (c.pdy1 + c.pdy2 * dfz) * fz;
        let dx = (c.pdx1 + c.pdx2 * dfz) * fz;
        for alpha in [0.01, 0.05, 0.12, 0.4] {
            for sign in [1.0, -1.0] {
                let mut prev = f64::INFINITY;
                for i in 0..=100 {
                    let kappa = sign * i as f64 * 0.01;
                    let r = f(&t, fz, kappa, alpha, 0.0);
                    assert!(r.fy.abs() <= prev + 1e-9, "|Fy| grew at κ {kappa}, α {alpha}");
                    assert!(r.fy.abs() <= dy * (1.0 + 1e-12) && r.fx.abs() <= dx * (1.0 + 1e-12));
                    prev = r.fy.abs();
                }
                assert!(prev < 0.7 * t.pure_lateral(fz, alpha, 0.0).abs(), "no reduction at |κ| = 1");
            }
        }
        // And Fx falls with slip angle.
        let fx0 = f(&t, fz, 0.08, 0.0, 0.0).fx;
        let fx1 = f(&t, fz, 0.08, 0.1, 0.0).fx;
        assert!(fx0 > 0.0 && fx1 < fx0, "{fx0} {fx1}");
    }
}

#[test]
fn aligning_moment_trail_at_small_slip() {
    // α → 0, γ = 0: Mz/(−Fy) → Dt = QDZ1·(1 + QDZ2·dfz)·R0·Fz/Fz0 (Mzr vanishes for this file).
    let t = pac2002();
    let c = t.coefficients();
    for fz in [2000.0, 4000.0, 6000.0] {
        let dfz = (fz - 4000.0) / 4000.0;
        let trail = c.qdz1 * (1.0 + c.qdz2 / c.qdz1 * dfz) * 0.3165 * fz / 4000.0;
        let r = f(&t, fz, 0.0, 1e-5, 0.0);
        assert!(r.mz > 0.0, "aligning moment turns the wheel towards its path");
        assert!((r.mz / -r.fy - trail).abs() < 1e-6, "{} vs {trail}", r.mz / -r.fy);
        println!("Fz {fz}: pneumatic trail {:.1} mm", 1e3 * trail);
    }
    // Past the peak the trail collapses: Mz peaks then falls.
    let small = f(&t, 4000.0, 0.0, 0.03, 0.0).mz;
    let large = f(&t, 4000.0, 0.0, 0.3, 0.0).mz;
    assert!(large.abs() < small, "{small} {large}");
}

#[test]
fn zero_load_and_bad_inputs_give_finite_forces() {
    let t = pac2002();
    for fz in [0.0, -100.0, f64::NAN, f64::NEG_INFINITY] {
        assert_eq!(f(&t, fz, 0.1, 0.1, 0.1), TyreForces::default());
    }
    let wild = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300, 0.0, 1e-300];
    for &fz in &[1e-300, 1e-3, 4000.0, 1e9, f64::INFINITY] {
        for &x in &wild {
            for &y in &wild {
                let r = f(&t, fz, x, y, x);
                assert!(r.fx.is_finite() && r.fy.is_finite() && r.mz.is_finite(), "fz {fz} x {x} y {y}: {r:?}");
            }
        }
        assert!(t.cornering_stiffness(fz).is_finite() && t.relaxation_length(fz) > 0.0);
    }
    assert_eq!(t.cornering_stiffness(0.0), 0.0);
}

#[test]
fn relaxation_length_is_positive_and_follows_pty() {
    let t = pac2002();
    let c = t.coefficients();
    for fz in [0.0, 100.0, 1000.0, 4000.0, 9000.0, 1e6, f64::NAN] {
        assert!(t.relaxation_length(fz) > 0.0, "{fz}");
    }
    let expect = c.pty1 * (2.0 * (3000.0f64 / (c.pty2 * 4000.0)).atan()).sin() * 0.3165;
    assert!((t.relaxation_length(3000.0) - expect).abs() < 1e-12);
    // Without PTY1: documented estimate 1.5·R0 at nominal load.
    let mut file = tir();
    file.set_number("LATERAL_COEFFICIENTS", "PTY1", 0.0);
    let est = MagicFormula::from_tir(&file).unwrap();
    assert!((est.relaxation_length(4000.0) - 1.5 * 0.3165).abs() < 1e-12);
    assert!(est.relaxation_length(1.0) > 0.0);
}

#[test]
fn scaling_factors_act() {
    let mut file = tir();
    file.set_number("SCALING_COEFFICIENTS", "LMUY", 0.5);
    let half = MagicFormula::from_tir(&file).unwrap();
    let full = pac2002();
    // Peak halves; slope (λKy unchanged) stays.
    let pk =
        |t: &MagicFormula| (1..400).map(|i| t.pure_lateral(4000.0, i as f64 * 1e-3, 0.0).abs()).fold(0.0, f64::max);
    assert!((pk(&half) / pk(&full) - 0.5).abs() < 1e-3);
    assert!((half.cornering_stiffness(4000.0) - full.cornering_stiffness(4000.0)).abs() < 1e-6);
}

#[test]
fn round_trip_keeps_the_model() {
    let file = tir();
    let back = TirFile::parse(&file.to_tir_string()).unwrap();
    assert_eq!(MagicFormula::from_tir(&back).unwrap(), pac2002());
    let c = pac2002().coefficients().clone();
    assert_eq!((c.pky1, c.pdy1, c.qbz1, c.rbx1, c.lmuy), (-21.92, 1.0489, 10.904, 14.927, 1.0));
    assert_eq!(c.ssz1, 0.0);
}

#[test]
fn units_are_converted_and_bad_files_rejected() {
    let si = pac2002();
    let text = PAC2002
        .replace("LENGTH                   = 'meter'", "LENGTH = 'mm'")
        .replace("FORCE                    = 'newton'", "FORCE = 'kN'")
        .replace("UNLOADED_RADIUS          = 0.3165", "UNLOADED_RADIUS = 316.5")
        .replace("FNOMIN                   = 4000 ", "FNOMIN = 4 ")
        .replace("FZMIN                    = 200", "FZMIN = 0.2")
        .replace("FZMAX                    = 10000", "FZMAX = 10")
        .replace("VERTICAL_STIFFNESS       = 220000", "VERTICAL_STIFFNESS = 0.22"); // kN/mm
    let conv = MagicFormula::from_tir_text(&text).unwrap();
    assert!((conv.unloaded_radius() - 0.3165).abs() < 1e-15 && (conv.nominal_load() - 4000.0).abs() < 1e-9);
    assert!((conv.vertical_stiffness().unwrap() - 220e3).abs() < 1e-6);
    let (a, b) = (f(&si, 3000.0, 0.02, 0.05, 0.01), f(&conv, 3000.0, 0.02, 0.05, 0.01));
    assert!((a.fy - b.fy).abs() < 1e-9 * a.fy.abs() && (a.mz - b.mz).abs() < 1e-9 * a.mz.abs());

    let base = PAC2002;
    let bad = |from: &str, to: &str| -> String {
        assert!(base.contains(from), "{from}");
        match MagicFormula::from_tir_text(&base.replace(from, to)) {
            Err(OlleyError::Parse { message, .. }) => message,
            other => panic!("{to}: expected a parse error, got {other:?}"),
        }
    };
    assert!(bad("PKY1                     = -21.92", "PKY1 = 21.92").contains("PKY1"));
    assert!(bad("PDY1                     = 1.0489", "").contains("PDY1 (missing)"));
    assert!(bad("ANGLE                    = 'radian'", "ANGLE = 'degree'").contains("ANGLE"));
    assert!(bad("PROPERTY_FILE_FORMAT     = 'PAC2002'", "FITTYP = 63").contains("FITTYP = 63"));
    assert!(bad("PROPERTY_FILE_FORMAT     = 'PAC2002'", "PROPERTY_FILE_FORMAT = 'FIALA'").contains("FIALA"));
    assert!(bad("PCY1                     = 1.3507", "PCY1 = 'x'").contains("PCY1 must be a number"));
    assert!(bad("PCY1                     = 1.3507", "PCY1 = 1,35").contains("PCY1"));
    assert!(bad("FNOMIN                   = 4000", "FNOMIN = 0").contains("FNOMIN"));
}

#[test]
fn from_spec_builds_both_models() {
    let spec = |model| TyreSpec {
        model,
        unloaded_radius: 0.3165,
        vertical_stiffness: 220e3,
        vertical_damping: 100.0,
        inflation_pressure: None,
    };
    let builtin = crate::vehicle::default::DEFAULT_TIR;
    let mf = from_spec(&spec(TyreModel::MagicFormula { tir: builtin.into() })).unwrap();
    let parsed = MagicFormula::from_tir_text(resolve_tir(builtin).unwrap()).unwrap();
    assert!((mf.cornering_stiffness(4000.0) - parsed.cornering_stiffness(4000.0)).abs() < 1e-9);
    let text = resolve_tir(builtin).unwrap().to_string();
    let inline = from_spec(&spec(TyreModel::MagicFormula { tir: text })).unwrap();
    assert_eq!(inline.cornering_stiffness(3000.0), mf.cornering_stiffness(3000.0));
    assert!(matches!(
        from_spec(&spec(TyreModel::MagicFormula { tir: "builtin:nope".into() })),
        Err(OlleyError::Validation { .. })
    ));
    let lin = TyreModel::Linear {
        cornering_stiffness: 6e4,
        longitudinal_stiffness: 8e4,
        camber_stiffness: 3e3,
        relaxation_length: 0.5,
    };
    assert_eq!(from_spec(&spec(lin)).unwrap().cornering_stiffness(1.0), 6e4);
    let default = crate::vehicle::default::default_vehicle();
    assert!(from_spec(&default.front.wheel.tyre).is_ok() && from_spec(&default.rear.wheel.tyre).is_ok());
}

#[test]
fn docs_list_every_coefficient() {
    let doc = include_str!("../../../../../docs/tyre.md");
    for (key, _, _) in MfCoefficients::TABLE {
        assert!(doc.contains(&format!("`{key}`")), "docs/tyre.md does not list {key}");
    }
}
