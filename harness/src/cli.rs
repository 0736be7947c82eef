//! Subcommands of the `spine-cosim` command line.
