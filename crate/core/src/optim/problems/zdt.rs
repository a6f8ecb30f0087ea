//! ZDT1–4 and ZDT6 (E. Zitzler, K. Deb, L. Thiele, Evol. Comput. 8(2), 2000).

use crate::math::{cos, exp, pow, powi, sin};
use std::f64::consts::PI;

/// f₂ = g·h(f₁, g) with the problem's g and h.
pub fn evaluate(k: u8, x: &[f64]) -> Vec<f64> {
    let n = x.len() as f64;
    let rest = &x[1..];
    let f1 = match k {
        6 => 1.0 - exp(-4.0 * x[0]) * powi(sin(6.0 * PI * x[0]), 6),
        _ => x[0],
    };
    let g = match k {
        4 => 1.0 + 10.0 * (n - 1.0) + rest.iter().map(|v| v * v - 10.0 * cos(4.0 * PI * v)).sum::<f64>(),
        6 => 1.0 + 9.0 * pow(rest.iter().sum::<f64>() / (n - 1.0), 0.25),
        _ => 1.0 + 9.0 * rest.iter().sum::<f64>() / (n - 1.0),
    };
    let r = f1 / g;
    let h = match k {
        2 | 6 => 1.0 - r * r,
        3 => 1.0 - r.sqrt() - r * sin(10.0 * PI * f1),
        _ => 1.0 - r.sqrt(),
    };
    vec![f1, g * h]
}
