//! The metrics of the `time` evaluation mode (see [`super::evaluate()`]): the nonlinear model run
//! through the ISO tests.
//!
//! * Handling: an ISO 7401 triangular pulse steer; the FRFs steering-wheel angle → yaw rate,
//!   lateral acceleration and roll are estimated from the records by the pulse method
//!   ([`crate::iso::frf::pulse_frf`]) and read exactly as in the linear mode.
//! * Understeer and roll gradients: ISO 4138 constant radius ([`crate::manoeuvre::constant_radius`]).
//! * Ride: a straight run over the two-track road; seat accelerations weighted by the digital
//!   ISO 2631-1 filters ([`WeightingFilter`]). The profile is a sum of cosines on a uniform
//!   wavenumber grid n_i = n₁ + (i + ½)·Δn, so over a window of exactly 1/Δn metres the cosines
//!   are orthogonal and the RMS has no random-sampling noise; the window follows a settling run.
//! * Lane change: ISO 3888-1 at 100 km/h (`dlc_*`).
//!
//! Mode-independent definitions (half-car ride rates, modal frequencies) come from the same code
//! as in the linear mode.

use super::evaluate::EvalOptions;
use super::linear_metrics::{
    check_ride_limits, half_car_metrics, modal_metrics, ride_metrics, yaw_fit_metrics, FIT_MAX_HZ,
};
use super::resolve::{phase_id, PhaseSignal};
pub use super::time_steps::TimeSteps;
use crate::analysis::handling_frf::ROLL_GAIN_MAX_HZ;
use crate::analysis::linearise::linearise;
use crate::analysis::ride_spectrum::RideResult;
use crate::iso::characteristic::SampledFrf;
use crate::iso::frf::{pulse_frf, PulseOptions};
use crate::iso::weighting::Weighting;
use crate::iso::weighting_filter::WeightingFilter;
use crate::manoeuvre::constant_radius::constant_radius_fit;
use crate::manoeuvre::lane_change::double_lane_change;
use crate::manoeuvre::road_run::{road_run, RoadRun, ROAD_COSINES};
use crate::manoeuvre::steer::{steer_test, SteerTest};
use crate::manoeuvre::History;
use crate::vehicle::Vehicle;
use crate::{OlleyError, Result};
use std::collections::BTreeMap;

/// Settling time before the ride window (s): body modes decay by e^(−ζωt) < 10⁻² at ζ ≥ 0.2.
pub const RIDE_SETTLE: f64 = 3.0;
/// Lane-change speed (m/s).
pub const DLC_SPEED: f64 = crate::manoeuvre::standard::DLC_SPEED_KMH / 3.6;

/// Every time-mode metric of `veh`.
pub fn time_metrics(veh: &mut Vehicle, opts: &EvalOptions) -> Result<BTreeMap<String, f64>> {
    let steps = TimeSteps::for_vehicle(veh, opts)?;
    time_metrics_at(veh, opts, &steps)
}

/// Every time-mode metric of `veh` with the manoeuvres integrated at `steps`.
pub fn time_metrics_at(veh: &mut Vehicle, opts: &EvalOptions, steps: &TimeSteps) -> Result<BTreeMap<String, f64>> {
    let mut m = BTreeMap::new();
    half_car_metrics(veh, &mut m)?;
    let lin = linearise(veh, opts.speed)?;
    modal_metrics(veh, &lin, &mut m)?;
    pulse_metrics(veh, opts, steps.pulse, &mut m)?;
    let cr = constant_radius_fit(veh, opts.constant_radius, opts.gradient_fit_max.max(4.0), opts.gradient_fit_max)?;
    m.insert("understeer_gradient_deg_per_g".into(), cr.understeer_gradient_deg_per_g);
    m.insert("roll_gradient_deg_per_g".into(), cr.roll_gradient_deg_per_g);
    let r = ride_run(veh, opts, steps.ride)?;
    ride_metrics(&r, &mut m);
    if opts.double_lane_change {
        let dlc = double_lane_change(veh, DLC_SPEED, veh.body_width, steps.lane_change)?;
        m.insert("dlc_peak_lat_acc".into(), dlc.peak_lat_acc);
        m.insert("dlc_peak_roll_deg".into(), dlc.peak_roll_deg);
        m.insert("dlc_peak_yaw_rate_deg_s".into(), dlc.peak_yaw_rate_deg_s);
        m.insert("dlc_in_course".into(), if dlc.in_course { 1.0 } else { 0.0 });
    }
    Ok(m)
}

fn column(h: &History, name: &str) -> Result<Vec<f64>> {
    let k = h
        .columns
        .iter()
        .position(|c| c == name)
        .ok_or_else(|| OlleyError::invalid_argument(format!("history has no column {name}")))?;
    Ok(h.rows.iter().map(|r| r[k]).collect())
}

/// Handling FRFs from a simulated pulse steer.
fn pulse_metrics(veh: &Vehicle, opts: &EvalOptions, dt: f64, m: &mut BTreeMap<String, f64>) -> Result<()> {
    let cfg = SteerTest { speed: opts.speed, target_lat_acc: opts.pulse_lat_acc, dt, ..SteerTest::default() };
    let h = steer_test(veh, &cfg, true)?;
    let rad = |v: Vec<f64>| v.into_iter().map(|d| d.to_radians()).collect::<Vec<f64>>();
    let steer = rad(column(&h, "steering_wheel_deg")?);
    let fs = 1.0 / cfg.dt;
    let popt = PulseOptions { f_max: 4.0, ..PulseOptions::default() };
    let yaw = pulse_frf(&steer, &rad(column(&h, "yaw_rate_deg_s")?), fs, popt)?.frf;
    let lat = pulse_frf(&steer, &column(&h, "lat_acc_m_s2")?, fs, popt)?.frf;
    let roll = pulse_frf(&steer, &rad(column(&h, "roll_deg")?), fs, popt)?.frf;
    let g0 = crate::math::cabs(yaw.h[0]);
    m.insert("static_yaw_gain".into(), g0);
    let (f_r, g_r) = peak(&yaw);
    m.insert("yaw_resonance_frequency_hz".into(), f_r);
    m.insert("yaw_peak_gain_ratio".into(), if g0 > 0.0 { g_r / g0 } else { 0.0 });
    m.insert("rms_roll_gain".into(), rms_gain(&roll, ROLL_GAIN_MAX_HZ));
    let mut ids: Vec<String> =
        vec!["yaw_phase_0p2hz_deg".into(), "yaw_phase_0p6hz_deg".into(), "lat_acc_phase_1hz_deg".into()];
    ids.extend(opts.extra_metrics.iter().cloned());
    for id in ids {
        if let Some((sig, f)) = phase_id(&id) {
            let frf = if sig == PhaseSignal::YawRate { &yaw } else { &lat };
            m.insert(id, phase_at(frf, f)?);
        }
    }
    let fit = yaw.up_to(FIT_MAX_HZ)?;
    yaw_fit_metrics(fit.freq_hz, fit.h, m)?;
    // Paper eq. 12, G(f_n)/G(0), the gain interpolated at the fitted natural frequency.
    let (k, t) = bracket(&yaw, m["yaw_natural_frequency_hz"])?;
    let gain = |i: usize| crate::math::cabs(yaw.h[i]);
    let g_n = if t == 0.0 { gain(k) } else { gain(k) + t * (gain(k + 1) - gain(k)) };
    m.insert("yaw_gain_ratio".into(), if g0 > 0.0 { g_n / g0 } else { 0.0 });
    Ok(())
}

/// Linear interpolation between the bins around `f`.
fn bracket(frf: &SampledFrf, f: f64) -> Result<(usize, f64)> {
    let k = frf
        .freq_hz
        .iter()
        .position(|&x| x >= f)
        .ok_or_else(|| OlleyError::invalid_argument(format!("FRF estimate does not reach {f} Hz")))?;
    if k == 0 {
        return Ok((0, 0.0));
    }
    let (a, b) = (frf.freq_hz[k - 1], frf.freq_hz[k]);
    Ok((k - 1, (f - a) / (b - a)))
}

/// Unwrapped phase (deg) at `f`, continuous from 0 Hz.
fn phase_at(frf: &SampledFrf, f: f64) -> Result<f64> {
    let ph = frf.unwrapped_phase_deg();
    let (k, t) = bracket(frf, f)?;
    Ok(if t == 0.0 { ph[k] } else { ph[k] + t * (ph[k + 1] - ph[k]) })
}

/// Peak gain over (0, 4 Hz] with a parabolic refinement: (frequency, gain); (0, |H(0)|) when
/// the gain only falls.
fn peak(frf: &SampledFrf) -> (f64, f64) {
    let g: Vec<f64> = frf.h.iter().map(|&h| crate::math::cabs(h)).collect();
    let k = (0..g.len()).filter(|&i| frf.freq_hz[i] <= 4.0).fold(0, |b, i| if g[i] > g[b] { i } else { b });
    if k == 0 || k + 1 >= g.len() {
        return (if k == 0 { 0.0 } else { frf.freq_hz[k] }, g[k]);
    }
    let (a, b, c) = (g[k - 1], g[k], g[k + 1]);
    let den = a - 2.0 * b + c;
    let d = if den < 0.0 { (0.5 * (a - c) / den).clamp(-0.5, 0.5) } else { 0.0 };
    let df = frf.freq_hz[k + 1] - frf.freq_hz[k];
    (frf.freq_hz[k] + d * df, b - 0.25 * (a - c) * d)
}

/// sqrt((1/F)·∫₀^F |H|² df) by the trapezoidal rule over the bins (paper eq. 8), the last
/// panel ending exactly at F (|H|² interpolated linearly there), so that the value does not
/// depend on where the bin grid, which follows the record's sample count, happens to fall.
fn rms_gain(frf: &SampledFrf, fmax: f64) -> f64 {
    let (f, h) = (&frf.freq_hz, &frf.h);
    let mut acc = 0.0;
    let mut top = 0.0;
    for i in 1..f.len() {
        let (g0, g1) = (h[i - 1].norm_sqr(), h[i].norm_sqr());
        if f[i] >= fmax {
            if f[i - 1] < fmax {
                let t = (fmax - f[i - 1]) / (f[i] - f[i - 1]);
                acc += 0.5 * (fmax - f[i - 1]) * (g0 + (g0 + t * (g1 - g0)));
                top = fmax;
            }
            break;
        }
        acc += 0.5 * (f[i] - f[i - 1]) * (g0 + g1);
        top = f[i];
    }
    if top > 0.0 {
        (acc / top).sqrt()
    } else {
        0.0
    }
}

/// Ride RMS values from a road run over one orthogonality window after settling.
fn ride_run(veh: &Vehicle, opts: &EvalOptions, dt: f64) -> Result<RideResult> {
    let v = opts.speed;
    let road = opts.road.two_track(0.5 * (veh.tracks.0 + veh.tracks.1))?;
    let band = (opts.road.band[0], opts.road.band[1]);
    let window = ROAD_COSINES as f64 / ((band.1 - band.0) * v);
    let run = RoadRun { band, speed: v, duration: RIDE_SETTLE + window, dt, every: 1, seed: 1 };
    let h = road_run(veh, &road, &run)?;
    let fs = 1.0 / dt;
    let start = (RIDE_SETTLE / dt).round() as usize;
    let n = ((window / dt).round() as usize).min(h.rows.len().saturating_sub(start));
    if n < 100 {
        return Err(OlleyError::invalid_argument("ride run too short for a window"));
    }
    let weighted = |name: &str, w: Weighting| -> Result<f64> {
        let f = WeightingFilter::new(w, fs)?;
        let y = f.apply(&column(&h, name)?);
        Ok(std_dev(&y[start..start + n]))
    };
    let plain = |name: &str| -> Result<f64> { Ok(std_dev(&column(&h, name)?[start..start + n])) };
    let corners = crate::vehicle::model::CORNER_NAMES;
    let mut r = RideResult {
        aw: [
            weighted("seat_acc_x_m_s2", Weighting::Wd)?,
            weighted("seat_acc_y_m_s2", Weighting::Wd)?,
            weighted("seat_acc_z_m_s2", Weighting::Wk)?,
        ],
        ..RideResult::default()
    };
    for (i, c) in corners.iter().enumerate() {
        r.spring_rms[i] = plain(&format!("spring_travel_{c}_m"))?;
        r.tyre_load_rms[i] = plain(&format!("tyre_load_{c}_n"))?;
        r.damper_vel_rms[i] = plain(&format!("damper_velocity_{c}_m_s"))?;
    }
    // The same 3σ rule as the linear mode, so both modes judge a design alike (a short record's
    // own extremes would depend on its length).
    let min_load = std::array::from_fn(|i| veh.corners[i].static_load - 3.0 * r.tyre_load_rms[i]);
    let max_compression = std::array::from_fn(|i| 3.0 * r.spring_rms[i]);
    check_ride_limits(veh, min_load, max_compression)?;
    Ok(r)
}

/// Standard deviation (about the window mean: the static value and any damper jacking offset
/// are not vibration).
fn std_dev(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    (x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n).sqrt()
}

#[cfg(test)]
#[path = "time_tests.rs"]
mod tests;
