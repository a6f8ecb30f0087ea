//! MF 6.1 / 6.2 tests. Expected values were computed step by step from the published equations
//! (Pacejka 2012 eqs. 4.E1–4.E78 with every ζ = 1; Mx from the MF-Tyre 6.2 equation manual, My
//! from Pacejka 2012 eq. A48) by a separate script written for these tests, not by this code; the
//! intermediate values are listed so that each can be checked by hand. The file is
//! `testdata/synthetic_mf61_left.tir` (synthetic coefficients, TYRESIDE LEFT, NOMPRES 220 kPa).

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use super::*;
use crate::tyre::{TyreInput, TyreModel, TyreSpec, WheelSide};

const MF61: &str = include_str!("testdata/synthetic_mf61_left.tir");
const MF62: &str = include_str!("testdata/synthetic_mf62_left.tir");
/// Published MF 6.1 and MF 6.2 fits (FSAE tyres, MIT licence; provenance in each file's header).
const PUB61: &str = include_str!("testdata/teasit_fsae_mf61_left.tir");
const PUB62: &str = include_str!("testdata/teasit_fsae_mf62_left.tir");

fn mf61() -> MagicFormula {
    MagicFormula::from_tir_text(MF61).unwrap()
}

fn at(t: &MagicFormula, fz: f64, kappa: f64, alpha: f64, gamma: f64, vx: f64) -> TyreForces {
    t.forces(&TyreInput { fz, kappa, alpha, gamma, vx })
}

fn close(got: f64, want: f64, what: &str) {
    assert!((got - want).abs() <= 1e-9 * want.abs().max(1.0), "{what}: got {got}, want {want}");
}

#[test]
fn mf61_pure_lateral_with_camber_matches_hand_computation() {
    // Fz = 3000 N (dfz = −0.25), α = 0.05 rad, κ = 0, γ = 0.02 rad, p = NOMPRES (dpi = 0):
    // Kyα = −44680.6135 N/rad, SHy = −1.61172e-3, SVy = −49.1938 N, Fy0 = −1907.8518 N,
    // Fy0(γ = 0) = −1876.3284 N; Gxα = 0.828813 on Fx0 = −4.49609 N;
    // t = 12.5867 mm, Mzr = −0.321332 N·m, s = −2.90730 mm.
    let f = at(&mf61(), 3000.0, 0.0, 0.05, 0.02, 20.0);
    close(f.fy, -1907.8517972010227, "Fy");
    close(f.fx, -3.72641637549782, "Fx");
    close(f.mz, 23.306335783535513, "Mz");
    close(f.mx, -31.67606741536811, "Mx");
    close(f.my, -8.718745513178433, "My");
    close(mf61().cornering_stiffness(3000.0), 45013.23920260853, "C_alpha at γ = 0");
}

#[test]
fn mf61_pure_longitudinal_matches_hand_computation() {
    // Fz = 3000 N, κ = 0.05, α = γ = 0: Kxκ = 60673.153 N, Fx0 = 2401.7985 N; the κ-induced side
    // force SVyκ = 138.461 N adds to Gyκ·Fy0 = 0.849031 × 74.0818 N.
    let f = at(&mf61(), 3000.0, 0.05, 0.0, 0.0, 20.0);
    close(f.fx, 2401.798530602933, "Fx");
    close(f.fy, 201.3590201119316, "Fy");
    close(f.mz, 8.56858017648438, "Mz");
    close(f.mx, -6.541710718276292, "Mx");
}

#[test]
fn mf61_combined_slip_matches_hand_computation() {
    // Fz = 3000 N, κ = 0.05, α = 0.05, γ = 0.02: Gxα = 0.856068, Gyκ = 0.863516,
    // SVyκ = 28.6084 N, t = 4.92293 mm, Mzr = −0.207431 N·m, s = −2.03096 mm.
    let f = at(&mf61(), 3000.0, 0.05, 0.05, 0.02, 20.0);
    close(f.fx, 2056.1026175777324, "Fx");
    close(f.fy, -1618.851435734497, "Fy");
    close(f.mz, 3.5930346217774334, "Mz");
    close(f.mx, -30.595937571644672, "Mx");
    close(f.my, -8.718745513178433, "My");
}

#[test]
fn mf61_non_nominal_pressure_matches_hand_computation() {
    // Fz = 5500 N (dfz = 0.375), κ = −0.08, α = −0.1, γ = −0.03, Vx = 25 m/s, p = 250 kPa
    // (dpi = 0.136364): Kxκ = 121443.39 N, Fx0 = −5259.5856 N, Kyα = −54226.895 N/rad,
    // Fy0 = 4272.0576 N, Gxα = 0.647741, Gyκ = 0.871765, SVyκ = −22.2607 N, t = −4.88387 mm,
    // Mzr = 1.21043 N·m, s = 14.1035 mm; My with (p/p0)^QSY8 and (Fz/Fz0)^QSY7.
    let t = mf61().with_pressure(250e3).unwrap();
    let f = at(&t, 5500.0, -0.08, -0.1, -0.03, 25.0);
    close(f.fx, -3406.846804289774, "Fx");
    close(f.fy, 3701.967835029617, "Fy");
    close(f.mz, -29.128680243484858, "Mz");
    close(f.mx, 58.30591795781779, "Mx");
    close(f.my, -15.40448402297928, "My");
    // The pressure changes the forces, and bad pressures are refused.
    assert!((at(&mf61(), 5500.0, -0.08, -0.1, -0.03, 25.0).fy - f.fy).abs() > 1.0);
    for p in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(mf61().with_pressure(p).is_err(), "{p}");
    }
}

#[test]
fn mf62_adds_the_qsx12_to_qsx14_overturning_terms() {
    // Same point as the combined-slip test; QSX12 = 0.05, QSX13 = 0.02, QSX14 = −0.1 add
    // R0·(Fy·(QSX13 + QSX14·|γ|) − Fz·QSX12·γ·|γ|) to Mx. Forces are those of MF 6.1.
    let t = MagicFormula::from_tir_text(MF62).unwrap();
    assert_eq!(t.fit_type(), FitType::Mf62);
    let f = at(&t, 3000.0, 0.05, 0.05, 0.02, 20.0);
    close(f.fy, -1618.851435734497, "Fy");
    close(f.mx, -39.74992622349444, "Mx");
}

#[test]
fn mf6_slip_stiffnesses_match_their_closed_forms_with_pressure() {
    // At a non-nominal pressure: Kyα against eq. 4.E25 written out here, and the central
    // difference of the full model's Fx at the origin of the shifted curve (κ = −SHx) against
    // Kxκ of eq. 4.E15.
    let t = mf61().with_pressure(250e3).unwrap();
    let c = t.coefficients().clone();
    let dpi = (250e3 - 220e3) / 220e3;
    for fz in [1500.0, 4000.0, 7000.0] {
        let fz0 = 4000.0;
        let dfz = (fz - fz0) / fz0;
        let kya = c.pky1
            * fz0
            * (1.0 + c.ppy1 * dpi)
            * (c.pky4 * ((fz / fz0) / (c.pky2 * (1.0 + c.ppy2 * dpi))).atan()).sin();
        close(t.lateral_slip_stiffness(fz, 0.0), kya, "Kya closed form");
        let kxk = fz * (c.pkx1 + c.pkx2 * dfz) * (c.pkx3 * dfz).exp() * (1.0 + c.ppx1 * dpi + c.ppx2 * dpi * dpi);
        // Slope of Fx at κ = −SHx (the origin of the shifted curve), α = γ = 0.
        let shx = c.phx1 + c.phx2 * dfz;
        let h = 1e-6;
        let fx = |k: f64| t.pure_longitudinal(fz, k, 0.0);
        let fd = (fx(-shx + h) - fx(-shx - h)) / (2.0 * h);
        assert!((fd - kxk).abs() < 1e-5 * kxk, "Kx {fd} vs {kxk}");
    }
}

#[test]
fn a_left_file_on_a_right_wheel_is_mirrored() {
    let left = mf61();
    let right = mf61().on_side(WheelSide::Right);
    assert_eq!(left.clone().on_side(WheelSide::Left), left);
    for (k, a, g) in [(0.0, 0.0, 0.0), (0.05, 0.05, 0.02), (-0.1, -0.2, 0.05)] {
        let l = at(&left, 4000.0, k, -a, -g, 20.0);
        let r = at(&right, 4000.0, k, a, g, 20.0);
        assert_eq!((r.fx, r.fy, r.mz, r.mx, r.my), (l.fx, -l.fy, -l.mz, -l.mx, l.my));
    }
    // The file is asymmetric: free rolling gives a side force (conicity/ply steer), opposite on
    // the two sides.
    let (l0, r0) = (at(&left, 4000.0, 0.0, 0.0, 0.0, 20.0), at(&right, 4000.0, 0.0, 0.0, 0.0, 20.0));
    assert!(l0.fy.abs() > 10.0 && (l0.fy + r0.fy).abs() < 1e-12, "{l0:?} {r0:?}");
}

#[test]
fn forces_are_finite_over_the_whole_operating_range() {
    // α ∈ [−0.3, 0.3] rad, κ ∈ [−0.5, 0.5], γ ∈ [−0.1, 0.1] rad, Fz ∈ [0.2, 2]·FNOMIN, both
    // sides, three pressures, the synthetic and the published MF 6.1 and 6.2 files, the shipped file and
    // the MF 5.2 fixture.
    let files = [
        MF61,
        MF62,
        PUB61,
        PUB62,
        crate::tyre::resolve_tir(crate::vehicle::default::DEFAULT_TIR).unwrap(),
        super::tests::PAC2002,
    ];
    for text in files {
        for side in [WheelSide::Left, WheelSide::Right] {
            for p in [180e3, 220e3, 300e3] {
                let t = MagicFormula::from_tir_text(text).unwrap().on_side(side).with_pressure(p).unwrap();
                let fnom = t.fnomin;
                for i in 0..=9 {
                    let fz = fnom * (0.2 + 0.2 * i as f64);
                    for a in -6..=6 {
                        for k in -5..=5 {
                            for g in -2..=2 {
                                let f = at(&t, fz, 0.1 * k as f64, 0.05 * a as f64, 0.05 * g as f64, 25.0);
                                assert!(
                                    [f.fx, f.fy, f.mz, f.mx, f.my].iter().all(|x| x.is_finite()),
                                    "fz {fz} a {a} k {k} g {g}: {f:?}"
                                );
                                assert!(f.fx.abs() < 3.0 * fz && f.fy.abs() < 3.0 * fz, "{f:?}");
                            }
                        }
                    }
                }
                assert!(t.relaxation_length(fnom) > 0.05 && t.relaxation_length(fnom) < 2.0);
            }
        }
    }
}

fn err(text: &str) -> String {
    match MagicFormula::from_tir_text(text) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("expected an error"),
    }
}

#[test]
fn hostile_loads_are_typed_errors_not_panics() {
    // A nominal load above FZMAX, by FNOMIN or by LFZO, names the keys and their lines.
    let big = MF61.replace("FNOMIN                   = 4000", "FNOMIN                   = 300000");
    let e = err(&big);
    assert!(e.contains("FZMAX") && e.contains("300000") && e.contains("LFZO"), "{e}");
    let lfzo = MF61.replace("LFZO                     = 1", "LFZO                     = 60");
    let e = err(&lfzo);
    assert!(e.contains("FZMAX") && e.contains("LFZO") && e.contains("= 60"), "{e}");
    // A nominal load above FZMAX but within twice it, as in the published MF 6.2 fit
    // (FNOMIN 2700 N, FZMAX 2000 N), loads with a warning; loads above FZMAX are clamped.
    let t = MagicFormula::from_tir_text(PUB62).unwrap();
    assert!(t.warnings().iter().any(|w| w.contains("FZMAX = 2000") && w.contains("clamped")), "{:?}", t.warnings());
    assert_eq!(at(&t, 2000.0, 0.0, 0.05, 0.0, 20.0), at(&t, 5000.0, 0.0, 0.05, 0.0, 20.0));
    let fit = MF61.replace("FITTYP                   = 61", "FITTYP                   = 7");
    assert!(err(&fit).contains("FITTYP = 7"), "{}", err(&fit));
    // FZMIN above 5 % of the nominal load but just under FZMAX: the relaxation length never
    // panics and stays positive for any load.
    let tight = MF61.replace("FZMIN                    = 100", "FZMIN                    = 9999");
    let t = MagicFormula::from_tir_text(&tight).unwrap();
    for fz in [f64::NAN, -1.0, 0.0, 5000.0, 1e12, f64::INFINITY] {
        assert!(t.relaxation_length(fz) > 0.0);
    }
}

#[test]
fn truncated_files_and_unknown_keys_are_reported() {
    let whole = mf61();
    assert!(whole.warnings().is_empty(), "{:?}", whole.warnings());
    let cut = &MF61[..MF61.len() * 95 / 100];
    let cut = &cut[..cut.rfind('\n').unwrap()];
    let t = MagicFormula::from_tir_text(cut).unwrap();
    let w = t.warnings().join("\n");
    assert!(w.contains("missing") && w.contains("SSZ2"), "{w}");
    let extra = format!("{MF61}[MY_SECTION]\nFOO = 1\n[LATERAL_COEFFICIENTS]\nPCY1 = 1.4\n");
    let t = MagicFormula::from_tir_text(&extra).unwrap();
    let w = t.warnings().join("\n");
    assert!(w.contains("FOO [MY_SECTION]"), "{w}");
    assert!(w.contains("[LATERAL_COEFFICIENTS] is given again"), "{w}");
    assert!(w.contains("PCY1 is given twice"), "{w}");
    assert_eq!(t.coefficients().pcy1, 1.4);
}

#[test]
fn the_vehicle_runs_every_manoeuvre_on_each_fit_type() {
    use crate::curves::manoeuvre::{manoeuvre, Manoeuvre};
    use crate::metrics::{evaluate, EvalOptions, Mode};
    // The synthetic files at 230 kPa from the vehicle file; the published FSAE fits at their own
    // INFLPRES/NOMPRES (about 0.1 MPa: 230 kPa is far outside their pressure fit).
    for (text, pressure) in [(MF61, Some(230e3)), (MF62, Some(230e3)), (PUB61, None), (PUB62, None)] {
        let mut spec = crate::vehicle::default::default_vehicle();
        for w in [&mut spec.front.wheel, &mut spec.rear.wheel] {
            w.tyre = TyreSpec {
                model: TyreModel::MagicFormula { tir: text.to_string() },
                inflation_pressure: pressure,
                ..w.tyre.clone()
            };
        }
        for m in [Manoeuvre::PulseSteer, Manoeuvre::DoubleLaneChange, Manoeuvre::ConstantRadius] {
            let ch = manoeuvre(&spec, m, 80.0 / 3.6, 200).unwrap_or_else(|e| panic!("{m:?}: {e}"));
            // (The course has NaN gaps between cone gates by design; the vehicle's channels none.)
            for (name, v) in &ch.channels {
                assert!(!v.is_empty() && v.iter().all(|x| x.is_finite()), "{m:?} {name}");
            }
        }
        // Both evaluation modes: the linear metrics and the time-mode ISO 7401 pulse steer,
        // ISO 4138 constant radius and ISO 3888-1 double lane change, every metric finite.
        for mode in [Mode::Linear, Mode::Time] {
            let e = evaluate(&spec, &EvalOptions { mode, ..Default::default() });
            assert!(!e.metrics.is_empty() && e.metrics.values().all(|v| v.is_finite()), "{mode:?}: {:?}", e.reason);
        }
    }
}

/// Yaw rate (deg/s) after 3 s of straight running with the steering wheel held at zero, from the
/// straight-running equilibrium at 80 km/h.
fn straight_running_yaw_rate(tir: &str) -> f64 {
    let mut spec = crate::vehicle::default::default_vehicle();
    for w in [&mut spec.front.wheel, &mut spec.rear.wheel] {
        w.tyre.model = TyreModel::MagicFormula { tir: tir.to_string() };
    }
    straight_running_yaw_rate_of(&spec)
}

fn straight_running_yaw_rate_of(spec: &crate::vehicle::VehicleSpec) -> f64 {
    let veh = crate::vehicle::Vehicle::from_spec(spec).unwrap();
    let speed = 80.0 / 3.6;
    let x0 = veh.running_equilibrium(speed).unwrap();
    let inputs = |_t: f64, _x: &crate::vehicle::model::State| crate::vehicle::equations::Inputs {
        steer: 0.0,
        road: [0.0; 4],
        road_rate: [0.0; 4],
        speed,
    };
    let mut inputs = inputs;
    let (h, _) = crate::manoeuvre::run(&veh, &x0, 1e-3, 3.0, 100, &mut inputs).unwrap();
    let r = h.column("yaw_rate_deg_s").unwrap();
    r.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

#[test]
fn a_left_side_asymmetric_file_on_both_sides_runs_straight() {
    // Mirrored on the right wheels, the conicity and ply-steer forces cancel: no yaw.
    let mirrored = straight_running_yaw_rate(MF61);
    // The same file declared SYMMETRIC is not mirrored: both sides push the same way and the car
    // yaws, which shows the check can fail.
    let unmirrored = straight_running_yaw_rate(&MF61.replace("'LEFT'", "'SYMMETRIC'"));
    println!("max |yaw rate| over 3 s: mirrored {mirrored:.3e} deg/s, not mirrored {unmirrored:.3e} deg/s");
    assert!(mirrored < 1e-6, "{mirrored}");
    assert!(unmirrored > 1e-3, "{unmirrored}");
}

#[test]
fn the_default_car_runs_straight_with_zero_yaw_rate() {
    // The shipped tyre is a left-side fit with ply steer and conicity, mirrored on the right wheels.
    let spec = crate::vehicle::default::default_vehicle();
    let default_tir = crate::vehicle::default::DEFAULT_TIR;
    for w in [&spec.front.wheel, &spec.rear.wheel] {
        assert_eq!(w.tyre.model, TyreModel::MagicFormula { tir: default_tir.to_string() });
    }
    let yaw = straight_running_yaw_rate_of(&spec);
    let text = crate::tyre::resolve_tir(default_tir).unwrap();
    let unmirrored = straight_running_yaw_rate(&text.replace("'Left'", "'SYMMETRIC'"));
    println!("default car, max |yaw rate| over 3 s: {yaw:.3e} deg/s; not mirrored {unmirrored:.3e} deg/s");
    assert!(yaw < 1e-6, "{yaw}");
    assert!(unmirrored > 1e-3, "{unmirrored}");
}

#[test]
fn a_vehicle_with_a_hostile_tyre_file_is_refused_without_panicking() {
    // The files of the hostile-input report: FNOMIN = 300000 with FZMAX = 10000, and LFZO = 60.
    for (from, to) in [
        ("FNOMIN                   = 4000", "FNOMIN                   = 300000"),
        ("LFZO                     = 1", "LFZO                     = 60"),
    ] {
        let mut spec = crate::vehicle::default::default_vehicle();
        spec.front.wheel.tyre.model = TyreModel::MagicFormula { tir: MF61.replace(from, to) };
        match crate::vehicle::Vehicle::from_spec(&spec) {
            Err(e) => assert!(e.to_string().contains("FZMAX"), "{e}"),
            Ok(_) => panic!("{to}: accepted"),
        }
    }
}
