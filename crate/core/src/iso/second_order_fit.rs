//! Second-order fit of a sampled frequency response (ISO 7401 characteristic values):
//! H(s) ≈ N(s)/D(s), D = 1 + 2ζ·s/ω_n + s²/ω_n², N = G0·(1 + T1·s + T2·s²) truncated per
//! [`FitModel`].
//!
//! **Method: variable projection** (Golub & Pereyra 1973) with ω_n > 0 and ζ > 0 built in.
//! For a fixed denominator the numerator coefficients enter linearly, so they are eliminated by
//! a small linear least-squares solve and the residual
//!   F(ω_n, ζ) = Σᵢ |Hᵢ − N(sᵢ)/D(sᵢ)|²
//! is minimised over the two nonlinear parameters p = ln(ω_n/ω_s), q = ln ζ (ω_s = 2π·f_last)
//! by Levenberg–Marquardt with Kaufman's (1975) Jacobian, from the best point of a fixed
//! 6 × 5 grid. Working in logarithms makes ω_n and ζ positive by construction, so an
//! overdamped response (ζ > 1, two real poles) is an ordinary result and never a failure.
//! For data of the model's form the minimum is F = 0 at the true parameters, which
//! Gauss–Newton reaches to rounding.
//!
//! Why not Levy/Sanathanan–Koerner (the previous method): it minimises the linearised error
//! |H·D − N|², unconstrained in D. When the response is close to first order (a pole near the
//! zero: near-neutral or heavily damped cars) or carries an extra lag (tyre relaxation), the
//! linearised optimum has 1/ω_n² < 0 and the fit failed; a third of the default study's DOE did.
//!
//! The box: f_n from f_last/100 to 100·f_last, ζ from 0.01 to [`ZETA_MAX`] = 5. A response with
//! no second pole distinguishable in the band (close to first order: the residual falls
//! monotonically along 2ζ/ω_n = const towards ζ → ∞) ends on the ζ cap, reported as
//! `at_damping_cap`; the value is then a floor ("5 or more"), not a measurement. Every operation
//! is IEEE arithmetic or [`crate::math`] in a fixed order, with a fixed start grid and
//! deterministic stopping rules: the result is the same bit for bit on every target.

use super::characteristic::SampledFrf;
use crate::{math, OlleyError, Result};
use rustfft::num_complex::Complex64;
use std::f64::consts::PI;

/// Which numerator the second-order fit uses; the denominator is 1 + 2ζ·s/ω_n + s²/ω_n².
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitModel {
    /// G0 (no zero): a plain second-order system.
    NoZero,
    /// G0·(1 + T·s): yaw rate of the two-DOF bicycle model.
    OneZero,
    /// G0·(1 + T1·s + T2·s²): lateral acceleration of the bicycle model.
    TwoZeros,
}

impl FitModel {
    fn numerator_terms(self) -> usize {
        match self {
            FitModel::NoZero => 1,
            FitModel::OneZero => 2,
            FitModel::TwoZeros => 3,
        }
    }
}

/// Result of [`fit_second_order`].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SecondOrderFit {
    /// Static gain G0 of the fitted model.
    pub static_gain: f64,
    /// Undamped natural frequency f_n = ω_n/2π, Hz (not the resonance frequency).
    pub natural_frequency_hz: f64,
    /// Damping ratio ζ (> 1: overdamped, two real poles).
    pub damping_ratio: f64,
    /// Numerator time constants [T1, T2] (s, s²), zero where the model has none.
    pub numerator: [f64; 2],
    /// The fit ended on the damping cap [`ZETA_MAX`]: no second pole is distinguishable in
    /// the band and ζ is a floor, not a measurement.
    pub at_damping_cap: bool,
    /// RMS of |H − H_fit| / max|H| over the fitted samples.
    pub relative_residual: f64,
}

impl SecondOrderFit {
    /// The fitted H(j2πf).
    pub fn response(&self, f_hz: f64) -> Complex64 {
        let s = Complex64::new(0.0, 2.0 * PI * f_hz);
        let wn = 2.0 * PI * self.natural_frequency_hz;
        let num = Complex64::new(1.0, 0.0) + s * self.numerator[0] + s * s * self.numerator[1];
        let den = Complex64::new(1.0, 0.0) + s * (2.0 * self.damping_ratio / wn) + s * s / (wn * wn);
        num / den * self.static_gain
    }
}

/// Fits N(s)/D(s) to the samples with f ≤ f_max, G0 free (see the module doc).
pub fn fit_second_order(frf: &SampledFrf, model: FitModel, f_max: f64) -> Result<SecondOrderFit> {
    fit_second_order_with_gain(frf, model, f_max, None)
}

/// As [`fit_second_order`]; with `static_gain = Some(g0)` the numerator is G0 = g0 exactly
/// (a known H(0)) and only the time constants are fitted.
pub fn fit_second_order_with_gain(frf: &SampledFrf, model: FitModel, f_max: f64, static_gain: Option<f64>) -> Result<SecondOrderFit> {
    let part = frf.up_to(f_max)?;
    let fit = Fit::new(&part, model, static_gain)?;
    let theta = fit.minimise();
    fit.result(theta).ok_or_else(|| OlleyError::invalid_argument("second-order fit: degenerate samples"))
}

/// Bounds of p = ln(ω_n/ω_s) and q = ln ζ, and of the scaled lag u = τ·ω_s.
const BOX: f64 = 4.605_170_185_988_091; // ln 100
/// Largest reported damping ratio (see the module doc) and ln of it.
pub const ZETA_MAX: f64 = 5.0;
const Q_MAX: f64 = 1.609_437_912_434_100_3; // ln 5
const Q_MIN: f64 = -4.605_170_185_988_091; // ln 0.01
const LAG_MAX: f64 = 10.0;
/// Start grid: ω_n/ω_s and ζ (the lag starts at 0).
const GRID_WN: [f64; 6] = [0.1, 0.18, 0.32, 0.56, 1.0, 1.8];
const GRID_ZETA: [f64; 5] = [0.25, 0.5, 1.0, 2.0, 4.0];
/// Levenberg–Marquardt descents, from the best local minima of the start grid.
const STARTS: usize = 2;
/// Levenberg–Marquardt iterations (upper bound; most fits stop far earlier).
const MAX_ITER: usize = 40;

/// Nonlinear parameters: p = ln(ω_n/ω_s), q = ln ζ, u = τ·ω_s (0 without a lag).
type Theta = [f64; 3];

/// The data in scaled frequency w = f/f_last (s = j·w, |s| ≤ 1) and what is fitted.
struct Fit {
    w: Vec<f64>,
    h: Vec<Complex64>,
    ws: f64,
    /// Numerator coefficients solved linearly: powers first_free..terms of s.
    first_free: usize,
    terms: usize,
    fixed_g0: f64,
    /// Number of nonlinear parameters: 2, or 3 with the lag.
    np: usize,
    hmax: f64,
}

/// The numerator solved at one denominator (scaled coefficients) and F.
struct Projection {
    coef: [f64; 3],
    ss: f64,
}

/// The denominator at θ: d1 = 2ζ/ω̃_n, d2 = 1/ω̃_n² (scaled), u = τ·ω_s.
struct Den {
    d1: f64,
    d2: f64,
    u: f64,
}

impl Den {
    fn of(theta: Theta) -> Self {
        let inv_wn = math::exp(-theta[0]);
        Den { d1: 2.0 * math::exp(theta[1]) * inv_wn, d2: inv_wn * inv_wn, u: theta[2] }
    }

    fn at(&self, w: f64) -> At {
        let s = Complex64::new(0.0, w);
        let den2 = Complex64::new(1.0 - self.d2 * w * w, self.d1 * w);
        let lag = Complex64::new(1.0, self.u * w);
        At { s, inv_d: Complex64::new(1.0, 0.0) / (den2 * lag), d2: den2, lag }
    }
}

/// Per-sample quantities at θ: s, 1/D_total, D2 = 1 + d1·s + d2·s², 1 + u·s.
struct At {
    s: Complex64,
    inv_d: Complex64,
    d2: Complex64,
    lag: Complex64,
}

impl Fit {
    fn new(part: &SampledFrf, model: FitModel, g0: Option<f64>) -> Result<Self> {
        let bad = |m: &str| Err(OlleyError::invalid_argument(format!("second-order fit: {m}")));
        let terms = model.numerator_terms();
        let np = 2;
        let first_free = usize::from(g0.is_some());
        // Real equations: two per sample, one at 0 Hz (H(0) is real); one more than unknowns.
        let rows: usize = part.freq_hz.iter().map(|&f| if f > 0.0 { 2 } else { 1 }).sum();
        if rows < terms - first_free + np + 1 {
            return bad("too few samples for the model");
        }
        if let Some(g) = g0 {
            if !(g.is_finite() && g != 0.0) {
                return bad("the static gain must be finite and non-zero");
            }
        }
        let hmax = part.h.iter().map(|&z| math::cabs(z)).fold(0.0, f64::max);
        if !(hmax > 0.0) {
            return bad("the response is zero");
        }
        let spread = part.h.iter().map(|&z| math::cabs(z - part.h[0])).fold(0.0, f64::max);
        if !(spread > 1e-9 * hmax) {
            return bad("the response is flat: no dynamics to fit");
        }
        let f_last = part.freq_hz[part.freq_hz.len() - 1];
        let w = part.freq_hz.iter().map(|&f| f / f_last).collect();
        Ok(Fit { w, h: part.h.clone(), ws: 2.0 * PI * f_last, first_free, terms, fixed_g0: g0.unwrap_or(0.0), np, hmax })
    }

    /// s^k/D at one sample.
    fn column(x: &At, k: usize) -> Complex64 {
        match k {
            0 => x.inv_d,
            1 => x.s * x.inv_d,
            _ => x.s * x.s * x.inv_d,
        }
    }

    fn free(&self) -> usize {
        self.terms - self.first_free
    }

    /// Solves the numerator at θ; `None` when the linear problem is singular.
    fn project(&self, theta: Theta) -> Option<Projection> {
        let n = self.free();
        let mut gram = [[0.0; 3]; 3];
        let mut rhs = [0.0; 3];
        let den = Den::of(theta);
        for (&w, &h) in self.w.iter().zip(&self.h) {
            let x = den.at(w);
            let y = h - x.inv_d * self.fixed_g0;
            for j in 0..n {
                let a = Self::column(&x, self.first_free + j);
                for k in 0..=j {
                    let b = Self::column(&x, self.first_free + k);
                    gram[j][k] += a.re * b.re + a.im * b.im;
                }
                rhs[j] += a.re * y.re + a.im * y.im;
            }
        }
        let coef = solve_symmetric(gram, rhs, n)?;
        let mut ss = 0.0;
        for (&w, &h) in self.w.iter().zip(&self.h) {
            let x = den.at(w);
            ss += (h - self.numerator_at(x.s, &coef) * x.inv_d).norm_sqr();
        }
        ss.is_finite().then_some(Projection { coef, ss })
    }

    /// Full numerator N(s) (fixed G0 plus the solved coefficients) at scaled s.
    fn numerator_at(&self, s: Complex64, coef: &[f64; 3]) -> Complex64 {
        let mut num = Complex64::new(self.fixed_g0, 0.0);
        let mut sk = if self.first_free == 0 { Complex64::new(1.0, 0.0) } else { s };
        for &c in coef.iter().take(self.free()) {
            num += sk * c;
            sk *= s;
        }
        num
    }

    /// Levenberg–Marquardt system at θ: (JᵀJ, Jᵀ·(−r)) with Kaufman's Jacobian
    /// J = −(I − P)·∂M/∂θ (M the model with the numerator held, P the projector onto the
    /// numerator columns). As r ⟂ range(P), Jᵀ(−r) = (∂M/∂θ)ᵀ·r.
    fn normal_equations(&self, theta: Theta, pr: &Projection) -> ([[f64; 3]; 3], [f64; 3]) {
        let (n, np, m) = (self.free(), self.np, self.w.len());
        let den = Den::of(theta);
        let (d1, d2) = (den.d1, den.d2);
        let zero = Complex64::new(0.0, 0.0);
        let mut g = vec![[zero; 3]; m];
        let mut cols = vec![[zero; 3]; m];
        let mut grad = [0.0; 3];
        let mut ag = [[0.0; 3]; 3];
        let mut gram = [[0.0; 3]; 3];
        for i in 0..m {
            let x = den.at(self.w[i]);
            let model = self.numerator_at(x.s, &pr.coef) * x.inv_d;
            let r = self.h[i] - model;
            // ∂D2/∂p = −(d1·s + 2·d2·s²), ∂D2/∂q = d1·s, ∂(1 + u·s)/∂u = s; ∂M = −M·∂D/D.
            g[i] = [
                model * (x.s * d1 + x.s * x.s * (2.0 * d2)) / x.d2,
                -(model * x.s * d1) / x.d2,
                -(model * x.s) / x.lag,
            ];
            for k in 0..np {
                grad[k] += g[i][k].re * r.re + g[i][k].im * r.im;
            }
            for j in 0..n {
                let a = Self::column(&x, self.first_free + j);
                cols[i][j] = a;
                for k in 0..np {
                    ag[j][k] += a.re * g[i][k].re + a.im * g[i][k].im;
                }
                for k in 0..=j {
                    gram[j][k] += a.re * cols[i][k].re + a.im * cols[i][k].im;
                }
            }
        }
        // (I − P)·g_k = g_k − Σ_j a_j·c_jk with gram·c_k = ⟨a, g_k⟩.
        let c: Vec<[f64; 3]> = (0..np).map(|k| solve_symmetric(gram, [ag[0][k], ag[1][k], ag[2][k]], n).unwrap_or([0.0; 3])).collect();
        let mut jtj = [[0.0; 3]; 3];
        for i in 0..m {
            let mut pg = g[i];
            for k in 0..np {
                for j in 0..n {
                    pg[k] -= cols[i][j] * c[k][j];
                }
            }
            for k in 0..np {
                for l in 0..=k {
                    jtj[k][l] += pg[k].re * pg[l].re + pg[k].im * pg[l].im;
                }
            }
        }
        (jtj, grad)
    }

    fn clamp(&self, theta: Theta) -> Theta {
        let u = if self.np == 3 { theta[2].clamp(0.0, LAG_MAX) } else { 0.0 };
        [theta[0].clamp(-BOX, BOX), theta[1].clamp(Q_MIN, Q_MAX), u]
    }

    /// θ minimising F: Levenberg–Marquardt from each local minimum of F on the start grid
    /// (at most [`STARTS`], best first), keeping the best end point. One start is not enough:
    /// with G0 fixed, F can have a second valley (a real pole traded for the zero).
    fn minimise(&self) -> Theta {
        let (nw, nz) = (GRID_WN.len(), GRID_ZETA.len());
        let mut grid = vec![f64::INFINITY; nw * nz];
        for (i, &wn) in GRID_WN.iter().enumerate() {
            for (j, &z) in GRID_ZETA.iter().enumerate() {
                if let Some(p) = self.project([math::ln(wn), math::ln(z), 0.0]) {
                    grid[i * nz + j] = p.ss;
                }
            }
        }
        let local = |i: usize, j: usize| {
            let v = grid[i * nz + j];
            let nb = [(i.wrapping_sub(1), j), (i + 1, j), (i, j.wrapping_sub(1)), (i, j + 1)];
            v.is_finite() && nb.iter().all(|&(a, b)| a >= nw || b >= nz || grid[a * nz + b] >= v)
        };
        let mut starts: Vec<(f64, usize, usize)> = (0..nw).flat_map(|i| (0..nz).map(move |j| (i, j))).filter(|&(i, j)| local(i, j)).map(|(i, j)| (grid[i * nz + j], i, j)).collect();
        starts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut best: Option<(Theta, f64)> = None;
        for &(_, i, j) in starts.iter().take(STARTS) {
            let (theta, ss) = self.descend([math::ln(GRID_WN[i]), math::ln(GRID_ZETA[j]), 0.0]);
            if best.is_none_or(|b| ss < b.1) {
                best = Some((theta, ss));
            }
        }
        best.map_or([0.0; 3], |b| b.0)
    }

    /// Levenberg–Marquardt inside the box from θ0: (θ, F).
    fn descend(&self, theta0: Theta) -> (Theta, f64) {
        let mut theta = theta0;
        let Some(mut pr) = self.project(theta) else { return (theta, f64::INFINITY) };
        let mut lambda = 1e-3;
        let floor = 1e-30 * self.hmax * self.hmax * self.w.len() as f64;
        for _ in 0..MAX_ITER {
            if pr.ss <= floor {
                break;
            }
            let (mut jtj, mut grad) = self.normal_equations(theta, &pr);
            // Active set: a parameter on its bound with the descent direction (+grad) pointing
            // out of the box is held there this iteration.
            let (lo, hi) = (self.clamp([-1e300; 3]), self.clamp([1e300; 3]));
            for k in 0..self.np {
                if (theta[k] >= hi[k] && grad[k] > 0.0) || (theta[k] <= lo[k] && grad[k] < 0.0) {
                    for l in 0..3 {
                        jtj[k][l] = 0.0;
                        jtj[l][k] = 0.0;
                    }
                    jtj[k][k] = 1.0;
                    grad[k] = 0.0;
                }
            }
            let mut improved = false;
            while lambda < 1e12 {
                let mut a = jtj;
                for k in 0..self.np {
                    a[k][k] *= 1.0 + lambda;
                }
                let Some(step) = solve_symmetric(a, grad, self.np) else {
                    lambda *= 10.0;
                    continue;
                };
                let trial = self.clamp([theta[0] + step[0], theta[1] + step[1], theta[2] + step[2]]);
                match self.project(trial) {
                    Some(p) if p.ss < pr.ss => {
                        let moved = (0..3).map(|k| (trial[k] - theta[k]).abs()).fold(0.0, f64::max);
                        let gain = pr.ss - p.ss;
                        (theta, pr) = (trial, p);
                        lambda = (lambda * 0.3).max(1e-12);
                        improved = moved > 1e-10 && gain > 1e-10 * pr.ss;
                        break;
                    }
                    _ => lambda *= 10.0,
                }
            }
            if !improved {
                break;
            }
        }
        (theta, pr.ss)
    }

    /// The fit at θ in physical units.
    fn result(&self, theta: Theta) -> Option<SecondOrderFit> {
        let pr = self.project(theta)?;
        let mut n = [self.fixed_g0, 0.0, 0.0];
        for j in 0..self.free() {
            n[self.first_free + j] = pr.coef[j];
        }
        let g0 = n[0];
        if !(g0 != 0.0) {
            return None;
        }
        let wn = self.ws * math::exp(theta[0]);
        let t = |k: usize| if k < self.terms { n[k] / math::powi(self.ws, k as i32) / g0 } else { 0.0 };
        let fit = SecondOrderFit {
            static_gain: g0,
            natural_frequency_hz: wn / (2.0 * PI),
            damping_ratio: math::exp(theta[1]),
            numerator: [t(1), t(2)],
            at_damping_cap: theta[1] >= Q_MAX,
            relative_residual: (pr.ss / self.w.len() as f64).sqrt() / self.hmax,
        };
        let finite = [fit.static_gain, fit.natural_frequency_hz, fit.damping_ratio, fit.numerator[0], fit.numerator[1], fit.relative_residual];
        finite.iter().all(|v| v.is_finite()).then_some(fit)
    }
}

/// Solves the n × n symmetric system (lower triangle of `a` given) by Gaussian elimination
/// without pivoting (the Gram matrices here are positive definite); `None` when singular.
fn solve_symmetric(a: [[f64; 3]; 3], b: [f64; 3], n: usize) -> Option<[f64; 3]> {
    let mut m = [[0.0; 3]; 3];
    for j in 0..n {
        for k in 0..n {
            m[j][k] = if k <= j { a[j][k] } else { a[k][j] };
        }
    }
    let mut x = b;
    let scale = (0..n).map(|j| m[j][j]).fold(0.0, f64::max);
    for j in 0..n {
        if !(m[j][j] > 1e-14 * scale) {
            return None;
        }
        for i in j + 1..n {
            let f = m[i][j] / m[j][j];
            for k in j..n {
                m[i][k] -= f * m[j][k];
            }
            x[i] -= f * x[j];
        }
    }
    for j in (0..n).rev() {
        let s: f64 = (j + 1..n).map(|k| m[j][k] * x[k]).sum();
        x[j] = (x[j] - s) / m[j][j];
    }
    x.iter().take(n).all(|v| v.is_finite()).then_some(x)
}

/// F(ω_n, ζ)/m: the mean squared residual of the best numerator for the denominator with
/// natural frequency `natural_frequency_hz` and damping `damping_ratio` (for checks and
/// diagnostics: the fit's own residual is the minimum of this over both).
pub fn projected_residual(frf: &SampledFrf, model: FitModel, f_max: f64, static_gain: Option<f64>, natural_frequency_hz: f64, damping_ratio: f64) -> Result<f64> {
    let part = frf.up_to(f_max)?;
    let fit = Fit::new(&part, model, static_gain)?;
    let theta = [math::ln(2.0 * PI * natural_frequency_hz / fit.ws), math::ln(damping_ratio), 0.0];
    let p = fit.project(theta).ok_or_else(|| OlleyError::invalid_argument("second-order fit: degenerate samples"))?;
    Ok(p.ss / fit.w.len() as f64)
}
