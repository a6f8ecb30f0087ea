//! `olley evaluate`, `olley modes`, `olley maneuver` (issue: full-vehicle model).

use super::{input_error, load_vehicle, CliResult};
use clap::Args;
use olley_core::metrics::{evaluate as core_evaluate, resolve, EvalOptions, Mode};
use std::path::PathBuf;

#[derive(Args)]
pub struct EvaluateArgs {
    #[arg(long)]
    pub vehicle: Option<PathBuf>,
    /// linear | time
    #[arg(long, default_value = "linear")]
    pub mode: String,
    /// Speed (km/h).
    #[arg(long, default_value_t = 80.0)]
    pub speed: f64,
}

#[derive(Args)]
pub struct ModesArgs {
    #[arg(long)]
    pub vehicle: Option<PathBuf>,
    /// Speed (km/h).
    #[arg(long, default_value_t = 80.0)]
    pub speed: f64,
}

#[derive(Args)]
pub struct ManeuverArgs {
    /// road | pulse-steer | step-steer | double-lane-change | constant-radius
    pub name: String,
    #[arg(long)]
    pub vehicle: Option<PathBuf>,
    /// Speed (km/h); each manoeuvre has its own default.
    #[arg(long)]
    pub speed: Option<f64>,
    /// Output CSV file (default: standard output).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

fn speed_ms(kmh: f64) -> Result<f64, super::CliError> {
    if !(kmh.is_finite() && kmh > 3.6 && kmh < 360.0) {
        return Err(input_error(format!("--speed: {kmh} km/h is outside 3.6–360 km/h")));
    }
    Ok(kmh / 3.6)
}

pub fn evaluate(a: EvaluateArgs) -> CliResult {
    let spec = load_vehicle(a.vehicle.as_deref())?;
    let mode = match a.mode.as_str() {
        "linear" => Mode::Linear,
        "time" => Mode::Time,
        other => return Err(input_error(format!("--mode: unknown mode '{other}' (expected linear or time)"))),
    };
    let opts = EvalOptions { mode, speed: speed_ms(a.speed)?, ..EvalOptions::default() };
    let e = core_evaluate(&spec, &opts);
    let json = if e.valid {
        let metrics: serde_json::Map<String, serde_json::Value> = e
            .metrics
            .iter()
            .map(|(k, v)| {
                let unit = resolve(k).map(|r| r.unit).unwrap_or_default();
                (k.clone(), serde_json::json!({ "value": v, "unit": unit }))
            })
            .collect();
        serde_json::json!({ "valid": true, "metrics": metrics })
    } else {
        serde_json::json!({ "valid": false, "reason": e.reason.unwrap_or_default() })
    };
    println!("{}", serde_json::to_string_pretty(&json).map_err(|e| input_error(e.to_string()))?);
    Ok(())
}

pub fn modes(a: ModesArgs) -> CliResult {
    let spec = load_vehicle(a.vehicle.as_deref())?;
    let modes = olley_core::analysis::modes::vehicle_modes(&spec, speed_ms(a.speed)?)?;
    println!("{}", serde_json::to_string_pretty(&modes).map_err(|e| input_error(e.to_string()))?);
    Ok(())
}

pub fn maneuver(_a: ManeuverArgs) -> CliResult {
    Err(input_error("maneuver: not implemented yet"))
}
