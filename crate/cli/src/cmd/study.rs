//! `olley study init | run | resume` (issue: the suspension study).

use super::{input_error, CliResult};
use clap::{Args, Subcommand};
use std::path::PathBuf;

#[derive(Args)]
pub struct StudyArgs {
    #[command(subcommand)]
    what: StudyCommand,
}

#[derive(Subcommand)]
enum StudyCommand {
    /// Print the default study (JSON).
    Init,
    /// Run a study file; results go to --out DIR.
    Run {
        file: PathBuf,
        #[arg(long)]
        out: PathBuf,
    },
    /// Resume an interrupted run from its last completed generation.
    Resume { dir: PathBuf },
}

pub fn run(args: StudyArgs) -> CliResult {
    match args.what {
        StudyCommand::Init | StudyCommand::Run { .. } | StudyCommand::Resume { .. } => {
            Err(input_error("study: not implemented yet"))
        }
    }
}
