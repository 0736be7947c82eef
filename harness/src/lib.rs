//! FMI 2.0 co-simulation master: FMU loading, SSP systems, fixed-step algorithms, results, and the spine-cosim CLI.
