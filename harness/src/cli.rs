//! Subcommands of the `spine-cosim` command line.
//!
//! Each subcommand lives in its own module with a clap `Args` struct and a `run` function writing
//! to a given output; the binary (`src/bin/spine-cosim.rs`) holds one enum of subcommands. Errors
//! reach the user as one readable line on stderr and a non-zero exit code ([`finish`]).

pub mod envelope;
pub mod info;
pub mod reproduce;
pub mod run;
pub mod statics;
pub mod statics_overrides;

use std::process::ExitCode;

/// Exit code of every failure: a command line that does not parse, bad input, an analysis or I/O
/// error. (One code for all, so scripts and tests need not know which layer refused.)
pub const EXIT_FAILURE: u8 = 1;

/// Turns a subcommand's result into the process exit code, printing an error as one line on
/// stderr (`spine-cosim: error: <cause chain joined by ": ">`).
pub fn finish(result: anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("spine-cosim: error: {}", one_line(&format!("{err:#}")));
            ExitCode::from(EXIT_FAILURE)
        }
    }
}

/// Handles a clap parse outcome that is not a parsed command line: `--help` and `--version` are
/// printed as clap renders them (exit 0; a missing subcommand prints the help and fails);
/// real usage errors become one line on stderr, exit [`EXIT_FAILURE`].
pub fn report_parse_error(err: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match err.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            // clap prints help to stdout (or stderr for the missing-subcommand case).
            let _ = err.print();
            if err.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                ExitCode::from(EXIT_FAILURE)
            } else {
                ExitCode::SUCCESS
            }
        }
        _ => {
            let text = err.to_string();
            let first = text
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("invalid command line");
            let first = first.strip_prefix("error: ").unwrap_or(first);
            eprintln!("spine-cosim: error: {} (see --help)", one_line(first));
            ExitCode::from(EXIT_FAILURE)
        }
    }
}

/// Collapses any line breaks so an error message stays on one line.
fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}
