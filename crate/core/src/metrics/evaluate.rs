//! `evaluate`: every catalog metric of a vehicle, in one of two modes.
//!
//! * `linear` (default, for optimisation): frequency domain about straight running — handling
//!   FRFs of the linearised model, ride by exact frequency integration of the two-track road
//!   with statistically linearised dampers. Gives every metric except `dlc_*`.
//! * `time`: nonlinear simulation of the ISO tests — FRFs estimated from a simulated pulse steer,
//!   ride from a simulated road run with digital ISO 2631 filters, the double lane change.
//!
//! A metric a mode does not compute is absent. A design that cannot be assembled, has no
//! equilibrium, diverges, lifts a wheel or bottoms in the ride run is `valid: false` with a
//! reason; no metric is ever NaN. A linear-mode wheel lift or bottoming still carries the
//! metrics it computed (the optimizer rejects the design all the same; Explore shows them with
//! the reason as a warning).

use super::linear_metrics::linear_metrics;
use super::resolve::resolve;
use crate::iso::coherence::Coherence;
use crate::iso::road::{RoadClass, RoadSpectrum, TwoTrack, DEFAULT_BAND};
use crate::vehicle::{Vehicle, VehicleSpec};
use crate::{OlleyError, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Evaluation mode.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    #[default]
    Linear,
    Time,
}

impl std::str::FromStr for Mode {
    type Err = OlleyError;
    fn from_str(s: &str) -> Result<Self> {
        match s.trim() {
            "linear" => Ok(Mode::Linear),
            "time" => Ok(Mode::Time),
            other => Err(OlleyError::invalid_argument(format!("unknown mode '{other}' (expected linear or time)"))),
        }
    }
}

/// Left/right relation of the two road tracks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrackCoherence {
    Identical,
    Independent,
    /// Löhe–Zehelein preset of the road class.
    #[default]
    Lz,
}

/// The ride road: an ISO 8608 class (or custom G_d(n0)), waviness, coherence and band.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RoadSpec {
    pub class: RoadClass,
    /// Overrides the class's G_d(n0) (m³) when given.
    pub gd_n0: Option<f64>,
    pub waviness: f64,
    pub coherence: TrackCoherence,
    /// Spatial band (cycles/m).
    pub band: [f64; 2],
}

impl Default for RoadSpec {
    fn default() -> Self {
        RoadSpec {
            class: RoadClass::C,
            gd_n0: None,
            waviness: 2.0,
            coherence: TrackCoherence::Lz,
            band: [DEFAULT_BAND.0, DEFAULT_BAND.1],
        }
    }
}

impl RoadSpec {
    /// The two-track road at track width `track` (m).
    pub fn two_track(&self, track: f64) -> Result<TwoTrack> {
        let spectrum = match self.gd_n0 {
            Some(g) => RoadSpectrum::custom(g, self.waviness)?,
            None => RoadSpectrum::custom(RoadSpectrum::class(self.class).gd_n0, self.waviness)?,
        };
        let coherence = match self.coherence {
            TrackCoherence::Identical => Coherence::Identical,
            TrackCoherence::Independent => Coherence::Independent,
            TrackCoherence::Lz => Coherence::lz_preset(self.class),
        };
        if !(self.band[0] > 0.0 && self.band[1] > self.band[0] && self.band[1].is_finite()) {
            return Err(OlleyError::validation("road.band", "band must satisfy 0 < n1 < n2"));
        }
        Ok(TwoTrack { spectrum, coherence, track_width: track })
    }
}

/// Options of [`evaluate`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EvalOptions {
    pub mode: Mode,
    /// Speed of the ride run and the handling tests (m/s); the lane change runs at 100 km/h.
    pub speed: f64,
    pub road: RoadSpec,
    /// Parametric ids (e.g. `yaw_phase_0p35hz_deg`) computed in addition to the catalog.
    pub extra_metrics: Vec<String>,
    /// Longest integration step of the time mode (s), at most and by default 5 ms; each
    /// manoeuvre takes a shorter one where the car's fastest motions or the road's band need it
    /// ([`super::time_steps`]; docs/vehicle.md, time integration).
    pub time_step: f64,
    /// Gauss–Legendre panels per octave of the linear ride integration.
    pub panels_per_octave: usize,
    /// Time mode: run the ISO 3888-1 double lane change (dlc_* metrics).
    pub double_lane_change: bool,
    /// Time mode: peak lateral acceleration the ISO 7401 pulse steer aims at (m/s²).
    pub pulse_lat_acc: f64,
    /// Time mode: the ISO 4138 gradients are fitted over a_y ≤ this (m/s²).
    pub gradient_fit_max: f64,
    /// Time mode: radius of the ISO 4138 constant-radius test (m).
    pub constant_radius: f64,
}

impl Default for EvalOptions {
    fn default() -> Self {
        EvalOptions {
            mode: Mode::Linear,
            speed: 80.0 / 3.6,
            road: RoadSpec::default(),
            extra_metrics: Vec::new(),
            time_step: super::time_steps::MAX_STEP,
            panels_per_octave: 2,
            double_lane_change: true,
            pulse_lat_acc: 4.0,
            gradient_fit_max: 3.0,
            constant_radius: 40.0,
        }
    }
}

/// The result of [`evaluate`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Evaluation {
    pub valid: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub reason: Option<String>,
    pub metrics: BTreeMap<String, f64>,
}

impl Evaluation {
    fn invalid(reason: impl Into<String>) -> Self {
        Evaluation { valid: false, reason: Some(reason.into()), metrics: BTreeMap::new() }
    }

    /// The evaluation as `olley evaluate` prints it and the Python `evaluate` returns it:
    /// `{valid: true, metrics: {id: {value, unit}}}` or `{valid: false, reason}`.
    pub fn to_report_json(&self) -> serde_json::Value {
        if self.valid {
            let metrics: serde_json::Map<String, serde_json::Value> = self
                .metrics
                .iter()
                .map(|(k, v)| {
                    let unit = resolve(k).map(|r| r.unit).unwrap_or_default();
                    (k.clone(), serde_json::json!({ "value": v, "unit": unit }))
                })
                .collect();
            serde_json::json!({ "valid": true, "metrics": metrics })
        } else {
            serde_json::json!({ "valid": false, "reason": self.reason.clone().unwrap_or_default() })
        }
    }
}

impl EvalOptions {
    /// The defaults with `mode` at `speed` (m/s): what `olley evaluate --mode M --speed S` runs.
    pub fn at(mode: Mode, speed: f64) -> Self {
        EvalOptions { mode, speed, ..EvalOptions::default() }
    }
}

/// A speed given in km/h at the edges (CLI flags, Python arguments) in m/s; outside 3.6–360 km/h
/// (or not finite) it is an error whose message the caller prefixes with its field name.
pub fn speed_from_kmh(kmh: f64) -> Result<f64> {
    if !(kmh.is_finite() && kmh > 3.6 && kmh < 360.0) {
        return Err(OlleyError::invalid_argument(format!("{kmh} km/h is outside 3.6–360 km/h")));
    }
    Ok(kmh / 3.6)
}

/// Every metric of `spec` under `opts`. Never panics on a design; never returns a NaN metric.
pub fn evaluate(spec: &VehicleSpec, opts: &EvalOptions) -> Evaluation {
    match try_evaluate(spec, opts) {
        Ok((metrics, limit)) => {
            if let Some((id, v)) = metrics.iter().find(|(_, v)| !v.is_finite()) {
                return Evaluation::invalid(format!("metric {id} is not finite ({v})"));
            }
            let reason = limit.map(|e| e.to_string());
            Evaluation { valid: reason.is_none(), reason, metrics }
        }
        Err(e) => Evaluation::invalid(e.to_string()),
    }
}

/// The metrics and, for a linear-mode ride-limit rejection, its reason.
fn try_evaluate(spec: &VehicleSpec, opts: &EvalOptions) -> Result<(BTreeMap<String, f64>, Option<OlleyError>)> {
    if !(opts.speed > 1.0 && opts.speed < 100.0) {
        return Err(OlleyError::validation("speed", format!("speed must be within 1–100 m/s, got {}", opts.speed)));
    }
    for id in &opts.extra_metrics {
        if resolve(id).is_none() {
            return Err(OlleyError::validation("extra_metrics", format!("unknown metric id '{id}'")));
        }
    }
    match opts.mode {
        Mode::Linear => linear_metrics(&mut Vehicle::for_straight_running(spec)?, opts),
        Mode::Time => Ok((super::time_metrics::time_metrics(&mut Vehicle::from_spec(spec)?, opts)?, None)),
    }
}

#[cfg(test)]
#[path = "evaluate_tests.rs"]
mod tests;
