//! FMI 2.0 co-simulation export layer: the 34 C entry points as one generic adapter over a Rust model trait.
