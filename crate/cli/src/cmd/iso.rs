//! `olley iso2631` and `olley road` (issue: ISO metrics library).

use super::{input_error, CliResult};
use clap::Args;

#[derive(Args)]
pub struct Iso2631Args {
    /// wk | wd | wf | wc | we | wj
    #[arg(long)]
    pub weighting: String,
    /// Comma-separated frequencies (Hz).
    #[arg(long)]
    pub freq: String,
}

#[derive(Args)]
pub struct RoadArgs {
    /// ISO 8608 class A–H.
    #[arg(long, default_value = "C")]
    pub class: String,
    /// Profile length (m).
    #[arg(long)]
    pub length: f64,
    /// Sample spacing (m).
    #[arg(long)]
    pub spacing: f64,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Spatial band n1,n2 (cycles/m).
    #[arg(long)]
    pub band: Option<String>,
    /// identical | independent | lz
    #[arg(long, default_value = "lz")]
    pub coherence: String,
    /// Track width (m) for the coherence function.
    #[arg(long, default_value_t = 1.5)]
    pub track_width: f64,
}

pub fn iso2631(_a: Iso2631Args) -> CliResult {
    Err(input_error("iso2631: not implemented yet"))
}

pub fn road(_a: RoadArgs) -> CliResult {
    Err(input_error("road: not implemented yet"))
}
