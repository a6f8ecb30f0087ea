//! `olley study init | run | resume` (issue: the suspension study).

use super::{input_error, CliResult};
use clap::{Args, Subcommand};
use olley_core::study::StudyFile;
use std::path::PathBuf;

#[derive(Args)]
pub struct StudyArgs {
    #[command(subcommand)]
    what: StudyCommand,
}

#[derive(Subcommand)]
enum StudyCommand {
    /// Print the default study (JSON).
    Init {
        /// Print the small quick-look study instead of the paper-sized default.
        #[arg(long)]
        quick: bool,
    },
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
        StudyCommand::Init { quick } => {
            let s = if quick { StudyFile::quick_study() } else { StudyFile::default_study() };
            println!("{}", s.to_json());
            Ok(())
        }
        StudyCommand::Run { .. } | StudyCommand::Resume { .. } => Err(input_error("study run/resume: not implemented yet")),
    }
}
