//! RM-MEDA's test instances F1–F10 (Zhang, Zhou & Jin 2008, Table I): ZDT/DTLZ shapes with
//! linear (yᵢ = xᵢ − x₁: F1–F4) or nonlinear (yᵢ = xᵢ² − x₁: F5–F10) variable linkages.

use crate::math::{cos, exp, pow, powi, sin};
use std::f64::consts::PI;

pub fn evaluate(k: u8, x: &[f64]) -> Vec<f64> {
    let x1 = x[0];
    let linear = k <= 4;
    let y = |i: usize| if linear { x[i] - x1 } else { x[i] * x[i] - x1 };
    let n = x.len();
    match k {
        4 | 8 => {
            let g: f64 = (2..n).map(|i| y(i) * y(i)).sum();
            let (a, b) = (x[0] * PI / 2.0, x[1] * PI / 2.0);
            vec![cos(a) * cos(b) * (1.0 + g), cos(a) * sin(b) * (1.0 + g), sin(a) * (1.0 + g)]
        }
        3 | 7 => {
            let f1 = 1.0 - exp(-4.0 * x1) * powi(sin(6.0 * PI * x1), 6);
            let s: f64 = (1..n).map(|i| y(i) * y(i)).sum();
            let g = 1.0 + 9.0 * pow(s / 9.0, 0.25);
            vec![f1, g * (1.0 - (f1 / g) * (f1 / g))]
        }
        9 => {
            let s: f64 = (1..n).map(|i| y(i) * y(i)).sum::<f64>() / 4000.0;
            let p: f64 = (1..n).map(|i| cos(y(i) / (i as f64).sqrt())).product();
            convex(x1, 2.0 + s - p)
        }
        10 => {
            let s: f64 = (1..n).map(|i| y(i) * y(i) - 10.0 * cos(2.0 * PI * y(i))).sum();
            convex(x1, 1.0 + 10.0 * (n as f64 - 1.0) + s)
        }
        _ => {
            let g = 1.0 + 9.0 * (1..n).map(|i| y(i) * y(i)).sum::<f64>() / (n as f64 - 1.0);
            if matches!(k, 2 | 6) {
                vec![x1, g * (1.0 - (x1 / g) * (x1 / g))]
            } else {
                convex(x1, g)
            }
        }
    }
}

/// f = (x₁, g·(1 − √(x₁/g))).
fn convex(x1: f64, g: f64) -> Vec<f64> {
    vec![x1, g * (1.0 - (x1 / g).sqrt())]
}
