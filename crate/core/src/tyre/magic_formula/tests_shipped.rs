//! Tests of the shipped default tyre (`data/tyres/mf61_205_55r16.tir`, the ExternData MF 6.1
//! example fit scaled to 205/55 R16): its closed-form cornering stiffness and relaxation length
//! from the published coefficients, passenger-car magnitudes, and the characteristics table of
//! docs/tyre.md (`cargo test -p olley-core --lib tyre::magic_formula::tests_shipped -- --nocapture`).

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use super::*;
use crate::tyre::{resolve_tir, TyreInput, WheelSide};
use crate::vehicle::default::DEFAULT_TIR;

fn shipped() -> MagicFormula {
    MagicFormula::from_tir_text(resolve_tir(DEFAULT_TIR).unwrap()).unwrap()
}

/// MF 6.1 K_yα at γ = 0 and nominal pressure (Pacejka 2012 eq. 4.E25):
/// PKY1·Fz0·sin(PKY4·atan(Fz/(PKY2·Fz0)))·λKyα, with the published PKY1 = −15.324, PKY2 = 1.715,
/// PKY4 = 2.0005, FNOMIN = 4000 N and Olley's LKY = 1.3.
fn ky_published(fz: f64) -> f64 {
    let fz0 = 4000.0;
    -15.324 * fz0 * (2.0005 * (fz / (1.715 * fz0)).atan()).sin() * 1.3
}

fn fy(t: &MagicFormula, fz: f64, alpha: f64) -> f64 {
    t.forces(&TyreInput { fz, kappa: 0.0, alpha, gamma: 0.0, vx: 22.0 }).fy
}

#[test]
fn cornering_stiffness_and_relaxation_length_follow_the_published_coefficients() {
    let t = shipped();
    assert_eq!((t.unloaded_radius(), t.nominal_load()), (0.3165, 4000.0));
    for fz in [2000.0, 3000.0, 4000.0, 6000.0] {
        let k = ky_published(fz);
        assert!(
            (t.cornering_stiffness(fz) + k).abs() < 1e-9 * k.abs(),
            "fz {fz}: {} vs {k}",
            t.cornering_stiffness(fz)
        );
        // The force's own slope: the ply-steer shift SHy moves the curve by ~2 mrad, which
        // changes the slope at α = 0 by well under 1 %.
        let h = 1e-5;
        let fd = (fy(&t, fz, h) - fy(&t, fz, -h)) / (2.0 * h);
        assert!((fd - k).abs() < 0.01 * k.abs(), "fz {fz}: slope {fd} vs {k}");
        // σα = PTY1·sin(2·atan(Fz/(PTY2·Fz0)))·R0 with PTY1 = PTY2 = 1.8 and R0 = 0.3165 m.
        let x = fz / (1.8 * 4000.0);
        let sigma = 1.8 * (2.0 * x.atan()).sin() * 0.3165;
        assert!((t.relaxation_length(fz) - sigma).abs() < 1e-12, "fz {fz}");
    }
}

#[test]
fn shipped_file_has_passenger_car_magnitudes() {
    let t = shipped();
    let c = t.cornering_stiffness(4000.0);
    let mu = peak(&t, 4000.0).0 / 4000.0;
    let sigma = t.relaxation_length(4000.0);
    println!("C_alpha(4 kN) = {c:.0} N/rad, mu_y = {mu:.3}, sigma = {sigma:.3} m");
    // A 205/55 R16 near 4 kN: C_α 60–80 kN/rad, μy about 0.85–1.1, σα 0.4–0.6 m.
    assert!((60e3..80e3).contains(&c), "{c}");
    assert!((0.85..1.1).contains(&mu), "{mu}");
    assert!((0.4..0.6).contains(&sigma), "{sigma}");
    // A left-side fit with ply steer and conicity: free rolling pushes, opposite on the right.
    let right = shipped().on_side(WheelSide::Right);
    let (l, r) = (fy(&t, 4000.0, 0.0), fy(&right, 4000.0, 0.0));
    assert!(l.abs() > 10.0 && (l + r).abs() < 1e-9, "{l} {r}");
}

/// Mean of the peak |Fy| (N) over both slip directions and the mean slip angle (rad) of the
/// peaks, from a 0.1 mrad scan of α in (0, 0.5] rad.
fn peak(t: &MagicFormula, fz: f64) -> (f64, f64) {
    let mut out = (0.0, 0.0);
    for sign in [1.0, -1.0] {
        let (mut best, mut at) = (0.0f64, 0.0);
        for i in 1..=5000 {
            let a = sign * 1e-4 * i as f64;
            let f = t.pure_lateral(fz, a, 0.0).abs();
            if f > best {
                (best, at) = (f, a.abs());
            }
        }
        out = (out.0 + 0.5 * best, out.1 + 0.5 * at);
    }
    out
}

#[test]
fn characteristics_table() {
    let t = shipped();
    let h = 1e-5;
    println!("| at Fz | C_α (kN/rad) | peak |Fy| (N) / μy | α at the peak (deg) | trail (mm) | Fy, Mz at zero slip (N, N·m) |");
    for fz in [2000.0, 3000.0, 4000.0, 6000.0] {
        let (p, a) = peak(&t, fz);
        let at = |alpha: f64| t.forces(&TyreInput { fz, kappa: 0.0, alpha, gamma: 0.0, vx: 22.0 });
        let (fp, fm) = (at(h), at(-h));
        // Pneumatic trail at α → 0 (Mz ≈ −t·Fy) from the slopes, so the zero-slip offsets cancel.
        let trail = -(fp.mz - fm.mz) / (fp.fy - fm.fy);
        let z = at(0.0);
        println!(
            "| {:.0} kN | {:.1} | {:.0} / {:.3} | {:.1} | {:.1} | {:.1}, {:.2} |",
            fz / 1e3,
            t.cornering_stiffness(fz) / 1e3,
            p,
            p / fz,
            a.to_degrees(),
            1e3 * trail,
            z.fy,
            z.mz
        );
        assert!(p > 0.0 && trail > 0.0 && trail < 0.1);
    }
    let fz = 4000.0;
    let kx = (t.pure_longitudinal(fz, h, 0.0) - t.pure_longitudinal(fz, -h, 0.0)) / (2.0 * h);
    let mux = (1..=1000).map(|i| t.pure_longitudinal(fz, 1e-3 * i as f64, 0.0)).fold(0.0f64, f64::max) / fz;
    let g = 1e-4;
    let camber = -(fy_gamma(&t, fz, g) - fy_gamma(&t, fz, -g)) / (2.0 * g);
    println!(
        "at 4 kN: Kx = {:.1}·Fz ({:.0} kN), μx = {mux:.3}, camber stiffness −∂Fy/∂γ = {:.2} kN/rad, σα = {:.3} m",
        kx / fz,
        kx / 1e3,
        camber / 1e3,
        t.relaxation_length(fz)
    );
    assert!(kx > 0.0 && mux > 0.5);
}

fn fy_gamma(t: &MagicFormula, fz: f64, gamma: f64) -> f64 {
    t.forces(&TyreInput { fz, kappa: 0.0, alpha: 0.0, gamma, vx: 22.0 }).fy
}
