//! `cargo xtask dist | reproduce | test | msrv | study | envelope | fuzz`: build and package the FMUs, run everything.
//!
//! `cargo xtask` is an alias (see `.cargo/config.toml`) for `cargo run --quiet --package xtask --`.

mod dist;
mod envelope;
mod fmus;
mod fuzz;
#[cfg(test)]
mod layout;
mod msrv;
mod process;
mod reproduce;
mod spine_cosim;
mod study;
mod test_suite;
mod venv;
mod workspace;

use std::process::ExitCode;

const USAGE: &str = "\
usage: cargo xtask <command>

commands:
  dist              build the release cdylibs and write dist/<Id>.fmu for every FMU of the table
                    (a missing modelDescription or documentation is an error naming it)
  reproduce         dist + release spine-cosim, run the paper's experiments, write results/report.md
  test              fmt check, clippy -D warnings, msrv, Python venv, dist, release spine-cosim,
                    cargo test, pytest (what CI runs; every test must run, none may skip)
  msrv              the rust-version against the locked dependencies' and the language features'
                    floors, then `cargo check` of every target with that toolchain (rustup installs
                    it when missing)
  fuzz --sequences N [--seed S] [--jobs J] [--time-limit-s T]
                    dist + release fmi-fuzz, then N fuzzed FMI call sequences over every packaged
                    FMU, FMI 2.0 and 3.0, each batch in a child process; writes
                    target/fuzz/findings.json and fails on any finding (crash, hang, NaN after OK,
                    an illegal call accepted)
  study [--quick]   the shipped parameter studies on Dask (Table 3 band, Sobol' sensitivity) into
                    results/studies/ (--quick: shrunken, into target/studies-quick/)
  envelope [--order jacobi|gauss-seidel]
                    the robustness envelope campaign (every bound by bisection for cases 1-5 x
                    both controllers, both exchange orders unless one is given; the pre-activation
                    sweeps; the figure) into results/envelope/, which the report reads (long)
  help              this text";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let result = match args.as_slice() {
        ["dist"] => dist::run().map(|_| ()),
        ["reproduce"] => reproduce::run(),
        ["test"] => test_suite::run(),
        ["msrv"] => msrv::run().map(|note| println!("xtask: {note}")),
        ["study", rest @ ..] => study::run(rest),
        ["envelope", rest @ ..] => envelope::run(rest),
        ["fuzz", rest @ ..] => fuzz::run(rest),
        ["help"] | ["--help"] | ["-h"] => {
            println!("{USAGE}");
            Ok(())
        }
        _ => {
            eprintln!("xtask: unknown arguments {args:?}\n\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("xtask: error: {error:#}");
            ExitCode::FAILURE
        }
    }
}
