//! Times `TyreForceModel::forces` (the call the time-domain model makes 4× per integrator stage).
//! Run: `cargo run --release -p olley-core --example tyre_bench`.

use olley_core::tyre::{from_spec, MagicFormula, TyreInput};
use olley_core::vehicle::default::default_vehicle;
use std::hint::black_box;
use std::time::Instant;

/// The MF 5.2 / PAC2002 test fixture, so the MF 5.2 figures in docs/tyre.md stay comparable.
const PAC2002: &str = include_str!("../src/tyre/magic_formula/testdata/chrono_pac2002_205_55r16_symmetric.tir");

fn main() {
    let spec = default_vehicle().front.wheel.tyre;
    let tyre = MagicFormula::from_tir_text(PAC2002).expect("MF 5.2 fixture");
    let n = 2_000_000;
    let inputs: Vec<TyreInput> = (0..1024)
        .map(|i| {
            let x = i as f64 / 1024.0;
            TyreInput {
                fz: 2000.0 + 4000.0 * x,
                kappa: 0.05 * (x - 0.5),
                alpha: 0.1 * (0.5 - x),
                gamma: 0.01 * x,
                vx: 22.0,
            }
        })
        .collect();
    for _ in 0..3 {
        let t = Instant::now();
        let mut acc = 0.0;
        for i in 0..n {
            let f = olley_core::tyre::TyreForceModel::forces(&tyre, black_box(&inputs[i & 1023]));
            acc += f.fx + f.fy + f.mz;
        }
        let ns = t.elapsed().as_secs_f64() * 1e9 / n as f64;
        println!("MF 5.2 combined forces(): {ns:.1} ns/call (checksum {acc:.3e})");
    }
    let mf = tyre.clone();
    for (name, which) in [("pure_lateral", 0), ("pure_longitudinal", 1), ("forces gamma=0", 2)] {
        let t = Instant::now();
        let mut acc = 0.0;
        for i in 0..n {
            let x = black_box(&inputs[i & 1023]);
            acc += match which {
                0 => mf.pure_lateral(x.fz, x.alpha, x.gamma),
                1 => mf.pure_longitudinal(x.fz, x.kappa, x.gamma),
                _ => olley_core::tyre::TyreForceModel::forces(&mf, &TyreInput { gamma: 0.0, ..*x }).fy,
            };
        }
        println!("{name}: {:.1} ns/call (checksum {acc:.3e})", t.elapsed().as_secs_f64() * 1e9 / n as f64);
    }
    // Reference cost on the same (shared, loaded) machine: one libm atan, and the linear tyre.
    let t = Instant::now();
    let mut acc = 0.0;
    for i in 0..n {
        acc += olley_core::math::atan(black_box(inputs[i & 1023].alpha));
    }
    println!("one libm atan: {:.1} ns (checksum {acc:.3e})", t.elapsed().as_secs_f64() * 1e9 / n as f64);
    let lin = olley_core::tyre::LinearTyre::new(7e4, 9e4, 3.5e3, 0.5).unwrap();
    let t = Instant::now();
    let mut acc = 0.0;
    for i in 0..n {
        let f = olley_core::tyre::TyreForceModel::forces(&lin, black_box(&inputs[i & 1023]));
        acc += f.fx + f.fy + f.mz;
    }
    println!("linear forces(): {:.1} ns/call (checksum {acc:.3e})", t.elapsed().as_secs_f64() * 1e9 / n as f64);
    let t = Instant::now();
    for _ in 0..1000 {
        black_box(from_spec(black_box(&spec)).unwrap());
    }
    println!("from_spec (builtin, cached parse): {:.2} µs", t.elapsed().as_secs_f64() * 1e3);
    let text = PAC2002;
    let t = Instant::now();
    for _ in 0..200 {
        black_box(olley_core::tyre::MagicFormula::from_tir_text(black_box(text)).unwrap());
    }
    println!("parse + build from .tir text: {:.1} µs", t.elapsed().as_secs_f64() * 1e6 / 200.0);
}
