//! `cargo xtask dist | reproduce | test`: build and package the FMUs, run everything.
fn main() {
    eprintln!("xtask: not yet implemented");
    std::process::exit(2);
}
