//! `olley evaluate`, `olley modes`, `olley maneuver` (issue: full-vehicle model).

use super::{input_error, CliResult};
use clap::Args;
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

pub fn evaluate(_a: EvaluateArgs) -> CliResult {
    Err(input_error("evaluate: not implemented yet"))
}

pub fn modes(_a: ModesArgs) -> CliResult {
    Err(input_error("modes: not implemented yet"))
}

pub fn maneuver(_a: ManeuverArgs) -> CliResult {
    Err(input_error("maneuver: not implemented yet"))
}
