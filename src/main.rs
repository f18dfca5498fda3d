//! The `epsvis` command line: one subcommand per file in `src/cli/`.
#![forbid(unsafe_code)]

mod cli;

use clap::Parser;
use clap::error::ErrorKind;
use std::process::ExitCode;

/// The exit code of bad options (a subcommand's errors carry their own).
const EXIT_FAILURE: u8 = 2;

fn main() -> ExitCode {
    let args = match cli::Cli::try_parse() {
        Ok(args) => args,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("epsvis: {} (try 'epsvis --help')", cli::usage_error(&e));
            return ExitCode::from(EXIT_FAILURE);
        }
    };
    match cli::run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("epsvis: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
