//! `spine-cosim`: command-line front end of the harness.
fn main() {
    eprintln!("spine-cosim: no subcommands yet");
    std::process::exit(2);
}
