//! `olley kinematics` and `olley compliance` (issue: suspension kinematics and compliance).

use super::{input_error, CliResult};
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct KinematicsArgs {
    #[arg(long)]
    pub vehicle: Option<PathBuf>,
    /// front | rear
    #[arg(long)]
    pub axle: String,
    /// First wheel travel (m, bump positive).
    #[arg(long, default_value_t = -0.08, allow_hyphen_values = true)]
    pub from: f64,
    #[arg(long, default_value_t = 0.08, allow_hyphen_values = true)]
    pub to: f64,
    #[arg(long, default_value_t = 0.005)]
    pub step: f64,
    /// Rack travel (m).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub rack: f64,
}

#[derive(Args)]
pub struct ComplianceArgs {
    #[arg(long)]
    pub vehicle: Option<PathBuf>,
    /// front | rear
    #[arg(long)]
    pub axle: String,
}

pub fn kinematics(_a: KinematicsArgs) -> CliResult {
    Err(input_error("kinematics: not implemented yet"))
}

pub fn compliance(_a: ComplianceArgs) -> CliResult {
    Err(input_error("compliance: not implemented yet"))
}
