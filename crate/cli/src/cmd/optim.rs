//! `olley sobol`, `olley moo`, `olley hv` (issue: optimizer library).

use super::{input_error, CliResult};
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct SobolArgs {
    #[arg(long)]
    pub dims: usize,
    #[arg(long)]
    pub points: usize,
    #[arg(long, default_value_t = 0)]
    pub skip: usize,
    /// Owen scrambling, deterministic from --seed.
    #[arg(long)]
    pub scramble: bool,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

#[derive(Args)]
pub struct MooArgs {
    /// zdt1…zdt4, zdt6, dtlz1…dtlz7, f1…f10
    #[arg(long)]
    pub problem: String,
    #[arg(long)]
    pub objectives: Option<usize>,
    #[arg(long)]
    pub variables: Option<usize>,
    /// rm-meda | nsga2
    #[arg(long, default_value = "rm-meda")]
    pub algorithm: String,
    #[arg(long, default_value_t = 100)]
    pub population: usize,
    #[arg(long, default_value_t = 100)]
    pub generations: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    #[arg(long)]
    pub out: Option<PathBuf>,
}

#[derive(Args)]
pub struct HvArgs {
    /// Reference point, comma-separated.
    #[arg(long = "ref")]
    pub reference: String,
    /// Monte-Carlo samples (default: exact where feasible).
    #[arg(long)]
    pub samples: Option<usize>,
}

pub fn sobol(_a: SobolArgs) -> CliResult {
    Err(input_error("sobol: not implemented yet"))
}

pub fn moo(_a: MooArgs) -> CliResult {
    Err(input_error("moo: not implemented yet"))
}

pub fn hv(_a: HvArgs) -> CliResult {
    Err(input_error("hv: not implemented yet"))
}
